#include "apps/checkpoint.hpp"

#include "mesh/binary_io.hpp"

#include <cstdint>
#include <fstream>
#include <stdexcept>
#include <string>

namespace valvefsi::app {
namespace {
// Version 03 appends the backtracking counters and the step control's regrowth state; a
// version-02 file reads with their defaults.
constexpr char kMagic[8] = {'V', 'F', 'S', 'I', 'C', 'K', '0', '3'};
constexpr char kMagic02[8] = {'V', 'F', 'S', 'I', 'C', 'K', '0', '2'};

using binary_io::get;
using binary_io::get_array;
using binary_io::put;
using binary_io::put_array;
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
    put_array(o, c.x);
    put_array(o, c.x_previous);
    const std::int64_t nf = c.field_files.size();
    put(o, nf);
    for (const auto& [t, name] : c.field_files) put(o, t), put_array(o, name);
    put_array(o, c.extra);
    put(o, c.newton_backtracks), put(o, c.fresh_retries), put(o, c.regrow_wait), put(o, c.regrown);
    if (!o) throw std::runtime_error(tmp.string() + ": writing the checkpoint failed");
  }
  std::filesystem::rename(tmp, file);
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  std::ifstream i(file, std::ios::binary);
  if (!i) throw std::runtime_error(file.string() + ": no checkpoint to restart from");
  char magic[8];
  i.read(magic, sizeof magic);
  const bool v03 = i && std::equal(magic, magic + 8, kMagic);
  if (!v03 && !(i && std::equal(magic, magic + 8, kMagic02)))
    throw std::runtime_error(file.string() + ": not a ValveFSI checkpoint");
  Checkpoint c;
  try {
    get(i, c.step), get(i, c.time), get(i, c.dt), get(i, c.dt_previous), get(i, c.successes_since_cut);
    get(i, c.mesh_fingerprint), get(i, c.newton_iterations), get(i, c.factorizations), get(i, c.step_cuts);
    get(i, c.wall_seconds);
    get_array(i, c.x);
    get_array(i, c.x_previous);
    std::int64_t nf = 0;
    get(i, nf);
    if (nf < 0 || nf > 10000000) throw std::runtime_error("bad size");
    for (std::int64_t k = 0; k < nf && i; ++k) {
      double t = 0;
      std::string name;
      get(i, t), get_array(i, name, 4096);
      c.field_files.emplace_back(t, name);
    }
    get_array(i, c.extra);
    if (v03) get(i, c.newton_backtracks), get(i, c.fresh_retries), get(i, c.regrow_wait), get(i, c.regrown);
  } catch (const std::exception&) {
    throw std::runtime_error(file.string() + ": checkpoint is corrupt");
  }
  if (!i) throw std::runtime_error(file.string() + ": checkpoint is truncated");
  return c;
}

std::filesystem::path checkpoint_mesh_file(const std::filesystem::path& dir, int remeshes) {
  return dir / ("checkpoint_mesh_" + std::to_string(remeshes) + ".bin");
}

void write_run_checkpoint(const std::filesystem::path& dir, const Checkpoint& c, int remeshes, bool& mesh_saved,
                          const std::function<void(const std::filesystem::path&)>& save_mesh) {
  if (!mesh_saved) save_mesh(checkpoint_mesh_file(dir, remeshes)), mesh_saved = true;
  write_checkpoint(dir / "checkpoint.bin", c);
  for (int r = 0; r < remeshes; ++r) std::filesystem::remove(checkpoint_mesh_file(dir, r));
}

}  // namespace valvefsi::app
