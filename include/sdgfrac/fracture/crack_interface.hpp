#pragma once
// The crack interfaces of one realisation: the crack set (which mesh edges
// are cracks, when they were made, how they connect; crack_set.hpp) and the
// interface state on them (points, targets, update after a tent;
// crack_interface_state.hpp), held together because a new crack needs both.
//
//   CrackInterface cracks(mesh, spec.damage, spec.loading, strength);
//   CrackEdgeModel targets(cracks.state());   // the tent kernel's edge hook
//   CrackGrowth growth(cracks);               // makes new cracks: add_crack
//   ... run ...
//   cracks.network();                         // the crack network of the result
//
// Threads: add_crack may run from concurrent tents (on edges of their own
// stars); see the two parts' file comments.
#include <vector>

#include "sdgfrac/fracture/crack_interface_state.hpp"
#include "sdgfrac/fracture/crack_network.hpp"
#include "sdgfrac/fracture/crack_set.hpp"

namespace sdgfrac::fracture {

class CrackInterface {
 public:
  /// Perforation edges of the mesh become cracks with D = 1 at time 0, in
  /// stick contact (the initial state is the closed in-situ state).
  /// `vertex_strength` is s_bar per vertex (strength.hpp). Throws InputError
  /// for an invalid damage model, std::invalid_argument for sizes.
  CrackInterface(const mesh::Mesh& mesh, const DamageModel& model, const sdg::Loading& loading,
                 std::vector<double> vertex_strength, int points_per_edge = 3)
      : set_(mesh, loading.pressure_in_new_cracks),
        state_(set_, model, loading, std::move(vertex_strength), points_per_edge) {}
  CrackInterface(const CrackInterface&) = delete;
  CrackInterface& operator=(const CrackInterface&) = delete;

  const mesh::Mesh& mesh() const { return set_.mesh(); }
  const CrackSet& crack_set() const { return set_; }
  const InterfaceState& state() const { return state_; }
  InterfaceState& state() { return state_; }

  /// Makes an interior edge a new crack (D = 0, zero jump), created at the
  /// earlier of its vertices' front times. Its points start on the front:
  /// (1 - xi) tau(vertices[0]) + xi tau(vertices[1]).
  /// Throws std::invalid_argument if the edge is not interior or already a crack.
  void add_crack(int edge, double tau_vertex0, double tau_vertex1);

  /// The crack network for the result (docs/design.md, "Metrics"): edges, mean D, mean normal
  /// jump, perforation index of perforation edges (-1 otherwise; crack_metrics.hpp's
  /// assign_perforations fills the rest).
  CrackNetwork network() const;

 private:
  CrackSet set_;
  InterfaceState state_;  // reads set_
};

}  // namespace sdgfrac::fracture
