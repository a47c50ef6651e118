#include "physics/divergence_free_projection.hpp"

#include "fem/lagrange_triangle.hpp"
#include "fem/quadrature.hpp"
#include "mesh/galerkin_transfer.hpp"

#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <stdexcept>

namespace valvefsi::physics {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;
using Sparse = Eigen::SparseMatrix<double>;
using fem::P2Triangle;

// B_vj = ∫ ψ_v ∂u_j: the P1 pressures (numbered by `vertex`) against the velocity unknowns
// 2 node + component.
Sparse divergence_matrix(const mesh::Mesh& m, const std::vector<int>& vertex, int nv) {
  Triplets t;
  t.reserve(static_cast<std::size_t>(m.num_cells()) * 36);
  for (int c = 0; c < m.num_cells(); ++c) {
    Eigen::Matrix<double, 3, 12> Bc = Eigen::Matrix<double, 3, 12>::Zero();
    for (const auto& q : fem::triangle_rule(6)) {
      const auto G = P2Triangle::gradients(q.xi);
      const auto L = P2Triangle::vertex_values(q.xi);
      Eigen::Matrix2d J = Eigen::Matrix2d::Zero();  // ∂x/∂ξ
      for (int a = 0; a < 6; ++a) J += m.nodes[m.cells[c][a]] * G.row(a);
      const double w = q.weight * J.determinant();
      if (!(w > 0)) throw std::runtime_error("make_divergence_free: an inverted cell");
      const Eigen::Matrix<double, 6, 2> dN = G * J.inverse();  // ∇x N_a
      for (int v = 0; v < 3; ++v)
        for (int a = 0; a < 6; ++a)
          for (int i = 0; i < 2; ++i) Bc(v, 2 * a + i) += w * L[v] * dN(a, i);
    }
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 6; ++a)
        for (int i = 0; i < 2; ++i) t.emplace_back(vertex[m.cells[c][v]], 2 * m.cells[c][a] + i, Bc(v, 2 * a + i));
  }
  Sparse B(nv, 2 * m.num_nodes());
  B.setFromTriplets(t.begin(), t.end());
  return B;
}

}  // namespace

DivergenceFreeReport make_divergence_free(const TaylorHoodSpace& space, Eigen::VectorXd& x,
                                          const std::vector<std::string>& open_groups) {
  const mesh::Mesh& m = space.mesh();
  const int n = m.num_nodes(), nu = 2 * n;
  std::vector<int> vertex(n, -1);
  int nv = 0;
  for (int i = 0; i < n; ++i)
    if (space.is_vertex(i)) vertex[i] = nv++;
  std::vector<char> held(n, 0);
  std::vector<int> open_tags;
  for (const auto& g : open_groups)
    if (m.group_tags.count(g)) open_tags.push_back(m.group_tags.at(g));
  for (std::size_t f = 0; f < m.facets.size(); ++f)
    if (std::find(open_tags.begin(), open_tags.end(), m.facet_group[f]) == open_tags.end())
      for (int a : m.facets[f]) held[a] = 1;
  Eigen::VectorXd u0(nu);
  for (int i = 0; i < n; ++i) u0[2 * i] = x[space.velocity(i, 0)], u0[2 * i + 1] = x[space.velocity(i, 1)];

  // [M Bᵀ; B −δI] with the held rows replaced by the identity and their columns moved to
  // the right-hand side; δ (1e-12 of the mass scale) takes the constant pressure, which only
  // the held boundary fluxes see. M is the P2 mass matrix, once per velocity component.
  const Sparse M = mesh::p2_mass_matrix(m), B = divergence_matrix(m, vertex, nv);
  Triplets t;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nu + nv);
  double scale = 0;
  for (int k = 0; k < M.outerSize(); ++k)
    for (Sparse::InnerIterator e(M, k); e; ++e) {
      const int a = int(e.row()), b = int(e.col());
      scale = std::max(scale, std::abs(e.value()));
      if (held[a]) continue;
      for (int i = 0; i < 2; ++i) {
        rhs[2 * a + i] += e.value() * u0[2 * b + i];
        if (held[b]) rhs[2 * a + i] -= e.value() * u0[2 * b + i];
        else t.emplace_back(2 * a + i, 2 * b + i, e.value());
      }
    }
  for (int k = 0; k < B.outerSize(); ++k)
    for (Sparse::InnerIterator e(B, k); e; ++e) {
      const int v = int(e.row()), j = int(e.col());
      if (held[j / 2]) {
        rhs[nu + v] -= e.value() * u0[j];
      } else {
        t.emplace_back(nu + v, j, e.value());
        t.emplace_back(j, nu + v, e.value());
      }
    }
  for (int j = 0; j < nu; ++j)
    if (held[j / 2]) t.emplace_back(j, j, 1.0), rhs[j] = u0[j];
  for (int v = 0; v < nv; ++v) t.emplace_back(nu + v, nu + v, -1e-12 * scale);
  Sparse K(nu + nv, nu + nv);
  K.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Sparse> lu(K);
  if (lu.info() != Eigen::Success) throw std::runtime_error("make_divergence_free: the saddle-point system is singular");
  const Eigen::VectorXd u = lu.solve(rhs).head(nu);

  DivergenceFreeReport r;
  r.divergence_before = (B * u0).norm(), r.divergence_after = (B * u).norm();
  r.change = (u - u0).lpNorm<Eigen::Infinity>();
  for (int i = 0; i < n; ++i) x[space.velocity(i, 0)] = u[2 * i], x[space.velocity(i, 1)] = u[2 * i + 1];
  return r;
}

}  // namespace valvefsi::physics
