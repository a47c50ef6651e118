#pragma once
// ParaView output of one time step: an ASCII .vtu UnstructuredGrid of P2 triangles or P2
// tetrahedra.
//
// Triangles are VTK_QUADRATIC_TRIANGLE (type 22). VTK numbers that cell's points as corners
// 0,1,2 then the mid points of edges 0-1, 1-2, 2-0, which is exactly the Gmsh order the Mesh
// uses, so the connectivity is written unpermuted; points are 3D with z = 0. Tetrahedra are
// VTK_QUADRATIC_TETRA (type 24), whose mid nodes of the edges 1-3 and 2-3 come in the other
// order than Gmsh's. Numbers are written with 17 significant digits, so they read back bit-exact.

#include "mesh/mesh.hpp"
#include "mesh/tet_mesh.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace valvefsi::io {

// Values at every mesh node, node-major: node i, component c at values[i*components + c].
// components is 1 (scalar) or the mesh's dimension (a vector; in 2D written with z = 0).
struct NodalField {
  std::string name;
  int components = 1;
  std::vector<double> values;
};

// One value per cell (e.g. "cell_quality").
struct CellField {
  std::string name;
  std::vector<double> values;
};

// Writes the file atomically. Throws std::invalid_argument naming the field if a size or
// component count is wrong, std::runtime_error naming the file if it cannot be written.
void write_vtu(const std::filesystem::path& path, const mesh::Mesh& mesh,
               const std::vector<NodalField>& point_fields,
               const std::vector<CellField>& cell_fields = {});

void write_vtu(const std::filesystem::path& path, const mesh::TetMesh& mesh, const std::vector<NodalField>& point_fields,
               const std::vector<CellField>& cell_fields = {});

// The VTU document as text (what write_vtu writes).
std::string vtu_text(const mesh::Mesh& mesh, const std::vector<NodalField>& point_fields,
                     const std::vector<CellField>& cell_fields = {});
std::string vtu_text(const mesh::TetMesh& mesh, const std::vector<NodalField>& point_fields,
                     const std::vector<CellField>& cell_fields = {});

// For a P1 field (pressure) given at all nodes: returns the values with every mid-edge node
// set to the mean of its edge's two vertices; vertex values are kept. Size must be num_nodes.
std::vector<double> interpolate_vertex_field_to_mid_nodes(const mesh::Mesh& mesh,
                                                          std::vector<double> values_at_nodes);
std::vector<double> interpolate_vertex_field_to_mid_nodes(const mesh::TetMesh& mesh, std::vector<double> values_at_nodes);

}  // namespace valvefsi::io
