#include "apps/io/vtu_writer.hpp"

#include "apps/io/atomic_file.hpp"
#include "apps/io/number_format.hpp"
#include "apps/io/xml_escape.hpp"
#include "fem/lagrange_tetrahedron.hpp"

#include <array>
#include <sstream>
#include <stdexcept>

namespace valvefsi::io {
namespace {

constexpr int digits = 17;

// What differs between the 2D and the 3D mesh in VTK's terms.
template <class M>
struct VtkCell;
template <>
struct VtkCell<mesh::Mesh> {
  static constexpr int type = 22;  // VTK_QUADRATIC_TRIANGLE: Gmsh's order
  static constexpr std::array<int, 6> order = {0, 1, 2, 3, 4, 5};
};
template <>
struct VtkCell<mesh::TetMesh> {
  static constexpr int type = 24;  // VTK_QUADRATIC_TETRA: its last two mid nodes are Gmsh's swapped
  static constexpr std::array<int, 10> order = {0, 1, 2, 3, 4, 5, 6, 7, 9, 8};
};

template <class M>
void check_fields(const M& mesh, const std::vector<NodalField>& point_fields,
                  const std::vector<CellField>& cell_fields) {
  const auto n = static_cast<std::size_t>(mesh.num_nodes());
  for (const auto& f : point_fields) {
    if (f.components != 1 && f.components != M::dim)
      throw std::invalid_argument("vtu field '" + f.name + "': components must be 1 or " + std::to_string(M::dim) +
                                  ", got " + std::to_string(f.components));
    if (f.values.size() != n * static_cast<std::size_t>(f.components))
      throw std::invalid_argument("vtu field '" + f.name + "': expected " +
                                  std::to_string(n * f.components) + " values, got " +
                                  std::to_string(f.values.size()));
  }
  for (const auto& f : cell_fields)
    if (f.values.size() != mesh.cells.size())
      throw std::invalid_argument("vtu cell field '" + f.name + "': expected " +
                                  std::to_string(mesh.cells.size()) + " values, got " +
                                  std::to_string(f.values.size()));
}

template <class M>
std::string vtu_text_of(const M& mesh, const std::vector<NodalField>& point_fields,
                        const std::vector<CellField>& cell_fields) {
  check_fields(mesh, point_fields, cell_fields);
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n"
    << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
       "header_type=\"UInt64\">\n"
    << "  <UnstructuredGrid>\n"
    << "    <Piece NumberOfPoints=\"" << mesh.num_nodes() << "\" NumberOfCells=\""
    << mesh.num_cells() << "\">\n";

  o << "      <PointData>\n";
  for (const auto& f : point_fields) {
    const int nc = f.components == 1 ? 1 : 3;
    o << "        <DataArray type=\"Float64\" Name=\"" << xml_escape(f.name)
      << "\" NumberOfComponents=\"" << nc << "\" format=\"ascii\">\n";
    for (int i = 0; i < mesh.num_nodes(); ++i) {
      o << "         ";
      for (int c = 0; c < f.components; ++c)
        o << ' ' << format_number(f.values[static_cast<std::size_t>(i) * f.components + c], digits);
      if (f.components == 2) o << " 0";  // a 2D vector, z = 0
      o << '\n';
    }
    o << "        </DataArray>\n";
  }
  o << "      </PointData>\n";

  o << "      <CellData>\n";
  for (const auto& f : cell_fields) {
    o << "        <DataArray type=\"Float64\" Name=\"" << xml_escape(f.name)
      << "\" NumberOfComponents=\"1\" format=\"ascii\">\n";
    for (double v : f.values) o << "          " << format_number(v, digits) << '\n';
    o << "        </DataArray>\n";
  }
  o << "      </CellData>\n";

  o << "      <Points>\n"
    << "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" "
       "format=\"ascii\">\n";
  for (const auto& x : mesh.nodes) {
    o << "          " << format_number(x[0], digits) << ' ' << format_number(x[1], digits) << ' '
      << (M::dim == 3 ? format_number(x[2], digits) : std::string("0")) << '\n';
  }
  o << "        </DataArray>\n"
    << "      </Points>\n";

  o << "      <Cells>\n"
    << "        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (const auto& cell : mesh.cells) {
    o << "         ";
    for (int k : VtkCell<M>::order) o << ' ' << cell[k];
    o << '\n';
  }
  o << "        </DataArray>\n"
    << "        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (int c = 0; c < mesh.num_cells(); ++c)
    o << "          " << static_cast<long long>(c + 1) * M::nodes_per_cell << '\n';
  o << "        </DataArray>\n"
    << "        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (int c = 0; c < mesh.num_cells(); ++c) o << "          " << VtkCell<M>::type << '\n';
  o << "        </DataArray>\n"
    << "      </Cells>\n"
    << "    </Piece>\n"
    << "  </UnstructuredGrid>\n"
    << "</VTKFile>\n";
  return o.str();
}

}  // namespace

std::string vtu_text(const mesh::Mesh& mesh, const std::vector<NodalField>& point_fields,
                     const std::vector<CellField>& cell_fields) {
  return vtu_text_of(mesh, point_fields, cell_fields);
}

std::string vtu_text(const mesh::TetMesh& mesh, const std::vector<NodalField>& point_fields,
                     const std::vector<CellField>& cell_fields) {
  return vtu_text_of(mesh, point_fields, cell_fields);
}

void write_vtu(const std::filesystem::path& path, const mesh::Mesh& mesh,
               const std::vector<NodalField>& point_fields,
               const std::vector<CellField>& cell_fields) {
  write_file_atomically(path, vtu_text(mesh, point_fields, cell_fields));
}

void write_vtu(const std::filesystem::path& path, const mesh::TetMesh& mesh, const std::vector<NodalField>& point_fields,
               const std::vector<CellField>& cell_fields) {
  write_file_atomically(path, vtu_text(mesh, point_fields, cell_fields));
}

std::vector<double> interpolate_vertex_field_to_mid_nodes(const mesh::Mesh& mesh,
                                                          std::vector<double> values_at_nodes) {
  if (values_at_nodes.size() != static_cast<std::size_t>(mesh.num_nodes()))
    throw std::invalid_argument("interpolate_vertex_field_to_mid_nodes: expected " +
                                std::to_string(mesh.num_nodes()) + " values, got " +
                                std::to_string(values_at_nodes.size()));
  // Mid node 3+k lies on the edge from vertex k to vertex (k+1)%3.
  for (const auto& cell : mesh.cells)
    for (int k = 0; k < 3; ++k)
      values_at_nodes[cell[3 + k]] =
          0.5 * (values_at_nodes[cell[k]] + values_at_nodes[cell[(k + 1) % 3]]);
  return values_at_nodes;
}

std::vector<double> interpolate_vertex_field_to_mid_nodes(const mesh::TetMesh& mesh, std::vector<double> values_at_nodes) {
  if (values_at_nodes.size() != static_cast<std::size_t>(mesh.num_nodes()))
    throw std::invalid_argument("interpolate_vertex_field_to_mid_nodes: expected " + std::to_string(mesh.num_nodes()) +
                                " values, got " + std::to_string(values_at_nodes.size()));
  for (const auto& cell : mesh.cells)
    for (int e = 0; e < 6; ++e) {
      const auto& [i, j] = fem::P2Tetrahedron::kEdges[e];
      values_at_nodes[cell[4 + e]] = 0.5 * (values_at_nodes[cell[i]] + values_at_nodes[cell[j]]);
    }
  return values_at_nodes;
}

}  // namespace valvefsi::io
