// Fixed-Talbot and Euler inversion of a Laplace transform (laplace_inversion.hpp).
#include "sdgfrac/sdg/laplace_inversion.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

namespace sdgfrac::sdg {

using Complex = std::complex<double>;

double invert_talbot(const LaplaceTransform& transform, double t, int nodes) {
  if (!(t > 0) || nodes < 2) throw std::invalid_argument("invert_talbot: needs t > 0 and at least 2 nodes");
  const int m = nodes;
  const double r = 2.0 * m / (5.0 * t);
  // f(t) ~ (r/M) [ F(r) e^{rt} / 2 + sum_{k=1}^{M-1} Re( e^{t s_k} F(s_k) (1 + i sigma_k) ) ],
  // theta_k = k pi / M, s_k = r theta_k (cot theta_k + i),
  // sigma_k = theta_k + (theta_k cot theta_k - 1) cot theta_k (ds/dtheta = i r (1 + i sigma)).
  double sum = 0.5 * std::real(transform(Complex(r, 0.0))) * std::exp(r * t);
  for (int k = 1; k < m; ++k) {
    const double theta = k * M_PI / m;
    const double cot = std::cos(theta) / std::sin(theta);
    const Complex s(r * theta * cot, r * theta);
    const double sigma = theta + (theta * cot - 1.0) * cot;
    sum += std::real(std::exp(t * s) * transform(s) * Complex(1.0, sigma));
  }
  return r / m * sum;
}

double invert_euler(const LaplaceTransform& transform, double t, int m) {
  if (!(t > 0) || m < 1) throw std::invalid_argument("invert_euler: needs t > 0 and m >= 1");
  // f(t) ~ (10^{M/3} / t) sum_{k=0}^{2M} eta_k Re F(beta_k / t),
  // beta_k = M ln(10) / 3 + i pi k, eta_k = (-1)^k xi_k with xi_0 = 1/2,
  // xi_k = 1 (1 <= k <= M), xi_2M = 2^-M, xi_{2M-k} = xi_{2M-k+1} + 2^-M binom(M, k) (0 < k < M).
  std::vector<double> xi(2 * m + 1, 1.0);
  xi[0] = 0.5;
  const double two_m = std::ldexp(1.0, -m);
  xi[2 * m] = two_m;
  double binomial = 1.0;  // binom(M, k)
  for (int k = 1; k < m; ++k) {
    binomial = binomial * (m - k + 1) / k;
    xi[2 * m - k] = xi[2 * m - k + 1] + two_m * binomial;
  }
  const double a = m * std::log(10.0) / 3.0;
  double sum = 0;
  for (int k = 0; k <= 2 * m; ++k) {
    const double eta = (k % 2 == 0 ? 1.0 : -1.0) * xi[k];
    sum += eta * std::real(transform(Complex(a, M_PI * k) / t));
  }
  return std::pow(10.0, m / 3.0) / t * sum;
}

}  // namespace sdgfrac::sdg
