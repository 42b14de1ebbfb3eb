// Point location by a bucket grid (triangle_locator.hpp).
#include "sdgfrac/statics/triangle_locator.hpp"

#include <algorithm>
#include <cmath>

namespace sdgfrac::statics {

Eigen::Vector3d barycentric_coordinates(const mesh::Mesh& m, int t, const mesh::Point& x) {
  const auto& tri = m.triangles[t];
  const mesh::Point &a = m.vertices[tri[0]], &b = m.vertices[tri[1]], &c = m.vertices[tri[2]];
  const auto cross = [](const mesh::Point& u, const mesh::Point& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double twice_area = cross(b - a, c - a);
  const double l1 = cross(x - a, c - a) / twice_area;  // weight of b
  const double l2 = cross(b - a, x - a) / twice_area;  // weight of c
  return {1 - l1 - l2, l1, l2};
}

TriangleLocator::TriangleLocator(const mesh::Mesh& m) : mesh_(m) {
  Eigen::Vector2d lo = m.vertices.front(), hi = m.vertices.front();
  for (const auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double side = std::sqrt(std::max((hi - lo).prod() / std::max<std::size_t>(m.triangle_count(), 1), 1e-300));
  nx_ = std::clamp(static_cast<int>(std::ceil((hi.x() - lo.x()) / side)), 1, 4096);
  ny_ = std::clamp(static_cast<int>(std::ceil((hi.y() - lo.y()) / side)), 1, 4096);
  lo_ = lo;
  cell_ = {(hi.x() - lo.x()) / nx_, (hi.y() - lo.y()) / ny_};
  cell_ = cell_.cwiseMax(Eigen::Vector2d::Constant(1e-300));
  std::vector<std::vector<int>> buckets(static_cast<std::size_t>(nx_) * ny_);
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    Eigen::Vector2d tlo = m.vertices[m.triangles[t][0]], thi = tlo;
    for (int v : m.triangles[t]) {
      tlo = tlo.cwiseMin(m.vertices[v]);
      thi = thi.cwiseMax(m.vertices[v]);
    }
    const int i0 = std::clamp(static_cast<int>((tlo.x() - lo_.x()) / cell_.x()), 0, nx_ - 1);
    const int i1 = std::clamp(static_cast<int>((thi.x() - lo_.x()) / cell_.x()), 0, nx_ - 1);
    const int j0 = std::clamp(static_cast<int>((tlo.y() - lo_.y()) / cell_.y()), 0, ny_ - 1);
    const int j1 = std::clamp(static_cast<int>((thi.y() - lo_.y()) / cell_.y()), 0, ny_ - 1);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) buckets[bucket(i, j)].push_back(static_cast<int>(t));
  }
  bucket_offset_.assign(buckets.size() + 1, 0);
  for (std::size_t b = 0; b < buckets.size(); ++b) {
    bucket_offset_[b + 1] = bucket_offset_[b] + static_cast<int>(buckets[b].size());
    bucket_triangles_.insert(bucket_triangles_.end(), buckets[b].begin(), buckets[b].end());
  }
}

MeshLocation TriangleLocator::locate(const mesh::Point& x) const {
  const int i = static_cast<int>(std::floor((x.x() - lo_.x()) / cell_.x()));
  const int j = static_cast<int>(std::floor((x.y() - lo_.y()) / cell_.y()));
  MeshLocation best;
  double best_min = -1e-10;
  // The point's bucket, and its neighbours for points on a bucket boundary.
  for (int jj = std::max(j - 1, 0); jj <= std::min(j + 1, ny_ - 1); ++jj)
    for (int ii = std::max(i - 1, 0); ii <= std::min(i + 1, nx_ - 1); ++ii)
      for (int k = bucket_offset_[bucket(ii, jj)]; k < bucket_offset_[bucket(ii, jj) + 1]; ++k) {
        const int t = bucket_triangles_[k];
        const Eigen::Vector3d L = barycentric_coordinates(mesh_, t, x);
        if (L.minCoeff() > best_min) {
          best_min = L.minCoeff();
          best = {t, L};
          if (best_min >= 0) return best;
        }
      }
  return best;
}

}  // namespace sdgfrac::statics
