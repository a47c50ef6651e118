#pragma once
// The periodicity criterion of a pulsatile run (time.until_periodic): at the end of every
// full period T from the second on, the cycle difference max |q(t) − q(t − T)| over that
// period (the summary's cycle_difference) is compared with a tolerance, and the run ends at
// the first period below it. q is one of the problem's columns (a leaflet's angle).

#include "solver/stop_criterion.hpp"

namespace valvefsi::solver {

class PeriodicState final : public StopCriterion {
 public:
  // `column`: index of q in the problem's columns; q0: its initial value (t = 0); the
  // tolerance in q's unit times `scale` (e.g. 180/π for a tolerance in degrees on radians).
  PeriodicState(int column, double period, double tolerance, double q0, double scale = 1.0);
  bool met(double time, const std::vector<double>& values) override;
  std::string reason() const override;
  void save(CheckpointWriter& w) const override;
  void load(const CheckpointReader& r) override;
  // Each finished period's cycle difference (in the tolerance's unit), from the second on.
  const std::vector<double>& differences() const { return differences_; }

 private:
  double difference_over(int period_index) const;
  int column_;
  double period_, tolerance_, scale_;
  std::vector<double> t_, q_;
  std::vector<double> differences_;
  bool met_ = false;
};

}  // namespace valvefsi::solver
