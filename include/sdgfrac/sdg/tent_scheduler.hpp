#pragma once
// Advancing the front from the flat front t = 0 to the flat front t = end_time
// (docs/design.md, "Spacetime DG"): tents are pitched in one deterministic order (tent_pitcher.hpp)
// and handed to a solve callback, on one or more threads, along the tent
// dependency graph. The sequence of tents (ids, vertices, times) depends only
// on the mesh, wave speed, safety, end time and flat times, never on the
// thread count; the scheduler only changes which independent tents run at once.
//
// Dependency graph: a tent on V reads and rewrites the front over V's star
// (its triangles). Tent j must come after tent i < j when their stars share a
// triangle (V_i == V_j or V_i, V_j neighbours): j then reads what i wrote, or
// i read a time or field that j changes. Per triangle the tents touching it
// form a chain, so tent j depends exactly on the last earlier tent touching
// each triangle of its star. Tents whose stars share no triangle are
// independent and may run at once.
#include <cstdint>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/tent.hpp"

namespace sdgfrac::sdg {

/// With threads > 1, at most this many tents are pitched and not yet solved
/// (the scheduler's ring): tent j is handed out only after every tent
/// i <= j - tent_window has completed. Memory does not grow with the
/// simulated time.
inline constexpr std::int64_t tent_window = 1024;

struct PitchOptions {
  double wave_speed;               ///< c_d, the fastest characteristic speed [m/s]
  double safety = 0.9;             ///< |grad tau| <= safety / c, in (0, 1]
  double end_time;                 ///< [s]
  std::vector<double> flat_times;  ///< requested flat fronts (snapshots), ascending, in [start_time, end_time)
  int threads = 1;                 ///< worker threads for solve(); 1 = everything on the calling thread
  double start_time = 0.0;         ///< the flat front the run starts from [s] (a quasi-static start)
};

class TentSolveCallback {
 public:
  virtual ~TentSolveCallback() = default;
  /// Solves one tent. May run concurrently with solve() of independent tents
  /// (stars without a common triangle); every tent it depends on has
  /// completed before, and its writes are visible. The reference is valid
  /// only during the call.
  virtual void solve(const Tent& tent) = 0;
  /// Called once for each flat_time and once for end_time, when every vertex
  /// of the front stands exactly at t and every tent below was solved; from
  /// one thread, with no solve() running. keep_going() is polled right
  /// after it, so a stop asked for here ends the run on this flat front.
  virtual void flat_front(double t) {}
  /// Polled between batches of tents (from the calling thread, possibly
  /// while solve() runs on workers); false stops the run after the tents
  /// already handed out have completed.
  virtual bool keep_going() { return true; }
  /// About every 0.5 s of wall time and once at the end (from the calling
  /// thread, possibly while solve() runs on workers): the lowest time of the
  /// pitched front and the number of solved tents.
  virtual void progress(double min_front_time, std::int64_t tents_done) {}
};

struct PitchStatistics {
  std::int64_t tents = 0, tetrahedra = 0;  ///< solved tents and their tetrahedra (one per star triangle)
  double wall_seconds = 0;
};

/// Advances the flat front t = 0 to the flat front t = end_time over `mesh`,
/// calling `callback` on every tent. Throws sdgfrac::InputError for invalid
/// options (source "pitch options"); rethrows the first exception a callback
/// throws, after the other threads have stopped.
PitchStatistics advance_front(const mesh::Mesh& mesh, const PitchOptions& options, TentSolveCallback& callback);

}  // namespace sdgfrac::sdg
