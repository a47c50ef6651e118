#include "apps/checkpoint.hpp"

#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace valvefsi::app {
namespace {
constexpr char kMagic[8] = {'V', 'F', 'S', 'I', 'C', 'K', '0', '2'};

template <class T>
void put(std::ofstream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
void get(std::ifstream& i, T& v) {
  i.read(reinterpret_cast<char*>(&v), sizeof v);
}
void put_vector(std::ofstream& o, const Eigen::VectorXd& v) {
  const std::int64_t n = v.size();
  put(o, n);
  o.write(reinterpret_cast<const char*>(v.data()), n * sizeof(double));
}
void get_vector(std::ifstream& i, Eigen::VectorXd& v) {
  std::int64_t n = 0;
  get(i, n);
  if (n < 0 || n > (1LL << 32)) throw std::runtime_error("bad vector size");
  v.resize(n);
  i.read(reinterpret_cast<char*>(v.data()), n * sizeof(double));
}
}  // namespace

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c) {
  const auto tmp = std::filesystem::path(file.string() + ".tmp");
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    if (!o) throw std::runtime_error(tmp.string() + ": cannot write checkpoint");
    o.write(kMagic, sizeof kMagic);
    put(o, c.step), put(o, c.time), put(o, c.dt), put(o, c.dt_previous), put(o, c.successes_since_cut);
    put(o, c.mesh_fingerprint), put(o, c.newton_iterations), put(o, c.factorizations), put(o, c.step_cuts);
    put(o, c.wall_seconds);
    put_vector(o, c.x);
    put_vector(o, c.x_previous);
    const std::int64_t nf = c.field_files.size();
    put(o, nf);
    for (const auto& [t, name] : c.field_files) {
      put(o, t);
      const std::int64_t len = name.size();
      put(o, len);
      o.write(name.data(), len);
    }
    const std::int64_t ne = c.extra.size();
    put(o, ne);
    o.write(reinterpret_cast<const char*>(c.extra.data()), ne * sizeof(double));
    if (!o) throw std::runtime_error(tmp.string() + ": writing the checkpoint failed");
  }
  std::filesystem::rename(tmp, file);
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  std::ifstream i(file, std::ios::binary);
  if (!i) throw std::runtime_error(file.string() + ": no checkpoint to restart from");
  char magic[8];
  i.read(magic, sizeof magic);
  if (!i || !std::equal(magic, magic + 8, kMagic)) throw std::runtime_error(file.string() + ": not a ValveFSI checkpoint");
  Checkpoint c;
  try {
    get(i, c.step), get(i, c.time), get(i, c.dt), get(i, c.dt_previous), get(i, c.successes_since_cut);
    get(i, c.mesh_fingerprint), get(i, c.newton_iterations), get(i, c.factorizations), get(i, c.step_cuts);
    get(i, c.wall_seconds);
    get_vector(i, c.x);
    get_vector(i, c.x_previous);
    std::int64_t nf = 0;
    get(i, nf);
    for (std::int64_t k = 0; k < nf && i; ++k) {
      double t;
      std::int64_t len;
      get(i, t), get(i, len);
      std::string name(len, ' ');
      i.read(name.data(), len);
      c.field_files.emplace_back(t, name);
    }
    std::int64_t ne = 0;
    get(i, ne);
    if (ne < 0 || ne > (1LL << 32)) throw std::runtime_error("bad size");
    c.extra.resize(ne);
    i.read(reinterpret_cast<char*>(c.extra.data()), ne * sizeof(double));
  } catch (const std::exception&) {
    throw std::runtime_error(file.string() + ": checkpoint is corrupt");
  }
  if (!i) throw std::runtime_error(file.string() + ": checkpoint is truncated");
  return c;
}

}  // namespace valvefsi::app
