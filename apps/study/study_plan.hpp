#pragma once
// The runs of a study: one per distinct resolved case over all its families' levels (levels
// of different families that resolve to the same case, the shared base level, are one run),
// each in DIR/runs/LABEL_HASH, or in the existing folder that ran the same case. Shared by the
// built-in driver (study_run.cpp) and the Snakemake workflow it can write instead
// (study_snakefile.cpp), so that both run the same cases in the same folders.

#include "apps/study/study.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace valvefsi::app {

struct Run {
  std::string id, label;
  std::vector<std::string> sets;  // the --set overrides of the study's case for this run
  std::filesystem::path dir;
  bool done = false;
  int exit_code = 0;
};

struct Level {
  std::size_t run;  // index into the run list
  double value, h;
};

struct Plan {
  std::vector<Run> runs;
  std::map<std::string, std::vector<Level>> levels;  // per family
};

// Reads every level's case (throws cases::CaseError naming a bad one) and matches it to the
// run folders already in DIR/runs by the case they ran.
Plan plan_runs(const StudyConfig& study, const std::filesystem::path& out);

// A number as a --set value and a folder label: "%.15g".
std::string number_text(double v);
std::string read_text(const std::filesystem::path& f);
// The run folder's summary.json says "completed".
bool completed(const std::filesystem::path& dir);

}  // namespace valvefsi::app
