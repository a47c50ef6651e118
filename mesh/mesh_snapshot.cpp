#include "mesh/mesh_snapshot.hpp"

#include <cstdint>
#include <fstream>
#include <stdexcept>

namespace valvefsi::mesh {
namespace {
constexpr char kMagic[8] = {'V', 'F', 'S', 'I', 'M', 'S', 'H', '1'};

template <class T>
void put(std::ofstream& o, const T& v) {
  o.write(reinterpret_cast<const char*>(&v), sizeof v);
}
template <class T>
void get(std::ifstream& i, T& v) {
  i.read(reinterpret_cast<char*>(&v), sizeof v);
}
template <class T>
void put_array(std::ofstream& o, const std::vector<T>& v) {
  put(o, std::int64_t(v.size()));
  o.write(reinterpret_cast<const char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
}
template <class T>
void get_array(std::ifstream& i, std::vector<T>& v) {
  std::int64_t n = -1;
  get(i, n);
  if (!i || n < 0 || n > (1LL << 31)) throw std::runtime_error("bad size");
  v.resize(std::size_t(n));
  i.read(reinterpret_cast<char*>(v.data()), std::streamsize(v.size() * sizeof(T)));
}
}  // namespace

void write_mesh_snapshot(const std::filesystem::path& file, const Mesh& m) {
  const auto tmp = std::filesystem::path(file.string() + ".tmp");
  {
    std::ofstream o(tmp, std::ios::binary | std::ios::trunc);
    if (!o) throw std::runtime_error(tmp.string() + ": cannot write the mesh snapshot");
    o.write(kMagic, sizeof kMagic);
    put_array(o, m.nodes);
    put_array(o, m.cells);
    put_array(o, m.facets);
    put_array(o, m.facet_group);
    put(o, std::int64_t(m.group_tags.size()));
    for (const auto& [name, tag] : m.group_tags) {
      put(o, std::int64_t(name.size()));
      o.write(name.data(), std::streamsize(name.size()));
      put(o, tag);
    }
    if (!o) throw std::runtime_error(tmp.string() + ": writing the mesh snapshot failed");
  }
  std::filesystem::rename(tmp, file);
}

Mesh read_mesh_snapshot(const std::filesystem::path& file) {
  std::ifstream i(file, std::ios::binary);
  if (!i) throw std::runtime_error(file.string() + ": mesh snapshot not found");
  char magic[8];
  i.read(magic, sizeof magic);
  if (!i || !std::equal(magic, magic + 8, kMagic)) throw std::runtime_error(file.string() + ": not a ValveFSI mesh snapshot");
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
      std::int64_t len = -1;
      get(i, len);
      if (!i || len < 0 || len > 4096) throw std::runtime_error("bad size");
      std::string name(std::size_t(len), ' ');
      i.read(name.data(), len);
      int tag = 0;
      get(i, tag);
      m.group_tags[name] = tag;
    }
  } catch (const std::exception&) {
    throw std::runtime_error(file.string() + ": mesh snapshot is corrupt");
  }
  if (!i) throw std::runtime_error(file.string() + ": mesh snapshot is truncated");
  if (m.facet_group.size() != m.facets.size()) throw std::runtime_error(file.string() + ": mesh snapshot is corrupt");
  for (const auto& c : m.cells)
    for (int n : c)
      if (n < 0 || n >= m.num_nodes()) throw std::runtime_error(file.string() + ": mesh snapshot is corrupt");
  return m;
}

}  // namespace valvefsi::mesh
