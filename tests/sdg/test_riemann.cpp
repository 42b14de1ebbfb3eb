// Riemann solutions of paper §2.1.1 / docs/design.md, "Formulation" against their defining properties.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "sdgfrac/sdg/material.hpp"
#include "sdgfrac/sdg/riemann.hpp"

using sdgfrac::sdg::RiemannSide;
using sdgfrac::sdg::RiemannTarget;

namespace {

constexpr double rho = 2500.0, cd = 2981.0, cs = 1826.0;

RiemannSide random_side(std::mt19937_64& rng, double impedance_scale = 1.0) {
  std::uniform_real_distribution<double> stress(-5e6, 5e6), velocity(-2.0, 2.0), scale(0.5, 2.0);
  RiemannSide side;
  side.traction = {stress(rng), stress(rng)};
  side.velocity = {velocity(rng), velocity(rng)};
  const double k = impedance_scale * scale(rng);
  side.impedance = {k * rho * cd, k * rho * cs};
  return side;
}

}  // namespace

TEST(Riemann, BondedTractionForIdenticalSidesIsAverageTractionPlusHalfImpedanceTimesVelocityJump) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 100; ++trial) {
    RiemannSide plus = random_side(rng), minus = random_side(rng);
    minus.impedance = plus.impedance;
    const RiemannTarget t = sdgfrac::sdg::bonded_target(plus, minus);
    for (int i = 0; i < 2; ++i) {
      const double z = plus.impedance[i];
      const double expected =
          0.5 * (plus.traction[i] + minus.traction[i]) + 0.5 * z * (minus.velocity[i] - plus.velocity[i]);
      EXPECT_NEAR(t.traction[i], expected, 1e-9 * std::abs(expected) + 1e-6);
      EXPECT_EQ(t.velocity_plus[i], t.velocity_minus[i]);
    }
  }
}

TEST(Riemann, BondedTargetsSatisfyBothCharacteristicRelations) {
  std::mt19937_64 rng(12);
  for (int trial = 0; trial < 100; ++trial) {
    const RiemannSide plus = random_side(rng), minus = random_side(rng, 3.0);
    const RiemannTarget t = sdgfrac::sdg::bonded_target(plus, minus);
    for (int i = 0; i < 2; ++i) {
      const double zp = plus.impedance[i], zm = minus.impedance[i];
      // s* - Z+ v*+ = s+ - Z+ v+  and  s* + Z- v*- = s- + Z- v-
      EXPECT_NEAR(t.traction[i] - zp * t.velocity_plus[i], plus.traction[i] - zp * plus.velocity[i], 1e-3);
      EXPECT_NEAR(t.traction[i] + zm * t.velocity_minus[i], minus.traction[i] + zm * minus.velocity[i], 1e-3);
    }
  }
}

TEST(Riemann, BondedDissipationIsNonNegativeForRandomJumps) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 1000; ++trial) {
    const RiemannSide plus = random_side(rng), minus = random_side(rng, 2.0);
    const RiemannTarget t = sdgfrac::sdg::bonded_target(plus, minus);
    const double d = sdgfrac::sdg::interface_dissipation(plus, minus, t);
    // Independent value: Z+|v*+ - v+|^2 + Z-|v*- - v-|^2 per component.
    double expected = 0;
    for (int i = 0; i < 2; ++i)
      expected += plus.impedance[i] * std::pow(t.velocity_plus[i] - plus.velocity[i], 2) +
                  minus.impedance[i] * std::pow(t.velocity_minus[i] - minus.velocity[i], 2);
    EXPECT_GE(d, -1e-6 * expected);
    EXPECT_NEAR(d, expected, 1e-9 * expected + 1e-6);
  }
}

TEST(Riemann, BondedTractionOfEqualStatesIsThatState) {
  RiemannSide side;
  side.traction = {-2.4e6, 0.3e6};
  side.velocity = {0.1, -0.2};
  side.impedance = {rho * cd, rho * cs};
  const RiemannTarget t = sdgfrac::sdg::bonded_target(side, side);
  EXPECT_NEAR(t.traction[0], side.traction[0], 1e-6);
  EXPECT_NEAR(t.traction[1], side.traction[1], 1e-6);
  EXPECT_NEAR(t.velocity_plus[0], side.velocity[0], 1e-12);
  EXPECT_NEAR(t.velocity_minus[1], side.velocity[1], 1e-12);
}

TEST(Riemann, SeparationTractionEqualsPrescribedTractionExactly) {
  std::mt19937_64 rng(14);
  const Eigen::Vector2d pressure_traction(-40e6, 0.0);
  for (int trial = 0; trial < 50; ++trial) {
    const RiemannSide plus = random_side(rng), minus = random_side(rng);
    const RiemannTarget t = sdgfrac::sdg::separation_target(plus, minus, pressure_traction);
    EXPECT_EQ(t.traction[0], pressure_traction[0]);
    EXPECT_EQ(t.traction[1], pressure_traction[1]);
    for (int i = 0; i < 2; ++i) {
      const double zp = plus.impedance[i], zm = minus.impedance[i];
      EXPECT_NEAR(t.traction[i] - zp * t.velocity_plus[i], plus.traction[i] - zp * plus.velocity[i], 1e-3);
      EXPECT_NEAR(t.traction[i] + zm * t.velocity_minus[i], minus.traction[i] + zm * minus.velocity[i], 1e-3);
    }
  }
}

TEST(Riemann, BoundaryTractionTargetKeepsOutgoingCharacteristic) {
  std::mt19937_64 rng(15);
  const RiemannSide interior = random_side(rng);
  const Eigen::Vector2d load(-1e6, 2e5);
  const RiemannTarget t = sdgfrac::sdg::boundary_traction_target(interior, load);
  EXPECT_EQ(t.traction, load);
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(t.traction[i] - interior.impedance[i] * t.velocity_plus[i],
                interior.traction[i] - interior.impedance[i] * interior.velocity[i], 1e-3);
}

TEST(Riemann, AbsorbingTargetOfMatchingExteriorStateIsThatState) {
  // Interior equal to the exterior (in-situ) state: nothing reflects, the
  // target is the state itself, so an unloaded body stays at rest.
  RiemannSide interior;
  interior.traction = {-2.425e6, 0.0};
  interior.velocity = {0.0, 0.0};
  interior.impedance = {rho * cd, rho * cs};
  const RiemannTarget t = sdgfrac::sdg::boundary_absorbing_target(interior, interior);
  EXPECT_NEAR(t.traction[0], -2.425e6, 1e-6);
  EXPECT_NEAR(t.velocity_plus.norm(), 0.0, 1e-15);
}

TEST(Riemann, AbsorbingTargetPassesOutgoingWaveWithoutReflection) {
  // An outgoing plane P wave in the interior has s = -Z v (n outward): its
  // incoming characteristic s + Z v is zero, so against a zero exterior the
  // target equals the interior trace.
  RiemannSide interior, exterior;
  interior.impedance = exterior.impedance = {rho * cd, rho * cs};
  interior.velocity = {0.3, -0.1};
  interior.traction = {-interior.impedance[0] * 0.3, interior.impedance[1] * 0.1};
  exterior.traction.setZero();
  exterior.velocity.setZero();
  const RiemannTarget t = sdgfrac::sdg::boundary_absorbing_target(interior, exterior);
  EXPECT_NEAR(t.traction[0], interior.traction[0], 1e-6);
  EXPECT_NEAR(t.traction[1], interior.traction[1], 1e-6);
  EXPECT_NEAR(t.velocity_plus[0], 0.3, 1e-12);
  EXPECT_NEAR(t.velocity_plus[1], -0.1, 1e-12);
}

TEST(Riemann, DashpotTractionIsTheAbsorbingTargetOfABoundaryMovingAtV) {
  // A boundary moving at v with nothing coming in from outside (the steady
  // ramp's outer boundary): the absorbing target's traction is -Z v in the
  // edge frame, which sdg::dashpot_traction gives in global components, and
  // -dashpot_matrix v with it.
  const sdgfrac::sdg::Material material;
  const Eigen::Vector2d z(material.density * material.dilatational_speed(), material.density * material.shear_speed());
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159), speed(-1e-3, 1e-3);
  for (int k = 0; k < 20; ++k) {
    const double a = angle(rng);
    const Eigen::Vector2d n(std::cos(a), std::sin(a)), t(-n.y(), n.x());
    const Eigen::Vector2d v(speed(rng), speed(rng));
    RiemannSide interior, exterior;
    interior.impedance = exterior.impedance = z;
    interior.velocity = {n.dot(v), t.dot(v)};
    interior.traction = -z.cwiseProduct(interior.velocity);
    exterior.traction.setZero();
    exterior.velocity.setZero();
    const RiemannTarget target = sdgfrac::sdg::boundary_absorbing_target(interior, exterior);
    const Eigen::Vector2d g = sdgfrac::sdg::dashpot_traction(material, n, v);
    EXPECT_NEAR(g.dot(n), target.traction[0], 1e-9 * z[0] * 1e-3);
    EXPECT_NEAR(g.dot(t), target.traction[1], 1e-9 * z[0] * 1e-3);
    EXPECT_NEAR((target.velocity_plus - interior.velocity).norm(), 0.0, 1e-15);
    EXPECT_NEAR((sdgfrac::sdg::dashpot_matrix(material, n) * v + g).norm(), 0.0, 1e-9 * z[0] * 1e-3);
  }
}
