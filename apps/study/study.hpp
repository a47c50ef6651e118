#pragma once
// `valvefsi study STUDY.toml --out DIR`: a convergence study. One case is run over families
// of levels — each family varies one case key (mesh.size_scale, time.dt, ...) over at least
// three values — in parallel on the available cores, then, per family and chosen summary
// output, the observed order, the Richardson-extrapolated value and the GCI are reported
// (study.csv, study.md) and plotted (scripts/report.py: figures/study_*.png). For time-step
// families a history column (e.g. "theta [deg]") can be compared as a whole curve, giving
// the observed temporal order of the solution itself (curve_orders.csv).
//
// Resumable: every run has its own folder under DIR/runs (named by a hash of its resolved
// case). A folder is matched to a level by the case it ran (its case.toml, read back: keys
// added to ValveFSI since, at their defaults, do not invalidate it); one whose summary.json
// says "completed" is not run again, one with a checkpoint is continued with --restart. Levels of different families that resolve to
// the same case (the shared base level) are one run.
//
// Study file keys (errors name the file and key, one line):
//   [study] case (req, relative to the study file), outputs (req, summary.json keys),
//           set (overrides for every run), jobs (default: the number of cores),
//           curve (a history.csv column, or a list of them), curve_window ([t0, t1] s,
//           or a list of them: one whole-curve order per column and window; default the
//           whole run)
//   [[family]] name (req), parameter (req, a case key), values (req, >= 3 numbers),
//           spacing (the level size h per value; default: the values themselves),
//           set (overrides for this family's runs), formal_order (the scheme's order in
//           the family's h: an output is in the asymptotic range when its levels are
//           monotone and its observed order within 25 % of it; outside, no GCI is given)

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace valvefsi::app {

struct StudyFamily {
  std::string name, parameter;
  std::vector<double> values, spacing;
  std::vector<std::string> sets;
  double formal_order = 0;  // the scheme's order in h (0: not given)
};

struct StudyConfig {
  std::filesystem::path file, case_file;
  std::vector<std::string> outputs, sets;
  std::vector<std::string> curves;  // history.csv columns compared as whole curves
  std::vector<std::array<double, 2>> curve_windows = {{-1e300, 1e300}};
  int jobs = 0;
  std::vector<StudyFamily> families;
};

// Throws cases::CaseError naming the study file and key.
StudyConfig read_study(const std::filesystem::path& file);

// Runs what is not yet done, `jobs` at a time with `threads` each (0: the cores shared among
// the jobs), then analyses and reports. Returns the number of failed runs.
int run_study(const StudyConfig& study, const std::filesystem::path& out, int jobs, int threads, bool quiet);

}  // namespace valvefsi::app
