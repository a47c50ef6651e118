#include "physics/hinged_discretisation.hpp"

#include <set>

namespace valvefsi::physics {

HingedDiscretisation::HingedDiscretisation(const HingedSetup& setup, double theta)
    : HingedDiscretisation(setup, theta, setup.mesh_at(theta)) {}

HingedDiscretisation::HingedDiscretisation(const HingedSetup& setup, double theta, mesh::Mesh mesh)
    : setup_(setup), theta_ref_(theta), mesh_(std::make_unique<mesh::Mesh>(std::move(mesh))) {
  space_ = std::make_unique<TaylorHoodSpace>(*mesh_, layout_);
  ns_ = std::make_unique<NavierStokes>(*space_, setup.fluid);
  motion_ = std::make_unique<mesh::MeshMotion>(*mesh_, std::vector<std::string>{setup.hinge.body_group}, setup.motion);
  HingeParameters p = setup.hinge;
  p.reference_angle = theta;
  hinged_ = std::make_unique<HingedFlow>(*mesh_, *space_, *ns_, *motion_, layout_, p);
  for (const auto& [group, beta] : setup.backflow_groups) {
    backflow_.push_back(std::make_unique<BackflowStabilisation>(*space_, std::vector<std::string>{group},
                                                                setup.fluid.density, beta));
    hinged_->add_fluid_term(backflow_.back().get());
  }
  const std::set<int> body(hinged_->body_nodes().begin(), hinged_->body_nodes().end());
  for (const auto& g : setup.no_slip_groups)
    for (int node : mesh_->nodes_on(mesh_->tag(g)))
      if (!body.count(node)) walls_.add(space_->velocity(node, 0), 0.0), walls_.add(space_->velocity(node, 1), 0.0);
  J_ = hinged_->make_matrix();
}

std::vector<Eigen::Vector2d> HingedDiscretisation::positions_at(double theta, double theta_current) {
  hinged_->move_mesh(theta);
  std::vector<Eigen::Vector2d> x = mesh_->nodes;
  hinged_->move_mesh(theta_current);
  return x;
}

Eigen::VectorXd HingedDiscretisation::transfer_from(HingedDiscretisation& old, const Eigen::VectorXd& x_old,
                                                    double theta_old, TransferReport* report) {
  old.hinged().move_mesh(theta_old);
  hinged_->move_mesh(theta_old);
  Eigen::VectorXd x = transfer_velocity(old.space(), x_old, *space_, size(), report);
  x[hinged_->angle_dof()] = x_old[old.hinged().angle_dof()];
  return x;
}

double HingedDiscretisation::quality_at(double theta) {
  return motion_->min_quality_after(motion_->solve(hinged_->body_displacement(theta)));
}

}  // namespace valvefsi::physics
