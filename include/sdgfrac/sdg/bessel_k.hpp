#pragma once
// Modified Bessel functions of the second kind K_0, K_1 of a complex argument,
// for the Laplace-domain solution of the pressurised cavity
// (pressurised_cavity.hpp, docs/verification-sdg.md "Pressurised cavity").
//
// From the integral representation K_nu(z) = (1/2) int_{-inf}^{inf}
// exp(-z cosh u) cosh(nu u) du (Re z > 0), on the path
// u(v) = v - i arg(z) tanh(v), v real: there z cosh u is real and positive at
// both ends, so the integrand decays doubly exponentially for every z of the
// cut plane |arg z| < pi, and the path integral is the analytic continuation
// of K_nu to it (the left half-plane that Talbot's contour visits included).
// The trapezoidal rule on the smooth, doubly decaying integrand converges
// geometrically.
#include <complex>

namespace sdgfrac::sdg {

using Complex = std::complex<double>;

/// e^z K_nu(z) for nu = 0 or 1 and z != 0 off the cut (|arg z| < pi; a z on
/// the negative real axis is taken from above). The scaling keeps the value
/// representable for large |z|.
Complex scaled_bessel_k(int nu, Complex z);

}  // namespace sdgfrac::sdg
