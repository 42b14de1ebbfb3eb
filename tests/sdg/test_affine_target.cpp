// Closed-form affine maps of the Riemann targets (affine_target.hpp) against
// the target functions of riemann.hpp evaluated at random traces, and the
// probing identification against the closed forms.
#include <gtest/gtest.h>

#include <random>

#include "sdgfrac/sdg/affine_target.hpp"

using namespace sdgfrac::sdg;
using Eigen::Vector2d;

namespace {

constexpr double rho = 2500.0, cd = 2981.0, cs = 1826.0;

RiemannSide random_side(std::mt19937_64& rng, const Vector2d& z) {
  std::uniform_real_distribution<double> stress(-5e6, 5e6), velocity(-2.0, 2.0);
  return {{stress(rng), stress(rng)}, {velocity(rng), velocity(rng)}, z};
}

void expect_same(const RiemannTarget& a, const RiemannTarget& b) {
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(a.traction[i], b.traction[i], 1e-7 * (1 + std::abs(b.traction[i])));
    EXPECT_NEAR(a.velocity_plus[i], b.velocity_plus[i], 1e-12 * (1 + std::abs(b.velocity_plus[i])));
    EXPECT_NEAR(a.velocity_minus[i], b.velocity_minus[i], 1e-12 * (1 + std::abs(b.velocity_minus[i])));
  }
}

}  // namespace

TEST(AffineTarget, BondedMapReproducesBondedTargetForUnequalImpedances) {
  std::mt19937_64 rng(3);
  const Vector2d zp(rho * cd, rho * cs), zm(1.7 * rho * cd, 0.6 * rho * cs);
  const AffineTarget a = bonded_affine(zp, zm);
  EXPECT_EQ(a.offset.norm(), 0.0);
  for (int trial = 0; trial < 50; ++trial) {
    const RiemannSide plus = random_side(rng, zp), minus = random_side(rng, zm);
    expect_same(a.apply(plus, minus), bonded_target(plus, minus));
  }
}

TEST(AffineTarget, SeparationMapReproducesSeparationTarget) {
  std::mt19937_64 rng(4);
  const Vector2d zp(rho * cd, rho * cs), zm(0.8 * rho * cd, 1.3 * rho * cs), S(-7e6, 2e5);
  const AffineTarget a = separation_affine(zp, zm, S);
  for (int trial = 0; trial < 50; ++trial) {
    const RiemannSide plus = random_side(rng, zp), minus = random_side(rng, zm);
    expect_same(a.apply(plus, minus), separation_target(plus, minus, S));
  }
}

TEST(AffineTarget, ProbingIdentifiesTheClosedForms) {
  const Vector2d z(rho * cd, rho * cs), S(-3e6, 0.0);
  const AffineTarget probed =
      probe_affine([&](const RiemannSide& p, const RiemannSide& m) { return separation_target(p, m, S); }, z);
  const AffineTarget exact = separation_affine(z, z, S);
  EXPECT_LT((probed.jacobian - exact.jacobian).cwiseAbs().maxCoeff(), 1e-15 * z[0]);
  EXPECT_LT((probed.offset - exact.offset).cwiseAbs().maxCoeff(), 1e-9);
  const AffineTarget bonded = probe_affine(bonded_target, z);
  EXPECT_LT((bonded.jacobian - bonded_affine(z, z).jacobian).cwiseAbs().maxCoeff(), 1e-15 * z[0]);
}

TEST(AffineTarget, BlendIsTheBlendOfTheTargets) {
  std::mt19937_64 rng(5);
  const Vector2d z(rho * cd, rho * cs), S(-4e6, 0.0);
  const double D = 0.37;
  const AffineTarget a = blend_affine(bonded_affine(z, z), separation_affine(z, z, S), D);
  for (int trial = 0; trial < 20; ++trial) {
    const RiemannSide plus = random_side(rng, z), minus = random_side(rng, z);
    const RiemannTarget b = bonded_target(plus, minus), s = separation_target(plus, minus, S);
    RiemannTarget expected;
    expected.traction = (1 - D) * b.traction + D * s.traction;
    expected.velocity_plus = (1 - D) * b.velocity_plus + D * s.velocity_plus;
    expected.velocity_minus = (1 - D) * b.velocity_minus + D * s.velocity_minus;
    expect_same(a.apply(plus, minus), expected);
  }
}
