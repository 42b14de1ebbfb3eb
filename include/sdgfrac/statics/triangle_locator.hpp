#pragma once
// Which triangle of a mesh holds a point: a uniform grid of buckets over the
// mesh's bounding box, each listing the triangles whose bounding box meets it.
#include <Eigen/Core>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::statics {

struct MeshLocation {
  int triangle = -1;  ///< -1: outside the mesh
  Eigen::Vector3d barycentric = Eigen::Vector3d::Zero();
};

class TriangleLocator {
 public:
  explicit TriangleLocator(const mesh::Mesh& mesh);
  /// The triangle holding x (the first found for a point on an edge, within a
  /// relative tolerance of 1e-10 in the barycentric coordinates) and x's
  /// barycentric coordinates in it; triangle -1 when no triangle holds x.
  MeshLocation locate(const mesh::Point& x) const;

 private:
  const mesh::Mesh& mesh_;
  Eigen::Vector2d lo_, cell_;
  int nx_ = 1, ny_ = 1;
  std::vector<int> bucket_offset_, bucket_triangles_;
  int bucket(int i, int j) const { return j * nx_ + i; }
};

/// Barycentric coordinates of x in triangle t.
Eigen::Vector3d barycentric_coordinates(const mesh::Mesh& mesh, int t, const mesh::Point& x);

}  // namespace sdgfrac::statics
