#pragma once
// The discretisations made at remesh-lattice points, kept by point. A periodic run comes back
// to the same points every cycle (the TU/e case: 21 points, 19 of them six times in three
// cycles), and a discretisation made there (its mesh, its matrix pattern, the factorized
// mesh-motion operator and its unit motions) is the same every time: made again it cost 0.1 s
// of a 0.2 s remesh. The most recently used are kept within a memory budget; the meshes alone
// (what Gmsh took 40 % of a remesh to make) are kept for every point.
//
// A kept discretisation behaves as a new one would: what it holds depends on its mesh alone,
// and what a step sets (the time levels, the boundary data, the mesh's pose) is set again at
// every step. So a restarted run, which makes them anew, repeats the uninterrupted one exactly.

#include <cstddef>
#include <functional>
#include <list>
#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace valvefsi::solver {

template <class Discretisation, class Mesh>
class LatticeDiscretisations {
 public:
  using Point = std::vector<double>;
  explicit LatticeDiscretisations(std::size_t budget_bytes) : budget_(budget_bytes) {}

  // The mesh made at `point`, by make() the first time.
  const Mesh& mesh(const Point& point, const std::function<Mesh()>& make) {
    auto it = meshes_.find(point);
    if (it == meshes_.end()) it = meshes_.emplace(point, make()).first;
    return it->second;
  }
  // The discretisation at `point`, by make() when none is kept; `in_use` (the one the run is
  // on) is never evicted.
  std::shared_ptr<Discretisation> get(const Point& point, const std::function<std::shared_ptr<Discretisation>()>& make,
                                      const Discretisation* in_use) {
    for (auto it = kept_.begin(); it != kept_.end(); ++it)
      if (it->first == point) {
        kept_.splice(kept_.begin(), kept_, it);  // most recently used first
        ++reused_;
        return kept_.front().second;
      }
    auto made = make();
    kept_.emplace_front(point, made);
    bytes_ += made->memory_bytes();
    // Evict the least recently used, never the new one nor the one in use.
    for (auto it = std::prev(kept_.end()); bytes_ > budget_ && it != kept_.begin();) {
      auto victim = it--;
      if (victim->second.get() == in_use) continue;
      bytes_ -= victim->second->memory_bytes();
      kept_.erase(victim);
    }
    return made;
  }
  int reused() const { return reused_; }
  int kept() const { return static_cast<int>(kept_.size()); }

 private:
  std::size_t budget_, bytes_ = 0;
  int reused_ = 0;
  std::map<Point, Mesh> meshes_;
  std::list<std::pair<Point, std::shared_ptr<Discretisation>>> kept_;
};

}  // namespace valvefsi::solver
