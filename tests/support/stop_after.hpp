#pragma once
// Ends a run as a stop would (a kill's last checkpoint): after the first step past `time`.
// For the tests that restart from that checkpoint and compare with the uninterrupted run.

#include "solver/stop_criterion.hpp"

#include <string>
#include <vector>

namespace valvefsi::testsupport {

struct StopAfter final : solver::StopCriterion {
  double time;
  explicit StopAfter(double t) : time(t) {}
  bool met(double t, const std::vector<double>&) override { return t > time; }
  std::string reason() const override { return "stopped"; }
  void save(solver::CheckpointWriter&) const override {}
  void load(const solver::CheckpointReader&) override {}
};

}  // namespace valvefsi::testsupport
