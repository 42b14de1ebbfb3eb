#pragma once
// Crack-network metrics of docs/design.md, "Metrics", pure functions of the mesh and the
// crack network (edges, per-edge damage; perforations from the mesh tags).
//
// Definitions (docs/fracture.md has the reasoning):
// - crack graph: the perforation edges plus the new crack edges with
//   D >= crack_damage; two crack edges are connected when they share a vertex
//   that is not on the wellbore wall (the hole separates cracks that touch it).
// - perforation k's network: the connected components holding its edges,
//   and those with a vertex in its near-tip process zone (within
//   process_zone_length of the tip, inside a cone of process_zone_half_angle
//   about the perforation's direction, root to tip: a crack that starts just
//   ahead of the tip); its growth is the length of the new crack edges in
//   them; k is active when the growth reaches L_act.
// - cracks: branches of new crack edges between special vertices (tips,
//   branch points, wall vertices, perforation tips: every vertex whose
//   crack-graph degree is not 2 or where a perforation meets a new edge); a
//   closed loop counts as one. crack_count counts the branches in networks
//   connected to a perforation; microcracks counts the components that hold
//   no perforation edge.
// - branching events: vertices of crack-graph degree >= 3 off the wellbore wall.
// - fracture_length: length of new crack edges with D >= full_damage
//   (perforations excluded, microcracks included); damage_weighted_length:
//   sum of D * length over all new crack edges.
// - radial reach: largest |x - c| - R over the vertices of the perforation
//   networks (perforations included), per perforation and overall.
#include <Eigen/Core>
#include <functional>
#include <vector>

#include "sdgfrac/fracture/crack_network.hpp"
#include "sdgfrac/fracture/interface_state.hpp"
#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::fracture {

struct NetworkOptions {
  double activation_length = 0.05;      ///< L_act [m]
  double full_damage = fully_damaged;   ///< D of a fully damaged edge
  double crack_damage = fully_damaged;  ///< D from which a new crack edge belongs to the crack graph
                                        ///< (CrackNetwork::damaged_at's threshold)
  Eigen::Vector2d wellbore_centre = Eigen::Vector2d::Zero();
  double wellbore_radius = 0.1;      ///< R [m]
  double process_zone_length = 0.0;  ///< l_pz [m] of the near-tip process zone (0: connected cracks only)
  double process_zone_half_angle = 0.5235987755982988;  ///< half-angle of its cone about the perforation [rad] (30 deg)
};

/// Mesh edge index of each network edge (vertex pair); throws std::invalid_argument if one is not a mesh edge.
std::vector<int> network_mesh_edges(const mesh::Mesh& mesh, const CrackNetwork& network);

/// Growth (length of new crack-graph edges) of each perforation's network [m].
std::vector<double> perforation_growth(const mesh::Mesh& mesh, const CrackNetwork& network,
                                       const NetworkOptions& options);

/// Sets network.perforation: the lowest perforation index of the edge's
/// component, -1 for edges not connected to a perforation (microcracks and
/// edges below crack_damage that touch no perforation network).
void assign_perforations(const mesh::Mesh& mesh, CrackNetwork& network, const NetworkOptions& options);

/// Fills the network metrics of `metrics` (active_perforations, crack_count,
/// microcracks, branching_events, fracture_length, damage_weighted_length,
/// radial_reach and perforations[k] except activation_time). Other fields untouched.
void network_metrics(const mesh::Mesh& mesh, const CrackNetwork& network, const NetworkOptions& options,
                     NetworkMetrics& metrics);

/// The network as it was at time t: new crack edges whose damaged_at is
/// later than t get D = 0 (D never decreases, so an edge was in the crack
/// graph at t exactly when damaged_at <= t). Needs network.damaged_at.
CrackNetwork network_at(const CrackNetwork& network, double t);

/// Activation time of each perforation active at the end (docs/design.md, "Metrics"): the
/// earliest damaged_at at which its network's growth reached L_act
/// (perforation_growth of network_at(t) is non-decreasing in t, so a
/// bisection over the edges' damaged_at times), and the breakdown pressure
/// p(t) at the first activation. Resolved to the time of the tent that
/// completed an edge, not to flat fronts. Sets perforations[k].activation_time
/// (NaN if inactive) and breakdown_pressure (NaN if none is active).
/// Throws std::invalid_argument without damaged_at.
void activation_from_damage_times(const mesh::Mesh& mesh, const CrackNetwork& network, const NetworkOptions& options,
                                  const std::function<double(double)>& pressure, NetworkMetrics& metrics);

}  // namespace sdgfrac::fracture
