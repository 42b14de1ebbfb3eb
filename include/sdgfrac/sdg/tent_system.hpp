#pragma once
// The linear system of one tent: one block row per tetrahedron,
//     D_k c_k + sum_j C_kj c_{n(k,j)} = r_k,
// with D_k the tetrahedron's own operator, C_kj the coupling through its
// vertical facet j (j = 0: over edge VA, j = 1: over edge VB) to the
// tetrahedron n(k, j) of the same tent across it (bonded targets), r_k the
// inflow and boundary data. Solved directly (see solve()).
#include <vector>

#include <Eigen/Core>

namespace sdgfrac::sdg {

template <int ND>
class TentSystem {
 public:
  using Block = Eigen::Matrix<double, ND, ND>;
  using Vector = Eigen::Matrix<double, ND, 1>;

  void reset(int n);
  int size() const { return n_; }
  Block& diagonal(int k) { return diag_[k]; }
  Vector& rhs(int k) { return rhs_[k]; }
  /// Coupling of tetrahedron k through its facet j to tetrahedron `other` (zeroed by reset).
  Block& coupling(int k, int j, int other);
  /// Solves the system; afterwards solution(k) holds c_k.
  void solve();
  const Vector& solution(int k) const { return x_[k]; }

 private:
  int n_ = 0;
  std::vector<Block> diag_;
  std::vector<Vector> rhs_, x_;
  std::vector<Block> coupling_;     ///< 2 per tetrahedron
  std::vector<int> neighbour_;      ///< 2 per tetrahedron, -1 = none
  Eigen::MatrixXd dense_;
  Eigen::VectorXd dense_rhs_;
};

}  // namespace sdgfrac::sdg
