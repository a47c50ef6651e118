#pragma once
// Runs the real valvefsi program (build tree) with its output captured to files, and reads
// what it writes: summary.json (flat object of numbers and strings) and history.csv.
// Needs VALVEFSI_SOURCE_DIR / VALVEFSI_BINARY_DIR (set by valvefsi_test).

#include <gtest/gtest.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <fcntl.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace valvefsi::testsupport {
namespace fs = std::filesystem;

inline const fs::path kSourceDir = VALVEFSI_SOURCE_DIR;
inline const fs::path kCasesDir = kSourceDir / "cases";
inline const fs::path kExe = fs::path(VALVEFSI_BINARY_DIR) / "apps" / "valvefsi";

// Element sizes (mesh.channel_cylinder.h_far, h_cylinder, h_wake) of the reduced meshes.
inline std::vector<std::string> mesh_sets(double h_far, double h_cylinder, double h_wake) {
  auto s = [](const char* k, double v) {
    std::ostringstream o;
    o.precision(17);
    o << "mesh.channel_cylinder." << k << "=" << v;
    return o.str();
  };
  return {s("h_far", h_far), s("h_cylinder", h_cylinder), s("h_wake", h_wake)};
}
// 4 685 unknowns: cheap, for the CLI and restart tests.
inline std::vector<std::string> coarse_mesh() { return mesh_sets(0.06, 0.01, 0.04); }

// A fresh scratch folder under the build tree, named after the running test.
inline fs::path scratch(const std::string& tag = "") {
  const auto* info = testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  fs::path d = fs::path(VALVEFSI_BINARY_DIR) / "test_scratch" / (tag.empty() ? name : name + "." + tag);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

inline std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'')
      q.append("'\\''");
    else
      q.push_back(c);
  }
  q.push_back('\'');
  return q;
}

struct Result {
  int exit_code = -1;
  std::string out, err;
  double seconds = 0;
  // The lines of stderr (a trailing newline does not start a new line).
  std::vector<std::string> err_lines() const {
    std::vector<std::string> lines;
    std::stringstream ss(err);
    std::string l;
    while (std::getline(ss, l)) lines.push_back(l);
    return lines;
  }
};

// valvefsi ARGS..., stdout and stderr captured to files in `capture_dir`.
inline Result run_valvefsi(const std::vector<std::string>& args, const fs::path& capture_dir) {
  fs::create_directories(capture_dir);
  const fs::path out = capture_dir / "stdout.txt", err = capture_dir / "stderr.txt";
  std::string cmd = shell_quote(kExe.string());
  for (const auto& a : args) {
    cmd += ' ';
    cmd += shell_quote(a);
  }
  cmd += " >";  // appends, not "literal" + std::string (GCC 12 -Wrestrict false positive)
  cmd += shell_quote(out.string());
  cmd += " 2>";
  cmd += shell_quote(err.string());
  cmd += " </dev/null";
  const auto t0 = std::chrono::steady_clock::now();
  const int status = std::system(cmd.c_str());
  Result r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

// valvefsi ARGS... in the background, stdout and stderr captured to files in `capture_dir`;
// wait_valvefsi collects it.
struct Background {
  pid_t pid = -1;
  fs::path capture;
};
inline Background start_valvefsi(const std::vector<std::string>& args, const fs::path& capture_dir) {
  fs::create_directories(capture_dir);
  Background b;
  b.capture = capture_dir;
  std::vector<std::string> argv_s = {kExe.string()};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const std::string out = (capture_dir / "stdout.txt").string(), err = (capture_dir / "stderr.txt").string();
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&fa, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (posix_spawn(&b.pid, argv_s[0].c_str(), &fa, nullptr, argv.data(), environ) != 0) b.pid = -1;
  posix_spawn_file_actions_destroy(&fa);
  return b;
}
inline Result wait_valvefsi(const Background& b) {
  Result r;
  int status = 0;
  if (b.pid > 0 && waitpid(b.pid, &status, 0) == b.pid)
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_text(b.capture / "stdout.txt");
  r.err = read_text(b.capture / "stderr.txt");
  return r;
}

// `valvefsi run CASE --out OUT -q --set S...`, capturing into OUT/../NAME.log.d.
inline Result run_case(const fs::path& case_file, const fs::path& out, const std::vector<std::string>& sets,
                       bool restart = false, bool force = false) {
  std::vector<std::string> args = {"run", case_file.string(), "--out", out.string(), "-q"};
  if (restart) args.push_back("--restart");
  if (force) args.push_back("--force");
  for (const auto& s : sets) args.push_back("--set"), args.push_back(s);
  fs::path cap = out;
  cap += restart ? ".restart.log" : ".log";
  return run_valvefsi(args, cap);
}

// summary.json: "key": number.
inline std::optional<double> json_number(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\"\\s*:\\s*(-?[0-9.eE+\\-]+|nan|NaN|null)");
  std::smatch m;
  if (!std::regex_search(json, m, re)) return std::nullopt;
  if (m[1] == "null" || m[1] == "nan" || m[1] == "NaN") return NAN;
  return std::stod(m[1]);
}
// summary.json: "key": "string" (no unescaping beyond \" and \\).
inline std::optional<std::string> json_string(const std::string& json, const std::string& key) {
  const std::regex re("\"" + key + "\"\\s*:\\s*\"((?:[^\"\\\\]|\\\\.)*)\"");
  std::smatch m;
  if (!std::regex_search(json, m, re)) return std::nullopt;
  return m[1].str();
}

// A summary.json read once; number() fails the test (and gives NaN) when a key is absent.
struct Summary {
  std::string text;
  explicit Summary(const fs::path& out_dir) : text(read_text(out_dir / "summary.json")) {}
  double number(const std::string& key) const {
    auto v = json_number(text, key);
    EXPECT_TRUE(v.has_value()) << "summary.json has no number \"" << key << "\":\n" << text;
    return v.value_or(NAN);
  }
  std::string string(const std::string& key) const {
    auto v = json_string(text, key);
    EXPECT_TRUE(v.has_value()) << "summary.json has no string \"" << key << "\":\n" << text;
    return v.value_or("");
  }
};

struct History {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;
  std::vector<std::string> raw_rows;  // the text of each row, as written
  int column(const std::string& name) const {
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (columns[k] == name) return int(k);
    ADD_FAILURE() << "history.csv has no column " << name;
    return 0;
  }
};

inline History read_history(const fs::path& out_dir, const std::string& file = "history.csv") {
  History h;
  std::ifstream in(out_dir / file);
  std::string line;
  if (!std::getline(in, line)) return h;
  {
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) h.columns.push_back(c);
  }
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) v.push_back(c == "nan" ? NAN : std::stod(c));
    h.rows.push_back(std::move(v));
    h.raw_rows.push_back(line);
  }
  return h;
}

inline double rel_diff(double a, double b) {
  return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-300});
}

}  // namespace valvefsi::testsupport
