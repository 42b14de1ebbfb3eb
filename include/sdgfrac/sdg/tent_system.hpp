#pragma once
// The linear system of one tent: one block row per tetrahedron k,
//     D_k c_k + sum_j C_kj c_{o(k,j)} = r_k,
// D_k the tetrahedron's own operator (ND x ND), r_k its inflow and boundary
// data, C_kj the coupling through its vertical facet j (0: over edge VA,
// 1: over edge VB) to the tetrahedron o(k, j) across it in the same tent.
//
// The couplings are low rank and stored factored, C_kj = U_kj V_kj^T: the
// Riemann targets see the neighbour only through its facet trace, and the
// bonded targets (3) only through the one characteristic combination the
// neighbour sends into the edge (s + Z v from side -, s - Z v from side +,
// 2 components per point), so V_kj^T c_o = (F^T (c_o at face function m))_m
// with F^T of r = 2 rows (bonded) or 4 rows (general affine targets).
//
// solve(): capacitance (Woodbury) form. With y_kj = V_kj^T c_o,
//     c_k = D_k^-1 r_k - sum_j D_k^-1 U_kj y_kj,
//     y_kj + V_kj^T sum_j' D_o^-1 U_oj' y_oj' = V_kj^T D_o^-1 r_o,
// a system of size sum r * nf (72 for p = 1 around a vertex of degree 6)
// instead of 5 nb n (120). Grouping the y of both sides of each facet, it
// is block tridiagonal around the star (cyclic around an interior vertex):
// it is eliminated group by group in ring order (partial-pivoting LU of each
// diagonal group block), which fills only the last group's row and column.
// solve_dense() assembles and factors the full matrix, for tests.
#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

namespace sdgfrac::sdg {

template <int ND, int NF>
class TentSystem {
 public:
  using Block = Eigen::Matrix<double, ND, ND>;
  using Vector = Eigen::Matrix<double, ND, 1>;
  using Factor = Eigen::Matrix<double, ND, Eigen::Dynamic, 0, ND, 4 * NF>;  ///< U: ND x r nf
  using Characteristic = Eigen::Matrix<double, 4, 5>;                      ///< F^T, r rows used

  struct Coupling {
    int other = -1;                    ///< o(k, j), -1 = none
    int rank = 0;                      ///< r
    Characteristic ft;                 ///< F^T
    std::array<int, NF> functions{};   ///< the neighbour's face functions on the facet
    Factor u;                          ///< columns (m, c): face function m, characteristic c
  };

  void reset(int n);
  int size() const { return n_; }
  Block& diagonal(int k) { return diag_[k]; }
  Vector& rhs(int k) { return rhs_[k]; }
  Coupling& coupling(int k, int j) { return coupling_[2 * k + j]; }
  /// Starts coupling (k, j) to `other` with rank r and characteristic map F^T (zeroes U).
  Coupling& begin_coupling(int k, int j, int other, int rank, const Characteristic& ft,
                           const std::array<int, NF>& functions);

  /// The tetrahedron across facet j of k (-1 on the boundary), coupled or not:
  /// the ring order of the star, used to order the capacitance elimination.
  void set_neighbour(int k, int j, int other) { across_[2 * k + j] = other; }
  void solve();        ///< capacitance form (see above)
  void solve_dense();  ///< the full matrix, partial-pivoting LU (reference)
  const Vector& solution(int k) const { return x_[k]; }

 private:
  int n_ = 0;
  std::vector<Block> diag_;
  std::vector<Vector> rhs_, x_, z_;
  std::vector<Coupling> coupling_;
  std::vector<int> across_;                       ///< 2 per tetrahedron
  // Group elimination of the capacitance system.
  std::vector<std::vector<int>> group_rows_;
  void solve_capacitance_by_groups(int size);
  std::vector<Factor> zu_;                        ///< D_k^-1 U_kj
  std::vector<Eigen::PartialPivLU<Block>> lu_;
  std::vector<int> offset_;                       ///< row of y_kj in the capacitance system
  Eigen::MatrixXd cap_;
  Eigen::VectorXd cap_rhs_, y_;
};

}  // namespace sdgfrac::sdg
