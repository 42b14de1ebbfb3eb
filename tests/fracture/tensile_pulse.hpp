#pragma once
// The incident wave of the crack-line tests: a sin^2 tensile pulse of
// displacement amplitude 1e-5 m on [0.1, 0.4] at t = 0, moving +x towards a
// line of crack edges at x = 0.5 (peak sigma_xx = (lambda + 2 mu) amplitude
// = 0.22 MPa for the reference material).
#include <cmath>

namespace sdgfrac::fracture::pulse_test {

inline constexpr double amplitude = 1e-5, width = 0.3, x_crack = 0.5;

inline double pulse(double xi) {
  const double a = 0.1;
  if (xi <= a || xi >= a + width) return 0.0;
  const double s = std::sin(M_PI * (xi - a) / width);
  return amplitude * s * s;
}

}  // namespace sdgfrac::fracture::pulse_test
