#pragma once
// Structured P2 triangulations of a rectangle, for verification without Gmsh.
// Each of the n×m squares is split along alternating diagonals; mid nodes are straight.
// Boundary groups: "bottom", "right", "top", "left".

#include "mesh/mesh.hpp"

#include <cmath>
#include <map>
#include <utility>

namespace valvefsi::testsupport {

inline mesh::Mesh rectangle_mesh(int n, int m, double x0 = 0, double y0 = 0, double x1 = 1,
                                 double y1 = 1, double perturb = 0.0) {
  mesh::Mesh M;
  // Node grid of (2n+1)×(2m+1) points; vertices at even indices.
  auto id = [&](int i, int j) { return j * (2 * n + 1) + i; };
  for (int j = 0; j <= 2 * m; ++j)
    for (int i = 0; i <= 2 * n; ++i) {
      double x = x0 + (x1 - x0) * i / (2.0 * n), y = y0 + (y1 - y0) * j / (2.0 * m);
      // Smooth interior distortion keeps cells curved-free but non-uniform.
      if (perturb != 0 && i > 0 && i < 2 * n && j > 0 && j < 2 * m) {
        const double sx = (x - x0) / (x1 - x0), sy = (y - y0) / (y1 - y0);
        x += perturb * (x1 - x0) * std::sin(2 * M_PI * sx) * std::sin(M_PI * sy) / n;
        y += perturb * (y1 - y0) * std::sin(M_PI * sx) * std::sin(2 * M_PI * sy) / m;
      }
      M.nodes.emplace_back(x, y);
    }
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = id(2 * i, 2 * j), b = id(2 * i + 2, 2 * j), c = id(2 * i + 2, 2 * j + 2),
                d = id(2 * i, 2 * j + 2), ab = id(2 * i + 1, 2 * j), bc = id(2 * i + 2, 2 * j + 1),
                cd = id(2 * i + 1, 2 * j + 2), da = id(2 * i, 2 * j + 1), mid = id(2 * i + 1, 2 * j + 1);
      if ((i + j) % 2 == 0) {  // diagonal a-c
        M.cells.push_back({a, b, c, ab, bc, mid});
        M.cells.push_back({a, c, d, mid, cd, da});
      } else {  // diagonal b-d
        M.cells.push_back({a, b, d, ab, mid, da});
        M.cells.push_back({b, c, d, bc, cd, mid});
      }
    }
  M.group_tags = {{"bottom", 1}, {"right", 2}, {"top", 3}, {"left", 4}};
  for (int i = 0; i < n; ++i) {
    M.facets.push_back({id(2 * i, 0), id(2 * i + 2, 0), id(2 * i + 1, 0)});
    M.facet_group.push_back(1);
    M.facets.push_back({id(2 * i + 2, 2 * m), id(2 * i, 2 * m), id(2 * i + 1, 2 * m)});
    M.facet_group.push_back(3);
  }
  for (int j = 0; j < m; ++j) {
    M.facets.push_back({id(2 * n, 2 * j), id(2 * n, 2 * j + 2), id(2 * n, 2 * j + 1)});
    M.facet_group.push_back(2);
    M.facets.push_back({id(0, 2 * j + 2), id(0, 2 * j), id(0, 2 * j + 1)});
    M.facet_group.push_back(4);
  }
  return M;
}

}  // namespace valvefsi::testsupport
