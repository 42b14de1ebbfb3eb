// The front solution store (see front_solution.hpp).
#include "sdgfrac/sdg/front_solution.hpp"

#include <Eigen/Dense>
#include <stdexcept>
#include <string>

#include "sdgfrac/common/errors.hpp"

#include "sdgfrac/sdg/bernstein_basis.hpp"
#include "sdgfrac/sdg/simplex_quadrature.hpp"

namespace sdgfrac::sdg {

FrontSolution::FrontSolution(int order, std::size_t triangle_count)
    : order_(order), face_size_(triangle_basis_size(order)) {
  if (order < 1 || order > 3)
    throw InputError("numerics", "numerics.order", std::to_string(order),
                     "the spacetime basis degree must be 1, 2 or 3");
  coefficients_.assign(triangle_count * 5 * face_size_, 0.0);
}

State FrontSolution::evaluate(int t, const Eigen::Vector3d& lambda) const {
  const Eigen::VectorXd psi = triangle_bernstein(order_, lambda);
  const double* c = coefficients(t);
  State q = State::Zero();
  for (int j = 0; j < face_size_; ++j) q += psi[j] * Eigen::Map<const State>(c + 5 * j);
  return q;
}

void FrontSolution::project(const mesh::Mesh& mesh, const std::function<State(const mesh::Point&)>& field) {
  if (mesh.triangle_count() != triangle_count())
    throw std::invalid_argument("FrontSolution::project: mesh has a different triangle count");
  const SimplexQuadrature rule = triangle_quadrature(2 * order_ + 4);
  // Mass matrix of the Bernstein basis on the triangle, normalised by its area.
  Eigen::MatrixXd mass = Eigen::MatrixXd::Zero(face_size_, face_size_);
  std::vector<Eigen::VectorXd> psi;
  for (std::size_t q = 0; q < rule.points.size(); ++q) {
    psi.push_back(triangle_bernstein(order_, rule.points[q].head<3>()));
    mass += rule.weights[q] * psi.back() * psi.back().transpose();
  }
  const Eigen::LLT<Eigen::MatrixXd> llt(mass);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const auto& tri = mesh.triangles[t];
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(face_size_, 5);
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const Eigen::Vector4d& l = rule.points[q];
      const mesh::Point x = l[0] * mesh.vertices[tri[0]] + l[1] * mesh.vertices[tri[1]] + l[2] * mesh.vertices[tri[2]];
      rhs += rule.weights[q] * psi[q] * field(x).transpose();
    }
    const Eigen::MatrixXd c = llt.solve(rhs);
    double* out = coefficients(static_cast<int>(t));
    for (int j = 0; j < face_size_; ++j)
      for (int a = 0; a < 5; ++a) out[5 * j + a] = c(j, a);
  }
}

}  // namespace sdgfrac::sdg
