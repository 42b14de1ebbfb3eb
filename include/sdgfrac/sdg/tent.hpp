#pragma once
// A tent (DESIGN §3): the spacetime patch made by raising ("pitching") one
// vertex V of the front from t_bottom to t_top while its neighbours stay put.
// Over each triangle (V, A, B) of V's star it holds one spacetime tetrahedron
// (V@t_bottom, V@t_top, A@tau(A), B@tau(B)).
//
// Contract between the pitching layer (front.hpp, tent_pitcher.hpp,
// tent_scheduler.hpp) and the spacetime DG solve (tent_solver.hpp): the fields
// below are what a solve may rely on; they are fixed when the tent is pitched.
#include <array>
#include <cstdint>
#include <vector>

namespace sdgfrac::sdg {

struct Tent {
  std::int64_t id = 0;          ///< position in the deterministic pitch order
  int vertex = -1;              ///< the pitched vertex V
  double t_bottom = 0.0;        ///< tau_old(V)
  double t_top = 0.0;           ///< tau_new(V)
  std::vector<int> neighbours;          ///< vertices adjacent to V (counter-clockwise, see below)
  std::vector<double> neighbour_times;  ///< tau(neighbours[k]) while this tent stands
  std::vector<int> triangles;           ///< the star of V: one tetrahedron per triangle
  std::vector<int> edges;               ///< mesh edges incident to V (the vertical facets' traces)

  // --- Added by the pitching layer (tent_pitcher.hpp); order of the star ---
  //
  // The pitcher lists the star counter-clockwise around V (a "fan"):
  //   edges[k] is the mesh edge (V, neighbours[k]);
  //   triangles[k] is the triangle (V, neighbours[k], neighbours[k+1]), i.e.
  //   it lies to the LEFT of V -> neighbours[k] and to the RIGHT of
  //   V -> neighbours[k+1].
  // For an interior vertex (closed star) neighbours.size() == triangles.size()
  // and the index k+1 wraps round to 0. For a vertex on the domain boundary
  // (open fan) neighbours.size() == triangles.size() + 1, edges[0] and
  // edges.back() are boundary edges. `edge_triangles` states the same
  // relation per edge and is correct even for a star that is not one fan.
  //
  // The vertical facet over edges[k] separates the tetrahedra of
  // triangles[edge_triangles[k][0]] and triangles[edge_triangles[k][1]].
  std::vector<std::array<int, 2>> edge_triangles;  ///< per edge: star index of the triangle left / right of V -> neighbours[k]; -1 = outside the domain
  std::vector<int> vertex_slot;                    ///< per triangle: local index (0..2) of V in mesh.triangles[triangles[k]]
  bool closed_star = true;                         ///< V is interior: its star is a full ring (counter-clockwise, wrapping)
};

}  // namespace sdgfrac::sdg
