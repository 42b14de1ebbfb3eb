// The Kirsch initial state: traction-free wall, far field, equilibrium.
#include <gtest/gtest.h>

#include <cmath>

#include "sdgfrac/sdg/kirsch.hpp"

using namespace sdgfrac::sdg;

namespace {
const sdgfrac::sdg::InSituStress anisotropic{2.425e6, 1.5};
constexpr double a = 0.1;
}  // namespace

TEST(Kirsch, WallIsTractionFree) {
  for (int k = 0; k < 36; ++k) {
    const double th = 2 * M_PI * k / 36;
    const Eigen::Vector2d n(std::cos(th), std::sin(th));
    const State q = kirsch_state(anisotropic, a, a * n);
    EXPECT_NEAR(traction(q, n).norm(), 0.0, 1e-6);
  }
}

TEST(Kirsch, FarFieldIsTheInSituStress) {
  const State q = kirsch_state(anisotropic, a, {300.0, 200.0});
  EXPECT_NEAR(q[0], -anisotropic.sigma_H(), 1e-3 * anisotropic.sigma_h);
  EXPECT_NEAR(q[1], -anisotropic.sigma_h, 1e-3 * anisotropic.sigma_h);
  EXPECT_NEAR(q[2], 0.0, 1e-3 * anisotropic.sigma_h);
}

TEST(Kirsch, HoopStressAtTheWallIsTheClassicalConcentration) {
  // sigma_tt(a, theta) = (S1 + S2) - 2 (S1 - S2) cos 2 theta: at theta = 90 deg
  // (on the y axis) 3 S1 - S2 = -3 sigma_H + sigma_h.
  const State q = kirsch_state(anisotropic, a, {0.0, a});
  EXPECT_NEAR(polar_stress(q, {0.0, a})[1], -3 * anisotropic.sigma_H() + anisotropic.sigma_h, 1.0);
  const State q0 = kirsch_state(anisotropic, a, {a, 0.0});
  EXPECT_NEAR(polar_stress(q0, {a, 0.0})[1], -3 * anisotropic.sigma_h + anisotropic.sigma_H(), 1.0);
}

TEST(Kirsch, StressIsInEquilibriumByFiniteDifferences) {
  const double h = 1e-6;
  for (const Eigen::Vector2d& x :
       {Eigen::Vector2d(0.13, 0.05), Eigen::Vector2d(-0.2, 0.31), Eigen::Vector2d(0.05, -0.12)}) {
    const State dx = (kirsch_state(anisotropic, a, x + Eigen::Vector2d(h, 0)) -
                      kirsch_state(anisotropic, a, x - Eigen::Vector2d(h, 0))) /
                     (2 * h);
    const State dy = (kirsch_state(anisotropic, a, x + Eigen::Vector2d(0, h)) -
                      kirsch_state(anisotropic, a, x - Eigen::Vector2d(0, h))) /
                     (2 * h);
    const double scale = anisotropic.sigma_H() / a;  // typical stress gradient
    EXPECT_NEAR(dx[0] + dy[2], 0.0, 1e-6 * scale);   // d sxx/dx + d sxy/dy
    EXPECT_NEAR(dx[2] + dy[1], 0.0, 1e-6 * scale);   // d sxy/dx + d syy/dy
  }
}

TEST(Kirsch, LameFieldLoadsTheWallWithThePressureAndIsInEquilibrium) {
  const double p = 40e6, h = 1e-6;
  const Eigen::Vector2d n(std::cos(0.7), std::sin(0.7));
  EXPECT_NEAR((traction(lame_pressure_state(p, a, a * n), n) + p * n).norm(), 0.0, 1e-3);
  const Eigen::Vector2d x(0.15, -0.07);
  const State dx =
      (lame_pressure_state(p, a, x + Eigen::Vector2d(h, 0)) - lame_pressure_state(p, a, x - Eigen::Vector2d(h, 0))) /
      (2 * h);
  const State dy =
      (lame_pressure_state(p, a, x + Eigen::Vector2d(0, h)) - lame_pressure_state(p, a, x - Eigen::Vector2d(0, h))) /
      (2 * h);
  EXPECT_NEAR(dx[0] + dy[2], 0.0, 1e-6 * p / a);
  EXPECT_NEAR(dx[2] + dy[1], 0.0, 1e-6 * p / a);
}
