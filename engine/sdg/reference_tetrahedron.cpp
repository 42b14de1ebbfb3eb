// Reference-element data of the spacetime Bernstein basis (see header).
#include "sdgfrac/sdg/reference_tetrahedron.hpp"

#include "sdgfrac/sdg/simplex_quadrature.hpp"

namespace sdgfrac::sdg {

template <int P>
ReferenceTetrahedron<P>::ReferenceTetrahedron() {
  const auto alphas = tet_multi_indices(P);
  const auto betas = triangle_multi_indices(P);

  // Volume integrals: d/dxi_m = d/dlambda_m - d/dlambda_0 (lambda_m = xi_m).
  const SimplexQuadrature vol = tetrahedron_quadrature(2 * P);
  for (auto& d : derivative) d.setZero();
  for (std::size_t q = 0; q < vol.points.size(); ++q) {
    const Eigen::VectorXd phi = tet_bernstein(P, vol.points[q]);
    const Eigen::MatrixXd dl = tet_bernstein_lambda_derivatives(P, vol.points[q]);
    for (int m = 0; m < 3; ++m) {
      const Eigen::VectorXd dxi = dl.col(m + 1) - dl.col(0);
      derivative[m] += vol.weights[q] * phi * dxi.transpose();
    }
  }

  const SimplexQuadrature tri = triangle_quadrature(2 * P + 2);
  face_mass.setZero();
  for (std::size_t q = 0; q < tri.points.size(); ++q) {
    const Eigen::VectorXd psi = triangle_bernstein(P, tri.points[q].head<3>());
    face_mass += tri.weights[q] * psi * psi.transpose();
  }

  for (int k = 0; k < 4; ++k) {
    std::array<int, 3> fv{};  // the face's vertices, ascending
    for (int i = 0, n = 0; i < 4; ++i)
      if (i != k) fv[n++] = i;
    for (int l = 0; l < nf; ++l) {
      std::array<int, 4> alpha{0, 0, 0, 0};
      for (int i = 0; i < 3; ++i) alpha[fv[i]] = betas[l][i];
      face_functions[k][l] = tet_index(P, alpha);
    }
    FaceRule& rule = face_rules[k];
    rule.face_basis.resize(nf, static_cast<Eigen::Index>(tri.points.size()));
    for (std::size_t q = 0; q < tri.points.size(); ++q) {
      Eigen::Vector4d l = Eigen::Vector4d::Zero();
      for (int i = 0; i < 3; ++i) l[fv[i]] = tri.points[q][i];
      rule.points.push_back(l);
      rule.weights.push_back(tri.weights[q]);
      rule.face_basis.col(static_cast<Eigen::Index>(q)) = triangle_bernstein(P, tri.points[q].head<3>());
    }
  }

  for (int r = 0; r < 3; ++r)
    for (int l = 0; l < nf; ++l) {
      const auto& g = betas[l];
      std::array<int, 3> bottom{}, top{};
      bottom[r] = g[0], bottom[(r + 1) % 3] = g[1], bottom[(r + 2) % 3] = g[2];  // over (V, A, B)
      top[(r + 1) % 3] = g[0], top[(r + 2) % 3] = g[1], top[r] = g[2];           // over (A, B, V)
      bottom_to_mesh[r][l] = triangle_index(P, bottom);
      top_to_mesh[r][l] = triangle_index(P, top);
    }
}

template struct ReferenceTetrahedron<1>;
template struct ReferenceTetrahedron<2>;
template struct ReferenceTetrahedron<3>;

}  // namespace sdgfrac::sdg
