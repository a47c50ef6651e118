#include "physics/hinged_flow.hpp"

#include <set>

namespace valvefsi::physics {
namespace {
Eigen::Vector2d ez_cross(const Eigen::Vector2d& a) { return {-a[1], a[0]}; }
}  // namespace

HingedFlow::HingedFlow(mesh::Mesh& mesh, const TaylorHoodSpace& space, NavierStokes& ns, mesh::MeshMotion& motion,
                       fem::BlockLayout& layout, HingeParameters p)
    : mesh_(mesh), space_(space), ns_(ns), motion_(motion), p_(std::move(p)),
      theta_(layout.add("hinge", 1)), body_nodes_(mesh.nodes_on(mesh.tag(p_.body_group))),
      reference_(motion.reference().nodes), w_(Eigen::VectorXd::Zero(2 * mesh.num_nodes())) {}

fem::CscMatrix HingedFlow::make_matrix() const {
  std::vector<std::vector<int>> groups;
  ns_.add_couplings(groups);
  const int n = theta_ + 1;
  // Body row: every column the fluid rows of the body nodes reach; θ column: every row.
  std::set<int> reach;
  const fem::CscMatrix fluid = fem::CscMatrix::from_couplings(n, groups);
  for (int node : body_nodes_)
    for (int i = 0; i < 2; ++i) fluid.for_each_in_row(space_.velocity(node, i), [&](int c, double) { reach.insert(c); });
  std::vector<std::pair<int, int>> entries;
  for (int c : reach) entries.emplace_back(theta_, c);
  for (int r = 0; r < n; ++r) entries.emplace_back(r, theta_);
  return fem::CscMatrix::from_couplings(n, groups, entries);
}

void HingedFlow::start_step(const TimeLevels& fluid, const BodyTimeIntegrator* body,
                            const std::vector<Eigen::Vector2d>* x_now, const std::vector<Eigen::Vector2d>* x_before) {
  fluid_ = fluid;
  body_ = body;
  x_now_ = x_now;
  x_before_ = x_before;
  ns_.set_time_levels(fluid_);
}

Eigen::Vector2d HingedFlow::direction(int node) const {
  return p_.prismatic ? p_.axis : ez_cross(mesh_.nodes[node] - p_.hinge);
}

Eigen::VectorXd HingedFlow::body_displacement(double theta) const {
  const double q = theta - p_.reference_angle;
  return p_.prismatic ? motion_.rigid_motion_data(p_.body_group, p_.hinge, 0.0, q * p_.axis)
                      : motion_.rigid_motion_data(p_.body_group, p_.hinge, q);
}

void HingedFlow::move_mesh(double theta) {
  const Eigen::VectorXd d = motion_.solve(body_displacement(theta));
  for (int i = 0; i < mesh_.num_nodes(); ++i) mesh_.nodes[i] = reference_[i] + d.segment<2>(2 * i);
  bdf_mesh_velocity(fluid_, mesh_.nodes, x_now_, x_before_, w_);
  ns_.set_mesh_velocity(&w_);
}

void HingedFlow::assemble_at_current_mesh(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) {
  const double theta = x[theta_];
  F.setZero(x.size());
  if (J) J->set_zero();
  ns_.add(x, F, J);  // unreduced: the rows of the body nodes hold the reactions
  for (const auto* t : extra_) t->add(x, F, J);
  // Body equation I θ̈ + Σ d_i · R_i = 0 with d_i = ∂x_i/∂θ (M = −Σ d_i · R_i: for a hinge
  // d_i · R = (x_i − x_h) × R, the moment).
  double body = body_ ? p_.inertia * body_->acceleration(theta) : 0.0;
  for (int node : body_nodes_) {
    const Eigen::Vector2d d = direction(node);
    const int rx = space_.velocity(node, 0), ry = space_.velocity(node, 1);
    body += d[0] * F[rx] + d[1] * F[ry];
    if (J) {
      J->for_each_in_row(rx, [&](int c, double v) { J->add(theta_, c, d[0] * v); });
      J->for_each_in_row(ry, [&](int c, double v) { J->add(theta_, c, d[1] * v); });
    }
  }
  F[theta_] = body;
  if (prescribed_) {
    F[theta_] = theta - theta_given_;
    if (J) J->set_identity_row(theta_);
  }
  // Slaved velocity on the body: u_i − θ̇ e_z × (x_i − x_h), or u_i − w_i (the mesh velocity).
  const double thetadot = prescribed_ ? thetadot_given_ : body_ ? body_->velocity(theta) : 0.0;
  for (int node : body_nodes_) {
    const Eigen::Vector2d ub = p_.surface_velocity_from_mesh ? Eigen::Vector2d(w_.segment<2>(2 * node))
                                                              : Eigen::Vector2d(thetadot * direction(node));
    for (int i = 0; i < 2; ++i) {
      const int r = space_.velocity(node, i);
      F[r] = x[r] - ub[i];
      if (J) J->set_identity_row(r);
    }
  }
  if (bc_) bc_->apply(x, F, J);
}

void HingedFlow::residual_only(const Eigen::VectorXd& x, Eigen::VectorXd& F) {
  move_mesh(x[theta_]);
  assemble_at_current_mesh(x, F, nullptr);
}

void HingedFlow::prescribe_motion(double theta, double thetadot) {
  prescribed_ = true;
  theta_given_ = theta, thetadot_given_ = thetadot;
}

void HingedFlow::assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) {
  if (J && prescribed_) {
    // θ is fixed by its own row: its column (zero off the diagonal) is not needed.
    move_mesh(x[theta_]);
    assemble_at_current_mesh(x, F, J);
  } else if (J) {
    // The θ column by central differences of the whole residual (mesh motion included).
    const double h = p_.angle_step;
    Eigen::VectorXd xp = x, xm = x, Fp, Fm;
    xp[theta_] += h;
    xm[theta_] -= h;
    residual_only(xp, Fp);
    residual_only(xm, Fm);
    move_mesh(x[theta_]);
    assemble_at_current_mesh(x, F, J);
    const Eigen::VectorXd col = (Fp - Fm) / (2 * h);
    auto vals = J->column_values(theta_);
    const auto rows = J->column_rows(theta_);
    for (std::size_t e = 0; e < vals.size(); ++e) vals[e] = col[rows[e]];
  } else {
    residual_only(x, F);
  }
}

double HingedFlow::fluid_moment(const Eigen::VectorXd& x) {
  move_mesh(x[theta_]);
  Eigen::VectorXd R = Eigen::VectorXd::Zero(x.size());
  ns_.add(x, R, nullptr);
  for (const auto* t : extra_) t->add(x, R, nullptr);
  double m = 0;
  for (int node : body_nodes_) m -= direction(node).dot(Eigen::Vector2d(R[space_.velocity(node, 0)], R[space_.velocity(node, 1)]));
  return m;
}

}  // namespace valvefsi::physics
