#include "physics/solution_transfer.hpp"

#include "mesh/point_locator.hpp"
#include "physics/divergence_free_projection.hpp"
#include "physics/flow_functionals.hpp"

#include <algorithm>

namespace valvefsi::physics {

namespace {

Eigen::VectorXd projected(const TaylorHoodSpace& from, const Eigen::VectorXd& x_from, const TaylorHoodSpace& to,
                          int to_size, TransferReport* report) {
  const mesh::GalerkinTransfer transfer(from.mesh(), to.mesh());
  Eigen::MatrixXd u(from.mesh().num_nodes(), 2);
  for (int i = 0; i < from.mesh().num_nodes(); ++i)
    for (int k = 0; k < 2; ++k) u(i, k) = x_from[from.velocity(i, k)];
  const Eigen::MatrixXd v = transfer.apply(u);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(to_size);
  for (int i = 0; i < to.mesh().num_nodes(); ++i)
    for (int k = 0; k < 2; ++k) x[to.velocity(i, k)] = v(i, k);
  if (report) *report = TransferReport{.nodes = to.mesh().num_nodes(), .located_cells = transfer.stats().located_cells};
  return x;
}

}  // namespace

Eigen::VectorXd transfer_velocity(const TaylorHoodSpace& from, const Eigen::VectorXd& x_from, const TaylorHoodSpace& to,
                                  int to_size, mesh::TransferMethod method, TransferReport* report,
                                  const std::vector<std::string>& open_groups) {
  if (method == mesh::TransferMethod::Projection) return projected(from, x_from, to, to_size, report);
  if (method == mesh::TransferMethod::DivergenceFreeProjection) {
    Eigen::VectorXd x = projected(from, x_from, to, to_size, report);
    make_divergence_free(to, x, open_groups);
    return x;
  }
  const mesh::PointLocator locator(from.mesh());
  Eigen::VectorXd x = Eigen::VectorXd::Zero(to_size);
  TransferReport r;
  const auto& nodes = to.mesh().nodes;
  r.nodes = static_cast<int>(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    double d = 0;
    const auto at = locator.nearest(nodes[i], &d);
    if (d > 0) ++r.outside, r.max_outside_distance = std::max(r.max_outside_distance, d);
    const Eigen::Vector2d u = velocity_at(from, x_from, at);
    x[to.velocity(static_cast<int>(i), 0)] = u[0];
    x[to.velocity(static_cast<int>(i), 1)] = u[1];
  }
  if (report) *report = r;
  return x;
}

}  // namespace valvefsi::physics
