#include "physics/flexible_leaflet_flow.hpp"

#include "fem/differenced_columns.hpp"

#include <algorithm>
#include <limits>
#include <set>

namespace valvefsi::physics {

FlexibleLeafletFlow::FlexibleLeafletFlow(mesh::Mesh& mesh, const TaylorHoodSpace& space, NavierStokes& ns,
                                         mesh::MeshMotion& motion, BeamSegmentLeaflet& beam,
                                         const Eigen::VectorXd& reference_angles, FlexibleLeafletParameters p)
    : mesh_(mesh), space_(space), ns_(ns), motion_(motion), beam_(beam), p_(std::move(p)),
      body_nodes_(mesh.nodes_on(mesh.tag(p_.body_group))), reference_(motion.reference().nodes),
      w_(Eigen::VectorXd::Zero(2 * mesh.num_nodes())) {
  // Each surface node to the segment whose face it lies on: among the segments it projects
  // onto, the one from whose centre line it is nearest to t/2 away (at a joint's concave side
  // the neighbour's line is nearer than t/2, so plain nearest-segment would be wrong there);
  // nodes that project onto none (behind the root) go to the nearest segment.
  const auto joints = beam_.joints(reference_angles);
  const double half = beam_.parameters().thickness / 2, dl = beam_.segment_length();
  for (int node : body_nodes_) {
    const Eigen::Vector2d X = reference_[node];
    Attachment best{-1, 0, 0}, nearest{0, 0, 0};
    double best_score = std::numeric_limits<double>::infinity(), dmin = best_score;
    for (int i = 0; i < beam_.segments(); ++i) {
      const Eigen::Vector2d a = joints[i], t = (joints[i + 1] - a) / dl, n(-t[1], t[0]);
      const double s = (X - a).dot(t), off = (X - a).dot(n);
      if (s >= -1e-9 * dl && s <= dl * (1 + 1e-9) && std::abs(std::abs(off) - half) < best_score)
        best_score = std::abs(std::abs(off) - half), best = {i, s, off};
      const double d = (X - (a + std::clamp(s, 0.0, dl) * t)).norm();
      if (d < dmin) dmin = d, nearest = {i, s, off};
    }
    attach_.push_back(best.segment >= 0 ? best : nearest);
  }
}

Eigen::Vector2d FlexibleLeafletFlow::surface_point(int k, const Eigen::VectorXd& theta) const {
  const auto& a = attach_[k];
  return beam_.point(theta, a.segment, a.s, a.n);
}

fem::CscMatrix FlexibleLeafletFlow::make_matrix(int size) const {
  std::vector<std::vector<int>> groups;
  ns_.add_couplings(groups);
  beam_.add_couplings(groups);
  const int o = beam_.offset(), N = beam_.segments();
  const fem::CscMatrix fluid = fem::CscMatrix::from_couplings(size, groups);
  std::set<int> reach;
  for (int node : body_nodes_)
    for (int i = 0; i < 2; ++i) fluid.for_each_in_row(space_.velocity(node, i), [&](int c, double) { reach.insert(c); });
  std::vector<std::pair<int, int>> entries;
  for (int j = 0; j < N; ++j)
    for (int c : reach) entries.emplace_back(o + j, c);
  for (int r = 0; r < size; ++r)
    for (int j = 0; j < N; ++j) entries.emplace_back(r, o + j);
  return fem::CscMatrix::from_couplings(size, groups, entries);
}

void FlexibleLeafletFlow::start_step(const TimeLevels& fluid, const std::vector<Eigen::Vector2d>* x_now,
                                     const std::vector<Eigen::Vector2d>* x_before) {
  fluid_ = fluid;
  x_now_ = x_now;
  x_before_ = x_before;
  ns_.set_time_levels(fluid_);
}

Eigen::VectorXd FlexibleLeafletFlow::body_displacement(const Eigen::VectorXd& theta) const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * mesh_.num_nodes());
  for (std::size_t k = 0; k < body_nodes_.size(); ++k)
    g.segment<2>(2 * body_nodes_[k]) = surface_point(int(k), theta) - reference_[body_nodes_[k]];
  return g;
}

void FlexibleLeafletFlow::place_mesh(const Eigen::VectorXd& theta) {
  const Eigen::VectorXd d = motion_.solve(body_displacement(theta));
  for (int i = 0; i < mesh_.num_nodes(); ++i) mesh_.nodes[i] = reference_[i] + d.segment<2>(2 * i);
}

void FlexibleLeafletFlow::move_mesh(const Eigen::VectorXd& theta) {
  place_mesh(theta);
  bdf_mesh_velocity(fluid_, mesh_.nodes, x_now_, x_before_, w_);
  ns_.set_mesh_velocity(&w_);
}

void FlexibleLeafletFlow::configure(const Eigen::VectorXd& x) {
  const Eigen::VectorXd theta = beam_.angles(x);
  move_mesh(theta);
  const Eigen::VectorXd rates = beam_.angle_rates(theta);
  slaved_.clear();
  for (std::size_t k = 0; k < body_nodes_.size(); ++k) {
    const auto& a = attach_[k];
    const int node = body_nodes_[k];
    std::vector<std::pair<int, fem::SlavedRows::Weights>> masters;
    for (int j = 0; j <= a.segment; ++j) masters.emplace_back(beam_.offset() + j, beam_.dpoint(theta, a.segment, a.s, a.n, j));
    Eigen::Vector2d ub = Eigen::Vector2d::Zero();
    if (p_.surface_velocity_from_mesh)
      ub = w_.segment<2>(2 * node);
    else
      for (int j = 0; j <= a.segment; ++j) ub += rates[j] * masters[j].second;
    slaved_.add({space_.velocity(node, 0), space_.velocity(node, 1)}, ub, std::move(masters));
  }
}

void FlexibleLeafletFlow::coupled_terms(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) const {
  F.setZero(x.size());
  if (J) J->set_zero();
  ns_.add(x, F, J);  // unreduced: the body nodes' rows hold the reactions
  for (const auto* t : extra_) t->add(x, F, J);
  slaved_.apply(x, F, J);
  if (bc_) bc_->apply(x, F, J);
}

void FlexibleLeafletFlow::assemble(const Eigen::VectorXd& x, Eigen::VectorXd& F, fem::CscMatrix* J) {
  const auto configured = [this](const Eigen::VectorXd& v, Eigen::VectorXd& R, fem::CscMatrix* Jv) {
    configure(v);
    coupled_terms(v, R, Jv);
  };
  if (J) {
    std::vector<int> columns;
    for (int j = 0; j < beam_.segments(); ++j) columns.push_back(beam_.offset() + j);
    fem::assemble_with_differenced_columns(x, F, *J, columns, std::vector<double>(columns.size(), p_.angle_step),
                                           configured);
  } else {
    configured(x, F, nullptr);
  }
  beam_.add(x, F, J);  // springs, inertia, loads: exact
}

}  // namespace valvefsi::physics
