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
    int p = 0;  // the pivot of step k: the first i >= k with the largest |a_ik|
    double big = 0;
    search_pivot(m, 0, p, big);
    for (int k = 0; k < N; ++k) {
      pivot_[k] = p;
      if (p != k) swap_rows<N>(m + N * k, m + N * p);
      const double d = m[N * k + k];
      inverse_diagonal_[k] = 1.0 / d;
      if (d == 0) {
        if (k + 1 < N) search_pivot(m, k + 1, p, big);
        continue;
      }
      // For N <= 32: row k of U with zeros at columns <= k, so that the
      // update of a row runs over the whole row (compile-time length, no
      // remainder code) and leaves columns <= k unchanged (a - l 0 = a).
      // Above, the shorter loop over the columns > k wins. The pivot search
      // of step k + 1 runs along with the update, row by row as each is
      // done (the same comparisons in the same order as a search after
      // it, so the same pivots), instead of a dependent chain between steps.
      const double* mk = m + N * k;
      if constexpr (N <= 32) {
        alignas(64) double u[N];
        for (int j = 0; j < N; ++j) u[j] = j > k ? mk[j] : 0.0;
        // The update starts at the first group of 4 columns that holds a
        // column > k (the columns before are all zero in u).
        switch ((k + 1) / 4) {
          case 0: update_rows<0>(m, k, d, u, p, big); break;
          case 1: update_rows<1>(m, k, d, u, p, big); break;
          case 2: update_rows<2>(m, k, d, u, p, big); break;
          case 3: update_rows<3>(m, k, d, u, p, big); break;
          case 4: update_rows<4>(m, k, d, u, p, big); break;
          case 5: update_rows<5>(m, k, d, u, p, big); break;
          case 6: update_rows<6>(m, k, d, u, p, big); break;
          default: update_rows<7>(m, k, d, u, p, big); break;
        }
      } else {
        for (int i = k + 1; i < N; ++i) {
          double* mi = m + N * i;
          const double l = mi[k] / d;
          mi[k] = l;
          for (int j = k + 1; j < N; ++j) mi[j] -= l * mk[j];
          consider_pivot(mi, k + 1, i, p, big);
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
  /// Rows i > k of step k (N <= 32): a_i -= l_ik u_k over the columns from
  /// 4 G on (u_k is zero before them, so they would be unchanged), then l_ik
  /// stored, and row i considered as the pivot of step k + 1.
  /// The multipliers l_ik = a_ik / d of all rows first, by vector divisions
  /// (IEEE division is exact whether scalar or vector: the same l_ik): the
  /// divider then takes one instruction per 4 rows instead of one per row.
  template <int G>
  static void update_rows(double* m, int k, double d, const double* u, int& p, double& big) {
    constexpr int first = 4 * G < N ? 4 * G : 0;
    alignas(64) double ls[N];
    for (int i = first; i < N; ++i) ls[i] = m[N * i + k];  // rows first..k: computed, not used
    for (int i = first; i < N; ++i) ls[i] /= d;
    for (int i = k + 1; i < N; ++i) {
      double* mi = m + N * i;
      const double l = ls[i];
      for (int j = first; j < N; ++j) mi[j] -= l * u[j];
      mi[k] = l;  // after the row update: a scalar store just before it would stall its vector loads
      consider_pivot(mi, k + 1, i, p, big);
    }
  }

  /// Pivot search of step k over the rows i >= k, in order.
  static void search_pivot(const double* m, int k, int& p, double& big) {
    for (int i = k; i < N; ++i) consider_pivot(m + N * i, k, i, p, big);
  }
  /// Row i (its entry mi[k]) as the pivot candidate of step k: the first row
  /// (i = k) starts the search, a later one replaces it only if strictly larger.
  static void consider_pivot(const double* mi, int k, int i, int& p, double& big) {
    const double v = std::abs(mi[k]);
    if (i == k) {
      big = v, p = i;
    } else if (v > big) {
      big = v, p = i;
    }
  }

  template <int C>
  static void swap_rows(double* x, double* y) {
    for (int c = 0; c < C; ++c) std::swap(x[c], y[c]);
  }

  Matrix lu_;
  std::array<int, N> pivot_{};
  std::array<double, N> inverse_diagonal_{};
};

}  // namespace sdgfrac::sdg
