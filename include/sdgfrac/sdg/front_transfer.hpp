#pragma once
// Moving a flat front from one space mesh of the domain to another (a
// building block of h-adaptive refinement; docs/design.md, "Spacetime DG").
// The front (front_solution.hpp) is a broken P_p field: per triangle a
// polynomial of total degree p in Bernstein form over (v0, v1, v2). On the
// new mesh it becomes the L2 projection onto broken P_p:
//
//   for every target triangle K:  int_K u_h psi_j dx = int_K u psi_j dx  for all j,
//   int_K u psi_j dx = sum over source triangles S of int_{K cap S} u_S psi_j dx,
//
// each K cap S a convex polygon (Sutherland-Hodgman clipping), integrated
// exactly on a fan of sub-triangles (u_S psi_j has degree 2p there). The
// projection is component-wise, so it keeps the integral of every component
// over the domain (the momentum, for the velocities) and never raises the L2
// norm. A target triangle with the same three vertices as a source triangle
// takes that triangle's coefficients exactly (the projection there is the
// identity), renumbered for its own vertex order.
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/front_solution.hpp"

namespace sdgfrac::sdg {

/// For each triangle of `to`, the triangle of `from` with the same three
/// vertex positions (exactly equal coordinates, in any order), or -1.
std::vector<int> matching_triangles(const mesh::Mesh& from, const mesh::Mesh& to);

/// The front `source` on mesh `from` moved onto mesh `to` (same domain):
/// triangle t of `to` with match[t] >= 0 copies the coefficients of triangle
/// match[t] of `from` (permuted to its vertex order), every other triangle
/// gets the L2 projection onto P_p of the source field over its intersections
/// with the source triangles (w.r.t. its full area: a part of it outside the
/// source mesh counts as zero). The result has the source's order. `match` is
/// matching_triangles(from, to) or a subset of it (-1 where unknown). Throws
/// std::invalid_argument if `source` does not belong to `from`, `match` does
/// not have one entry per triangle of `to`, or an entry is out of range or
/// names a triangle with other vertices.
FrontSolution transfer_front(const mesh::Mesh& from, const FrontSolution& source, const mesh::Mesh& to,
                             const std::vector<int>& match);

}  // namespace sdgfrac::sdg
