// Moving a flat front onto another mesh of the domain (see front_transfer.hpp).
#include "sdgfrac/sdg/front_transfer.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "sdgfrac/sdg/bernstein_basis.hpp"
#include "sdgfrac/sdg/simplex_quadrature.hpp"

namespace sdgfrac::sdg {
namespace {

using mesh::Point;

std::array<Point, 3> corners(const mesh::Mesh& mesh, std::size_t t) {
  const auto& tri = mesh.triangles[t];
  return {mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]};
}

// ---------------------------------------------------------------------------
// Matched triangles: same vertices, maybe in another order.

/// The three vertex positions sorted lexicographically (-0.0 written as 0.0,
/// which compares equal to it): equal for two triangles with the same vertices.
using VertexKey = std::array<double, 6>;

VertexKey vertex_key(const mesh::Mesh& mesh, std::size_t t) {
  auto c = corners(mesh, t);
  std::sort(c.begin(), c.end(),
            [](const Point& a, const Point& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  VertexKey key{};
  for (int k = 0; k < 3; ++k) {
    key[2 * k] = c[k].x() + 0.0;
    key[2 * k + 1] = c[k].y() + 0.0;
  }
  return key;
}

struct VertexKeyHash {
  std::size_t operator()(const VertexKey& key) const {
    std::size_t h = 0;
    for (double v : key) h = h * 1000003u ^ std::hash<double>{}(v);
    return h;
  }
};

/// sigma with vertex k of target triangle t at the position of vertex
/// sigma[k] of source triangle s, if the two have the same vertices.
std::optional<std::array<int, 3>> vertex_permutation(const mesh::Mesh& from, std::size_t s, const mesh::Mesh& to,
                                                     std::size_t t) {
  const auto source = corners(from, s), target = corners(to, t);
  std::array<int, 3> sigma{};
  for (int k = 0; k < 3; ++k) {
    const auto hit = std::find(source.begin(), source.end(), target[k]);
    if (hit == source.end()) return std::nullopt;
    sigma[k] = static_cast<int>(hit - source.begin());
  }
  if (sigma[0] == sigma[1] || sigma[1] == sigma[2] || sigma[0] == sigma[2]) return std::nullopt;
  return sigma;
}

/// For each vertex permutation sigma (keyed 3 sigma[0] + sigma[1]), the
/// source position of every target Bernstein coefficient: B_beta over the
/// target's (w0, w1, w2) = (v_sigma0, v_sigma1, v_sigma2) is B_alpha over
/// (v0, v1, v2) with alpha[sigma[k]] = beta[k].
class BernsteinRenumbering {
  static std::size_t slot(const std::array<int, 3>& sigma) {
    return 3 * static_cast<std::size_t>(sigma[0]) + static_cast<std::size_t>(sigma[1]);
  }

 public:
  explicit BernsteinRenumbering(int order) {
    const auto beta = triangle_multi_indices(order);
    std::array<int, 3> sigma = {0, 1, 2};
    do {
      auto& table = tables_[slot(sigma)];
      for (const auto& b : beta) {
        std::array<int, 3> alpha{};
        for (int k = 0; k < 3; ++k) alpha[sigma[k]] = b[k];
        table.push_back(triangle_index(order, alpha));
      }
    } while (std::next_permutation(sigma.begin(), sigma.end()));
  }

  /// Copies the 5-value blocks of `source` into `target` in target order.
  void copy(const std::array<int, 3>& sigma, const double* source, double* target) const {
    const auto& table = tables_[slot(sigma)];
    for (std::size_t j = 0; j < table.size(); ++j)
      std::copy_n(source + 5 * table[j], 5, target + 5 * static_cast<std::ptrdiff_t>(j));
  }

 private:
  std::array<std::vector<int>, 9> tables_;
};

// ---------------------------------------------------------------------------
// Intersections of a target triangle with the source triangles.

struct Box {
  Point lo, hi;
};

Box bounding_box(const std::array<Point, 3>& c) {
  return {c[0].cwiseMin(c[1]).cwiseMin(c[2]), c[0].cwiseMax(c[1]).cwiseMax(c[2])};
}

bool overlap(const Box& a, const Box& b) {
  return a.lo.x() <= b.hi.x() && b.lo.x() <= a.hi.x() && a.lo.y() <= b.hi.y() && b.lo.y() <= a.hi.y();
}

/// Uniform grid of buckets over the source mesh, cell size about the mean
/// source edge: each bucket lists the source triangles whose bounding box
/// reaches into it, so the candidates of a target triangle are found in O(1).
class SourceBuckets {
 public:
  explicit SourceBuckets(const mesh::Mesh& from) {
    const std::size_t nt = from.triangle_count();
    if (nt == 0) {
      offset_.assign(2, 0);
      return;
    }
    Box domain{corners(from, 0)[0], corners(from, 0)[0]};
    double edge_sum = 0;
    boxes_.reserve(nt);
    for (std::size_t t = 0; t < nt; ++t) {
      const auto c = corners(from, t);
      boxes_.push_back(bounding_box(c));
      domain.lo = domain.lo.cwiseMin(boxes_.back().lo);
      domain.hi = domain.hi.cwiseMax(boxes_.back().hi);
      edge_sum += (c[1] - c[0]).norm() + (c[2] - c[1]).norm() + (c[0] - c[2]).norm();
    }
    origin_ = domain.lo;
    const Point size = domain.hi - domain.lo;
    cell_ = edge_sum / (3.0 * static_cast<double>(nt));
    // Never more than a few cells per triangle (a mesh of long slivers).
    const double max_cells = 4.0 * static_cast<double>(nt) + 64.0;
    const double cells = std::ceil(size.x() / cell_) * std::ceil(size.y() / cell_);
    if (cells > max_cells) cell_ *= std::sqrt(cells / max_cells) * 1.01;
    nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / cell_)));

    // Count, then fill (compressed rows).
    offset_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    for (const Box& b : boxes_) for_each_cell(b, [&](std::size_t cell) { ++offset_[cell + 1]; });
    for (std::size_t c = 1; c < offset_.size(); ++c) offset_[c] += offset_[c - 1];
    triangles_.resize(static_cast<std::size_t>(offset_.back()));
    std::vector<int> fill(offset_.begin(), offset_.end() - 1);
    for (std::size_t t = 0; t < nt; ++t)
      for_each_cell(boxes_[t], [&](std::size_t cell) { triangles_[fill[cell]++] = static_cast<int>(t); });
  }

  /// Source triangles whose bounding box overlaps `box`, each once.
  void candidates(const Box& box, std::vector<int>& out) const {
    out.clear();
    if (boxes_.empty()) return;
    for_each_cell(box, [&](std::size_t cell) {
      for (int k = offset_[cell]; k < offset_[cell + 1]; ++k)
        if (overlap(boxes_[static_cast<std::size_t>(triangles_[k])], box)) out.push_back(triangles_[k]);
    });
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }

 private:
  int cell_index(double x, double origin, int n) const {
    const double i = std::floor((x - origin) / cell_);
    return static_cast<int>(std::clamp(i, 0.0, static_cast<double>(n - 1)));
  }

  template <class Visit>
  void for_each_cell(const Box& box, const Visit& visit) const {
    const int i0 = cell_index(box.lo.x(), origin_.x(), nx_), i1 = cell_index(box.hi.x(), origin_.x(), nx_);
    const int j0 = cell_index(box.lo.y(), origin_.y(), ny_), j1 = cell_index(box.hi.y(), origin_.y(), ny_);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i) visit(static_cast<std::size_t>(j) * nx_ + i);
  }

  std::vector<Box> boxes_;
  Point origin_ = Point::Zero();
  double cell_ = 1.0;
  int nx_ = 1, ny_ = 1;
  std::vector<int> offset_, triangles_;
};

/// A convex polygon: a triangle clipped by the three half-planes of another
/// has at most 6 corners.
struct Polygon {
  std::array<Point, 8> corners;
  std::size_t size = 0;
};

double cross(const Point& a, const Point& b) { return a.x() * b.y() - a.y() * b.x(); }

/// K cap S for counter-clockwise triangles (Sutherland-Hodgman: K clipped by
/// the inner half-plane of every edge of S). A point on an edge line counts as
/// inside, so a shared edge or vertex gives a polygon of (near) zero area.
Polygon intersection(const std::array<Point, 3>& k, const std::array<Point, 3>& s) {
  Polygon poly;
  for (const Point& p : k) poly.corners[poly.size++] = p;
  for (std::size_t e = 0; e < 3 && poly.size > 0; ++e) {
    const Point& a = s[e];
    const Point edge = s[(e + 1) % 3] - a;
    Polygon clipped;
    auto push = [&clipped](const Point& p) { clipped.corners[clipped.size++] = p; };
    for (std::size_t i = 0; i < poly.size; ++i) {
      const Point& p = poly.corners[i];
      const Point& q = poly.corners[(i + 1) % poly.size];
      const double dp = cross(edge, p - a), dq = cross(edge, q - a);
      if (dp >= 0) push(p);
      if ((dp > 0 && dq < 0) || (dp < 0 && dq > 0)) push(p + dp / (dp - dq) * (q - p));
    }
    poly = clipped;
  }
  return poly;
}

/// Barycentric coordinates of points in a non-degenerate triangle.
class Barycentric {
 public:
  explicit Barycentric(const std::array<Point, 3>& c) : origin_(c[0]) {
    Eigen::Matrix2d jacobian;
    jacobian.col(0) = c[1] - c[0];
    jacobian.col(1) = c[2] - c[0];
    inverse_ = jacobian.inverse();
  }
  Eigen::Vector3d operator()(const Point& x) const {
    const Eigen::Vector2d l = inverse_ * (x - origin_);
    return {1.0 - l[0] - l[1], l[0], l[1]};
  }

 private:
  Point origin_;
  Eigen::Matrix2d inverse_;
};

/// The L2 projection onto P_p of target triangles from the source front.
class TargetProjection {
 public:
  TargetProjection(const mesh::Mesh& from, const FrontSolution& source)
      : from_(from), source_(source), buckets_(from), rule_(triangle_quadrature(2 * source.order())) {
    // Bernstein mass matrix normalised by the area (as FrontSolution::project).
    const int n = source.face_size();
    Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t q = 0; q < rule_.points.size(); ++q) {
      const Eigen::VectorXd psi = triangle_bernstein(source.order(), rule_.points[q].head<3>());
      mass += rule_.weights[q] * psi * psi.transpose();
    }
    mass_ = Eigen::LLT<Eigen::MatrixXd>(mass);
  }

  /// Coefficients (face_size x 5) of the projection on triangle `k`:
  /// |K| M c = sum_S int_{K cap S} psi u_S dx.
  Eigen::MatrixXd project(const std::array<Point, 3>& k) {
    const int p = source_.order();
    const double area = 0.5 * cross(k[1] - k[0], k[2] - k[0]);
    const Barycentric target(k);
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(source_.face_size(), 5);
    buckets_.candidates(bounding_box(k), candidates_);
    for (int s : candidates_) {
      const auto sc = corners(from_, static_cast<std::size_t>(s));
      const Polygon piece = intersection(k, sc);
      if (piece.size < 3) continue;
      const Barycentric in_source(sc);
      const Point& x0 = piece.corners[0];
      for (std::size_t f = 1; f + 1 < piece.size; ++f) {  // fan (x0, x_f, x_f+1)
        const Point& x1 = piece.corners[f];
        const Point& x2 = piece.corners[f + 1];
        const double fan_area = 0.5 * cross(x1 - x0, x2 - x0);
        if (!(fan_area > 0)) continue;  // a sliver on a shared edge or vertex
        for (std::size_t q = 0; q < rule_.points.size(); ++q) {
          const Eigen::Vector4d& l = rule_.points[q];
          const Point x = l[0] * x0 + l[1] * x1 + l[2] * x2;
          const State u = source_.evaluate(s, in_source(x));
          rhs.noalias() += (rule_.weights[q] * fan_area) * triangle_bernstein(p, target(x)) * u.transpose();
        }
      }
    }
    return mass_.solve(rhs / area);
  }

 private:
  const mesh::Mesh& from_;
  const FrontSolution& source_;
  SourceBuckets buckets_;
  SimplexQuadrature rule_;
  Eigen::LLT<Eigen::MatrixXd> mass_;
  std::vector<int> candidates_;
};

}  // namespace

std::vector<int> matching_triangles(const mesh::Mesh& from, const mesh::Mesh& to) {
  std::unordered_map<VertexKey, int, VertexKeyHash> by_vertices;
  by_vertices.reserve(from.triangle_count());
  for (std::size_t s = 0; s < from.triangle_count(); ++s) by_vertices.emplace(vertex_key(from, s), static_cast<int>(s));
  std::vector<int> match(to.triangle_count(), -1);
  for (std::size_t t = 0; t < to.triangle_count(); ++t) {
    const auto hit = by_vertices.find(vertex_key(to, t));
    if (hit != by_vertices.end()) match[t] = hit->second;
  }
  return match;
}

FrontSolution transfer_front(const mesh::Mesh& from, const FrontSolution& source, const mesh::Mesh& to,
                             const std::vector<int>& match) {
  if (source.triangle_count() != from.triangle_count())
    throw std::invalid_argument("transfer_front: the source front has " + std::to_string(source.triangle_count()) +
                                " triangles, its mesh " + std::to_string(from.triangle_count()));
  if (match.size() != to.triangle_count())
    throw std::invalid_argument("transfer_front: " + std::to_string(match.size()) + " matches for a target mesh of " +
                                std::to_string(to.triangle_count()) + " triangles");
  FrontSolution target(source.order(), to.triangle_count());
  const BernsteinRenumbering renumbering(source.order());
  std::optional<TargetProjection> projection;  // built on the first unmatched triangle
  const int n = source.face_size();
  for (std::size_t t = 0; t < to.triangle_count(); ++t) {
    const int s = match[t];
    double* out = target.coefficients(static_cast<int>(t));
    if (s >= 0) {
      if (static_cast<std::size_t>(s) >= from.triangle_count())
        throw std::invalid_argument("transfer_front: match[" + std::to_string(t) + "] = " + std::to_string(s) +
                                    " is not a source triangle");
      const auto sigma = vertex_permutation(from, static_cast<std::size_t>(s), to, t);
      if (!sigma)
        throw std::invalid_argument("transfer_front: match[" + std::to_string(t) + "] = " + std::to_string(s) +
                                    " has other vertices");
      renumbering.copy(*sigma, source.coefficients(s), out);
      continue;
    }
    if (s != -1)
      throw std::invalid_argument("transfer_front: match[" + std::to_string(t) + "] = " + std::to_string(s) +
                                  " is neither a source triangle nor -1");
    if (!projection) projection.emplace(from, source);
    const Eigen::MatrixXd c = projection->project(corners(to, t));
    for (int j = 0; j < n; ++j)
      for (int a = 0; a < 5; ++a) out[5 * j + a] = c(j, a);
  }
  return target;
}

}  // namespace sdgfrac::sdg
