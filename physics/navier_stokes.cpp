#include "physics/navier_stokes.hpp"

#include "fem/cell_partition.hpp"
#include "fem/cell_values.hpp"
#include "fem/solve_failure.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace valvefsi::physics {

using fem::P2Triangle;

namespace {
constexpr int nu = P2Triangle::num_nodes, np = P2Triangle::num_vertices;
constexpr int nd = TaylorHoodSpace::cell_dofs;
}  // namespace

// One thread's buffers for the integrals of a cell.
struct NavierStokes::CellWork {
  CellWork(int degree, bool supg) : supg(supg), cv(degree, supg) {}
  bool supg;  // NavierStokes::supg() for this assembly
  fem::CellValues<P2Triangle> cv;
  std::array<int, nd> dofs;
  Eigen::Matrix<double, nu, 2> X, U, Uhist, Uprev, W = Eigen::Matrix<double, nu, 2>::Zero();
  Eigen::Matrix<double, np, 1> P;
  Eigen::Matrix<double, nd, 1> Fe;
  Eigen::Matrix<double, nd, nd> Ke;
  double h_supg = 0;  // SUPG's element length
};

// The fields of one quadrature point.
struct NavierStokes::PointValues {
  Eigen::Vector2d u, uw;  // u and the convective velocity u − w
  Eigen::Matrix2d gu;     // (∇u)_ij = ∂u_i/∂x_j
  Eigen::Vector2d acc;    // ρ (∂t u + (∇u)(u − w)) − f
  Eigen::Matrix<double, nu, 1> sd;  // SUPG's weight τ β · ∇N_a
};

NavierStokes::NavierStokes(const TaylorHoodSpace& space, FluidProperties fluid, int quadrature_degree)
    : space_(space), fluid_(fluid), degree_(quadrature_degree),
      partition_(space.mesh().cells, space.mesh().nodes) {}

void NavierStokes::add_couplings(std::vector<std::vector<int>>& groups) const {
  auto g = space_.couplings();
  groups.insert(groups.end(), std::make_move_iterator(g.begin()), std::make_move_iterator(g.end()));
}

bool NavierStokes::supg() const { return fluid_.streamline_stabilisation && !levels_.steady && levels_.previous; }

void NavierStokes::add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const {
  static constexpr auto node_of = fem::taylor_hood_node_of<2, nu, np>();
  // Every entry but the pressure-pressure block, which is zero and not in the pattern.
  const auto needed = [](int i, int j) { return i < 2 * nu || j < 2 * nu; };
  if (J) positions_.update(*J, space_.mesh().num_cells(), nd, [this](int c) { return space_.cell(c); }, needed);
  double* values = J ? J->values().data() : nullptr;
  fem::for_each_owned_cell(
      partition_.get(), [this] { return CellWork(degree_, supg()); },
      [&](CellWork& w, int c, std::uint32_t owned) {
        gather(c, x, w);
        integrate(w, J != nullptr);
        fem::add_owned_rows(node_of, owned, w.dofs, w.Fe, w.Ke, J ? positions_.of(c) : std::span<const int>{}, F,
                            values, needed);
      });
}

void NavierStokes::gather(int c, const Eigen::VectorXd& x, CellWork& w) const {
  const mesh::Mesh& mesh = space_.mesh();
  const auto& nodes = mesh.cells[c];
  const bool transient = !levels_.steady;
  w.dofs = space_.cell(c);
  const auto& dofs = w.dofs;
  for (int a = 0; a < nu; ++a) {
    w.X.row(a) = mesh.nodes[nodes[a]].transpose();
    if (mesh_velocity_) w.W.row(a) = mesh_velocity_->segment<2>(2 * nodes[a]).transpose();
    for (int i = 0; i < 2; ++i) {
      w.U(a, i) = x[dofs[2 * a + i]];
      if (transient) {
        // Σ_k a_k u^{n+1-k} for k ≥ 1: the known part of the time derivative.
        double h = levels_.bdf.a[1] * (*levels_.previous)[dofs[2 * a + i]];
        if (levels_.bdf.order == 2) h += levels_.bdf.a[2] * (*levels_.before_previous)[dofs[2 * a + i]];
        w.Uhist(a, i) = h;
        w.Uprev(a, i) = (*levels_.previous)[dofs[2 * a + i]];
      }
    }
  }
  for (int b = 0; b < np; ++b) w.P[b] = x[dofs[2 * nu + b]];
  if (!w.cv.reinit(w.X))
    throw fem::SolveFailure("Navier–Stokes assembly: cell " + std::to_string(c) +
                             " is inverted or degenerate (det J <= 0)");
  w.h_supg = 0;
  if (w.supg) {
    // Half the side of the equilateral triangle of this area.
    double area = 0;
    for (int q = 0; q < w.cv.num_points(); ++q) area += w.cv.jxw(q);
    w.h_supg = 0.5 * std::sqrt(4 * area / std::sqrt(3.0));
  }
}

void NavierStokes::integrate(CellWork& w, bool jacobian) const {
  w.Fe.setZero();
  if (jacobian) w.Ke.setZero();
  for (int q = 0; q < w.cv.num_points(); ++q) {
    const PointValues pv = point_residual(w, q);
    if (jacobian) point_jacobian(w, q, pv);
  }
}

NavierStokes::PointValues NavierStokes::point_residual(CellWork& w, int q) const {
  const double rho = fluid_.density, mu = fluid_.viscosity;
  const auto& cv = w.cv;
  const auto& N = cv.n(q);
  const auto& G = cv.grad(q);  // row a = ∇N_a
  const auto& psi = cv.psi(q);
  const double jxw = cv.jxw(q);
  PointValues pv;
  pv.u = w.U.transpose() * N;
  pv.uw = pv.u - w.W.transpose() * N;
  pv.gu = w.U.transpose() * G;
  const double p = psi.dot(w.P);
  const double divu = pv.gu.trace();
  pv.acc.setZero();
  if (!levels_.steady) pv.acc += rho * (levels_.bdf.a[0] * pv.u + w.Uhist.transpose() * N) / levels_.dt;
  if (convection_) pv.acc += rho * pv.gu * pv.uw;
  if (force_) pv.acc -= force_(cv.x(q), levels_.time);

  for (int a = 0; a < nu; ++a)
    for (int i = 0; i < 2; ++i)
      w.Fe[2 * a + i] += jxw * (pv.acc[i] * N[a] + mu * pv.gu.row(i).dot(G.row(a)) - p * G(a, i));
  for (int b = 0; b < np; ++b) w.Fe[2 * nu + b] -= jxw * psi[b] * divu;
  if (!w.supg) return pv;

  // SUPG: weight τ (β · ∇N_a) on the strong residual r.
  const Eigen::Vector2d beta = (w.Uprev - w.W).transpose() * N;
  const double nu_k = mu / rho, bn = beta.norm(), h = w.h_supg, h2 = h * h;
  const double tau =
      1.0 / std::sqrt(std::pow(2 / levels_.dt, 2) + std::pow(2 * bn / h, 2) + 9 * std::pow(4 * nu_k / h2, 2));
  pv.sd = tau * (G * beta);
  const Eigen::Vector2d r = pv.acc + cv.grad_psi(q).transpose() * w.P - mu * (w.U.transpose() * cv.laplacian(q));
  for (int a = 0; a < nu; ++a)
    for (int i = 0; i < 2; ++i) w.Fe[2 * a + i] += jxw * pv.sd[a] * r[i];
  return pv;
}

void NavierStokes::point_jacobian(CellWork& w, int q, const PointValues& pv) const {
  const double rho = fluid_.density, mu = fluid_.viscosity;
  const double a0dt = levels_.steady ? 0.0 : levels_.bdf.a[0] / levels_.dt;
  const auto& cv = w.cv;
  const auto& N = cv.n(q);
  const auto& G = cv.grad(q);
  const auto& psi = cv.psi(q);
  const double jxw = cv.jxw(q);
  auto& Ke = w.Ke;
  const Eigen::Matrix<double, nu, 1> conv = G * pv.uw;  // (u − w) · ∇N_c
  for (int a = 0; a < nu; ++a) {
    for (int cnode = 0; cnode < nu; ++cnode) {
      const double mass = rho * a0dt * N[cnode] * N[a];
      const double visc = mu * G.row(cnode).dot(G.row(a));
      const double adv = convection_ ? rho * conv[cnode] * N[a] : 0.0;
      for (int i = 0; i < 2; ++i) {
        Ke(2 * a + i, 2 * cnode + i) += jxw * (mass + visc + adv);
        if (convection_)
          for (int k = 0; k < 2; ++k) Ke(2 * a + i, 2 * cnode + k) += jxw * rho * pv.gu(i, k) * N[cnode] * N[a];
      }
    }
    for (int b = 0; b < np; ++b)
      for (int i = 0; i < 2; ++i) {
        const double v = -jxw * psi[b] * G(a, i);
        Ke(2 * a + i, 2 * nu + b) += v;
        Ke(2 * nu + b, 2 * a + i) += v;
      }
  }
  if (!w.supg) return;
  const auto& lap = cv.laplacian(q);
  const auto& gpsi = cv.grad_psi(q);
  // ∂r_i/∂u_c,k = (ρ a0/Δt N_c + ρ (u − w)·∇N_c − μ ΔN_c) δ_ik + ρ (∇u)_ik N_c
  Eigen::Matrix<double, nu, 1> diag = rho * a0dt * N - mu * lap;
  if (convection_) diag += rho * conv;
  for (int a = 0; a < nu; ++a) {
    const double s_a = jxw * pv.sd[a];
    for (int cnode = 0; cnode < nu; ++cnode) {
      for (int i = 0; i < 2; ++i) {
        Ke(2 * a + i, 2 * cnode + i) += s_a * diag[cnode];
        if (convection_)
          for (int k = 0; k < 2; ++k) Ke(2 * a + i, 2 * cnode + k) += s_a * rho * pv.gu(i, k) * N[cnode];
      }
    }
    for (int b = 0; b < np; ++b)
      for (int i = 0; i < 2; ++i) Ke(2 * a + i, 2 * nu + b) += s_a * gpsi(b, i);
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
