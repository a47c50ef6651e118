// The valvefsi program end to end: bad input (every file in tests/bad_cases/, command-line
// and mesh errors), a failing Newton solve, and restart from checkpoint.bin.
// Built twice (tests/cases.cmake): without VALVEFSI_CLI_RESTART_TESTS it holds the "input"
// tests, with it the "restart" tests.
#include "tests/bad_cases/expected.hpp"
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include <map>

#include <chrono>
#include <csignal>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>

namespace fs = std::filesystem;
using namespace valvefsi::testsupport;

namespace {

const fs::path kBad = kSourceDir / "tests" / "bad_cases";
const std::string kErr = "valvefsi: error: ";
const std::string kFailed = "valvefsi: run failed: ";

bool starts_with(const std::string& s, const std::string& p) { return s.rfind(p, 0) == 0; }
bool contains(const std::string& s, const std::string& p) { return s.find(p) != std::string::npos; }

// stderr is exactly one line, starting with `prefix`; returns it.
std::string one_error_line(const Result& r, const std::string& prefix) {
  const auto lines = r.err_lines();
  EXPECT_EQ(lines.size(), 1u) << "stderr:\n" << r.err;
  EXPECT_TRUE(r.err.empty() || r.err.back() == '\n') << r.err;
  const std::string line = lines.empty() ? "" : lines.front();
  EXPECT_TRUE(starts_with(line, prefix)) << line;
  return line;
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// `valvefsi check` must give exit code 2 and one error line holding every fragment; `run`
// the same, and leave no summary.json.
[[maybe_unused]] void expect_bad_input(const fs::path& case_file, const std::vector<std::string>& sets,
                      const std::vector<std::string>& fragments, const fs::path& dir) {
  std::vector<std::string> check = {"check", case_file.string()};
  for (const auto& s : sets) check.push_back("--set"), check.push_back(s);
  const fs::path out = dir / "out";
  std::vector<std::string> run = {"run", case_file.string(), "--out", out.string(), "-q"};
  for (const auto& s : sets) run.push_back("--set"), run.push_back(s);
  for (const auto& [what, args] : {std::pair{"check", check}, std::pair{"run", run}}) {
    SCOPED_TRACE(what);
    const Result r = run_valvefsi(args, dir / what);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const std::string line = one_error_line(r, kErr);
    for (const auto& f : fragments) EXPECT_TRUE(contains(line, f)) << "missing '" << f << "' in: " << line;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
  EXPECT_FALSE(fs::exists(out / "summary.json"));
}

}  // namespace

#ifndef VALVEFSI_CLI_RESTART_TESTS

// ------------------------------------------------------------------ broken case files

namespace valvefsi::test {
void PrintTo(const BadCase& bc, std::ostream* os) { *os << bc.file; }
}  // namespace valvefsi::test

class BadCaseFileCli : public testing::TestWithParam<valvefsi::test::BadCase> {};

TEST_P(BadCaseFileCli, CheckAndRunGiveOneErrorLineAndExitCode2) {
  const auto& bc = GetParam();
  const fs::path file = kBad / bc.file;
  ASSERT_TRUE(fs::exists(file)) << file;
  // The message starts with the file name, right after the prefix.
  expect_bad_input(file, {}, {kErr + file.string(), bc.key, bc.reason}, scratch());
}

INSTANTIATE_TEST_SUITE_P(All, BadCaseFileCli, testing::ValuesIn(valvefsi::test::kBadCases),
                         [](const testing::TestParamInfo<valvefsi::test::BadCase>& info) {
                           return fs::path(info.param.file).stem().string();
                         });

TEST(BadCaseFilesCli, EveryFileInTheFolderHasAnExpectation) {
  std::set<std::string> table;
  for (const auto& bc : valvefsi::test::kBadCases) table.insert(bc.file);
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(kBad)) {
    if (e.path().extension() != ".toml") continue;
    ++n;
    EXPECT_TRUE(table.count(e.path().filename().string())) << e.path() << " has no expectation";
  }
  EXPECT_EQ(n, table.size());
  EXPECT_GE(n, 26u);
}

// ------------------------------------------------------------------ other bad input

TEST(BadInputCli, MissingCaseFile) {
  const fs::path f = kCasesDir / "no_such_case.toml";
  expect_bad_input(f, {}, {kErr + f.string() + ": no such case file"}, scratch());
}

TEST(BadInputCli, UnknownCommandIsNamed) {
  // Was "A subcommand is required", which hid the misspelt word.
  const Result r = run_valvefsi({"frobnicate", "cases/tue_validation.toml"}, scratch());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(one_error_line(r, kErr), kErr + "unknown command 'frobnicate' (commands: run, check, study, report; see --help)");
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(Cli, VersionPrintsTheProgramVersion) {
  // Was "A subcommand is required" and exit 2.
  const Result r = run_valvefsi({"--version"}, scratch());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_TRUE(std::regex_match(r.out, std::regex(R"(valvefsi \d+\.\d+ \(([0-9a-f]{7,}|no git)\)\n)"))) << r.out;
}

TEST(BadInputCli, AnUnusableOutFolderIsBadInputNotAFailedRun) {
  // --out under a regular file: exit 2 (bad input), not 3 (a failed run), and no output.
  const fs::path dir = scratch(), file = dir / "a_file";
  std::ofstream(file) << "x\n";
  const fs::path out = file / "out";
  const Result r = run_valvefsi({"run", (kCasesDir / "cylinder_2d1.toml").string(), "--out", out.string(), "-q"}, dir);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(one_error_line(r, kErr), kErr + out.string() + ": cannot use as the output folder (Not a directory)");
}

TEST(BadInputCli, UnknownSetKey) {
  const fs::path f = kCasesDir / "cylinder_2d1.toml";
  expect_bad_input(f, {"time.dtt=0.01"},
                   {kErr + f.string(), "key 'time.dtt': unknown key (did you mean 'dt'?) (from --set)"},
                   scratch());
}

TEST(BadInputCli, MalformedSet) {
  const fs::path f = kCasesDir / "cylinder_2d1.toml";
  int k = 0;
  for (const char* bad : {"xyz", "=1", "time..dt=1"}) {
    SCOPED_TRACE(bad);
    expect_bad_input(f, {bad}, {kErr + f.string(), "--set '" + std::string(bad) + "': expected key=value"},
                     scratch(std::to_string(k++)));
  }
}

TEST(BadInputCli, BadSetValueIsValidated) {
  const fs::path f = kCasesDir / "cylinder_2d1.toml";
  expect_bad_input(f, {"fluid.viscosity=-1"}, {kErr + f.string(), "key 'fluid.viscosity': must be in [1e-07, 10], got -1"},
                   scratch());
}

TEST(BadInputCli, BoundaryTheGeneratedMeshLacks) {
  const fs::path f = kCasesDir / "cylinder_2d1.toml";
  expect_bad_input(f, {"boundary.valve.type=no_slip"},
                   {kErr + f.string(), "key 'boundary.valve'", "unknown boundary", "inlet, outlet, walls, cylinder"},
                   scratch());
}

// Issue 21: a geometry-file case whose files are wrong is refused when its mesh is made, by
// `check` and `run`, in one line naming the case, the key and the file at fault.
TEST(BadInputCli, BadGeometryFilesAreRefusedNamingTheFile) {
  const fs::path f = kCasesDir / "tue_validation_geometry.toml";
  const std::string geometry = (kSourceDir / "tests/geometry").string(), shape = (kCasesDir / "geometry/tue_leaflet.brep").string();
  struct Bad {
    const char* what;
    std::vector<std::string> sets, fragments;
  };
  const Bad bad[] = {
      {"misspelt group", {"mesh.geometry.conduit=\"../tests/geometry/misspelt_outlet.geo\""},
       {"key 'boundary.outlet'", "the mesh has no boundary of that name (it has: inlet, leaflet, outlett, wall)"}},
      {"unreadable file", {"mesh.geometry.conduit=\"../tests/geometry/broken.geo\""},
       {"key 'mesh.geometry'", geometry + "/broken.geo: Gmsh cannot read it", "syntax error"}},
      {"body through a wall", {"body.urdf=\"../tests/geometry/low_hinge.urdf\""},
       {"key 'mesh.geometry'", shape + ": body 'leaflet' crosses the conduit's boundary"}},
      {"gap below min_gap", {"mesh.geometry.min_gap=0.002"},
       {"key 'mesh.geometry'", shape + ": body 'leaflet' at angle 0.384", "below min_gap 2 mm"}},
      {"link without a collision shape", {"body.urdf=\"../tests/urdf/missing_collision.urdf\""},
       {"key 'body.urdf'", "link 'leaflet'", "has no <collision> shape"}},
  };
  for (const auto& b : bad) {
    SCOPED_TRACE(b.what);
    expect_bad_input(f, b.sets, concat({kErr + f.string()}, b.fragments), scratch(b.what));
  }
  const fs::path disc = kCasesDir / "tilting_disc_2d.toml";
  expect_bad_input(disc, {"contact.walls=[\"ring\"]"},
                   {kErr + disc.string(), "key 'contact.walls'", "\"ring\" is not a no_slip [boundary] of the case"},
                   scratch("contact walls"));
}

// Issue 18, items 5 and 6: each of these aborted inside Gmsh, hung, or grew to gigabytes
// within 30 s (a mesh or a run without end); now `check` and `run` refuse them at once, naming
// the key.
TEST(BadInputCli, UnboundedMeshesAndRunsAreRefusedNamingTheKey) {
  const fs::path cyl = kCasesDir / "cylinder_2d1.toml", tue = kCasesDir / "tue_validation.toml";
  const fs::path cyl3 = kCasesDir / "cylinder_2d3.toml";
  const struct {
    fs::path file;
    std::string set, fragment;
  } cases[] = {
      {tue, "mesh.valve_channel.sinus_radius=1e300",
       "key 'mesh.valve_channel.sinus_radius': must be in [1e-06, 100], got 1e+300"},
      {tue, "mesh.valve_channel.transition_radius=1e300",
       "key 'mesh.valve_channel.transition_radius': must be in [1e-06, 100], got 1e+300"},
      {cyl, "mesh.channel_cylinder.h_far=1e-300", "key 'mesh.channel_cylinder.h_far': must be in [1e-06, 100]"},
      {cyl, "mesh.channel_cylinder.h_cylinder=1e-9", "key 'mesh.channel_cylinder.h_cylinder': must be in [1e-06, 100]"},
      {cyl, "mesh.channel_cylinder.refine_distance=1e300",
       "key 'mesh.channel_cylinder.refine_distance': must be in [1e-06, 100]"},
      // Within the ranges, the estimate of the cell count refuses them.
      {cyl, "mesh.channel_cylinder.h_cylinder=1e-6",
       "key 'mesh.channel_cylinder.h_cylinder': asks for about 2.91e+06 cells (estimated from the element sizes; "
       "about 2.9e+06 from mesh.channel_cylinder.h_cylinder with refine_distance), more than mesh.max_cells = 300000"},
      {cyl, "mesh.channel_cylinder.refine_distance=100",
       "key 'mesh.channel_cylinder.refine_distance': asks for about 9.25e+05 cells"},
      {tue, "mesh.size_scale=1e-300", "key 'mesh.size_scale': asks for more than 1e+300 cells"},
      {cyl3, "time.dt=1e-300",
       "key 'time.dt': time.end / time.dt = 8 s / 1e-300 s = 8e+300 steps, more than time.max_steps = 1000000"},
      {cyl3, "time.end=1e300",
       "key 'time.end': time.end / time.dt = 1e+300 s / 0.005 s = 2e+302 steps, more than time.max_steps = 1000000"},
  };
  int k = 0;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.set);
    const auto t0 = std::chrono::steady_clock::now();
    expect_bad_input(c.file, {c.set}, {kErr + c.file.string() + ": " + c.fragment}, scratch(std::to_string(k++)));
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30);
  }
}

// tests/bad_meshes/: a unit-square channel and four broken copies Gmsh reads without
// complaint (make_meshes.py); each broken one "completed" before. Now `check` and `run` refuse
// it, naming the file and the first offending cell or edge with its nodes' coordinates.
TEST(MeshValidationCli, BrokenMeshFilesAreRefusedNamingTheFirstOffendingCell) {
  const fs::path dir = kSourceDir / "tests" / "bad_meshes", square = dir / "square_channel.toml";
  const Result ok = run_valvefsi({"check", square.string()}, scratch("square"));
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_EQ(ok.out, square.string() + ": ok (8 cells, 25 nodes, 59 unknowns)\n");
  const std::pair<const char*, const char*> broken[] = {
      {"tangled.msh", "cell 3 (0.5, 0) (1, 0.5) (5, 5) and cell 6 (5, 5) (1, 1) (1, 0.5) lie on the same side of "
                      "their common edge (1, 0.5)-(5, 5): the mesh is tangled or folded, its cells overlap"},
      {"hole.msh", "boundary edge (0.666667, 0.333333)-(0.333333, 0.333333) of cell 3"},
      {"duplicate_triangle.msh", "cell 8 (0.5, 0) (1, 0) (1, 0.5) duplicates cell 2"},
      {"tetrahedron.msh", "element 17 is a 3D Tetrahedron 4 (nodes (0, 0, 0) (0.5, 0, 0) (0, 0.5, 0) (0.5, 0.5, 1))"},
      // Was "mesh: cell 4 is inverted (det J = nan at xi=0, eta=0)" (scripts/mutation_campaign.py).
      {"nan_node.msh", "a node's coordinates are not finite: (nan, 0.5, 0)"},
      // Was an abort (Gmsh threw a std::string for the nodes it had dropped; fuzz_msh's finding).
      {"undefined_node_tetrahedron.msh", "element 1 is a 3D Tetrahedron 4 (nodes 1 (not in the file)"},
  };
  for (const auto& [name, reason] : broken) {
    SCOPED_TRACE(name);
    expect_bad_input(square, {std::string("mesh.file=") + name},
                     {kErr + square.string() + ": key 'mesh.file': " + (dir / name).string() + ": " + reason},
                     scratch(name));
  }
  // A mesh file with more cells than mesh.max_cells.
  expect_bad_input(square, {"mesh.max_cells=7"},
                   {kErr + square.string() + ": key 'mesh.file': " + (dir / "square.msh").string() +
                    " has 8 cells, more than mesh.max_cells = 7"},
                   scratch("max_cells"));
}

// Found by scripts/mutation_campaign.py: outside the channel_cylinder mesh no probe was
// checked. A pressure probe off the mesh of a valve case passed and its run read nothing there;
// an [indices] orifice point off it passed, and the run crashed (SIGSEGV).
TEST(BadInputCli, ProbesOutsideTheFluidAreRefusedNamingTheKey) {
  const struct {
    const char* file;
    std::string set, fragment;
  } cases[] = {
      {"tue_validation", "forces.pressure_points=[[-1.0,-1.0]]",
       "key 'forces.pressure_points': point 0 (-1, -1) is outside the fluid (not in the mesh)"},
      {"gap_block", "forces.pressure_points=[[0.0,0.005],[1e300,0.0]]",
       "key 'forces.pressure_points': point 1 (1e+300, 0) is outside the fluid (not in the mesh)"},
      {"flexible_leaflet_closure", "indices.orifice_point=[1e300,1e300]",
       "key 'indices.orifice_point': (1e+300, 1e+300) is outside the fluid (not in the mesh)"},
  };
  int k = 0;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.set);
    const fs::path f = kCasesDir / (std::string(c.file) + ".toml");
    expect_bad_input(f, {c.set}, {kErr + f.string() + ": " + c.fragment}, scratch(std::to_string(k++)));
  }
}

// Found by scripts/mutation_campaign.py: a parabolic inflow is clamped to zero beyond
// [profile_from, profile_to], so with profile_to = [1e300, 1e300] the bileaflet run "completed"
// with no inflow and no Newton iteration, and a segment short of the inlet stopped part of it.
TEST(BadInputCli, AParabolaThatMissesTheInletIsRefused) {
  const fs::path bileaflet = kCasesDir / "bileaflet_2d_straight.toml";
  expect_bad_input(bileaflet, {"boundary.inlet.profile_to=[1e300,1e300]"},
                   {kErr + bileaflet.string() + ": key 'boundary.inlet.profile_to': (1e+300, 1e+300) is outside the "
                                                "mesh, which spans (0, -0.01095) to ("},
                   scratch("huge"));
  const fs::path square = kSourceDir / "tests" / "bad_meshes" / "square_channel.toml";
  expect_bad_input(square, {"boundary.inlet.profile_to=[0.0,0.5]"},
                   {kErr + square.string() + ": key 'boundary.inlet.profile_to': node (0, ",
                    ") of boundary 'inlet' lies beyond the segment (0, 0)-(0, 0.5) (the parabola would be clamped to "
                    "zero there)"},
                   scratch("short"));
}

// Found by scripts/mutation_campaign.py: keys whose documented range had no upper bound took
// 1e300. The runs failed on a singular matrix (stiffening, bending_stiffness), froze the
// aortic pulse (start_time + t rounded to start_time), or gave volumes of 1e299 ml (depth).
TEST(BadInputCli, AbsurdValuesOfOpenEndedKeysAreRefusedNamingTheKey) {
  const struct {
    const char* file;
    std::string set, fragment;
  } cases[] = {
      {"bileaflet_2d_straight", "indices.depth=1e300", "key 'indices.depth': must be in (0, 100], got 1e+300"},
      {"flexible_leaflet_closure", "indices.geometric_orifice=1e300",
       "key 'indices.geometric_orifice': must be in (0, 100], got 1e+300"},
      {"cylinder_2d1", "forces.reference_length=1e300", "key 'forces.reference_length': must be in (0, 100], got 1e+300"},
      {"flexible_leaflet_back_pressure", "contact.search_distance=1e300",
       "key 'contact.search_distance': must be in (0, 100], got 1e+300"},
      {"tue_validation", "mesh_motion.stiffening=1e300", "key 'mesh_motion.stiffening': must be in [0, 10], got 1e+300"},
      {"flexible_leaflet_ch11", "beam.bending_stiffness=1e300",
       "key 'beam.bending_stiffness': must be in (0, 1000], got 1e+300"},
      {"tue_validation", "boundary.inlet.start_time=1e300",
       "key 'boundary.inlet.start_time': must be in [0, period) = [0, 2.45) s (a phase), got 1e+300"},
  };
  int k = 0;
  for (const auto& c : cases) {
    SCOPED_TRACE(c.set);
    const fs::path f = kCasesDir / (std::string(c.file) + ".toml");
    expect_bad_input(f, {c.set}, {kErr + f.string() + ": " + c.fragment}, scratch(std::to_string(k++)));
  }
}

TEST(BadInputCli, GarbageMeshFileNamesMeshFile) {
  const fs::path dir = scratch();
  // cylinder_2d1 with [mesh] source = "file" and its [mesh.channel_cylinder] table removed.
  std::string text = read_text(kCasesDir / "cylinder_2d1.toml");
  text = std::regex_replace(text, std::regex("source = \"channel_cylinder\""),
                            "source = \"file\"\nfile = \"garbage.msh\"");
  {  // drop the lines from [mesh.channel_cylinder] to the next table header
    std::stringstream in(text);
    std::string line, kept;
    bool skip = false;
    while (std::getline(in, line)) {
      if (!line.empty() && line[0] == '[') skip = line.rfind("[mesh.channel_cylinder]", 0) == 0;
      if (!skip) kept += line + "\n";
    }
    text = kept;
  }
  ASSERT_TRUE(contains(text, "file = \"garbage.msh\""));
  ASSERT_FALSE(contains(text, "h_cylinder"));
  const fs::path case_file = dir / "garbage_mesh.toml";
  std::ofstream(case_file) << text;
  std::ofstream(dir / "garbage.msh", std::ios::binary) << "this is not a mesh\n\x01\x02\xff\n$Nodes\n";
  expect_bad_input(case_file, {},
                   {kErr + case_file.string() + ": key 'mesh.file': ", (dir / "garbage.msh").string(),
                    "cannot read mesh"},
                   dir);
}

TEST(CheckCli, ShippedCasesAreOkWithTheirUnknownCount) {
  const std::regex ok(R"(^(.*): ok \((\d+) cells, (\d+) nodes, (\d+) unknowns\)\n$)");
  std::vector<long> unknowns;
  for (const char* name : {"cylinder_2d1", "cylinder_2d2", "cylinder_2d3"}) {
    SCOPED_TRACE(name);
    const fs::path f = kCasesDir / (std::string(name) + ".toml");
    const Result r = run_valvefsi({"check", f.string()}, scratch(name));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    std::smatch m;
    ASSERT_TRUE(std::regex_match(r.out, m, ok)) << r.out;
    EXPECT_EQ(m[1].str(), f.string());
    const long cells = std::stol(m[2]), nodes = std::stol(m[3]), n = std::stol(m[4]);
    std::printf("[ measured ] check %s: %ld cells, %ld nodes, %ld unknowns\n", name, cells, nodes, n);
    // P2-P1 Taylor-Hood: 2 velocity unknowns per node plus one pressure per vertex (< nodes/2).
    EXPECT_GT(n, 2 * nodes);
    EXPECT_LT(n, 3 * nodes);
    EXPECT_GT(cells, 1000);
    unknowns.push_back(n);
  }
  // The three cases share the benchmark mesh.
  EXPECT_EQ(unknowns.at(0), unknowns.at(1));
  EXPECT_EQ(unknowns.at(0), unknowns.at(2));
}

TEST(ValveRunCli, AShortRunSaysWhyItHasNoCycleDifference) {
  // Ten steps of one 0.86 s period: the console said "cycle difference nan deg".
  const fs::path dir = scratch(), out = dir / "out";
  const Result r = run_valvefsi({"run", (kCasesDir / "tue_validation.toml").string(), "--out", out.string(), "--set",
                                 "mesh.size_scale=3", "--set", "time.end=0.0245", "--set", "output.progress_every=100"},
                                dir / "log");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(contains(r.out, ", cycle difference: needs two complete cycles, ")) << r.out;
  EXPECT_FALSE(contains(r.out, "nan")) << r.out;
}

TEST(CheckCli, EveryShippedCasePasses) {
  // The ranges and limits of the declarations (physical ranges, geometry, mesh.max_cells,
  // time.max_steps) must not refuse a case the project ships.
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(kCasesDir)) {
    if (e.path().extension() != ".toml") continue;
    SCOPED_TRACE(e.path().filename().string());
    const Result r = run_valvefsi({"check", e.path().string()}, scratch(e.path().stem().string()));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(starts_with(r.out, e.path().string() + ": ok (")) << r.out;
    ++n;
  }
  EXPECT_GE(n, 13u);
}

// ------------------------------------------------------------------ failing Newton solve

namespace {
// One Newton iteration to a tolerance no step can meet: every try of a step fails.
const std::vector<std::string> kFailingNewton = {"newton.max_iterations=1", "time.max_step_cuts=2",
                                                 "newton.rtol=1e-14", "newton.atol=1e-16"};
const fs::path kCase3 = kCasesDir / "cylinder_2d3.toml";
std::vector<std::string> coarse_2d3(double end) {
  return concat(coarse_mesh(), {"time.dt=0.02", "time.end=" + std::to_string(end)});
}
}  // namespace

TEST(NewtonFailureCli, FirstStepFailsAfterTheStepCuts) {
  const fs::path dir = scratch(), out = dir / "out";
  const Result r = run_case(kCase3, out, concat(coarse_2d3(0.4), kFailingNewton));
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const std::string line = one_error_line(r, kFailed);
  // dt 0.02 halved twice.
  EXPECT_TRUE(contains(line, "step 1 at t = 0.000000 s: Newton failed after 2 step cuts (dt = 0.005000 s)")) << line;
  EXPECT_TRUE(contains(line, "no convergence in 1 iterations")) << line;
  ASSERT_TRUE(fs::exists(out / "summary.json"));
  const Summary s(out);
  EXPECT_EQ(s.string("status"), "failed");
  const std::string error = s.string("error");
  EXPECT_TRUE(contains(line, error)) << "summary error '" << error << "' vs stderr " << line;
  EXPECT_TRUE(contains(error, "2 step cuts")) << error;
  EXPECT_EQ(s.string("case"), "cylinder_2d3");
  // The summary counts the unknowns `check` reports, and the three failed tries.
  const Result c = run_valvefsi(concat({"check", kCase3.string()}, [] {
                                  std::vector<std::string> a;
                                  for (const auto& x : coarse_mesh()) a.push_back("--set"), a.push_back(x);
                                  return a;
                                }()),
                                dir / "check");
  std::smatch m;
  ASSERT_TRUE(std::regex_search(c.out, m, std::regex(R"((\d+) unknowns)"))) << c.out;
  EXPECT_EQ(s.number("dofs"), std::stod(m[1]));
  EXPECT_EQ(s.number("newton_iterations"), 3);
  const History h = read_history(out);
  EXPECT_EQ(h.columns.size(), 12u);
  EXPECT_TRUE(h.rows.empty()) << h.rows.size() << " rows";
}

TEST(NewtonFailureCli, LaterStepFailsAndHistoryKeepsTheStepsBefore) {
  // Five good steps, then a restart whose Newton settings cannot converge: step 6 fails.
  // Without --force the restart is refused (other Newton settings than the checkpoint's).
  const fs::path dir = scratch(), out = dir / "out";
  const Result a = run_case(kCase3, out, concat(coarse_2d3(0.1), {"output.checkpoint_every=5"}));
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(Summary(out).string("status"), "completed");
  const History before = read_history(out);
  ASSERT_EQ(before.rows.size(), 5u);
  const Result refused = run_case(kCase3, out, concat(coarse_2d3(0.4), kFailingNewton), /*restart=*/true);
  EXPECT_EQ(refused.exit_code, 3);
  EXPECT_TRUE(contains(one_error_line(refused, kFailed), "add --force to continue it so")) << refused.err;
  EXPECT_EQ(Summary(out).string("status"), "completed");  // the folder untouched
  const Result r = run_case(kCase3, out, concat(coarse_2d3(0.4), kFailingNewton), /*restart=*/true, /*force=*/true);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  const std::string line = one_error_line(r, kFailed);
  EXPECT_TRUE(contains(line, "step 6 at t = 0.100000 s: Newton failed after 2 step cuts")) << line;
  const Summary s(out);  // the completed summary of the first run is gone
  EXPECT_EQ(s.string("status"), "failed");
  EXPECT_TRUE(contains(s.string("error"), "step 6")) << s.text;
  const History h = read_history(out);
  ASSERT_EQ(h.rows.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_EQ(h.rows[k][0], double(k + 1));
    EXPECT_EQ(h.raw_rows[k], before.raw_rows[k]);
  }
}

// ------------------------------------------------------------------ threads

TEST(Threads, AValveRunOnTwoThreadsWritesTheSameHistoryToTheLastBit) {
  const fs::path valve = kCasesDir / "tue_validation.toml";
  // The shipped mesh (2 726 cells: two threads' worth), through its first remeshes, with the
  // case's modified Newton: every column of history.csv and remeshes.csv byte for byte.
  const fs::path dir = scratch(), one = dir / "one", two = dir / "two";
  const std::vector<std::string> sets = {"time.end=0.2", "output.fields_every=0"};
  std::vector<std::string> args1 = {"run", valve.string(), "--out", one.string(), "-q", "--threads", "1"};
  std::vector<std::string> args2 = {"run", valve.string(), "--out", two.string(), "-q", "--threads", "2"};
  for (const auto& s : sets) args1.insert(args1.end(), {"--set", s}), args2.insert(args2.end(), {"--set", s});
  const Result r1 = run_valvefsi(args1, dir / "one_log");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const Result r2 = run_valvefsi(args2, dir / "two_log");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  ASSERT_GE(Summary(one).number("remeshes"), 1);
  EXPECT_EQ(read_text(one / "history.csv"), read_text(two / "history.csv"));
  EXPECT_EQ(read_text(one / "remeshes.csv"), read_text(two / "remeshes.csv"));
}

namespace {
// One column of a history.csv, by its header name.
std::vector<double> history_column(const fs::path& file, const std::string& name) {
  std::istringstream in(read_text(file));
  std::string line, cell;
  std::getline(in, line);
  std::istringstream head(line);
  int index = -1;
  for (int k = 0; std::getline(head, cell, ','); ++k)
    if (cell == name) index = k;
  std::vector<double> out;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    for (int k = 0; std::getline(row, cell, ','); ++k)
      if (k == index) out.push_back(std::stod(cell));
  }
  return out;
}
}  // namespace

// [linear_solver] type = "petsc" (MUMPS by default) on the TU/e case through its first remeshes:
// the same steps, remeshes and angles as UMFPACK's, to the Newton tolerance.
TEST(LinearSolverCli, PetscMumpsGivesUmfpacksValveRun) {
  const fs::path valve = kCasesDir / "tue_validation.toml";
  const fs::path dir = scratch(), umf = dir / "umfpack", pet = dir / "petsc";
  const Result has = run_valvefsi({"check", valve.string(), "--set", "linear_solver.type=petsc"}, dir / "check");
  if (has.err.find("this build has no PETSc") != std::string::npos) GTEST_SKIP() << "a build without PETSc";
  ASSERT_EQ(has.exit_code, 0) << has.err;
  const Result a = run_valvefsi({"run", valve.string(), "--out", umf.string(), "-q", "--set", "time.end=0.2",
                                 "--set", "output.fields_every=0"}, dir / "a");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const Result b = run_valvefsi({"run", valve.string(), "--out", pet.string(), "-q", "--set", "time.end=0.2",
                                 "--set", "output.fields_every=0", "--set", "linear_solver.type=petsc"}, dir / "b");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const auto ta = history_column(umf / "history.csv", "theta [deg]"), tb = history_column(pet / "history.csv", "theta [deg]");
  ASSERT_EQ(ta.size(), tb.size());
  double worst = 0;
  for (std::size_t k = 0; k < ta.size(); ++k) worst = std::max(worst, std::abs(ta[k] - tb[k]));
  std::printf("[ measured ] %zu steps, %g remeshes: max |theta_petsc - theta_umfpack| = %.2e deg\n", ta.size(),
              Summary(umf).number("remeshes"), worst);
  EXPECT_LT(worst, 1e-8);
  EXPECT_EQ(Summary(umf).number("remeshes"), Summary(pet).number("remeshes"));
  EXPECT_GE(Summary(umf).number("remeshes"), 1);
  EXPECT_NE(read_text(pet / "case.toml").find("[linear_solver]"), std::string::npos);
  EXPECT_EQ(read_text(umf / "case.toml").find("[linear_solver]"), std::string::npos);
}

TEST(Threads, ABadThreadCountIsBadInput) {
  const fs::path dir = scratch();
  const Result r = run_valvefsi({"run", (kCasesDir / "tue_validation.toml").string(), "--out", (dir / "out").string(), "--threads", "0"}, dir / "log");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(contains(r.err, "--threads")) << r.err;
}

#else  // VALVEFSI_CLI_RESTART_TESTS

// ------------------------------------------------------------------ restart

namespace {

const fs::path kCase3 = kCasesDir / "cylinder_2d3.toml";
// Exact Newton (a fresh Jacobian every iteration): the iterates depend only on the state a
// checkpoint holds, so a restarted run repeats the straight one to round-off. With the case's
// reuse_factorization = true the checkpoint holds the factorized matrix too, and the restart
// factorizes it again: the same (test below).
std::vector<std::string> coarse_2d3(double end, int checkpoint_every = 50, bool reuse = false) {
  return concat(coarse_mesh(), {"time.dt=0.02", "time.end=" + std::to_string(end),
                                "output.checkpoint_every=" + std::to_string(checkpoint_every),
                                std::string("newton.reuse_factorization=") + (reuse ? "true" : "false"),
                                // inflow sin(pi t / 0.4): the drag peaks before t = 0.2, so the
                                // restarted summary needs the series reloaded from history.csv
                                "boundary.inlet.time_scale=0.4"});
}

const char* const kSummaryKeys[] = {"drag_coefficient_max", "t_drag_coefficient_max", "lift_coefficient_max",
                                    "t_lift_coefficient_max", "pressure_difference_final", "steps", "end_time", "newton_iterations"};

// Steps 1..n, each exactly once, in order.
void expect_steps_once(const History& h, int n) {
  ASSERT_EQ(h.rows.size(), std::size_t(n));
  for (int k = 0; k < n; ++k) EXPECT_EQ(h.rows[k][0], double(k + 1)) << "row " << k;
}

// Every column but the Newton statistics (iterations, residual norm) agree to `tol`.
void expect_rows_equal(const std::vector<double>& a, const std::vector<double>& b, const History& h, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t c = 0; c < a.size(); ++c) {
    if (h.columns[c] == "newton_iterations" || h.columns[c] == "residual_norm") continue;
    EXPECT_LE(rel_diff(a[c], b[c]), tol) << h.columns[c] << ": " << a[c] << " vs " << b[c];
  }
}

struct Straight {
  fs::path out;
  History history;
  std::string summary;
};

// Run A: straight to t = 0.4 (20 steps), in the running test's own folder: ctest runs
// each test in its own process, in parallel, so a shared folder would be raced.
const Straight& straight_run() {
  static const Straight s = [] {
    Straight r;
    r.out = scratch("straight");
    const Result a = run_case(kCase3, r.out, coarse_2d3(0.4));
    EXPECT_EQ(a.exit_code, 0) << a.err;
    r.history = read_history(r.out);
    r.summary = read_text(r.out / "summary.json");
    return r;
  }();
  return s;
}

void expect_same_as_straight(const fs::path& out) {
  const Straight& a = straight_run();
  const Summary b(out);
  EXPECT_EQ(b.string("status"), "completed");
  for (const char* key : kSummaryKeys) {
    const double va = json_number(a.summary, key).value_or(NAN), vb = b.number(key);
    std::printf("[ measured ] %s: straight %.12g, restarted %.12g\n", key, va, vb);
    EXPECT_LE(rel_diff(va, vb), 1e-10) << key << ": " << va << " vs " << vb;
  }
  EXPECT_EQ(b.number("steps"), 20);
  const History h = read_history(out);
  expect_steps_once(h, 20);
  ASSERT_EQ(a.history.rows.size(), 20u);
  for (std::size_t k = 0; k < 20; ++k) {
    SCOPED_TRACE("step " + std::to_string(k + 1));
    expect_rows_equal(h.rows[k], a.history.rows[k], h, 1e-10);
  }
}

}  // namespace

TEST(Restart, ContinuesToTheSameResultAsAStraightRun) {
  const Straight& a = straight_run();
  expect_steps_once(a.history, 20);
  const fs::path dir = scratch(), out = dir / "out";
  const Result b1 = run_case(kCase3, out, coarse_2d3(0.2, 5));
  ASSERT_EQ(b1.exit_code, 0) << b1.err;
  EXPECT_EQ(Summary(out).number("steps"), 10);
  expect_steps_once(read_history(out), 10);
  const Result b2 = run_case(kCase3, out, coarse_2d3(0.4, 5), /*restart=*/true);
  ASSERT_EQ(b2.exit_code, 0) << b2.err;
  EXPECT_TRUE(b2.err.empty()) << b2.err;
  expect_same_as_straight(out);
}

TEST(Restart, RowsWrittenAfterTheCheckpointAreReplacedNotDuplicated) {
  // A crash after step 14 whose last checkpoint is step 12: history.csv holds steps 1..14,
  // checkpoint.bin is the step-12 state. Built from two runs: one to t = 0.24 (its final
  // checkpoint is step 12), one to t = 0.28 (history to step 14, checkpoints at 4, 8, 12, 14);
  // the step-12 checkpoint then replaces the step-14 one.
  const fs::path dir = scratch(), at12 = dir / "to_step_12", out = dir / "out";
  ASSERT_EQ(run_case(kCase3, at12, coarse_2d3(0.24, 4)).exit_code, 0);
  EXPECT_EQ(Summary(at12).number("steps"), 12);
  const Result c = run_case(kCase3, out, coarse_2d3(0.28, 4));
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const History crashed = read_history(out);
  expect_steps_once(crashed, 14);
  fs::copy_file(at12 / "checkpoint.bin", out / "checkpoint.bin", fs::copy_options::overwrite_existing);
  fs::remove(out / "summary.json");  // a crashed run writes none

  const Result r = run_case(kCase3, out, coarse_2d3(0.4, 4), /*restart=*/true);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const History h = read_history(out);
  expect_steps_once(h, 20);  // 13 and 14 once each: truncated, then replayed
  for (std::size_t k = 0; k < 14; ++k) {
    SCOPED_TRACE("step " + std::to_string(k + 1));
    expect_rows_equal(h.rows[k], crashed.rows[k], h, 1e-10);  // the replay recomputes the same
  }
  expect_same_as_straight(out);
}

TEST(Restart, WithTheHeldFactorizationTooARestartRepeatsTheStraightRun) {
  // The case's own setting (reuse_factorization = true): the checkpoint carries the held
  // factorization's matrix, so the restarted Newton takes the straight run's iterates.
  const fs::path dir = scratch(), a = dir / "straight", b = dir / "restarted";
  ASSERT_EQ(run_case(kCase3, a, coarse_2d3(0.4, 50, true)).exit_code, 0);
  ASSERT_EQ(run_case(kCase3, b, coarse_2d3(0.2, 5, true)).exit_code, 0);
  ASSERT_EQ(run_case(kCase3, b, coarse_2d3(0.4, 5, true), /*restart=*/true).exit_code, 0);
  const Summary sa(a), sb(b);
  for (const char* key : kSummaryKeys) {
    const double va = sa.number(key), vb = sb.number(key);
    std::printf("[ measured ] reuse: %s: straight %.12g, restarted %.12g, rel diff %.2e\n", key, va, vb,
                rel_diff(va, vb));
    EXPECT_LE(rel_diff(va, vb), 1e-10) << key;
  }
  const History ha = read_history(a), hb = read_history(b);
  expect_steps_once(hb, 20);
  ASSERT_EQ(ha.rows.size(), 20u);
  for (std::size_t k = 0; k < 20; ++k)
    for (std::size_t c = 0; c < ha.columns.size(); ++c)
      EXPECT_LE(rel_diff(ha.rows[k][c], hb.rows[k][c]), 1e-10) << "step " << k + 1 << ", " << ha.columns[c];
}

// SIGTERM stops a run after the step it is taking, with a checkpoint and an "interrupted"
// summary (exit 143), and a restart finishes it as the uninterrupted run would have. While
// it runs, a second run into the same folder is refused (exit 2), naming the first.
namespace {
// The coarse 2D-3 run into `out`, its command line.
std::vector<std::string> coarse_2d3_run(const fs::path& out) {
  std::vector<std::string> args = {"run", kCase3.string(), "--out", out.string(), "-q"};
  for (const auto& x : coarse_2d3(0.4)) args.push_back("--set"), args.push_back(x);
  return args;
}
// Waits for three steps in history.csv (the run is then well inside its time loop).
void wait_for_three_steps(const fs::path& out) {
  for (int k = 0; k < 1200 && read_history(out).rows.size() < 3; ++k) usleep(25000);
}
}  // namespace

TEST(Restart, SigtermStopsCleanlyAndASecondRunIntoTheFolderIsRefused) {
  const fs::path dir = scratch(), out = dir / "out";
  const std::vector<std::string> args = coarse_2d3_run(out);
  const auto first = start_valvefsi(args, dir / "first");
  ASSERT_GT(first.pid, 0);
  wait_for_three_steps(out);
  ASSERT_GE(read_history(out).rows.size(), 3u);
  const Result second = run_valvefsi(args, dir / "second");
  EXPECT_EQ(second.exit_code, 2) << second.err;
  const std::string refused = one_error_line(second, "valvefsi: error: ");
  EXPECT_TRUE(contains(refused, "another valvefsi run (process " + std::to_string(first.pid) + ")")) << refused;
  kill(first.pid, SIGTERM);
  const Result stopped = wait_valvefsi(first);
  EXPECT_EQ(stopped.exit_code, 128 + SIGTERM) << stopped.err;
  EXPECT_TRUE(contains(stopped.err, "interrupted by signal 15 after step")) << stopped.err;
  const Summary s(out);
  EXPECT_EQ(s.string("status"), "interrupted");
  const int steps = int(s.number("steps"));
  std::printf("[ measured ] SIGTERM: stopped after step %d of 20, exit %d\n", steps, stopped.exit_code);
  EXPECT_GE(steps, 3);
  EXPECT_LT(steps, 20);
  expect_steps_once(read_history(out), steps);
  const Result restarted = run_case(kCase3, out, coarse_2d3(0.4), /*restart=*/true);
  ASSERT_EQ(restarted.exit_code, 0) << restarted.err;
  expect_same_as_straight(out);
}

TEST(Restart, SigintStopsCleanlyWithExit130AndTheRunRestarts) {
  // Ctrl-C at a terminal: as SIGTERM, with the shell's code for SIGINT.
  const fs::path dir = scratch(), out = dir / "out";
  const auto run = start_valvefsi(coarse_2d3_run(out), dir / "run");
  ASSERT_GT(run.pid, 0);
  wait_for_three_steps(out);
  ASSERT_GE(read_history(out).rows.size(), 3u);
  kill(run.pid, SIGINT);
  const Result stopped = wait_valvefsi(run);
  EXPECT_EQ(stopped.exit_code, 130) << stopped.err;
  EXPECT_TRUE(contains(stopped.err, "interrupted by signal 2 after step")) << stopped.err;
  const Summary s(out);
  EXPECT_EQ(s.string("status"), "interrupted");
  const int steps = int(s.number("steps"));
  std::printf("[ measured ] SIGINT: stopped after step %d of 20, exit %d\n", steps, stopped.exit_code);
  EXPECT_LT(steps, 20);
  expect_steps_once(read_history(out), steps);
  const Result restarted = run_case(kCase3, out, coarse_2d3(0.4), /*restart=*/true);
  ASSERT_EQ(restarted.exit_code, 0) << restarted.err;
  expect_same_as_straight(out);
}

TEST(Restart, WithoutCheckpointIsARunFailure) {
  const fs::path dir = scratch(), out = dir / "out";
  const Result r = run_case(kCase3, out, coarse_2d3(0.4), /*restart=*/true);
  EXPECT_EQ(r.exit_code, 3);
  const std::string line = one_error_line(r, kFailed);
  EXPECT_TRUE(contains(line, "checkpoint.bin")) << line;
  EXPECT_EQ(Summary(out).string("status"), "failed");
}

TEST(Restart, CheckpointOfAnotherMeshIsRejected) {
  const fs::path dir = scratch(), out = dir / "out";
  ASSERT_EQ(run_case(kCase3, out, coarse_2d3(0.1, 5)).exit_code, 0);
  const Result r =
      run_case(kCase3, out, concat(coarse_2d3(0.4, 5), {"mesh.channel_cylinder.h_far=0.07"}), /*restart=*/true);
  EXPECT_EQ(r.exit_code, 3);
  const std::string line = one_error_line(r, kFailed);
  EXPECT_TRUE(contains(line, "checkpoint was written for another mesh or case")) << line;
  expect_steps_once(read_history(out), 5);
}


// ------------------------------------------------------------------ restart of a valve case

namespace {
const fs::path kValve = kCasesDir / "tue_validation.toml";
// Coarse mesh, full Newton: the restarted run must repeat the straight one to round-off,
// across a remesh (step 29) that happens before the checkpoint (step 30) it restarts from.
std::vector<std::string> coarse_valve(double end) {
  return {"mesh.size_scale=3", "time.dt=0.005", "time.end=" + std::to_string(end), "output.checkpoint_every=5",
          "output.fields_every=10", "newton.reuse_factorization=false"};
}
}  // namespace

TEST(Restart, ValveCaseContinuesAcrossARemeshToTheSameResult) {
  const fs::path dir = scratch(), a = dir / "straight", b = dir / "restarted";
  ASSERT_EQ(run_case(kValve, a, coarse_valve(0.2)).exit_code, 0);
  const Result b1 = run_case(kValve, b, coarse_valve(0.15));
  ASSERT_EQ(b1.exit_code, 0) << b1.err;
  const History hb1 = read_history(b);
  ASSERT_EQ(hb1.rows.size(), 30u);
  ASSERT_GE(Summary(b).number("remeshes"), 1);  // the checkpoint is on a remeshed mesh
  const Result b2 = run_case(kValve, b, coarse_valve(0.2), /*restart=*/true);
  ASSERT_EQ(b2.exit_code, 0) << b2.err;
  const History ha = read_history(a), hb = read_history(b);
  expect_steps_once(hb, 40);
  ASSERT_EQ(ha.rows.size(), 40u);
  for (std::size_t k = 0; k < 40; ++k) {
    SCOPED_TRACE("step " + std::to_string(k + 1));
    expect_rows_equal(hb.rows[k], ha.rows[k], hb, 1e-10);
  }
  const Summary sa(a), sb(b);
  for (const char* key : {"theta_max_deg", "t_theta_max", "theta_min_deg", "remeshes", "steps", "dofs",
                          "newton_iterations", "pressure_difference_max"}) {
    std::printf("[ measured ] valve restart: %s: straight %.12g, restarted %.12g\n", key, sa.number(key), sb.number(key));
    EXPECT_LE(rel_diff(sa.number(key), sb.number(key)), 1e-10) << key;
  }
  // Output of the whole run: the VTU series (0, 10, 20, 30, 40) and one remesh logged once.
  EXPECT_EQ(read_text(b / "fields.pvd"), read_text(a / "fields.pvd"));
  EXPECT_EQ(read_text(b / "remeshes.csv"), read_text(a / "remeshes.csv"));
}


// ------------------------------------------------------------------ a killed run, exactly

namespace {
// A run killed (SIGKILL) after its second remesh and restarted from its last checkpoint, with
// the case's own modified Newton (the held factorization is in the checkpoint): history.csv
// is the uninterrupted run's to 1e-10 relative in every column, Newton's too, with the same
// remeshes.
void expect_killed_run_restarts_exactly(const fs::path& case_file, const std::vector<std::string>& sets) {
  const fs::path dir = scratch(), straight = dir / "straight", out = dir / "killed";
  ASSERT_EQ(run_case(case_file, straight, sets).exit_code, 0);
  std::vector<std::string> args = {"run", case_file.string(), "--out", out.string(), "-q"};
  for (const auto& x : sets) args.push_back("--set"), args.push_back(x);
  const auto run = start_valvefsi(args, dir / "killed_log");
  ASSERT_GT(run.pid, 0);
  std::size_t rows_then = 0;
  for (int k = 0; k < 24000; ++k) {  // at most 10 minutes
    const History r = read_history(out, "remeshes.csv");
    const std::size_t rows = read_history(out).rows.size();
    if (rows_then == 0 && r.rows.size() >= 2) rows_then = rows;
    if (rows_then > 0 && rows >= rows_then + 6) break;  // a checkpoint after the second remesh
    usleep(25000);
  }
  kill(run.pid, SIGKILL);
  EXPECT_EQ(wait_valvefsi(run).exit_code, 128 + SIGKILL) << "the run ended before it was killed";
  const std::size_t killed_at = read_history(out).rows.size();
  const Result restarted = run_case(case_file, out, sets, /*restart=*/true);
  ASSERT_EQ(restarted.exit_code, 0) << restarted.err;
  const History a = read_history(straight), b = read_history(out);
  ASSERT_EQ(b.rows.size(), a.rows.size());
  ASSERT_EQ(b.columns, a.columns);
  double worst = 0;
  for (std::size_t k = 0; k < a.rows.size(); ++k)
    for (std::size_t c = 0; c < a.columns.size(); ++c) {
      if (std::isnan(a.rows[k][c]) && std::isnan(b.rows[k][c])) continue;  // no value in both (no error estimate)
      const double d = rel_diff(a.rows[k][c], b.rows[k][c]);
      worst = std::max(worst, std::isnan(d) ? 0.0 : d);
      EXPECT_LE(d, 1e-10) << "step " << k + 1 << ", " << a.columns[c];
    }
  const std::size_t remeshes = read_history(straight, "remeshes.csv").rows.size();
  EXPECT_EQ(read_history(out, "remeshes.csv").rows.size(), remeshes);
  EXPECT_EQ(read_text(out / "newton.csv"), read_text(straight / "newton.csv"));
  std::printf("[ measured ] %s: killed at step %zu of %zu (%zu remeshes in all), largest relative difference from "
              "the uninterrupted run %.2e\n",
              case_file.filename().c_str(), killed_at, a.rows.size(), remeshes, worst);
}
}  // namespace

TEST(Restart, AKilledValveRunRestartsExactlyThroughRemeshes) {
  expect_killed_run_restarts_exactly(kValve, {"mesh.size_scale=2", "time.end=0.3", "output.checkpoint_every=5"});
}

// With adaptive steps, whose sizes follow the error estimate from three levels carried
// through the remeshes (and the estimate's state is in the checkpoint).
TEST(Restart, AKilledAdaptiveValveRunRestartsExactlyThroughRemeshes) {
  expect_killed_run_restarts_exactly(kValve, {"mesh.size_scale=2", "time.end=0.3", "output.checkpoint_every=5",
                                              "time.adaptive=true", "time.tolerance=1e-4"});
}

// Closing, the leaflet passes the lattice points it passed opening, and the run takes up the
// discretisations it made there (solver/lattice_discretisations). A restart in the closing
// phase makes them anew: it must repeat the straight run to round-off all the same.
TEST(Restart, AValveRunBackOnItsLatticeReusesItsDiscretisationsAndARestartRepeatsIt) {
  const fs::path dir = scratch(), a = dir / "straight", b = dir / "restarted";
  // Fixed steps: a run to 1.12 s then ends on a step of the longer one.
  const std::vector<std::string> common = {"mesh.size_scale=3", "time.dt=0.005", "output.checkpoint_every=5",
                                           "output.fields_every=0"};
  const auto until = [&](const char* end) {
    auto sets = common;
    sets.push_back(std::string("time.end=") + end);
    return sets;
  };
  ASSERT_EQ(run_case(kValve, a, until("1.3")).exit_code, 0);
  // The straight run comes back to a lattice angle it was remeshed at before.
  const History remeshes = read_history(a, "remeshes.csv");
  std::map<double, int> visits;
  int revisits_after = 0;
  for (const auto& row : remeshes.rows)
    if (visits[row.at(remeshes.column("theta [rad]"))]++ > 0 && row.at(remeshes.column("time [s]")) > 1.12)
      ++revisits_after;
  ASSERT_GE(revisits_after, 1) << "no lattice point revisited after the restart";
  const Result b1 = run_case(kValve, b, until("1.12"));
  ASSERT_EQ(b1.exit_code, 0) << b1.err;
  const Result b2 = run_case(kValve, b, until("1.3"), /*restart=*/true);
  ASSERT_EQ(b2.exit_code, 0) << b2.err;
  const History ha = read_history(a), hb = read_history(b);
  ASSERT_EQ(ha.rows.size(), hb.rows.size());
  for (std::size_t k = 0; k < ha.rows.size(); ++k) {
    SCOPED_TRACE("step " + std::to_string(k + 1));
    expect_rows_equal(hb.rows[k], ha.rows[k], hb, 1e-10);
  }
  EXPECT_EQ(read_text(b / "remeshes.csv"), read_text(a / "remeshes.csv"));
}

TEST(Restart, AKilledBileafletRunRestartsExactlyThroughRemeshes) {
  expect_killed_run_restarts_exactly(kCasesDir / "bileaflet_2d_straight.toml",
                                     {"mesh.size_scale=2", "time.end=0.08", "output.checkpoint_every=5"});
}

TEST(Restart, AKilledFlexibleRunRestartsExactlyThroughRemeshes) {
  expect_killed_run_restarts_exactly(kCasesDir / "flexible_leaflet_ch11.toml",
                                     {"mesh.size_scale=2", "time.end=0.06", "output.checkpoint_every=5"});
}

// A damaged count of beam points in the flexible leaflet's section (-1 here, with its checksum
// made right) is refused as corrupt before the loader resizes anything: it was resized first
// and checked after, so the restart ended as an internal error (vector::_M_default_append) or
// allocated what the count said. Found by reviewing the fuzz harness's copy of that loader.
TEST(Restart, ADamagedBeamCountIsACorruptCheckpoint) {
  const fs::path dir = scratch(), out = dir / "out";
  const fs::path ch11 = kCasesDir / "flexible_leaflet_ch11.toml";
  const std::vector<std::string> sets = {"mesh.size_scale=8", "time.end=0.01", "output.checkpoint_every=1"};
  ASSERT_EQ(run_case(ch11, out, sets).exit_code, 0);
  const fs::path file = out / "checkpoint.bin";
  std::string b;
  {
    std::ifstream i(file, std::ios::binary);
    b.assign(std::istreambuf_iterator<char>(i), std::istreambuf_iterator<char>());
  }
  auto int64_at = [&](std::size_t p) {
    std::int64_t v = 0;
    std::memcpy(&v, b.data() + p, 8);
    return v;
  };
  // Sections: name length, name, version, payload length, payload, FNV-1a checksum.
  std::size_t p = 16;
  while (true) {
    ASSERT_LT(p + 8, b.size()) << "no section flexible_leaflet";
    const auto name_length = std::size_t(int64_at(p));
    const std::string name = b.substr(p + 8, name_length);
    const std::size_t payload = p + 8 + name_length + 16, size = std::size_t(int64_at(payload - 8));
    if (name == "flexible_leaflet") {
      const auto segments = std::size_t(int64_at(payload));
      const std::size_t count = payload + 5 * (8 + 8 * segments);  // after five vectors of the segments
      ASSERT_EQ(int64_at(count), std::int64_t(segments));
      const std::int64_t minus_one = -1;
      std::memcpy(b.data() + count, &minus_one, 8);
      std::uint64_t h = 1469598103934665603ull;
      for (std::size_t k = payload; k < payload + size; ++k) h = (h ^ static_cast<unsigned char>(b[k])) * 1099511628211ull;
      std::memcpy(b.data() + payload + size, &h, 8);
      break;
    }
    p = payload + size + 8;
  }
  std::ofstream(file, std::ios::binary | std::ios::trunc) << b;
  const Result r = run_case(ch11, out, {"mesh.size_scale=8", "time.end=0.02", "output.checkpoint_every=1"},
                            /*restart=*/true);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_EQ(one_error_line(r, kFailed), kFailed + file.string() +
                                            ": checkpoint section 'flexible_leaflet' is corrupt (a beam of another "
                                            "number of segments)");
}

#endif  // VALVEFSI_CLI_RESTART_TESTS
