// What the flexible-leaflet problem writes per step.
#include "solver/flexible_leaflet_problem.hpp"

#include "physics/valve_probes.hpp"
#include "solver/flexible_leaflet_parts.hpp"

#include <cstdio>
#include <utility>

namespace valvefsi::solver {
namespace {
constexpr int kShapeTable = 0, kProfileTable = 1;
}  // namespace

std::vector<Column> FlexibleLeafletProblem::columns() const {
  std::vector<Column> c = {{"inflow_velocity [m/s]"}, {"tip_x [m]"}, {"tip_y [m]"}, {"root_angle [rad]"},
                           {"tip_angle [rad]"}, {"wss_ventricular_avg [Pa]"}, {"wss_ventricular_max [Pa]"},
                           {"wss_aortic_avg [Pa]"}, {"wss_aortic_max [Pa]"}, {"remeshed"}, {"nodes"}};
  for (std::size_t k = 0; k < s_.pressure_points.size(); ++k) c.push_back({"pressure_" + std::to_string(k) + " [Pa]"});
  if (s_.pressure_points.size() >= 2) c.push_back({"pressure_difference [Pa]"});
  if (s_.contact) c.insert(c.end(), {{"contacts"}, {"contact_force [N/m]"}, {"contact_gap_min [m]"}});
  // Kept for the summary (the haemodynamic indices): the valve is closed where a contact carries a force.
  c.insert(c.end(), {{"flow_in [m2/s]", false}, {"orifice_velocity [m/s]", false}, {"pressure_drop", false},
                     {"closed", false}});
  return c;
}

std::vector<double> FlexibleLeafletProblem::observe(const Eigen::VectorXd& x) {
  const double t = ts_.next_time();
  const Eigen::VectorXd th = angles(x);
  const Eigen::Vector2d tip = disc_->beam().joints(th).back();
  const auto probes = physics::sample_valve_probes(disc_->space(), x, s_.pressure_points, s_.orifice_point,
                                                   *parts_->inflow_rate);
  const double inflow = s_.inflow ? s_.inflow(t) : probes.flow_in / parts_->inflow_rate->length();
  const int N = disc_->beam().segments();
  std::vector<double> row = {inflow, tip[0], tip[1], th[0], th[N - 1]};
  wall_shear(x, t, row);
  row.insert(row.end(), {remeshed_ ? 1.0 : 0.0, double(disc_->mesh().num_nodes())});
  row.insert(row.end(), probes.pressures.begin(), probes.pressures.end());
  if (probes.pressures.size() >= 2) row.push_back(probes.pressure_drop);
  if (s_.contact) row.insert(row.end(), {double(contacts_), contact_force_, contact_gap_});
  row.insert(row.end(), {probes.flow_in, probes.orifice_velocity, probes.pressure_drop, contacts_ > 0 ? 1.0 : 0.0});
  shape_row(ts_.step + 1, t, th);
  return row;
}

// The wall shear stress on both faces (mean and maximum), and its profiles along them at
// the first step at or after each of the profile times.
void FlexibleLeafletProblem::wall_shear(const Eigen::VectorXd& x, double t, std::vector<double>& row) {
  const auto joints = disc_->beam().joints(angles(x));
  const auto samples = parts_->shear->samples(x, physics::segment_chain_faces(joints, s_.setup.beam.thickness));
  const auto ls = physics::WallShearStress::summarise(samples);
  row.insert(row.end(), {ls.ventricular.average, ls.ventricular.maximum, ls.aortic.average, ls.aortic.maximum});
  const auto& times = s_.wss_profile_times;
  const double eps = 1e-12 * s_.end_time;
  if (next_profile_ >= times.size() || t < times[next_profile_] - eps) return;
  for (const auto& s : samples)
    if (s.where.face != physics::LeafletFace::Neither)
      rows_.push_back({kProfileTable,
                       {double(ts_.step + 1), t, s.where.face == physics::LeafletFace::Aortic ? 1.0 : -1.0, s.where.s, s.wss}});
  while (next_profile_ < times.size() && t >= times[next_profile_] - eps) ++next_profile_;
}

void FlexibleLeafletProblem::shape_row(int step, double t, const Eigen::VectorXd& theta) {
  std::vector<double> row = {double(step), t};
  for (const auto& j : disc_->beam().joints(theta)) row.push_back(j[0]), row.push_back(j[1]);
  rows_.push_back({kShapeTable, std::move(row)});
}

std::vector<TableSpec> FlexibleLeafletProblem::tables() const {
  std::vector<std::string> shape = {"step", "time [s]"};
  for (int i = 0; i <= disc_->beam().segments(); ++i) {
    const std::string k = std::to_string(i) + " [m]";
    shape.push_back(std::string("x") + k), shape.push_back(std::string("y") + k);
  }
  std::vector<TableSpec> t = {{"shape.csv", shape}};
  if (!s_.wss_profile_times.empty())
    t.push_back({"wss_profiles.csv", {"step", "time [s]", "face (-1 ventricular, 1 aortic)", "s [m]", "wss [Pa]"}});
  return t;
}

std::vector<TableRow> FlexibleLeafletProblem::take_table_rows() { return std::exchange(rows_, {}); }

std::string FlexibleLeafletProblem::progress_note(const std::vector<double>& v) const {
  char b[96];
  std::snprintf(b, sizeof b, "tip (%.2f, %.2f) mm  remeshes %d", v[1] * 1e3, v[2] * 1e3, remeshes_);
  return b;
}

std::vector<NamedValue> FlexibleLeafletProblem::counters() const {
  std::vector<NamedValue> v = {{"min_mesh_quality", min_quality_}};
  if (s_.contact)
    v.insert(v.end(), {{"contact_active_steps", double(contact_active_steps_), true}, {"contact_force_max", contact_force_max_}});
  return v;
}

}  // namespace valvefsi::solver
