#include "physics/hinged_flow.hpp"

#include "fem/differenced_columns.hpp"

#include <algorithm>
#include <cmath>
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
  for (std::size_t k = 0; k < p_.size(); ++k) {
    RigidHingeBodyParameters b;
    b.hinge = p_[k].hinge, b.inertia = p_[k].inertia;
    body_models_.push_back(std::make_unique<RigidHingeBody>(b, theta_ + int(k)));
  }
}

fem::CscMatrix HingedFlow::make_matrix() const {
  std::vector<std::vector<int>> groups;
  ns_.add_couplings(groups);
  const int K = bodies(), n = theta_ + K;
  std::vector<std::pair<int, int>> entries;
  for (int k = 0; k < K; ++k) {
    // Body row: every column the fluid rows of its nodes reach (every unknown of a cell with
    // one of its velocity unknowns); q column: every row.
    std::vector<char> on_body(n, 0);
    for (int node : body_nodes_[k]) on_body[space_.velocity(node, 0)] = on_body[space_.velocity(node, 1)] = 1;
    std::set<int> reach;
    for (const auto& g : groups)
      if (std::any_of(g.begin(), g.end(), [&](int d) { return d >= 0 && on_body[d]; }))
        for (int d : g)
          if (d >= 0) reach.insert(d);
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
  for (std::size_t k = 0; k < body_.size(); ++k) body_models_[k]->follow(body_[k]);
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

Eigen::VectorXd HingedFlow::mesh_displacement(const Eigen::VectorXd& q) {
  if (unit_motion_.empty())
    for (const auto& b : p_) {
      if (b.prismatic) {
        unit_motion_.push_back(motion_.solve(motion_.rigid_motion_data(b.body_group, b.hinge, 0.0, b.axis)));
        continue;
      }
      // g_c = X − c: the rotation rate's data at a quarter turn is −(X − c) (to cos(π/2) = 6e-17
      // of g_s); g_s = e_z × (X − c), its data at 0.
      unit_motion_.push_back(-motion_.solve(motion_.rigid_rotation_rate_data(b.body_group, b.hinge, M_PI / 2)));
      unit_motion_.push_back(motion_.solve(motion_.rigid_rotation_rate_data(b.body_group, b.hinge, 0.0)));
    }
  const Eigen::VectorXd g = body_displacement(q);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(g.size());
  for (int k = 0, u = 0; k < bodies(); ++k) {
    const double dq = q[k] - p_[k].reference_angle;
    if (p_[k].prismatic) d += dq * unit_motion_[u++];
    else d += (std::cos(dq) - 1) * unit_motion_[u] + std::sin(dq) * unit_motion_[u + 1], u += 2;
  }
  motion_.impose_boundary(d, g);
  return d;
}

void HingedFlow::place_mesh(const Eigen::VectorXd& q) {
  const Eigen::VectorXd d = mesh_displacement(q);
  for (int i = 0; i < mesh_.num_nodes(); ++i) mesh_.nodes[i] = reference_[i] + d.segment<2>(2 * i);
}

void HingedFlow::move_mesh(const Eigen::VectorXd& q) {
  place_mesh(q);
  bdf_mesh_velocity(fluid_, mesh_.nodes, x_now_, x_before_, w_);
  ns_.set_mesh_velocity(&w_);
}

void HingedFlow::configure(const Eigen::VectorXd& x) {
  move_mesh(coordinates(x));
  // The surface velocity u_i = q̇ ∂x_i/∂q (or the mesh velocity w_i), its residual to the
  // body's row with the weight ∂x_i/∂q.
  slaved_.clear();
  for (int k = 0; k < bodies(); ++k) {
    const double q = x[theta_ + k];
    const double qdot = prescribed_ ? thetadot_given_ : body_[k] ? body_[k]->velocity(q) : 0.0;
    for (int node : body_nodes_[k]) {
      const Eigen::Vector2d d = direction(k, node);
      const Eigen::Vector2d ub =
          p_[k].surface_velocity_from_mesh ? Eigen::Vector2d(w_.segment<2>(2 * node)) : Eigen::Vector2d(qdot * d);
      slaved_.add({space_.velocity(node, 0), space_.velocity(node, 1)}, ub, {{theta_ + k, d}});
    }
  }
}

void HingedFlow::evaluate(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const {
  F.setZero(x.size());
  if (J) J->set_zero();
  ns_.add(x, F, J);  // unreduced: the rows of the body nodes hold the reactions
  for (const auto* t : extra_) t->add(x, F, J);
  for (const auto& b : body_models_) b->add(x, F, J);
  slaved_.apply(x, F, J);
  if (prescribed_) prescribed_rows_.apply(x, F, J);
  if (bc_) bc_->apply(x, F, J);
}

void HingedFlow::prescribe_motion(double theta, double thetadot) {
  if (bodies() != 1) throw std::logic_error("HingedFlow::prescribe_motion: partitioned coupling of one body only");
  prescribed_ = true;
  thetadot_given_ = thetadot;
  prescribed_rows_.clear();
  prescribed_rows_.add(theta_, theta);
}

void HingedFlow::assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) {
  const auto configured = [this](const Eigen::VectorXd& v, Eigen::VectorXd& R, fem::CscMatrix* Jv) {
    configure(v);
    evaluate(v, R, Jv);
  };
  // With a prescribed motion θ is fixed by its own row: its column (zero off the diagonal) is
  // not needed.
  if (!J || prescribed_) return configured(x, F, J);
  std::vector<int> columns;
  std::vector<double> steps;
  for (int k = 0; k < bodies(); ++k) columns.push_back(theta_ + k), steps.push_back(p_[k].angle_step);
  fem::assemble_with_differenced_columns(x, F, *J, columns, steps, configured);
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
