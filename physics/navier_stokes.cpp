#include "physics/navier_stokes.hpp"

#include "fem/cell_values.hpp"
#include "fem/solve_failure.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace valvefsi::physics {

using fem::P2Triangle;

NavierStokes::NavierStokes(const TaylorHoodSpace& space, FluidProperties fluid, int quadrature_degree)
    : space_(space), fluid_(fluid), degree_(quadrature_degree) {}

void NavierStokes::add_couplings(std::vector<std::vector<int>>& groups) const {
  auto g = space_.couplings();
  groups.insert(groups.end(), std::make_move_iterator(g.begin()), std::make_move_iterator(g.end()));
}

void NavierStokes::add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const {
  constexpr int nu = P2Triangle::num_nodes, np = P2Triangle::num_vertices;
  constexpr int nd = TaylorHoodSpace::cell_dofs;
  const mesh::Mesh& mesh = space_.mesh();
  const double rho = fluid_.density, mu = fluid_.viscosity;
  const bool transient = !levels_.steady;
  const double a0dt = transient ? levels_.bdf.a[0] / levels_.dt : 0.0;

  const bool supg = fluid_.streamline_stabilisation && transient && levels_.previous;
  fem::CellValues<P2Triangle> cv(degree_, supg);
  Eigen::Matrix<double, nu, 2> X, U, Uhist, Uprev, W = Eigen::Matrix<double, nu, 2>::Zero();
  Eigen::Matrix<double, np, 1> P;
  Eigen::Matrix<double, nd, 1> Fe;
  Eigen::Matrix<double, nd, nd> Ke;

  for (int c = 0; c < mesh.num_cells(); ++c) {
    const auto& nodes = mesh.cells[c];
    const auto dofs = space_.cell(c);
    for (int a = 0; a < nu; ++a) {
      X.row(a) = mesh.nodes[nodes[a]].transpose();
      if (mesh_velocity_) W.row(a) = mesh_velocity_->segment<2>(2 * nodes[a]).transpose();
      for (int i = 0; i < 2; ++i) {
        U(a, i) = x[dofs[2 * a + i]];
        if (transient) {
          // Σ_k a_k u^{n+1-k} for k ≥ 1: the known part of the time derivative.
          double h = levels_.bdf.a[1] * (*levels_.previous)[dofs[2 * a + i]];
          if (levels_.bdf.order == 2) h += levels_.bdf.a[2] * (*levels_.before_previous)[dofs[2 * a + i]];
          Uhist(a, i) = h;
          Uprev(a, i) = (*levels_.previous)[dofs[2 * a + i]];
        }
      }
    }
    for (int b = 0; b < np; ++b) P[b] = x[dofs[2 * nu + b]];
    if (!cv.reinit(X))
      throw fem::SolveFailure("Navier–Stokes assembly: cell " + std::to_string(c) +
                               " is inverted or degenerate (det J <= 0)");

    Fe.setZero();
    if (J) Ke.setZero();
    // SUPG's element length: half the side of the equilateral triangle of this area.
    double h_supg = 0;
    if (supg) {
      double area = 0;
      for (int q = 0; q < cv.num_points(); ++q) area += cv.jxw(q);
      h_supg = 0.5 * std::sqrt(4 * area / std::sqrt(3.0));
    }
    for (int q = 0; q < cv.num_points(); ++q) {
      const auto& N = cv.n(q);
      const auto& G = cv.grad(q);  // row a = ∇N_a
      const auto& psi = cv.psi(q);
      const double w = cv.jxw(q);
      const Eigen::Vector2d u = U.transpose() * N;
      const Eigen::Vector2d uw = u - W.transpose() * N;  // convective velocity u − w
      const Eigen::Matrix2d gu = U.transpose() * G;  // (∇u)_ij = ∂u_i/∂x_j
      const double p = psi.dot(P);
      const double divu = gu.trace();
      Eigen::Vector2d acc = Eigen::Vector2d::Zero();  // ρ (∂t u + (∇u)(u − w)) − f
      if (transient) acc += rho * (levels_.bdf.a[0] * u + Uhist.transpose() * N) / levels_.dt;
      if (convection_) acc += rho * gu * uw;
      if (force_) acc -= force_(cv.x(q), levels_.time);

      for (int a = 0; a < nu; ++a) {
        for (int i = 0; i < 2; ++i)
          Fe[2 * a + i] += w * (acc[i] * N[a] + mu * gu.row(i).dot(G.row(a)) - p * G(a, i));
      }
      for (int b = 0; b < np; ++b) Fe[2 * nu + b] -= w * psi[b] * divu;

      // SUPG: weight τ (β · ∇N_a) on the strong residual r.
      Eigen::Matrix<double, nu, 1> sd;  // τ β · ∇N_a
      if (supg) {
        const Eigen::Vector2d beta = (Uprev - W).transpose() * N;
        const double nu_k = mu / rho, bn = beta.norm(), h2 = h_supg * h_supg;
        const double tau = 1.0 / std::sqrt(std::pow(2 / levels_.dt, 2) + std::pow(2 * bn / h_supg, 2) +
                                           9 * std::pow(4 * nu_k / h2, 2));
        sd = tau * (G * beta);
        const Eigen::Vector2d r = acc + cv.grad_psi(q).transpose() * P - mu * (U.transpose() * cv.laplacian(q));
        for (int a = 0; a < nu; ++a)
          for (int i = 0; i < 2; ++i) Fe[2 * a + i] += w * sd[a] * r[i];
      }

      if (!J) continue;
      const Eigen::Matrix<double, nu, 1> conv = G * uw;  // (u − w) · ∇N_c
      for (int a = 0; a < nu; ++a) {
        for (int cnode = 0; cnode < nu; ++cnode) {
          const double mass = rho * a0dt * N[cnode] * N[a];
          const double visc = mu * G.row(cnode).dot(G.row(a));
          const double adv = convection_ ? rho * conv[cnode] * N[a] : 0.0;
          for (int i = 0; i < 2; ++i) {
            Ke(2 * a + i, 2 * cnode + i) += w * (mass + visc + adv);
            if (convection_)
              for (int k = 0; k < 2; ++k)
                Ke(2 * a + i, 2 * cnode + k) += w * rho * gu(i, k) * N[cnode] * N[a];
          }
        }
        for (int b = 0; b < np; ++b)
          for (int i = 0; i < 2; ++i) {
            const double v = -w * psi[b] * G(a, i);
            Ke(2 * a + i, 2 * nu + b) += v;
            Ke(2 * nu + b, 2 * a + i) += v;
          }
      }
      if (supg) {
        const auto& lap = cv.laplacian(q);
        const auto& gpsi = cv.grad_psi(q);
        // ∂r_i/∂u_c,k = (ρ a0/Δt N_c + ρ (u − w)·∇N_c − μ ΔN_c) δ_ik + ρ (∇u)_ik N_c
        Eigen::Matrix<double, nu, 1> diag = rho * a0dt * N - mu * lap;
        if (convection_) diag += rho * conv;
        for (int a = 0; a < nu; ++a) {
          const double s_a = w * sd[a];
          for (int cnode = 0; cnode < nu; ++cnode) {
            for (int i = 0; i < 2; ++i) {
              Ke(2 * a + i, 2 * cnode + i) += s_a * diag[cnode];
              if (convection_)
                for (int k = 0; k < 2; ++k) Ke(2 * a + i, 2 * cnode + k) += s_a * rho * gu(i, k) * N[cnode];
            }
          }
          for (int b = 0; b < np; ++b)
            for (int i = 0; i < 2; ++i) Ke(2 * a + i, 2 * nu + b) += s_a * gpsi(b, i);
        }
      }
    }
    for (int k = 0; k < nd; ++k) F[dofs[k]] += Fe[k];
    if (J) {
      // Every entry but the pressure-pressure block, which is zero and not in the pattern.
      for (int j = 0; j < nd; ++j)
        for (int i = 0; i < (j < 2 * nu ? nd : 2 * nu); ++i) J->add(dofs[i], dofs[j], Ke(i, j));
    }
  }
}

void bdf_mesh_velocity(const TimeLevels& tl, const std::vector<Eigen::Vector2d>& x,
                       const std::vector<Eigen::Vector2d>* x_now, const std::vector<Eigen::Vector2d>* x_before,
                       Eigen::VectorXd& w) {
  w.setZero(2 * Eigen::Index(x.size()));
  if (tl.steady || !x_now) return;
  const auto& a = tl.bdf.a;
  for (std::size_t i = 0; i < x.size(); ++i) {
    Eigen::Vector2d v = a[0] * x[i] + a[1] * (*x_now)[i];
    if (tl.bdf.order == 2) v += a[2] * (*x_before)[i];
    w.segment<2>(2 * Eigen::Index(i)) = v / tl.dt;
  }
}

}  // namespace valvefsi::physics
