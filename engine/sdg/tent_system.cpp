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
  }
  for (int k = 0; k < 2 * n; ++k) coupling_[k].other = -1;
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
    cap_lu_.compute(cap_);
    y_ = cap_lu_.solve(cap_rhs_);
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
