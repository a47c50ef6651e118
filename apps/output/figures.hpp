#pragma once
// The standard figures of a run or study folder (OUT/figures/, scripts/report.py): what
// `valvefsi report OUT` writes, a study at its end, and a run with [output] figures = true.
// The plots are Python (Debian's python3-matplotlib, behind /usr/bin/python3 or $PYTHON): the
// solver does not link a plotting library.

#include <filesystem>

namespace valvefsi::app {

// Writes OUT/figures/ and its README.md; false (with a warning on stderr) when the script
// fails. `quiet` drops the script's own line.
bool write_figures(const std::filesystem::path& out, bool quiet);

}  // namespace valvefsi::app
