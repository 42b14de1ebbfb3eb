#pragma once
// What the fracture layer reports of a run: the crack network at the end,
// the crack edges made during it, and the network metrics computed from
// them (crack_metrics.hpp; definitions in docs/fracture.md, "Crack-network
// metrics"). The engine's Metrics extends NetworkMetrics.
#include <array>
#include <cstdint>
#include <vector>

#include "sdgfrac/common/not_computed.hpp"

namespace sdgfrac::fracture {

/// Per-perforation metrics (docs/design.md, "Metrics").
struct PerforationMetrics {
  int index = 0;
  bool active = false;
  double fracture_length = 0.0;           ///< fully damaged (D >= 0.99) length connected to the tip [m]
  double radial_reach = 0.0;              ///< farthest crack point from the wellbore centre minus radius [m]
  double activation_time = not_computed;  ///< time the growth reached L_act [s]
};

/// The metrics of the crack network (network_metrics, activation_from_damage_times).
struct NetworkMetrics {
  int active_perforations = 0;
  int crack_count = 0;
  int microcracks = 0;
  int branching_events = 0;
  double fracture_length = 0.0;              ///< total length of edges with D >= 0.99 [m]
  double damage_weighted_length = 0.0;       ///< sum of D * length over crack edges [m]
  double radial_reach = 0.0;                 ///< [m]
  double breakdown_pressure = not_computed;  ///< p(t) at the first activation [Pa]
  std::vector<PerforationMetrics> perforations;
};

/// The crack network at the end of the run: crack edges of the space mesh.
struct CrackNetwork {
  std::vector<std::array<int, 2>> edges;  ///< vertex pairs
  std::vector<double> damage;             ///< mean D over the edge's quadrature points
  std::vector<double> opening;            ///< mean normal displacement jump [m]
  std::vector<int> perforation;           ///< perforation the edge connects to, -1 for microcracks
  /// Time the edge's mean D first reached fully_damaged (0.99) [s], +inf if
  /// never (0 for perforations); may be empty for hand-built networks.
  std::vector<double> damaged_at;
};

/// One crack edge made during the run (paper §2.2, Fig. 2; crack_growth.hpp):
/// a request of s(theta) > s_bar at the pitched vertex took this mesh edge.
struct GrowthEvent {
  int vertex = -1;              ///< the pitched vertex V that requested the crack
  int edge = -1;                ///< the mesh edge made a crack (V -> far end)
  double time = 0;              ///< t_top of V's tent [s]
  double crack_angle = 0;       ///< requested crack line, [0, pi) [rad]
  double misalignment = 0;      ///< angle between the edge and the requested line [rad]
  double effective_stress = 0;  ///< s at the maximum of s(theta), eq. (8) [Pa]
  bool at_tip = false;          ///< V was on a crack (propagation) rather than on none (nucleation)
  int from_vertex = -1;         ///< the crack vertex this edge extends: V at a tip, the far end when a
                                ///< fresh V joins a crack there, -1 for a free nucleus
  std::int64_t tent = -1;       ///< id of V's tent (the deterministic pitch order; -1 outside a run)
};

}  // namespace sdgfrac::fracture
