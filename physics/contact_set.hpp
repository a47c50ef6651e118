#pragma once
// Contact as inequality constraints of the monolithic Newton step: every candidate pair (a
// contact point of a body, a segment of a wall or of another body's outline) gives
//
//   g(x) = gap(p(x), a(x), b(x)) − g_min ≥ 0,   λ ≥ 0,   λ g = 0,
//
// with λ the contact force [N per metre of depth] along the segment's normal. g_min is the
// fluid gap kept open so the mesh stays valid; the contact is "closed" at g = 0. The rows
// go into fem::InequalityConstraints beside the opening stops, and the Newton solver
// relinearises them at every iterate (fem/newton.hpp), so at convergence the gaps, the
// complementarity and the balance F = Gᵀλ hold exactly, not to a penalty's tolerance. The
// gaps' curvature under the forces, λ ∇²g, goes into the Newton matrix too (`attach`), so
// that the convergence stays quadratic under the large forces of an impact.
//
// The candidate pairs are chosen once per step, from the positions at its start: a point
// within `search_distance` of a segment it faces (on the segment's fluid side). A pair left out cannot close within a
// step that moves no point by more than (search_distance − g_min)/2; the caller checks
// that (`moved_beyond_search`) and cuts the step otherwise.

#include "fem/newton.hpp"
#include "physics/contact_surface.hpp"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace valvefsi::physics {

// Impacts. With e = 0 (the default) they are inelastic: the constraint is on positions, so
// the step that closes a gap ends the approach, and the next step starts at rest on the
// contact. With a coefficient of restitution e > 0, the step after an impact (a pair closed
// at level n that was open at n−1) requires g ≥ e |ġ⁻| Δt instead of g ≥ 0, with ġ⁻ the
// pair's gap rate in the step before the impact: the point must leave at e times its approach
// speed (Newton's impact law in the BDF1 velocity), unless the loads drive it away faster.
struct ContactSettings {
  double min_gap = 1e-4;          // g_min [m]
  double search_distance = 2e-3;  // candidate pairs within this distance at the step's start [m]
  double gap_tolerance = 1e-10;   // Newton converges only with every g ≥ −this [m]
  double restitution = 0;         // e in [0, 1]
};

// One candidate pair after a solve.
struct ContactState {
  int surface = 0, point = 0;   // which body and which of its contact points
  int wall = -1, body = -1;     // the obstacle: a wall polyline, or another surface
  int segment = 0;              // its segment
  double gap = 0;               // distance − g_min [m]
  double force = 0;             // λ [N/m]
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the contact point
  Eigen::Vector2d normal = Eigen::Vector2d::Zero();    // ∂distance/∂p: the direction λ pushes p
};

class ContactSet {
 public:
  explicit ContactSet(ContactSettings s) : s_(s) {}
  // A fixed wall: an open polyline with the fluid on its left.
  void add_wall(std::vector<Eigen::Vector2d> polyline) { walls_.push_back(std::move(polyline)); }
  // A moving body: its contact points touch the walls and the other bodies' outlines.
  void add_surface(const ContactSurface* s) { surfaces_.push_back(s); }

  // Chooses the candidate pairs at x (the start of a step of size dt; dt is needed only
  // for restitution).
  void select_candidates(const Eigen::VectorXd& x, double dt = 0);
  // Records the gaps of the accepted step (for restitution), with its forces from c, and
  // returns the candidates' states (as `states`).
  std::vector<ContactState> accept_step(const Eigen::VectorXd& x, const fem::InequalityConstraints& c, double dt);
  int candidates() const { return static_cast<int>(pairs_.size()); }

  // Appends one row per candidate to c and installs the relinearisation (c must not have
  // one already). c.gap_tolerance becomes settings().gap_tolerance.
  void attach(fem::InequalityConstraints& c) const;

  // The candidates at x with the forces of a solved c (attached before the solve); with an
  // empty c, the gaps alone (forces 0).
  std::vector<ContactState> states(const Eigen::VectorXd& x, const fem::InequalityConstraints& c) const;
  // True when some contact point moved more than (search_distance − g_min)/2 from where it
  // was at select_candidates: a pair may have been missed, so the step must be cut.
  bool moved_beyond_search(const Eigen::VectorXd& x) const;

  const ContactSettings& settings() const { return s_; }
  // The pairs' gap history (restitution's memory of the accepted steps), as numbers, for a
  // checkpoint; set_memory throws std::invalid_argument on a malformed list.
  std::vector<double> memory() const;
  void set_memory(const std::vector<double>& m);

 private:
  struct Pair {
    int surface, point, wall, body, segment;
    double bound = 0;  // g ≥ bound: 0, or the restitution's departure after an impact [m]
    auto key() const { return std::array<int, 5>{surface, point, wall, body, segment}; }
  };
  // A pair's gaps at the last two accepted levels and its gap rate before them.
  struct GapHistory {
    double gap = 0, gap_before = 0, rate_before = 0;
    bool closed = false, closed_before = false, has_before = false;
  };
  struct Evaluated {
    double gap;
    std::vector<std::pair<int, double>> row;
    Eigen::Vector2d position, normal;
  };
  // The obstacle segment's ends of pair p.
  std::pair<SurfacePoint, SurfacePoint> segment_of(const Pair& p,
                                                   const std::vector<std::vector<SurfacePoint>>& outlines) const;
  Evaluated evaluate(const Pair& p, const std::vector<std::vector<SurfacePoint>>& points,
                     const std::vector<std::vector<SurfacePoint>>& outlines) const;
  // λ ∇²g of one pair, through add (see fem::InequalityConstraints::curvature), restricted to
  // the unknowns of its row `row` (a caller may have taken some out, a held leaflet's angle).
  void add_curvature(const Pair& p, double lambda, const std::vector<std::pair<int, double>>& row,
                     const std::vector<std::vector<SurfacePoint>>& points,
                     const std::vector<std::vector<SurfacePoint>>& outlines,
                     const std::function<void(int, int, double)>& add) const;
  void gather(const Eigen::VectorXd& x, std::vector<std::vector<SurfacePoint>>& points,
              std::vector<std::vector<SurfacePoint>>& outlines) const;

  ContactSettings s_;
  std::vector<std::vector<Eigen::Vector2d>> walls_;
  std::vector<const ContactSurface*> surfaces_;
  std::vector<Pair> pairs_;
  std::vector<std::vector<Eigen::Vector2d>> start_points_;
  std::map<std::array<int, 5>, GapHistory> history_;
};

}  // namespace valvefsi::physics
