// Running a study's levels in parallel (resumably) and reporting their convergence.
#include "apps/case/case_config.hpp"
#include "apps/io/atomic_file.hpp"
#include "apps/output/figures.hpp"
#include "apps/study/curve_difference.hpp"
#include "apps/study/grid_convergence.hpp"
#include "apps/study/study.hpp"
#include "apps/study/study_plan.hpp"

#include "fem/threads.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <optional>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

extern char** environ;

namespace valvefsi::app {
namespace fs = std::filesystem;
namespace {

// A number (or null -> NaN) of a flat summary.json; nullopt if the key is absent.
std::optional<double> json_number(const std::string& json, const std::string& key) {
  const std::string pat = "\"" + key + "\":";
  auto at = json.find(pat);
  if (at == std::string::npos) return std::nullopt;
  const char* p = json.c_str() + at + pat.size();
  while (*p == ' ') ++p;
  if (std::string_view(p, 4) == "null") return NAN;
  if (std::string_view(p, 4) == "true") return 1.0;
  if (std::string_view(p, 5) == "false") return 0.0;
  char* end = nullptr;
  const double v = std::strtod(p, &end);
  if (end == p) return std::nullopt;
  return v;
}

// Starts `exe run CASE --out DIR --set ... -q [--restart]` with output to DIR/run.log.
pid_t start(const fs::path& exe, const fs::path& case_file, Run& r, int threads) {
  fs::create_directories(r.dir);
  const bool restart = fs::exists(r.dir / "checkpoint.bin");
  std::vector<std::string> args = {exe.string(), "run", case_file.string(), "--out", r.dir.string(), "-q",
                                   "--threads", std::to_string(threads)};
  for (const auto& s : r.sets) args.push_back("--set"), args.push_back(s);
  if (restart) args.push_back("--restart");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  const std::string log = (r.dir / "run.log").string();
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, exe.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  if (rc != 0) throw std::runtime_error("study: cannot start " + exe.string() + ": " + std::strerror(rc));
  return pid;
}

std::string fmt(double v, const char* f = "%.6g") {
  if (std::isnan(v)) return "nan";
  char b[48];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// The study's runs, every level resolved (its overrides validated) and identical cases
// merged; a run already in the folder (by the case it ran, its case.toml read with today's
// reader: a key added since, with its default, leaves an old run valid) is reused.

// Runs what is not completed, `jobs` at a time, as processes of this program; returns how
// many runs are not completed afterwards.
int run_pending(const StudyConfig& study, std::vector<Run>& runs, int jobs, int threads, bool quiet) {
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (completed(runs[i].dir)) runs[i].done = true;
    else todo.push_back(i);
  if (!quiet)
    std::printf("study %s: %zu runs (%zu already completed), %d at a time\n", study.file.filename().c_str(), runs.size(),
                runs.size() - todo.size(), jobs);
  std::map<pid_t, std::pair<std::size_t, std::chrono::steady_clock::time_point>> running;
  std::size_t next = 0;
  int finished = 0;
  while (next < todo.size() || !running.empty()) {
    while (next < todo.size() && int(running.size()) < jobs) {
      Run& r = runs[todo[next++]];
      const pid_t pid = start(exe, study.case_file, r, threads);
      running[pid] = {&r - runs.data(), std::chrono::steady_clock::now()};
      if (!quiet) std::printf("  started  %-28s %s\n", r.label.c_str(), r.dir.string().c_str()), std::fflush(stdout);
    }
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    auto it = running.find(pid);
    if (it == running.end()) continue;
    Run& r = runs[it->second.first];
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.done = r.exit_code == 0 && completed(r.dir);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - it->second.second).count();
    running.erase(it);
    ++finished;
    if (!quiet)
      std::printf("  [%d/%zu] %-24s %s (%.0f s)%s\n", finished, todo.size(), r.label.c_str(),
                  r.done ? "completed" : "FAILED", secs, r.done ? "" : ("; see " + (r.dir / "run.log").string()).c_str()),
          std::fflush(stdout);
  }
  int failed = 0;
  for (const auto& r : runs) failed += !r.done;
  return failed;
}

// levels.csv: what ran where.
void write_levels(const StudyConfig& study, const Plan& plan, const fs::path& out) {
  std::ostringstream lv;
  lv << "family,parameter,value,spacing,run,status,wall_seconds\n";
  for (const auto& fam : study.families)
    for (const auto& l : plan.levels.at(fam.name)) {
      const Run& r = plan.runs[l.run];
      const std::string js = read_text(r.dir / "summary.json");
      lv << fam.name << "," << fam.parameter << "," << number_text(l.value) << "," << number_text(l.h) << ","
         << fs::relative(r.dir, out).string() << "," << (r.done ? "completed" : "failed") << ","
         << fmt(json_number(js, "wall_seconds").value_or(NAN)) << "\n";
    }
  io::write_file_atomically(out / "levels.csv", lv.str());
}

// The order of the whole curve: for the three finest levels (coarse to fine), the largest
// difference of successive levels at the coarse level's times in each window that the finer
// two have too.
void curve_orders(const StudyConfig& study, const StudyFamily& fam, const Plan& plan, std::ostringstream& cv) {
  std::vector<Level> sorted = plan.levels.at(fam.name);
  std::sort(sorted.begin(), sorted.end(), [](const Level& a, const Level& b) { return a.h > b.h; });
  const std::size_t n = sorted.size();
  for (const std::string& column : study.curves) {
    const Curve c = read_curve(plan.runs[sorted[n - 3].run].dir, column),
                m = read_curve(plan.runs[sorted[n - 2].run].dir, column),
                fcur = read_curve(plan.runs[sorted[n - 1].run].dir, column);
    // Both differences at the coarse level's times that all three share, so they are sampled
    // alike and nothing is interpolated (apps/study/curve_difference.hpp). Levels that share
    // none (adaptive steps) are compared at the coarse level's times, the finer interpolated.
    Curve shared;
    for (double t : c.t)
      if (has_time(m, t) && has_time(fcur, t)) shared.t.push_back(t);
    const bool interpolate = shared.t.size() < 2;
    for (const auto& w : study.curve_windows) {
      const double e_cm = interpolate ? interpolated_difference(c, c, m, w) : curve_difference(shared, c, m, w),
                   e_mf = interpolate ? interpolated_difference(c, m, fcur, w) : curve_difference(shared, m, fcur, w);
      const double r = sorted[n - 2].h / sorted[n - 1].h;
      const double p = std::log(e_cm / e_mf) / std::log(r);
      cv << fam.name << "," << column << "," << fmt(w[0]) << "," << fmt(w[1]) << "," << fmt(sorted[n - 3].h) << ","
         << fmt(sorted[n - 2].h) << "," << fmt(sorted[n - 1].h) << "," << fmt(e_cm) << "," << fmt(e_mf) << "," << fmt(p)
         << "\n";
    }
  }
}

// The table of the curve orders in study.md.
void curve_orders_table(const std::string& csv, std::ostringstream& md) {
  md << "\n## Whole-curve orders\n\nmax over the coarsest level's times"
     << " in the window of the difference between successive levels; p = ln(e_cm / e_mf) / ln(h_mid / h_fine).\n\n"
     << "| family | column | window [s] | h coarse, mid, fine | e coarse-mid | e mid-fine | p |\n"
     << "|---|---|---|---|---|---|---|\n";
  std::stringstream ss(csv);
  std::string line;
  std::getline(ss, line);
  while (std::getline(ss, line)) {
    std::vector<std::string> c;
    std::stringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) c.push_back(cell);
    const bool whole = std::strtod(c[2].c_str(), nullptr) < -1e299 && std::strtod(c[3].c_str(), nullptr) > 1e299;
    md << "| " << c[0] << " | " << c[1] << " | " << (whole ? std::string("whole run") : "[" + c[2] + ", " + c[3] + "]") << " | " << c[4]
       << ", " << c[5] << ", " << c[6] << " | " << c[7] << " | " << c[8] << " | "
       << fmt(std::strtod(c[9].c_str(), nullptr), "%.2f") << " |\n";
  }
}

// study.csv and study.md (and curve_orders.csv): every output's convergence, per family.
std::string write_convergence(const StudyConfig& study, const Plan& plan, const fs::path& out) {
  std::ostringstream csv, md, cv;
  csv << "family,parameter,output,h1,h2,h3,f1,f2,f3,r21,r32,order,extrapolated,gci_fine,change_finest,behaviour,"
         "formal_order,asymptotic,verdict\n";
  md << "# Convergence study: " << study.file.filename().string() << "\n\ncase: `" << study.case_file.string()
     << "`\n\nLevels finest first (h1 < h2 < h3). Observed order p, Richardson extrapolation and the fine-level "
        "GCI (Roache's safety factor 1.25 for three levels) after Celik et al. (2008), given only in the "
        "asymptotic range: monotone levels with p within 25 % of the family's formal order (when given).\n\n"
     << "| family | output | h1, h2, h3 | f1 | f2 | f3 | p | extrapolated | GCI fine | abs(f1 - f2) | verdict |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|\n";
  cv << "family,column,t0,t1,h_coarse,h_mid,h_fine,difference_coarse_mid,difference_mid_fine,order\n";
  for (const auto& fam : study.families) {
    const auto& ls = plan.levels.at(fam.name);
    bool all = true;
    for (const auto& l : ls) all &= plan.runs[l.run].done;
    if (!all) {
      md << "| " << fam.name << " | (runs failed or missing) | | | | | | | | | |\n";
      continue;
    }
    for (const auto& key : study.outputs) {
      std::vector<double> h, f;
      for (const auto& l : ls) {
        h.push_back(l.h);
        f.push_back(json_number(read_text(plan.runs[l.run].dir / "summary.json"), key).value_or(NAN));
      }
      const GridConvergence g = grid_convergence(h, f, fam.formal_order);
      csv << fam.name << "," << fam.parameter << "," << key << "," << fmt(g.h[0]) << "," << fmt(g.h[1]) << ","
          << fmt(g.h[2]) << "," << fmt(g.f[0], "%.10g") << "," << fmt(g.f[1], "%.10g") << "," << fmt(g.f[2], "%.10g")
          << "," << fmt(g.r21) << "," << fmt(g.r32) << "," << fmt(g.order) << "," << fmt(g.extrapolated, "%.10g") << ","
          << fmt(g.gci_fine) << "," << fmt(g.change_finest) << "," << g.behaviour << "," << fmt(fam.formal_order) << ","
          << (g.asymptotic ? "yes" : "no") << "," << g.verdict << "\n";
      md << "| " << fam.name << " | " << key << " | " << fmt(g.h[0]) << ", " << fmt(g.h[1]) << ", " << fmt(g.h[2])
         << " | " << fmt(g.f[0]) << " | " << fmt(g.f[1]) << " | " << fmt(g.f[2]) << " | " << fmt(g.order, "%.2f")
         << " | " << fmt(g.extrapolated) << " | " << (std::isnan(g.gci_fine) ? std::string("none") : fmt(100 * g.gci_fine, "%.3g") + " %") << " | " << fmt(g.change_finest, "%.3g")
         << " | " << g.verdict << " |\n";
    }
    if (!study.curves.empty()) curve_orders(study, fam, plan, cv);
  }
  io::write_file_atomically(out / "study.csv", csv.str());
  if (!study.curves.empty()) {
    io::write_file_atomically(out / "curve_orders.csv", cv.str());
    curve_orders_table(cv.str(), md);
  }
  io::write_file_atomically(out / "study.md", md.str());
  return md.str();
}

}  // namespace

int run_study(const StudyConfig& study, const fs::path& out, int jobs, int threads, bool quiet) {
  if (jobs <= 0) jobs = study.jobs > 0 ? study.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  // The threads one run would take (OMP_NUM_THREADS, else the cores) shared among the runs at
  // a time: two runs on two cores take one thread each.
  if (threads <= 0) threads = std::max(1, fem::default_thread_count() / jobs);
  Plan plan = plan_runs(study, out);
  fs::create_directories(out / "runs");
  const int failed = run_pending(study, plan.runs, jobs, threads, quiet);
  write_levels(study, plan, out);
  const std::string md = write_convergence(study, plan, out);
  if (!quiet) std::printf("%s", md.c_str());
  write_figures(out, quiet);  // OUT/figures/: a failure is reported, not fatal (the table is written)
  return failed;
}

}  // namespace valvefsi::app
