// Times the meshing of a hinged-leaflet case at the angles a run remeshes at: the valve_channel
// generator or the geometry files (mesh/conduit_with_bodies), one case file each, side by
// side in the same run. A benchmark that prints figures, not a test: run it alone.
//
//   build/apps/valvefsi_bench_remesh cases/tue_validation.toml cases/tue_validation_geometry.toml [--angles N]
//
// For each case: the mean wall time per mesh over N poses evenly spread from the bodies' initial
// angles to their opening stops (the case's [body] URDF), the cells and the worst cell quality met.

#include "apps/case/case_config.hpp"
#include "apps/case_mesh.hpp"
#include "mesh/quality.hpp"
#include "physics/rigid_joint.hpp"

#include <algorithm>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

using namespace valvefsi;

namespace {

struct Timing {
  double seconds_per_mesh = 0, worst_quality = 1;
  long cells = 0;
};

// Each body at the same fraction of its way from its initial angle to its farther stop (the
// opening): the range a run visits (a closing stop below the seat would overlap the leaflets).
void pose(cases::CaseConfig& at, const std::vector<physics::RigidJoint>& joints, double fraction) {
  std::vector<double> theta;
  for (const auto& j : joints) {
    const double far = std::abs(j.upper - j.initial) > std::abs(j.lower - j.initial) ? j.upper : j.lower;
    theta.push_back(j.initial + fraction * (far - j.initial));
  }
  if (at.mesh.source == cases::MeshSource::Geometry) {
    for (std::size_t b = 0; b < theta.size(); ++b) at.mesh.geometry.bodies[b].angle = theta[b];
  } else if (at.mesh.source == cases::MeshSource::BileafletChannel) {
    at.mesh.bileaflet_channel.phi_upper = theta[0], at.mesh.bileaflet_channel.phi_lower = M_PI - theta[1];
  } else {
    at.mesh.valve_channel.theta = theta[0];
  }
}

Timing time_meshes(const cases::CaseConfig& config, int angles) {
  std::vector<physics::RigidJoint> joints;
  for (const auto& name : config.body.joints.empty() ? std::vector<std::string>{config.body.joint} : config.body.joints)
    joints.push_back(physics::read_joint(config.body.urdf, name));
  Timing t;
  double total = 0;
  for (int k = 0; k < angles; ++k) {
    cases::CaseConfig at = config;
    pose(at, joints, (k + 0.5) / angles);
    const auto t0 = std::chrono::steady_clock::now();
    const mesh::Mesh m = app::build_case_mesh(at);
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto q = mesh::cell_quality(m);
    t.worst_quality = std::min(t.worst_quality, *std::min_element(q.begin(), q.end()));
    t.cells += m.num_cells();
  }
  t.seconds_per_mesh = total / angles, t.cells /= angles;
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  int angles = 20;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--angles") && i + 1 < argc) angles = std::max(1, std::atoi(argv[++i]));
    else files.push_back(argv[i]);
  }
  if (files.empty()) {
    std::fprintf(stderr, "usage: valvefsi_bench_remesh CASE.toml [CASE.toml ...] [--angles N]\n");
    return 2;
  }
  try {
    std::printf("| case | mesh source | ms per mesh | cells (mean) | worst quality |\n|---|---|---|---|---|\n");
    for (const auto& f : files) {
      const cases::CaseConfig c = cases::read_case(f);
      const Timing t = time_meshes(c, angles);
      std::printf("| %s | %s | %.0f | %ld | %.3f |\n", c.name.c_str(),
                  c.mesh.source == cases::MeshSource::Geometry ? "geometry files" : "generator", 1e3 * t.seconds_per_mesh,
                  t.cells, t.worst_quality);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "valvefsi_bench_remesh: %s\n", e.what());
    return 2;
  }
  return 0;
}
