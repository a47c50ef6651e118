// The indices of every cycle of a run (OUT/indices_cycles.csv) on three analytic cycles
// (forward flow Q0 sin(π t'/Ts), a closing backflow until closure at Ts + Tb, then a constant
// leakage; t' the time in the cycle), the second with twice the forward flow: each row is
// the indices of its own cycle, and the last row is the summary's.
#include "apps/valve_indices.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace valvefsi;

namespace {

std::vector<std::vector<double>> read_rows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    std::string cell;
    rows.emplace_back();
    while (std::getline(ss, cell, ',')) rows.back().push_back(std::stod(cell));
  }
  return rows;
}

}  // namespace

TEST(ValveIndices, EveryCycleGetsItsOwnRow) {
  const double Ts = 0.3, Tb = 0.05, Q0 = 2e-3, qb = 4e-4, ql = 2e-5, depth = 0.02, dt = 5e-4;
  app::ValveRunSeries s;
  for (int k = 0; k <= 6000; ++k) {
    const double t = k * dt, tc = t - std::floor(t + 1e-9), a = std::floor(t + 1e-9) == 1 ? 2.0 : 1.0;
    double q = -ql, v = 0;
    if (tc < Ts) q = a * Q0 * std::sin(M_PI * tc / Ts), v = a * 1.2 * std::sin(M_PI * tc / Ts);
    else if (tc < Ts + Tb) q = -qb * std::sin(M_PI * (tc - Ts) / Tb);
    s.time.push_back(t), s.flow_in.push_back(q), s.pressure_drop.push_back(1000 * v);
    s.orifice_velocity.push_back(v), s.closed.push_back(tc >= Ts + Tb - 1e-12);
  }
  cases::IndicesConfig cfg;
  cfg.present = true, cfg.depth = depth, cfg.period = 1.0;
  const fs::path out = fs::temp_directory_path() / "valvefsi_test_valve_indices";
  fs::create_directories(out);
  io::SummaryJson summary;
  app::report_indices(summary, out, cfg, s);
  const auto rows = read_rows(out / "indices_cycles.csv");
  ASSERT_EQ(rows.size(), 3u);
  const double sv = depth * Q0 * 2 * Ts / M_PI * 1e6;  // the closed form of one cycle [ml]
  for (int c = 0; c < 3; ++c) {
    const double a = c == 1 ? 2 : 1;
    std::printf("[ measured ] cycle %d: SV %.6f ml (exact %.6f), closure at %.4f s in the cycle\n", c + 1, rows[c][10],
                a * sv, rows[c][15]);
    EXPECT_EQ(rows[c][0], c + 1);
    EXPECT_NEAR(rows[c][1], c, 1e-12);
    EXPECT_NEAR(rows[c][10], a * sv, 1e-4 * sv);              // stroke volume
    EXPECT_NEAR(rows[c][15], Ts + Tb, dt + 1e-9);               // closure, from the cycle's start
    EXPECT_NEAR(rows[c][6], a * 1.2 * 1000 / 133.322, 1e-6);    // Δp max [mmHg]
  }
  double last_sv = NAN;
  for (const auto& [key, value] : summary.entries())
    if (key == "stroke_volume_ml") last_sv = std::get<double>(value);
  EXPECT_DOUBLE_EQ(last_sv, rows[2][10]);
  fs::remove_all(out);
}
