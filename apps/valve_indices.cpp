#include "apps/valve_indices.hpp"

#include "physics/haemodynamic_indices.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace valvefsi::app {

ValveRunSeries valve_run_series(const SeriesRecorder& r, std::vector<bool> closed) {
  ValveRunSeries s;
  s.time = r.column("time"), s.flow_in = r.column("flow_in [m2/s]"), s.pressure_drop = r.column("pressure_drop");
  s.orifice_velocity = r.column("orifice_velocity [m/s]"), s.closed = std::move(closed);
  return s;
}

namespace {

// The steps of [t0, t1] (to round-off) of a run's series.
physics::ValveSeries window(const cases::IndicesConfig& cfg, const ValveRunSeries& s, double t0, double t1) {
  physics::ValveSeries v;
  v.depth = cfg.depth;
  v.geometric_orifice_area = cfg.geometric_orifice;
  for (std::size_t k = 0; k < s.time.size(); ++k) {
    if (s.time[k] < t0 - 1e-12 || s.time[k] > t1 + 1e-12) continue;
    v.time.push_back(s.time[k]), v.flow.push_back(s.flow_in[k]), v.pressure_drop.push_back(s.pressure_drop[k]);
    v.orifice_velocity.push_back(s.orifice_velocity[k]), v.closed.push_back(s.closed.at(k));
  }
  return v;
}

// OUT/indices_cycles.csv: the indices of every full cycle [cT, (c + 1)T] of the run, so that
// their cycle-to-cycle spread can be read (the summary keeps the last cycle's); the end of
// forward flow and the closure counted from the cycle's start (−1: not closed). A cycle the
// indices cannot be computed for (no forward flow) gets a row of NaN.
void write_cycle_table(const std::filesystem::path& out, const cases::IndicesConfig& cfg, const ValveRunSeries& s) {
  std::ofstream csv(out / "indices_cycles.csv");
  csv << "cycle,start_s,end_s,eoa_continuity_cm2,eoa_gorlin_cm2,dp_mean_forward_mmHg,dp_max_mmHg,doppler_max_mmHg,"
         "doppler_mean_forward_mmHg,vti_cm,stroke_volume_ml,closing_volume_ml,leakage_volume_ml,"
         "regurgitation_percent,end_forward_flow_in_cycle_s,closure_in_cycle_s\n";
  csv.precision(17);
  // A period far below the run's length (the key only has to be positive) gives no table
  // rather than an int overflow or millions of rows.
  const double cycles = std::floor(s.time.back() / cfg.period + 1e-9);
  if (!(cycles <= 1e5)) return;
  for (int c = 0; c < int(cycles); ++c) {
    const double t0 = c * cfg.period, t1 = (c + 1) * cfg.period;
    if (t0 < s.time.front() - 1e-12) continue;
    std::array<double, 13> row;
    row.fill(NAN);
    try {
      const auto h = physics::haemodynamic_indices(window(cfg, s, t0, t1));
      row = {h.eoa_continuity_cm2, h.eoa_gorlin_cm2, h.dp_mean_forward_mmHg, h.dp_max_mmHg, h.doppler_max_mmHg,
             h.doppler_mean_forward_mmHg, h.vti_cm, h.stroke_volume_ml, h.closing_volume_ml, h.leakage_volume_ml,
             h.regurgitation_percent, h.end_forward_s - t0, h.closure_s < 0 ? -1.0 : h.closure_s - t0};
    } catch (const std::invalid_argument&) {
    }
    csv << c + 1 << ',' << t0 << ',' << t1;
    for (double x : row) csv << ',' << x;
    csv << '\n';
  }
}

}  // namespace

void report_indices(io::SummaryJson& summary, const std::filesystem::path& out, const cases::IndicesConfig& cfg,
                    const ValveRunSeries& s) {
  if (s.time.size() < 2) return;
  write_cycle_table(out, cfg, s);
  const double t_end = s.time.back(), t0 = std::max(s.time.front(), t_end - cfg.period);
  const physics::ValveSeries v = window(cfg, s, t0, t_end);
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
