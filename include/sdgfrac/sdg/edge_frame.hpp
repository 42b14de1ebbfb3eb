#pragma once
// The local frame of a mesh edge, shared by the tent kernel and the crack
// interfaces (docs/fracture.md, "Local frame and characteristics"; the
// orientation of edge_target_model.hpp). The edge runs from vertices[0] to
// vertices[1] (unit tangent, local component 1); side + is triangles[0] (on
// the left), side - is triangles[1]; the normal n points from + to -
// (local component 0), and the tangent is n rotated by +90 degrees. The edge
// parameter s (xi) runs from 0 at vertices[0] to 1 at vertices[1].
#include <Eigen/Core>

#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::sdg {

struct EdgeFrame {
  Eigen::Vector2d origin;   ///< position of vertices[0]
  Eigen::Vector2d n;        ///< unit normal, from side + (triangles[0]) to side - (triangles[1])
  Eigen::Vector2d tangent;  ///< unit, vertices[0] -> vertices[1]
  Eigen::Matrix2d R;        ///< columns n, tangent: global = R local
  double length = 0;
  Eigen::Vector2d to_local(const Eigen::Vector2d& global) const { return {n.dot(global), tangent.dot(global)}; }
  Eigen::Vector2d to_global(const Eigen::Vector2d& local) const { return local[0] * n + local[1] * tangent; }
};

/// The frame of mesh edge `edge`. Inline, as the tent kernel's set-up
/// (tent_solver.cpp) uses it: there R diag(Z) R^T is computed from the result,
/// and in this form the fixed-seed runs keep their bits (contractions depend
/// on what is inlined; docs/design.md, "Build habits").
inline EdgeFrame edge_frame(const mesh::Mesh& mesh, int edge) {
  const auto& e = mesh.edges.at(static_cast<std::size_t>(edge));
  EdgeFrame f;
  f.origin = mesh.vertices[e.vertices[0]];
  const Eigen::Vector2d d = mesh.vertices[e.vertices[1]] - f.origin;
  f.length = d.norm();
  f.n = Eigen::Vector2d(d.y(), -d.x()).normalized();  // right of v0 -> v1: from triangles[0] to triangles[1]
  f.tangent = Eigen::Vector2d(-f.n.y(), f.n.x());
  f.R.col(0) = f.n;
  f.R.col(1) = f.tangent;
  return f;
}

}  // namespace sdgfrac::sdg
