#pragma once
// Runs a bileaflet-valve case — mesh.source = "bileaflet_channel" with the two leaflets'
// joints in [body] (solver/rigid_bodies_problem.hpp) — and writes its output folder: summary.json,
// history.csv, remeshes.csv, case.toml, indices.md with [indices].
//
// summary.json: phi_upper_max_deg, phi_lower_max_deg, phi_upper_min_deg, phi_lower_min_deg
// (the angles from the valve plane over the run), contact_active_steps, stop_active_steps,
// min_contact_gap_m, remeshes, min_mesh_quality, dofs, steps, step_cuts, newton_iterations,
// worst_newton_iterations, newton_backtracks, newton_fresh_retries, factorizations,
// wall_seconds, and the indices' keys.

#include "apps/case/case_config.hpp"
#include "apps/run_case.hpp"

namespace valvefsi::app {

void run_bileaflet_case(const cases::CaseConfig& config, const RunOptions& options);

}  // namespace valvefsi::app
