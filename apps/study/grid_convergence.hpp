#pragma once
// Observed order, Richardson extrapolation and the grid convergence index of one output on
// three systematically refined levels (Roache 1998; Celik et al. 2008, "Procedure for
// estimation and reporting of uncertainty due to discretization in CFD applications",
// J. Fluids Eng. 130, 078001), with non-constant refinement ratios. Works the same for mesh
// size h and time step Δt.

#include <string>
#include <vector>

namespace valvefsi::app {

struct GridConvergence {
  // Inputs, finest first: h1 < h2 < h3 and the output f1, f2, f3 on them.
  double h[3] = {0, 0, 0}, f[3] = {0, 0, 0};
  double r21 = 0, r32 = 0;        // h2/h1, h3/h2
  double order = 0;               // observed p
  double extrapolated = 0;        // Richardson: f1 + (f1 − f2)/(r21^p − 1); NaN when p ≈ 0
  double gci_fine = 0;            // 1.25 |(f1 − f2)/f1| / (r21^p − 1), relative
  double change_finest = 0;       // |f1 − f2|
  std::string behaviour;          // "monotone", "oscillatory", "converged" (f1 = f2 = f3)
  // In the asymptotic range: monotone with p within 25 % of the formal order (when one is
  // given). Outside it no band is invented: extrapolated and gci_fine are NaN, and the
  // verdict says why ("oscillatory", "p = 0.8, formal 2").
  bool asymptotic = false;
  double safety_factor = 1.25;    // Roache's F_s for a three-level study
  std::string verdict;
};

// Levels in any order (each (h, f)); the three smallest h are used. `formal_order` (0: not
// known) is the scheme's order in h for this output. Throws std::invalid_argument with fewer
// than three distinct levels.
GridConvergence grid_convergence(std::vector<double> h, std::vector<double> f, double formal_order = 0);

}  // namespace valvefsi::app
