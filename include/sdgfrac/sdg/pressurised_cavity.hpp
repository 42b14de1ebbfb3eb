#pragma once
// Exact plane-strain elastodynamic response of a circular cavity of radius a
// in an infinite medium, at rest and unstressed at t = 0, under a wall
// pressure p(t): a step p H(t), or a linear ramp to p over t_r then held.
// Derivation in docs/verification-sdg.md ("Pressurised cavity: exact
// solution"): in the Laplace domain, with k = s / c_d (c_d of eq. (1)),
//   u_r(r, s)     = A(s) K1(k r),
//   sigma_rr(r, s) = -A(s) [ (lambda + 2 mu) k K0(k r) + 2 mu K1(k r) / r ],
//   sigma_tt(r, s) =  A(s) [ -lambda k K0(k r) + 2 mu K1(k r) / r ],
//   v_r(r, s)     = s u_r(r, s),
//   A(s) = p(s) / [ (lambda + 2 mu) k K0(k a) + 2 mu K1(k a) / a ],
// so that sigma_rr(a, s) = -p(s). The delay e^{-s (r - a) / c_d} of the
// P-wave front is taken out before inverting, so the response is exactly
// zero before t = (r - a) / c_d; the rest is inverted numerically
// (laplace_inversion.hpp).
#include <complex>

#include "sdgfrac/sdg/elastic_state.hpp"
#include "sdgfrac/sdg/laplace_inversion.hpp"

namespace sdgfrac::sdg {

enum class WallLoad { step, ramp };

struct PressurisedCavity {
  ElasticMedium medium;
  double radius = 0.1;    ///< a [m]
  double pressure = 1.0;  ///< p [Pa], compressive on the wall
  WallLoad load = WallLoad::step;
  double ramp_time = 0.0;  ///< t_r [s] (ramp only)
};

/// Radial and hoop stress, radial displacement and velocity at (r, t).
struct CavityResponse {
  double sigma_rr = 0, sigma_tt = 0;  ///< [Pa]
  double u_r = 0;                     ///< [m]
  double v_r = 0;                     ///< [m/s]
};

/// Laplace transforms (sigma_rr, sigma_tt, u_r, v_r) at (r, s), load
/// transform and the front delay included.
struct CavityTransform {
  std::complex<double> sigma_rr, sigma_tt, u_r, v_r;
};
CavityTransform cavity_transform(const PressurisedCavity& cavity, double r, std::complex<double> s);

enum class InversionMethod { talbot, euler };

/// The response at r >= a and t >= 0 (zero before the front, t <= (r - a) / c_d).
CavityResponse cavity_response(const PressurisedCavity& cavity, double r, double t,
                               InversionMethod method = InversionMethod::talbot);

}  // namespace sdgfrac::sdg
