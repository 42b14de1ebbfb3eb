#pragma once
// Nucleation and propagation after a tent (paper §2.2, Fig. 2; docs/design.md, "Fracture"):
// when vertex V has been pitched to t_top, its stress there gives the
// effective stress s(theta) over all planes (nucleation.hpp); every local
// maximum above s_bar(V) requests a crack along its plane; a request takes
// the best-aligned edge of V (edge-restricted paths) unless a crack edge of V
// already runs that way. The new edge starts with D = 0 and evolves by (6).
//
// Direction: at a vertex on cracks (a tip, a crack's interior or a
// perforation tip) a request may only grow forward, the way the crack came:
// the edge must make an angle below 90 deg with the mean direction from the
// far ends of V's first crack edges (those that brought the crack to V, made
// at t_V) to V. Edges V makes later do not turn "forward" (on a kinked path
// the mean over all crack edges would point sideways and let the request
// that made the kink be taken again as a side branch). At a vertex on no
// crack either way along the line will do. A request is satisfied by an
// existing crack edge of V within `satisfied_angle` of the line in the
// allowed half-plane (no second edge for the same request).
//
// Tip speed (docs/fracture.md, "Crack-tip speed limit"): a crack edge V -> W
// made at t (the t_top of V's tent) means the crack runs through VW, its tip
// is at W at t. A crack vertex V was reached at t_V = the earliest time one
// of its crack edges was made (0 for perforations). Growth from a crack
// vertex X by an edge of length L may only be made at t >= t_X + L / c_lim
// (c_lim: the Rayleigh speed in the engine); until then the request is
// deferred and V, still above strength, asks again at its next pitch. X is
// V itself (propagation, at_tip) or, when V is on no crack, the far end W of
// the chosen edge if W is on a crack (a nucleus at V joining a crack at W is
// that crack advancing from W to V, so it obeys the limit and W's forward
// direction too).
//
// What a tent at V reads of other vertices: V's own crack edges, the crack
// edges of its star's triangles, and for each neighbour W the record
// (CrackArrival) that W's own last tent left. Tents at V and at a neighbour
// never run at once, and only W's tents write W's record, so all of this is
// race-free and fixed by the tent order: the same for any thread count. (A
// crack edge W -> Y made since W's last tent, Y not in V's star, is seen at
// W's next tent: a lag of one tent of W.)
//
// Call check_vertex from the tent solve's post-processing of V's tent (after
// the crack edges of V's star have been advanced). Thread-safe for tents
// whose stars share no triangle: it only adds edges of V's star and writes
// V's record and the making times of V's new edges.
#include <Eigen/Core>
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "sdgfrac/fracture/crack_interface.hpp"
#include "sdgfrac/fracture/nucleation.hpp"
#include "sdgfrac/sdg/front_solution.hpp"
#include "sdgfrac/sdg/tent.hpp"

namespace sdgfrac::fracture {

struct GrowthOptions {
  double satisfied_angle = 0.5235987755982988;   ///< pi/6: an existing crack edge this close serves the request
  double max_misalignment = 1.5707963267948966;  ///< edges further off than this are never taken
  int samples = 360;                             ///< planes sampled by effective_stress_maxima
  /// c_lim [m/s]: fastest advance of a crack tip (see above); infinity = no
  /// limit. The engine passes nucleation.max_tip_speed, by default c_R.
  double max_tip_speed = std::numeric_limits<double>::infinity();
  /// false: vertices on the outer boundary (the far field) never request;
  /// their crack records are still kept.
  bool requests_on_outer_boundary = true;
};

/// What V's own last tent knew of the crack at V.
struct CrackArrival {
  double time = std::numeric_limits<double>::infinity();  ///< t_V: earliest making of V's crack edges; inf: none
  std::optional<Eigen::Vector2d> forward;                 ///< the way the crack came to V (unit), none if both ways
};

class CrackGrowth {
 public:
  /// Front time of a vertex (to start the new edge's points on the front).
  using FrontTime = std::function<double(int vertex)>;

  /// Throws std::invalid_argument for a tip-speed limit that is not positive.
  CrackGrowth(CrackInterface& cracks, GrowthOptions options = {});

  /// After V's tent to t_top: `stress` is sigma at V there (the engine's
  /// choice of average over V's star). Returns the edges made (often none).
  /// `tent` is recorded in the events.
  std::vector<GrowthEvent> check_vertex(int vertex, double t_top, const Eigen::Matrix2d& stress,
                                        const FrontTime& front_time, std::int64_t tent = -1);

  /// check_vertex for a solved tent: V = tent.vertex at tent.t_top, the
  /// stress at V from the front over its star (vertex_stress), the far ends'
  /// times from tent.neighbour_times. The one call a per-tent hook of the SDG
  /// run needs.
  std::vector<GrowthEvent> check_tent(const sdg::Tent& tent, const sdg::FrontSolution& front);
  /// Whether check_vertex with this stress at V would request an edge it
  /// does not yet have (served requests and edges misaligned beyond
  /// max_misalignment do not count; a request the tip-speed limit would
  /// defer does). Changes nothing: the quiet-stretch jump's prediction of
  /// the next growth (engine/quiet_jump.hpp). Call between tents only.
  bool would_grow(int vertex, const Eigen::Matrix2d& stress) const;

  /// Every edge made so far, sorted by (time, edge): the same for any thread count.
  std::vector<GrowthEvent> events() const;

  /// Requests at crack vertices held back by the tip-speed limit so far
  /// (counted per check: a request deferred at three pitches counts three).
  std::int64_t deferred() const { return deferred_.load(); }

  /// V's record as its last check left it (initially: perforations reached at 0).
  const CrackArrival& arrival(int vertex) const { return arrival_.at(static_cast<std::size_t>(vertex)); }
  /// When a crack edge was made (t_top of the tent that made it; its
  /// creation time for an initial crack).
  double made_at(int edge) const;

  /// The record of a run on another mesh carried over (crack_transfer.hpp),
  /// in this mesh's numbers: making times per crack edge made by growth,
  /// the vertices' records, the events and the deferred count. Call on flat
  /// fronts only, after the crack edges have been restored.
  void restore(const std::vector<std::pair<int, double>>& made_at,
               const std::vector<std::pair<int, CrackArrival>>& arrivals, std::vector<GrowthEvent> events,
               std::int64_t deferred);

 private:
  const CrackSet& set() const { return cracks_->crack_set(); }
  /// The edge a request at V would take, and the crack vertex it extends
  /// (from = -1: a nucleus on no crack) with the time the crack got there;
  /// nullopt when a crack edge of V serves the request or no edge may take it.
  struct RequestPlan {
    EdgeChoice choice;
    int from = -1;
    double t_from = 0.0;
  };
  /// The crack requests at V under `stress` (none on the outer boundary unless asked for).
  std::vector<EffectiveStressMaximum> requests_at(int vertex, const Eigen::Matrix2d& stress) const;
  std::optional<RequestPlan> plan_request(int vertex, const EffectiveStressMaximum& request,
                                          const CrackArrival& here) const;
  CrackArrival arrival_from_edges(int vertex) const;
  /// When the crack reached W, as a tent at neighbour V may know it: W's
  /// record, or a crack edge of W in V's star.
  double arrival_seen_from(int vertex, int w) const;
  CrackInterface* cracks_;
  GrowthOptions options_;
  std::vector<double> made_at_;        // per edge: t_top of the tent that made it (created for initial cracks)
  std::vector<CrackArrival> arrival_;  // per vertex; written only by the vertex's own checks
  std::atomic<std::int64_t> deferred_{0};
  mutable std::mutex mutex_;  // guards events_ only
  std::vector<GrowthEvent> events_;
};

/// Stress at vertex V on the current front: the traces of V's star triangles
/// at V (discontinuous in DG), averaged with the triangles' areas as weights.
Eigen::Matrix2d vertex_stress(const mesh::Mesh& mesh, const sdg::FrontSolution& front, int vertex);

/// Mean unit direction from all of V's crack neighbours to V, or nullopt
/// when V is on no crack edge or the directions cancel. (CrackGrowth uses
/// the arrival direction instead, CrackArrival::forward: on a kinked path
/// this mean points sideways.)
std::optional<Eigen::Vector2d> growth_direction(const CrackSet& cracks, int vertex);

/// Rayleigh wave speed over shear wave speed, c_R / c_s, for Poisson ratio
/// nu in (-1, 0.5): the root in (0, 1) of the Rayleigh equation
/// (2 - x^2)^2 = 4 sqrt(1 - x^2) sqrt(1 - k^2 x^2), k^2 = (c_s/c_d)^2 =
/// (1 - 2 nu) / (2 (1 - nu)), by bisection of its rationalised cubic in x^2.
/// Throws std::invalid_argument outside that range.
double rayleigh_speed_ratio(double poisson_ratio);

/// c_R of an isotropic material [m/s]: the limiting speed of a mode I crack.
double rayleigh_speed(const sdg::Material& material);

}  // namespace sdgfrac::fracture
