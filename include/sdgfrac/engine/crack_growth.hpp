#pragma once
// Crack nucleation and propagation during a run (paper §2.2, Fig. 2): after
// each tent, the stress at the pitched vertex V (top of the tent) is tested
// on every plane through V; each local maximum of the effective stress (8)
// above the vertex strength s_bar(V) requests a crack along that plane, and
// the best-aligned mesh edge of V becomes a new crack edge (D = 0, evolving
// by (6)). Edge-restricted paths: no mesh adaptation yet.
//
// Rules (docs/fracture.md):
// - vertices on the outer boundary never nucleate;
// - a vertex with two or more crack edges is inside a crack and does not
//   request more (branching happens at tips, where several maxima exceed s_bar);
// - at a tip (one crack edge) only edges pointing forward (angle < 90 degrees
//   with the direction from the crack into V) qualify;
// - if the edge best aligned with a request is already a crack, the request
//   is already met; a request whose best free edge is misaligned by more
//   than max_misalignment is dropped.
#include <vector>

#include "sdgfrac/fracture/crack_interface.hpp"
#include "sdgfrac/sdg/front_solution.hpp"
#include "sdgfrac/sdg/tent.hpp"

namespace sdgfrac {

class CrackGrowth {
 public:
  CrackGrowth(const mesh::Mesh& mesh, fracture::CrackInterface& cracks, double beta_s,
              double max_misalignment);

  /// The after-tent step (RunSetup::after_tent). Thread-safe for tents with disjoint stars.
  void after_tent(const sdg::Tent& tent, const sdg::FrontSolution& front);

  /// Misalignment [rad] of the edge chosen for each new crack edge (mesh edge index -> angle; NaN otherwise).
  const std::vector<double>& misalignment() const { return misalignment_; }

 private:
  const mesh::Mesh& mesh_;
  fracture::CrackInterface& cracks_;
  double beta_s_;
  double max_misalignment_;
  std::vector<double> misalignment_;  ///< per mesh edge; written only by the tent of one of its ends
};

/// Mean stress at vertex V over the top of V's star (the front after V's tent), as a 2x2 tensor.
Eigen::Matrix2d vertex_stress(const mesh::Mesh& mesh, const sdg::FrontSolution& front, const sdg::Tent& tent);

}  // namespace sdgfrac
