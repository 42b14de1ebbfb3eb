#pragma once
// A tent (docs/design.md, "Spacetime DG"): the spacetime patch made by raising ("pitching") one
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
  std::int64_t id = 0;                  ///< position in the deterministic pitch order
  int vertex = -1;                      ///< the pitched vertex V
  double t_bottom = 0.0;                ///< tau_old(V)
  double t_top = 0.0;                   ///< tau_new(V)
  std::vector<int> neighbours;          ///< vertices adjacent to V (counter-clockwise, see below)
  std::vector<double> neighbour_times;  ///< tau(neighbours[k]) while this tent stands
  std::vector<int> triangles;           ///< the star of V: one tetrahedron per triangle
  std::vector<int> edges;               ///< mesh edges incident to V (the vertical facets' traces)

  // The pitcher (tent_pitcher.hpp) lists the star counter-clockwise around V
  // (VertexStar): edges[k] is the mesh edge (V, neighbours[k]) and
  // triangles[k] the triangle (V, neighbours[k], neighbours[k+1]). The solve
  // relies on none of that order: a tent built by hand (any order of its
  // star) is solved alike; it finds V's slot and the tetrahedron across each
  // facet from the mesh (VertexStar keeps the pitcher's edge_triangles and
  // vertex_slot).
};

}  // namespace sdgfrac::sdg
