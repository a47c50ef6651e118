#include "physics/divergence_free_projection.hpp"

#include "fem/lagrange_triangle.hpp"
#include "fem/quadrature.hpp"

#include <Eigen/LU>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <stdexcept>

namespace valvefsi::physics {

namespace {

using Triplets = std::vector<Eigen::Triplet<double>>;
using fem::P2Triangle;

// Each cell's velocity mass (12 × 12, node-major as the space) and divergence (3 × 12) blocks.
void cell_blocks(const mesh::Mesh& m, int c, Eigen::Matrix<double, 12, 12>& Mc, Eigen::Matrix<double, 3, 12>& Bc) {
  Mc.setZero(), Bc.setZero();
  for (const auto& q : fem::triangle_rule(6)) {
    const auto N = P2Triangle::values(q.xi);
    const auto G = P2Triangle::gradients(q.xi);
    const auto L = P2Triangle::vertex_values(q.xi);
    Eigen::Matrix2d J = Eigen::Matrix2d::Zero();  // ∂x/∂ξ
    for (int a = 0; a < 6; ++a) J += m.nodes[m.cells[c][a]] * G.row(a);
    const double w = q.weight * J.determinant();
    if (!(w > 0)) throw std::runtime_error("make_divergence_free: an inverted cell");
    const Eigen::Matrix<double, 6, 2> dN = G * J.inverse();  // ∇x N_a
    for (int a = 0; a < 6; ++a)
      for (int b = 0; b < 6; ++b)
        for (int i = 0; i < 2; ++i) Mc(2 * a + i, 2 * b + i) += w * N[a] * N[b];
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 6; ++a)
        for (int i = 0; i < 2; ++i) Bc(v, 2 * a + i) += w * L[v] * dN(a, i);
  }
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
  // the right-hand side; δ (1e-12 of the Schur complement's scale) takes the constant
  // pressure, which only the held boundary fluxes see.
  Triplets t;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(nu + nv);
  Eigen::VectorXd Mu0 = Eigen::VectorXd::Zero(nu), Bu0 = Eigen::VectorXd::Zero(nv);
  Eigen::Matrix<double, 12, 12> Mc;
  Eigen::Matrix<double, 3, 12> Bc;
  double scale = 0;
  for (int c = 0; c < m.num_cells(); ++c) {
    cell_blocks(m, c, Mc, Bc);
    int dof[12], pv[3];
    for (int a = 0; a < 6; ++a) dof[2 * a] = 2 * m.cells[c][a], dof[2 * a + 1] = 2 * m.cells[c][a] + 1;
    for (int v = 0; v < 3; ++v) pv[v] = vertex[m.cells[c][v]];
    for (int r = 0; r < 12; ++r) {
      for (int s = 0; s < 12; ++s) Mu0[dof[r]] += Mc(r, s) * u0[dof[s]];
      scale = std::max(scale, Mc(r, r));
      if (held[dof[r] / 2]) continue;
      for (int s = 0; s < 12; ++s)
        if (!held[dof[s] / 2]) t.emplace_back(dof[r], dof[s], Mc(r, s));
        else rhs[dof[r]] -= Mc(r, s) * u0[dof[s]];
      for (int v = 0; v < 3; ++v) t.emplace_back(dof[r], nu + pv[v], Bc(v, r));
    }
    for (int v = 0; v < 3; ++v)
      for (int s = 0; s < 12; ++s) {
        Bu0[pv[v]] += Bc(v, s) * u0[dof[s]];
        if (held[dof[s] / 2]) rhs[nu + pv[v]] -= Bc(v, s) * u0[dof[s]];
        else t.emplace_back(nu + pv[v], dof[s], Bc(v, s));
      }
  }
  for (int r = 0; r < nu; ++r) {
    if (held[r / 2]) t.emplace_back(r, r, 1.0), rhs[r] = u0[r];
    else rhs[r] += Mu0[r];
  }
  for (int v = 0; v < nv; ++v) t.emplace_back(nu + v, nu + v, -1e-12 * scale);
  Eigen::SparseMatrix<double> K(nu + nv, nu + nv);
  K.setFromTriplets(t.begin(), t.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu(K);
  if (lu.info() != Eigen::Success) throw std::runtime_error("make_divergence_free: the saddle-point system is singular");
  const Eigen::VectorXd y = lu.solve(rhs);
  DivergenceFreeReport r;
  r.divergence_before = Bu0.norm();
  Eigen::VectorXd Bu = Eigen::VectorXd::Zero(nv);
  for (int c = 0; c < m.num_cells(); ++c) {
    cell_blocks(m, c, Mc, Bc);
    for (int v = 0; v < 3; ++v)
      for (int a = 0; a < 6; ++a)
        for (int i = 0; i < 2; ++i) Bu[vertex[m.cells[c][v]]] += Bc(v, 2 * a + i) * y[2 * m.cells[c][a] + i];
  }
  r.divergence_after = Bu.norm();
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 2; ++k) {
      r.change = std::max(r.change, std::abs(y[2 * i + k] - u0[2 * i + k]));
      x[space.velocity(i, k)] = y[2 * i + k];
    }
  return r;
}

}  // namespace valvefsi::physics
