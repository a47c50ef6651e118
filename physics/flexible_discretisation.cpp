#include "physics/flexible_discretisation.hpp"

#include <set>

namespace valvefsi::physics {

FlexibleDiscretisation::FlexibleDiscretisation(const FlexibleSetup& setup, const Eigen::VectorXd& angles)
    : FlexibleDiscretisation(setup, angles, setup.mesh_at(angles)) {}

FlexibleDiscretisation::FlexibleDiscretisation(const FlexibleSetup& setup, const Eigen::VectorXd& angles, mesh::Mesh mesh)
    : setup_(setup), reference_(angles), mesh_(std::make_unique<mesh::Mesh>(std::move(mesh))) {
  space_ = std::make_unique<TaylorHoodSpace>(*mesh_, layout_);
  ns_ = std::make_unique<NavierStokes>(*space_, setup.fluid);
  motion_ = std::make_unique<mesh::MeshMotion>(*mesh_, std::vector<std::string>{setup.coupling.body_group}, setup.motion);
  beam_ = std::make_unique<BeamSegmentLeaflet>(setup.beam, layout_);
  flow_ = std::make_unique<FlexibleLeafletFlow>(*mesh_, *space_, *ns_, *motion_, *beam_, angles, setup.coupling);
  for (const auto& [group, beta] : setup.backflow_groups) {
    backflow_.push_back(std::make_unique<BackflowStabilisation>(*space_, std::vector<std::string>{group},
                                                                setup.fluid.density, beta));
    flow_->add_fluid_term(backflow_.back().get());
  }
  for (const auto& pg : setup.pressure_groups) {
    pressure_.push_back(std::make_unique<BoundaryPressure>(*space_, std::vector<std::string>{pg.first}));
    flow_->add_fluid_term(pressure_.back().get());
  }
  const std::set<int> body(flow_->body_nodes().begin(), flow_->body_nodes().end());
  for (const auto& g : setup.no_slip_groups)
    for (int node : mesh_->nodes_on(mesh_->tag(g)))
      if (!body.count(node)) walls_.add(space_->velocity(node, 0), 0.0), walls_.add(space_->velocity(node, 1), 0.0);
  J_ = flow_->make_matrix(layout_.total());
}

std::vector<Eigen::Vector2d> FlexibleDiscretisation::positions_at(const Eigen::VectorXd& theta,
                                                                  const Eigen::VectorXd& theta_current) {
  flow_->place_mesh(theta);
  std::vector<Eigen::Vector2d> x = mesh_->nodes;
  flow_->place_mesh(theta_current);
  return x;
}

Eigen::VectorXd FlexibleDiscretisation::transfer_from(FlexibleDiscretisation& old, const Eigen::VectorXd& x_old,
                                                      TransferReport* report) {
  const Eigen::VectorXd theta = old.beam().angles(x_old);
  old.flow().place_mesh(theta);
  flow_->place_mesh(theta);
  Eigen::VectorXd x = transfer_velocity(old.space(), x_old, *space_, size(), setup_.transfer, report);
  x.segment(beam_->offset(), beam_->segments()) = theta;
  return x;
}

double FlexibleDiscretisation::quality_at(const Eigen::VectorXd& theta) {
  return motion_->min_quality_after(motion_->solve(flow_->body_displacement(theta)));
}

void FlexibleDiscretisation::set_time(double t) {
  for (std::size_t k = 0; k < pressure_.size(); ++k) pressure_[k]->set_pressure(setup_.pressure_groups[k].second(t));
}

}  // namespace valvefsi::physics
