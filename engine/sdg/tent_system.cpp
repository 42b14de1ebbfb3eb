// Direct solve of the tent system (see tent_system.hpp).
#include "sdgfrac/sdg/tent_system.hpp"

#include <Eigen/Dense>
#include <stdexcept>

#include "sdgfrac/sdg/bernstein_basis.hpp"

namespace sdgfrac::sdg {

template <int ND>
void TentSystem<ND>::reset(int n) {
  n_ = n;
  if (static_cast<int>(diag_.size()) < n) {
    diag_.resize(n);
    rhs_.resize(n);
    x_.resize(n);
    coupling_.resize(2 * n);
    neighbour_.resize(2 * n);
  }
  for (int k = 0; k < 2 * n; ++k) neighbour_[k] = -1;
}

template <int ND>
typename TentSystem<ND>::Block& TentSystem<ND>::coupling(int k, int j, int other) {
  const int slot = 2 * k + j;
  if (neighbour_[slot] != other) {
    neighbour_[slot] = other;
    coupling_[slot].setZero();
  }
  return coupling_[slot];
}

template <int ND>
void TentSystem<ND>::solve() {
  const int n = n_;
  const int size = n * ND;
  dense_.setZero(size, size);
  dense_rhs_.resize(size);
  for (int k = 0; k < n; ++k) {
    dense_.block(k * ND, k * ND, ND, ND) = diag_[k];
    dense_rhs_.segment(k * ND, ND) = rhs_[k];
    for (int j = 0; j < 2; ++j) {
      const int other = neighbour_[2 * k + j];
      if (other >= 0) dense_.block(k * ND, other * ND, ND, ND) += coupling_[2 * k + j];
    }
  }
  const Eigen::VectorXd x = dense_.partialPivLu().solve(dense_rhs_);
  for (int k = 0; k < n; ++k) x_[k] = x.segment(k * ND, ND);
  if (!x.allFinite()) throw std::runtime_error("tent solve: non-finite solution");
}

template class TentSystem<5 * tet_basis_size(1)>;
template class TentSystem<5 * tet_basis_size(2)>;
template class TentSystem<5 * tet_basis_size(3)>;

}  // namespace sdgfrac::sdg
