#pragma once
// ParaView time series: a .pvd file listing (time, .vtu file) pairs.
//
// The whole file is rewritten atomically (tmp + rename) on construction and after every
// added step, so a run that crashes leaves a complete, valid file behind.

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace valvefsi::io {

class PvdCollection {
 public:
  // Writes an empty collection at path right away.
  explicit PvdCollection(std::filesystem::path path);

  // vtu_file is relative to the .pvd's directory (e.g. "fields_000120.vtu").
  void add(double time, const std::string& vtu_file);

  const std::filesystem::path& path() const { return path_; }
  const std::vector<std::pair<double, std::string>>& steps() const { return steps_; }
  std::string text() const;

 private:
  void write() const;
  std::filesystem::path path_;
  std::vector<std::pair<double, std::string>> steps_;
};

}  // namespace valvefsi::io
