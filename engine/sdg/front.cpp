#include "sdgfrac/sdg/front.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sdgfrac::sdg {

std::array<Eigen::Vector2d, 3> barycentric_gradients(const mesh::Point& p0, const mesh::Point& p1,
                                                     const mesh::Point& p2) {
  // lambda_i is 1 at p_i and 0 on the opposite edge (p_j, p_k); its gradient
  // is the opposite edge rotated by 90 degrees over twice the signed area.
  const double twice_area = (p1.x() - p0.x()) * (p2.y() - p0.y()) - (p2.x() - p0.x()) * (p1.y() - p0.y());
  const double scale = std::max({(p1 - p0).squaredNorm(), (p2 - p0).squaredNorm(), (p2 - p1).squaredNorm()});
  if (!(std::abs(twice_area) > 1e-14 * scale)) {
    throw std::invalid_argument("barycentric_gradients: degenerate triangle");
  }
  const std::array<const mesh::Point*, 3> p{&p0, &p1, &p2};
  std::array<Eigen::Vector2d, 3> g;
  for (int i = 0; i < 3; ++i) {
    const mesh::Point& a = *p[(i + 1) % 3];
    const mesh::Point& b = *p[(i + 2) % 3];
    g[i] = Eigen::Vector2d(a.y() - b.y(), b.x() - a.x()) / twice_area;
  }
  return g;
}

Eigen::Vector2d time_gradient(const std::array<Eigen::Vector2d, 3>& grad_lambda, const std::array<double, 3>& t) {
  // Subtract a reference time first: grad lambda sums to zero, so the result
  // is unchanged, and differences of nearby times lose no digits.
  const double t0 = t[0];
  return (t[1] - t0) * grad_lambda[1] + (t[2] - t0) * grad_lambda[2];
}

double causal_slope(double c_max, double safety) {
  if (!(c_max > 0.0) || !std::isfinite(c_max)) {
    throw std::invalid_argument("causal_slope: wave speed must be positive and finite, got " + std::to_string(c_max));
  }
  if (!(safety > 0.0 && safety <= 1.0)) {
    throw std::invalid_argument("causal_slope: safety must lie in (0, 1], got " + std::to_string(safety));
  }
  return safety / c_max;
}

double causal_time_limit(const std::array<Eigen::Vector2d, 3>& grad_lambda, const std::array<double, 3>& t, int i,
                         double slope) {
  // With u = t_new - t_i:  grad tau(u) = u g + w,  g = grad lambda_i,
  // w = grad tau at u = 0 = sum_{j != i} (t_j - t_i) grad lambda_j.
  // |u g + w|^2 = slope^2  <=>  a u^2 + 2 b u + c = 0 with
  // a = |g|^2, b = g.w, c = |w|^2 - slope^2.
  const Eigen::Vector2d& g = grad_lambda[i];
  const int j = (i + 1) % 3, k = (i + 2) % 3;
  const Eigen::Vector2d w = (t[j] - t[i]) * grad_lambda[j] + (t[k] - t[i]) * grad_lambda[k];
  const double a = g.squaredNorm();
  const double b = g.dot(w);
  const double c = w.squaredNorm() - slope * slope;
  const double discriminant = b * b - a * c;
  if (discriminant < 0.0) return -std::numeric_limits<double>::infinity();
  const double root = std::sqrt(discriminant);
  // Larger root (-b + root) / a, written without cancellation when b > 0
  // (the product of the roots is c / a).
  double u;
  if (b <= 0.0) {
    u = (-b + root) / a;
  } else {
    u = -c / (b + root);
  }
  return t[i] + u;
}

double edge_slope_time_limit(const std::array<mesh::Point, 3>& x, const std::array<double, 3>& t, int i, double slope) {
  double limit = std::numeric_limits<double>::infinity();
  for (int d = 1; d <= 2; ++d) {
    const int j = (i + d) % 3;
    limit = std::min(limit, t[j] + slope * (x[i] - x[j]).norm());
  }
  return limit;
}

Front::Front(const mesh::Mesh& mesh, double initial_time) : mesh_(&mesh), tau_(mesh.vertex_count(), initial_time) {
  grad_lambda_.reserve(mesh.triangle_count());
  for (const auto& tri : mesh.triangles) {
    grad_lambda_.push_back(
        sdg::barycentric_gradients(mesh.vertices[tri[0]], mesh.vertices[tri[1]], mesh.vertices[tri[2]]));
  }
}

std::array<double, 3> Front::triangle_times(int triangle) const {
  const auto& tri = mesh_->triangles[triangle];
  return {time(tri[0]), time(tri[1]), time(tri[2])};
}

Eigen::Vector2d Front::gradient(int triangle) const {
  return time_gradient(barycentric_gradients(triangle), triangle_times(triangle));
}

bool Front::is_causal(int triangle, double c_max, double safety) const {
  return slope(triangle) <= causal_slope(c_max, safety);
}

double Front::min_time() const { return tau_.empty() ? 0.0 : *std::min_element(tau_.begin(), tau_.end()); }
double Front::max_time() const { return tau_.empty() ? 0.0 : *std::max_element(tau_.begin(), tau_.end()); }

bool Front::is_flat(double t) const {
  return std::all_of(tau_.begin(), tau_.end(), [t](double x) { return x == t; });
}

}  // namespace sdgfrac::sdg
