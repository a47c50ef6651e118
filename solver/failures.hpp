#pragma once
// The three ways a run can stop early, as distinct types, so that only a failed step is cut
// and retried:
//  - bad input: cases::CaseError (apps/case), thrown before any step, exit code 2;
//  - a step that cannot be taken: inside a step, fem::SolveFailure (an inverted cell at an
//    iterate, a failed factorization) or a Newton report that did not converge is cut; after
//    the last cut the stepper throws solver::StepFailure, exit code 3;
//  - an internal error (a broken invariant: std::logic_error and the rest), never cut,
//    exit code 4.

#include <stdexcept>

namespace valvefsi::solver {

// The run could not go on: a step failed after all its cuts, or a restart is impossible.
// The message names the step and time (or the file).
class StepFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace valvefsi::solver
