#include "apps/flow_case.hpp"

#include "apps/boundary_data.hpp"
#include "apps/case_mesh.hpp"
#include "apps/shedding_statistics.hpp"
#include "solver/flow_problem.hpp"
#include "solver/flow_problem_3d.hpp"

#include <memory>

namespace valvefsi::app {
namespace {

solver::FlowSetup flow_setup(const cases::CaseConfig& cfg) {
  solver::FlowSetup s;
  s.fluid = {cfg.fluid.density, cfg.fluid.viscosity, cfg.fluid.supg};
  s.dirichlet = [&cfg](const physics::TaylorHoodSpace& space, double t, fem::DirichletConditions& bc) {
    flow_dirichlet(cfg, space, t, bc);
  };
  for (const auto& b : cfg.boundaries)
    if (b.type == cases::BoundaryType::DoNothing && b.backflow_stabilisation > 0)
      s.backflow_groups.emplace_back(b.name, b.backflow_stabilisation);
  s.force_boundary = cfg.forces.boundary;
  s.reference_velocity = cfg.forces.reference_velocity, s.reference_length = cfg.forces.reference_length;
  for (const auto& p : cfg.forces.pressure_points) s.pressure_points.emplace_back(p[0], p[1]);
  return s;
}

solver::FlowSetup3 flow_setup_3d(const cases::CaseConfig& cfg) {
  solver::FlowSetup3 s;
  s.fluid = {cfg.fluid.density, cfg.fluid.viscosity, false};
  s.dirichlet = [&cfg](const physics::TaylorHoodSpace3& space, double t, fem::DirichletConditions& bc) {
    flow_dirichlet(cfg, space, t, bc);
  };
  for (const auto& b : cfg.boundaries) {
    if (b.type == cases::BoundaryType::Pressure)
      s.pressure_boundaries.push_back({b.name, [&b](double t) { return boundary_pressure(b, t); }});
    const bool open = b.type == cases::BoundaryType::DoNothing || b.type == cases::BoundaryType::Pressure;
    if (open && b.backflow_stabilisation > 0) s.backflow_groups.emplace_back(b.name, b.backflow_stabilisation);
  }
  s.force_boundary = cfg.forces.boundary;
  s.reference_velocity = cfg.forces.reference_velocity, s.reference_area = cfg.forces.reference_area;
  for (const auto& p : cfg.forces.pressure_points_3d) s.pressure_points.emplace_back(p[0], p[1], p[2]);
  return s;
}

// The force's unit: per metre of span in 2D.
void summarise_steady(io::SummaryJson& s, const SeriesRecorder& r, bool three_d) {
  s.set("drag_coefficient", r.column("drag_coefficient").back());
  s.set("lift_coefficient", r.column("lift_coefficient").back());
  s.set("pressure_difference", r.column("pressure_difference [Pa]").back());
  s.set("drag", r.column(three_d ? "drag [N]" : "drag [N/m]").back());
  s.set("lift", r.column(three_d ? "lift [N]" : "lift [N/m]").back());
}

void summarise_unsteady(const cases::CaseConfig& cfg, io::SummaryJson& s, const SeriesRecorder& r) {
  if (r.size() == 0) return;
  const auto t = r.column("time"), cd = r.column("drag_coefficient"), cl = r.column("lift_coefficient");
  const auto dp = r.column("pressure_difference [Pa]");
  std::size_t kd = 0, kl = 0, kn = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (cd[k] > cd[kd]) kd = k;
    if (cl[k] > cl[kl]) kl = k;
    if (cl[k] < cl[kn]) kn = k;
  }
  s.set("drag_coefficient_max", cd[kd]);
  s.set("t_drag_coefficient_max", t[kd]);
  s.set("lift_coefficient_max", cl[kl]);
  s.set("t_lift_coefficient_max", t[kl]);
  s.set("lift_coefficient_min", cl[kn]);  // 3D-3Z's reference value
  s.set("t_lift_coefficient_min", t[kn]);
  s.set("pressure_difference_final", dp.back());
  // A shedding period means something only under a steady inflow (constant, or ramped to a
  // constant); under a time-varying inflow (2D-3) it is not reported.
  bool steady_inflow = true;
  for (const auto& b : cfg.boundaries)
    if (b.type == cases::BoundaryType::Velocity && b.time_function == cases::TimeFunction::Sine) steady_inflow = false;
  const auto ps = steady_inflow ? periodic_stats(t, cd, cl, dp) : PeriodicStats{};
  if (!ps.found) return;
  s.set("lift_period", ps.period);
  s.set("strouhal_number", cfg.forces.reference_length / (ps.period * cfg.forces.reference_velocity));
  s.set("drag_coefficient_max_last_period", ps.cd_max);
  s.set("lift_coefficient_max_last_period", ps.cl_max);
  s.set("pressure_difference_max_last_period", ps.dp_max);
}

}  // namespace

void run_flow_case(const cases::CaseConfig& cfg, const RunOptions& opt) {
  const bool three_d = cases::three_dimensional(cfg);
  std::unique_ptr<solver::TransientProblem> problem;
  if (three_d) problem = std::make_unique<solver::FlowProblem3>(build_case_tet_mesh(cfg), flow_setup_3d(cfg));
  else problem = std::make_unique<solver::FlowProblem>(build_case_mesh(cfg), flow_setup(cfg));  // probes checked
  const auto settings = stepper_settings(cfg, opt, solver::Predictor::Linear);
  run_problem(*problem, settings, cfg, opt, [&](io::SummaryJson& s, const SeriesRecorder& r, const solver::RunStatistics&) {
    if (settings.steady) summarise_steady(s, r, three_d);
    else summarise_unsteady(cfg, s, r);
  });
}

}  // namespace valvefsi::app
