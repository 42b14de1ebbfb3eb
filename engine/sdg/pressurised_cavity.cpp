// Exact response of the pressurised circular cavity (pressurised_cavity.hpp).
#include "sdgfrac/sdg/pressurised_cavity.hpp"

#include <cmath>
#include <stdexcept>

#include "sdgfrac/sdg/bessel_k.hpp"

namespace sdgfrac::sdg {

namespace {

/// Transforms per unit load transform, the front delay e^{-s tau},
/// tau = (r - a) / c_d, taken out: G(s) = e^{s tau} X(r, s) / p(s). With the
/// scaled E_nu(z) = e^z K_nu(z), K_nu(k r) / K_nu(k a) = e^{-k (r - a)} E_nu(k r) / E_nu(k a).
struct DelayFreeTransfer {
  Complex sigma_rr, sigma_tt, u_r;
};

DelayFreeTransfer delay_free_transfer(const PressurisedCavity& cavity, double r, Complex s) {
  const double lambda = cavity.medium.lambda, mu = cavity.medium.mu, a = cavity.radius;
  const Complex k = s / cavity.medium.dilatational_speed();
  const Complex e0a = scaled_bessel_k(0, k * a), e1a = scaled_bessel_k(1, k * a);
  const Complex e0r = scaled_bessel_k(0, k * r), e1r = scaled_bessel_k(1, k * r);
  const Complex wall = (lambda + 2 * mu) * k * e0a + 2 * mu * e1a / a;  // A(s) = p(s) e^{ka} / wall
  return {-((lambda + 2 * mu) * k * e0r + 2 * mu * e1r / r) / wall, (-lambda * k * e0r + 2 * mu * e1r / r) / wall,
          e1r / wall};
}

double front_delay(const PressurisedCavity& cavity, double r) {
  return (r - cavity.radius) / cavity.medium.dilatational_speed();
}

void check(const PressurisedCavity& cavity, double r) {
  if (!(cavity.radius > 0) || !(r >= cavity.radius))
    throw std::invalid_argument("pressurised cavity: needs a > 0 and r >= a");
  if (cavity.load == WallLoad::ramp && !(cavity.ramp_time > 0))
    throw std::invalid_argument("pressurised cavity: a ramp needs t_r > 0");
}

}  // namespace

CavityTransform cavity_transform(const PressurisedCavity& cavity, double r, Complex s) {
  check(cavity, r);
  const DelayFreeTransfer g = delay_free_transfer(cavity, r, s);
  // p(s): p / s (step), p (1 - e^{-s t_r}) / (t_r s^2) (ramp).
  const Complex load = cavity.load == WallLoad::step
                           ? cavity.pressure / s
                           : cavity.pressure * (1.0 - std::exp(-s * cavity.ramp_time)) / (cavity.ramp_time * s * s);
  const Complex delay = std::exp(-s * front_delay(cavity, r));
  const Complex u = g.u_r * load * delay;
  return {g.sigma_rr * load * delay, g.sigma_tt * load * delay, u, s * u};
}

CavityResponse cavity_response(const PressurisedCavity& cavity, double r, double t, InversionMethod method) {
  check(cavity, r);
  const double tau = front_delay(cavity, r);
  // The response to a unit step (power 1) or a unit ramp t H(t) (power 2) of
  // the load, front delay removed, at time t' after the front's arrival.
  auto delayed = [&](int power, double t_after) -> CavityResponse {
    if (t_after <= 0) return {};
    CavityResponse out;
    for (int component = 0; component < 4; ++component) {
      const LaplaceTransform f = [&, component](Complex s) -> Complex {
        const DelayFreeTransfer g = delay_free_transfer(cavity, r, s);
        const Complex per_load = component == 0   ? g.sigma_rr
                                 : component == 1 ? g.sigma_tt
                                 : component == 2 ? g.u_r
                                                  : s * g.u_r;
        return per_load / (power == 1 ? s : s * s);
      };
      const double value = method == InversionMethod::talbot ? invert_talbot(f, t_after) : invert_euler(f, t_after);
      (component == 0 ? out.sigma_rr : component == 1 ? out.sigma_tt : component == 2 ? out.u_r : out.v_r) = value;
    }
    return out;
  };
  const double t_after = t - tau;
  if (cavity.load == WallLoad::step) {
    CavityResponse q = delayed(1, t_after);
    q.sigma_rr *= cavity.pressure, q.sigma_tt *= cavity.pressure, q.u_r *= cavity.pressure, q.v_r *= cavity.pressure;
    return q;
  }
  // Ramp: p [g(t') - g(t' - t_r)] / t_r with g the unit-ramp response.
  const CavityResponse up = delayed(2, t_after), down = delayed(2, t_after - cavity.ramp_time);
  const double scale = cavity.pressure / cavity.ramp_time;
  return {scale * (up.sigma_rr - down.sigma_rr), scale * (up.sigma_tt - down.sigma_tt), scale * (up.u_r - down.u_r),
          scale * (up.v_r - down.v_r)};
}

}  // namespace sdgfrac::sdg
