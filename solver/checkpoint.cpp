#include "solver/checkpoint.hpp"

#include "mesh/binary_io.hpp"

#include <algorithm>
#include <fstream>

namespace valvefsi::solver {
namespace {
constexpr char kMagic[8] = {'V', 'F', 'S', 'I', 'C', 'K', '0', '4'};
constexpr char kOldMagic[6] = {'V', 'F', 'S', 'I', 'C', 'K'};
constexpr std::int64_t kMaxLength = std::int64_t(1) << 36;

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

template <class T>
void put(std::ostream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
bool get(std::istream& i, T& v) {
  return bool(i.read(reinterpret_cast<char*>(&v), sizeof v));
}
}  // namespace

SectionWriter& SectionWriter::put(const std::string& s) {
  raw(std::int64_t(s.size()));
  out_.write(s.data(), std::streamsize(s.size()));
  return *this;
}
SectionWriter& SectionWriter::put(const Eigen::VectorXd& v) {
  raw(std::int64_t(v.size()));
  out_.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(double)));
  return *this;
}
SectionWriter& SectionWriter::put(const std::vector<double>& v) {
  return put(Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v.data(), Eigen::Index(v.size()))));
}
SectionWriter& SectionWriter::put(const std::vector<Eigen::VectorXd>& rows) {
  raw(std::int64_t(rows.size()));
  for (const auto& r : rows) put(r);
  return *this;
}

void SectionReader::corrupt(const std::string& what) const {
  throw CheckpointError(where_ + " is corrupt" + (what.empty() ? "" : " (" + what + ")"));
}
double SectionReader::real() {
  double v = 0;
  if (!get(in_, v)) corrupt("it ends early");
  return v;
}
std::int64_t SectionReader::integer() {
  std::int64_t v = 0;
  if (!get(in_, v)) corrupt("it ends early");
  return v;
}
// A length is checked against the bytes left in the section before anything is allocated for
// it: a damaged one must not ask for gigabytes.
std::int64_t SectionReader::length(std::int64_t max, std::int64_t item_bytes) {
  const std::int64_t n = integer();
  if (n < 0 || n > max || n > binary_io::remaining(in_) / item_bytes)
    corrupt("a length of " + std::to_string(n));
  return n;
}
std::string SectionReader::text() {
  std::string s(std::size_t(length(1 << 20, 1)), '\0');
  if (!in_.read(s.data(), std::streamsize(s.size()))) corrupt("it ends early");
  return s;
}
Eigen::VectorXd SectionReader::vector() {
  Eigen::VectorXd v(length(kMaxLength / 8, sizeof(double)));
  if (!in_.read(reinterpret_cast<char*>(v.data()), std::streamsize(v.size() * sizeof(double)))) corrupt("it ends early");
  return v;
}
std::vector<double> SectionReader::reals() {
  const Eigen::VectorXd v = vector();
  return {v.data(), v.data() + v.size()};
}
std::vector<Eigen::VectorXd> SectionReader::rows() {
  std::vector<Eigen::VectorXd> r(std::size_t(length(kMaxLength / 8, sizeof(std::int64_t))));  // a row's length
  for (auto& row : r) row = vector();
  return r;
}
void SectionReader::finish() {
  if (in_.peek() != std::char_traits<char>::eof()) corrupt("it is longer than this version writes");
}

SectionWriter& CheckpointWriter::section(const std::string& name, int version) {
  for (const auto& [n, v] : names_)
    if (n == name) throw std::logic_error("checkpoint section '" + name + "' written twice");
  names_.emplace_back(name, version);
  sections_.push_back(std::make_unique<SectionWriter>());
  return *sections_.back();
}

void CheckpointWriter::write(const std::filesystem::path& file) const {
  const auto tmp = std::filesystem::path(file.string() + ".tmp");
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    if (!o) throw CheckpointError(tmp.string() + ": cannot write the checkpoint");
    o.write(kMagic, sizeof kMagic);
    put(o, std::int64_t(names_.size()));
    for (std::size_t k = 0; k < names_.size(); ++k) {
      const std::string bytes = sections_[k]->bytes();
      put(o, std::int64_t(names_[k].first.size()));
      o.write(names_[k].first.data(), std::streamsize(names_[k].first.size()));
      put(o, std::int64_t(names_[k].second));
      put(o, std::int64_t(bytes.size()));
      o.write(bytes.data(), std::streamsize(bytes.size()));
      put(o, fnv1a(bytes));
    }
    if (!o) throw CheckpointError(tmp.string() + ": writing the checkpoint failed");
  }
  std::filesystem::rename(tmp, file);
}

CheckpointReader::CheckpointReader(std::filesystem::path file) : file_(std::move(file)) {
  const std::string f = file_.string();
  std::ifstream i(file_, std::ios::binary);
  if (!i) throw CheckpointError(f + ": no checkpoint to restart from");
  char magic[8];
  if (!i.read(magic, sizeof magic)) throw CheckpointError(f + ": not a ValveFSI checkpoint");
  if (!std::equal(magic, magic + 8, kMagic)) {
    if (std::equal(kOldMagic, kOldMagic + 6, magic))
      throw CheckpointError(f + ": a version-" + std::string(magic + 6, 2) +
                            " checkpoint, from before the one time stepper; this version reads version 04: "
                            "run the case again without --restart");
    throw CheckpointError(f + ": not a ValveFSI checkpoint");
  }
  auto truncated = [&] { return CheckpointError(f + ": checkpoint is truncated"); };
  std::int64_t count = 0;
  if (!get(i, count) || count < 0 || count > 10000) throw CheckpointError(f + ": checkpoint is corrupt");
  for (std::int64_t k = 0; k < count; ++k) {
    std::int64_t name_length = 0, version = 0, size = 0;
    if (!get(i, name_length) || name_length < 0 || name_length > 256) throw truncated();
    std::string name(std::size_t(name_length), '\0');
    if (!i.read(name.data(), name_length) || !get(i, version) || !get(i, size)) throw truncated();
    if (size < 0 || size > kMaxLength) throw CheckpointError(f + ": checkpoint is corrupt");
    if (size > binary_io::remaining(i)) throw truncated();  // before allocating it
    std::string bytes(std::size_t(size), '\0');
    std::uint64_t sum = 0;
    if (!i.read(bytes.data(), std::streamsize(size)) || !get(i, sum)) throw truncated();
    if (sum != fnv1a(bytes)) throw CheckpointError(f + ": checkpoint section '" + name + "' is corrupt (checksum)");
    sections_[name] = {int(version), std::move(bytes)};
  }
}

SectionReader CheckpointReader::section(const std::string& name, int version) const {
  const auto it = sections_.find(name);
  if (it == sections_.end())
    throw CheckpointError(file_.string() + ": checkpoint has no section '" + name + "' (written by another kind of run)");
  if (it->second.first != version)
    throw CheckpointError(file_.string() + ": checkpoint section '" + name + "' is version " +
                          std::to_string(it->second.first) + ", this version reads " + std::to_string(version));
  return SectionReader(it->second.second, file_.string() + ": checkpoint section '" + name + "'");
}

}  // namespace valvefsi::solver
