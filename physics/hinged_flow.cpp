#include "physics/hinged_flow.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace valvefsi::physics {
namespace {
Eigen::Vector2d ez_cross(const Eigen::Vector2d& a) { return {-a[1], a[0]}; }
}  // namespace

HingedFlow::HingedFlow(mesh::Mesh& mesh, const TaylorHoodSpace& space, NavierStokes& ns, mesh::MeshMotion& motion,
                       fem::BlockLayout& layout, std::vector<HingeParameters> bodies)
    : mesh_(mesh), space_(space), ns_(ns), motion_(motion), p_(std::move(bodies)),
      theta_(layout.add("hinge", static_cast<int>(p_.size()))), reference_(motion.reference().nodes),
      body_(p_.size(), nullptr), w_(Eigen::VectorXd::Zero(2 * mesh.num_nodes())) {
  if (p_.empty()) throw std::invalid_argument("HingedFlow: no body");
  for (const auto& b : p_) {
    body_nodes_.push_back(mesh.nodes_on(mesh.tag(b.body_group)));
    all_body_nodes_.insert(all_body_nodes_.end(), body_nodes_.back().begin(), body_nodes_.back().end());
  }
  std::sort(all_body_nodes_.begin(), all_body_nodes_.end());
  if (std::adjacent_find(all_body_nodes_.begin(), all_body_nodes_.end()) != all_body_nodes_.end())
    throw std::invalid_argument("HingedFlow: two bodies share a surface node");
}

fem::CscMatrix HingedFlow::make_matrix() const {
  std::vector<std::vector<int>> groups;
  ns_.add_couplings(groups);
  const int K = bodies(), n = theta_ + K;
  const fem::CscMatrix fluid = fem::CscMatrix::from_couplings(n, groups);
  std::vector<std::pair<int, int>> entries;
  for (int k = 0; k < K; ++k) {
    // Body row: every column the fluid rows of its nodes reach; q column: every row.
    std::set<int> reach;
    for (int node : body_nodes_[k])
      for (int i = 0; i < 2; ++i)
        fluid.for_each_in_row(space_.velocity(node, i), [&](int c, double) { reach.insert(c); });
    for (int c : reach) entries.emplace_back(theta_ + k, c);
    for (int j = 0; j < K; ++j) entries.emplace_back(theta_ + k, theta_ + j);
    for (int r = 0; r < n; ++r) entries.emplace_back(r, theta_ + k);
  }
  return fem::CscMatrix::from_couplings(n, groups, entries);
}

void HingedFlow::start_step(const TimeLevels& fluid, std::vector<const BodyTimeIntegrator*> bodies,
                            const std::vector<Eigen::Vector2d>* x_now, const std::vector<Eigen::Vector2d>* x_before) {
  if (int(bodies.size()) != this->bodies()) throw std::invalid_argument("HingedFlow::start_step: one integrator per body");
  fluid_ = fluid;
  body_ = std::move(bodies);
  x_now_ = x_now;
  x_before_ = x_before;
  ns_.set_time_levels(fluid_);
}

Eigen::Vector2d HingedFlow::direction(int k, int node) const {
  return p_[k].prismatic ? p_[k].axis : ez_cross(mesh_.nodes[node] - p_[k].hinge);
}

Eigen::VectorXd HingedFlow::body_displacement(const Eigen::VectorXd& q) const {
  Eigen::VectorXd g;
  for (int k = 0; k < bodies(); ++k) {
    const auto& b = p_[k];
    const double dq = q[k] - b.reference_angle;
    Eigen::VectorXd gk = b.prismatic ? motion_.rigid_motion_data(b.body_group, b.hinge, 0.0, dq * b.axis)
                                     : motion_.rigid_motion_data(b.body_group, b.hinge, dq);
    if (k == 0) g = std::move(gk);
    else g += gk;  // each is zero off its own group
  }
  return g;
}

void HingedFlow::place_mesh(const Eigen::VectorXd& q) {
  const Eigen::VectorXd d = motion_.solve(body_displacement(q));
  for (int i = 0; i < mesh_.num_nodes(); ++i) mesh_.nodes[i] = reference_[i] + d.segment<2>(2 * i);
}

void HingedFlow::move_mesh(const Eigen::VectorXd& q) {
  place_mesh(q);
  bdf_mesh_velocity(fluid_, mesh_.nodes, x_now_, x_before_, w_);
  ns_.set_mesh_velocity(&w_);
}

void HingedFlow::assemble_at_current_mesh(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) {
  F.setZero(x.size());
  if (J) J->set_zero();
  ns_.add(x, F, J);  // unreduced: the rows of the body nodes hold the reactions
  for (const auto* t : extra_) t->add(x, F, J);
  for (int k = 0; k < bodies(); ++k) {
    const int row = theta_ + k;
    const double q = x[row];
    // Body equation I q̈ + Σ d_i · R_i = 0 with d_i = ∂x_i/∂q (M = −Σ d_i · R_i: for a hinge
    // d_i · R = (x_i − x_h) × R, the moment).
    double body = body_[k] ? p_[k].inertia * body_[k]->acceleration(q) : 0.0;
    for (int node : body_nodes_[k]) {
      const Eigen::Vector2d d = direction(k, node);
      const int rx = space_.velocity(node, 0), ry = space_.velocity(node, 1);
      body += d[0] * F[rx] + d[1] * F[ry];
      if (J) {
        J->for_each_in_row(rx, [&](int c, double v) { J->add(row, c, d[0] * v); });
        J->for_each_in_row(ry, [&](int c, double v) { J->add(row, c, d[1] * v); });
      }
    }
    F[row] = body;
    if (prescribed_) {
      F[row] = q - theta_given_;
      if (J) J->set_identity_row(row);
    }
    // Slaved velocity on the body: u_i − q̇ ∂x_i/∂q, or u_i − w_i (the mesh velocity).
    const double qdot = prescribed_ ? thetadot_given_ : body_[k] ? body_[k]->velocity(q) : 0.0;
    for (int node : body_nodes_[k]) {
      const Eigen::Vector2d ub = p_[k].surface_velocity_from_mesh ? Eigen::Vector2d(w_.segment<2>(2 * node))
                                                                   : Eigen::Vector2d(qdot * direction(k, node));
      for (int i = 0; i < 2; ++i) {
        const int r = space_.velocity(node, i);
        F[r] = x[r] - ub[i];
        if (J) J->set_identity_row(r);
      }
    }
  }
  if (bc_) bc_->apply(x, F, J);
}

void HingedFlow::residual_only(const Eigen::VectorXd& x, Eigen::VectorXd& F) {
  move_mesh(coordinates(x));
  assemble_at_current_mesh(x, F, nullptr);
}

void HingedFlow::prescribe_motion(double theta, double thetadot) {
  if (bodies() != 1) throw std::logic_error("HingedFlow::prescribe_motion: partitioned coupling of one body only");
  prescribed_ = true;
  theta_given_ = theta, thetadot_given_ = thetadot;
}

void HingedFlow::assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) {
  if (J && prescribed_) {
    // θ is fixed by its own row: its column (zero off the diagonal) is not needed.
    move_mesh(coordinates(x));
    assemble_at_current_mesh(x, F, J);
  } else if (J) {
    // Each q column by central differences of the whole residual (mesh motion included).
    std::vector<Eigen::VectorXd> cols;
    for (int k = 0; k < bodies(); ++k) {
      const double h = p_[k].angle_step;
      Eigen::VectorXd xp = x, xm = x, Fp, Fm;
      xp[theta_ + k] += h;
      xm[theta_ + k] -= h;
      residual_only(xp, Fp);
      residual_only(xm, Fm);
      cols.push_back((Fp - Fm) / (2 * h));
    }
    move_mesh(coordinates(x));
    assemble_at_current_mesh(x, F, J);
    for (int k = 0; k < bodies(); ++k) {
      auto vals = J->column_values(theta_ + k);
      const auto rows = J->column_rows(theta_ + k);
      for (std::size_t e = 0; e < vals.size(); ++e) vals[e] = cols[k][rows[e]];
    }
  } else {
    residual_only(x, F);
  }
}

double HingedFlow::fluid_moment(const Eigen::VectorXd& x, int k) {
  move_mesh(coordinates(x));
  Eigen::VectorXd R = Eigen::VectorXd::Zero(x.size());
  ns_.add(x, R, nullptr);
  for (const auto* t : extra_) t->add(x, R, nullptr);
  double m = 0;
  for (int node : body_nodes_[k])
    m -= direction(k, node).dot(Eigen::Vector2d(R[space_.velocity(node, 0)], R[space_.velocity(node, 1)]));
  return m;
}

}  // namespace valvefsi::physics
