#include "apps/valve_run.hpp"

#include "apps/valve_indices.hpp"

#include "apps/boundary_data.hpp"
#include "apps/case_mesh.hpp"
#include "apps/flow_fields.hpp"
#include "apps/hinged_run.hpp"
#include "apps/io/progress_line.hpp"
#include "apps/io/summary_json.hpp"
#include "apps/valve_indices.hpp"
#include "physics/rigid_joint.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

namespace valvefsi::app {
namespace fs = std::filesystem;
using cases::CaseConfig;

const cases::BoundaryConfig& case_boundary(const CaseConfig& c, const std::string& name) {
  for (const auto& b : c.boundaries)
    if (b.name == name) return b;
  throw cases::CaseError(c.file.string(), "boundary." + name, "missing");
}

// What the valve loops support, checked before any work: a plug inflow along +x at the
// inlet (or, for a [beam] leaflet, a pressure inlet), a natural outlet, no-slip walls.
void check_valve_case(const CaseConfig& c) {
  const std::string f = c.file.string();
  const auto& in = case_boundary(c, "inlet");
  if (in.type != cases::BoundaryType::Pressure) {  // a pressure inlet: [beam] only (read_case checks)
    if (in.type != cases::BoundaryType::Velocity)
      throw cases::CaseError(f, "boundary.inlet.type", "a valve case needs a velocity (or, with [beam], pressure) inlet");
    if (in.profile != cases::Profile::Uniform)
      throw cases::CaseError(f, "boundary.inlet.profile", "a valve case takes a plug inflow, \"uniform\"");
    if (in.direction != std::array<double, 2>{1.0, 0.0})
      throw cases::CaseError(f, "boundary.inlet.direction", "a valve case's inflow is along +x, [1, 0]");
  }
  if (case_boundary(c, "outlet").type != cases::BoundaryType::DoNothing)
    throw cases::CaseError(f, "boundary.outlet.type", "a valve case needs a zero-traction outlet, \"do_nothing\"");
  if (case_boundary(c, "wall").type != cases::BoundaryType::NoSlip)
    throw cases::CaseError(f, "boundary.wall.type", "the channel walls are \"no_slip\"");
}

physics::RigidJoint read_case_joint(const CaseConfig& c) {
  try {
    return physics::read_joint(c.body.urdf, c.body.joint);
  } catch (const std::exception& e) {
    throw cases::CaseError(c.file.string(), "body.urdf", e.what());
  }
}

mesh::MeshMotionOptions motion_options(const CaseConfig& c) {
  mesh::MeshMotionOptions m;
  m.model = c.mesh_motion.model, m.stiffening = c.mesh_motion.stiffening, m.poisson_ratio = c.mesh_motion.poisson_ratio;
  return m;
}

fem::NewtonSettings newton_settings(const CaseConfig& c) {
  return {c.newton.rtol, c.newton.atol, c.newton.max_iterations, 1e8, c.newton.reuse_factorization,
          c.newton.reuse_contraction, c.newton.max_backtracks};
}

namespace {

// Angle statistics of the last full inflow period (or of the whole run without a period).
struct CycleStatistics {
  int cycles = 0;
  double period = 0, start = 0;  // of the last full period
  double theta_max = NAN, t_theta_max = NAN, theta_min = NAN, cycle_difference = NAN;
  double dp_max = NAN, dp_min = NAN;
  std::vector<double> cycle_theta_max;  // every full period's θ_max
};

double interpolate(const std::vector<double>& t, const std::vector<double>& v, double at) {
  auto it = std::lower_bound(t.begin(), t.end(), at);
  if (it == t.begin()) return v.front();
  if (it == t.end()) return v.back();
  const std::size_t k = it - t.begin();
  const double s = (at - t[k - 1]) / (t[k] - t[k - 1]);
  return (1 - s) * v[k - 1] + s * v[k];
}

CycleStatistics cycle_statistics(const HingedRunResult& r, double period, double t0_state, double theta0) {
  CycleStatistics s;
  if (r.time.empty()) return s;
  const double end = r.time.back();
  s.period = period > 0 ? period : end;
  s.cycles = std::max(1, int(std::floor(end / s.period + 1e-9)));
  // The series with the initial state prepended, so cycle 1 starts at t = 0.
  std::vector<double> t = {t0_state}, th = {theta0};
  t.insert(t.end(), r.time.begin(), r.time.end());
  th.insert(th.end(), r.theta.begin(), r.theta.end());
  const double eps = 1e-9 * s.period;
  for (int c = 0; c < s.cycles; ++c) {
    double m = -1e300;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] >= c * s.period - eps && t[k] <= (c + 1) * s.period + eps) m = std::max(m, th[k]);
    s.cycle_theta_max.push_back(m);
  }
  s.start = (s.cycles - 1) * s.period;
  s.theta_max = -1e300, s.theta_min = 1e300, s.dp_max = -1e300, s.dp_min = 1e300;
  double diff = 0;
  for (std::size_t k = 0; k < r.time.size(); ++k) {
    const double tk = r.time[k];
    if (tk < s.start - eps || tk > s.start + s.period + eps) continue;
    if (r.theta[k] > s.theta_max) s.theta_max = r.theta[k], s.t_theta_max = tk - s.start;
    s.theta_min = std::min(s.theta_min, r.theta[k]);
    if (std::isfinite(r.pressure_difference[k]))
      s.dp_max = std::max(s.dp_max, r.pressure_difference[k]), s.dp_min = std::min(s.dp_min, r.pressure_difference[k]);
    if (s.cycles >= 2) diff = std::max(diff, std::abs(r.theta[k] - interpolate(t, th, tk - s.period)));
  }
  if (s.cycles >= 2) s.cycle_difference = diff;
  if (s.dp_max < -1e299) s.dp_max = s.dp_min = NAN;
  return s;
}

}  // namespace

void run_valve_case(const CaseConfig& cfg, const RunOptions& opt) {
  check_valve_case(cfg);
  const physics::RigidJoint joint = read_case_joint(cfg);
  const auto& inlet = case_boundary(cfg, "inlet");
  const bool block = joint.type == physics::RigidJoint::Type::Prismatic;

  HingedRunParameters p;
  // Every mesh (first and remeshed) goes through the case-mesh checks (groups, orientation).
  if (block) {
    const mesh::BlockChannelGeometry geometry = scaled_block_channel(cfg.mesh);
    p.setup.mesh_at = [geometry, joint, &cfg](const Eigen::VectorXd& q) {
      const double s = q[0];
      cases::CaseConfig at = cfg;
      at.mesh.block_channel = geometry;
      at.mesh.block_channel.block_x = joint.origin[0] + s * joint.axis[0];
      at.mesh.size_scale = 1.0;  // already scaled
      return build_case_mesh(at);
    };
    p.setup.hinge().prismatic = true;
    p.setup.hinge().axis = joint.axis;
  } else {
    const mesh::ValveChannelGeometry geometry = scaled_valve_channel(cfg.mesh);
    p.setup.mesh_at = [geometry, &cfg](const Eigen::VectorXd& q) {
      mesh::ValveChannelGeometry g = geometry;
      g.theta = q[0];
      cases::CaseConfig at = cfg;
      at.mesh.valve_channel = g;
      at.mesh.size_scale = 1.0;  // already scaled
      return build_case_mesh(at);
    };
  }
  p.setup.fluid = {cfg.fluid.density, cfg.fluid.viscosity, cfg.fluid.supg};
  p.setup.motion = motion_options(cfg);
  p.setup.hinge().hinge = joint.origin;
  p.setup.hinge().inertia = block ? joint.mass : joint.inertia;
  if (!block) {
    p.leaflet_length = cfg.mesh.valve_channel.leaflet_length, p.leaflet_thickness = cfg.mesh.valve_channel.leaflet_thickness;
    p.wss_profile_times = cfg.output.wss_profile_times;
  }
  p.setup.hinge().body_group = cfg.body.surface;
  p.setup.no_slip_groups = {"wall"};
  if (const double beta = case_boundary(cfg, "outlet").backflow_stabilisation; beta > 0)
    p.setup.backflow_groups = {{"outlet", beta}};
  p.inflow = [&inlet](double t) { return inflow_velocity(inlet, Eigen::Vector2d::Zero(), t)[0]; };
  p.scheme = cfg.time.scheme == cases::TimeScheme::BDF2 ? fem::BdfOrder::Two : fem::BdfOrder::One;
  if (cfg.body.integrator == cases::BodyConfig::Integrator::Family) {
    p.body_family = physics::NewmarkFamily{cfg.body.alpha, cfg.body.beta, cfg.body.gamma};
    p.setup.hinge().surface_velocity_from_mesh = true;  // the fluid sees (xⁿ⁺¹ − xⁿ)/Δt, as in the thesis
  }
  {
    const auto& k = cfg.coupling;
    using M = cases::CouplingConfig::Mode;
    p.coupling.mode = k.mode == M::Explicit   ? fem::CouplingMode::Explicit
                      : k.mode == M::Relaxed  ? fem::CouplingMode::Relaxed
                      : k.mode == M::Derivative ? fem::CouplingMode::Derivative
                                                : fem::CouplingMode::Monolithic;
    p.coupling.omega = k.omega, p.coupling.delta = k.delta, p.coupling.relative_drop = k.relative_drop;
    p.coupling.absolute_tolerance = k.absolute_tolerance, p.coupling.max_subiterations = k.max_subiterations;
  }
  p.dt = cfg.time.dt, p.end = cfg.time.end;
  p.initial_angle = joint.initial, p.lower = joint.lower, p.upper = joint.upper;
  p.remesh_quality = cfg.mesh_motion.remesh_quality;
  p.max_step_cuts = cfg.time.max_step_cuts;
  p.newton = newton_settings(cfg);
  for (const auto& pt : cfg.forces.pressure_points) p.pressure_points.emplace_back(pt[0], pt[1]);
  if (cfg.indices.present) p.orifice_point = {cfg.indices.orifice_point[0], cfg.indices.orifice_point[1]};
  p.out = opt.out;
  p.checkpoint_every = cfg.output.checkpoint_every;
  p.restart = opt.restart;

  fs::create_directories(opt.out);
  fs::remove(opt.out / "summary.json");
  std::ofstream(opt.out / "case.toml") << cases::to_toml(cfg);
  FieldSeries fields(opt.out);  // a restart's files come from the checkpoint
  p.field_files = &fields.files();
  std::unique_ptr<io::ProgressLine> progress;  // from the first step this process runs (a restart's estimate is its own)
  p.on_step = [&](const HingedStep& s) {
    if (s.step == 0 || s.last || (cfg.output.fields_every > 0 && s.step % cfg.output.fields_every == 0))
      fields.write(s.step, s.time, s.disc.space(), s.x);
    if (!progress) progress = std::make_unique<io::ProgressLine>(cfg.time.end, s.step == 0 ? 0.0 : s.time - s.dt);
    if (!opt.quiet && s.step > 0 && (s.step % cfg.output.progress_every == 0 || s.last || s.remeshed)) {
      std::string line = progress->format(s.step, s.time, s.newton.iterations, s.newton.residual_norms.back(),
                                          progress->elapsed_seconds());
      std::printf("%s  %s %.2f %s%s%s\n", line.c_str(), block ? "s" : "theta", s.body.q * (block ? 1000 : 180 / M_PI),
                  block ? "mm" : "deg", s.on_stop ? " (on stop)" : "",
                  s.remeshed ? "  remeshed" : "");
      std::fflush(stdout);
    }
  };

  io::SummaryJson summary;
  summary.set("case", cfg.name);
  const HingedRunResult r = run_or_record_failure(summary, opt.out, [&] { return run_hinged(p); });
  const double period = inlet.time_function == cases::TimeFunction::AorticPulse ? inlet.period : 0.0;
  const auto cs = cycle_statistics(r, period, 0.0, joint.initial);
  const double deg = 180 / M_PI;
  summary.set("status", "completed");
  summary.set("cycles", cs.cycles);
  summary.set("period", cs.period);
  if (block) {  // a slide: positions in m, no angle statistics
    summary.set("position_max_m", r.theta_max());
    summary.set("position_min_m", r.theta_min());
  } else {
    summary.set("theta_max_deg", cs.theta_max * deg);
    summary.set("t_theta_max", cs.t_theta_max);
    summary.set("theta_min_deg", cs.theta_min * deg);
    summary.set("cycle_difference_deg", cs.cycle_difference * deg);
    for (std::size_t c = 0; c < cs.cycle_theta_max.size(); ++c)
      summary.set("cycle_" + std::to_string(c + 1) + "_theta_max_deg", cs.cycle_theta_max[c] * deg);
    summary.set("run_theta_max_deg", r.theta_max() * deg);
    summary.set("run_t_theta_max", r.t_theta_max());
  }
  if (!block && !r.wss_aortic_avg.empty()) {
    summary.set("wss_ventricular_avg_max", *std::max_element(r.wss_ventricular_avg.begin(), r.wss_ventricular_avg.end()));
    summary.set("wss_aortic_avg_max", *std::max_element(r.wss_aortic_avg.begin(), r.wss_aortic_avg.end()));
  }
  if (cfg.indices.present) {
    ValveRunSeries vs;
    vs.time = r.time, vs.flow_in = r.flow_in, vs.pressure_drop = r.pressure_difference;
    vs.orifice_velocity = r.orifice_velocity, vs.closed = r.closed;
    report_indices(summary, opt.out, cfg.indices, vs);
  }
  summary.set("pressure_difference_max", cs.dp_max);
  summary.set("pressure_difference_min", cs.dp_min);
  {
    using M = cases::CouplingConfig::Mode;
    const auto m = cfg.coupling.mode;
    summary.set("coupling", std::string(m == M::Explicit     ? "explicit"
                                        : m == M::Relaxed    ? "relaxed"
                                        : m == M::Derivative ? "derivative"
                                                             : "monolithic"));
  }
  summary.set("fluid_solves", r.fluid_solves);
  set_run_counters(summary, r);
  summary.set("stop_active_steps", r.stop_active_steps);
  summary.set("impacts", r.impacts);
  summary.write(opt.out / "summary.json");
  if (!opt.quiet && block)
    std::printf("%s: s from %.4g to %.4g m, %d steps, %ld fluid solves, %.0f s\n", cfg.name.c_str(), r.theta_min(),
                r.theta_max(), r.steps, r.fluid_solves, r.wall_seconds);
  else if (!opt.quiet)
    std::printf("%s: theta_max %.2f deg at t' = %.3f s (last period), cycle difference %.3f deg, %d remeshes, "
                "%d steps, %ld factorizations, %.0f s\n",
                cfg.name.c_str(), cs.theta_max * deg, cs.t_theta_max, cs.cycle_difference * deg, r.remeshes, r.steps,
                r.factorizations, r.wall_seconds);
}

}  // namespace valvefsi::app
