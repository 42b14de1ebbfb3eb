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
// instead of 5 nb n (120). D_k is factored once (partial-pivoting LU) and
// applied to [r_k, U_k0, U_k1] together. Ordering the y_kj by the ring of
// the star (the two sides of each facet next to each other), every y_kj
// couples only to its neighbours in that order (cyclic around an interior
// vertex): the system is eliminated block by block (one r nf block per
// coupling, partial-pivoting LU of each diagonal block, which starts as
// the identity), which fills only a band and the last block row and column.
// solve_dense() assembles and factors the full matrix, for tests.
#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "sdgfrac/sdg/small_lu.hpp"

namespace sdgfrac::sdg {

template <int ND, int NF>
class TentSystem {
 public:
  using Block = Eigen::Matrix<double, ND, ND, Eigen::RowMajor>;  ///< row-major, as SmallLU factors it
  using Vector = Eigen::Matrix<double, ND, 1>;
  using Factor = Eigen::Matrix<double, ND, Eigen::Dynamic, 0, ND, 4 * NF>;  ///< U: ND x r nf
  using Characteristic = Eigen::Matrix<double, 4, 5>;                       ///< F^T, r rows used

  struct Coupling {
    int other = -1;                   ///< o(k, j), -1 = none
    int rank = 0;                     ///< r
    Characteristic ft;                ///< F^T
    std::array<int, NF> functions{};  ///< the neighbour's face functions on the facet
    Factor u;                         ///< columns (m, c): face function m, characteristic c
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
  std::vector<Vector> rhs_, x_;
  std::vector<Coupling> coupling_;
  std::vector<int> across_;  ///< 2 per tetrahedron
  // Capacitance system, one block per coupling in ring order.
  std::vector<int> ring_;               ///< couplings s in elimination order
  std::vector<int> position_;           ///< s -> index in ring_, -1 = none
  std::vector<int> columns_;            ///< per k: columns of [r_k, U_k0, U_k1]
  std::vector<int> first_column_;       ///< per s: its first column in that block
  std::vector<double> solved_;          ///< per k: D_k^-1 [r_k, U_k0, U_k1], ND x columns, row-major
  std::vector<std::size_t> solved_at_;  ///< per k: offset in solved_
  std::vector<int> offset_;             ///< per s: row of y_s in y_
  std::vector<double> y_;
  SmallLU<ND> lu_;
  void order_ring();
  template <int C>
  void solve_block(int k);
  template <int C>
  void finish_block(int k);
  template <class Mat>
  void solve_capacitance();
};

}  // namespace sdgfrac::sdg
