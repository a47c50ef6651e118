// Case files: the shipped benchmark cases, the to_toml round trip, --set overrides, and one
// broken file per error class (tests/bad_cases/).
#include "apps/case/case_config.hpp"
#include "tests/bad_cases/expected.hpp"
#include "apps/boundary_data.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace valvefsi::cases;

namespace {

const fs::path kSource = VALVEFSI_SOURCE_DIR;
const fs::path kCases = kSource / "cases";
const fs::path kBad = kSource / "tests" / "bad_cases";

fs::path scratch_dir() {
  fs::path d = fs::path(VALVEFSI_BINARY_DIR) / "test_case_scratch";
  fs::create_directories(d);
  return d;
}

fs::path write_file(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p;
}

const BoundaryConfig& boundary(const CaseConfig& c, const std::string& name) {
  for (const auto& b : c.boundaries)
    if (b.name == name) return b;
  throw std::runtime_error("no boundary " + name);
}

// The message of the CaseError that read_case throws (fails the test if none is thrown).
std::string error_of(const fs::path& file, const std::vector<std::string>& overrides = {}) {
  try {
    read_case(file, overrides);
  } catch (const CaseError& e) {
    return e.what();
  }
  ADD_FAILURE() << file << " was accepted";
  return "";
}

// Writes to_toml(c) to a scratch file and reads it back.
CaseConfig round_trip(const CaseConfig& c, const std::string& stem) {
  CaseConfig back = read_case(write_file(scratch_dir() / (stem + ".toml"), to_toml(c)));
  back.file = c.file;  // the only field that names where it was read from
  return back;
}

}  // namespace

// ------------------------------------------------------------------ shipped cases

TEST(ShippedCases, Cylinder2D1IsTheSteadyBenchmark) {
  CaseConfig c = read_case(kCases / "cylinder_2d1.toml");
  EXPECT_EQ(c.name, "cylinder_2d1");
  EXPECT_EQ(c.mesh.source, MeshSource::ChannelCylinder);
  EXPECT_EQ(c.mesh.order, 2);
  const ChannelCylinderParams& g = c.mesh.channel_cylinder;
  EXPECT_DOUBLE_EQ(g.length, 2.2);
  EXPECT_DOUBLE_EQ(g.height, 0.41);
  EXPECT_DOUBLE_EQ(g.center[0], 0.2);
  EXPECT_DOUBLE_EQ(g.center[1], 0.2);
  EXPECT_DOUBLE_EQ(g.radius, 0.05);
  EXPECT_DOUBLE_EQ(g.h_far, 0.025);
  EXPECT_DOUBLE_EQ(g.h_cylinder, 0.0015);
  EXPECT_DOUBLE_EQ(g.h_wake, 0.012);
  EXPECT_DOUBLE_EQ(c.fluid.density, 1.0);
  EXPECT_DOUBLE_EQ(c.fluid.viscosity, 1e-3);
  ASSERT_EQ(c.boundaries.size(), 4u);
  const BoundaryConfig& in = boundary(c, "inlet");
  EXPECT_EQ(in.type, BoundaryType::Velocity);
  EXPECT_EQ(in.profile, Profile::Parabolic);
  EXPECT_DOUBLE_EQ(in.peak_velocity, 0.3);
  EXPECT_EQ(in.direction, (std::array<double, 2>{1.0, 0.0}));
  EXPECT_EQ(in.profile_from, (std::array<double, 2>{0.0, 0.0}));
  EXPECT_EQ(in.profile_to, (std::array<double, 2>{0.0, 0.41}));
  EXPECT_EQ(in.time_function, TimeFunction::Constant);
  EXPECT_EQ(boundary(c, "walls").type, BoundaryType::NoSlip);
  EXPECT_EQ(boundary(c, "cylinder").type, BoundaryType::NoSlip);
  EXPECT_EQ(boundary(c, "outlet").type, BoundaryType::DoNothing);
  EXPECT_EQ(c.time.scheme, TimeScheme::Steady);
  EXPECT_EQ(c.forces.boundary, "cylinder");
  EXPECT_DOUBLE_EQ(c.forces.reference_velocity, 0.2);
  EXPECT_DOUBLE_EQ(c.forces.reference_length, 0.1);
  ASSERT_EQ(c.forces.pressure_points.size(), 2u);
  EXPECT_EQ(c.forces.pressure_points[0], (std::array<double, 2>{0.15, 0.2}));
  EXPECT_EQ(c.forces.pressure_points[1], (std::array<double, 2>{0.25, 0.2}));
  // Re = U_mean D / nu = 20.
  EXPECT_NEAR(c.forces.reference_velocity * 2 * g.radius * c.fluid.density / c.fluid.viscosity,
              20.0, 1e-12);
}

TEST(ShippedCases, Cylinder2D2IsPeriodicShedding) {
  CaseConfig c = read_case(kCases / "cylinder_2d2.toml");
  EXPECT_EQ(c.name, "cylinder_2d2");
  EXPECT_DOUBLE_EQ(c.fluid.viscosity, 1e-3);
  const BoundaryConfig& in = boundary(c, "inlet");
  EXPECT_DOUBLE_EQ(in.peak_velocity, 1.5);
  EXPECT_EQ(in.time_function, TimeFunction::Constant);
  EXPECT_EQ(c.time.scheme, TimeScheme::BDF2);
  EXPECT_DOUBLE_EQ(c.time.dt, 0.0025);
  EXPECT_DOUBLE_EQ(c.time.end, 10.0);
  EXPECT_DOUBLE_EQ(c.forces.reference_velocity, 1.0);
  EXPECT_DOUBLE_EQ(c.forces.reference_length, 0.1);
}

TEST(ShippedCases, Cylinder2D3IsTheSineInflow) {
  CaseConfig c = read_case(kCases / "cylinder_2d3.toml");
  EXPECT_EQ(c.name, "cylinder_2d3");
  const BoundaryConfig& in = boundary(c, "inlet");
  EXPECT_DOUBLE_EQ(in.peak_velocity, 1.5);
  EXPECT_EQ(in.time_function, TimeFunction::Sine);
  EXPECT_DOUBLE_EQ(in.time_scale, 8.0);
  EXPECT_EQ(c.time.scheme, TimeScheme::BDF2);
  EXPECT_DOUBLE_EQ(c.time.dt, 0.005);
  EXPECT_DOUBLE_EQ(c.time.end, 8.0);
  EXPECT_EQ(c.output.fields_every, 100);
  EXPECT_DOUBLE_EQ(c.forces.reference_velocity, 1.0);
}

TEST(ShippedCases, TueValidationHasTheThesisParameters) {
  // REFERENCE.md §3: fluid, channel, inflow pulse, time step, three cycles; the leaflet from
  // the URDF (hinge at the upstream sinus edge on the top wall, closed at 0.384 rad), meshed
  // 20 mm long (the documented reading).
  CaseConfig c = read_case(kCases / "tue_validation.toml");
  EXPECT_EQ(c.mesh.source, MeshSource::ValveChannel);
  EXPECT_DOUBLE_EQ(c.fluid.density, 1090.0);
  EXPECT_DOUBLE_EQ(c.fluid.viscosity, 4e-3);
  const auto& g = c.mesh.valve_channel;
  EXPECT_DOUBLE_EQ(g.channel_height, 0.02);
  EXPECT_DOUBLE_EQ(g.inflow_length, 0.04);
  EXPECT_DOUBLE_EQ(g.outflow_length, 0.04);
  EXPECT_DOUBLE_EQ(g.sinus_radius, 0.02);
  EXPECT_DOUBLE_EQ(g.transition_radius, 0.0075);
  EXPECT_DOUBLE_EQ(g.leaflet_length, 0.02);
  EXPECT_DOUBLE_EQ(g.leaflet_thickness, 0.001);
  EXPECT_DOUBLE_EQ(g.hinge_x.value(), 0.04);
  EXPECT_NEAR(g.hinge_offset, 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(g.theta, 0.384);
  const BoundaryConfig& in = boundary(c, "inlet");
  EXPECT_EQ(in.time_function, TimeFunction::AorticPulse);
  EXPECT_DOUBLE_EQ(in.pulse_mean, 0.04);
  EXPECT_DOUBLE_EQ(in.pulse_amplitude, 0.11);
  EXPECT_DOUBLE_EQ(in.period, 2.45);
  EXPECT_DOUBLE_EQ(in.start_time, 2.05);
  // The pulse: u = 0 at the start (t0 = 2.05 s), continuous at 0.37 T_p, peak 0.15 m/s,
  // minimum -0.015 m/s at t/T_p = 0.685 (all from REFERENCE.md §3).
  EXPECT_NEAR(valvefsi::app::aortic_pulse(in, 0.0), 0.0, 1e-4);
  const double t37 = 0.37 * 2.45 - 2.05 + 2.45;  // run time of τ = 0.37
  EXPECT_NEAR(valvefsi::app::aortic_pulse(in, t37 - 1e-9), valvefsi::app::aortic_pulse(in, t37 + 1e-9), 1e-8);
  EXPECT_NEAR(valvefsi::app::aortic_pulse(in, 0.185 * 2.45 - 2.05 + 2.45), 0.15, 1e-12);
  EXPECT_NEAR(valvefsi::app::aortic_pulse(in, 0.685 * 2.45 - 2.05 + 2.45), -0.015, 1e-12);
  EXPECT_EQ(c.time.scheme, TimeScheme::BDF2);
  EXPECT_DOUBLE_EQ(c.time.dt, 0.00245);
  EXPECT_DOUBLE_EQ(c.time.end, 7.35);
  EXPECT_TRUE(c.body.present);
  EXPECT_EQ(c.body.joint, "hinge");
}

TEST(ShippedCases, MissingCaseFile) {
  std::string m = error_of(kCases / "no_such_case.toml");
  EXPECT_NE(m.find("no_such_case.toml: no such case file"), std::string::npos) << m;
}

// ------------------------------------------------------------------ round trip

TEST(RoundTrip, ShippedCasesReadBackEqual) {
  for (const char* name : {"cylinder_2d1", "cylinder_2d2", "cylinder_2d3", "tue_validation",
                           "tue_validation_long_leaflet", "aortic_rigid_ch7_blood", "gap_block",
                           "flexible_leaflet_ch11", "flexible_leaflet_closure", "flexible_leaflet_back_pressure",
                           "bileaflet_2d_straight", "bileaflet_2d_expanding"}) {
    SCOPED_TRACE(name);
    CaseConfig c = read_case(kCases / (std::string(name) + ".toml"));
    CaseConfig back = round_trip(c, std::string("rt_") + name);
    EXPECT_TRUE(back == c) << to_toml(c) << "\n---- read back as ----\n" << to_toml(back);
    EXPECT_EQ(to_toml(back), to_toml(c));  // and the text is a fixed point
  }
}

TEST(RoundTrip, DefaultsAndAwkwardValuesReadBackEqual) {
  // Mostly defaults; a mesh from a file (relative path), a non-unit direction, integers for
  // floats, a third of something, and a boundary name that needs quoting.
  fs::path dir = scratch_dir() / "rt_file_mesh";
  fs::create_directories(dir);
  write_file(dir / "some mesh.msh", "not really a mesh\n");
  fs::path file = write_file(dir / "minimal.toml", R"(
[mesh]
source = "file"
file = "some mesh.msh"
[fluid]
density = 1000
viscosity = 0.0035
[boundary."inflow ring"]
type = "velocity"
peak_velocity = -0.3333333333333333
direction = [3, 4]
profile = "uniform"
time_function = "ramp"
time_scale = 0.1
[boundary.wall]
type = "no_slip"
[time]
scheme = "backward_euler"
dt = 1e-4
end = 0.8
)");
  CaseConfig c = read_case(file);
  EXPECT_EQ(c.name, "minimal");
  EXPECT_EQ(c.mesh.file, (dir / "some mesh.msh").lexically_normal());
  EXPECT_TRUE(c.mesh.file.is_absolute());
  EXPECT_DOUBLE_EQ(c.fluid.density, 1000.0);
  const BoundaryConfig& in = boundary(c, "inflow ring");
  EXPECT_DOUBLE_EQ(in.direction[0], 0.6);
  EXPECT_DOUBLE_EQ(in.direction[1], 0.8);
  EXPECT_EQ(in.profile, Profile::Uniform);
  EXPECT_EQ(in.time_function, TimeFunction::Ramp);
  EXPECT_EQ(c.newton, NewtonConfig{});  // untouched tables keep the documented defaults
  EXPECT_EQ(c.output, OutputConfig{});
  EXPECT_TRUE(c.forces.boundary.empty());
  // Read back from a different folder: the absolute mesh path still resolves.
  CaseConfig back = round_trip(c, "rt_minimal");
  EXPECT_TRUE(back == c) << to_toml(c) << "\n---- read back as ----\n" << to_toml(back);
  EXPECT_EQ(back.name, "minimal");
}

// ------------------------------------------------------------------ overrides

TEST(Overrides, ReplaceAndAddKeys) {
  CaseConfig c = read_case(kCases / "cylinder_2d1.toml",
                           {"time.dt=0.005", "time.scheme=\"bdf2\"", "time.end = 2",
                            "fluid.viscosity=2e-3", "fluid.density=2",
                            "boundary.inlet.peak_velocity=1.5", "output.fields_every=10",
                            "mesh.channel_cylinder.h_cylinder=0.001"});
  EXPECT_EQ(c.time.scheme, TimeScheme::BDF2);
  EXPECT_DOUBLE_EQ(c.time.dt, 0.005);
  EXPECT_DOUBLE_EQ(c.time.end, 2.0);  // an integer where a float is expected
  EXPECT_DOUBLE_EQ(c.fluid.viscosity, 2e-3);
  EXPECT_DOUBLE_EQ(c.fluid.density, 2.0);
  EXPECT_DOUBLE_EQ(boundary(c, "inlet").peak_velocity, 1.5);
  EXPECT_EQ(c.output.fields_every, 10);
  EXPECT_DOUBLE_EQ(c.mesh.channel_cylinder.h_cylinder, 0.001);
  EXPECT_DOUBLE_EQ(c.forces.reference_length, 0.1);  // the rest is the file's
}

TEST(Overrides, BareWordIsAString) {
  CaseConfig c = read_case(kCases / "cylinder_2d1.toml", {"time.scheme=backward_euler"});
  EXPECT_EQ(c.time.scheme, TimeScheme::BackwardEuler);
  CaseConfig d = read_case(kCases / "cylinder_2d1.toml", {"case.name=renamed"});
  EXPECT_EQ(d.name, "renamed");
}

TEST(Overrides, QuotedKeyPartsNameTheSameTable) {
  CaseConfig c = read_case(kCases / "cylinder_2d1.toml", {"boundary.\"inlet\".peak_velocity=0.45"});
  EXPECT_DOUBLE_EQ(boundary(c, "inlet").peak_velocity, 0.45);
  EXPECT_EQ(c.boundaries.size(), 4u);
}

TEST(Overrides, LaterOverrideWins) {
  CaseConfig c =
      read_case(kCases / "cylinder_2d1.toml", {"newton.max_iterations=5", "newton.max_iterations=7"});
  EXPECT_EQ(c.newton.max_iterations, 7);
}

TEST(Overrides, ValuesAreValidatedLikeFileValues) {
  const fs::path f = kCases / "cylinder_2d1.toml";
  std::string m = error_of(f, {"fluid.viscosity=-1"});
  EXPECT_NE(m.find("key 'fluid.viscosity': must be in [1e-07, 10], got -1"), std::string::npos) << m;
  m = error_of(f, {"fluid.viscosity=1e-3 Pa s"});
  EXPECT_NE(m.find("expected a number in SI units (Pa s)"), std::string::npos) << m;
  m = error_of(f, {"time.scheme=bdf3"});
  EXPECT_NE(m.find("unknown value \"bdf3\""), std::string::npos) << m;
  m = error_of(f, {"newton.max_backtracks=-1"});
  EXPECT_NE(m.find("key 'newton.max_backtracks': must be in [0, 20], got -1"), std::string::npos) << m;
  EXPECT_EQ(read_case(f, {"newton.max_backtracks=4"}).newton.max_backtracks, 4);
}

TEST(Overrides, UnknownKeyIsRejected) {
  std::string m = error_of(kCases / "cylinder_2d1.toml", {"time.dtt=0.01"});
  EXPECT_NE(m.find("cylinder_2d1.toml"), std::string::npos) << m;
  EXPECT_NE(m.find("key 'time.dtt': unknown key (did you mean 'dt'?) (from --set)"),
            std::string::npos)
      << m;
  m = error_of(kCases / "cylinder_2d1.toml", {"solver.linear=umfpack"});
  EXPECT_NE(m.find("key 'solver': unknown table [solver]"), std::string::npos) << m;
}

TEST(Overrides, MalformedOverride) {
  for (const char* bad : {"xyz", "=1", " = 1", "time..dt=1", "time.=1", ".dt=1"}) {
    SCOPED_TRACE(bad);
    std::string m = error_of(kCases / "cylinder_2d1.toml", {bad});
    EXPECT_NE(m.find("--set '" + std::string(bad) + "': expected key=value"), std::string::npos)
        << m;
    EXPECT_EQ(m.find('\n'), std::string::npos);
  }
}

TEST(Overrides, CannotDescendIntoAValue) {
  std::string m = error_of(kCases / "cylinder_2d1.toml", {"fluid.density.unit=1"});
  EXPECT_NE(m.find("key 'fluid.density'"), std::string::npos) << m;
  EXPECT_NE(m.find("not a table"), std::string::npos) << m;
}

// ------------------------------------------------------------------ where keys apply

// A key is declared once, with where it applies (apps/case/*_keys.cpp): the reader names why
// it does not apply here, and the resolved case leaves it out.
TEST(KeysApply, AKeyWhereItDoesNotApplyIsRejectedWithTheReason) {
  std::string m = error_of(kCases / "tue_validation.toml", {"body.joints=[\"a\", \"b\"]"});
  EXPECT_NE(m.find("key 'body.joints': only for a bileaflet_channel or geometry mesh"), std::string::npos) << m;
  m = error_of(kCases / "bileaflet_2d_straight.toml", {"body.alpha=0.5"});
  EXPECT_NE(m.find("key 'body.alpha': only with integrator = \"family\""), std::string::npos) << m;
  m = error_of(kCases / "flexible_leaflet_back_pressure.toml", {"boundary.inlet.closed_phase.start=0.5"});
  EXPECT_NE(m.find("key 'boundary.inlet.closed_phase': only allowed on a velocity boundary"), std::string::npos) << m;
  m = error_of(kCases / "cylinder_2d1.toml", {"mesh.file=x.msh"});
  EXPECT_NE(m.find("key 'mesh.file': only allowed when mesh.source = \"file\""), std::string::npos) << m;
}

TEST(KeysApply, TheResolvedCaseWritesOnlyTheKeysThatApply) {
  const std::string pulse = to_toml(read_case(kCases / "tue_validation.toml"));
  EXPECT_NE(pulse.find("pulse_mean = 0.04  # m/s"), std::string::npos) << pulse;
  EXPECT_EQ(pulse.find("peak_velocity"), std::string::npos) << pulse;  // the pulse is the velocity
  EXPECT_EQ(pulse.find("time_scale"), std::string::npos) << pulse;
  EXPECT_EQ(pulse.find("omega"), std::string::npos) << pulse;  // monolithic coupling
  const std::string relaxed = to_toml(read_case(kCases / "tue_validation.toml", {"coupling.mode=relaxed"}));
  EXPECT_NE(relaxed.find("omega = 0.025"), std::string::npos) << relaxed;
  EXPECT_EQ(relaxed.find("delta"), std::string::npos) << relaxed;
  const std::string cylinder = to_toml(read_case(kCases / "cylinder_2d1.toml"));
  EXPECT_EQ(cylinder.find("\nfile ="), std::string::npos) << cylinder;
  EXPECT_EQ(cylinder.find("\nstabilisation"), std::string::npos) << cylinder;  // "none", the default, is left out
  EXPECT_EQ(cylinder.find("[body]"), std::string::npos) << cylinder;
}

// ------------------------------------------------------------------ broken case files

using valvefsi::test::BadCase;
using valvefsi::test::kBadCases;  // tests/bad_cases/expected.hpp (shared with test_valvefsi_cli)

namespace valvefsi::test {
void PrintTo(const BadCase& bc, std::ostream* os) { *os << bc.file; }
}  // namespace valvefsi::test

class BadCaseFile : public testing::TestWithParam<BadCase> {};

TEST_P(BadCaseFile, IsRejectedWithOneLineNamingFileKeyAndReason) {
  const BadCase& bc = GetParam();
  const fs::path file = kBad / bc.file;
  ASSERT_TRUE(fs::exists(file)) << file;
  std::string m;
  try {
    read_case(file);
    FAIL() << file << " was accepted";
  } catch (const CaseError& e) {
    m = e.what();
    EXPECT_EQ(e.file(), file.string());
  }
  EXPECT_EQ(m.rfind(file.string(), 0), 0u) << m;  // starts with the file name
  EXPECT_NE(m.find(bc.key), std::string::npos) << m;
  EXPECT_NE(m.find(bc.reason), std::string::npos) << m;
  EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

INSTANTIATE_TEST_SUITE_P(All, BadCaseFile, testing::ValuesIn(kBadCases),
                         [](const testing::TestParamInfo<BadCase>& info) {
                           return fs::path(info.param.file).stem().string();
                         });

TEST(BadCaseFiles, EveryFileInTheFolderIsInTheTable) {
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(kBad)) {
    if (e.path().extension() != ".toml") continue;
    ++n;
    bool listed = false;
    for (const BadCase& bc : kBadCases) listed |= e.path().filename() == bc.file;
    EXPECT_TRUE(listed) << e.path() << " is not in kBadCases";
  }
  EXPECT_EQ(n, std::size(kBadCases));
  EXPECT_GE(n, 12u);
}
