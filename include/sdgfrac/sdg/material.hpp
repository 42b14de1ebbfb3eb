#pragma once
// The rock and its loads as the elastodynamics sees them: isotropic linear
// elastic material (plane strain), far-field in-situ stress and the wellbore
// pressure p(t). All quantities SI; the defaults are the paper's problem (§3)
// with docs/fracture.md, "Defaults", where the paper is silent.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace sdgfrac::sdg {

/// Isotropic linear elastic rock, plane strain.
struct Material {
  double youngs_modulus = 20e9;  ///< E [Pa]
  double poisson_ratio = 0.20;   ///< nu
  double density = 2500.0;       ///< rho [kg/m^3]

  double lambda() const { return youngs_modulus * poisson_ratio / ((1 + poisson_ratio) * (1 - 2 * poisson_ratio)); }
  double mu() const { return youngs_modulus / (2 * (1 + poisson_ratio)); }
  double dilatational_speed() const { return std::sqrt((lambda() + 2 * mu()) / density); }  ///< c_d, eq. (1)
  double shear_speed() const { return std::sqrt(mu() / density); }                          ///< c_s, eq. (1)
};

/// The absorbing boundary's dashpot matrix at outward normal n,
/// W = Z_d n n^T + Z_s t t^T (Z = rho c, t the tangent; eq. (2)): a boundary
/// moving at v takes the traction -W v.
inline Eigen::Matrix2d dashpot_matrix(const Material& material, const Eigen::Vector2d& n) {
  const double zd = material.density * material.dilatational_speed(), zs = material.density * material.shear_speed();
  const Eigen::Vector2d t(-n.y(), n.x());
  return zd * n * n.transpose() + zs * t * t.transpose();
}

/// The traction -W v those dashpots put on a boundary moving at v (W as dashpot_matrix).
inline Eigen::Vector2d dashpot_traction(const Material& material, const Eigen::Vector2d& n, const Eigen::Vector2d& v) {
  const double zd = material.density * material.dilatational_speed(), zs = material.density * material.shear_speed();
  const Eigen::Vector2d t(-n.y(), n.x());
  return -(zd * n.dot(v) * n + zs * t.dot(v) * t);
}

/// Far-field in-situ stress, compressive magnitudes: sigma_H along x,
/// sigma_h along y, anisotropy r_s = sigma_H / sigma_h.
struct InSituStress {
  double sigma_h = 2.425e6;  ///< minimum horizontal stress magnitude [Pa]
  double anisotropy = 1.0;   ///< r_s
  double sigma_H() const { return anisotropy * sigma_h; }
};

/// Wellbore pressure p(t) = p_max min(t / t_r, 1) on the wall and perforation faces.
struct Loading {
  double peak_pressure = 80e6;          ///< p_max [Pa] (not given by the paper; docs/fracture.md, "Defaults")
  double ramp_time = 100e-6;            ///< t_r [s]
  bool pressure_in_new_cracks = false;  ///< pressure also in new cracks connected to the wellbore
  double pressure(double t) const { return peak_pressure * std::min(t / ramp_time, 1.0); }
};

}  // namespace sdgfrac::sdg
