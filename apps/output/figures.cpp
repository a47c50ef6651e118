#include "apps/output/figures.hpp"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace valvefsi::app {
namespace {

// A path inside single quotes for the shell, its own single quotes escaped.
std::string shell_quoted(const std::string& s) {
  std::string r = "'";
  for (char c : s) r += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return r + "'";
}

}  // namespace

bool write_figures(const std::filesystem::path& out, bool quiet) {
  const char* py = std::getenv("PYTHON");
  const std::string cmd = shell_quoted(py ? py : "/usr/bin/python3") + " " +
                          shell_quoted(VALVEFSI_SOURCE_DIR "/scripts/report.py") + " " + shell_quoted(out.string()) +
                          (quiet ? " > /dev/null" : "");
  if (std::system(cmd.c_str()) == 0) return true;
  std::fprintf(stderr, "valvefsi: warning: the figures failed (%s)\n", cmd.c_str());
  return false;
}

}  // namespace valvefsi::app
