#include "apps/shedding_statistics.hpp"

#include <cmath>
#include <cstddef>

namespace valvefsi::app {

PeriodicStats periodic_stats(const std::vector<double>& t, const std::vector<double>& cd,
                             const std::vector<double>& cl, const std::vector<double>& dp) {
  PeriodicStats s;
  if (t.size() < 8) return s;
  const std::size_t k0 = t.size() / 2;
  double mean = 0;
  for (std::size_t k = k0; k < t.size(); ++k) mean += cl[k];
  mean /= double(t.size() - k0);
  std::vector<double> up;
  std::vector<std::size_t> up_index;
  for (std::size_t k = k0 + 1; k < t.size(); ++k)
    if (cl[k - 1] - mean < 0 && cl[k] - mean >= 0) {
      const double a = (mean - cl[k - 1]) / (cl[k] - cl[k - 1]);
      up.push_back(t[k - 1] + a * (t[k] - t[k - 1]));
      up_index.push_back(k);
    }
  if (up.size() < 3) return s;
  s.period = (up.back() - up.front()) / double(up.size() - 1);
  // Extremes over the last full period.
  s.found = true;
  s.cd_max = -INFINITY, s.cl_max = -INFINITY, s.dp_max = -INFINITY;
  for (std::size_t k = up_index[up_index.size() - 2]; k <= up_index.back(); ++k) {
    s.cd_max = std::max(s.cd_max, cd[k]);
    s.cl_max = std::max(s.cl_max, cl[k]);
    s.dp_max = std::max(s.dp_max, dp[k]);
  }
  return s;
}

}  // namespace valvefsi::app
