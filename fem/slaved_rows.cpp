#include "fem/slaved_rows.hpp"

namespace valvefsi::fem {

void SlavedRows::apply(const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix* J) const {
  for (const auto& g : groups_)
    for (const auto& [m, w] : g.masters) {
      F[m] += w[0] * F[g.rows[0]] + w[1] * F[g.rows[1]];
      if (J)
        for (int c = 0; c < 2; ++c) J->for_each_in_row(g.rows[c], [&](int col, double v) { J->add(m, col, w[c] * v); });
    }
  for (const auto& g : groups_)
    for (int c = 0; c < 2; ++c) {
      F[g.rows[c]] = x[g.rows[c]] - g.values[c];
      if (J) J->set_identity_row(g.rows[c]);
    }
}

}  // namespace valvefsi::fem
