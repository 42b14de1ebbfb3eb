#pragma once
// Exact plane-wave solutions of 2D isotropic elastodynamics, for
// verification. With xi = d.x - c t and a profile w(xi):
//   P wave (c = c_d):  v = -c_d w d,  sigma = w (lambda I + 2 mu d ⊗ d)
//   S wave (c = c_s):  v = -c_s w p,  sigma = mu w (p ⊗ d + d ⊗ p),  p ⊥ d
// (from u = d g(xi), resp. p g(xi), with w = g'). Both satisfy
// rho dv/dt = div sigma and S d(sigma)/dt = sym grad v exactly.
#include <cmath>
#include <functional>

#include "sdgfrac/sdg/elastic_state.hpp"

namespace sdgfrac::sdg {

enum class WaveType { pressure, shear };

struct PlaneWave {
  ElasticMedium medium;
  WaveType type = WaveType::pressure;
  double angle = 0;                       ///< propagation direction d = (cos, sin)
  std::function<double(double)> profile;  ///< w(xi), dimensionless strain

  double speed() const { return type == WaveType::pressure ? medium.dilatational_speed() : medium.shear_speed(); }

  State operator()(const Eigen::Vector2d& x, double t) const {
    const Eigen::Vector2d d(std::cos(angle), std::sin(angle));
    const Eigen::Vector2d p(-d.y(), d.x());
    const double c = speed();
    const double w = profile(d.dot(x) - c * t);
    State q;
    if (type == WaveType::pressure) {
      q << w * (medium.lambda + 2 * medium.mu * d.x() * d.x()), w * (medium.lambda + 2 * medium.mu * d.y() * d.y()),
          w * 2 * medium.mu * d.x() * d.y(), -c * w * d.x(), -c * w * d.y();
    } else {
      q << w * medium.mu * 2 * p.x() * d.x(), w * medium.mu * 2 * p.y() * d.y(),
          w * medium.mu * (p.x() * d.y() + p.y() * d.x()), -c * w * p.x(), -c * w * p.y();
    }
    return q;
  }
};

}  // namespace sdgfrac::sdg
