#include "apps/flexible_case.hpp"

#include "apps/boundary_data.hpp"
#include "apps/case_mesh.hpp"
#include "apps/flexible_run.hpp"
#include "apps/flow_fields.hpp"
#include "apps/io/summary_json.hpp"
#include "apps/valve_indices.hpp"
#include "apps/valve_run.hpp"
#include "physics/rigid_joint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

namespace valvefsi::app {
namespace fs = std::filesystem;

void run_flexible_case(const cases::CaseConfig& cfg, const RunOptions& opt) {
  check_valve_case(cfg);
  const physics::RigidJoint joint = read_case_joint(cfg);
  const auto& inlet = case_boundary(cfg, "inlet");
  const mesh::ValveChannelGeometry geometry = scaled_valve_channel(cfg.mesh);
  const int N = cfg.beam.segments;

  FlexibleRunParameters p;
  p.setup.mesh_at = [geometry, &cfg](const Eigen::VectorXd& angles) {
    cases::CaseConfig at = cfg;
    at.mesh.valve_channel = geometry;
    at.mesh.valve_channel.leaflet_angles.assign(angles.data(), angles.data() + angles.size());
    at.mesh.size_scale = 1.0;  // already scaled
    return build_case_mesh(at);
  };
  p.setup.fluid = {cfg.fluid.density, cfg.fluid.viscosity, cfg.fluid.supg};
  p.setup.motion = motion_options(cfg);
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
  p.scheme = cfg.time.scheme == cases::TimeScheme::BDF2 ? fem::BdfOrder::Two : fem::BdfOrder::One;
  p.dt = cfg.time.dt, p.end = cfg.time.end;
  p.initial_angles = Eigen::VectorXd::Constant(N, joint.initial);
  p.remesh_quality = cfg.mesh_motion.remesh_quality;
  p.max_step_cuts = cfg.time.max_step_cuts;
  p.newton = newton_settings(cfg);
  for (const auto& pt : cfg.forces.pressure_points) p.pressure_points.emplace_back(pt[0], pt[1]);
  if (cfg.indices.present) p.orifice_point = {cfg.indices.orifice_point[0], cfg.indices.orifice_point[1]};
  if (cfg.contact.present) {
    physics::ContactSettings cs;
    cs.min_gap = cfg.contact.min_gap, cs.search_distance = cfg.contact.search_distance;
    cs.restitution = cfg.contact.restitution;
    p.contact = cs;
  }
  p.wss_profile_times = cfg.output.wss_profile_times;
  p.checkpoint_every = cfg.output.checkpoint_every;
  p.restart = opt.restart;
  p.out = opt.out;
  p.progress_every = opt.quiet ? 0 : cfg.output.progress_every;

  fs::create_directories(opt.out);
  fs::remove(opt.out / "summary.json");
  std::ofstream(opt.out / "case.toml") << cases::to_toml(cfg);
  FieldSeries fields(opt.out);  // a restart's files come from the checkpoint
  p.field_files = &fields.files();
  p.on_step = [&](const FlexibleStep& s) {
    if (s.step == 0 || s.last || (cfg.output.fields_every > 0 && s.step % cfg.output.fields_every == 0))
      fields.write(s.step, s.time, s.disc.space(), s.x);
  };
  io::SummaryJson summary;
  summary.set("case", cfg.name);
  const FlexibleRunResult r = run_or_record_failure(summary, opt.out, [&] { return run_flexible(p); });
  summary.set("status", "completed");
  summary.set("segments", N);
  summary.set("tip_x_max", *std::max_element(r.tip_x.begin(), r.tip_x.end()));
  summary.set("tip_y_min", *std::min_element(r.tip_y.begin(), r.tip_y.end()));
  auto peak = [](const std::vector<double>& v) { return v.empty() ? NAN : *std::max_element(v.begin(), v.end()); };
  summary.set("wss_ventricular_avg_max", peak(r.wss_ventricular_avg));
  summary.set("wss_aortic_avg_max", peak(r.wss_aortic_avg));
  summary.set("wss_ventricular_max", peak(r.wss_ventricular_max));
  summary.set("wss_aortic_max", peak(r.wss_aortic_max));
  if (cfg.contact.present) {
    summary.set("contact_active_steps", r.contact_active_steps);
    summary.set("contact_force_max", r.contact_force_max);
  }
  if (cfg.indices.present) {
    report_indices(summary, opt.out, cfg.indices, contact_run_series(r));
  }
  set_run_counters(summary, r);
  summary.write(opt.out / "summary.json");
  if (!opt.quiet)
    std::printf("%s: %d steps, tip x max %.2f mm, tip y min %.2f mm, %d remeshes, %d Newton iterations (worst %d), %.0f s\n",
                cfg.name.c_str(), r.steps, 1e3 * *std::max_element(r.tip_x.begin(), r.tip_x.end()),
                1e3 * *std::min_element(r.tip_y.begin(), r.tip_y.end()), r.remeshes, r.newton_iterations,
                r.worst_iterations, r.wall_seconds);
}

}  // namespace valvefsi::app
