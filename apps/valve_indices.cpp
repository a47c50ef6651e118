#include "apps/valve_indices.hpp"

#include "physics/haemodynamic_indices.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace valvefsi::app {

ValveRunSeries valve_run_series(const SeriesRecorder& r, std::vector<bool> closed) {
  ValveRunSeries s;
  s.time = r.column("time"), s.flow_in = r.column("flow_in [m2/s]"), s.pressure_drop = r.column("pressure_drop");
  s.orifice_velocity = r.column("orifice_velocity [m/s]"), s.closed = std::move(closed);
  return s;
}

void report_indices(io::SummaryJson& summary, const std::filesystem::path& out, const cases::IndicesConfig& cfg,
                    const ValveRunSeries& s) {
  if (s.time.size() < 2) return;
  const double t_end = s.time.back(), t0 = std::max(s.time.front(), t_end - cfg.period);
  physics::ValveSeries v;
  v.depth = cfg.depth;
  v.geometric_orifice_area = cfg.geometric_orifice;
  for (std::size_t k = 0; k < s.time.size(); ++k) {
    if (s.time[k] < t0 - 1e-12) continue;
    v.time.push_back(s.time[k]), v.flow.push_back(s.flow_in[k]), v.pressure_drop.push_back(s.pressure_drop[k]);
    v.orifice_velocity.push_back(s.orifice_velocity[k]), v.closed.push_back(s.closed.at(k));
  }
  physics::HaemodynamicIndices h;
  try {
    h = physics::haemodynamic_indices(v);
  } catch (const std::invalid_argument& e) {
    summary.set("indices", std::string("not computed: ") + e.what());
    return;
  }
  summary.set("eoa_continuity_cm2", h.eoa_continuity_cm2);
  summary.set("eoa_gorlin_cm2", h.eoa_gorlin_cm2);
  summary.set("dp_mean_forward_mmHg", h.dp_mean_forward_mmHg);
  summary.set("dp_max_mmHg", h.dp_max_mmHg);
  summary.set("doppler_max_mmHg", h.doppler_max_mmHg);
  summary.set("doppler_mean_forward_mmHg", h.doppler_mean_forward_mmHg);
  summary.set("vti_cm", h.vti_cm);
  summary.set("stroke_volume_ml", h.stroke_volume_ml);
  summary.set("closing_volume_ml", h.closing_volume_ml);
  summary.set("leakage_volume_ml", h.leakage_volume_ml);
  summary.set("regurgitation_percent", h.regurgitation_percent);
  if (cfg.geometric_orifice > 0) summary.set("performance_index", h.performance_index);
  summary.set("closure_time_s", h.closure_s);
  summary.set("end_forward_flow_s", h.end_forward_s);
  summary.set("indices_depth_m", cfg.depth);
  summary.set("indices_window_s", std::string(std::to_string(v.time.front()) + " to " + std::to_string(v.time.back())));

  std::ofstream md(out / "indices.md");
  char line[256];
  md << "# Haemodynamic indices\n\n";
  std::snprintf(line, sizeof line, "Cycle %.4f–%.4f s; 2D model, depth %.4g m (flows per metre × depth).\n\n",
                v.time.front(), v.time.back(), cfg.depth);
  md << line << "| index | value |\n|---|---|\n";
  auto row = [&](const char* name, double value, const char* unit) {
    std::snprintf(line, sizeof line, "| %s | %.4g %s |\n", name, value, unit);
    md << line;
  };
  row("forward flow time", h.forward_time_s, "s");
  row("stroke volume", h.stroke_volume_ml, "ml");
  row("Δp mean in forward flow", h.dp_mean_forward_mmHg, "mmHg");
  row("Δp max", h.dp_max_mmHg, "mmHg");
  row("Doppler 4v² max", h.doppler_max_mmHg, "mmHg");
  row("Doppler 4v² mean in forward flow", h.doppler_mean_forward_mmHg, "mmHg");
  row("VTI", h.vti_cm, "cm");
  row("EOA (continuity)", h.eoa_continuity_cm2, "cm²");
  row("EOA (Gorlin)", h.eoa_gorlin_cm2, "cm²");
  if (cfg.geometric_orifice > 0) row("performance index", h.performance_index, "");
  row("end of forward flow", h.end_forward_s, "s");
  row("closure time", h.closure_s, "s (−1: never closed)");
  row("closing volume", h.closing_volume_ml, "ml");
  row("leakage volume", h.leakage_volume_ml, "ml");
  row("regurgitation", h.regurgitation_percent, "%");
}

}  // namespace valvefsi::app
