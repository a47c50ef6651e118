#include "fem/differenced_columns.hpp"

namespace valvefsi::fem {

void assemble_with_differenced_columns(
    const Eigen::VectorXd& x, Eigen::VectorXd& F, CscMatrix& J, const std::vector<int>& columns,
    const std::vector<double>& steps,
    const std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&, CscMatrix*)>& evaluate) {
  std::vector<Eigen::VectorXd> differenced;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    const double h = steps[k];
    Eigen::VectorXd xp = x, xm = x, Fp, Fm;
    xp[columns[k]] += h, xm[columns[k]] -= h;
    evaluate(xp, Fp, nullptr);
    evaluate(xm, Fm, nullptr);
    differenced.push_back((Fp - Fm) / (2 * h));
  }
  evaluate(x, F, &J);
  for (std::size_t k = 0; k < columns.size(); ++k) {
    auto values = J.column_values(columns[k]);
    const auto rows = J.column_rows(columns[k]);
    for (std::size_t e = 0; e < values.size(); ++e) values[e] = differenced[k][rows[e]];
  }
}

}  // namespace valvefsi::fem
