// The traction target of a straight facet standing in for a curved wall
// (riemann.hpp's curved_boundary_traction, docs/formulation.md "Curved wall").
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/LU>

#include "sdgfrac/sdg/riemann.hpp"

using namespace sdgfrac::sdg;

namespace {

Eigen::Matrix2d tensor(const Eigen::Vector3d& s) {
  Eigen::Matrix2d m;
  m << s[0], s[2], s[2], s[1];
  return m;
}

Eigen::Vector2d unit(double angle) { return {std::cos(angle), std::sin(angle)}; }

/// sigma* from its definition, independently of the affine map: the stress
/// whose traction on c is S and whose other components are sigma's, written
/// in the (c, t) frame.
Eigen::Matrix2d replaced_stress(const Eigen::Matrix2d& sigma, const Eigen::Vector2d& c, const Eigen::Vector2d& load) {
  const Eigen::Vector2d t(-c.y(), c.x());
  Eigen::Matrix2d frame;
  frame << c, t;
  Eigen::Matrix2d local = frame.transpose() * sigma * frame;  // [[cc, ct], [tc, tt]]
  local(0, 0) = load.dot(c);
  local(0, 1) = local(1, 0) = load.dot(t);
  return frame * local * frame.transpose();
}

}  // namespace

TEST(CurvedBoundaryTraction, OnTheTrueNormalItIsThePrescribedLoad) {
  const Eigen::Vector2d n = unit(0.3), load(-2.0e6, 0.4e6);
  const CurvedBoundaryTraction ct = curved_boundary_traction(n, n, load);
  EXPECT_LT(ct.stress_map.cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((ct.offset - load).norm(), 1e-9);
}

TEST(CurvedBoundaryTraction, IsTheFacetTractionOfTheStressWithItsTrueWallTractionReplaced) {
  for (double tilt : {0.05, -0.12, 0.2}) {
    const Eigen::Vector2d c = unit(1.1), n = unit(1.1 + tilt), load = -7.0e6 * c;
    const Eigen::Vector3d sigma(3.1e6, -1.7e6, 0.9e6);
    const CurvedBoundaryTraction ct = curved_boundary_traction(n, c, load);
    const Eigen::Vector2d target = ct.stress_map * sigma + ct.offset;
    const Eigen::Matrix2d star = replaced_stress(tensor(sigma), c, load);
    EXPECT_LT((target - star * n).norm(), 1e-6) << "tilt " << tilt;
    // sigma* carries the load on c, and the stress along the true wall is sigma's.
    EXPECT_LT((star * c - load).norm(), 1e-6);
    const Eigen::Vector2d t(-c.y(), c.x());
    EXPECT_NEAR(t.dot(star * t), t.dot(tensor(sigma) * t), 1e-6);
  }
}

TEST(CurvedBoundaryTraction, DepartsFromTheFacetTractionByTheWeightedWallResidual) {
  // sigma* n - sigma n = -M (sigma c - S), from the definition of sigma* by hand.
  for (double tilt : {0.0, 0.05, -0.12, 0.2}) {
    const Eigen::Vector2d c = unit(-0.7), n = unit(-0.7 + tilt), load(-5.0e6, 1.3e6);
    const Eigen::Vector3d sigma(-2.2e6, 4.1e6, -0.6e6);
    const Eigen::Matrix2d star = replaced_stress(tensor(sigma), c, load);
    const Eigen::Vector2d expected = star * n - tensor(sigma) * n;
    const Eigen::Vector2d weighted = -curved_boundary_weight(n, c) * (tensor(sigma) * c - load);
    EXPECT_LT((weighted - expected).norm(), 1e-6) << "tilt " << tilt;
    EXPECT_NEAR(curved_boundary_weight(n, c).determinant(), std::pow(c.dot(n), 2), 1e-12);
  }
}

TEST(CurvedBoundaryTraction, AStressMeetingTheTrueWallConditionIsLeftAsItIs) {
  // The Lame field of a pressurised hole on its circle, sigma = -p e_r e_r + p e_t e_t,
  // meets sigma c = -p c: the target on any chord through the point is that
  // stress's own traction, so the two chords of a polygon corner agree.
  const double p = 10e6, theta = 0.7;
  const Eigen::Vector2d er = unit(theta), et(-er.y(), er.x()), c = -er;
  const Eigen::Matrix2d lame = -p * er * er.transpose() + p * et * et.transpose();
  const Eigen::Vector3d sigma(lame(0, 0), lame(1, 1), lame(0, 1));
  for (double half_angle : {-0.13, 0.13}) {
    const Eigen::Vector2d n = unit(theta + M_PI + half_angle);  // the chords on either side of the corner
    const CurvedBoundaryTraction ct = curved_boundary_traction(n, c, -p * c);
    EXPECT_LT((ct.stress_map * sigma + ct.offset - lame * n).norm(), 1e-6 * p);
  }
  // The chord's own load -p n would instead ask the corner for sigma n = -p n
  // on both chords, i.e. sigma = -p I there: hoop -p instead of +p.
  const Eigen::Vector2d n1 = unit(theta + M_PI - 0.13), n2 = unit(theta + M_PI + 0.13);
  EXPECT_GT((lame * n1 + p * n1).norm(), 0.2 * p);
  EXPECT_GT((lame * n2 + p * n2).norm(), 0.2 * p);
}
