#include "physics/contact_set.hpp"

#include "physics/contact_gap.hpp"

#include <map>
#include <stdexcept>

namespace valvefsi::physics {

void ContactSet::gather(const Eigen::VectorXd& x, std::vector<std::vector<SurfacePoint>>& points,
                        std::vector<std::vector<SurfacePoint>>& outlines) const {
  points.clear(), outlines.clear();
  for (const auto* s : surfaces_) {
    points.push_back(s->contact_points(x));
    outlines.push_back(s->outline(x));
  }
}

std::pair<SurfacePoint, SurfacePoint> ContactSet::segment_of(const Pair& p,
                                                          const std::vector<std::vector<SurfacePoint>>& outlines) const {
  if (p.wall >= 0) {  // fixed: no derivatives
    SurfacePoint A, B;
    A.x = walls_[p.wall][p.segment], B.x = walls_[p.wall][p.segment + 1];
    return {A, B};
  }
  const auto& o = outlines[p.body];
  return {o[p.segment], o[(p.segment + 1) % o.size()]};
}

ContactSet::Evaluated ContactSet::evaluate(const Pair& p, const std::vector<std::vector<SurfacePoint>>& points,
                                           const std::vector<std::vector<SurfacePoint>>& outlines) const {
  const SurfacePoint& P = points[p.surface][p.point];
  const auto [A, B] = segment_of(p, outlines);
  const PointSegmentGap g = point_segment_gap(P.x, A.x, B.x);
  std::map<int, double> row;
  for (const auto& [k, v] : P.d) row[k] += g.d_point.dot(v);
  for (const auto& [k, v] : A.d) row[k] += g.d_a.dot(v);
  for (const auto& [k, v] : B.d) row[k] += g.d_b.dot(v);
  Evaluated e;
  e.gap = g.gap - s_.min_gap - p.bound;
  e.row.assign(row.begin(), row.end());
  e.position = P.x;
  e.normal = g.d_point;
  return e;
}

void ContactSet::add_curvature(const Pair& p, double lambda, const std::vector<std::pair<int, double>>& row,
                               const std::vector<std::vector<SurfacePoint>>& points,
                               const std::vector<std::vector<SurfacePoint>>& outlines,
                               const std::function<void(int, int, double)>& add) const {
  const SurfacePoint& P = points[p.surface][p.point];
  const auto [A, B] = segment_of(p, outlines);
  auto in_row = [&row](int k) {
    for (const auto& [c, v] : row)
      if (c == k) return true;
    return false;
  };
  const PointSegmentGap g = point_segment_gap(P.x, A.x, B.x);
  // Every body point moves by rotations: each unknown it depends on turns one vector of it
  // (a leaflet about its hinge, a beam segment about its joint), so ∂²x/∂q_k² = R₉₀ ∂x/∂q_k
  // and the mixed second derivatives vanish (physics/contact_surface.hpp).
  auto rotational = [&](const SurfacePoint& X, const Eigen::Vector2d& dg) {
    for (const auto& [k, v] : X.d)
      if (in_row(k)) add(k, k, lambda * dg.dot(Eigen::Vector2d(-v.y(), v.x())));
  };
  rotational(P, g.d_point), rotational(A, g.d_a), rotational(B, g.d_b);
  // Beyond the segment's ends the gap is the distance to an end v, curved in the point:
  // ∇²_p |p − v| = (I − n nᵀ) / |p − v|. (Inside, the distance to the line is linear in p;
  // the terms in a moving segment's ends are left out.)
  const Eigen::Vector2d e = B.x - A.x;
  const double t = (P.x - A.x).dot(e) / e.squaredNorm();
  if (t < 0 || t > 1) {
    const Eigen::Vector2d v = t < 0 ? A.x : B.x;
    const double r = (P.x - v).norm();
    if (r > 0) {
      const Eigen::Vector2d n = (P.x - v) / r;
      const Eigen::Matrix2d M = (Eigen::Matrix2d::Identity() - n * n.transpose()) / r;
      for (const auto& [k, vk] : P.d)
        for (const auto& [l, vl] : P.d)
          if (in_row(k) && in_row(l)) add(k, l, lambda * vk.dot(M * vl));
    }
  }
}

void ContactSet::select_candidates(const Eigen::VectorXd& x, double dt) {
  std::vector<std::vector<SurfacePoint>> points, outlines;
  gather(x, points, outlines);
  pairs_.clear();
  start_points_.clear();
  for (int s = 0; s < int(surfaces_.size()); ++s) {
    start_points_.emplace_back();
    for (int k = 0; k < int(points[s].size()); ++k) {
      const Eigen::Vector2d& p = points[s][k].x;
      start_points_.back().push_back(p);
      // Only segments the point faces: behind a segment's line (the far face of a thin
      // leaflet, say) the signed distance is negative without any penetration.
      struct Candidate {
        Pair pair;
        Eigen::Vector2d a, b;
        bool interior;  // p projects inside the segment (else its gap is the distance to an end)
      };
      std::vector<Candidate> found;
      auto consider = [&](const Pair& pr, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        const double d = point_segment_gap(p, a, b).gap;
        if (!(d >= 0 && d < s_.search_distance)) return;
        // Beyond the segment's ends the gap is the (unsigned) distance to an end, so d ≥ 0
        // says nothing about the side. A point behind the line that projects past an end (the
        // tip of one leaflet beside the far face of the other) would, once its projection
        // moves inside the segment, jump to the signed distance −d: a phantom penetration
        // of the leaflet's thickness. Its end is found through the neighbouring segment,
        // whose line it faces (outside a convex corner a point faces at least one of the two).
        const Eigen::Vector2d e = b - a, w = p - a;
        if (e.x() * w.y() - e.y() * w.x() < 0) return;
        const double t = w.dot(e) / e.squaredNorm();
        found.push_back({pr, a, b, t >= 0 && t <= 1});
      };
      for (int w = 0; w < int(walls_.size()); ++w)
        for (int j = 0; j + 1 < int(walls_[w].size()); ++j) consider({s, k, w, -1, j, 0.0}, walls_[w][j], walls_[w][j + 1]);
      for (int b = 0; b < int(surfaces_.size()); ++b) {
        if (b == s) continue;
        const auto& o = outlines[b];
        for (int j = 0; j < int(o.size()); ++j) consider({s, k, -1, b, j, 0.0}, o[j].x, o[(j + 1) % o.size()].x);
      }
      // A gap to a segment's end is the distance to a vertex, and every segment through that
      // vertex gives the same one: duplicated rows make the contact problem degenerate
      // (a Newton step that cycles between equivalent force splits). Keep one per vertex;
      // none where the point also faces a segment through that vertex from inside (that gap
      // is the smaller); and between two bodies, the corner–corner distance from the body
      // of lower index only (the other body's point would give it again).
      std::vector<Eigen::Vector2d> vertices;
      for (const Candidate& c : found) {
        if (c.interior) {
          pairs_.push_back(c.pair);
          continue;
        }
        if (c.pair.body >= 0 && c.pair.body < s) continue;
        const Eigen::Vector2d v = (p - c.a).dot(c.b - c.a) < 0 ? c.a : c.b;  // the nearer end
        const double tol = 1e-12 * std::max(1.0, v.norm());
        bool covered = false;
        for (const Candidate& o : found)
          if (o.interior && ((o.a - v).norm() <= tol || (o.b - v).norm() <= tol)) covered = true;
        for (const auto& u : vertices)
          if ((u - v).norm() <= tol) covered = true;
        if (covered) continue;
        vertices.push_back(v);
        pairs_.push_back(c.pair);
      }
    }
  }
  if (s_.restitution > 0 && dt > 0)
    for (auto& p : pairs_) {
      const auto h = history_.find(p.key());
      if (h == history_.end()) continue;
      const GapHistory& g = h->second;
      const bool impact = g.closed && !g.closed_before && g.has_before && g.rate_before < 0;
      if (impact) p.bound = s_.restitution * -g.rate_before * dt;
    }
}

std::vector<ContactState> ContactSet::accept_step(const Eigen::VectorXd& x, const fem::InequalityConstraints& c,
                                                 double dt) {
  std::map<std::array<int, 5>, GapHistory> next;
  std::vector<ContactState> all = states(x, c);
  for (const ContactState& st : all) {
    const std::array<int, 5> key = {st.surface, st.point, st.wall, st.body, st.segment};
    GapHistory g;
    g.gap = st.gap;
    g.closed = st.force > 0 || st.gap <= s_.gap_tolerance;
    if (const auto old = history_.find(key); old != history_.end()) {
      g.gap_before = old->second.gap, g.closed_before = old->second.closed, g.has_before = true;
      g.rate_before = (old->second.gap - old->second.gap_before) / dt;
      if (!old->second.has_before) g.rate_before = 0;
    }
    next[key] = g;
  }
  history_ = std::move(next);
  return all;
}

std::vector<double> ContactSet::memory() const {
  std::vector<double> m;
  for (const auto& [key, g] : history_) {
    for (int k : key) m.push_back(k);
    m.insert(m.end(), {g.gap, g.gap_before, g.rate_before, double(g.closed), double(g.closed_before), double(g.has_before)});
  }
  return m;
}

void ContactSet::set_memory(const std::vector<double>& m) {
  constexpr std::size_t per_pair = 11;
  if (m.size() % per_pair != 0) throw std::invalid_argument("the contact memory is malformed");
  history_.clear();
  for (std::size_t i = 0; i < m.size(); i += per_pair) {
    const std::array<int, 5> key = {int(m[i]), int(m[i + 1]), int(m[i + 2]), int(m[i + 3]), int(m[i + 4])};
    history_[key] = {m[i + 5], m[i + 6], m[i + 7], m[i + 8] != 0, m[i + 9] != 0, m[i + 10] != 0};
  }
}

void ContactSet::attach(fem::InequalityConstraints& c) const {
  if (c.relinearise) throw std::logic_error("ContactSet::attach: the constraints already relinearise");
  const int first = c.size();
  const int m = candidates();
  c.rows.resize(first + m);
  c.b.conservativeResize(first + m);
  c.gap_tolerance = s_.gap_tolerance;
  c.relinearise = [this, first](const Eigen::VectorXd& x, fem::InequalityConstraints& cc) {
    std::vector<std::vector<SurfacePoint>> points, outlines;
    gather(x, points, outlines);
    for (int i = 0; i < int(pairs_.size()); ++i) {
      Evaluated e = evaluate(pairs_[i], points, outlines);
      double gx = 0;
      for (const auto& [k, v] : e.row) gx += v * x[k];
      cc.rows[first + i] = std::move(e.row);
      cc.b[first + i] = gx - e.gap;  // so that G x − b = g(x)
    }
  };
  c.curvature = [this, first](const Eigen::VectorXd& x, const fem::InequalityConstraints& cc,
                              const Eigen::VectorXd& lambda, const std::function<void(int, int, double)>& add) {
    std::vector<std::vector<SurfacePoint>> points, outlines;
    gather(x, points, outlines);
    for (int i = 0; i < int(pairs_.size()); ++i)
      if (const double l = lambda[first + i]; l > 0) add_curvature(pairs_[i], l, cc.rows[first + i], points, outlines, add);
  };
  // The rows stay empty until the solver's first relinearisation, at its first iterate.
}

std::vector<ContactState> ContactSet::states(const Eigen::VectorXd& x, const fem::InequalityConstraints& c) const {
  std::vector<std::vector<SurfacePoint>> points, outlines;
  gather(x, points, outlines);
  std::vector<ContactState> out;
  const int first = c.size() - candidates();
  for (int i = 0; i < candidates(); ++i) {
    const Pair& p = pairs_[i];
    const Evaluated e = evaluate(p, points, outlines);
    ContactState st;
    st.surface = p.surface, st.point = p.point, st.wall = p.wall, st.body = p.body, st.segment = p.segment;
    st.gap = e.gap + p.bound;  // the geometric gap, without a restitution's departure
    st.force = first >= 0 && c.lambda.size() == c.size() ? c.lambda[first + i] : 0.0;
    st.position = e.position;
    st.normal = e.normal;
    out.push_back(st);
  }
  return out;
}

bool ContactSet::moved_beyond_search(const Eigen::VectorXd& x) const {
  // A pair left out was at least search_distance apart; closing it to g_min takes a relative
  // motion of search_distance − g_min, half of it by each side at worst.
  const double limit = 0.5 * (s_.search_distance - s_.min_gap);
  for (int s = 0; s < int(surfaces_.size()); ++s) {
    const auto pts = surfaces_[s]->contact_points(x);
    for (int k = 0; k < int(pts.size()); ++k)
      if ((pts[k].x - start_points_[s][k]).norm() > limit) return true;
  }
  return false;
}

}  // namespace valvefsi::physics
