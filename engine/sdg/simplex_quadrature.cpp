// Collapsed Gauss-Legendre rules on simplices (Stroud's conical product).
// The Duffy map x = u, y = v (1 - u) [, z = w (1 - u)(1 - v)] turns a
// polynomial of total degree d into one of degree <= d + (dim - 1) in u,
// times the Jacobian; n = ceil((d + dim) / 2) Gauss points per direction
// integrate it exactly.
#include "sdgfrac/sdg/simplex_quadrature.hpp"

#include <cmath>
#include <stdexcept>

namespace sdgfrac::sdg {

void gauss_legendre_unit(int n, std::vector<double>& nodes, std::vector<double>& weights) {
  if (n < 1) throw std::invalid_argument("gauss_legendre_unit: n < 1");
  nodes.assign(n, 0.0);
  weights.assign(n, 0.0);
  const double pi = std::acos(-1.0);
  for (int i = 0; i < n; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));  // initial guess for root i of P_n on [-1, 1]
    double dp = 1.0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double pk = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = pk;
      }
      if (n == 1) p0 = 1.0, p1 = x;
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::abs(dx) < 1e-16) break;
    }
    nodes[i] = 0.5 * (1 - x);
    weights[i] = 1.0 / ((1 - x * x) * dp * dp);  // 2/((1-x^2)P'^2) on [-1,1], halved for [0,1]
  }
}

SimplexQuadrature triangle_quadrature(int degree) {
  if (degree < 0) throw std::invalid_argument("triangle_quadrature: negative degree");
  const int n = (degree + 2 + 1) / 2;
  std::vector<double> x, w;
  gauss_legendre_unit(n, x, w);
  SimplexQuadrature q;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = x[i], v = x[j] * (1 - x[i]);
      q.points.emplace_back(1 - u - v, u, v, 0.0);
      q.weights.push_back(2.0 * w[i] * w[j] * (1 - x[i]));  // area of the reference triangle is 1/2
    }
  return q;
}

SimplexQuadrature tetrahedron_quadrature(int degree) {
  if (degree < 0) throw std::invalid_argument("tetrahedron_quadrature: negative degree");
  const int n = (degree + 3 + 1) / 2;
  std::vector<double> x, w;
  gauss_legendre_unit(n, x, w);
  SimplexQuadrature q;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double u = x[i], v = x[j] * (1 - u), z = x[k] * (1 - u) * (1 - x[j]);
        q.points.emplace_back(1 - u - v - z, u, v, z);
        q.weights.push_back(6.0 * w[i] * w[j] * w[k] * (1 - u) * (1 - u) * (1 - x[j]));  // volume 1/6
      }
  return q;
}

}  // namespace sdgfrac::sdg
