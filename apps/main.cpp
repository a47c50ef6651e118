// valvefsi: the one program. `run` solves a case, `check` validates it without solving, `study`
// runs a convergence study, `report` draws the figures of a run or study folder.
// Exit codes: 0 success, 2 bad input (case file, mesh, command line, an output folder that
// cannot be used or that another run is writing), 3 the run failed (a step after all its
// cuts, a restart without a usable checkpoint, a file that cannot be written), 4 an internal
// error (a broken invariant: a bug to report), 130 / 143 stopped by SIGINT / SIGTERM (after a
// checkpoint: --restart continues it).

#include "apps/case/case_config.hpp"
#include "apps/bileaflet_case.hpp"
#include "apps/case_identity.hpp"
#include "apps/case_mesh.hpp"
#include "apps/flow_case.hpp"
#include "apps/flexible_case.hpp"
#include "apps/valve_case.hpp"
#include "apps/study/study.hpp"
#include "apps/study/study_snakefile.hpp"
#include "apps/io/folder_lock.hpp"
#include "apps/output/figures.hpp"
#include "solver/interruption.hpp"
#include "fem/block_layout.hpp"
#include "fem/lcp_ipopt.hpp"
#include "fem/mpi_ranks.hpp"
#include "fem/threads.hpp"
#include "physics/taylor_hood_space.hpp"
#include "physics/taylor_hood_space_3d.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <csignal>
#include <thread>
#include <filesystem>
#include <cstdio>
#include <cstring>
#include <iostream>

using namespace valvefsi;

namespace {

// One line, whatever the message holds.
std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

int check(const std::string& file, const std::vector<std::string>& sets) {
  const auto config = cases::read_case(file, sets);
  auto report = [&](const auto& mesh, const auto& space, const fem::BlockLayout& layout) {
    std::printf("%s: ok (%d cells, %d nodes, %d unknowns%s)\n", file.c_str(), mesh.num_cells(), mesh.num_nodes(),
                layout.total(), space.dim == 3 ? ", 3D" : "");
  };
  fem::BlockLayout layout;
  if (cases::three_dimensional(config)) {
    const auto mesh = app::build_case_tet_mesh(config);
    report(mesh, physics::TaylorHoodSpace3(mesh, layout), layout);
  } else {
    const auto mesh = app::build_case_mesh(config);
    report(mesh, physics::TaylorHoodSpace(mesh, layout), layout);
  }
  return 0;
}

// `valvefsi report FOLDER`: 2 when the folder holds no run or study, 3 when the plots fail.
int report_figures(const std::string& folder) {
  namespace fs = std::filesystem;
  if (!fs::exists(fs::path(folder) / "history.csv") && !fs::exists(fs::path(folder) / "study.csv")) {
    std::fprintf(stderr, "valvefsi: error: %s: neither history.csv (a run) nor study.csv (a study)\n",
                 one_line(folder).c_str());
    return 2;
  }
  return app::write_figures(folder, false) ? 0 : 3;
}

// `valvefsi study STUDY --out OUT --snakefile DIR`: the workflow, and how to run it.
int write_workflow(const std::string& study_file, const std::string& out, const std::string& dir) {
  const int runs = app::write_snakefile(app::read_study(study_file), out, dir);
  const std::string snakefile = (std::filesystem::path(dir) / "Snakefile").string();
  std::printf("wrote %s: %d runs into %s/runs, then the study's table and figures\n"
              "run it with: snakemake -j 2 -s %s -d %s   (a cluster: add --slurm or --profile PROFILE)\n",
              snakefile.c_str(), runs, out.c_str(), snakefile.c_str(), dir.c_str());
  return 0;
}

// SIGINT and SIGTERM ask the run to stop after its current step, with a checkpoint; a
// second one ends it at once.
void on_stop_signal(int signal) {
  solver::request_stop(signal);
  std::signal(signal, SIG_DFL);
}

// The first word that is not an option must name a command: CLI11 would only say "A
// subcommand is required", which hides the misspelt word.
bool names_unknown_command(int argc, char** argv, const CLI::App& cli) {
  if (argc < 2 || argv[1][0] == '-') return false;
  for (const auto* sub : cli.get_subcommands({}))
    if (sub->get_name() == argv[1]) return false;
  std::fprintf(stderr, "valvefsi: error: unknown command '%s' (commands: run, check, study, report; see --help)\n",
               one_line(argv[1]).c_str());
  return true;
}

}  // namespace

// Under mpirun: MPI started, and only rank 0 prints (and writes: apps/run_case.cpp), so that the
// output is a serial run's. Ended when main returns.
struct RanksSession {
  RanksSession(int* argc, char*** argv) {
    if (fem::start_ranks(argc, argv).rank > 0) {
      std::FILE* out = std::freopen("/dev/null", "w", stdout);
      std::FILE* err = std::freopen("/dev/null", "w", stderr);
      (void)out, (void)err;
    }
  }
  ~RanksSession() { fem::stop_ranks(); }
};

int main(int argc, char** argv) {
  // valvefsi's Ipopt brings the sequential MUMPS and its stand-in MPI (fem/lcp_none.cpp): under
  // mpirun every rank would take itself for rank 0 and write the same folder.
  if (fem::launched_processes() > 1 && fem::lcp_available()) {
    std::fprintf(stderr, "valvefsi: error: valvefsi runs in one process; under mpirun run valvefsi-mpi (the flows)\n");
    return 2;
  }
  const RanksSession ranks(&argc, &argv);
  CLI::App cli{"ValveFSI: monolithic finite-element fluid-structure interaction for heart valves"};
  cli.require_subcommand(1);
  cli.set_version_flag("--version", "valvefsi " + app::program_version());
  std::string case_file, out_dir;
  std::vector<std::string> sets;
  bool restart = false, force = false, quiet = false;

  auto* run = cli.add_subcommand("run", "run a case and write its output folder");
  run->add_option("case", case_file, "case file (TOML)")->required();
  run->add_option("--out,-o", out_dir, "output folder")->required();
  run->add_option("--set", sets, "override a case key: --set time.dt=0.005 (repeatable)");
  run->add_flag("--restart", restart, "continue from OUT/checkpoint.bin");
  run->add_flag("--force", force,
                "with --restart: continue although the checkpoint was written by another version, or with another "
                "time step or Newton settings (other keys may not change: cases/KEYS.md, Restarts)");
  run->add_flag("--quiet,-q", quiet, "no progress lines");
  int threads = 0;
  run->add_option("--threads", threads,
                  "threads of the element assembly (default: OMP_NUM_THREADS, else all cores); the results are the "
                  "same to the last bit with any number")
      ->check(CLI::Range(1, 1024));

  auto* study = cli.add_subcommand("study", "run a convergence study (mesh / time-step families) and report orders, "
                                           "Richardson extrapolation and GCI");
  std::string study_file;
  int jobs = 0;
  study->add_option("study", study_file, "study file (TOML)")->required();
  study->add_option("--out,-o", out_dir, "study folder (rerun to resume)")->required();
  study->add_option("--jobs,-j", jobs, "runs at a time (default: study.jobs, else the number of cores)");
  study->add_option("--threads", threads, "threads per run (default: the cores shared among the runs at a time)")
      ->check(CLI::Range(1, 1024));
  study->add_flag("--quiet,-q", quiet, "no progress lines");
  std::string snakefile_dir;
  study->add_option("--snakefile", snakefile_dir,
                    "write the study as a Snakemake workflow DIR/Snakefile instead of running it (then: snakemake -j 2 "
                    "-s DIR/Snakefile -d DIR, or on a cluster with a profile)");

  auto* report = cli.add_subcommand("report", "write the standard figures of a run or study folder into "
                                             "FOLDER/figures/ (also while the run goes on)");
  report->add_option("folder", out_dir, "run or study folder")->required();

  auto* chk = cli.add_subcommand("check", "validate a case (and its mesh) without running it");
  chk->add_option("case", case_file, "case file (TOML)")->required();
  chk->add_option("--set", sets, "override a case key (repeatable)");

  if (names_unknown_command(argc, argv, cli)) return 2;
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (chk->parsed()) return check(case_file, sets);
    if (report->parsed()) return report_figures(out_dir);
    if (study->parsed() && !snakefile_dir.empty()) return write_workflow(study_file, out_dir, snakefile_dir);
    if (study->parsed())
      return app::run_study(app::read_study(study_file), out_dir, jobs, threads, quiet) == 0 ? 0 : 3;
    // Ranks on one machine share its cores, unless told otherwise.
    if (threads == 0 && fem::ranks().size > 1) threads = std::max(1, int(std::thread::hardware_concurrency()) / fem::ranks().size);
    fem::set_thread_count(threads);
    const auto config = cases::read_case(case_file, sets);
    if (config.body.present && !fem::lcp_available())
      throw cases::CaseError(case_file, "body", "stops and contact need Ipopt, which valvefsi-mpi is built without (Debian's "
                                                "Ipopt brings a stand-in MPI): run a case with a [body] with valvefsi");
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
    const app::RunOptions options{out_dir, restart, force, quiet};
    if (cases::contact_bodies(config))
      app::run_bileaflet_case(config, options);
    else if (config.beam.present)
      app::run_flexible_case(config, options);
    else if (config.body.present)
      app::run_valve_case(config, options);
    else
      app::run_flow_case(config, options);
    if (config.output.figures) app::write_figures(out_dir, quiet);
    return 0;
  } catch (const cases::CaseError& e) {
    std::fprintf(stderr, "valvefsi: error: %s\n", one_line(e.what()).c_str());
    return 2;
  } catch (const io::OutputFolderError& e) {
    std::fprintf(stderr, "valvefsi: error: %s\n", one_line(e.what()).c_str());
    return 2;
  } catch (const solver::Interrupted& e) {
    std::fprintf(stderr, "valvefsi: %s\n", one_line(e.what()).c_str());
    return 128 + e.signal();
  } catch (const std::logic_error& e) {
    std::fprintf(stderr, "valvefsi: internal error: %s\n", one_line(e.what()).c_str());
    return 4;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "valvefsi: run failed: %s\n", one_line(e.what()).c_str());
    return 3;
  }
}
