#pragma once
// What a checkpoint records of the run that wrote it (section "case"): the program's version
// and every setting of the resolved case with its restart rule (cases::RestartRule). A restart
// compares them with the case it is given before it reads anything else, so a checkpoint is
// never continued as another case: a fixed key that differs (the mesh, the fluid, a boundary)
// refuses it; the time step, Newton's settings or another program version need --force; the
// end time and the output cadence may change freely.

#include "apps/case/case_config.hpp"
#include "solver/observer.hpp"

#include <string>

namespace valvefsi::app {

// This build's version: the project's version and the commit it was configured at.
std::string program_version();

class CaseIdentity final : public solver::StepObserver {
 public:
  explicit CaseIdentity(const cases::CaseConfig& config, std::string version = program_version())
      : settings_(cases::case_settings(config)), version_(std::move(version)) {}
  void save(solver::CheckpointWriter& w) const override;
  // Throws solver::CheckpointError with one line naming what differs.
  void check(const solver::CheckpointReader& r, bool force) const;

 private:
  std::vector<cases::CaseSetting> settings_;
  std::string version_;
};

}  // namespace valvefsi::app
