#include "mesh/mesh_snapshot.hpp"

#include "mesh/binary_io.hpp"

#include <algorithm>
#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace valvefsi::mesh {
namespace {
constexpr char kMagic[8] = {'V', 'F', 'S', 'I', 'M', 'S', 'H', '1'};

using binary_io::get;
using binary_io::get_array;
using binary_io::put;
using binary_io::put_array;
}  // namespace

void write_mesh(std::ostream& o, const Mesh& m) {
  o.write(kMagic, sizeof kMagic);
  put_array(o, m.nodes);
  put_array(o, m.cells);
  put_array(o, m.facets);
  put_array(o, m.facet_group);
  put(o, std::int64_t(m.group_tags.size()));
  for (const auto& [name, tag] : m.group_tags) put_array(o, name), put(o, tag);
}

Mesh read_mesh(std::istream& i, const std::string& what) {
  char magic[8];
  i.read(magic, sizeof magic);
  if (!i || !std::equal(magic, magic + 8, kMagic)) throw std::runtime_error(what + ": not a ValveFSI mesh snapshot");
  Mesh m;
  try {
    get_array(i, m.nodes);
    get_array(i, m.cells);
    get_array(i, m.facets);
    get_array(i, m.facet_group);
    std::int64_t groups = -1;
    get(i, groups);
    if (!i || groups < 0 || groups > 100000) throw std::runtime_error("bad size");
    for (std::int64_t g = 0; g < groups; ++g) {
      std::string name;
      get_array(i, name, 4096);
      int tag = 0;
      get(i, tag);
      m.group_tags[name] = tag;
    }
  } catch (const std::exception&) {
    throw std::runtime_error(what + ": mesh snapshot is corrupt");
  }
  if (!i) throw std::runtime_error(what + ": mesh snapshot is truncated");
  if (m.facet_group.size() != m.facets.size()) throw std::runtime_error(what + ": mesh snapshot is corrupt");
  auto in_range = [&](const auto& nodes) {
    return std::all_of(nodes.begin(), nodes.end(), [&](int n) { return n >= 0 && n < m.num_nodes(); });
  };
  if (!std::all_of(m.cells.begin(), m.cells.end(), in_range) || !std::all_of(m.facets.begin(), m.facets.end(), in_range))
    throw std::runtime_error(what + ": mesh snapshot is corrupt");
  return m;
}

void write_mesh_snapshot(const std::filesystem::path& file, const Mesh& m) {
  const auto tmp = std::filesystem::path(file.string() + ".tmp");
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    if (!o) throw std::runtime_error(tmp.string() + ": cannot write the mesh snapshot");
    write_mesh(o, m);
    if (!o) throw std::runtime_error(tmp.string() + ": writing the mesh snapshot failed");
  }
  std::filesystem::rename(tmp, file);
}

Mesh read_mesh_snapshot(const std::filesystem::path& file) {
  std::ifstream i(file, std::ios::binary);
  if (!i) throw std::runtime_error(file.string() + ": mesh snapshot not found");
  return read_mesh(i, file.string());
}

}  // namespace valvefsi::mesh
