#pragma once
// Nucleation and propagation after a tent (paper §2.2, Fig. 2; DESIGN §4):
// when vertex V has been pitched to t_top, its stress there gives the
// effective stress s(theta) over all planes (nucleation.hpp); every local
// maximum above s_bar(V) requests a crack along its plane; a request takes
// the best-aligned edge of V (edge-restricted paths) unless a crack edge of V
// already runs that way. The new edge starts with D = 0 and evolves by (6).
//
// Direction: at a vertex on cracks (a tip, a crack's interior or a
// perforation tip) a request may only grow away from them: the edge must make
// an angle below 90 deg with the mean direction from V's crack neighbours to
// V. At a vertex on no crack either way along the line will do. A request is
// satisfied by an existing crack edge of V within `satisfied_angle` of the
// line in the allowed half-plane (no second edge for the same request).
//
// Call check_vertex from the tent solve's post-processing of V's tent (after
// the crack edges of V's star have been advanced). Thread-safe for tents with
// disjoint stars: it only adds edges of V's star.
#include <Eigen/Core>
#include <functional>
#include <mutex>
#include <vector>

#include "sdgfrac/fracture/crack_interface.hpp"
#include "sdgfrac/fracture/nucleation.hpp"
#include "sdgfrac/sdg/front_solution.hpp"
#include "sdgfrac/sdg/tent.hpp"

namespace sdgfrac::fracture {

struct GrowthOptions {
  double satisfied_angle = 0.5235987755982988;  ///< pi/6: an existing crack edge this close serves the request
  double max_misalignment = 1.5707963267948966; ///< edges further off than this are never taken
  int samples = 360;                            ///< planes sampled by effective_stress_maxima
};

/// One crack edge made by a request (the result records misalignment angles).
struct GrowthEvent {
  int vertex = -1;
  int edge = -1;
  double time = 0;
  double crack_angle = 0;       ///< requested line [rad]
  double misalignment = 0;      ///< angle between the edge and the request [rad]
  double effective_stress = 0;  ///< s at the maximum [Pa]
  bool at_tip = false;          ///< V was on a crack (propagation) rather than on none (nucleation)
};

class CrackGrowth {
 public:
  /// Front time of a vertex (to start the new edge's points on the front).
  using FrontTime = std::function<double(int vertex)>;

  CrackGrowth(CrackInterface& cracks, GrowthOptions options = {});

  /// After V's tent to t_top: `stress` is sigma at V there (the engine's
  /// choice of average over V's star). Returns the edges made (often none).
  std::vector<GrowthEvent> check_vertex(int vertex, double t_top, const Eigen::Matrix2d& stress,
                                        const FrontTime& front_time);

  /// check_vertex for a solved tent: V = tent.vertex at tent.t_top, the
  /// stress at V from the front over its star (vertex_stress), the far ends'
  /// times from tent.neighbour_times. The one call a per-tent hook of the SDG
  /// run needs.
  std::vector<GrowthEvent> check_tent(const sdg::Tent& tent, const sdg::FrontSolution& front);

  /// Every edge made so far, in the order made (deterministic for one thread;
  /// with threads sort by (time, edge) before use).
  std::vector<GrowthEvent> events() const;

 private:
  CrackInterface* cracks_;
  GrowthOptions options_;
  mutable std::mutex mutex_;  // guards events_ only
  std::vector<GrowthEvent> events_;
};

/// Stress at vertex V on the current front: the traces of V's star triangles
/// at V (discontinuous in DG), averaged with the triangles' areas as weights.
Eigen::Matrix2d vertex_stress(const mesh::Mesh& mesh, const sdg::FrontSolution& front, int vertex);

/// Mean unit direction from V's crack neighbours to V (the way a crack at V
/// can grow), or nullopt when V is on no crack edge.
std::optional<Eigen::Vector2d> growth_direction(const CrackInterface& cracks, int vertex);

}  // namespace sdgfrac::fracture
