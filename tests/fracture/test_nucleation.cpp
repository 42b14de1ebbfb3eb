// Nucleation (Fig. 2): maxima of the effective stress over plane orientations
// for stress states whose answer is derived by hand, and the edge choice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "sdgfrac/fracture/nucleation.hpp"

using namespace sdgfrac;
using namespace sdgfrac::fracture;

namespace {
constexpr double pi = 3.14159265358979323846;

Eigen::Matrix2d rotated(const Eigen::Matrix2d& s, double a) {
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return R * s * R.transpose();
}
}  // namespace

TEST(Nucleation, UniaxialTensionPeaksOnPlaneNormalToTheLoadWithValueT) {
  const double T = 4e6;
  Eigen::Matrix2d s;
  s << T, 0, 0, 0;
  // s(theta) = T |cos theta| (normal T cos^2, shear T |cos sin|): one maximum at theta = 0.
  const auto maxima = effective_stress_maxima(s, 1.0);
  ASSERT_EQ(maxima.size(), 1u);
  EXPECT_NEAR(line_misalignment(maxima[0].normal_angle, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(maxima[0].crack_angle, pi / 2, 1e-12);  // the crack runs along y
  EXPECT_NEAR(maxima[0].effective_stress, T, 1e-6);
  EXPECT_NEAR(plane_effective_stress(s, pi / 3, 1.0), T * 0.5, 1e-6);
}

TEST(Nucleation, RotatedUniaxialTensionPeaksAtTheRotationAngle) {
  Eigen::Matrix2d s;
  s << 3e6, 0, 0, 0;
  for (double a : {0.1, 0.7, 1.3, 2.0, 3.0}) {
    const auto maxima = effective_stress_maxima(rotated(s, a), 1.0);
    ASSERT_EQ(maxima.size(), 1u) << a;
    EXPECT_NEAR(line_misalignment(maxima[0].normal_angle, a), 0.0, 1e-12) << a;
    EXPECT_NEAR(maxima[0].effective_stress, 3e6, 1e-6);
  }
}

TEST(Nucleation, PureShearWithUnitShearFactorHasFlatMaximumCentredOnPrincipalPlane) {
  // sigma_xy = tau: s_n = tau sin 2theta, s_t = tau cos 2theta. With beta_s = 1,
  // s = tau on the whole range sin 2theta >= 0, i.e. theta in [0, pi/2], and
  // tau |cos 2theta| elsewhere (zero at 3pi/4). One flat maximum, middle pi/4:
  // the plane normal to the principal tension direction.
  const double tau = 2e6;
  Eigen::Matrix2d s;
  s << 0, tau, tau, 0;
  const auto maxima = effective_stress_maxima(s, 1.0);
  ASSERT_EQ(maxima.size(), 1u);
  EXPECT_NEAR(maxima[0].normal_angle, pi / 4, 1e-9);
  EXPECT_NEAR(maxima[0].plateau_width, pi / 2, 2 * pi / 360);
  EXPECT_NEAR(maxima[0].effective_stress, tau, 1e-6);
  // With beta_s = 0 only the normal traction counts: an isolated maximum at pi/4 too.
  const auto normal_only = effective_stress_maxima(s, 0.0);
  ASSERT_EQ(normal_only.size(), 1u);
  EXPECT_NEAR(normal_only[0].normal_angle, pi / 4, 1e-12);
  EXPECT_EQ(normal_only[0].plateau_width, 0.0);
}

TEST(Nucleation, UniaxialCompressionGivesTwoConjugateShearRequests) {
  // sigma_yy = -C: no tensile normal traction; s = beta_s C |sin 2theta| / 2,
  // maxima C/2 at theta = pi/4 and 3pi/4.
  const double C = 10e6;
  Eigen::Matrix2d s;
  s << 0, 0, 0, -C;
  const auto requests = crack_requests(s, 1.0, 3e6);
  ASSERT_EQ(requests.size(), 2u);
  EXPECT_NEAR(requests[0].normal_angle, pi / 4, 1e-12);
  EXPECT_NEAR(requests[1].normal_angle, 3 * pi / 4, 1e-12);
  EXPECT_NEAR(requests[0].effective_stress, C / 2, 1e-6);
  EXPECT_NEAR(requests[1].effective_stress, C / 2, 1e-6);
  EXPECT_TRUE(crack_requests(s, 1.0, 6e6).empty());  // below the strength: no request
  EXPECT_TRUE(effective_stress_maxima(s, 0.0).empty());  // beta_s = 0: nothing drives damage
}

TEST(Nucleation, MaximumAcrossThePeriodIsFoundOnce) {
  // Uniaxial tension along x rotated by a hair below pi: the peak sits at the
  // wrap-around of [0, pi); it must come out once, not twice or never.
  Eigen::Matrix2d s;
  s << 3e6, 0, 0, 0;
  const auto maxima = effective_stress_maxima(rotated(s, pi - 1e-4), 1.0);
  ASSERT_EQ(maxima.size(), 1u);
  EXPECT_NEAR(line_misalignment(maxima[0].normal_angle, pi - 1e-4), 0.0, 1e-12);
}

TEST(Nucleation, IsotropicTensionIsOneFlatRequest) {
  const auto maxima = effective_stress_maxima(Eigen::Matrix2d::Identity() * 5e6, 1.0);
  ASSERT_EQ(maxima.size(), 1u);
  EXPECT_NEAR(maxima[0].plateau_width, pi, 1e-12);
  EXPECT_NEAR(maxima[0].effective_stress, 5e6, 1e-6);
  EXPECT_TRUE(effective_stress_maxima(Eigen::Matrix2d::Identity() * -5e6, 1.0).empty());
}

TEST(Nucleation, BestAlignedEdgeAndItsMisalignment) {
  // 2 x 2 cells on the unit square: the centre vertex 4 has axis edges and,
  // with the alternating diagonals, the diagonals to (0,0) and (1,1).
  const mesh::Mesh m = mesh::structured_rectangle(0, 0, 1, 1, 2, 2);
  const int centre = 4;
  ASSERT_NEAR(m.vertices[centre].x(), 0.5, 1e-15);
  std::vector<bool> cracked(m.edge_count(), false);
  const auto choice = best_aligned_edge(m, centre, 50.0 * pi / 180, cracked);
  ASSERT_TRUE(choice.has_value());
  EXPECT_NEAR(choice->misalignment, 5.0 * pi / 180, 1e-12);  // the 45 deg diagonal
  const Eigen::Vector2d d = m.vertices[choice->far_vertex] - m.vertices[centre];
  EXPECT_NEAR(std::abs(d.x()), std::abs(d.y()), 1e-15);
  // Forward only, towards +x+y: the far vertex is (1, 1).
  const auto forward = best_aligned_edge(m, centre, 50.0 * pi / 180, cracked, Eigen::Vector2d(1, 1).normalized());
  ASSERT_TRUE(forward.has_value());
  EXPECT_GT((m.vertices[forward->far_vertex] - m.vertices[centre]).x(), 0.0);
  // Exclude both diagonals: the best is then an axis edge (90 deg, 40 deg off).
  for (int k = m.vertex_edge_offset[centre]; k < m.vertex_edge_offset[centre + 1]; ++k) {
    const int e = m.vertex_edges[k];
    const int far = m.edges[e].vertices[0] == centre ? m.edges[e].vertices[1] : m.edges[e].vertices[0];
    const Eigen::Vector2d dd = m.vertices[far] - m.vertices[centre];
    if (std::abs(dd.x()) > 1e-12 && std::abs(dd.y()) > 1e-12) cracked[e] = true;
  }
  const auto axis = best_aligned_edge(m, centre, 50.0 * pi / 180, cracked);
  ASSERT_TRUE(axis.has_value());
  EXPECT_NEAR(axis->misalignment, 40.0 * pi / 180, 1e-12);
}

TEST(Nucleation, BoundaryEdgesAreNeverChosen) {
  const mesh::Mesh m = mesh::structured_rectangle(0, 0, 1, 1, 2, 2);
  // Corner vertex 0 has two boundary edges and one interior edge (diagonal or not).
  std::vector<bool> none(m.edge_count(), false);
  const auto choice = best_aligned_edge(m, 0, 0.0, none);
  ASSERT_TRUE(choice.has_value());
  EXPECT_EQ(m.edges[choice->edge].tag, mesh::EdgeTag::interior);
}

TEST(Nucleation, BoundIsAboveEveryPlaneAndTightForUniaxialTension) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 3e6);
  for (int k = 0; k < 200; ++k) {
    const double xy = g(rng);
    Eigen::Matrix2d s;
    s << g(rng), xy, xy, g(rng);
    for (double beta : {0.0, 1.0, 2.0}) {
      const double bound = effective_stress_bound(s, beta);
      for (int i = 0; i < 180; ++i) ASSERT_LE(plane_effective_stress(s, i * pi / 180, beta), bound * (1 + 1e-12));
      // The sampled maxima agree with a brute-force scan of 20000 planes.
      double brute = 0;
      for (int i = 0; i < 20000; ++i) brute = std::max(brute, plane_effective_stress(s, i * pi / 20000, beta));
      double best = 0;
      for (const auto& m : effective_stress_maxima(s, beta)) best = std::max(best, m.effective_stress);
      ASSERT_NEAR(best, brute, 1e-6 * std::max(brute, 1.0)) << "beta " << beta;
    }
  }
  Eigen::Matrix2d t;
  t << 4e6, 0, 0, 0;
  EXPECT_NEAR(effective_stress_bound(t, 1.0), 4e6, 1e-6);
}

// Pure compression (the Kirsch hoop stress -2 sigma at the wall of an
// isotropically loaded hole, sigma_rr = 0): no plane is in tension, so
// s = beta |s_t| <= beta R with R = sigma = 2.425 MPa the Mohr radius, reached
// on the planes of maximum shear; the bound must be that, not 2 sigma.
TEST(Nucleation, BoundIsTightInPureCompression) {
  Eigen::Matrix2d s;
  s << 0.0, 0.0, 0.0, -4.85e6;
  for (double beta : {0.5, 1.0, 2.0}) {
    EXPECT_NEAR(effective_stress_bound(s, beta), beta * 2.425e6, 1e-6);
    EXPECT_NEAR(plane_effective_stress(s, pi / 4, beta), beta * 2.425e6, 1e-6);
    EXPECT_TRUE(crack_requests(s, beta, beta * 2.425e6 * (1 + 1e-9)).empty());
  }
}
