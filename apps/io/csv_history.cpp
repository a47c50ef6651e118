#include "apps/io/csv_history.hpp"

#include "apps/io/number_format.hpp"

#include <sstream>
#include <stdexcept>

namespace valvefsi::io {
namespace {
// RFC 4180 quoting, only where needed.
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}
}  // namespace

CsvHistory::CsvHistory(const std::filesystem::path& dir, std::vector<std::string> columns,
                       Mode mode, const std::string& file_name)
    : path_(dir / file_name), columns_(std::move(columns)) {
  if (columns_.empty()) throw std::invalid_argument("CsvHistory: no columns for " + path_.string());
  bool write_header = true;
  if (mode == Mode::append) {
    std::ifstream in(path_);
    std::string first;
    if (in && std::getline(in, first)) {
      if (!first.empty() && first.back() == '\r') first.pop_back();
      if (first != header()) {
        // One line: the first column that differs (a run of another case, or of a version
        // that wrote other columns).
        std::vector<std::string> had;
        std::stringstream ss(first);
        for (std::string c; std::getline(ss, c, ',');) had.push_back(c);
        std::vector<std::string> want;
        for (const auto& c : columns_) want.push_back(csv_field(c));
        std::size_t k = 0;
        while (k < had.size() && k < want.size() && had[k] == want[k]) ++k;
        const auto name = [](const std::vector<std::string>& v, std::size_t i) {
          return i < v.size() ? "'" + v[i] + "'" : std::string("none");
        };
        throw std::runtime_error("history file '" + path_.string() + "': its header does not match this run's " +
                                 std::to_string(columns_.size()) + " columns (the file has " +
                                 std::to_string(had.size()) + "; column " + std::to_string(k + 1) + " is " +
                                 name(had, k) + " there and " + name(want, k) +
                                 " here); restart it with the version and case that wrote it, or use a new --out");
      }
      write_header = false;
    }
  }
  out_.open(path_, mode == Mode::append ? std::ios::app : std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot open '" + path_.string() + "' for writing");
  if (write_header) {
    out_ << header() << '\n';
    out_.flush();
  }
}

std::string CsvHistory::header() const {
  std::string h;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (i) h += ',';
    h += csv_field(columns_[i]);
  }
  return h;
}

void CsvHistory::row(const std::vector<double>& values) {
  if (values.size() != columns_.size())
    throw std::invalid_argument("history row for '" + path_.string() + "': expected " +
                                std::to_string(columns_.size()) + " values, got " +
                                std::to_string(values.size()));
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    line += format_number(values[i], 12);
  }
  out_ << line << '\n';
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write '" + path_.string() + "'");
}

void truncate_history(const std::filesystem::path& file, int step) {
  std::ifstream in(file);
  if (!in) return;
  std::string line, kept;
  std::getline(in, line);
  kept = line + "\n";
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (std::stoi(line.substr(0, line.find(','))) <= step) kept += line + "\n";
  }
  in.close();
  std::ofstream(file, std::ios::trunc) << kept;
}

}  // namespace valvefsi::io
