// Preliminary TU/e validation run (REFERENCE.md §3), driven from C++ until the case-file
// front end for hinged cases exists: the rigid leaflet released from its closed position
// in the eq. VIII.12 pulse, monolithic ALE Navier–Stokes + hinge + stops + remeshing.
//
// Geometric reading (the documented inconsistency): the mesh uses a 20 mm leaflet, since a
// 22 mm one at 22° does not fit in the 20 mm channel (its tip would be 0.4 mm below the
// floor); the inertia keeps the thesis's I = 3.9e-6 kg m²/m of the 22 mm leaflet.
// Stops: closed 0.384 rad (the initial angle), open 1.62 rad (the sinus wall), our choice
// (cases/urdf/tue_leaflet.urdf).
//
//   build/validation/tue_opening [END_SECONDS] [OUT_DIR] [MESH_SCALE] [reuse]
// "reuse": modified Newton (the factorization is kept while the residual contracts).

#include "apps/hinged_run.hpp"
#include "mesh/valve_channel.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace valvefsi;

namespace {
// Eq. VIII.12: T_p = 2.45 s, u_mean = 0.04, u_ampl = 0.11 m/s, periodic; started at
// t0 = 2.05 s (u = 0 there), so the run's time is the thesis's shifted time t'.
double tue_inflow(double t_shifted) {
  constexpr double Tp = 2.45, mean = 0.04, ampl = 0.11, t0 = 2.05;
  const double tau = std::fmod(t0 + t_shifted, Tp) / Tp;
  return tau < 0.37 ? mean + ampl * std::sin(2 * M_PI * tau / 0.74) : mean + 0.5 * ampl * std::sin(2 * M_PI * (tau + 0.26) / 1.26);
}
}  // namespace

int main(int argc, char** argv) {
  const double end = argc > 1 ? std::atof(argv[1]) : 2.45;
  const std::string out = argc > 2 ? argv[2] : "out/tue_opening";
  const double scale = argc > 3 ? std::atof(argv[3]) : 1.5;
  mesh::ValveChannelGeometry g;
  g.leaflet_length = 0.020;
  g.h_far *= scale, g.h_leaflet *= scale, g.h_gap *= scale, g.h_sinus *= scale;
  app::HingedRunParameters p;
  p.setup.mesh_at = [g](double theta) {
    mesh::ValveChannelGeometry gg = g;
    gg.theta = theta;
    return mesh::mesh_valve_channel(gg);
  };
  p.setup.fluid = {1090.0, 4e-3};  // 36 % glycerol in water
  p.setup.motion.model = mesh::MotionModel::kElasticity;
  p.setup.hinge.hinge = mesh::valve_channel_points(g).hinge;
  p.setup.hinge.inertia = 3.9e-6;
  p.setup.hinge.body_group = "leaflet";
  p.setup.no_slip_groups = {"wall"};
  p.inflow = tue_inflow;
  p.dt = 2.45e-3, p.end = end;
  p.initial_angle = 0.384, p.lower = 0.384, p.upper = 1.62;
  p.out = out;
  p.progress_every = 50;
  p.newton.reuse_factorization = argc > 4 && std::string(argv[4]) == "reuse";
  try {
    const auto r = app::run_hinged(p);
    std::printf("TU/e opening: %d steps to t' = %.3f s, theta_max = %.2f deg at t' = %.3f s "
                "(experiment 85.5 deg at 0.95 s, thesis 93.2 deg at 0.88 s), %d remeshes, %d steps on a stop, "
                "worst %d Newton iterations, %ld factorizations, %.0f s\n",
                r.steps, end, r.theta_max * 180 / M_PI, r.t_theta_max, r.remeshes, r.stop_active_steps,
                r.worst_iterations, r.factorizations, r.wall_seconds);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tue_opening: %s\n", e.what());
    return 3;
  }
  return 0;
}
