#include "apps/flexible_case.hpp"

#include "apps/boundary_data.hpp"
#include "apps/case_mesh.hpp"
#include "apps/valve_case.hpp"
#include "apps/valve_indices.hpp"
#include "physics/rigid_joint.hpp"
#include "solver/flexible_leaflet_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace valvefsi::app {
namespace {

solver::FlexibleLeafletSetup flexible_setup(const cases::CaseConfig& cfg, const physics::RigidJoint& joint) {
  const auto& inlet = case_boundary(cfg, "inlet");
  const mesh::ValveChannelGeometry geometry = scaled_valve_channel(cfg.mesh);
  const int N = cfg.beam.segments;
  solver::FlexibleLeafletSetup p;
  p.setup.mesh_at = [geometry, &cfg](const Eigen::VectorXd& angles) {
    cases::CaseConfig at = cfg;
    at.mesh.valve_channel = geometry;
    at.mesh.valve_channel.leaflet_angles.assign(angles.data(), angles.data() + angles.size());
    at.mesh.size_scale = 1.0;  // already scaled
    return build_case_mesh(at);
  };
  p.setup.fluid = {cfg.fluid.density, cfg.fluid.viscosity, cfg.fluid.supg};
  p.setup.motion = motion_options(cfg);
  p.setup.transfer = cfg.mesh_motion.transfer;
  auto& b = p.setup.beam;
  b.hinge = joint.origin;
  b.length = geometry.leaflet_length;  // as meshed
  b.segments = N;
  b.bending_stiffness = cfg.beam.bending_stiffness;
  b.hinge_stiffness = cfg.beam.hinge_stiffness;
  b.mass_per_length = joint.mass / joint.box[0];  // the URDF's mass spread over its box
  b.thickness = joint.box[1];
  b.hinge_angle = cfg.beam.rest_angle.value_or(joint.initial);  // stress-free: straight
  p.setup.coupling.body_group = cfg.body.surface;
  p.setup.no_slip_groups = {"wall"};
  if (const double beta = case_boundary(cfg, "outlet").backflow_stabilisation; beta > 0)
    p.setup.backflow_groups = {{"outlet", beta}};
  if (inlet.type == cases::BoundaryType::Pressure) {
    p.setup.pressure_groups = {{"inlet", [&inlet](double t) { return boundary_pressure(inlet, t); }}};
    if (inlet.backflow_stabilisation > 0) p.setup.backflow_groups.push_back({"inlet", inlet.backflow_stabilisation});
  } else {
    p.inflow = [&inlet](double t) { return inflow_velocity(inlet, Eigen::Vector2d::Zero(), t)[0]; };
  }
  p.initial_angles = Eigen::VectorXd::Constant(N, joint.initial);
  p.remesh_quality = cfg.mesh_motion.remesh_quality;
  p.remesh_lattice.step = cfg.mesh_motion.remesh_angle_step;
  p.remesh_lattice.time_step = cfg.mesh_motion.remesh_time_step;
  for (const auto& pt : cfg.forces.pressure_points) p.pressure_points.emplace_back(pt[0], pt[1]);
  if (cfg.indices.present) p.orifice_point = {cfg.indices.orifice_point[0], cfg.indices.orifice_point[1]};
  if (cfg.contact.present) {
    physics::ContactSettings cs;
    cs.min_gap = cfg.contact.min_gap, cs.search_distance = cfg.contact.search_distance;
    cs.restitution = cfg.contact.restitution;
    p.contact = cs;
  }
  p.wss_profile_times = cfg.output.wss_profile_times;
  p.end_time = cfg.time.end;
  return p;
}

double peak(const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); }

void summarise_flexible(const cases::CaseConfig& cfg, const RunOptions& opt, io::SummaryJson& summary,
                        const SeriesRecorder& r, const solver::RunStatistics& st) {
  const auto tip_x = r.column("tip_x [m]"), tip_y = r.column("tip_y [m]");
  summary.set("segments", cfg.beam.segments);
  summary.set("tip_x_max", peak(tip_x));
  summary.set("tip_y_min", *std::min_element(tip_y.begin(), tip_y.end()));
  for (const char* face : {"wss_ventricular", "wss_aortic"}) {
    summary.set(std::string(face) + "_avg_max", peak(r.column(std::string(face) + "_avg [Pa]")));
    summary.set(std::string(face) + "_max", peak(r.column(std::string(face) + "_max [Pa]")));
  }
  if (cfg.indices.present) {
    std::vector<bool> closed;
    for (double c : r.column("closed")) closed.push_back(c != 0);
    report_indices(summary, opt.out, cfg.indices, valve_run_series(r, closed));
  }
  if (!opt.quiet)
    std::printf("%s: %d steps, tip x max %.2f mm, tip y min %.2f mm, %d remeshes, %ld Newton iterations (worst %d), %.0f s\n",
                cfg.name.c_str(), st.steps, 1e3 * peak(tip_x), 1e3 * *std::min_element(tip_y.begin(), tip_y.end()),
                st.remeshes, st.newton_iterations, st.worst_newton_iterations, st.wall_seconds);
}

}  // namespace

void run_flexible_case(const cases::CaseConfig& cfg, const RunOptions& opt) {
  check_valve_case(cfg);
  const physics::RigidJoint joint = read_case_joint(cfg);
  solver::FlexibleLeafletProblem problem(flexible_setup(cfg, joint));
  run_problem(problem, stepper_settings(cfg, opt, solver::Predictor::Previous), cfg, opt,
              [&](io::SummaryJson& s, const SeriesRecorder& r, const solver::RunStatistics& st) {
                summarise_flexible(cfg, opt, s, r, st);
              });
}

}  // namespace valvefsi::app
