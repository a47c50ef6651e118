#include "apps/boundary_data.hpp"

#include "physics/inflow_waveforms.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace valvefsi::app {

physics::PulseWaveform pulse_of(const cases::BoundaryConfig& b) {
  physics::PulseWaveform w;
  w.period = b.period, w.start_time = b.start_time, w.mean = b.pulse_mean, w.amplitude = b.pulse_amplitude;
  w.systole_duration = b.systole_duration, w.backflow_duration = b.backflow_duration, w.backflow_fraction = b.backflow_fraction;
  w.e_duration = b.e_duration, w.a_start = b.a_start, w.a_duration = b.a_duration, w.a_fraction = b.a_fraction;
  return w;
}

double aortic_pulse(const cases::BoundaryConfig& b, double t) { return physics::aortic_pulse(pulse_of(b), t); }

Eigen::Vector2d inflow_velocity(const cases::BoundaryConfig& b, const Eigen::Vector2d& x, double t) {
  double shape = 1.0;
  if (b.profile == cases::Profile::Parabolic) {
    const Eigen::Vector2d a(b.profile_from[0], b.profile_from[1]), c(b.profile_to[0], b.profile_to[1]);
    const double s = std::clamp((x - a).dot(c - a) / (c - a).squaredNorm(), 0.0, 1.0);
    shape = 4 * s * (1 - s);
  }
  return b.peak_velocity * shape * time_factor(b, t) * Eigen::Vector2d(b.direction[0], b.direction[1]);
}

double time_factor(const cases::BoundaryConfig& b, double t) {
  switch (b.time_function) {
    case cases::TimeFunction::Constant: return 1.0;
    case cases::TimeFunction::Sine: return std::sin(M_PI * t / b.time_scale);
    case cases::TimeFunction::Ramp: return t < b.time_scale ? 0.5 * (1 - std::cos(M_PI * t / b.time_scale)) : 1.0;
    case cases::TimeFunction::AorticPulse: return aortic_pulse(b, t);
    case cases::TimeFunction::SystolicPulse: return physics::systolic_pulse(pulse_of(b), t);
    case cases::TimeFunction::MitralPulse: return physics::mitral_pulse(pulse_of(b), t);
  }
  return 1.0;
}

double next_kink(const cases::BoundaryConfig& b, double t) {
  switch (b.time_function) {
    case cases::TimeFunction::AorticPulse: return physics::aortic_pulse_next_kink(pulse_of(b), t);
    case cases::TimeFunction::SystolicPulse: return physics::systolic_pulse_next_kink(pulse_of(b), t);
    case cases::TimeFunction::MitralPulse: return physics::mitral_pulse_next_kink(pulse_of(b), t);
    default: return INFINITY;
  }
}

double next_kink(const cases::CaseConfig& c, double t) {
  double first = INFINITY;
  for (const auto& b : c.boundaries) first = std::min(first, next_kink(b, t));
  return first;
}

double boundary_pressure(const cases::BoundaryConfig& b, double t) { return b.pressure * time_factor(b, t); }

namespace {
double phase_time(const cases::BoundaryConfig& b, double t) {
  const double tau = std::fmod(t, b.period);
  return tau < 0 ? tau + b.period : tau;
}
}  // namespace

bool in_closed_phase(const cases::BoundaryConfig& b, double t) {
  return b.closed_phase.present && phase_time(b, t) >= b.closed_phase.start;
}

double closed_phase_pressure(const cases::BoundaryConfig& b, double t) {
  if (!in_closed_phase(b, t)) return 0.0;
  const auto& c = b.closed_phase;
  const double since = phase_time(b, t) - c.start, left = b.period - phase_time(b, t);
  const double s = std::min({since / c.ramp, left / c.ramp, 1.0});
  return -c.back_pressure * 0.5 * (1 - std::cos(M_PI * s));
}

void flow_dirichlet(const cases::CaseConfig& config, const physics::TaylorHoodSpace& space, double t,
                    fem::DirichletConditions& bc) {
  const auto& mesh = space.mesh();
  std::map<int, Eigen::Vector2d> value;  // node -> velocity
  for (int pass = 0; pass < 2; ++pass)
    for (const auto& b : config.boundaries) {
      const bool velocity = b.type == cases::BoundaryType::Velocity;
      if ((pass == 0) != velocity || b.type == cases::BoundaryType::DoNothing ||
          b.type == cases::BoundaryType::Pressure)
        continue;
      for (int node : mesh.nodes_on(mesh.tag(b.name)))
        value[node] = velocity ? inflow_velocity(b, mesh.nodes[node], t) : Eigen::Vector2d::Zero();
    }
  bc.clear();
  for (const auto& [node, v] : value) {
    bc.add(space.velocity(node, 0), v[0]);
    bc.add(space.velocity(node, 1), v[1]);
  }
}

PlaneInlet plane_inlet(const mesh::TetMesh& mesh, const std::string& boundary) {
  const auto nodes = mesh.nodes_on(mesh.tag(boundary));
  PlaneInlet in;
  in.lo = in.hi = mesh.nodes[nodes.front()];
  for (int n : nodes) in.lo = in.lo.cwiseMin(mesh.nodes[n]), in.hi = in.hi.cwiseMax(mesh.nodes[n]);
  const Eigen::Vector3d extent = in.hi - in.lo;
  extent.minCoeff(&in.axis);
  if (!(extent[in.axis] <= 1e-9 * extent.maxCoeff()))
    throw std::invalid_argument("boundary '" + boundary + "' is not a plane face normal to x, y or z (a 3D velocity "
                                "inlet must be one)");
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& x : mesh.nodes) centroid += x;
  centroid /= mesh.num_nodes();
  in.inward = centroid[in.axis] > in.lo[in.axis] ? 1.0 : -1.0;
  return in;
}

Eigen::Vector3d inflow_velocity(const cases::BoundaryConfig& b, const PlaneInlet& in, const Eigen::Vector3d& x,
                                double t) {
  double shape = 1.0;
  if (b.profile == cases::Profile::Parabolic)
    for (int k = 0; k < 3; ++k) {
      if (k == in.axis) continue;
      const double s = std::clamp((x[k] - in.lo[k]) / (in.hi[k] - in.lo[k]), 0.0, 1.0);
      shape *= 4 * s * (1 - s);
    }
  return b.peak_velocity * shape * time_factor(b, t) * in.inward * Eigen::Vector3d::Unit(in.axis);
}

void flow_dirichlet(const cases::CaseConfig& config, const physics::TaylorHoodSpace3& space, double t,
                    fem::DirichletConditions& bc) {
  const auto& mesh = space.mesh();
  std::map<int, Eigen::Vector3d> value;  // node -> velocity; no-slip written last, as in 2D
  for (const auto type : {cases::BoundaryType::Velocity, cases::BoundaryType::NoSlip})
    for (const auto& b : config.boundaries) {
      if (b.type != type) continue;
      const bool velocity = type == cases::BoundaryType::Velocity;
      const PlaneInlet in = velocity ? plane_inlet(mesh, b.name) : PlaneInlet{};
      for (int node : mesh.nodes_on(mesh.tag(b.name)))
        value[node] = velocity ? inflow_velocity(b, in, mesh.nodes[node], t) : Eigen::Vector3d::Zero();
    }
  bc.clear();
  for (const auto& [node, v] : value)
    for (int k = 0; k < 3; ++k) bc.add(space.velocity(node, k), v[k]);
}

}  // namespace valvefsi::app
