// What the rigid-bodies problem writes per step. One body: its coordinate with its rates,
// the fluid's and the stops' moment (force, for a slide), the probes and the leaflet's wall
// shear stress; several bodies: every angle, the contacts and seats, the probes, and the
// inlet flow and orifice velocity the haemodynamic indices are computed from.
#include "solver/rigid_bodies_problem.hpp"

#include "physics/valve_probes.hpp"
#include "solver/rigid_bodies_parts.hpp"

#include <cmath>
#include <cstdio>
#include <utility>

namespace valvefsi::solver {
namespace {
const char* const kWss[] = {"wss_ventricular_avg [Pa]", "wss_ventricular_max [Pa]", "wss_aortic_avg [Pa]",
                            "wss_aortic_max [Pa]"};
}  // namespace

std::vector<Column> RigidBodiesProblem::columns() const {
  std::vector<Column> c = {{"inflow_velocity [m/s]"}};
  if (one_body()) {
    if (s_.setup.hinge().prismatic)  // a slide: position s, its derivatives, the force along the axis
      c.insert(c.end(), {{"s [m]"}, {"s [mm]"}, {"s_dot [m/s]"}, {"s_ddot [m/s2]"}, {"fluid_force [N/m]"}, {"stop_force [N/m]"}});
    else
      c.insert(c.end(), {{"theta [rad]"}, {"theta [deg]"}, {"theta_dot [rad/s]"}, {"theta_ddot [rad/s2]"},
                         {"fluid_moment [N m/m]"}, {"stop_moment [N m/m]"}});
    c.insert(c.end(), {{"remeshed"}, {"nodes"}});
  } else {
    for (int k = 0; k < bodies_.size(); ++k)
      for (const char* name : {"q [rad]", "q [deg]", "q_dot [rad/s]"}) c.push_back({std::string(name).insert(1, std::to_string(k))});
    c.insert(c.end(), {{"contacts"}, {"contact_force [N/m]"}, {"contact_gap_min [m]"}, {"stops"}, {"seated"},
                       {"remeshed"}, {"nodes"}});
  }
  for (std::size_t k = 0; k < s_.pressure_points.size(); ++k) c.push_back({"pressure_" + std::to_string(k) + " [Pa]"});
  if (s_.pressure_points.size() >= 2) c.push_back({"pressure_difference [Pa]"});
  if (one_body() && s_.leaflet_length > 0)
    for (const char* name : kWss) c.push_back({name});
  // What the indices are computed from, so a stopped run's can be recomputed from the file
  // (several bodies); for one body they are kept for the summary only.
  c.insert(c.end(), {{"flow_in [m2/s]", !one_body()}, {"orifice_velocity [m/s]", !one_body()}});
  c.insert(c.end(), {{"q", false}, {"pressure_drop", false}, {"closed", false}});
  return c;
}

std::vector<double> RigidBodiesProblem::observe(const Eigen::VectorXd& x) {
  const double t = ts_.next_time();
  const auto probes = physics::sample_valve_probes(disc_->space(), x, s_.pressure_points, s_.orifice_point,
                                                   *parts_->inflow_rate);
  const double mean_inflow = probes.flow_in / parts_->inflow_rate->length();
  std::vector<double> row;
  if (one_body()) {
    const auto& b = bodies_.now(0);
    const double display = s_.setup.hinge().prismatic ? 1000.0 : 180 / M_PI;  // mm or deg
    const double inflow = s_.inflow ? s_.inflow(Eigen::Vector2d::Zero(), t)[0] : mean_inflow;
    row = {inflow, b.q, b.q * display, b.qdot, b.qddot, moment_, stop_moment_, remeshed_ ? 1.0 : 0.0,
           double(disc_->mesh().num_nodes())};
  } else {
    row = {mean_inflow};
    for (int k = 0; k < bodies_.size(); ++k)
      row.insert(row.end(), {bodies_.now(k).q, bodies_.now(k).q * 180 / M_PI, bodies_.now(k).qdot});
    row.insert(row.end(), {double(contacts_), force_, gap_, double(stops_), double(seated_), remeshed_ ? 1.0 : 0.0,
                           double(disc_->mesh().num_nodes())});
  }
  row.insert(row.end(), probes.pressures.begin(), probes.pressures.end());
  if (probes.pressures.size() >= 2) row.push_back(probes.pressure_drop);
  if (one_body() && s_.leaflet_length > 0) wall_shear(x, t, row);
  row.insert(row.end(), {probes.flow_in, probes.orifice_velocity, bodies_.now(0).q, probes.pressure_drop,
                         closed_ ? 1.0 : 0.0});
  return row;
}

// The wall shear stress on the one leaflet's faces (mean and maximum), and its profiles at
// the first step at or after each of the profile times.
void RigidBodiesProblem::wall_shear(const Eigen::VectorXd& x, double t, std::vector<double>& row) {
  const double q = bodies_.now(0).q;
  const Eigen::Vector2d H = s_.setup.hinge().hinge;
  const Eigen::Vector2d tip = H + s_.leaflet_length * Eigen::Vector2d(std::sin(q), -std::cos(q));
  const auto samples = parts_->shear->samples(x, physics::segment_chain_faces({H, tip}, s_.leaflet_thickness));
  const auto shear = physics::WallShearStress::summarise(samples);
  row.insert(row.end(), {shear.ventricular.average, shear.ventricular.maximum, shear.aortic.average, shear.aortic.maximum});
  const auto& times = s_.wss_profile_times;
  const double eps = 1e-12 * s_.end_time;
  if (profile_table_ < 0 || next_profile_ >= times.size() || t < times[next_profile_] - eps) return;
  for (const auto& s : samples)
    if (s.where.face != physics::LeafletFace::Neither)
      rows_.push_back({profile_table_,
                       {double(ts_.step + 1), t, s.where.face == physics::LeafletFace::Aortic ? 1.0 : -1.0, s.where.s, s.wss}});
  while (next_profile_ < times.size() && t >= times[next_profile_] - eps) ++next_profile_;
}

std::vector<TableSpec> RigidBodiesProblem::tables() const {
  std::vector<TableSpec> t;
  if (profile_table_ >= 0)
    t.push_back({"wss_profiles.csv", {"step", "time [s]", "face (-1 ventricular, 1 aortic)", "s [m]", "wss [Pa]"}});
  if (coupling_table_ >= 0) {
    const bool slide = s_.setup.hinge().prismatic;
    t.push_back({"coupling.csv",
                 slide ? std::vector<std::string>{"step", "time [s]", "dt [s]", "converged", "subiteration", "s_ddot [m/s2]",
                                                  "s [m]", "fluid_force [N/m]", "residual [N/m]", "dF_dsddot [kg/m]",
                                                  "fluid_newton_iterations"}
                       : std::vector<std::string>{"step", "time [s]", "dt [s]", "converged", "subiteration",
                                                  "theta_ddot [rad/s2]", "theta [rad]", "fluid_moment [N m/m]",
                                                  "residual [N m/m]", "dM_dthetaddot [kg m2/m]", "fluid_newton_iterations"}});
  }
  return t;
}

std::vector<TableRow> RigidBodiesProblem::take_table_rows() { return std::exchange(rows_, {}); }

std::string RigidBodiesProblem::progress_note(const std::vector<double>&) const {
  char b[160];
  if (one_body() && s_.setup.hinge().prismatic) {
    std::snprintf(b, sizeof b, "s %.2f mm", bodies_.now(0).q * 1000);
  } else if (one_body()) {
    std::snprintf(b, sizeof b, "theta %.2f deg%s", bodies_.now(0).q * 180 / M_PI, on_stop_ ? " (on stop)" : "");
  } else {
    std::string q;
    for (int k = 0; k < bodies_.size(); ++k) {
      std::snprintf(b, sizeof b, " %.2f", bodies_.now(k).q * 180 / M_PI);
      q += b;
    }
    std::snprintf(b, sizeof b, "q =%s deg  contacts %d  remeshes %d", q.c_str(), contacts_, remeshes_);
  }
  return b;
}

std::vector<NamedValue> RigidBodiesProblem::counters() const {
  std::vector<NamedValue> v = {{"min_mesh_quality", min_quality_},
                               {"stop_active_steps", double(stop_active_steps_), true},
                               {"impacts", double(bodies_.impacts()), true}};
  if (s_.remesh_lattice.on()) v.push_back({"off_lattice_remeshes", double(off_lattice_remeshes_), true});
  if (parts_->contact)
    v.insert(v.end(), {{"contact_active_steps", double(contact_active_steps_), true},
                       {"min_contact_gap_m", min_gap_},
                       {"seats", double(seats_.seats()), true},
                       {"seat_releases", double(seats_.releases()), true}});
  return v;
}

}  // namespace valvefsi::solver
