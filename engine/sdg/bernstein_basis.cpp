// Bernstein polynomials on triangles and tetrahedra (see bernstein_basis.hpp).
#include "sdgfrac/sdg/bernstein_basis.hpp"

#include <cmath>
#include <stdexcept>

namespace sdgfrac::sdg {
namespace {

double factorial(int n) {
  double f = 1;
  for (int k = 2; k <= n; ++k) f *= k;
  return f;
}

/// x^n for a small non-negative integer n (no std::pow on the hot path).
double int_power(double x, int n) {
  double r = 1;
  for (int k = 0; k < n; ++k) r *= x;
  return r;
}

/// B_alpha(l) = p! / prod(alpha_k!) prod l_k^alpha_k for every multi-index.
template <std::size_t N, class Lambda>
Eigen::VectorXd bernstein_values(int p, const std::vector<std::array<int, N>>& idx, const Lambda& l) {
  Eigen::VectorXd b(idx.size());
  const double pf = factorial(p);
  for (std::size_t i = 0; i < idx.size(); ++i) {
    double v = pf;
    for (std::size_t k = 0; k < N; ++k) v *= int_power(l[k], idx[i][k]) / factorial(idx[i][k]);
    b[i] = v;
  }
  return b;
}

constexpr int cached_degrees = 16;

/// bernstein_values with the multi-indices of degrees below cached_degrees
/// built once (`indices` is tet_multi_indices or triangle_multi_indices).
template <std::size_t N, class Lambda>
Eigen::VectorXd cached_bernstein(int p, std::vector<std::array<int, N>> (*indices)(int), const Lambda& l) {
  static const auto table = [indices] {
    std::vector<std::vector<std::array<int, N>>> t;
    for (int q = 0; q < cached_degrees; ++q) t.push_back(indices(q));
    return t;
  }();
  if (p >= 0 && p < cached_degrees) return bernstein_values(p, table[static_cast<std::size_t>(p)], l);
  return bernstein_values(p, indices(p), l);
}

}  // namespace

std::vector<std::array<int, 4>> tet_multi_indices(int p) {
  if (p < 0) throw std::invalid_argument("tet_multi_indices: negative degree");
  std::vector<std::array<int, 4>> out;
  for (int a0 = p; a0 >= 0; --a0)
    for (int a1 = p - a0; a1 >= 0; --a1)
      for (int a2 = p - a0 - a1; a2 >= 0; --a2) out.push_back({a0, a1, a2, p - a0 - a1 - a2});
  return out;
}

std::vector<std::array<int, 3>> triangle_multi_indices(int p) {
  if (p < 0) throw std::invalid_argument("triangle_multi_indices: negative degree");
  std::vector<std::array<int, 3>> out;
  for (int b0 = p; b0 >= 0; --b0)
    for (int b1 = p - b0; b1 >= 0; --b1) out.push_back({b0, b1, p - b0 - b1});
  return out;
}

int triangle_index(int p, const std::array<int, 3>& beta) {
  const auto all = triangle_multi_indices(p);
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i] == beta) return static_cast<int>(i);
  throw std::invalid_argument("triangle_index: not a multi-index of this degree");
}

int tet_index(int p, const std::array<int, 4>& alpha) {
  const auto all = tet_multi_indices(p);
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i] == alpha) return static_cast<int>(i);
  throw std::invalid_argument("tet_index: not a multi-index of this degree");
}

Eigen::VectorXd tet_bernstein(int p, const Eigen::Vector4d& l) { return cached_bernstein<4>(p, tet_multi_indices, l); }

Eigen::MatrixXd tet_bernstein_lambda_derivatives(int p, const Eigen::Vector4d& l) {
  const auto idx = tet_multi_indices(p);
  Eigen::MatrixXd d = Eigen::MatrixXd::Zero(idx.size(), 4);
  if (p == 0) return d;
  const auto lower = tet_multi_indices(p - 1);
  const Eigen::VectorXd b = tet_bernstein(p - 1, l);
  for (std::size_t i = 0; i < idx.size(); ++i)
    for (int k = 0; k < 4; ++k) {
      if (idx[i][k] == 0) continue;
      auto a = idx[i];
      --a[k];
      // dB^p_alpha / d lambda_k = p B^{p-1}_{alpha - e_k}
      for (std::size_t j = 0; j < lower.size(); ++j)
        if (lower[j] == a) d(i, k) = p * b[j];
    }
  return d;
}

Eigen::VectorXd triangle_bernstein(int p, const Eigen::Vector3d& l) {
  return cached_bernstein<3>(p, triangle_multi_indices, l);
}

}  // namespace sdgfrac::sdg
