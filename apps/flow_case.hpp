#pragma once
// Runs a Navier–Stokes case on a fixed mesh of triangles or tetrahedra (steady or
// time-dependent; solver/flow_problem, solver/flow_problem_3d)
// and writes its output folder (apps/run_case.hpp). summary.json adds, steady: drag, lift,
// their coefficients and the pressure difference; unsteady: the coefficients' maxima and
// their times, the final pressure difference and, under a steady inflow, the shedding
// period, Strouhal number and the last period's maxima.

#include "apps/run_case.hpp"

namespace valvefsi::app {

void run_flow_case(const cases::CaseConfig& config, const RunOptions& options);

}  // namespace valvefsi::app
