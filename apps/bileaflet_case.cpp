#include "apps/bileaflet_case.hpp"

#include "apps/boundary_data.hpp"
#include "apps/case/scaled_geometry.hpp"
#include "apps/case_mesh.hpp"
#include "apps/valve_case.hpp"
#include "apps/valve_indices.hpp"
#include "physics/rigid_joint.hpp"
#include "solver/rigid_bodies_problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace valvefsi::app {
namespace {

// The inlet: a velocity inlet (turning into a pressure boundary in a closed phase), or a
// pressure boundary.
void set_inlet(const cases::CaseConfig& cfg, solver::RigidBodiesSetup& p) {
  const auto& inlet = case_boundary(cfg, "inlet");
  if (inlet.type == cases::BoundaryType::Pressure) {
    p.setup.pressure_groups = {{"inlet", [&inlet](double t) { return boundary_pressure(inlet, t); }}};
    if (inlet.backflow_stabilisation > 0) p.setup.backflow_groups.push_back({"inlet", inlet.backflow_stabilisation});
    return;
  }
  p.inflow = [&inlet](const Eigen::Vector2d& x, double t) { return inflow_velocity(inlet, x, t); };
  if (!inlet.closed_phase.present) return;
  p.setup.pressure_groups = {{"inlet", [&inlet](double t) { return closed_phase_pressure(inlet, t); }}};
  p.inlet_pressure_phase = [&inlet](double t) { return in_closed_phase(inlet, t); };
  // The leakage jets reach the inlet as an open boundary, with eddies flowing back in:
  // stabilised as the outlet is (inactive while the inlet is a velocity inlet: its rows are
  // Dirichlet then).
  if (const double beta = case_boundary(cfg, "outlet").backflow_stabilisation; beta > 0)
    p.setup.backflow_groups.push_back({"inlet", beta});
}

// What every run of bodies on contact shares: the fluid, the walls and the inlet, the contact's
// settings, remeshing, the probes. The bodies, their mesh and their contact shapes are set.
void set_common(const cases::CaseConfig& cfg, solver::RigidBodiesSetup& p) {
  p.setup.fluid = {cfg.fluid.density, cfg.fluid.viscosity, cfg.fluid.supg};
  p.setup.motion = motion_options(cfg);
  p.setup.transfer = cfg.mesh_motion.transfer;
  // Every no-slip boundary is a fixed wall (a generator's only "wall"; a conduit file may have more).
  p.setup.no_slip_groups.clear();
  for (const auto& b : cfg.boundaries)
    if (b.type == cases::BoundaryType::NoSlip) p.setup.no_slip_groups.push_back(b.name);
  if (const double beta = case_boundary(cfg, "outlet").backflow_stabilisation; beta > 0)
    p.setup.backflow_groups = {{"outlet", beta}};
  set_inlet(cfg, p);
  p.contact->settings.min_gap = cfg.contact.min_gap, p.contact->settings.search_distance = cfg.contact.search_distance;
  p.contact->settings.restitution = cfg.contact.restitution;
  p.contact->groups = cfg.contact.walls;
  set_remeshing_and_probes(cfg, p);
}

solver::RigidBodiesSetup bileaflet_setup(const cases::CaseConfig& cfg) {
  const mesh::BileafletChannelGeometry geometry = scaled_bileaflet_channel(cfg.mesh);
  const physics::RigidJoint joint[2] = {read_case_joint(cfg, cfg.body.joints[0]), read_case_joint(cfg, cfg.body.joints[1])};
  solver::RigidBodiesSetup p;
  // θ_upper = φ_upper, θ_lower = π − φ_lower (physics/rigid_joint.hpp's angle).
  p.setup.mesh_at = [geometry, &cfg](const Eigen::VectorXd& q) {
    cases::CaseConfig at = cfg;
    at.mesh.bileaflet_channel = geometry;
    at.mesh.bileaflet_channel.phi_upper = q[0], at.mesh.bileaflet_channel.phi_lower = std::numbers::pi - q[1];
    at.mesh.size_scale = 1.0;  // already scaled
    return build_case_mesh(at);
  };
  p.setup.bodies.assign(2, physics::HingeParameters{});
  const char* groups[2] = {"leaflet_upper", "leaflet_lower"};
  p.initial.resize(2), p.lower.resize(2), p.upper.resize(2);
  p.contact.emplace();
  p.contact->shapes.assign(2, physics::RigidLeafletShape{});
  for (int k = 0; k < 2; ++k) {
    p.setup.bodies[k].hinge = joint[k].origin;
    p.setup.bodies[k].inertia = joint[k].inertia;
    p.setup.bodies[k].body_group = groups[k];
    p.initial[k] = joint[k].initial;
    // The opening stop only: closing is on contact (the URDF's other limit is not used).
    p.lower[k] = k == 0 ? -INFINITY : joint[k].lower;
    p.upper[k] = k == 0 ? joint[k].upper : INFINITY;
    auto& s = p.contact->shapes[k];
    s.length = geometry.leaflet_chord, s.thickness = geometry.leaflet_thickness, s.start = -geometry.pivot_offset;
    s.root_exclusion = 0, s.face_points = 6;
  }
  set_common(cfg, p);
  return p;
}

// What a message about a body's shape names: its shape file, or its URDF box.
std::string source_name(const physics::RigidJoint& j) {
  return j.shape.empty() ? "the collision box of link '" + j.child + "'" : j.shape.string();
}

// A body from a shape file as the contact sees it: the plate its outline spans in its link
// frame at the initial angle (along the link's −y from `start`, across x), which must be
// centred on that axis.
physics::RigidLeafletShape plate_shape(const cases::CaseConfig& cfg, const mesh::Mesh& m, const physics::RigidJoint& j) {
  const LinkFrameExtent e = link_frame_extent(m, j.child, j.origin, j.initial);
  if (std::abs(e.x_lo + e.x_hi) > 1e-9 * (e.s_hi - e.s_lo))
    throw cases::CaseError(cfg.file.string(), "body.joints",
                           source_name(j) + ": body '" + j.child + "' must be a plate centred on its link's -y axis "
                           "for contact (its outline spans x from " + std::to_string(e.x_lo) + " to " +
                           std::to_string(e.x_hi) + " m)");
  physics::RigidLeafletShape s;
  s.length = e.s_hi - e.s_lo, s.thickness = e.x_hi - e.x_lo, s.start = e.s_lo;
  s.root_exclusion = 0, s.face_points = 6;
  return s;
}

// Bodies from shape files (mesh.source = "geometry", body.joints): each cut out at its joint's
// angle, its outline the group of its link's name, its contact shape the plate its outline
// spans; both URDF limits are stops, and contact closes the valve where it comes first.
solver::RigidBodiesSetup geometry_setup(const cases::CaseConfig& cfg) {
  const mesh::ConduitWithBodies geometry = cases::scaled_geometry(cfg.mesh);
  std::vector<physics::RigidJoint> joints;
  for (const auto& name : cfg.body.joints) joints.push_back(read_case_joint(cfg, name));
  const int n = int(joints.size());
  solver::RigidBodiesSetup p;
  p.setup.mesh_at = [geometry, &cfg](const Eigen::VectorXd& q) {
    cases::CaseConfig at = cfg;
    at.mesh.geometry = geometry;
    for (std::size_t k = 0; k < at.mesh.geometry.bodies.size(); ++k) at.mesh.geometry.bodies[k].angle = q[int(k)];
    at.mesh.size_scale = 1.0;  // already scaled
    return build_case_mesh(at);
  };
  p.setup.bodies.assign(n, physics::HingeParameters{});
  p.initial.resize(n), p.lower.resize(n), p.upper.resize(n);
  for (int k = 0; k < n; ++k) p.initial[k] = joints[k].initial;
  const mesh::Mesh initial = p.setup.mesh_at(p.initial);
  p.contact.emplace();
  for (int k = 0; k < n; ++k) {
    p.setup.bodies[k].hinge = joints[k].origin;
    p.setup.bodies[k].inertia = joints[k].inertia;
    p.setup.bodies[k].body_group = joints[k].child;
    p.lower[k] = joints[k].lower, p.upper[k] = joints[k].upper;
    p.contact->shapes.push_back(plate_shape(cfg, initial, joints[k]));
  }
  set_common(cfg, p);
  return p;
}

// Bodies from shape files: each body's angle range (θ, physics/rigid_joint.hpp), by its link's name.
void summarise_bodies(const cases::CaseConfig& cfg, const RunOptions& opt, io::SummaryJson& summary,
                      const SeriesRecorder& r, const solver::RunStatistics& st) {
  const double deg = 180 / std::numbers::pi;
  const int n = int(cfg.body.joints.size());
  std::string ranges;
  for (int k = 0; k < n; ++k) {
    std::string column = "q";  // built by appending: GCC 12 warns falsely on "a" + s + "b" (-Wrestrict)
    column.append(std::to_string(k)).append(" [rad]");
    const std::vector<double> q = r.column(column);
    const auto [lo, hi] = std::minmax_element(q.begin(), q.end());
    const std::string& link = cfg.mesh.geometry.bodies[k].group;
    std::string key = "theta_";
    key.append(link);
    summary.set(key + "_min_deg", *lo * deg);
    summary.set(key + "_max_deg", *hi * deg);
    char text[128];
    std::snprintf(text, sizeof text, "%s%s %.2f–%.2f deg", ranges.empty() ? "" : ", ", link.c_str(), *lo * deg, *hi * deg);
    ranges += text;
  }
  if (cfg.indices.present) {  // closed when every body is seated
    std::vector<bool> closed;
    for (double s : r.column("seated")) closed.push_back(s == n);
    report_indices(summary, opt.out, cfg.indices, valve_run_series(r, closed));
  }
  if (!opt.quiet)
    std::printf("%s: theta %s, %d remeshes, %d steps, %.0f s\n", cfg.name.c_str(), ranges.c_str(), st.remeshes, st.steps,
                st.wall_seconds);
}

void summarise_bileaflet(const cases::CaseConfig& cfg, const RunOptions& opt, io::SummaryJson& summary,
                         const SeriesRecorder& r, const solver::RunStatistics& st) {
  const double deg = 180 / std::numbers::pi;
  const std::vector<double> q0 = r.column("q0 [rad]"), q1 = r.column("q1 [rad]");
  double phi[2][2] = {{INFINITY, -INFINITY}, {INFINITY, -INFINITY}};  // [leaflet][min, max]
  for (std::size_t n = 0; n < q0.size(); ++n) {
    const double f[2] = {q0[n] * deg, (std::numbers::pi - q1[n]) * deg};
    for (int k = 0; k < 2; ++k) phi[k][0] = std::min(phi[k][0], f[k]), phi[k][1] = std::max(phi[k][1], f[k]);
  }
  summary.set("phi_upper_min_deg", phi[0][0]);
  summary.set("phi_upper_max_deg", phi[0][1]);
  summary.set("phi_lower_min_deg", phi[1][0]);
  summary.set("phi_lower_max_deg", phi[1][1]);
  if (cfg.indices.present) {
    // The valve is closed when both leaflets are on the housing.
    std::vector<bool> closed;
    for (double s : r.column("seated")) closed.push_back(s == 2);
    report_indices(summary, opt.out, cfg.indices, valve_run_series(r, closed));
  }
  if (!opt.quiet) {
    const auto active = r.column("contacts");
    const long contact_steps = std::count_if(active.begin(), active.end(), [](double c) { return c > 0; });
    std::printf("%s: phi upper %.2f–%.2f deg, lower %.2f–%.2f deg, contact in %ld steps, %d remeshes, %d steps, %.0f s\n",
                cfg.name.c_str(), phi[0][0], phi[0][1], phi[1][0], phi[1][1], contact_steps, st.remeshes, st.steps,
                st.wall_seconds);
  }
}

}  // namespace

void run_bileaflet_case(const cases::CaseConfig& cfg, const RunOptions& opt) {
  const auto& inlet = case_boundary(cfg, "inlet");
  if (inlet.type != cases::BoundaryType::Velocity && inlet.type != cases::BoundaryType::Pressure)
    throw cases::CaseError(cfg.file.string(), "boundary.inlet.type",
                           "the bileaflet valve's inlet is a \"velocity\" or \"pressure\" boundary");
  if (case_boundary(cfg, "outlet").type != cases::BoundaryType::DoNothing)
    throw cases::CaseError(cfg.file.string(), "boundary.outlet.type", "a valve case needs a zero-traction outlet, \"do_nothing\"");
  solver::RigidBodiesProblem problem(cfg.mesh.source == cases::MeshSource::Geometry ? geometry_setup(cfg)
                                                                                   : bileaflet_setup(cfg));
  run_problem(problem, stepper_settings(cfg, opt, solver::Predictor::Previous), cfg, opt,
              [&](io::SummaryJson& s, const SeriesRecorder& r, const solver::RunStatistics& st) {
                if (cfg.mesh.source == cases::MeshSource::Geometry) summarise_bodies(cfg, opt, s, r, st);
                else summarise_bileaflet(cfg, opt, s, r, st);
              });
}

}  // namespace valvefsi::app
