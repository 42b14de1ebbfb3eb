#pragma once
// Partial-pivoting LU of a small square matrix of compile-time size N, and
// the solve of several right-hand sides at once, stored row-major (N x C):
// the inner loops then run along a row of the right-hand sides with a
// compile-time length, which the compiler unrolls and vectorises. Eigen's
// PartialPivLU takes its generic blocked path (packing, gebp) for matrix
// right-hand sides even at fixed size, which costs more than the
// arithmetic at these sizes (docs/performance.md, "## SDG tent solve").
//
// Same algorithm as LAPACK dgetf2 / Eigen's unblocked LU: at step k the
// largest |a_ik|, i >= k, is the pivot; rows are interchanged, L stored
// below the diagonal (unit diagonal), U on and above it. Row-major storage.
#include <array>
#include <cmath>

#include <Eigen/Core>

namespace sdgfrac::sdg {

template <int N>
class SmallLU {
 public:
  using Matrix = Eigen::Matrix<double, N, N, Eigen::RowMajor>;

  /// Factors a (row-major: row interchanges and row updates are contiguous).
  /// A zero pivot is left in place: the solve then yields non-finite
  /// values, which the caller detects.
  void compute(const Matrix& a) {
    lu_ = a;
    double* m = lu_.data();
    for (int k = 0; k < N; ++k) {
      int p = k;
      double big = std::abs(m[N * k + k]);
      for (int i = k + 1; i < N; ++i) {
        const double v = std::abs(m[N * i + k]);
        if (v > big) big = v, p = i;
      }
      pivot_[k] = p;
      if (p != k) swap_rows<N>(m + N * k, m + N * p);
      const double d = m[N * k + k];
      inverse_diagonal_[k] = 1.0 / d;
      if (d == 0) continue;
      // For N <= 32: row k of U with zeros at columns <= k, so that the
      // update of a row runs over the whole row (compile-time length, no
      // remainder code) and leaves columns <= k unchanged (a - l 0 = a).
      // Above, the shorter loop over the columns > k wins.
      const double* mk = m + N * k;
      if constexpr (N <= 32) {
        alignas(64) double u[N];
        for (int j = 0; j < N; ++j) u[j] = j > k ? mk[j] : 0.0;
        for (int i = k + 1; i < N; ++i) {
          double* mi = m + N * i;
          const double l = mi[k] / d;
          for (int j = 0; j < N; ++j) mi[j] -= l * u[j];
          mi[k] = l;  // after the row update: a scalar store just before it would stall its vector loads
        }
      } else {
        for (int i = k + 1; i < N; ++i) {
          double* mi = m + N * i;
          const double l = mi[k] / d;
          mi[k] = l;
          for (int j = k + 1; j < N; ++j) mi[j] -= l * mk[j];
        }
      }
    }
  }

  /// Overwrites the N x C row-major right-hand sides b (row stride C) with
  /// A^-1 b.
  template <int C>
  void solve_in_place(double* b) const {
    const double* m = lu_.data();
    for (int k = 0; k < N; ++k)
      if (pivot_[k] != k) swap_rows<C>(b + C * k, b + C * pivot_[k]);
    // L y = P b (unit lower), by rows: y_i = b_i - sum_{k<i} l_ik y_k; the
    // row being formed stays in registers.
    for (int i = 1; i < N; ++i) {
      double acc[C];
      double* bi = b + C * i;
      const double* li = m + N * i;
      for (int c = 0; c < C; ++c) acc[c] = bi[c];
      for (int k = 0; k < i; ++k) {
        const double l = li[k];
        const double* bk = b + C * k;
        for (int c = 0; c < C; ++c) acc[c] -= l * bk[c];
      }
      for (int c = 0; c < C; ++c) bi[c] = acc[c];
    }
    // U x = y, by rows from the bottom: x_i = (y_i - sum_{k>i} u_ik x_k) / u_ii.
    for (int i = N - 1; i >= 0; --i) {
      double acc[C];
      double* bi = b + C * i;
      const double* ui = m + N * i;
      for (int c = 0; c < C; ++c) acc[c] = bi[c];
      for (int k = i + 1; k < N; ++k) {
        const double u = ui[k];
        const double* bk = b + C * k;
        for (int c = 0; c < C; ++c) acc[c] -= u * bk[c];
      }
      const double s = inverse_diagonal_[i];
      for (int c = 0; c < C; ++c) bi[c] = acc[c] * s;
    }
  }

  const Matrix& factors() const { return lu_; }

 private:
  template <int C>
  static void swap_rows(double* x, double* y) {
    for (int c = 0; c < C; ++c) std::swap(x[c], y[c]);
  }

  Matrix lu_;
  std::array<int, N> pivot_{};
  std::array<double, N> inverse_diagonal_{};
};

}  // namespace sdgfrac::sdg
