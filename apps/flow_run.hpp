#pragma once
// Runs a Navier–Stokes case (steady or time-dependent) and writes its output folder:
// summary.json, history.csv, fields.pvd + VTU files, case.toml (the resolved case), and
// checkpoint.bin for restarts.

#include "apps/case/case_config.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace valvefsi::app {

// A run that started but could not finish (Newton failure after all step cuts, ...).
// The message names the step and time. summary.json then says "status": "failed".
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RunOptions {
  std::filesystem::path out;
  bool restart = false;  // continue from out/checkpoint.bin
  bool quiet = false;    // no progress lines
};

void run_flow_case(const cases::CaseConfig& config, const RunOptions& options);

}  // namespace valvefsi::app
