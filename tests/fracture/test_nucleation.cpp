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
  const auto maxima = effective_stress_maxima(s, ShearCriterion::paper(1.0));
  ASSERT_EQ(maxima.size(), 1u);
  EXPECT_NEAR(line_misalignment(maxima[0].normal_angle, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(maxima[0].crack_angle, pi / 2, 1e-12);  // the crack runs along y
  EXPECT_NEAR(maxima[0].effective_stress, T, 1e-6);
  EXPECT_NEAR(plane_effective_stress(s, pi / 3, ShearCriterion::paper(1.0)), T * 0.5, 1e-6);
}

TEST(Nucleation, RotatedUniaxialTensionPeaksAtTheRotationAngle) {
  Eigen::Matrix2d s;
  s << 3e6, 0, 0, 0;
  for (double a : {0.1, 0.7, 1.3, 2.0, 3.0}) {
    const auto maxima = effective_stress_maxima(rotated(s, a), ShearCriterion::paper(1.0));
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
  const auto maxima = effective_stress_maxima(s, ShearCriterion::paper(1.0));
  ASSERT_EQ(maxima.size(), 1u);
  EXPECT_NEAR(maxima[0].normal_angle, pi / 4, 1e-9);
  EXPECT_NEAR(maxima[0].plateau_width, pi / 2, 2 * pi / 360);
  EXPECT_NEAR(maxima[0].effective_stress, tau, 1e-6);
  // With beta_s = 0 only the normal traction counts: an isolated maximum at pi/4 too.
  const auto normal_only = effective_stress_maxima(s, ShearCriterion::paper(0.0));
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
  const auto requests = crack_requests(s, ShearCriterion::paper(1.0), 3e6);
  ASSERT_EQ(requests.size(), 2u);
  EXPECT_NEAR(requests[0].normal_angle, pi / 4, 1e-12);
  EXPECT_NEAR(requests[1].normal_angle, 3 * pi / 4, 1e-12);
  EXPECT_NEAR(requests[0].effective_stress, C / 2, 1e-6);
  EXPECT_NEAR(requests[1].effective_stress, C / 2, 1e-6);
  EXPECT_TRUE(crack_requests(s, ShearCriterion::paper(1.0), 6e6).empty());      // below the strength: no request
  EXPECT_TRUE(effective_stress_maxima(s, ShearCriterion::paper(0.0)).empty());  // beta_s = 0: nothing drives damage
}

TEST(Nucleation, MaximumAcrossThePeriodIsFoundOnce) {
  // Uniaxial tension along x rotated by a hair below pi: the peak sits at the
  // wrap-around of [0, pi); it must come out once, not twice or never.
  Eigen::Matrix2d s;
  s << 3e6, 0, 0, 0;
  const auto maxima = effective_stress_maxima(rotated(s, pi - 1e-4), ShearCriterion::paper(1.0));
  ASSERT_EQ(maxima.size(), 1u);
  EXPECT_NEAR(line_misalignment(maxima[0].normal_angle, pi - 1e-4), 0.0, 1e-12);
}

TEST(Nucleation, IsotropicTensionIsOneFlatRequest) {
  const auto maxima = effective_stress_maxima(Eigen::Matrix2d::Identity() * 5e6, ShearCriterion::paper(1.0));
  ASSERT_EQ(maxima.size(), 1u);
  EXPECT_NEAR(maxima[0].plateau_width, pi, 1e-12);
  EXPECT_NEAR(maxima[0].effective_stress, 5e6, 1e-6);
  EXPECT_TRUE(effective_stress_maxima(Eigen::Matrix2d::Identity() * -5e6, ShearCriterion::paper(1.0)).empty());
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
      const double bound = effective_stress_bound(s, ShearCriterion::paper(beta));
      for (int i = 0; i < 180; ++i)
        ASSERT_LE(plane_effective_stress(s, i * pi / 180, ShearCriterion::paper(beta)), bound * (1 + 1e-12));
      // The sampled maxima agree with a brute-force scan of 20000 planes.
      double brute = 0;
      for (int i = 0; i < 20000; ++i)
        brute = std::max(brute, plane_effective_stress(s, i * pi / 20000, ShearCriterion::paper(beta)));
      double best = 0;
      for (const auto& m : effective_stress_maxima(s, ShearCriterion::paper(beta)))
        best = std::max(best, m.effective_stress);
      ASSERT_NEAR(best, brute, 1e-6 * std::max(brute, 1.0)) << "beta " << beta;
    }
  }
  Eigen::Matrix2d t;
  t << 4e6, 0, 0, 0;
  EXPECT_NEAR(effective_stress_bound(t, ShearCriterion::paper(1.0)), 4e6, 1e-6);
}

// Pure compression (the Kirsch hoop stress -2 sigma at the wall of an
// isotropically loaded hole, sigma_rr = 0): no plane is in tension, so
// s = beta |s_t| <= beta R with R = sigma = 2.425 MPa the Mohr radius, reached
// on the planes of maximum shear; the bound must be that, not 2 sigma.
TEST(Nucleation, BoundIsTightInPureCompression) {
  Eigen::Matrix2d s;
  s << 0.0, 0.0, 0.0, -4.85e6;
  for (double beta : {0.5, 1.0, 2.0}) {
    EXPECT_NEAR(effective_stress_bound(s, ShearCriterion::paper(beta)), beta * 2.425e6, 1e-6);
    EXPECT_NEAR(plane_effective_stress(s, pi / 4, ShearCriterion::paper(beta)), beta * 2.425e6, 1e-6);
    EXPECT_TRUE(crack_requests(s, ShearCriterion::paper(beta), beta * 2.425e6 * (1 + 1e-9)).empty());
  }
}

// Frictional drive under uniaxial compression sigma_yy = -C: on the plane of
// normal angle theta, s_n = -C sin^2, |s_t| = C |sin cos|, so the drive
// C sin (cos - mu sin) = (C/2)(sin 2theta + mu cos 2theta - mu) peaks at
// tan 2theta = 1/mu with (C/2)(sqrt(1 + mu^2) - mu): the Mohr-Coulomb planes,
// normals at 45 deg + phi/2 from the compression axis. mu = 3/4 gives
// tan theta = 1/2 and s = beta C / 4.
TEST(Nucleation, FrictionalDriveUnderUniaxialCompressionPeaksOnTheMohrCoulombPlanes) {
  const double C = 10e6;
  Eigen::Matrix2d s;
  s << 0, 0, 0, -C;
  const auto criterion = ShearCriterion::frictional(0.8, 0.75);
  const auto requests = crack_requests(s, criterion, 1.9e6);
  ASSERT_EQ(requests.size(), 2u);
  EXPECT_NEAR(requests[0].normal_angle, std::atan(0.5), 1e-12);
  EXPECT_NEAR(requests[1].normal_angle, pi - std::atan(0.5), 1e-12);
  EXPECT_NEAR(requests[0].effective_stress, 0.8 * C / 4, 1e-6);
  EXPECT_NEAR(requests[1].effective_stress, 0.8 * C / 4, 1e-6);
  EXPECT_TRUE(crack_requests(s, criterion, 2.01e6).empty());  // 2 MPa < s_bar
}

TEST(Nucleation, FrictionalMaximaAgreeWithABruteForceScanAndTheBound) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 3e6);
  for (int k = 0; k < 200; ++k) {
    const double xy = g(rng);
    Eigen::Matrix2d s;
    s << g(rng), xy, xy, g(rng);
    for (double beta : {0.5, 1.0}) {
      const auto criterion = ShearCriterion::frictional(beta, 0.6);
      const double bound = effective_stress_bound(s, criterion);
      double brute = 0;
      for (int i = 0; i < 20000; ++i) brute = std::max(brute, plane_effective_stress(s, i * pi / 20000, criterion));
      ASSERT_LE(brute, bound * (1 + 1e-12));
      double best = 0;
      for (const auto& m : effective_stress_maxima(s, criterion)) best = std::max(best, m.effective_stress);
      // The frictional s(theta) has kinks (|s_t| at s_t = 0, the drive at its zero), where a scan
      // misses the peak by up to |ds/dtheta| h <= 2 (1 + mu) max(1, beta) |sigma| h.
      ASSERT_GE(best, brute * (1 - 1e-9)) << "beta " << beta;
      ASSERT_LE(best, brute + 2 * 1.6 * s.norm() * pi / 20000) << "beta " << beta;
    }
  }
}

namespace {
// Stress at the wall of a circular hole, Kirsch (in-situ sigma_H along x,
// sigma_h along y, compressive) plus Lame (pressure p): sigma_rr = -p,
// sigma_rt = 0, sigma_tt = p - (sigma_H + sigma_h) + 2 (sigma_H - sigma_h) cos 2 theta
// (tension positive), as a Cartesian tensor at the wall point of angle theta.
Eigen::Matrix2d wall_stress(double theta, double sigma_H, double sigma_h, double p) {
  const double srr = -p;
  const double stt = p - (sigma_H + sigma_h) + 2 * (sigma_H - sigma_h) * std::cos(2 * theta);
  Eigen::Matrix2d polar;
  polar << srr, 0, 0, stt;
  return rotated(polar, theta);
}
// Largest effective stress over the wall (theta in [0, pi/2] by symmetry).
double wall_maximum(double sigma_H, double sigma_h, double p, const ShearCriterion& c) {
  double best = 0;
  for (int i = 0; i <= 180; ++i)
    for (const auto& m : effective_stress_maxima(wall_stress(i * pi / 360, sigma_H, sigma_h, p), c))
      best = std::max(best, m.effective_stress);
  return best;
}
}  // namespace

// The default criterion (frictional, beta_s = 1/2, mu_s = 0.6) breaks an
// unperforated hole in tension at the Hubbert-Willis pressure
// p_b = 3 sigma_h - sigma_H + T, on the sigma_H axis with a radial crack,
// for r_s = 1 and 1.5, and the in-situ stress alone does not break it:
// docs/fracture.md, "Effective stress: the frictional shear drive".
TEST(Nucleation, FrictionalDriveBreaksTheHoleInTensionAtTheHubbertWillisPressure) {
  const double T = 2.9e6, sigma_h = 2.425e6;
  const auto criterion = ShearCriterion::frictional(0.5, 0.6);
  for (double r_s : {1.0, 1.5}) {
    const double sigma_H = r_s * sigma_h;
    const double p_b = 3 * sigma_h - sigma_H + T;
    EXPECT_LT(wall_maximum(sigma_H, sigma_h, 0.0, criterion), T) << r_s;  // in-situ stress alone
    EXPECT_LT(wall_maximum(sigma_H, sigma_h, p_b * (1 - 1e-3), criterion), T) << r_s;
    const auto at_axis = crack_requests(wall_stress(0.0, sigma_H, sigma_h, p_b * (1 + 1e-3)), criterion, T);
    ASSERT_EQ(at_axis.size(), 1u) << r_s;
    EXPECT_NEAR(line_misalignment(at_axis[0].crack_angle, 0.0), 0.0, 1e-9) << r_s;  // radial, along sigma_H
    EXPECT_NEAR(at_axis[0].effective_stress, T + p_b * 1e-3, 1e-3 * T) << r_s;      // sigma_tt itself
    // Across sigma_H (theta = 90 deg) the wall is still in compression.
    EXPECT_TRUE(crack_requests(wall_stress(pi / 2, sigma_H, sigma_h, p_b), criterion, T).empty()) << r_s;
  }
}

// The paper's drive with beta_s = 1 does neither: r_s = 1 breaks at
// p = sigma + T on 45-degree planes (Mohr radius R = p - sigma at the wall),
// and r_s = 1.5 breaks before any pressure, the wall at theta = 90 deg being
// under uniaxial compression 3 sigma_H - sigma_h, R = 4.244 MPa > T.
TEST(Nucleation, PaperDriveWithUnitBetaBreaksTheHoleInShear) {
  const double T = 2.9e6, sigma_h = 2.425e6;
  const auto paper = ShearCriterion::paper(1.0);
  EXPECT_NEAR(wall_maximum(1.5 * sigma_h, sigma_h, 0.0, paper), (3 * 1.5 * sigma_h - sigma_h) / 2, 1e-3);
  const double p = sigma_h + T;  // R = p - sigma = T
  EXPECT_NEAR(wall_maximum(sigma_h, sigma_h, p, paper), T, 1e-3);
  EXPECT_LT(p, 3 * sigma_h - sigma_h + T);  // below Hubbert-Willis
}
