#pragma once
// An estimate of a generated mesh's cell count from its parameters, made before Gmsh runs, so
// that a case whose sizes would ask for billions of cells (h_far = 1e-300, size_scale = 1e-300,
// refine_distance = 100) is refused instead of meshed until memory runs out.
//
// A triangle of edge h has area (√3/4) h², so a mesh of size field h(x) has about
// N = (4/√3) ∫ dA / h(x)² cells. Each generator's size is the minimum of its fields h_i, and
// 1/min_i h_i² <= 1/h_far² + Σ_i 1/h_i² over the region where h_i < h_far, so
//   N <= (4/√3) (A / h_far² + Σ_i min(∫_band_i dA / h_i², A / h_min,i²)),
// A the fluid area (bounded above). Each field's band around its curve or point is integrated
// in closed form with its perimeter at distance d bounded by a + b d (a curve of length L on
// both sides: 2L + 2πd; a point: 2πd), its size h_min up to d0 growing linearly to h_far at
// d1. An over-estimate: measured against Gmsh (test_cell_estimate) it is 1-4 times the count.

#include "mesh/bileaflet_channel.hpp"
#include "mesh/block_channel.hpp"
#include "mesh/channel_cylinder.hpp"
#include "mesh/valve_channel.hpp"

#include <string>
#include <vector>

namespace valvefsi::mesh {

// One term of the sum: the cells the far field or one size field adds, and the parameters
// that set it, the one most to blame first (a band that covers the whole domain blames its
// distance, refine_distance; one that does not, its size).
struct CellEstimatePart {
  std::vector<std::string> parameters;
  double cells = 0;
};

struct CellEstimate {
  double cells = 0;                     // the sum of the parts
  std::vector<CellEstimatePart> parts;  // far field first
  const CellEstimatePart& largest() const;
};

CellEstimate estimate_cells(const ChannelCylinderGeometry& g);
CellEstimate estimate_cells(const ValveChannelGeometry& g);        // rigid leaflet or segment chain
CellEstimate estimate_cells(const BlockChannelGeometry& g);
CellEstimate estimate_cells(const BileafletChannelGeometry& g);

}  // namespace valvefsi::mesh
