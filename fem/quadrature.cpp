#include "fem/quadrature.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace valvefsi::fem {
namespace {

// Dunavant's rules as (barycentric orbit, weight) with weights normalised to area 1; the
// orbits are expanded into points here, so tables stay short and readable.
struct Orbit {
  int kind;  // 1: centroid, 3: (a, b, b) and permutations, 6: (a, b, c) and permutations
  double a, b, w;
};

std::vector<QuadraturePoint> expand(const std::vector<Orbit>& orbits) {
  std::vector<QuadraturePoint> pts;
  auto add = [&](double l1, double l2, double w) {
    pts.push_back({Eigen::Vector2d(l1, l2), 0.5 * w});
  };
  for (const auto& o : orbits) {
    if (o.kind == 1) {
      add(1.0 / 3.0, 1.0 / 3.0, o.w);
    } else if (o.kind == 3) {
      add(o.a, o.b, o.w);
      add(o.b, o.a, o.w);
      add(o.b, o.b, o.w);
    } else {
      const double c = 1.0 - o.a - o.b;
      add(o.a, o.b, o.w);
      add(o.b, o.a, o.w);
      add(o.a, c, o.w);
      add(c, o.a, o.w);
      add(o.b, c, o.w);
      add(c, o.b, o.w);
    }
  }
  return pts;
}

std::vector<QuadraturePoint> make_rule(int degree) {
  switch (degree) {
    case 1:
      return expand({{1, 0, 0, 1.0}});
    case 2:
      return expand({{3, 2.0 / 3.0, 1.0 / 6.0, 1.0 / 3.0}});
    case 3:  // 6-point positive rule of degree 3 (Strang–Fix), avoids Dunavant's negative weight
    case 4:
      return expand({{3, 0.108103018168070, 0.445948490915965, 0.223381589678011},
                     {3, 0.816847572980459, 0.091576213509771, 0.109951743655322}});
    case 5:
      return expand({{1, 0, 0, 0.225000000000000},
                     {3, 0.059715871789770, 0.470142064105115, 0.132394152788506},
                     {3, 0.797426985353087, 0.101286507323456, 0.125939180544827}});
    case 6:
      return expand({{3, 0.501426509658179, 0.249286745170910, 0.116786275726379},
                     {3, 0.873821971016996, 0.063089014491502, 0.050844906370207},
                     {6, 0.053145049844817, 0.310352451033784, 0.082851075618374}});
    default:
      throw std::invalid_argument("triangle quadrature of degree " + std::to_string(degree) +
                                  " is not available (1..6)");
  }
}

std::vector<LinePoint> make_line(int n) {
  std::vector<double> x, w;
  switch (n) {
    case 1: x = {0.0}; w = {2.0}; break;
    case 2: x = {-1 / std::sqrt(3.0), 1 / std::sqrt(3.0)}; w = {1, 1}; break;
    case 3: x = {-std::sqrt(0.6), 0, std::sqrt(0.6)}; w = {5.0 / 9, 8.0 / 9, 5.0 / 9}; break;
    case 4: {
      const double a = std::sqrt(3.0 / 7 - 2.0 / 7 * std::sqrt(1.2));
      const double b = std::sqrt(3.0 / 7 + 2.0 / 7 * std::sqrt(1.2));
      const double wa = (18 + std::sqrt(30.0)) / 36, wb = (18 - std::sqrt(30.0)) / 36;
      x = {-b, -a, a, b}; w = {wb, wa, wa, wb};
      break;
    }
    case 5: {
      const double a = std::sqrt(5 - 2 * std::sqrt(10.0 / 7)) / 3;
      const double b = std::sqrt(5 + 2 * std::sqrt(10.0 / 7)) / 3;
      const double wa = (322 + 13 * std::sqrt(70.0)) / 900, wb = (322 - 13 * std::sqrt(70.0)) / 900;
      x = {-b, -a, 0, a, b}; w = {wb, wa, 128.0 / 225, wa, wb};
      break;
    }
    default:
      throw std::invalid_argument("line quadrature with " + std::to_string(n) +
                                  " points is not available (1..5)");
  }
  std::vector<LinePoint> pts;
  for (std::size_t i = 0; i < x.size(); ++i) pts.push_back({0.5 * (x[i] + 1), 0.5 * w[i]});
  return pts;
}

}  // namespace

const std::vector<QuadraturePoint>& triangle_rule(int degree) {
  static const std::array<std::vector<QuadraturePoint>, 6> rules = {
      make_rule(1), make_rule(2), make_rule(3), make_rule(4), make_rule(5), make_rule(6)};
  if (degree < 1 || degree > 6) make_rule(degree);  // throws with the message
  return rules[degree - 1];
}

const std::vector<LinePoint>& line_rule(int points) {
  static const std::array<std::vector<LinePoint>, 5> rules = {make_line(1), make_line(2), make_line(3),
                                                               make_line(4), make_line(5)};
  if (points < 1 || points > 5) make_line(points);
  return rules[points - 1];
}

}  // namespace valvefsi::fem
