// The restart checkpoint (apps/checkpoint.hpp) and the step control it restores: what is
// written reads back bit for bit, a file of the previous version (02, without the
// backtracking counters and the regrowth state) still reads, and a damaged file is named.
#include "apps/checkpoint.hpp"
#include "apps/step_regrowth.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using valvefsi::app::Checkpoint;
using valvefsi::app::read_checkpoint;
using valvefsi::app::write_checkpoint;

namespace {
Checkpoint sample() {
  Checkpoint c;
  c.step = 3208, c.time = 3.0, c.dt = 2.5e-4, c.dt_previous = 5e-4, c.successes_since_cut = 7;
  c.mesh_fingerprint = 0.123456789, c.newton_iterations = 23847, c.factorizations = 3448, c.step_cuts = 45;
  c.wall_seconds = 3644.5, c.newton_backtracks = 812, c.fresh_retries = 19, c.regrow_wait = 64, c.regrown = 1;
  c.x = Eigen::VectorXd::LinSpaced(5, -1, 1), c.x_previous = Eigen::VectorXd::Constant(5, 0.5);
  c.field_files = {{0.0, "fields_000000.vtu"}, {3.0, "fields_003208.vtu"}};
  c.extra = {1.0, 2.0, 3.0};
  return c;
}
// Writes `to` as `from` without its last `drop` bytes, its version digit set to `version`.
void rewrite(const fs::path& from, const fs::path& to, std::size_t drop, char version) {
  std::ifstream i(from, std::ios::binary);
  std::string b{std::istreambuf_iterator<char>(i), std::istreambuf_iterator<char>()};
  b.erase(b.size() - drop);
  b[7] = version;
  std::ofstream(to, std::ios::binary) << b;
}
// The version-03 trailer: backtracks, fresh retries, the regrowth's wait and flag.
void expect_trailer(const Checkpoint& r, long backtracks, long retries, int wait, int regrown) {
  EXPECT_EQ(r.newton_backtracks, backtracks);
  EXPECT_EQ(r.fresh_retries, retries);
  EXPECT_EQ(r.regrow_wait, wait);
  EXPECT_EQ(r.regrown, regrown);
}
}  // namespace

TEST(Checkpoint, ReadsBackWhatWasWrittenAndAVersion02File) {
  const fs::path dir = fs::temp_directory_path() / "valvefsi_checkpoint_test";
  fs::create_directories(dir);
  const Checkpoint c = sample();
  write_checkpoint(dir / "now.bin", c);
  const Checkpoint r = read_checkpoint(dir / "now.bin");
  EXPECT_EQ(r.step, c.step);
  EXPECT_EQ(r.time, c.time);
  EXPECT_EQ(r.dt_previous, c.dt_previous);
  EXPECT_EQ(r.newton_iterations, c.newton_iterations);
  EXPECT_EQ(r.step_cuts, c.step_cuts);
  expect_trailer(r, 812, 19, 64, 1);
  EXPECT_EQ(r.x, c.x);
  EXPECT_EQ(r.x_previous, c.x_previous);
  EXPECT_EQ(r.field_files, c.field_files);
  EXPECT_EQ(r.extra, c.extra);

  // Version 02: the same bytes without the trailer (two counters, the regrowth state), and
  // its own magic.
  rewrite(dir / "now.bin", dir / "v02.bin", 2 * sizeof(long) + 2 * sizeof(int), '2');
  const Checkpoint r2 = read_checkpoint(dir / "v02.bin");
  EXPECT_EQ(r2.step, c.step);
  EXPECT_EQ(r2.extra, c.extra);
  expect_trailer(r2, 0, 0, 8, 0);

  // A version-03 file that lost its tail is truncated, not read with made-up counters.
  rewrite(dir / "now.bin", dir / "cut.bin", 4, '3');
  try {
    read_checkpoint(dir / "cut.bin");
    ADD_FAILURE() << "a truncated checkpoint was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.bin: checkpoint is"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}

// The step control after cuts (apps/step_regrowth.hpp), on the closed phase's pattern: a size
// that keeps failing is tried again after 8, 16, 32, … successes instead of every 8, and the
// wait resets once the doubled size succeeds.
TEST(StepRegrowth, ASizeThatFailsAgainIsTriedLessOften) {
  valvefsi::app::StepRegrowth g;
  const double dt_max = 1e-3;
  double dt = 2.5e-4;
  g.after_step(true, dt, dt_max);  // a step cut to 0.25 ms
  // 0.5 ms never converges here: count how many steps the first 400 take to try it again.
  std::vector<int> tries;
  for (int n = 1; n <= 400; ++n) {
    const bool cut = dt > 2.5e-4;  // a step tried at 0.5 ms is cut back to 0.25
    if (cut) tries.push_back(n), dt = 2.5e-4;
    g.after_step(cut, dt, dt_max);
  }
  ASSERT_GE(tries.size(), 4u);
  std::printf("[ measured ] 0.5 ms tried at steps");
  for (int t : tries) std::printf(" %d", t);
  std::printf(" (%zu tries in 400 steps; every 9th before)\n", tries.size());
  EXPECT_EQ(tries[0], 9);                  // after 8 successes
  EXPECT_EQ(tries[1] - tries[0], 17);      // 16
  EXPECT_EQ(tries[2] - tries[1], 33);      // 32
  EXPECT_EQ(tries[3] - tries[2], 65);      // 64
  EXPECT_LE(tries.size(), 6u);
  // Once 0.5 ms succeeds, the wait resets: the step keeps doubling to dt_max.
  dt = 5e-4, g.regrown = true;
  g.after_step(false, dt, dt_max);
  EXPECT_EQ(g.wait, 8);
  EXPECT_DOUBLE_EQ(dt, 1e-3);  // since_cut ≥ 8 already: doubled again at once, as before
  g.after_step(false, dt, dt_max);
  EXPECT_DOUBLE_EQ(dt, dt_max);
  EXPECT_FALSE(g.regrown);
}
