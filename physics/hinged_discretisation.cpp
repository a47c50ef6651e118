#include "physics/hinged_discretisation.hpp"

#include <set>
#include <stdexcept>

namespace valvefsi::physics {

HingedDiscretisation::HingedDiscretisation(const HingedSetup& setup, const Eigen::VectorXd& q)
    : HingedDiscretisation(setup, q, setup.mesh_at(q)) {}

HingedDiscretisation::HingedDiscretisation(const HingedSetup& setup, const Eigen::VectorXd& q, mesh::Mesh mesh)
    : setup_(setup), q_ref_(q), mesh_(std::make_unique<mesh::Mesh>(std::move(mesh))) {
  if (q.size() != int(setup.bodies.size())) throw std::invalid_argument("HingedDiscretisation: one coordinate per body");
  space_ = std::make_unique<TaylorHoodSpace>(*mesh_, layout_);
  ns_ = std::make_unique<NavierStokes>(*space_, setup.fluid);
  std::vector<std::string> groups;
  std::vector<HingeParameters> bodies = setup.bodies;
  for (std::size_t k = 0; k < bodies.size(); ++k) groups.push_back(bodies[k].body_group), bodies[k].reference_angle = q[k];
  motion_ = std::make_unique<mesh::MeshMotion>(*mesh_, groups, setup.motion);
  hinged_ = std::make_unique<HingedFlow>(*mesh_, *space_, *ns_, *motion_, layout_, bodies);
  for (const auto& [group, beta] : setup.backflow_groups) {
    backflow_.push_back(std::make_unique<BackflowStabilisation>(*space_, std::vector<std::string>{group},
                                                                setup.fluid.density, beta));
    hinged_->add_fluid_term(backflow_.back().get());
  }
  for (const auto& pg : setup.pressure_groups) {
    pressure_.push_back(std::make_unique<BoundaryPressure>(*space_, std::vector<std::string>{pg.first}));
    hinged_->add_fluid_term(pressure_.back().get());
  }
  const std::set<int> body(hinged_->body_nodes().begin(), hinged_->body_nodes().end());
  for (const auto& g : setup.no_slip_groups)
    for (int node : mesh_->nodes_on(mesh_->tag(g)))
      if (!body.count(node)) walls_.add(space_->velocity(node, 0), 0.0), walls_.add(space_->velocity(node, 1), 0.0);
  J_ = hinged_->make_matrix();
}

std::vector<Eigen::Vector2d> HingedDiscretisation::positions_at(const Eigen::VectorXd& q,
                                                                 const Eigen::VectorXd& q_current) {
  hinged_->place_mesh(q);
  std::vector<Eigen::Vector2d> x = mesh_->nodes;
  hinged_->place_mesh(q_current);
  return x;
}

Eigen::VectorXd HingedDiscretisation::transfer_from(HingedDiscretisation& old, const Eigen::VectorXd& x_old,
                                                    const Eigen::VectorXd& q_old, TransferReport* report) {
  old.hinged().place_mesh(q_old);
  hinged_->place_mesh(q_old);
  Eigen::VectorXd x = transfer_velocity(old.space(), x_old, *space_, size(), setup_.transfer, report);
  for (int k = 0; k < hinged_->bodies(); ++k) x[hinged_->angle_dof(k)] = x_old[old.hinged().angle_dof(k)];
  return x;
}

double HingedDiscretisation::quality_at(const Eigen::VectorXd& q) {
  return motion_->min_quality_after(hinged_->mesh_displacement(q));
}

void HingedDiscretisation::set_time(double t) {
  for (std::size_t k = 0; k < pressure_.size(); ++k) pressure_[k]->set_pressure(setup_.pressure_groups[k].second(t));
}

}  // namespace valvefsi::physics
