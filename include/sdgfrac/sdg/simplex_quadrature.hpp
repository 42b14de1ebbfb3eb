#pragma once
// Quadrature on the reference triangle and tetrahedron: collapsed
// Gauss-Legendre (Duffy / Stroud conical product) rules with positive
// weights, exact for polynomials of total degree <= `degree` (tested).
// Points are given in barycentric coordinates (lambda_0, ..., lambda_d);
// weights sum to 1 (multiply by the simplex's measure).
#include <vector>

#include <Eigen/Core>

namespace sdgfrac::sdg {

struct SimplexQuadrature {
  std::vector<Eigen::Vector4d> points;  ///< barycentric; for a triangle the 4th entry is 0
  std::vector<double> weights;          ///< sum to 1
};

/// Gauss-Legendre nodes and weights on [0, 1] with n points (exact to degree 2n - 1).
void gauss_legendre_unit(int n, std::vector<double>& nodes, std::vector<double>& weights);

/// Rule on a triangle exact to total degree `degree` (>= 0).
SimplexQuadrature triangle_quadrature(int degree);
/// Rule on a tetrahedron exact to total degree `degree` (>= 0).
SimplexQuadrature tetrahedron_quadrature(int degree);

}  // namespace sdgfrac::sdg
