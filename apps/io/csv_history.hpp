#pragma once
// Per-step history: DIR/history.csv (or another file name), one header line of column names (with units, e.g.
// "time [s]"), then one flushed line per row; numbers with 12 significant digits.

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace valvefsi::io {

class CsvHistory {
 public:
  enum class Mode { truncate, append };

  // truncate: start a new file with the header. append (restart): keep the existing file;
  // its first line must equal the header, else std::runtime_error naming the file. A missing
  // or empty file in append mode is started with the header.
  CsvHistory(const std::filesystem::path& dir, std::vector<std::string> columns,
             Mode mode = Mode::truncate, const std::string& file_name = "history.csv");

  // One value per column; throws std::invalid_argument on a count mismatch.
  void row(const std::vector<double>& values);

  const std::filesystem::path& path() const { return path_; }
  const std::vector<std::string>& columns() const { return columns_; }
  std::string header() const;  // without newline

 private:
  std::filesystem::path path_;
  std::vector<std::string> columns_;
  std::ofstream out_;
};

// Keeps the header and the rows whose first column (the step) is <= step: a restart from a
// checkpoint at `step` replays the steps after it. A missing file is left missing.
void truncate_history(const std::filesystem::path& file, int step);

}  // namespace valvefsi::io
