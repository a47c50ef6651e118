#include "solver/periodic_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace valvefsi::solver {

PeriodicState::PeriodicState(int column, double period, double tolerance, double q0, double scale)
    : column_(column), period_(period), tolerance_(tolerance), scale_(scale), t_{0.0}, q_{q0} {
  if (!(period > 0) || !(tolerance > 0)) throw std::logic_error("PeriodicState: period and tolerance must be positive");
}

// max |q(t_k) − q(t_k − T)| over the steps of period c (0-based), q(t − T) interpolated
// linearly between the steps of the period before (as the summary computes it).
double PeriodicState::difference_over(int c) const {
  const double eps = 1e-9 * period_, start = c * period_;
  double d = 0;
  for (std::size_t k = 0; k < t_.size(); ++k) {
    if (t_[k] < start - eps || t_[k] > start + period_ + eps) continue;
    const double back = t_[k] - period_;
    auto it = std::lower_bound(t_.begin(), t_.end(), back);
    double qb;
    if (it == t_.begin()) qb = q_.front();
    else {
      const std::size_t j = it - t_.begin();
      const double s = (back - t_[j - 1]) / (t_[j] - t_[j - 1]);
      qb = (1 - s) * q_[j - 1] + s * q_[j];
    }
    d = std::max(d, std::abs(q_[k] - qb));
  }
  return d * scale_;
}

bool PeriodicState::met(double time, const std::vector<double>& values) {
  t_.push_back(time), q_.push_back(values.at(column_));
  const int finished = int(std::floor(time / period_ + 1e-9));  // full periods up to `time`
  while (int(differences_.size()) + 1 < finished) {  // period index size()+1 has ended
    differences_.push_back(difference_over(int(differences_.size()) + 1));
    if (differences_.back() < tolerance_) met_ = true;
  }
  return met_;
}

std::string PeriodicState::reason() const {
  char msg[160];
  std::snprintf(msg, sizeof msg, "periodic: cycle difference %.4g < %.4g after cycle %zu", differences_.back(),
                tolerance_, differences_.size() + 1);
  return msg;
}

void PeriodicState::save(CheckpointWriter& w) const {
  w.section("periodic_state", 1).put(t_).put(q_).put(differences_).put(met_);
}

void PeriodicState::load(const CheckpointReader& r) {
  auto s = r.section("periodic_state", 1);
  t_ = s.reals(), q_ = s.reals(), differences_ = s.reals();
  met_ = s.flag();
  s.finish();
  if (t_.size() != q_.size() || t_.empty()) s.corrupt("series of different lengths");
}

}  // namespace valvefsi::solver
