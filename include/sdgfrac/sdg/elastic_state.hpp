#pragma once
// The elastodynamic state and its spacetime flux (docs/design.md, "Formulation").
//
// q = (sigma_xx, sigma_yy, sigma_xy, v_x, v_y): plane strain, isotropic.
// Symmetric hyperbolic form with the compliance S = C^-1:
//     S d(sigma)/dt - sym(grad v) = 0,   rho dv/dt - div(sigma) = 0.
// Through a spacetime facet with normal N = (n_x, n_y, n_t) the flux is
//     F_N(q) = ( n_t S sigma - sym(v ⊗ n),  n_t rho v - sigma n ),
// linear in both N and q: F_N(q) = Phi(N) q with the 5x5 matrix below.
// Energy density e = (sigma : S sigma + rho |v|^2) / 2.
#include <Eigen/Core>

#include "sdgfrac/sdg/material.hpp"

namespace sdgfrac::sdg {

using State = Eigen::Matrix<double, 5, 1>;       ///< (sxx, syy, sxy, vx, vy)
using FluxMatrix = Eigen::Matrix<double, 5, 5>;  ///< Phi(N)

/// Plane-strain isotropic medium: Lame parameters and density.
struct ElasticMedium {
  double lambda = 0, mu = 0, density = 0;

  static ElasticMedium from(const Material& m) { return {m.lambda(), m.mu(), m.density}; }
  double dilatational_speed() const;  ///< c_d, eq. (1)
  double shear_speed() const;         ///< c_s, eq. (1)
  /// Z^1 = rho c_d, Z^2 = rho c_s, eq. (2).
  Eigen::Vector2d impedance() const;
  /// Strain (eps_xx, eps_yy, eps_xy) = S sigma (plane strain).
  Eigen::Vector3d compliance(const Eigen::Vector3d& stress) const;
  /// The block-diagonal "mass" matrix A = diag(S, rho I): F_N for N = (0, 0, 1).
  FluxMatrix time_matrix() const;
  /// Phi(N): F_N(q) = Phi(N) q for a spacetime vector N = (n_x, n_y, n_t) (any length).
  FluxMatrix flux_matrix(const Eigen::Vector3d& normal) const;
  /// e = (sigma : S sigma + rho |v|^2) / 2 [J/m^3].
  double energy_density(const State& q) const;
  double kinetic_energy_density(const State& q) const;  ///< rho |v|^2 / 2
  double strain_energy_density(const State& q) const;   ///< sigma : S sigma / 2
};

/// Traction sigma n of a state for a spatial normal n.
inline Eigen::Vector2d traction(const State& q, const Eigen::Vector2d& n) {
  return {q[0] * n.x() + q[2] * n.y(), q[2] * n.x() + q[1] * n.y()};
}
inline Eigen::Vector2d velocity(const State& q) { return {q[3], q[4]}; }

/// Throws InputError unless E > 0, -1 < nu < 0.5 and rho > 0.
void validate(const Material& material);

}  // namespace sdgfrac::sdg
