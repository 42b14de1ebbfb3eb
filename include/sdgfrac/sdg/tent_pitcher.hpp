#pragma once
// Causal tent pitching (docs/design.md, "Spacetime DG"; docs/tent-pitching.md has the argument).
//
// Order: always pitch the lowest vertex of the whole front (ties broken by the
// smaller vertex index). It is a local minimum of tau, and the order is a
// pure function of the front, so the tent sequence is deterministic.
//
// Height: V is raised to the largest t_new such that every triangle K of its
// star, with V at t_new and the neighbours fixed, satisfies
//   (C) causality:  |grad tau|_K <= s = safety / c        (a quadratic in t_new)
//   (P) progress:   t_new <= max(tau(A), tau(B)) + gamma s h_V,K
// where (V, A, B) = K and h_V,K is the height of K over the edge AB. (P) is
// the "no neighbour gets locked" rule: it keeps the invariant that raising the
// lowest vertex of any triangle to its middle vertex gives a slope <= gamma s,
// which guarantees that every local minimum can always be raised by a
// positive amount, on any triangulation (obtuse triangles included).
// t_new is further capped by the next flat-front time (snapshots, end time).
#include <array>
#include <cstdint>
#include <queue>
#include <utility>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/front.hpp"
#include "sdgfrac/sdg/tent.hpp"
#include "sdgfrac/sdg/tent_scheduler.hpp"

namespace sdgfrac::sdg {

/// The star of a vertex, counter-clockwise (the order and fields of `Tent`).
struct VertexStar {
  std::vector<int> neighbours;
  std::vector<int> triangles;
  std::vector<int> edges;                          ///< edges[k] = (V, neighbours[k])
  std::vector<std::array<int, 2>> edge_triangles;  ///< star indices left / right of V -> neighbours[k], -1 outside
  std::vector<int> vertex_slot;                    ///< local index of V in each triangle
  bool closed = true;                              ///< interior vertex: a full ring
};

/// Builds the counter-clockwise star of vertex v from the mesh adjacency.
VertexStar vertex_star(const mesh::Mesh& mesh, int v);

/// gamma of the progress constraint (P); in (0, 1). Larger: taller tents in
/// flat regions; smaller: a larger guaranteed step after ties.
inline constexpr double default_progress_factor = 0.75;

/// The height bound of vertex v (before caps): min over its star of the
/// causal limit (C) and the progress limit (P) above, for slope s.
double pitch_limit(const Front& front, const VertexStar& star, int v, double slope, double progress_factor);

/// Checks PitchOptions; throws InputError (source "pitch options").
void validate(const PitchOptions& options);

class TentPitcher {
 public:
  enum class Step { tent, flat_front, finished };

  /// A flat front at t = options.start_time over `mesh` (kept by reference). Validates `options`.
  TentPitcher(const mesh::Mesh& mesh, const PitchOptions& options, double progress_factor = default_progress_factor);

  /// Step::tent: pitched the next tent into `tent` (reusing its storage) and
  /// raised its vertex on the front. Step::flat_front: the whole front stands
  /// exactly at flat_time() (a requested flat time or the end time); the
  /// next call continues above it. Step::finished: the flat front at the end
  /// time was reported; nothing more.
  Step next(Tent& tent);

  double flat_time() const { return flat_time_; }
  const Front& front() const { return front_; }
  const VertexStar& star(int v) const { return stars_[v]; }
  /// The lowest time of the front.
  double min_time() const { return queue_.empty() ? front_.min_time() : queue_.top().first; }
  std::int64_t tents_pitched() const { return tents_; }
  double slope() const { return slope_; }
  double progress_factor() const { return progress_factor_; }

 private:
  using Entry = std::pair<double, int>;  // (tau, vertex): lowest first, ties by index
  Front front_;
  std::vector<VertexStar> stars_;
  std::vector<int> isolated_;  // vertices of no triangle: never pitched, set to each flat time
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue_;
  std::vector<double> caps_;  // flat times then end time, strictly ascending
  std::size_t cap_index_ = 0;
  double slope_, progress_factor_;
  double flat_time_ = 0.0;
  std::int64_t tents_ = 0;
  bool finished_ = false;
};

}  // namespace sdgfrac::sdg
