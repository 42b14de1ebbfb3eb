// Plane-strain elastic medium: compliance, flux matrix Phi(N), energy (docs/design.md, "Formulation").
#include "sdgfrac/sdg/elastic_state.hpp"

#include <cmath>
#include <string>

#include "sdgfrac/common/errors.hpp"

namespace sdgfrac::sdg {

double ElasticMedium::dilatational_speed() const { return std::sqrt((lambda + 2 * mu) / density); }
double ElasticMedium::shear_speed() const { return std::sqrt(mu / density); }

Eigen::Vector2d ElasticMedium::impedance() const { return {density * dilatational_speed(), density * shear_speed()}; }

Eigen::Vector3d ElasticMedium::compliance(const Eigen::Vector3d& s) const {
  // Plane strain: sigma = lambda tr(eps) I + 2 mu eps with eps_zz = 0, so
  // tr(sigma) = 2 (lambda + mu) tr(eps) and eps = (sigma - lambda tr(eps) I) / (2 mu).
  const double tr_eps = (s[0] + s[1]) / (2 * (lambda + mu));
  return {(s[0] - lambda * tr_eps) / (2 * mu), (s[1] - lambda * tr_eps) / (2 * mu), s[2] / (2 * mu)};
}

FluxMatrix ElasticMedium::time_matrix() const {
  FluxMatrix a = FluxMatrix::Zero();
  const double k = lambda / (2 * (lambda + mu));
  a(0, 0) = (1 - k) / (2 * mu);
  a(0, 1) = -k / (2 * mu);
  a(1, 0) = -k / (2 * mu);
  a(1, 1) = (1 - k) / (2 * mu);
  a(2, 2) = 1 / (2 * mu);
  a(3, 3) = density;
  a(4, 4) = density;
  return a;
}

FluxMatrix ElasticMedium::flux_matrix(const Eigen::Vector3d& N) const {
  const double nx = N[0], ny = N[1], nt = N[2];
  FluxMatrix phi = nt * time_matrix();
  // - sym(v ⊗ n): rows (xx, yy, xy)
  phi(0, 3) -= nx;
  phi(1, 4) -= ny;
  phi(2, 3) -= 0.5 * ny;
  phi(2, 4) -= 0.5 * nx;
  // - sigma n
  phi(3, 0) -= nx;
  phi(3, 2) -= ny;
  phi(4, 2) -= nx;
  phi(4, 1) -= ny;
  return phi;
}

double ElasticMedium::strain_energy_density(const State& q) const {
  const Eigen::Vector3d eps = compliance(q.head<3>());
  return 0.5 * (q[0] * eps[0] + q[1] * eps[1] + 2 * q[2] * eps[2]);
}

double ElasticMedium::kinetic_energy_density(const State& q) const {
  return 0.5 * density * (q[3] * q[3] + q[4] * q[4]);
}

double ElasticMedium::energy_density(const State& q) const {
  return strain_energy_density(q) + kinetic_energy_density(q);
}

void validate(const Material& m) {
  if (!(m.youngs_modulus > 0))
    throw InputError("material", "material.youngs_modulus", std::to_string(m.youngs_modulus), "must be positive");
  if (!(m.poisson_ratio > -1 && m.poisson_ratio < 0.5))
    throw InputError("material", "material.poisson_ratio", std::to_string(m.poisson_ratio), "must lie in (-1, 0.5)");
  if (!(m.density > 0)) throw InputError("material", "material.density", std::to_string(m.density), "must be positive");
}

}  // namespace sdgfrac::sdg
