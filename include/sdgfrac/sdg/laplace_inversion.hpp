#pragma once
// Numerical inversion of the Laplace transform F(s) = int_0^inf f(t) e^{-st} dt
// at one time t > 0, by two independent methods (Abate & Valko 2004,
// "Multi-precision Laplace transform inversion", Int. J. Numer. Meth. Eng. 60;
// Abate & Whitt 2006, "A unified framework for numerically inverting Laplace
// transforms", INFORMS J. Computing 18):
//  - fixed Talbot: the Bromwich integral on Talbot's contour
//    s(theta) = r theta (cot theta + i), -pi < theta < pi, r = 2M / (5t),
//    which winds into the left half-plane (F must be analytic left of the
//    Bromwich line up to the negative real axis and not grow there, so a
//    delay e^{-s tau} must be taken out of F first);
//  - Euler: the Bromwich integral on the line Re s = M ln(10) / (3t) as a
//    Fourier series, summed with Euler (binomial) averaging; F is only
//    evaluated in the right half-plane.
// Both give about 0.6 M significant digits for smooth f and need about M
// digits of arithmetic: M <= ~20 in double precision.
#include <complex>
#include <functional>

namespace sdgfrac::sdg {

using LaplaceTransform = std::function<std::complex<double>(std::complex<double> s)>;

/// f(t) by the fixed-Talbot method with M nodes (f real).
double invert_talbot(const LaplaceTransform& transform, double t, int nodes = 20);

/// f(t) by the Euler method with 2M + 1 nodes (f real).
double invert_euler(const LaplaceTransform& transform, double t, int m = 15);

}  // namespace sdgfrac::sdg
