#include "apps/study/study_snakefile.hpp"

#include "apps/io/atomic_file.hpp"
#include "apps/study/study_plan.hpp"

#include <sstream>

namespace valvefsi::app {
namespace fs = std::filesystem;
namespace {

// A Python string literal (JSON's escapes are Python's).
std::string python_string(const std::string& s) {
  std::string r = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') r += '\\';
    r += c;
  }
  return r + "\"";
}

// One shell word inside a Snakemake `shell:` string: single-quoted for the shell, its braces
// doubled for Snakemake's format().
std::string shell_word(const std::string& s) {
  std::string r = "'";
  for (char c : s) {
    if (c == '\'') r += "'\\''";
    else if (c == '{') r += "{{";
    else if (c == '}') r += "}}";
    else r += c;
  }
  return r + "'";
}

// A rule name Snakemake accepts: letters, digits and underscores.
std::string rule_name(const std::string& label) {
  std::string r = "run_";
  for (char c : label) r += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return r;
}

void write_run_rule(std::ostream& o, const Run& r, const fs::path& exe, const fs::path& case_file) {
  std::string cmd = "if [ -f " + shell_word((r.dir / "checkpoint.bin").string()) + " ]; then restart=--restart; else "
                    "restart=; fi; " + shell_word(exe.string()) + " run " + shell_word(case_file.string()) + " --out " +
                    shell_word(r.dir.string()) + " -q --threads {threads}";
  for (const std::string& s : r.sets) cmd += " --set " + shell_word(s);
  cmd += " $restart >> " + shell_word((r.dir / "run.log").string()) + " 2>&1";
  o << "rule " << rule_name(r.label) << ":\n"
    << "    output: " << python_string((r.dir / "summary.json").string()) << "\n"
    << "    threads: 1\n"
    << "    shell: " << python_string(cmd) << "\n\n";  // Snakemake makes the output's folder
}

}  // namespace

int write_snakefile(const StudyConfig& study, const fs::path& out_dir, const fs::path& dir) {
  const fs::path out = fs::absolute(out_dir).lexically_normal();
  const Plan plan = plan_runs(study, out);
  const fs::path exe = fs::read_symlink("/proc/self/exe");
  std::ostringstream o;
  o << "# The study " << study.file.string() << " as a Snakemake workflow, written by\n"
    << "#   valvefsi study " << study.file.string() << " --out " << out.string() << " --snakefile " << dir.string()
    << "\n# One job per run of the study (" << plan.runs.size()
    << " runs), in the folders the built-in driver uses; the last rule is `valvefsi study`\n"
    << "# itself, which finds them completed and writes study.csv, study.md and figures/.\n"
    << "#   workstation:  snakemake -j 2 -s " << (dir / "Snakefile").string() << " -d " << dir.string() << "\n"
    << "#   Slurm:        snakemake -j 100 --slurm -s ... -d ...  (or --profile PROFILE)\n"
    << "# A run gets `threads` cores for its assembly (its results are the same to the last bit with any number):\n"
    << "# raise it with --set-threads RULE=N, or in a profile.\n\n"
    << "rule all:\n    input: " << python_string((out / "study.csv").string()) << "\n\n";
  for (const Run& r : plan.runs) write_run_rule(o, r, exe, study.case_file);
  o << "rule study:\n    input:\n";
  for (const Run& r : plan.runs) o << "        " << python_string((r.dir / "summary.json").string()) << ",\n";
  o << "    output: " << python_string((out / "study.csv").string()) << ", "
    << python_string((out / "study.md").string()) << "\n"
    << "    shell: " << python_string(shell_word(exe.string()) + " study " + shell_word(fs::absolute(study.file).string()) +
                                      " --out " + shell_word(out.string()) + " --jobs 1 -q")
    << "\n";
  fs::create_directories(dir);
  io::write_file_atomically(dir / "Snakefile", o.str());
  return static_cast<int>(plan.runs.size());
}

}  // namespace valvefsi::app
