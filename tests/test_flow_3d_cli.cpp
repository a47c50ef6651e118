// 3D cases through the valvefsi program: the Schäfer–Turek 3D-1Z case on a coarse mesh against
// the benchmark's drag, a restart of a BDF2 run on tetrahedra against the uninterrupted run,
// and bad 3D input refused with one line naming the file or the key.
#include "tests/support/run_valvefsi.hpp"

#include <gtest/gtest.h>

namespace fs = std::filesystem;
using namespace valvefsi::testsupport;

namespace {

const fs::path kBoxDir = kSourceDir / "tests" / "bad_meshes";
const fs::path kBox = kBoxDir / "box_channel_3d.toml";
const std::string kErr = "valvefsi: error: ";

// A BDF2 run of the box channel: the inflow sin(pi t / 0.4), up and down again over 8 steps.
std::vector<std::string> box_bdf2(double end) {
  return {"time.scheme=bdf2", "time.dt=0.05", "time.end=" + std::to_string(end), "output.checkpoint_every=2",
          "boundary.inlet.time_function=sine", "boundary.inlet.time_scale=0.4", "output.fields_every=2"};
}

}  // namespace

// 3D-1Z at h_far 0.08, h_cylinder 0.02 (46 262 unknowns), UMFPACK: the drag within 0.5 % of
// FeatFlow's 6.18533 (the bound, met here at a third of the shipped case's unknowns);
// c_L and Δp need the shipped mesh (validation/README.md) and are checked against the 1996
// intervals' neighbourhood only.
TEST(Flow3dCli, SchaeferTurek3d1zMeetsTheDragOnACoarseMesh) {
  const fs::path out = scratch() / "out";
  const Result r = run_case(kCasesDir / "cylinder_3d1z.toml", out,
                            {"mesh.channel_cylinder_3d.h_far=0.08", "mesh.channel_cylinder_3d.h_cylinder=0.02",
                             "linear_solver.type=umfpack"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Summary s(out);
  const double cd = s.number("drag_coefficient"), cl = s.number("lift_coefficient"), dp = s.number("pressure_difference");
  std::printf("[ measured ] 3D-1Z, %g unknowns: c_D %.5f (%+.3f %%), c_L %.5f, dp %.5f\n", s.number("dofs"), cd,
              100 * (cd / 6.18533 - 1), cl, dp);
  EXPECT_EQ(s.number("dofs"), 46262);
  EXPECT_LT(std::abs(cd / 6.18533 - 1), 0.005);
  EXPECT_GT(cl, 0.0);
  EXPECT_LT(cl, 0.025);
  EXPECT_LT(std::abs(dp / 0.17 - 1), 0.1);
  // The fields for ParaView: quadratic tetrahedra (VTK type 24) listed in fields.pvd.
  EXPECT_NE(read_text(out / "fields.pvd").find("fields_000001.vtu"), std::string::npos);
  EXPECT_NE(read_text(out / "fields_000001.vtu").find("<Piece NumberOfPoints=\"14690\" NumberOfCells=\"8879\">"),
            std::string::npos);
}

// The GMRES + Schur field split of fem/petsc_solver.hpp (LSC, ILU-GMRES on the velocity) gives
// the direct solver's 3D-1Z on a very coarse mesh (5 Newton iterations each).
TEST(Flow3dCli, FieldSplitGmresGivesTheDirectSolversDrag) {
  const fs::path dir = scratch(), direct = dir / "mumps", krylov = dir / "gmres";
  const std::vector<std::string> coarse = {"mesh.channel_cylinder_3d.h_far=0.16", "mesh.channel_cylinder_3d.h_cylinder=0.04"};
  const Result has = run_valvefsi({"check", (kCasesDir / "cylinder_3d1z.toml").string()}, dir / "check");
  if (has.err.find("this build has no PETSc") != std::string::npos) GTEST_SKIP() << "a build without PETSc";
  ASSERT_EQ(run_case(kCasesDir / "cylinder_3d1z.toml", direct, coarse).exit_code, 0);
  auto sets = coarse;
  sets.push_back(
      "linear_solver.petsc_options=\"-ksp_type fgmres -ksp_rtol 1e-10 -ksp_atol 1e-14 -ksp_max_it 300 -ksp_gmres_restart 300 "
      "-pc_type fieldsplit -pc_fieldsplit_detect_saddle_point -pc_fieldsplit_type schur -pc_fieldsplit_schur_fact_type upper "
      "-pc_fieldsplit_schur_precondition self -fieldsplit_0_ksp_type gmres -fieldsplit_0_ksp_max_it 30 "
      "-fieldsplit_0_ksp_rtol 1e-3 -fieldsplit_0_pc_type ilu -fieldsplit_1_ksp_type preonly -fieldsplit_1_pc_type lsc "
      "-fieldsplit_1_lsc_pc_type hypre\"");
  const Result r = run_case(kCasesDir / "cylinder_3d1z.toml", krylov, sets);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Summary a(direct), b(krylov);
  std::printf("[ measured ] 3D-1Z, %g unknowns: c_D %.9f (MUMPS), %.9f (GMRES, field split)\n", a.number("dofs"),
              a.number("drag_coefficient"), b.number("drag_coefficient"));
  EXPECT_LT(rel_diff(a.number("drag_coefficient"), b.number("drag_coefficient")), 1e-8);
  EXPECT_LT(rel_diff(a.number("lift_coefficient"), b.number("lift_coefficient")), 1e-6);
  EXPECT_EQ(a.number("newton_iterations"), b.number("newton_iterations"));
}

// Stopped at t = 0.2 and continued to 0.4, the run writes the uninterrupted run's history.
TEST(Flow3dCli, ARestartRepeatsTheUninterruptedRun) {
  const fs::path dir = scratch(), straight = dir / "straight", split = dir / "split";
  ASSERT_EQ(run_case(kBox, straight, box_bdf2(0.4)).exit_code, 0);
  ASSERT_EQ(run_case(kBox, split, box_bdf2(0.2)).exit_code, 0);
  const Result r = run_case(kBox, split, box_bdf2(0.4), true);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const History a = read_history(straight), b = read_history(split);
  ASSERT_EQ(a.rows.size(), 8u);
  ASSERT_EQ(b.rows.size(), 8u);
  const int p0 = a.column("pressure_0 [Pa]");
  for (std::size_t k = 0; k < a.rows.size(); ++k) EXPECT_EQ(a.rows[k][p0], b.rows[k][p0]) << "step " << k + 1;
  std::printf("[ measured ] box channel, 8 BDF2 steps: p0 at t = 0.4 %.9g Pa (straight) and %.9g Pa (restarted)\n",
              a.rows.back()[p0], b.rows.back()[p0]);
  // At the inflow's peak (t = 0.2, step 4) the pressure falls along the channel, at t = 0.4 the
  // decelerating flow has turned the gradient round.
  const int p1 = a.column("pressure_1 [Pa]");
  EXPECT_GT(a.rows[3][p0], a.rows[3][p1]);
  EXPECT_GT(a.rows[3][p1], 0.0);
  EXPECT_LT(a.rows.back()[p0], a.rows.back()[p1]);
  EXPECT_EQ(read_text(straight / "fields.pvd"), read_text(split / "fields.pvd"));
}

// Driven by a pressure at the inlet instead of a velocity (do-nothing outlet): the probes see the
// pressure fall along the channel, below the inlet's; a backflow-stabilised outlet the same.
TEST(Flow3dCli, APressureDrivenBoxChannelFlowsToItsOutlet) {
  const fs::path out = scratch() / "out";
  const Result r = run_case(kBoxDir / "box_pressure_3d.toml", out, {});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const History h = read_history(out);
  ASSERT_EQ(h.rows.size(), 1u);
  const double p0 = h.rows[0][h.column("pressure_0 [Pa]")], p1 = h.rows[0][h.column("pressure_1 [Pa]")];
  std::printf("[ measured ] inlet at 0.05 Pa: p(0.25) %.6f Pa, p(0.75) %.6f Pa\n", p0, p1);
  EXPECT_LT(p0, 0.05);
  EXPECT_GT(p0, p1);
  EXPECT_GT(p1, 0.0);
  // Backflow stabilisation on the outlet changes nothing where all the flow leaves.
  const fs::path stabilised = scratch() / "beta";
  ASSERT_EQ(run_case(kBoxDir / "box_pressure_3d.toml", stabilised, {"boundary.outlet.backflow_stabilisation=1.0"}).exit_code, 0);
  EXPECT_EQ(read_history(stabilised).raw_rows, h.raw_rows);
}

// Each: `check` and `run` exit 2 with one line naming the file and the key.
TEST(Flow3dCli, BadThreeDInputIsRefusedNamingTheFileAndKey) {
  const std::string box = kBox.string() + ": ";
  const std::pair<std::vector<std::string>, std::string> bad[] = {
      {{"mesh.file=inverted_tetrahedron.msh"},
       "key 'mesh.file': " + (kBoxDir / "inverted_tetrahedron.msh").string() + ": cell 190 is inverted (det J = -0.0256"},
      {{"mesh.file=square.msh"}, "key 'mesh.file': " + (kBoxDir / "square.msh").string() + ": the mesh has no tetrahedra"},
      {{"boundary.side.type=no_slip"}, "key 'boundary.side': the mesh has no boundary of that name (it has: inlet, "
                                        "outlet, walls)"},
      {{"forces.pressure_points_3d=[[5.0,0.0,0.0]]"},
       "key 'forces.pressure_points_3d': point 0 (5, 0, 0) is outside the fluid (not in the mesh)"},
      {{"boundary.walls.type=velocity", "boundary.walls.peak_velocity=1.0"},
       "key 'boundary.walls': boundary 'walls' is not a plane face normal to x, y or z"},
      {{"forces.pressure_points=[[0.1,0.1]]"}, "key 'forces.pressure_points': not in a 3D case"},
      {{"boundary.inlet.direction=[1.0,0.0]"}, "key 'boundary.inlet.direction': not in a 3D case"},
      {{"fluid.stabilisation=supg"}, "key 'fluid.stabilisation': \"supg\" is not yet in a 3D case"},
      {{"forces.pressure_points_3d=[[0.1,0.1]]"},
       "key 'forces.pressure_points_3d': point 0: expected a point [x, y, z] of 3 numbers, got an array of 2"},
  };
  int k = 0;
  for (const auto& [sets, fragment] : bad) {
    SCOPED_TRACE(fragment);
    const fs::path dir = scratch(std::to_string(k++));
    std::vector<std::string> check = {"check", kBox.string()}, run = {"run", kBox.string(), "--out", (dir / "out").string(), "-q"};
    for (const auto& s : sets) check.insert(check.end(), {"--set", s}), run.insert(run.end(), {"--set", s});
    for (const auto& args : {check, run}) {
      const Result r = run_valvefsi(args, dir / args[0]);
      EXPECT_EQ(r.exit_code, 2) << r.err;
      const auto lines = r.err_lines();
      ASSERT_EQ(lines.size(), 1u) << r.err;
      EXPECT_EQ(lines[0].rfind(kErr + box, 0), 0u) << lines[0];
      EXPECT_NE(lines[0].find(fragment), std::string::npos) << lines[0];
    }
    EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
  }
  // A 3D case on the 3D channel names the 3D table's keys.
  const fs::path c = kCasesDir / "cylinder_3d1z.toml";
  const Result r = run_valvefsi({"check", c.string(), "--set", "mesh.channel_cylinder_3d.h_cylinder=0.2"}, scratch("h"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(c.string() + ": key 'mesh.channel_cylinder_3d.h_cylinder': must be <= radius (0.05), got 0.2"),
            std::string::npos)
      << r.err;
}
