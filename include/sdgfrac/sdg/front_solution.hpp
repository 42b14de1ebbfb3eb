#pragma once
// Data on the front (docs/design.md, "Spacetime DG"): every front triangle keeps the solution of
// the spacetime tetrahedron right below it, as the trace of that tetrahedron's
// polynomial on the front triangle (a polynomial of total degree p on the
// triangle, Bernstein coefficients over the mesh triangle's vertices
// (v0, v1, v2)). That trace is all a later tent needs as inflow data and all
// output needs on a flat front; memory is (triangles x 5 x (p+1)(p+2)/2)
// doubles, independent of the simulated time.
//
// Thread safety: a tent solve reads and rewrites only the triangles of its
// star; concurrent tents have disjoint stars.
#include <functional>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/elastic_state.hpp"

namespace sdgfrac::sdg {

class FrontSolution {
 public:
  FrontSolution(int order, std::size_t triangle_count);

  int order() const { return order_; }
  int face_size() const { return face_size_; }  ///< Bernstein functions per triangle
  std::size_t triangle_count() const { return coefficients_.size() / (5 * face_size_); }

  /// Coefficients of triangle t: face_size() blocks of 5 (sxx, syy, sxy, vx, vy).
  double* coefficients(int t) { return coefficients_.data() + static_cast<std::size_t>(t) * 5 * face_size_; }
  const double* coefficients(int t) const {
    return coefficients_.data() + static_cast<std::size_t>(t) * 5 * face_size_;
  }

  /// The state on triangle t at barycentric point (l0, l1, l2) over (v0, v1, v2).
  State evaluate(int t, const Eigen::Vector3d& lambda) const;

  /// L2 projection, triangle by triangle, of a field onto P_p: the initial
  /// front t = 0.
  void project(const mesh::Mesh& mesh, const std::function<State(const mesh::Point&)>& field);

  const std::vector<double>& data() const { return coefficients_; }

 private:
  int order_, face_size_;
  std::vector<double> coefficients_;
};

}  // namespace sdgfrac::sdg
