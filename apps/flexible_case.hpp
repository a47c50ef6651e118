#pragma once
// Runs a flexible-leaflet case — the valve_channel mesh with a [body] leaflet made flexible by
// a [beam] table (the ch. XI segment chain) — and writes its output folder: summary.json,
// history.csv, shape.csv, remeshes.csv, newton.csv, wss_profiles.csv, fields.pvd + VTU,
// case.toml and checkpoint.bin (restart: RunOptions::restart).
//
// summary.json: tip_x_max, tip_y_min (the tip's extremes over the run [m]),
// wss_ventricular_avg_max, wss_aortic_avg_max (the largest face-averaged wall shear stress of
// any step [Pa]), wss_ventricular_max, wss_aortic_max (the largest local value), remeshes,
// min_mesh_quality, dofs, steps, step_cuts, newton_iterations, worst_newton_iterations,
// newton_backtracks, newton_fresh_retries, factorizations, wall_seconds.

#include "apps/case/case_config.hpp"
#include "apps/run_case.hpp"

namespace valvefsi::app {

void run_flexible_case(const cases::CaseConfig& config, const RunOptions& options);

}  // namespace valvefsi::app
