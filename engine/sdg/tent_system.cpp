// Direct solves of the tent system (see tent_system.hpp).
#include "sdgfrac/sdg/tent_system.hpp"

#include <stdexcept>

#include "sdgfrac/sdg/bernstein_basis.hpp"

namespace sdgfrac::sdg {

template <int ND, int NF>
void TentSystem<ND, NF>::reset(int n) {
  n_ = n;
  if (static_cast<int>(diag_.size()) < n) {
    diag_.resize(n);
    rhs_.resize(n);
    x_.resize(n);
    z_.resize(n);
    lu_.resize(n);
    coupling_.resize(2 * n);
    zu_.resize(2 * n);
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

template <int ND, int NF>
void TentSystem<ND, NF>::solve() {
  const int n = n_;
  int size = 0;
  for (int s = 0; s < 2 * n; ++s) {
    offset_[s] = size;
    if (coupling_[s].other >= 0) size += coupling_[s].rank * NF;
  }
  for (int k = 0; k < n; ++k) {
    lu_[k].compute(diag_[k]);
    z_[k] = lu_[k].solve(rhs_[k]);
    for (int j = 0; j < 2; ++j)
      if (coupling_[2 * k + j].other >= 0) zu_[2 * k + j] = lu_[k].solve(coupling_[2 * k + j].u);
  }
  if (size > 0) {
    cap_.setIdentity(size, size);
    cap_rhs_.resize(size);
    for (int s = 0; s < 2 * n; ++s) {
      const Coupling& c = coupling_[s];
      if (c.other < 0) continue;
      const int o = c.other;
      // y_s = V_s^T c_o: apply F^T to the neighbour's coefficients of each face function.
      for (int m = 0; m < NF; ++m) {
        const int row = offset_[s] + c.rank * m;
        cap_rhs_.segment(row, c.rank) = c.ft.topRows(c.rank) * z_[o].template segment<5>(5 * c.functions[m]);
        for (int j = 0; j < 2; ++j) {
          const int t = 2 * o + j;
          if (coupling_[t].other < 0) continue;
          cap_.block(row, offset_[t], c.rank, coupling_[t].rank * NF) +=
              c.ft.topRows(c.rank) * zu_[t].template middleRows<5>(5 * c.functions[m]);
        }
      }
    }
    solve_capacitance_by_groups(size);
  }
  for (int k = 0; k < n; ++k) {
    x_[k] = z_[k];
    for (int j = 0; j < 2; ++j) {
      const int s = 2 * k + j;
      if (coupling_[s].other >= 0) x_[k] -= zu_[s] * y_.segment(offset_[s], coupling_[s].rank * NF);
    }
    if (!x_[k].allFinite()) throw std::runtime_error("tent solve: non-finite solution");
  }
}

namespace {

/// Block elimination of the capacitance system in group order (see header):
/// partial-pivoting LU of each diagonal block, X_ac = A_aa^-1 A_ac kept in
/// place of A_ac, fill tracked per block.
template <class Mat, class Vec>
void eliminate_groups(const std::vector<std::vector<int>>& groups, const Eigen::MatrixXd& cap,
                      const Eigen::VectorXd& rhs, Eigen::VectorXd& y) {
  const int g = static_cast<int>(groups.size());
  thread_local std::vector<Mat> blocks;
  thread_local std::vector<char> nonzero;
  thread_local std::vector<Vec> b, x;
  thread_local std::vector<Eigen::PartialPivLU<Mat>> lu;
  blocks.resize(static_cast<std::size_t>(g) * g);
  nonzero.assign(static_cast<std::size_t>(g) * g, 0);
  b.resize(g);
  x.resize(g);
  lu.resize(g);
  for (int a = 0; a < g; ++a) {
    const auto& ra = groups[a];
    b[a].resize(static_cast<Eigen::Index>(ra.size()));
    for (std::size_t i = 0; i < ra.size(); ++i) b[a][i] = rhs[ra[i]];
    for (int c = 0; c < g; ++c) {
      const auto& rc = groups[c];
      Mat& blk = blocks[a * g + c];
      blk.resize(static_cast<Eigen::Index>(ra.size()), static_cast<Eigen::Index>(rc.size()));
      bool any = false;
      for (std::size_t i = 0; i < ra.size(); ++i)
        for (std::size_t j = 0; j < rc.size(); ++j) {
          blk(i, j) = cap(ra[i], rc[j]);
          any = any || blk(i, j) != 0.0;
        }
      nonzero[a * g + c] = any || a == c;
    }
  }
  for (int a = 0; a < g; ++a) {
    lu[a].compute(blocks[a * g + a]);
    b[a] = lu[a].solve(b[a]);
    for (int c = a + 1; c < g; ++c)
      if (nonzero[a * g + c]) blocks[a * g + c] = lu[a].solve(blocks[a * g + c]);
    for (int r = a + 1; r < g; ++r) {
      if (!nonzero[r * g + a]) continue;
      const Mat lra = blocks[r * g + a];
      b[r] -= lra * b[a];
      for (int c = a + 1; c < g; ++c)
        if (nonzero[a * g + c]) {
          blocks[r * g + c] -= lra * blocks[a * g + c];
          nonzero[r * g + c] = 1;
        }
    }
  }
  for (int a = g - 1; a >= 0; --a) {
    x[a] = b[a];
    for (int c = a + 1; c < g; ++c)
      if (nonzero[a * g + c]) x[a] -= blocks[a * g + c] * x[c];
  }
  for (int a = 0; a < g; ++a)
    for (std::size_t i = 0; i < groups[a].size(); ++i) y[groups[a][i]] = x[a][i];
}

}  // namespace

template <int ND, int NF>
void TentSystem<ND, NF>::solve_capacitance_by_groups(int size) {
  const int n = n_;
  // Ring order: start where facet 0 has no tetrahedron across (the fan of a
  // boundary vertex), else at 0; walk across facet 1.
  int start = 0;
  for (int k = 0; k < n; ++k)
    if (across_[2 * k] < 0) {
      start = k;
      break;
    }
  group_rows_.clear();
  std::vector<char> grouped(2 * n, 0);
  auto add_rows = [&](std::vector<int>& rows, int s) {
    if (s < 0 || grouped[s] || coupling_[s].other < 0) return;
    grouped[s] = 1;
    for (int i = 0; i < coupling_[s].rank * NF; ++i) rows.push_back(offset_[s] + i);
  };
  for (int step = 0, k = start; step < n && k >= 0; ++step) {
    const int next = across_[2 * k + 1];
    std::vector<int> rows;
    add_rows(rows, 2 * k + 1);
    if (next >= 0) add_rows(rows, 2 * next);
    if (!rows.empty()) group_rows_.push_back(std::move(rows));
    k = next == start ? -1 : next;
  }
  {  // couplings not reached by the walk (should not happen on a conforming star): one more group
    std::vector<int> rows;
    for (int s = 0; s < 2 * n; ++s) add_rows(rows, s);
    if (!rows.empty()) group_rows_.push_back(std::move(rows));
  }
  const int g = static_cast<int>(group_rows_.size());
  bool uniform = true;  // every facet bonded: all groups 2 x (2 nf), fixed-size blocks
  for (const auto& rows : group_rows_) uniform = uniform && rows.size() == 4 * NF;
  y_.resize(size);
  if (uniform)
    eliminate_groups<Eigen::Matrix<double, 4 * NF, 4 * NF>, Eigen::Matrix<double, 4 * NF, 1>>(group_rows_, cap_, cap_rhs_, y_);
  else
    eliminate_groups<Eigen::MatrixXd, Eigen::VectorXd>(group_rows_, cap_, cap_rhs_, y_);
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
