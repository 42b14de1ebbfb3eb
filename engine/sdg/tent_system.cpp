// Direct solves of the tent system (see tent_system.hpp).
#include "sdgfrac/sdg/tent_system.hpp"

#include <stdexcept>
#include <type_traits>

#include "sdgfrac/sdg/bernstein_basis.hpp"

namespace sdgfrac::sdg {

namespace {
/// Calls f(std::integral_constant<int, C>) for the column count C of a block
/// [r_k, U_k0, U_k1]: 1 + (r_0 + r_1) NF with ranks 0, 2 or 4.
template <int NF, class F>
void with_columns(int columns, F&& f) {
  switch (columns) {
    case 1: return f(std::integral_constant<int, 1>{});
    case 1 + 2 * NF: return f(std::integral_constant<int, 1 + 2 * NF>{});
    case 1 + 4 * NF: return f(std::integral_constant<int, 1 + 4 * NF>{});
    case 1 + 6 * NF: return f(std::integral_constant<int, 1 + 6 * NF>{});
    case 1 + 8 * NF: return f(std::integral_constant<int, 1 + 8 * NF>{});
    default: throw std::logic_error("tent solve: coupling rank must be 0, 2 or 4");
  }
}
}  // namespace

template <int ND, int NF>
void TentSystem<ND, NF>::reset(int n) {
  n_ = n;
  if (static_cast<int>(diag_.size()) < n) {
    diag_.resize(n);
    rhs_.resize(n);
    x_.resize(n);
    columns_.resize(n);
    solved_at_.resize(n);
    coupling_.resize(2 * n);
    position_.resize(2 * n);
    first_column_.resize(2 * n);
    offset_.resize(2 * n);
    across_.resize(2 * n);
  }
  for (int k = 0; k < 2 * n; ++k) coupling_[k].other = -1, across_[k] = -1;
}

template <int ND, int NF>
typename TentSystem<ND, NF>::Coupling& TentSystem<ND, NF>::begin_coupling(int k, int j, int other, int rank,
                                                                          const Characteristic& ft,
                                                                          const std::array<int, NF>& functions) {
  Coupling& c = coupling_[2 * k + j];
  c.other = other;
  c.rank = rank;
  c.ft = ft;
  c.functions = functions;
  c.u.setZero(ND, rank * NF);
  return c;
}

/// D_k^-1 [r_k, U_k0, U_k1] (C columns), row-major in solved_.
template <int ND, int NF>
template <int C>
void TentSystem<ND, NF>::solve_block(int k) {
  double* x = solved_.data() + solved_at_[k];
  for (int j = 0; j < 2; ++j) {
    const Coupling& c = coupling_[2 * k + j];
    if (c.other < 0) continue;
    const int first = first_column_[2 * k + j], cols = c.rank * NF;
    for (int q = 0; q < cols; ++q)
      for (int i = 0; i < ND; ++i) x[C * i + first + q] = c.u(i, q);
  }
  for (int i = 0; i < ND; ++i) x[C * i] = rhs_[k][i];
  lu_.compute(diag_[k]);
  lu_.template solve_in_place<C>(x);
}

template <int ND, int NF>
void TentSystem<ND, NF>::order_ring() {
  const int n = n_;
  // Ring order: start where facet 0 has no tetrahedron across (the fan of a
  // boundary vertex), else at 0; walk across facet 1, taking the two sides
  // of each facet in turn: (k, 1), then (next, 0).
  int start = 0;
  for (int k = 0; k < n; ++k)
    if (across_[2 * k] < 0) {
      start = k;
      break;
    }
  ring_.clear();
  for (int s = 0; s < 2 * n; ++s) position_[s] = -1;
  auto add = [&](int s) {
    if (s < 0 || position_[s] >= 0 || coupling_[s].other < 0) return;
    position_[s] = static_cast<int>(ring_.size());
    ring_.push_back(s);
  };
  for (int step = 0, k = start; step < n && k >= 0; ++step) {
    const int next = across_[2 * k + 1];
    add(2 * k + 1);
    if (next >= 0) add(2 * next);
    k = next == start ? -1 : next;
  }
  for (int s = 0; s < 2 * n; ++s) add(s);  // not reached by the walk (not on a conforming star)
  int rows = 0;
  for (int s : ring_) offset_[s] = rows, rows += coupling_[s].rank * NF;
  if (static_cast<int>(y_.size()) < rows) y_.resize(rows);
}

template <int ND, int NF>
void TentSystem<ND, NF>::solve() {
  const int n = n_;
  std::size_t total = 0;
  bool uniform = true;  // every coupling of rank 2 (bonded facets): fixed-size capacitance blocks
  for (int k = 0; k < n; ++k) {
    int cols = 1;
    for (int j = 0; j < 2; ++j) {
      const Coupling& c = coupling_[2 * k + j];
      first_column_[2 * k + j] = cols;
      if (c.other < 0) continue;
      cols += c.rank * NF;
      uniform = uniform && c.rank == 2;
    }
    columns_[k] = cols;
    solved_at_[k] = total;
    total += static_cast<std::size_t>(ND) * cols;
  }
  if (solved_.size() < total) solved_.resize(total);
  for (int k = 0; k < n; ++k) with_columns<NF>(columns_[k], [&](auto c) { solve_block<decltype(c)::value>(k); });
  order_ring();
  if (!ring_.empty()) {
    if (uniform)
      solve_capacitance<Eigen::Matrix<double, 2 * NF, 2 * NF, Eigen::RowMajor>>();
    else
      solve_capacitance<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, 4 * NF, 4 * NF>>();
  }
  for (int k = 0; k < n; ++k) {
    with_columns<NF>(columns_[k], [&](auto c) { finish_block<decltype(c)::value>(k); });
    if (!x_[k].allFinite()) throw std::runtime_error("tent solve: non-finite solution");
  }
}

/// c_k = D_k^-1 r_k - sum_j D_k^-1 U_kj y_kj = [D_k^-1 r_k, D_k^-1 U_k0, D_k^-1 U_k1] (1, -y_k0, -y_k1).
template <int ND, int NF>
template <int C>
void TentSystem<ND, NF>::finish_block(int k) {
  double w[C];
  w[0] = 1;
  for (int j = 0; j < 2; ++j) {
    const int s = 2 * k + j;
    if (coupling_[s].other < 0) continue;
    const int first = first_column_[s], m = coupling_[s].rank * NF;
    for (int q = 0; q < m; ++q) w[first + q] = -y_[offset_[s] + q];
  }
  const double* x = solved_.data() + solved_at_[k];
  Vector& out = x_[k];
  for (int i = 0; i < ND; ++i) {
    double v = 0;
    for (int c = 0; c < C; ++c) v += x[C * i + c] * w[c];
    out[i] = v;
  }
}

namespace {

/// LU of a diagonal block of the capacitance system: the fixed-size
/// kernel for fixed blocks, Eigen's for blocks of run-time size.
template <class Mat, bool Fixed = Mat::RowsAtCompileTime != Eigen::Dynamic>
struct BlockLU;

template <class Mat>
struct BlockLU<Mat, true> {
  static constexpr int B = Mat::RowsAtCompileTime;
  SmallLU<B> lu;
  void compute(const Mat& a) { lu.compute(a); }  // row-major -> column-major copy
  void solve(Mat& x) const { lu.template solve_in_place<B>(x.data()); }
  template <class Vec>
  void solve_vector(Vec& x) const {
    lu.template solve_in_place<1>(x.data());
  }
};

template <class Mat>
struct BlockLU<Mat, false> {
  using ColMat =
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, Mat::MaxRowsAtCompileTime, Mat::MaxColsAtCompileTime>;
  Eigen::PartialPivLU<ColMat> lu;
  void compute(const Mat& a) { lu.compute(ColMat(a)); }
  void solve(Mat& x) const { x = lu.solve(ColMat(x)); }
  template <class Vec>
  void solve_vector(Vec& x) const {
    x = lu.solve(x);
  }
};

/// out -= l x (fill: out = -l x) for blocks of the capacitance system: by
/// rows with the row in registers at fixed size, Eigen's lazy product otherwise.
template <class Out, class L, class X>
void subtract_product(Out& out, const L& l, const X& x, bool fill) {
  if constexpr (L::RowsAtCompileTime != Eigen::Dynamic && X::RowsAtCompileTime != Eigen::Dynamic) {
    constexpr int B = L::RowsAtCompileTime, C = X::ColsAtCompileTime;
    static_assert(X::IsRowMajor || C == 1);
    for (int i = 0; i < B; ++i) {
      double acc[C];
      for (int c = 0; c < C; ++c) acc[c] = fill ? 0.0 : out.data()[C * i + c];
      for (int k = 0; k < B; ++k) {
        const double lik = l(i, k);
        const double* xk = x.data() + C * k;
        for (int c = 0; c < C; ++c) acc[c] -= lik * xk[c];
      }
      for (int c = 0; c < C; ++c) out.data()[C * i + c] = acc[c];
    }
  } else if (fill) {
    out.noalias() = -l.lazyProduct(x);
  } else {
    out.noalias() -= l.lazyProduct(x);
  }
}

}  // namespace

/// Block elimination of the capacitance system in ring order (see header):
/// LU of each diagonal block, X_ac = A_aa^-1 A_ac kept in place of A_ac,
/// fill tracked per block.
template <int ND, int NF>
template <class Mat>
void TentSystem<ND, NF>::solve_capacitance() {
  using Vec = Eigen::Matrix<double, Mat::RowsAtCompileTime, 1, 0, Mat::MaxRowsAtCompileTime, 1>;
  const int g = static_cast<int>(ring_.size());
  thread_local std::vector<Mat> blocks;
  thread_local std::vector<char> nonzero, identity;
  thread_local std::vector<Vec> b;
  thread_local std::vector<BlockLU<Mat>> lu;
  if (static_cast<int>(b.size()) < g) {
    blocks.resize(static_cast<std::size_t>(g) * g);
    b.resize(g);
    lu.resize(g);
  } else if (blocks.size() < static_cast<std::size_t>(g) * g) {
    blocks.resize(static_cast<std::size_t>(g) * g);
  }
  nonzero.assign(static_cast<std::size_t>(g) * g, 0);
  identity.assign(g, 1);  // diagonal block still I: its LU and solves are skipped (exact)
  // Block row a (coupling s, neighbour o): y_s + V_s^T D_o^-1 sum_t U_t y_t = V_s^T D_o^-1 r_o,
  // V_s^T applying F^T to o's coefficients of each face function on the facet.
  constexpr bool fixed = Mat::RowsAtCompileTime != Eigen::Dynamic;  // all couplings of rank 2
  for (int a = 0; a < g; ++a) {
    const int s = ring_[a];
    const Coupling& c = coupling_[s];
    const int o = c.other, r = fixed ? 2 : c.rank, rows = r * NF;
    const int cols = columns_[o];
    const double* x = solved_.data() + solved_at_[o];
    b[a].resize(rows);
    Mat& diag = blocks[static_cast<std::size_t>(a) * g + a];
    diag.setIdentity(rows, rows);
    nonzero[static_cast<std::size_t>(a) * g + a] = 1;
    for (int j = 0; j < 2; ++j) {
      const int t = 2 * o + j;
      if (coupling_[t].other < 0) continue;
      const std::size_t at = static_cast<std::size_t>(a) * g + position_[t];
      blocks[at].resize(rows, coupling_[t].rank * NF);
      nonzero[at] = 1;
    }
    // Row (m, i): F^T row i against o's rows at face function m, all C columns at once.
    auto rows_of = [&]<int C>(std::integral_constant<int, C>) {
      constexpr int W = C > 0 ? C : 1 + 8 * NF;  // C = 0: run-time width
      const int width_all = C > 0 ? C : cols;
      for (int m = 0; m < NF; ++m) {
        const double* xm = x + static_cast<std::size_t>(width_all) * 5 * c.functions[m];
        for (int i = 0; i < r; ++i) {
          const int row = r * m + i;
          double acc[W];
          for (int q = 0; q < (C > 0 ? C : width_all); ++q) acc[q] = 0;
          for (int d = 0; d < 5; ++d) {
            const double f = c.ft(i, d);
            const double* xd = xm + width_all * d;
            for (int q = 0; q < (C > 0 ? C : width_all); ++q) acc[q] += f * xd[q];
          }
          b[a][row] = acc[0];
          for (int j = 0; j < 2; ++j) {
            const int t = 2 * o + j;
            if (coupling_[t].other < 0) continue;
            Mat& blk = blocks[static_cast<std::size_t>(a) * g + position_[t]];
            const int first = first_column_[t], width = fixed ? 2 * NF : coupling_[t].rank * NF;
            for (int q = 0; q < width; ++q) blk(row, q) = acc[first + q];
          }
        }
      }
    };
    if constexpr (fixed) {
      if (cols == 1 + 4 * NF)
        rows_of(std::integral_constant<int, 1 + 4 * NF>{});
      else
        rows_of(std::integral_constant<int, 0>{});
    } else {
      rows_of(std::integral_constant<int, 0>{});
    }
  }
  for (int a = 0; a < g; ++a) {
    const std::size_t ra = static_cast<std::size_t>(a) * g;
    if (!identity[a]) {
      lu[a].compute(blocks[ra + a]);
      lu[a].solve_vector(b[a]);
      for (int c = a + 1; c < g; ++c)
        if (nonzero[ra + c]) lu[a].solve(blocks[ra + c]);
    }
    for (int r = a + 1; r < g; ++r) {
      const std::size_t rr = static_cast<std::size_t>(r) * g;
      if (!nonzero[rr + a]) continue;
      const Mat lra = blocks[rr + a];
      subtract_product(b[r], lra, b[a], false);
      for (int c = a + 1; c < g; ++c) {
        if (!nonzero[ra + c]) continue;
        subtract_product(blocks[rr + c], lra, blocks[ra + c], !nonzero[rr + c]);
        nonzero[rr + c] = 1;
        if (c == r) identity[r] = 0;
      }
    }
  }
  for (int a = g - 1; a >= 0; --a) {
    const std::size_t ra = static_cast<std::size_t>(a) * g;
    for (int c = a + 1; c < g; ++c)
      if (nonzero[ra + c]) subtract_product(b[a], blocks[ra + c], b[c], false);
    double* y = y_.data() + offset_[ring_[a]];
    for (int i = 0; i < b[a].size(); ++i) y[i] = b[a][i];
  }
}

template <int ND, int NF>
void TentSystem<ND, NF>::solve_dense() {
  const int n = n_;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n * ND, n * ND);
  Eigen::VectorXd b(n * ND);
  for (int k = 0; k < n; ++k) {
    a.block(k * ND, k * ND, ND, ND) = diag_[k];
    b.segment(k * ND, ND) = rhs_[k];
    for (int j = 0; j < 2; ++j) {
      const Coupling& c = coupling_[2 * k + j];
      if (c.other < 0) continue;
      for (int m = 0; m < NF; ++m)
        a.block(k * ND, c.other * ND + 5 * c.functions[m], ND, 5) +=
            c.u.middleCols(c.rank * m, c.rank) * c.ft.topRows(c.rank);
    }
  }
  const Eigen::VectorXd x = a.partialPivLu().solve(b);
  for (int k = 0; k < n; ++k) x_[k] = x.segment(k * ND, ND);
  if (!x.allFinite()) throw std::runtime_error("tent solve: non-finite solution");
}

template class TentSystem<5 * tet_basis_size(1), triangle_basis_size(1)>;
template class TentSystem<5 * tet_basis_size(2), triangle_basis_size(2)>;
template class TentSystem<5 * tet_basis_size(3), triangle_basis_size(3)>;

}  // namespace sdgfrac::sdg
