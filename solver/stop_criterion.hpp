#pragma once
// A run may end before its end time once a criterion on its results is met (a periodic state
// reached): the stepper asks it after each accepted step, before the observers see the step,
// so that the step they see is marked last. It keeps what it needs across a restart.

#include "solver/checkpoint.hpp"

#include <string>
#include <vector>

namespace valvefsi::solver {

class StopCriterion {
 public:
  virtual ~StopCriterion() = default;
  // The accepted step ending at `time` with the problem's columns; true: end the run here.
  virtual bool met(double time, const std::vector<double>& values) = 0;
  // Why it was met, for the summary ("cycle difference 0.031 deg < 0.05 after cycle 4").
  virtual std::string reason() const = 0;
  virtual void save(CheckpointWriter&) const = 0;
  virtual void load(const CheckpointReader&) = 0;
};

}  // namespace valvefsi::solver
