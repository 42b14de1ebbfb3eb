// e^z K_nu(z) of a complex argument by the trapezoidal rule on a steepest-
// descent-like path (bessel_k.hpp).
#include "sdgfrac/sdg/bessel_k.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sdgfrac::sdg {

namespace {

/// Integrand of e^z K_nu(z) = (1/2) int exp(-z (cosh u - 1)) cosh(nu u) du/dv dv
/// at v, on the path u(v) = v - i alpha tanh(v), alpha = arg z.
Complex path_integrand(int nu, Complex z, double alpha, double v) {
  const double th = std::tanh(v);
  const Complex u(v, -alpha * th);
  const Complex du(1.0, -alpha * (1.0 - th * th));
  const Complex half_sinh = std::sinh(0.5 * u);
  const Complex cosh_minus_one = 2.0 * half_sinh * half_sinh;  // cosh u - 1 without cancellation
  const Complex weight = nu == 0 ? Complex(1.0) : std::cosh(u);
  return std::exp(-z * cosh_minus_one) * weight * du;
}

/// True once the integrand is negligible (|exp(-z (cosh u - 1)) cosh(nu u)| < e^-40
/// relative to the O(1) value at v = 0, with margin for K_1 ~ 1/z at small z).
bool negligible(Complex z, double alpha, double v) {
  const Complex u(v, -alpha * std::tanh(v));
  const Complex half_sinh = std::sinh(0.5 * u);
  const double decay = std::real(z * 2.0 * half_sinh * half_sinh);
  return decay - std::abs(v) > 45.0;
}

}  // namespace

Complex scaled_bessel_k(int nu, Complex z) {
  if (nu != 0 && nu != 1) throw std::invalid_argument("scaled_bessel_k: nu must be 0 or 1");
  if (z == Complex(0.0)) throw std::invalid_argument("scaled_bessel_k: z = 0");
  const double alpha = std::arg(z);
  // The integrand is analytic in a strip of half-width ~ pi/4 about the path
  // (the poles of tanh at +-i pi/2, the turning of the path): h = 1/16 gives
  // a discretisation error ~ exp(-2 pi (pi/4) / h) ~ 1e-14. For large |z| it
  // is a Gaussian of width ~ |z|^-1/2 about v = 0, which h must resolve.
  const double h = std::min(1.0 / 16.0, 0.25 / std::sqrt(std::abs(z)));
  Complex sum = path_integrand(nu, z, alpha, 0.0);
  for (int side : {1, -1}) {
    for (int j = 1;; ++j) {
      const double v = side * j * h;
      sum += path_integrand(nu, z, alpha, v);
      if (negligible(z, alpha, v)) break;
      if (j > 100000) throw std::runtime_error("scaled_bessel_k: no decay");
    }
  }
  return 0.5 * h * sum;
}

}  // namespace sdgfrac::sdg
