// Quadrature exactness, Bernstein basis and the elastic flux matrix.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "sdgfrac/sdg/bernstein_basis.hpp"
#include "sdgfrac/sdg/elastic_state.hpp"
#include "sdgfrac/sdg/plane_wave.hpp"
#include "sdgfrac/sdg/reference_tetrahedron.hpp"
#include "sdgfrac/sdg/simplex_quadrature.hpp"

using namespace sdgfrac::sdg;

namespace {
double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }
}  // namespace

TEST(SimplexQuadrature, TetrahedronRuleIntegratesMonomialsExactlyUpToItsDegree) {
  for (int degree = 0; degree <= 8; ++degree) {
    const SimplexQuadrature rule = tetrahedron_quadrature(degree);
    for (int a = 0; a <= degree; ++a)
      for (int b = 0; a + b <= degree; ++b)
        for (int c = 0; a + b + c <= degree; ++c) {
          double sum = 0;
          for (std::size_t q = 0; q < rule.points.size(); ++q)
            sum += rule.weights[q] * std::pow(rule.points[q][1], a) * std::pow(rule.points[q][2], b) *
                   std::pow(rule.points[q][3], c);
          // int over the unit tetrahedron of x^a y^b z^c = a! b! c! / (a+b+c+3)!, divided by its volume 1/6
          const double exact = 6 * factorial(a) * factorial(b) * factorial(c) / factorial(a + b + c + 3);
          EXPECT_NEAR(sum, exact, 1e-14) << "degree " << degree << " monomial " << a << b << c;
        }
  }
}

TEST(SimplexQuadrature, TriangleRuleIntegratesMonomialsExactlyUpToItsDegree) {
  for (int degree = 0; degree <= 10; ++degree) {
    const SimplexQuadrature rule = triangle_quadrature(degree);
    for (int a = 0; a <= degree; ++a)
      for (int b = 0; a + b <= degree; ++b) {
        double sum = 0;
        for (std::size_t q = 0; q < rule.points.size(); ++q)
          sum += rule.weights[q] * std::pow(rule.points[q][1], a) * std::pow(rule.points[q][2], b);
        const double exact = 2 * factorial(a) * factorial(b) / factorial(a + b + 2);
        EXPECT_NEAR(sum, exact, 1e-14) << "degree " << degree;
      }
  }
}

TEST(SimplexQuadrature, TetrahedronRuleIsNotExactBeyondItsDegree) {
  // The test above can fail: a rule of degree d misses some monomial of degree d + 2.
  const SimplexQuadrature rule = tetrahedron_quadrature(2);
  double sum = 0;
  for (std::size_t q = 0; q < rule.points.size(); ++q) sum += rule.weights[q] * std::pow(rule.points[q][1], 6);
  EXPECT_GT(std::abs(sum - 6 * factorial(6) / factorial(9)), 1e-6);
}

TEST(BernsteinBasis, SizesAndPartitionOfUnity) {
  for (int p = 1; p <= 3; ++p) {
    EXPECT_EQ(static_cast<int>(tet_multi_indices(p).size()), tet_basis_size(p));
    EXPECT_EQ(static_cast<int>(triangle_multi_indices(p).size()), triangle_basis_size(p));
    const Eigen::Vector4d l(0.1, 0.2, 0.3, 0.4);
    EXPECT_NEAR(tet_bernstein(p, l).sum(), 1.0, 1e-14);
    // The sum of all derivatives w.r.t. lambda_k is the derivative of 1 along... each column sums to p
    // (lambda-homogeneous)
    const Eigen::MatrixXd d = tet_bernstein_lambda_derivatives(p, l);
    EXPECT_NEAR((d * l).sum(), p, 1e-12);  // Euler's identity for degree-p homogeneous polynomials
  }
}

TEST(BernsteinBasis, FaceFunctionsRestrictToTriangleBasisAndOthersVanish) {
  const auto& ref = ReferenceTetrahedron<2>::get();
  for (int k = 0; k < 4; ++k) {
    const auto& rule = ref.face_rules[k];
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const Eigen::VectorXd phi = tet_bernstein(2, rule.points[q]);
      double on_face = 0;
      for (int l = 0; l < ref.nf; ++l) {
        EXPECT_NEAR(phi[ref.face_functions[k][l]], rule.face_basis(l, q), 1e-14);
        on_face += phi[ref.face_functions[k][l]];
      }
      EXPECT_NEAR(on_face, 1.0, 1e-14);  // the rest vanish
    }
  }
}

TEST(BernsteinBasis, ReferenceDerivativeMatricesGiveTheMeanGradients) {
  // Columns of derivative[m] sum to (1/|K|) int d(phi_j)/d(xi_m) (partition
  // of unity); for p = 1, phi = lambda: +1 for lambda_{m+1}, -1 for lambda_0.
  const auto& ref = ReferenceTetrahedron<1>::get();
  for (int m = 0; m < 3; ++m) {
    const Eigen::RowVectorXd col_sums = ref.derivative[m].colwise().sum();
    std::array<int, 4> alpha{0, 0, 0, 0};
    alpha[m + 1] = 1;
    EXPECT_NEAR(col_sums[tet_index(1, alpha)], 1.0, 1e-14);
    EXPECT_NEAR(col_sums[tet_index(1, {1, 0, 0, 0})], -1.0, 1e-14);
    EXPECT_NEAR(col_sums.sum(), 0.0, 1e-14);
  }
}

TEST(ElasticState, FluxMatrixIsSymmetricInTheEnergyInnerProductAndTimeBlockIsTheCompliance) {
  sdgfrac::sdg::Material mat;
  const ElasticMedium m = ElasticMedium::from(mat);
  // Weighted inner product: sigma:tau counts the xy component twice.
  Eigen::Matrix<double, 5, 5> w = Eigen::Matrix<double, 5, 5>::Identity();
  w(2, 2) = 2;
  const FluxMatrix phi = m.flux_matrix({0.3, -0.7, 1.1});
  EXPECT_LT((w * phi - (w * phi).transpose()).norm(), 1e-12 * (w * phi).norm());
  // C S = identity: sigma = lambda tr(eps) I + 2 mu eps.
  const Eigen::Vector3d s(-3e6, 1e6, 0.5e6);
  const Eigen::Vector3d e = m.compliance(s);
  EXPECT_NEAR(m.lambda * (e[0] + e[1]) + 2 * m.mu * e[0], s[0], 1e-6);
  EXPECT_NEAR(m.lambda * (e[0] + e[1]) + 2 * m.mu * e[1], s[1], 1e-6);
  EXPECT_NEAR(2 * m.mu * e[2], s[2], 1e-6);
  // Paper values (1): c_d = 2981 m/s, c_s = 1826 m/s.
  EXPECT_NEAR(m.dilatational_speed(), 2981, 1);
  EXPECT_NEAR(m.shear_speed(), 1826, 1);
}

TEST(ElasticState, SpacelikeFluxIsPositiveDefinite) {
  // |n| < n_t / c_d: all characteristics cross the facet one way.
  sdgfrac::sdg::Material mat;
  const ElasticMedium m = ElasticMedium::from(mat);
  Eigen::Matrix<double, 5, 5> w = Eigen::Matrix<double, 5, 5>::Identity();
  w(2, 2) = 2;
  const double cd = m.dilatational_speed();
  const FluxMatrix ok = w * m.flux_matrix({0.9 / cd, 0, 1});
  const FluxMatrix bad = w * m.flux_matrix({1.1 / cd, 0, 1});
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<FluxMatrix>(0.5 * (ok + ok.transpose())).eigenvalues().minCoeff(), 0);
  EXPECT_LT(Eigen::SelfAdjointEigenSolver<FluxMatrix>(0.5 * (bad + bad.transpose())).eigenvalues().minCoeff(), 0);
}

TEST(PlaneWave, ExactSolutionsSatisfyTheEquationsByFiniteDifferences) {
  sdgfrac::sdg::Material mat;
  const ElasticMedium m = ElasticMedium::from(mat);
  for (WaveType type : {WaveType::pressure, WaveType::shear}) {
    PlaneWave wave{m, type, 0.4, [](double xi) { return 1e-4 * std::sin(2 * M_PI * xi); }};
    const Eigen::Vector2d x(0.3, 0.2);
    const double t = 1e-5, h = 1e-6, ht = h / 3000;
    const State dt = (wave(x, t + ht) - wave(x, t - ht)) / (2 * ht);
    const State dx = (wave(x + Eigen::Vector2d(h, 0), t) - wave(x - Eigen::Vector2d(h, 0), t)) / (2 * h);
    const State dy = (wave(x + Eigen::Vector2d(0, h), t) - wave(x - Eigen::Vector2d(0, h), t)) / (2 * h);
    // A dq/dt + Phi_x dq/dx + Phi_y dq/dy = 0
    const State residual = m.time_matrix() * dt + m.flux_matrix({1, 0, 0}) * dx + m.flux_matrix({0, 1, 0}) * dy;
    const State scale =
        (m.time_matrix() * dt).cwiseAbs() + (m.flux_matrix({1, 0, 0}) * dx).cwiseAbs() + State::Constant(1e-30);
    for (int i = 0; i < 5; ++i) EXPECT_LT(std::abs(residual[i]), 1e-5 * scale.maxCoeff()) << i;
  }
}
