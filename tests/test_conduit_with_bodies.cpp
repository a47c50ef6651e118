// The fluid region from geometry files (mesh/conduit_with_bodies): the TU/e channel and
// leaflet from cases/geometry/ against the generator that builds the same geometry in code
// (mesh/valve_channel), at several angles; and each kind of bad geometry refused with one
// line naming the file.

#include "mesh/bileaflet_channel.hpp"
#include "mesh/conduit_with_bodies.hpp"
#include "mesh/measure.hpp"
#include "mesh/quality.hpp"
#include "mesh/valve_channel.hpp"

#include "tests/support/message_of.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

using namespace valvefsi::mesh;
using valvefsi::testsupport::message_of;
using Eigen::Vector2d;

namespace {

const std::string kCases = VALVEFSI_SOURCE_DIR "/cases/geometry/";
const std::string kBad = VALVEFSI_SOURCE_DIR "/tests/geometry/";

// The TU/e leaflet (hinge on the top wall at the sinus's upstream edge) at angle theta.
ConduitWithBodies tue_files(double theta) {
  ConduitWithBodies g;
  g.conduit = kCases + "tue_channel.geo";
  PlacedBody b;
  b.shape = kCases + "tue_leaflet.brep", b.group = "leaflet";
  b.origin = {0.04, 0.02}, b.angle = theta;
  g.bodies = {b};
  return g;
}

ValveChannelGeometry tue_generator(double theta) {
  ValveChannelGeometry g;
  g.leaflet_length = 0.020, g.theta = theta;
  return g;
}

double group_length(const Mesh& m, const std::string& name) { return p2_length(m, m.tag(name)); }

double min_quality(const Mesh& m) {
  const auto q = cell_quality(m);
  return *std::min_element(q.begin(), q.end());
}

}  // namespace

// The same geometry from files and from code: the same fluid area (both meshes' P2 areas are
// exact for their curved cells, so they differ only by how each follows the arcs), the same
// boundary lengths, about as many cells, and cells as well shaped.
TEST(ConduitWithBodies, TheTueChannelFromFilesIsTheGeneratorsAtEveryAngle) {
  for (double theta : {0.384, 0.9, 1.3, 1.62}) {
    const Mesh files = mesh_conduit_with_bodies(tue_files(theta));
    const Mesh code = mesh_valve_channel(tue_generator(theta));
    const double a_files = p2_area(files), a_code = p2_area(code);
    std::printf("theta %.3f: area %.10e / %.10e (rel %.2e), cells %d / %d, min quality %.3f / %.3f\n", theta, a_files,
                a_code, std::abs(a_files / a_code - 1), files.num_cells(), code.num_cells(),
                min_quality(files), min_quality(code));
    EXPECT_NEAR(a_files / a_code, 1, 1e-8) << theta;
    for (const char* group : {"inlet", "outlet", "wall", "leaflet"})
      EXPECT_NEAR(group_length(files, group), group_length(code, group), 1e-6 * group_length(code, group))
          << group << " at " << theta;
    EXPECT_NEAR(double(files.num_cells()) / code.num_cells(), 1, 0.15) << theta;
    EXPECT_GT(min_quality(files), 0.6 * min_quality(code)) << theta;
  }
}

// The ATS bileaflet section: two leaflets from one shape file, mirrored through their joints'
// angles (upper θ = φ, lower θ = π − φ), against the generator from closed to open.
TEST(ConduitWithBodies, TheAtsBileafletFromFilesIsTheGeneratorsAtEveryAngle) {
  for (double phi_deg : {25.53, 50.0, 85.0}) {
    const double phi = phi_deg * M_PI / 180;
    ConduitWithBodies g;
    g.conduit = kCases + "ats22_conduit_straight.geo";
    g.h_far = 0.001, g.h_body = 0.0002, g.h_gap = 0.0001, g.min_gap = 5e-5;
    PlacedBody up, lo;
    up.shape = lo.shape = kCases + "ats22_leaflet.brep";
    up.group = "leaflet_upper", lo.group = "leaflet_lower";
    up.origin = {0.05, 0.008389468}, lo.origin = {0.05, -0.008389468};
    up.angle = phi, lo.angle = M_PI - phi;
    g.bodies = {up, lo};
    BileafletChannelGeometry b;
    b.phi_upper = b.phi_lower = phi;
    const Mesh files = mesh_conduit_with_bodies(g), code = mesh_bileaflet_channel(b);
    const double a_files = p2_area(files), a_code = p2_area(code);
    std::printf("phi %.2f deg: area %.10e / %.10e (rel %.2e), cells %d / %d, min quality %.3f / %.3f\n", phi_deg,
                a_files, a_code, std::abs(a_files / a_code - 1), files.num_cells(), code.num_cells(),
                min_quality(files), min_quality(code));
    EXPECT_NEAR(a_files / a_code, 1, 1e-10) << phi_deg;
    for (const char* group : {"inlet", "outlet", "wall", "leaflet_upper", "leaflet_lower"})
      EXPECT_NEAR(group_length(files, group), group_length(code, group), 1e-9 * group_length(code, group))
          << group << " at " << phi_deg;
    EXPECT_NEAR(double(files.num_cells()) / code.num_cells(), 1, 0.25) << phi_deg;
    EXPECT_GT(min_quality(files), 0.6 * min_quality(code)) << phi_deg;
  }
}

// A URDF <box> is a body too: the ATS leaflets as boxes give the fluid region of their shape file.
TEST(ConduitWithBodies, ABoxBodyIsItsShapeFile) {
  ConduitWithBodies g;
  g.conduit = kCases + "ats22_conduit_straight.geo";
  g.h_far = 0.002, g.h_body = 0.0004, g.h_gap = 0.0002, g.min_gap = 5e-5;
  PlacedBody file;
  file.shape = kCases + "ats22_leaflet.brep", file.group = "leaflet_upper";
  file.origin = {0.05, 0.008389468}, file.angle = 0.7;
  PlacedBody box = file;
  box.shape.clear();
  box.box = {0.011065961, 0.0007}, box.box_offset = 0.011065961 / 2 - 0.002;  // centre c/2 - e below the pivot
  g.bodies = {file};
  const Mesh a = mesh_conduit_with_bodies(g);
  g.bodies = {box};
  const Mesh b = mesh_conduit_with_bodies(g);
  EXPECT_NEAR(p2_area(a), p2_area(b), 1e-14);
  EXPECT_NEAR(group_length(a, "leaflet_upper"), group_length(b, "leaflet_upper"), 1e-13);
  EXPECT_NEAR(group_length(a, "leaflet_upper"), 2 * (0.011065961 + 0.0007), 1e-12);
}

// Each kind of bad geometry is refused by one line that starts with the file at fault and says
// what is wrong.
TEST(ConduitWithBodies, BadGeometryIsRefusedNamingTheFile) {
  auto refused = [](const ConduitWithBodies& g, const std::string& file, const std::string& what) {
    const std::string m = message_of([&] { mesh_conduit_with_bodies(g); });
    std::printf("%s\n", m.c_str());
    EXPECT_EQ(m.rfind(file, 0), 0u) << m;
    EXPECT_NE(m.find(what), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  };
  ConduitWithBodies g = tue_files(0.384);
  const std::string shape = g.bodies[0].shape.string(), conduit = g.conduit.string();

  g.conduit = kBad + "unnamed_wall.geo";
  refused(g, g.conduit.string(), "is in no physical curve group");
  g.conduit = kBad + "broken.geo";
  refused(g, g.conduit.string(), "Gmsh cannot read it");
  g.conduit = kBad + "builtin_kernel.geo";
  refused(g, g.conduit.string(), "has no OpenCASCADE surface");
  g.conduit = kBad + "no_such_conduit.geo";
  refused(g, g.conduit.string(), "no such conduit file");

  g = tue_files(0.384);
  g.bodies[0].origin = {0.04, 0.015};  // the hinge 5 mm below the wall: the tip goes through the floor
  refused(g, shape, "crosses the conduit's boundary");
  g = tue_files(0.1);                  // the tip 0.05 mm above the floor
  refused(g, shape, "below min_gap 0.2 mm");
  g = tue_files(0.384);
  g.bodies[0].origin = {0.5, 0.5};
  refused(g, shape, "lies outside the conduit");
  g = tue_files(0.384);
  g.bodies[0].shape = kBad + "no_such_leaflet.brep";
  refused(g, g.bodies[0].shape.string(), "no such shape file");
  g.bodies[0].shape = conduit;
  refused(g, conduit, "a body's shape is a .brep or .step file");
  g = tue_files(0.384);
  g.bodies[0].group = "wall";
  refused(g, conduit, "has a group 'wall', the name of a body's boundary");
}
