#pragma once
// Bernstein polynomials of total degree p on a simplex, in barycentric
// coordinates: B_alpha = p! / (alpha_0! ... alpha_d!) lambda^alpha, |alpha| = p.
// On a tetrahedron they span P_p(x, y, t); the ones with alpha_k = 0 restrict
// on the face opposite vertex k to the face's own Bernstein basis and all
// others vanish there, which makes facet traces (the front data, docs/design.md, "Spacetime DG")
// plain sub-vectors of the coefficients.
#include <array>
#include <vector>

#include <Eigen/Core>

namespace sdgfrac::sdg {

constexpr int tet_basis_size(int p) { return (p + 1) * (p + 2) * (p + 3) / 6; }
constexpr int triangle_basis_size(int p) { return (p + 1) * (p + 2) / 2; }

/// Multi-indices alpha (|alpha| = p) of the tetrahedron, in a fixed order.
std::vector<std::array<int, 4>> tet_multi_indices(int p);
/// Multi-indices beta (|beta| = p) of the triangle, in a fixed order.
std::vector<std::array<int, 3>> triangle_multi_indices(int p);
/// Position of beta in triangle_multi_indices(p).
int triangle_index(int p, const std::array<int, 3>& beta);
/// Position of alpha in tet_multi_indices(p).
int tet_index(int p, const std::array<int, 4>& alpha);

/// Values of all tet Bernstein polynomials at barycentric point `lambda`.
Eigen::VectorXd tet_bernstein(int p, const Eigen::Vector4d& lambda);
/// d/d(lambda_k) of every tet Bernstein polynomial (rows: basis, cols: k = 0..3).
Eigen::MatrixXd tet_bernstein_lambda_derivatives(int p, const Eigen::Vector4d& lambda);
/// Values of all triangle Bernstein polynomials at barycentric point (l0, l1, l2).
Eigen::VectorXd triangle_bernstein(int p, const Eigen::Vector3d& lambda);

}  // namespace sdgfrac::sdg
