#pragma once
// The front (docs/design.md, "Spacetime DG"): one time tau per mesh vertex. Its piecewise-linear
// interpolant t = tau(x) is the spacetime surface below which the solution is
// known. The front must stay causal (spacelike): on every triangle K
//     |grad tau|_K <= safety / c_max,
// with c_max the fastest characteristic speed (c_d). Only then is the upwind
// state the exact numerical flux on the front (docs/design.md, "Formulation").
//
// The small pure functions below are the geometry of one triangle; `Front`
// owns the times and caches the barycentric gradients of every triangle.
#include <Eigen/Core>
#include <array>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"

namespace sdgfrac::sdg {

/// Gradients of the barycentric coordinates lambda_0..2 of the triangle
/// (p0, p1, p2): grad lambda_i is normal to the edge opposite p_i, points
/// towards p_i and has length 1 / h_i (h_i: the height of the triangle over
/// that edge). They sum to zero. Throws std::invalid_argument for a
/// degenerate triangle.
std::array<Eigen::Vector2d, 3> barycentric_gradients(const mesh::Point& p0, const mesh::Point& p1,
                                                     const mesh::Point& p2);

/// Gradient of the linear interpolant of the vertex times t on a triangle:
/// grad tau = sum_i t_i grad lambda_i.
Eigen::Vector2d time_gradient(const std::array<Eigen::Vector2d, 3>& grad_lambda, const std::array<double, 3>& t);

/// The largest slope a causal front may have: safety / c_max [s/m].
/// Throws std::invalid_argument unless c_max > 0 and 0 < safety <= 1.
double causal_slope(double c_max, double safety);

/// Pitch bound of one triangle (docs/design.md, "Spacetime DG"): the largest time t at which
/// vertex `i` of the triangle can stand, the other two fixed at their times,
/// with |grad tau| <= slope. On the triangle grad tau(t) = (t - t_i) grad
/// lambda_i + grad tau(t_i) is affine in t, so |grad tau|^2 = slope^2 is a
/// quadratic in t; this returns its larger root. Returns -infinity when no
/// position of vertex i makes the triangle causal (the other two vertices
/// alone are already too steep).
double causal_time_limit(const std::array<Eigen::Vector2d, 3>& grad_lambda, const std::array<double, 3>& t, int i,
                         double slope);

/// The edge-slope bound, for comparison only: the largest t with
/// |t - t_j| <= slope |x_i - x_j| along both edges of vertex i. It is NOT a
/// causality bound: a triangle whose edge slopes are all below `slope` can
/// still have |grad tau| above it (tests show it).
double edge_slope_time_limit(const std::array<mesh::Point, 3>& x, const std::array<double, 3>& t, int i, double slope);

class Front {
 public:
  /// A flat front at `initial_time` over `mesh` (kept by reference: the mesh
  /// must outlive the front).
  explicit Front(const mesh::Mesh& mesh, double initial_time = 0.0);

  const mesh::Mesh& mesh() const { return *mesh_; }
  std::size_t vertex_count() const { return tau_.size(); }

  /// tau(v).
  double time(int vertex) const { return tau_[vertex]; }
  const std::vector<double>& times() const { return tau_; }
  void set_time(int vertex, double t) { tau_[vertex] = t; }

  /// The three vertex times of triangle k, in the mesh's vertex order.
  std::array<double, 3> triangle_times(int triangle) const;

  /// Cached barycentric gradients of triangle k (mesh vertex order).
  const std::array<Eigen::Vector2d, 3>& barycentric_gradients(int triangle) const { return grad_lambda_[triangle]; }

  /// grad tau on triangle k (constant: tau is linear on each triangle).
  Eigen::Vector2d gradient(int triangle) const;
  /// |grad tau|_K.
  double slope(int triangle) const { return gradient(triangle).norm(); }

  /// |grad tau|_K <= safety / c_max.
  bool is_causal(int triangle, double c_max, double safety) const;

  double min_time() const;
  double max_time() const;
  /// Every vertex time equals t exactly.
  bool is_flat(double t) const;

 private:
  const mesh::Mesh* mesh_;
  std::vector<double> tau_;
  std::vector<std::array<Eigen::Vector2d, 3>> grad_lambda_;
};

}  // namespace sdgfrac::sdg
