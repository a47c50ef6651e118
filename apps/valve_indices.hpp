#pragma once
// The haemodynamic indices of a valve run ([indices], physics/haemodynamic_indices.hpp) over
// its last full cycle, into summary.json and a readable indices.md.

#include "apps/case/case_config.hpp"
#include "apps/io/summary_json.hpp"
#include "apps/output/series_recorder.hpp"

#include <filesystem>
#include <vector>

namespace valvefsi::app {

// Per accepted step of a run.
struct ValveRunSeries {
  std::vector<double> time, flow_in, pressure_drop, orifice_velocity;
  std::vector<bool> closed;  // the valve is shut (a contact or the closed stop is active)
};

// A run's series from its recorder: time, "flow_in [m2/s]", "pressure_drop" (NaN without
// two pressure points) and "orifice_velocity [m/s]", with the valve shut where `closed` says.
ValveRunSeries valve_run_series(const SeriesRecorder& r, std::vector<bool> closed);

// The cycle is [t_end − period, t_end] (the whole run when shorter; summary key
// indices_window_s says which). The end of forward flow and closure as in
// physics/haemodynamic_indices.hpp (the largest volume passed; the first closed step after).
// Writes the summary keys eoa_continuity_cm2, eoa_gorlin_cm2, dp_mean_forward_mmHg,
// dp_max_mmHg, doppler_max_mmHg, doppler_mean_forward_mmHg, vti_cm, stroke_volume_ml,
// closing_volume_ml, leakage_volume_ml, regurgitation_percent, performance_index (with a
// geometric orifice), end_forward_flow_s, closure_time_s, indices_depth_m, indices_window_s;
// OUT/indices.md, and OUT/indices_cycles.csv with the same indices for every full cycle
// [cT, (c + 1)T] of the run.
void report_indices(io::SummaryJson& summary, const std::filesystem::path& out, const cases::IndicesConfig& cfg,
                    const ValveRunSeries& s);

}  // namespace valvefsi::app
