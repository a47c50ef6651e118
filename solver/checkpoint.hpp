#pragma once
// A restart file of named, versioned sections (in the spirit of MFEM's DataCollection):
// the stepper writes its time, step control, counters and solution levels, the problem its
// own state (bodies, beam, the mesh in use), each observer what it needs to go on (the
// series a summary is computed from, the VTU files written). Each part reads back only its
// own sections, by name and version, so a part that changes its state bumps its section's
// version and no positional layout shifts under the others.
//
// File: "VFSICK04", the number of sections, then per section its name, version, payload
// length, payload and an FNV-1a checksum of the payload. Written to a temporary file and
// renamed, so a run killed while writing keeps the previous checkpoint. A file of an older
// layout (version 02 or 03, before the sections) is refused with one line naming its version.

#include <Eigen/Core>

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace valvefsi::solver {

// A checkpoint that cannot be used: missing, of another layout, corrupt, or written by
// another case. The message names the file (and the section).
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// One section being written: values go in as their bytes, arrays with their length.
class SectionWriter {
 public:
  SectionWriter& put(double v) { return raw(v); }
  SectionWriter& put(std::int64_t v) { return raw(v); }
  SectionWriter& put(int v) { return raw(std::int64_t(v)); }
  SectionWriter& put(bool v) { return raw(std::int64_t(v)); }
  SectionWriter& put(const std::string& s);
  SectionWriter& put(const Eigen::VectorXd& v);
  SectionWriter& put(const std::vector<double>& v);
  SectionWriter& put(const std::vector<Eigen::VectorXd>& rows);
  std::ostream& stream() { return out_; }  // for a part with its own binary writer (a mesh)
  std::string bytes() const { return out_.str(); }

 private:
  template <class T>
  SectionWriter& raw(const T& v) {
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
    return *this;
  }
  std::ostringstream out_;
};

// One section being read back, in the order it was written; reading past its end or a
// malformed length throws CheckpointError naming the file and section.
class SectionReader {
 public:
  SectionReader(std::string bytes, std::string where) : in_(std::move(bytes)), where_(std::move(where)) {}
  double real();
  std::int64_t integer();
  bool flag() { return integer() != 0; }
  std::string text();
  Eigen::VectorXd vector();
  std::vector<double> reals();
  std::vector<Eigen::VectorXd> rows();
  std::istream& stream() { return in_; }
  // Throws if anything is left unread (a section of another layout under the same version).
  void finish();
  [[noreturn]] void corrupt(const std::string& what = "") const;

 private:
  std::int64_t length(std::int64_t max, std::int64_t item_bytes);
  std::istringstream in_;
  std::string where_;
};

class CheckpointWriter {
 public:
  // A new section (a name may be used once).
  SectionWriter& section(const std::string& name, int version);
  void write(const std::filesystem::path& file) const;

 private:
  std::vector<std::pair<std::string, int>> names_;
  std::vector<std::unique_ptr<SectionWriter>> sections_;
};

class CheckpointReader {
 public:
  // Throws CheckpointError: no file, not a checkpoint, an older layout, truncated, or a
  // section whose checksum does not match.
  explicit CheckpointReader(std::filesystem::path file);
  bool has(const std::string& name) const { return sections_.count(name) > 0; }
  // The section `name`, which must have been written with `version`.
  SectionReader section(const std::string& name, int version) const;
  const std::filesystem::path& file() const { return file_; }
  // Every section's name and version, in name order.
  std::vector<std::pair<std::string, int>> contents() const {
    std::vector<std::pair<std::string, int>> c;
    for (const auto& [name, s] : sections_) c.emplace_back(name, s.first);
    return c;
  }

 private:
  std::filesystem::path file_;
  std::map<std::string, std::pair<int, std::string>> sections_;  // name -> (version, payload)
};

}  // namespace valvefsi::solver
