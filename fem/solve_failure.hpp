#pragma once
// A solve that failed for a reason a smaller time step can cure: an element inverted at a
// Newton iterate, a factorization of a singular or broken matrix. The time stepper cuts the
// step on it (solver/failures.hpp); it is not bad input and not a bug.

#include <stdexcept>

namespace valvefsi::fem {

class SolveFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace valvefsi::fem
