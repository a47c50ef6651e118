// The restart checkpoint of named, versioned sections (solver/checkpoint.hpp), the case it
// records (apps/case_identity.hpp) and the step control it restores (solver/step_control.hpp):
// what is written reads back bit for bit; a file of the earlier positional layout, a damaged
// section, a missing section or one of another version, and a checkpoint of another case, are
// each refused with one line that names the file and what is wrong.
#include "apps/case_identity.hpp"
#include "solver/checkpoint.hpp"
#include "solver/step_control.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using valvefsi::solver::CheckpointError;
using valvefsi::solver::CheckpointReader;
using valvefsi::solver::CheckpointWriter;

namespace {
std::string bytes_of(const fs::path& f) {
  std::ifstream i(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(i), std::istreambuf_iterator<char>()};
}
void write_bytes(const fs::path& f, const std::string& b) { std::ofstream(f, std::ios::binary) << b; }
// The message of the CheckpointError reading `f` (or of reading section `name` version `v`).
std::string refusal(const fs::path& f, const std::string& name = "", int v = 1) {
  try {
    const CheckpointReader r(f);
    if (!name.empty()) r.section(name, v);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}
long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}
}  // namespace

TEST(Checkpoint, SectionsReadBackBitForBit) {
  const fs::path dir = fs::temp_directory_path() / "valvefsi_checkpoint_test";
  fs::create_directories(dir);
  const Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(5, -1, 1) / 3.0;
  const std::vector<Eigen::VectorXd> rows = {x, 2 * x};
  CheckpointWriter w;
  w.section("time", 1).put(3208).put(3.0).put(2.5e-4);
  w.section("levels", 2).put(x).put(Eigen::VectorXd::Constant(5, 0.5));
  w.section("fields", 1).put(std::int64_t(1)).put(0.1).put(std::string("fields_000001.vtu"));
  w.section("series", 1).put(rows).put(std::vector<double>{1.5, -2.5}).put(true);
  w.write(dir / "checkpoint.bin");

  const CheckpointReader r(dir / "checkpoint.bin");
  auto t = r.section("time", 1);
  EXPECT_EQ(t.integer(), 3208);
  EXPECT_EQ(t.real(), 3.0);
  EXPECT_EQ(t.real(), 2.5e-4);
  t.finish();
  auto l = r.section("levels", 2);
  EXPECT_EQ(l.vector(), x);
  EXPECT_EQ(l.vector(), Eigen::VectorXd::Constant(5, 0.5));
  auto f = r.section("fields", 1);
  EXPECT_EQ(f.integer(), 1);
  EXPECT_EQ(f.real(), 0.1);
  EXPECT_EQ(f.text(), "fields_000001.vtu");
  auto s = r.section("series", 1);
  EXPECT_EQ(s.rows(), rows);
  EXPECT_EQ(s.reals(), (std::vector<double>{1.5, -2.5}));
  EXPECT_TRUE(s.flag());
  s.finish();
  EXPECT_TRUE(r.has("levels"));
  EXPECT_FALSE(r.has("beam"));
  fs::remove_all(dir);
}

TEST(Checkpoint, DamagedOldOrMismatchedFilesAreRefusedNamingWhatIsWrong) {
  const fs::path dir = fs::temp_directory_path() / "valvefsi_checkpoint_refusals";
  fs::create_directories(dir);
  CheckpointWriter w;
  w.section("time", 1).put(12).put(0.24);
  w.section("levels", 1).put(Eigen::VectorXd::LinSpaced(100, 0, 1));
  w.write(dir / "good.bin");
  const std::string good = bytes_of(dir / "good.bin");
  EXPECT_EQ(refusal(dir / "good.bin", "levels"), "");

  std::string b = good;
  b[200] ^= 0x40;  // a bit flipped inside the levels
  write_bytes(dir / "flipped.bin", b);
  b = good.substr(0, good.size() - 20);
  write_bytes(dir / "cut.bin", b);
  b = good;
  b[6] = '0', b[7] = '3';  // the layout before the sections
  write_bytes(dir / "v03.bin", b);
  write_bytes(dir / "text.bin", "time = 0.24\n");
  b = good;
  for (int i = 8; i < 16; ++i) b[i] = char(0x5a);  // issue 18's reproducer: bytes 8-15, magic intact
  write_bytes(dir / "header.bin", b);
  struct Case {
    std::string file, section;
    int version;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {"flipped.bin", "", 1, "flipped.bin: checkpoint section 'levels' is corrupt (checksum)"},
      {"cut.bin", "", 1, "cut.bin: checkpoint is truncated"},
      {"v03.bin", "", 1, "v03.bin: a version-03 checkpoint, from before the one time stepper"},
      {"text.bin", "", 1, "text.bin: not a ValveFSI checkpoint"},
      {"header.bin", "", 1, "header.bin: checkpoint is corrupt"},
      {"missing.bin", "", 1, "missing.bin: no checkpoint to restart from"},
      {"good.bin", "beam", 1, "good.bin: checkpoint has no section 'beam'"},
      {"good.bin", "levels", 2, "good.bin: checkpoint section 'levels' is version 1, this version reads 2"},
  };
  for (const auto& c : cases) {
    const std::string m = refusal(dir / c.file, c.section, c.version);
    std::printf("[ measured ] %s: %s\n", c.file.c_str(), m.c_str());
    EXPECT_NE(m.find(c.expected), std::string::npos) << c.file << ": " << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  // A section read past its end, or not read to its end, is corrupt too.
  const CheckpointReader r(dir / "good.bin");
  auto t = r.section("time", 1);
  t.integer(), t.real();
  EXPECT_THROW(t.real(), CheckpointError);
  auto l = r.section("levels", 1);
  l.integer();
  EXPECT_THROW(l.finish(), CheckpointError);
  fs::remove_all(dir);
}

// Lengths beyond what the file holds (found by tests/fuzz): a section of 32 GB in a file of 48
// bytes, and inside a section a vector of 2^32 reals and 2^30 rows, are refused before anything
// is allocated for them.
TEST(Checkpoint, ALengthBeyondTheFileIsRefusedBeforeItIsAllocated) {
  const fs::path dir = fs::temp_directory_path() / "valvefsi_checkpoint_lengths";
  fs::create_directories(dir);
  std::string b = "VFSICK04";
  for (std::int64_t v : {std::int64_t(1), std::int64_t(4)}) b.append(reinterpret_cast<const char*>(&v), 8);
  b += "time";
  for (std::int64_t v : {std::int64_t(1), std::int64_t(1) << 35, std::int64_t(0)}) b.append(reinterpret_cast<const char*>(&v), 8);
  write_bytes(dir / "long_section.bin", b);
  CheckpointWriter w;
  w.section("levels", 1).put(std::int64_t(1) << 32).put(1.0).put(2.0);
  w.section("series", 1).put(std::int64_t(1) << 30).put(std::int64_t(0));
  w.write(dir / "long_vector.bin");

  const long rss_before = peak_rss_kb();
  EXPECT_EQ(refusal(dir / "long_section.bin"), (dir / "long_section.bin").string() + ": checkpoint is truncated");
  const CheckpointReader r(dir / "long_vector.bin");
  const std::string where = (dir / "long_vector.bin").string() + ": checkpoint section ";
  auto message = [](auto&& read) {
    try {
      read();
    } catch (const CheckpointError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message([&] { r.section("levels", 1).vector(); }), where + "'levels' is corrupt (a length of 4294967296)");
  EXPECT_EQ(message([&] { r.section("series", 1).rows(); }), where + "'series' is corrupt (a length of 1073741824)");
  const long grown_kb = peak_rss_kb() - rss_before;
  std::printf("[ measured ] peak memory grew by %ld kB\n", grown_kb);
  EXPECT_LT(grown_kb, 64 * 1024);
  fs::remove_all(dir);
}

// The step control after cuts, on the closed phase's pattern: a size that keeps failing is
// tried again after 8, 16, 32, … successes instead of every 8, and the wait resets once the
// doubled size succeeds.
TEST(StepControl, ASizeThatFailsAgainIsTriedLessOften) {
  const double dt_max = 1e-3;
  valvefsi::solver::StepControl g(dt_max, 4);
  double dt = dt_max;
  for (int k = 0; k < 2; ++k) ASSERT_TRUE(g.cut(k, dt));  // a step cut to 0.25 ms
  EXPECT_DOUBLE_EQ(dt, 2.5e-4);
  g.accepted(dt, true);
  // 0.5 ms never converges here: count how many steps the first 400 take to try it again.
  std::vector<int> tries;
  for (int n = 1; n <= 400; ++n) {
    dt = g.step_size(0, 1);
    const bool cut = dt > 2.5e-4;  // a step tried at 0.5 ms is cut back to 0.25
    if (cut) tries.push_back(n), g.cut(0, dt);
    g.accepted(dt, cut);
  }
  ASSERT_GE(tries.size(), 4u);
  std::printf("[ measured ] 0.5 ms tried at steps");
  for (int t : tries) std::printf(" %d", t);
  std::printf(" (%zu tries in 400 steps; every 9th before)\n", tries.size());
  EXPECT_EQ(tries[0], 9);              // after 8 successes
  EXPECT_EQ(tries[1] - tries[0], 17);  // 16
  EXPECT_EQ(tries[2] - tries[1], 33);  // 32
  EXPECT_EQ(tries[3] - tries[2], 65);  // 64
  EXPECT_LE(tries.size(), 6u);
  // Once 0.5 ms succeeds, the wait resets: the step keeps doubling to dt_max.
  while (g.step_size(0, 1) < 5e-4) g.accepted(g.step_size(0, 1), false);
  g.accepted(g.step_size(0, 1), false);  // the doubled size succeeds
  EXPECT_EQ(g.state().wait, 8);
  EXPECT_DOUBLE_EQ(g.step_size(0, 1), 1e-3);  // since the cut ≥ 8 already: doubled again at once
  g.accepted(1e-3, false);
  EXPECT_DOUBLE_EQ(g.step_size(0, 1), dt_max);
  EXPECT_FALSE(g.state().regrown);
  // Five cuts in a row are refused after the fourth.
  dt = 1e-3;
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(g.cut(k, dt));
  EXPECT_FALSE(g.cut(4, dt));
  EXPECT_EQ(g.step_size(0.9995, 1.0), 1.0 - 0.9995);  // the last step ends on the end time
  EXPECT_EQ(g.step_size(1.0 - 1e-3 * (1 + 1e-12), 1.0), 1e-3);  // to round-off on the end: not clipped
}

// After an impact between grid times (solver/step_control.hpp): the impulse step, then steps
// at most doubling (four times to land), back on the grid, and whole steps on it after.
TEST(StepControl, AfterAnImpactStepsGrowFromTheImpulseStepAndReturnToTheGrid) {
  const double grid = 5e-3;
  valvefsi::solver::StepControl g(grid, 4);
  double t = 0;
  for (int k = 0; k < 3; ++k) t += g.take(t, 1), g.accepted(grid, false), g.reached(t);
  // An arrival located 0.3 ms into the step: the stepper lands on the step's end next.
  g.land_on(t + grid);
  t += 3e-4, g.accepted(3e-4, false), g.reached(t);
  g.ramp_from(1e-5);
  std::vector<double> steps;
  while (t < 0.04 - 1e-12) {
    const double dt = g.take(t, 1);
    steps.push_back(dt), t += dt, g.accepted(dt, false), g.reached(t);
  }
  EXPECT_DOUBLE_EQ(steps[0], 1e-5);
  std::size_t whole = 0;
  for (std::size_t k = 1; k < steps.size(); ++k) {
    EXPECT_LE(steps[k], 4 * steps[k - 1] * (1 + 1e-12)) << k;
    if (whole == 0 && std::abs(steps[k] - grid) < 1e-15) whole = k;
  }
  std::printf("[ measured ] %zu steps from the impact to the first whole step\n", whole);
  ASSERT_GT(whole, 0u);
  EXPECT_LE(whole, 12u);
  double at = 0.015 + 3e-4;
  for (std::size_t k = 0; k < whole; ++k) at += steps[k];
  EXPECT_NEAR(at / grid, std::round(at / grid), 1e-9) << "the whole steps start on the grid";
  for (std::size_t k = whole; k < steps.size(); ++k) EXPECT_NEAR(steps[k], grid, 1e-15);
  EXPECT_EQ(g.state().ramp, 0.0);
}

// The case a checkpoint was written for (apps/case_identity.hpp): the same case restarts; an
// end time may change; a viscosity may not, even with --force; a Newton tolerance or another
// program version only with --force. Each refusal is one line naming what differs.
TEST(CaseIdentity, ARestartIsRefusedForAnotherCaseNamingTheKey) {
  namespace cases = valvefsi::cases;
  const fs::path dir = fs::temp_directory_path() / "valvefsi_case_identity";
  fs::create_directories(dir);
  const fs::path file = fs::path(VALVEFSI_SOURCE_DIR) / "cases" / "cylinder_2d3.toml";
  const cases::CaseConfig base = cases::read_case(file);
  CheckpointWriter w;
  valvefsi::app::CaseIdentity(base, "0.1 (aaaaaaa)").save(w);
  w.write(dir / "checkpoint.bin");
  const CheckpointReader r(dir / "checkpoint.bin");
  auto refusal_of = [&](const std::vector<std::string>& sets, const std::string& version, bool force) {
    try {
      valvefsi::app::CaseIdentity(cases::read_case(file, sets), version).check(r, force);
    } catch (const CheckpointError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(refusal_of({}, "0.1 (aaaaaaa)", false), "");
  EXPECT_EQ(refusal_of({"time.end=12", "output.fields_every=7"}, "0.1 (aaaaaaa)", false), "");
  const std::string viscosity = refusal_of({"fluid.viscosity=0.002"}, "0.1 (aaaaaaa)", true);
  const std::string rtol = refusal_of({"newton.rtol=1e-8"}, "0.1 (aaaaaaa)", false);
  const std::string version = refusal_of({}, "0.1 (bbbbbbb)", false);
  std::printf("[ measured ] %s\n[ measured ] %s\n[ measured ] %s\n", viscosity.c_str(), rtol.c_str(), version.c_str());
  EXPECT_NE(viscosity.find("checkpoint was written for another mesh or case: fluid.viscosity = 0.001 there, 0.002 here"),
            std::string::npos);
  EXPECT_NE(rtol.find("checkpoint written with newton.rtol = 1e-10, the case now has 1e-08; add --force"),
            std::string::npos);
  EXPECT_NE(version.find("written by valvefsi 0.1 (aaaaaaa), this is 0.1 (bbbbbbb); add --force"), std::string::npos);
  EXPECT_EQ(refusal_of({"newton.rtol=1e-8"}, "0.1 (bbbbbbb)", true), "");
  // Another case altogether: the first fixed key that differs.
  const cases::CaseConfig other = cases::read_case(fs::path(VALVEFSI_SOURCE_DIR) / "cases" / "cylinder_2d2.toml");
  std::string message;
  try {
    valvefsi::app::CaseIdentity(other, "0.1 (aaaaaaa)").check(r, true);
  } catch (const CheckpointError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("boundary.inlet.time_function = \"sine\" there, \"constant\" here"), std::string::npos) << message;
  fs::remove_all(dir);
}
