#include "mesh/mesh_validation.hpp"

#include <gmsh.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <utility>
#include <vector>

namespace valvefsi::mesh {
namespace {

using Eigen::Vector2d;
constexpr int kEdge[3][2] = {{0, 1}, {1, 2}, {2, 0}};

std::string point(const Vector2d& x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.6g, %.6g)", x.x(), x.y());
  return buf;
}

std::string triangle(const Mesh& m, int c) {
  const auto& v = m.cells[c];
  return "cell " + std::to_string(c) + " " + point(m.nodes[v[0]]) + " " + point(m.nodes[v[1]]) + " " +
         point(m.nodes[v[2]]);
}

std::string edge(const Mesh& m, int a, int b) { return point(m.nodes[a]) + "-" + point(m.nodes[b]); }

[[noreturn]] void fail(const std::string& what, const std::string& reason) {
  throw std::runtime_error(what + ": " + reason);
}

void check_no_duplicates(const Mesh& m, const std::string& what) {
  std::map<std::array<int, 3>, int> seen;
  for (int c = 0; c < m.num_cells(); ++c) {
    std::array<int, 3> v = {m.cells[c][0], m.cells[c][1], m.cells[c][2]};
    std::sort(v.begin(), v.end());
    const auto [it, fresh] = seen.emplace(v, c);
    if (!fresh) fail(what, triangle(m, c) + " duplicates cell " + std::to_string(it->second));
  }
}

// The cells on each edge (vertex pair, smaller first), and whether each runs it forwards.
struct EdgeUse {
  std::vector<std::pair<int, bool>> cells;
};
using Edges = std::map<std::pair<int, int>, EdgeUse>;

Edges edges_of(const Mesh& m) {
  Edges edges;
  for (int c = 0; c < m.num_cells(); ++c)
    for (const auto& e : kEdge) {
      const int a = m.cells[c][e[0]], b = m.cells[c][e[1]];
      edges[{std::min(a, b), std::max(a, b)}].cells.push_back({c, a < b});
    }
  return edges;
}

void check_two_sides(const Mesh& m, const Edges& edges, const std::string& what) {
  for (const auto& [ab, use] : edges) {
    const auto& u = use.cells;
    if (u.size() > 2)
      fail(what, "edge " + edge(m, ab.first, ab.second) + " is shared by " + std::to_string(u.size()) +
                     " cells (" + std::to_string(u[0].first) + ", " + std::to_string(u[1].first) + ", " +
                     std::to_string(u[2].first) + "): cells overlap");
    if (u.size() == 2 && u[0].second == u[1].second)
      fail(what, triangle(m, u[0].first) + " and " + triangle(m, u[1].first) +
                     " lie on the same side of their common edge " + edge(m, ab.first, ab.second) +
                     ": the mesh is tangled or folded, its cells overlap");
  }
}

// The boundary edges, as their cells run them (so the domain is on their left).
std::vector<std::pair<int, int>> boundary_edges(const Edges& edges) {
  std::vector<std::pair<int, int>> out;
  for (const auto& [ab, use] : edges)
    if (use.cells.size() == 1) out.push_back(use.cells[0].second ? ab : std::pair{ab.second, ab.first});
  return out;
}

void check_named_and_closed(const Mesh& m, const Edges& edges, const std::vector<std::pair<int, int>>& boundary,
                            const std::string& what) {
  std::map<std::pair<int, int>, bool> named;
  for (const auto& f : m.facets) named[{std::min(f[0], f[1]), std::max(f[0], f[1])}] = true;
  std::map<int, int> degree;
  for (const auto& [a, b] : boundary) {
    const auto key = std::pair{std::min(a, b), std::max(a, b)};
    if (!named.count(key))
      fail(what, "boundary edge " + edge(m, a, b) + " of " + triangle(m, edges.at(key).cells[0].first) +
                     " is in no physical group: a hole in the mesh, or a boundary left without a name");
    ++degree[a], ++degree[b];
  }
  for (const auto& [node, d] : degree)
    if (d != 2)
      fail(what, "the boundary touches itself at node " + point(m.nodes[node]) + " (" + std::to_string(d) +
                     " boundary edges meet there)");
}

double cross(const Vector2d& a, const Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Segments pq and rs cross or overlap (touching at a shared end point does not count).
bool intersect(const Vector2d& p, const Vector2d& q, const Vector2d& r, const Vector2d& s) {
  const Vector2d d1 = q - p, d2 = s - r;
  const double scale = std::max(d1.squaredNorm(), d2.squaredNorm()), eps = 1e-12 * scale;
  const double denom = cross(d1, d2);
  if (std::abs(denom) > eps) {
    const double t = cross(r - p, d2) / denom, u = cross(r - p, d1) / denom;
    return t > 1e-9 && t < 1 - 1e-9 && u > 1e-9 && u < 1 - 1e-9;
  }
  if (std::abs(cross(r - p, d1)) > eps) return false;  // parallel, apart
  const double len = d1.squaredNorm(), t0 = (r - p).dot(d1) / len, t1 = (s - p).dot(d1) / len;
  return std::max(t0, t1) > 1e-9 && std::min(t0, t1) < 1 - 1e-9;  // collinear: overlap beyond an end
}

// No two boundary edges cross: sorted by their smallest x, each is tested against those that
// start before it ends.
void check_simple(const Mesh& m, std::vector<std::pair<int, int>> boundary, const std::string& what) {
  const auto xmin = [&](const std::pair<int, int>& e) { return std::min(m.nodes[e.first].x(), m.nodes[e.second].x()); };
  std::sort(boundary.begin(), boundary.end(), [&](const auto& a, const auto& b) { return xmin(a) < xmin(b); });
  for (std::size_t i = 0; i < boundary.size(); ++i) {
    const auto [a, b] = boundary[i];
    const double xmax = std::max(m.nodes[a].x(), m.nodes[b].x());
    for (std::size_t j = i + 1; j < boundary.size() && xmin(boundary[j]) <= xmax; ++j) {
      const auto [c, d] = boundary[j];
      if (a == c || a == d || b == c || b == d) continue;  // neighbours along the boundary
      if (intersect(m.nodes[a], m.nodes[b], m.nodes[c], m.nodes[d]))
        fail(what, "boundary edges " + edge(m, a, b) + " and " + edge(m, c, d) +
                       " cross: the mesh overlaps itself");
    }
  }
}

}  // namespace

void check_mesh_topology(const Mesh& m, const std::string& what) {
  check_no_duplicates(m, what);
  const Edges edges = edges_of(m);
  check_two_sides(m, edges, what);
  const auto boundary = boundary_edges(edges);
  check_named_and_closed(m, edges, boundary, what);
  check_simple(m, boundary, what);
}

void check_no_volume_elements(const std::string& what) {
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types, 3);
  if (types.empty()) return;
  std::vector<std::size_t> tags, nodes;
  gmsh::model::mesh::getElementsByType(types[0], tags, nodes);
  std::string name;
  int dim = 0, order = 0, count = 0, primary = 0;
  std::vector<double> local;
  gmsh::model::mesh::getElementProperties(types[0], name, dim, order, count, local, primary);
  std::string where;
  for (int k = 0; k < count && !tags.empty(); ++k) {
    std::vector<double> x, param;
    char buf[96];
    try {  // a node the file never defines: Gmsh throws a std::string (a fuzzer's finding)
      gmsh::model::mesh::getNode(nodes[k], x, param);
      std::snprintf(buf, sizeof buf, "%s(%.6g, %.6g, %.6g)", k ? " " : "", x[0], x[1], x[2]);
    } catch (...) {
      std::snprintf(buf, sizeof buf, "%s%zu (not in the file)", k ? " " : "", nodes[k]);
    }
    where += buf;
  }
  fail(what, "element " + std::to_string(tags.empty() ? 0 : tags[0]) + " is a 3D " + name + " (nodes " + where +
                 "); a 2D case takes triangles (and their boundary lines) only");
}

}  // namespace valvefsi::mesh
