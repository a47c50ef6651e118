#include "apps/valve_case.hpp"

#include "apps/boundary_data.hpp"
#include "apps/case_mesh.hpp"
#include "solver/periodic_state.hpp"
#include "solver/rigid_bodies_problem.hpp"
#include "apps/io/summary_json.hpp"
#include "apps/valve_indices.hpp"
#include "physics/rigid_joint.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <optional>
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

physics::RigidJoint read_case_joint(const CaseConfig& c) { return read_case_joint(c, c.body.joint); }

physics::RigidJoint read_case_joint(const CaseConfig& c, const std::string& name) {
  try {
    return physics::read_joint(c.body.urdf, name);
  } catch (const std::exception& e) {
    throw cases::CaseError(c.file.string(), "body.urdf", e.what());
  }
}

void set_remeshing_and_probes(const CaseConfig& cfg, solver::RigidBodiesSetup& s) {
  s.remesh_quality = cfg.mesh_motion.remesh_quality;
  s.remesh_lattice.step = cfg.mesh_motion.remesh_angle_step;
  s.remesh_lattice.time_step = cfg.mesh_motion.remesh_time_step;
  s.locate_impacts = cfg.time.locate_impacts;
  for (const auto& pt : cfg.forces.pressure_points) s.pressure_points.emplace_back(pt[0], pt[1]);
  if (cfg.indices.present) s.orifice_point = {cfg.indices.orifice_point[0], cfg.indices.orifice_point[1]};
  s.end_time = cfg.time.end;
}

LinkFrameExtent link_frame_extent(const mesh::Mesh& m, const std::string& group, const Eigen::Vector2d& origin,
                                  double theta) {
  const Eigen::Rotation2Dd to_link(-theta);
  LinkFrameExtent e{INFINITY, -INFINITY, INFINITY, -INFINITY};
  for (int node : m.nodes_on(m.tag(group))) {
    const Eigen::Vector2d p = to_link * (m.nodes[node] - origin);
    e.s_lo = std::min(e.s_lo, -p.y()), e.s_hi = std::max(e.s_hi, -p.y());
    e.x_lo = std::min(e.x_lo, p.x()), e.x_hi = std::max(e.x_hi, p.x());
  }
  return e;
}

mesh::MeshMotionOptions motion_options(const CaseConfig& c) {
  mesh::MeshMotionOptions m;
  m.model = c.mesh_motion.model, m.stiffening = c.mesh_motion.stiffening, m.poisson_ratio = c.mesh_motion.poisson_ratio;
  return m;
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

CycleStatistics cycle_statistics(const SeriesRecorder& series, double period, double t0_state, double theta0) {
  const std::vector<double> time = series.column("time"), theta = series.column("q"),
                            dp = series.column("pressure_drop");
  CycleStatistics s;
  if (time.empty()) return s;
  const double end = time.back();
  s.period = period > 0 ? period : end;
  s.cycles = std::max(1, int(std::floor(end / s.period + 1e-9)));
  // The series with the initial state prepended, so cycle 1 starts at t = 0.
  std::vector<double> t = {t0_state}, th = {theta0};
  t.insert(t.end(), time.begin(), time.end());
  th.insert(th.end(), theta.begin(), theta.end());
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
  for (std::size_t k = 0; k < time.size(); ++k) {
    const double tk = time[k];
    if (tk < s.start - eps || tk > s.start + s.period + eps) continue;
    if (theta[k] > s.theta_max) s.theta_max = theta[k], s.t_theta_max = tk - s.start;
    s.theta_min = std::min(s.theta_min, theta[k]);
    if (std::isfinite(dp[k])) s.dp_max = std::max(s.dp_max, dp[k]), s.dp_min = std::min(s.dp_min, dp[k]);
    if (s.cycles >= 2) diff = std::max(diff, std::abs(theta[k] - interpolate(t, th, tk - s.period)));
  }
  if (s.cycles >= 2) s.cycle_difference = diff;
  if (s.dp_max < -1e299) s.dp_max = s.dp_min = NAN;
  return s;
}


// The generator of the case's mesh at the body's coordinate q.
std::function<mesh::Mesh(const Eigen::VectorXd&)> mesh_at(const CaseConfig& cfg, const physics::RigidJoint& joint) {
  if (joint.type == physics::RigidJoint::Type::Prismatic) {
    const mesh::BlockChannelGeometry geometry = scaled_block_channel(cfg.mesh);
    return [geometry, joint, &cfg](const Eigen::VectorXd& q) {
      cases::CaseConfig at = cfg;
      at.mesh.block_channel = geometry;
      at.mesh.block_channel.block_x = joint.origin[0] + q[0] * joint.axis[0];
      at.mesh.size_scale = 1.0;  // already scaled
      return build_case_mesh(at);
    };
  }
  if (cfg.mesh.source == cases::MeshSource::Geometry) {
    const mesh::ConduitWithBodies geometry = cases::scaled_geometry(cfg.mesh);
    return [geometry, &cfg](const Eigen::VectorXd& q) {
      cases::CaseConfig at = cfg;
      at.mesh.geometry = geometry;
      at.mesh.geometry.bodies[0].angle = q[0];
      at.mesh.size_scale = 1.0;  // already scaled
      return build_case_mesh(at);
    };
  }
  const mesh::ValveChannelGeometry geometry = scaled_valve_channel(cfg.mesh);
  return [geometry, &cfg](const Eigen::VectorXd& q) {
    mesh::ValveChannelGeometry g = geometry;
    g.theta = q[0];
    cases::CaseConfig at = cfg;
    at.mesh.valve_channel = g;
    at.mesh.size_scale = 1.0;  // already scaled
    return build_case_mesh(at);
  };
}

physics::PartitionedCouplingSettings coupling_settings(const cases::CouplingConfig& k) {
  using M = cases::CouplingConfig::Mode;
  physics::PartitionedCouplingSettings c;
  c.mode = k.mode == M::Explicit     ? physics::CouplingMode::Explicit
           : k.mode == M::Relaxed    ? physics::CouplingMode::Relaxed
           : k.mode == M::Derivative ? physics::CouplingMode::Derivative
                                     : physics::CouplingMode::Monolithic;
  c.omega = k.omega, c.delta = k.delta, c.relative_drop = k.relative_drop;
  c.absolute_tolerance = k.absolute_tolerance, c.max_subiterations = k.max_subiterations;
  return c;
}

solver::RigidBodiesSetup valve_setup(const CaseConfig& cfg, const physics::RigidJoint& joint) {
  const auto& inlet = case_boundary(cfg, "inlet");
  const bool block = joint.type == physics::RigidJoint::Type::Prismatic;
  solver::RigidBodiesSetup s;
  s.setup.mesh_at = mesh_at(cfg, joint);
  s.setup.fluid = {cfg.fluid.density, cfg.fluid.viscosity, cfg.fluid.supg};
  s.setup.motion = motion_options(cfg);
  s.setup.transfer = cfg.mesh_motion.transfer;
  auto& h = s.setup.hinge();
  h.hinge = joint.origin, h.inertia = block ? joint.mass : joint.inertia, h.body_group = cfg.body.surface;
  h.prismatic = block, h.axis = block ? joint.axis : Eigen::Vector2d::UnitX();
  if (!block && cfg.mesh.source == cases::MeshSource::Geometry) {
    // The wall-shear profiles see a plate from the hinge along the link's −y.
    const LinkFrameExtent e = link_frame_extent(s.setup.mesh_at(Eigen::VectorXd::Constant(1, joint.initial)),
                                                cfg.body.surface, joint.origin, joint.initial);
    s.leaflet_length = e.s_hi, s.leaflet_thickness = e.x_hi - e.x_lo;
    s.wss_profile_times = cfg.output.wss_profile_times;
  } else if (!block) {
    s.leaflet_length = cfg.mesh.valve_channel.leaflet_length, s.leaflet_thickness = cfg.mesh.valve_channel.leaflet_thickness;
    s.wss_profile_times = cfg.output.wss_profile_times;
  }
  s.setup.no_slip_groups = {"wall"};
  if (const double beta = case_boundary(cfg, "outlet").backflow_stabilisation; beta > 0)
    s.setup.backflow_groups = {{"outlet", beta}};
  // A plug inflow along +x (check_valve_case).
  s.inflow = [&inlet](const Eigen::Vector2d&, double t) {
    return Eigen::Vector2d(inflow_velocity(inlet, Eigen::Vector2d::Zero(), t)[0], 0.0);
  };
  if (cfg.body.integrator == cases::BodyConfig::Integrator::Family) {
    s.body_family = physics::NewmarkFamily{cfg.body.alpha, cfg.body.beta, cfg.body.gamma};
    h.surface_velocity_from_mesh = true;  // the fluid sees (xⁿ⁺¹ − xⁿ)/Δt, as in the thesis
  }
  s.coupling = coupling_settings(cfg.coupling);
  s.initial = Eigen::VectorXd::Constant(1, joint.initial);
  s.lower = Eigen::VectorXd::Constant(1, joint.lower), s.upper = Eigen::VectorXd::Constant(1, joint.upper);
  set_remeshing_and_probes(cfg, s);
  return s;
}

std::string coupling_name(cases::CouplingConfig::Mode m) {
  using M = cases::CouplingConfig::Mode;
  return m == M::Explicit ? "explicit" : m == M::Relaxed ? "relaxed" : m == M::Derivative ? "derivative" : "monolithic";
}

// The last two periods' largest angle difference, or why there is none: "nan deg" told a
// user nothing about a run shorter than two periods.
std::string cycle_difference_text(double degrees) {
  if (!std::isfinite(degrees)) return "cycle difference: needs two complete cycles";
  char text[64];
  std::snprintf(text, sizeof text, "cycle difference %.3f deg", degrees);
  return text;
}

void summarise_valve(const CaseConfig& cfg, const physics::RigidJoint& joint, const RunOptions& opt,
                     io::SummaryJson& summary, const SeriesRecorder& r, const solver::RunStatistics& st) {
  const auto& inlet = case_boundary(cfg, "inlet");
  const bool block = joint.type == physics::RigidJoint::Type::Prismatic;
  const double period = inlet.time_function == cases::TimeFunction::AorticPulse ? inlet.period : 0.0;
  const auto cs = cycle_statistics(r, period, 0.0, joint.initial);
  const std::vector<double> q = r.column("q"), time = r.column("time");
  const auto qmax = std::max_element(q.begin(), q.end());
  const double deg = 180 / M_PI;
  summary.set("cycles", cs.cycles);
  summary.set("period", cs.period);
  if (block) {  // a slide: positions in m, no angle statistics
    summary.set("position_max_m", *qmax);
    summary.set("position_min_m", *std::min_element(q.begin(), q.end()));
  } else {
    summary.set("theta_max_deg", cs.theta_max * deg);
    summary.set("t_theta_max", cs.t_theta_max);
    summary.set("theta_min_deg", cs.theta_min * deg);
    summary.set("cycle_difference_deg", cs.cycle_difference * deg);
    for (std::size_t c = 0; c < cs.cycle_theta_max.size(); ++c)
      summary.set("cycle_" + std::to_string(c + 1) + "_theta_max_deg", cs.cycle_theta_max[c] * deg);
    summary.set("run_theta_max_deg", *qmax * deg);
    summary.set("run_t_theta_max", time[qmax - q.begin()]);
  }
  if (!block && r.has("wss_aortic_avg [Pa]")) {
    const auto v = r.column("wss_ventricular_avg [Pa]"), a = r.column("wss_aortic_avg [Pa]");
    summary.set("wss_ventricular_avg_max", *std::max_element(v.begin(), v.end()));
    summary.set("wss_aortic_avg_max", *std::max_element(a.begin(), a.end()));
  }
  if (cfg.indices.present) {
    std::vector<bool> closed;
    for (double c : r.column("closed")) closed.push_back(c != 0);
    report_indices(summary, opt.out, cfg.indices, valve_run_series(r, closed));
  }
  summary.set("pressure_difference_max", cs.dp_max);
  summary.set("pressure_difference_min", cs.dp_min);
  summary.set("coupling", coupling_name(cfg.coupling.mode));
  if (opt.quiet) return;
  if (block)
    std::printf("%s: s from %.4g to %.4g m, %d steps, %ld fluid solves, %.0f s\n", cfg.name.c_str(),
                *std::min_element(q.begin(), q.end()), *qmax, st.steps, st.newton_solves, st.wall_seconds);
  else
    std::printf("%s: theta_max %.2f deg at t' = %.3f s (last period), %s, %d remeshes, %d steps, %ld factorizations, "
                "%.0f s\n",
                cfg.name.c_str(), cs.theta_max * deg, cs.t_theta_max, cycle_difference_text(cs.cycle_difference * deg).c_str(),
                st.remeshes, st.steps, st.factorizations, st.wall_seconds);
}

}  // namespace

void run_valve_case(const CaseConfig& cfg, const RunOptions& opt) {
  check_valve_case(cfg);
  const physics::RigidJoint joint = read_case_joint(cfg);
  solver::RigidBodiesProblem problem(valve_setup(cfg, joint));
  std::optional<solver::PeriodicState> periodic;
  if (cfg.time.until_periodic > 0) {  // on θ, the "q" column (key rules: an aortic pulse)
    const auto columns = problem.columns();
    const auto q = std::find_if(columns.begin(), columns.end(), [](const auto& c) { return c.name == "q"; });
    periodic.emplace(int(q - columns.begin()), case_boundary(cfg, "inlet").period, cfg.time.until_periodic,
                     joint.initial, 180 / M_PI);
  }
  run_problem(problem, stepper_settings(cfg, opt, solver::Predictor::Previous), cfg, opt,
              [&](io::SummaryJson& s, const SeriesRecorder& r, const solver::RunStatistics& st) {
                summarise_valve(cfg, joint, opt, s, r, st);
              },
              periodic ? &*periodic : nullptr);
}

}  // namespace valvefsi::app
