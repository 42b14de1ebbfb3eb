#pragma once
// The crack state of a run carried from one mesh to another (an h-adaptive
// run's remesh, engine/adaptive_refinement.hpp): every crack edge's making
// time, points and damaged_at, the vertices' arrival records, the growth
// events and the deferred count, in a numbering both meshes share (the
// default mesh's). Carried on flat fronts only. The meshes must agree on
// every crack edge and its two vertices, orientation included: the points'
// jumps are in the edge's local frame (interface_state.hpp).
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

#include "sdgfrac/fracture/crack_growth.hpp"
#include "sdgfrac/fracture/crack_interface.hpp"

namespace sdgfrac::fracture {

struct CarriedCracks {
  struct CrackEdge {
    int edge = -1;                    ///< in the shared numbering
    std::array<int, 2> vertices{};    ///< its vertices[0], vertices[1], in the shared numbering
    double created = 0, made_at = 0;  ///< CrackSet::created, CrackGrowth::made_at [s]
    bool perforation = false;
    std::vector<InterfacePoint> points;
    double damaged_at = 0;
  };
  std::vector<CrackEdge> edges;                        ///< in the source's crack-edge order
  std::vector<std::pair<int, CrackArrival>> arrivals;  ///< every vertex with a number
  std::vector<GrowthEvent> events;                     ///< vertex, edge and from_vertex renumbered
  std::int64_t deferred = 0;
};

/// The state of `cracks` and `growth` in the shared numbering:
/// `vertex_number` and `edge_number` give it per vertex / edge of their mesh
/// (-1: none). std::invalid_argument if a crack edge, one of its vertices
/// or an event's vertex has none.
CarriedCracks carry_cracks(const CrackInterface& cracks, const CrackGrowth& growth,
                           const std::vector<int>& vertex_number, const std::vector<int>& edge_number);

/// Puts `carried` into freshly made `cracks` and `growth` (their mesh's
/// perforations only): `vertex_of` and `edge_of` give per shared number the
/// vertex / edge of their mesh (-1: none). std::invalid_argument if a
/// carried crack edge or event vertex has none there, or the edge runs the
/// other way.
void restore_cracks(const CarriedCracks& carried, CrackInterface& cracks, CrackGrowth& growth,
                    const std::vector<int>& vertex_of, const std::vector<int>& edge_of);

}  // namespace sdgfrac::fracture
