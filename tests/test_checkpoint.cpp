// The restart checkpoint (apps/checkpoint.hpp): what is written reads back bit for bit, a
// file of the previous version (02, without the backtracking counters) still reads, and a
// damaged file is named.
#include "apps/checkpoint.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace fs = std::filesystem;
using valvefsi::app::Checkpoint;
using valvefsi::app::read_checkpoint;
using valvefsi::app::write_checkpoint;

namespace {
Checkpoint sample() {
  Checkpoint c;
  c.step = 3208, c.time = 3.0, c.dt = 2.5e-4, c.dt_previous = 5e-4, c.successes_since_cut = 7;
  c.mesh_fingerprint = 0.123456789, c.newton_iterations = 23847, c.factorizations = 3448, c.step_cuts = 45;
  c.wall_seconds = 3644.5, c.newton_backtracks = 812, c.fresh_retries = 19;
  c.x = Eigen::VectorXd::LinSpaced(5, -1, 1), c.x_previous = Eigen::VectorXd::Constant(5, 0.5);
  c.field_files = {{0.0, "fields_000000.vtu"}, {3.0, "fields_003208.vtu"}};
  c.extra = {1.0, 2.0, 3.0};
  return c;
}
std::string bytes(const fs::path& f) {
  std::ifstream i(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(i), std::istreambuf_iterator<char>()};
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
  EXPECT_EQ(r.newton_backtracks, 812);
  EXPECT_EQ(r.fresh_retries, 19);
  EXPECT_EQ(r.x, c.x);
  EXPECT_EQ(r.x_previous, c.x_previous);
  EXPECT_EQ(r.field_files, c.field_files);
  EXPECT_EQ(r.extra, c.extra);

  // Version 02: the same bytes without the two trailing counters, and its own magic.
  std::string old = bytes(dir / "now.bin");
  old.resize(old.size() - 2 * sizeof(long));
  old[7] = '2';
  std::ofstream(dir / "v02.bin", std::ios::binary) << old;
  const Checkpoint r2 = read_checkpoint(dir / "v02.bin");
  EXPECT_EQ(r2.step, c.step);
  EXPECT_EQ(r2.extra, c.extra);
  EXPECT_EQ(r2.newton_backtracks, 0);
  EXPECT_EQ(r2.fresh_retries, 0);

  // A version-03 file that lost its tail is truncated, not read with made-up counters.
  std::string cut = bytes(dir / "now.bin");
  cut.resize(cut.size() - 4);
  std::ofstream(dir / "cut.bin", std::ios::binary) << cut;
  try {
    read_checkpoint(dir / "cut.bin");
    ADD_FAILURE() << "a truncated checkpoint was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cut.bin: checkpoint is"), std::string::npos) << e.what();
  }
  fs::remove_all(dir);
}
