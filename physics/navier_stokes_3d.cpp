#include "physics/navier_stokes_3d.hpp"

#include "fem/cell_values.hpp"
#include "fem/solve_failure.hpp"

#include <string>

namespace valvefsi::physics {

using fem::P2Tetrahedron;

namespace {
constexpr int nu = P2Tetrahedron::num_nodes, np = P2Tetrahedron::num_vertices;
constexpr int nd = TaylorHoodSpace3::cell_dofs;
}  // namespace

struct NavierStokes3::CellWork {
  explicit CellWork(int degree) : cv(degree) {}
  fem::CellValues<P2Tetrahedron> cv;
  std::array<int, nd> dofs;
  Eigen::Matrix<double, nu, 3> X, U, Uhist, W;
  Eigen::Matrix<double, np, 1> P;
  Eigen::Matrix<double, nd, 1> Fe;
  Eigen::Matrix<double, nd, nd> Ke;
};

NavierStokes3::NavierStokes3(const TaylorHoodSpace3& space, FluidProperties fluid, int quadrature_degree)
    : space_(space), fluid_(fluid), degree_(quadrature_degree), partition_(space.mesh().cells, space.mesh().nodes) {}

void NavierStokes3::add_couplings(std::vector<std::vector<int>>& groups) const {
  auto g = space_.couplings();
  groups.insert(groups.end(), std::make_move_iterator(g.begin()), std::make_move_iterator(g.end()));
}

void NavierStokes3::add(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const {
  static constexpr auto node_of = fem::taylor_hood_node_of<3, nu, np>();
  const auto needed = [](int i, int j) { return i < 3 * nu || j < 3 * nu; };  // no p-p block
  if (J) positions_.update(*J, space_.mesh().num_cells(), nd, [this](int c) { return space_.cell(c); }, needed);
  double* values = J ? J->values().data() : nullptr;
  const int end = cells_end_ < 0 ? space_.mesh().num_cells() : cells_end_;
  fem::for_each_owned_cell(
      partition_.get(), [this] { return CellWork(degree_); },
      [&](CellWork& w, int c, std::uint32_t owned) {
        if (c < cells_begin_ || c >= end) return;  // another rank's
        gather(c, x, w);
        integrate(w, J != nullptr);
        fem::add_owned_rows(node_of, owned, w.dofs, w.Fe, w.Ke, J ? positions_.of(c) : std::span<const int>{}, F,
                            values, needed);
      });
}

void NavierStokes3::gather(int c, const Eigen::VectorXd& x, CellWork& w) const {
  const auto& mesh = space_.mesh();
  const auto& nodes = mesh.cells[c];
  w.dofs = space_.cell(c);
  for (int a = 0; a < nu; ++a) {
    w.X.row(a) = mesh.nodes[nodes[a]].transpose();
    if (mesh_velocity_) w.W.row(a) = mesh_velocity_->segment<3>(3 * nodes[a]).transpose();
    else w.W.row(a).setZero();
    for (int i = 0; i < 3; ++i) {
      const int d = w.dofs[3 * a + i];
      w.U(a, i) = x[d];
      if (levels_.steady) continue;
      double h = levels_.bdf.a[1] * (*levels_.previous)[d];  // the known part of the BDF formula
      if (levels_.bdf.order == 2) h += levels_.bdf.a[2] * (*levels_.before_previous)[d];
      w.Uhist(a, i) = h;
    }
  }
  for (int b = 0; b < np; ++b) w.P[b] = x[w.dofs[3 * nu + b]];
  if (!w.cv.reinit(w.X))
    throw fem::SolveFailure("Navier–Stokes assembly: tetrahedron " + std::to_string(c) +
                            " is inverted or degenerate (det J <= 0)");
}

void NavierStokes3::integrate(CellWork& w, bool jacobian) const {
  const double rho = fluid_.density, mu = fluid_.viscosity;
  const double a0dt = levels_.steady ? 0.0 : levels_.bdf.a[0] / levels_.dt;
  w.Fe.setZero();
  if (jacobian) w.Ke.setZero();
  const auto& cv = w.cv;
  for (int q = 0; q < cv.num_points(); ++q) {
    const auto& N = cv.n(q);
    const auto& G = cv.grad(q);
    const auto& psi = cv.psi(q);
    const double jxw = cv.jxw(q);
    const Eigen::Vector3d u = w.U.transpose() * N, beta = u - w.W.transpose() * N;  // beta: convective velocity
    const Eigen::Matrix3d gu = w.U.transpose() * G;  // (∇u)_ij = ∂u_i/∂x_j
    const double p = psi.dot(w.P);
    Eigen::Vector3d acc = Eigen::Vector3d::Zero();
    if (!levels_.steady) acc += rho * (a0dt * u + w.Uhist.transpose() * N / levels_.dt);
    if (convection_) acc += rho * gu * beta;
    if (force_) acc -= force_(cv.x(q), levels_.time);
    for (int a = 0; a < nu; ++a)
      for (int i = 0; i < 3; ++i) w.Fe[3 * a + i] += jxw * (acc[i] * N[a] + mu * gu.row(i).dot(G.row(a)) - p * G(a, i));
    for (int b = 0; b < np; ++b) w.Fe[3 * nu + b] -= jxw * psi[b] * gu.trace();
    if (!jacobian) continue;
    const Eigen::Matrix<double, nu, 1> conv = G * beta;  // (u − w) · ∇N_c
    for (int a = 0; a < nu; ++a) {
      for (int cn = 0; cn < nu; ++cn) {
        const double diag = rho * a0dt * N[cn] * N[a] + mu * G.row(cn).dot(G.row(a)) +
                            (convection_ ? rho * conv[cn] * N[a] : 0.0);
        for (int i = 0; i < 3; ++i) {
          w.Ke(3 * a + i, 3 * cn + i) += jxw * diag;
          if (convection_)
            for (int k = 0; k < 3; ++k) w.Ke(3 * a + i, 3 * cn + k) += jxw * rho * gu(i, k) * N[cn] * N[a];
        }
      }
      for (int b = 0; b < np; ++b)
        for (int i = 0; i < 3; ++i) {
          const double v = -jxw * psi[b] * G(a, i);
          w.Ke(3 * a + i, 3 * nu + b) += v;
          w.Ke(3 * nu + b, 3 * a + i) += v;
        }
    }
  }
}

}  // namespace valvefsi::physics
