// Damage law, eqs. (6)-(11): closed form against an independent RK4
// integration of (6), monotonicity, the cap at 1, and the kinks of (10)-(11).
#include <gtest/gtest.h>

#include <cmath>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/fracture/damage.hpp"

using namespace sdgfrac;
using namespace sdgfrac::fracture;

namespace {

// dD/dt of (6) written out again from the paper, independent of damage_rate().
double paper_rate(double D, double Dt, double tau, double a) {
  if (D >= 1.0) return 0.0;
  const double x = Dt - D > 0 ? Dt - D : 0.0;
  return (1.0 / tau) * (1.0 - std::exp(-a * x));
}

double rk4(double D, double Dt, double T, double tau, double a, int steps) {
  const double h = T / steps;
  for (int i = 0; i < steps; ++i) {
    const double k1 = paper_rate(D, Dt, tau, a);
    const double k2 = paper_rate(D + 0.5 * h * k1, Dt, tau, a);
    const double k3 = paper_rate(D + 0.5 * h * k2, Dt, tau, a);
    const double k4 = paper_rate(D + h * k3, Dt, tau, a);
    D += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return D;
}

}  // namespace

TEST(Damage, ClosedFormMatchesRungeKuttaIntegrationOfEq6) {
  const double tau = 30e-6;
  for (double a : {1.0, 10.0, 40.0})
    for (double D0 : {0.0, 0.3, 0.9})
      for (double Dt : {0.05, 0.5, 1.0})
        for (double T : {1e-7, 5e-6, 3e-5, 2e-4}) {
          const double exact = advance_damage(D0, Dt, T, tau, a);
          const double numeric = rk4(D0, Dt, T, tau, a, 20000);
          EXPECT_NEAR(exact, numeric, 1e-10) << "a=" << a << " D0=" << D0 << " Dt=" << Dt << " T=" << T;
        }
}

TEST(Damage, ClosedFormComposesOverSubsteps) {
  // The exact flow of (6) is a semigroup: one step of 2T equals two of T.
  const double tau = 30e-6, a = 10.0;
  const double one = advance_damage(0.1, 0.8, 2e-5, tau, a);
  const double two = advance_damage(advance_damage(0.1, 0.8, 1e-5, tau, a), 0.8, 1e-5, tau, a);
  EXPECT_NEAR(one, two, 1e-14);
}

TEST(Damage, RateNeverExceedsInverseRelaxationTime) {
  // dD/dt <= 1/tau_r (docs/design.md, "Fracture"): over dt the increase is at most dt/tau_r.
  const double tau = 30e-6, a = 10.0;
  for (double dt : {1e-7, 1e-6, 1e-5}) EXPECT_LE(advance_damage(0.0, 1.0, dt, tau, a), dt / tau);
  EXPECT_DOUBLE_EQ(damage_rate(0.2, 0.2, tau, a), 0.0);
  EXPECT_NEAR(damage_rate(0.0, 1.0, tau, a), (1 - std::exp(-10.0)) / tau, 1e-6 / tau);
}

TEST(Damage, NeverDecreasesWhenTargetFalls) {
  EXPECT_DOUBLE_EQ(advance_damage(0.6, 0.2, 1e-3, 30e-6, 10.0), 0.6);
  EXPECT_DOUBLE_EQ(damage_rate(0.6, 0.2, 30e-6, 10.0), 0.0);
  // A sequence of rising and falling targets: D is non-decreasing throughout.
  double D = 0.0;
  const double targets[] = {0.3, 0.1, 0.7, 0.0, 1.0, 0.5};
  for (double Dt : targets) {
    const double next = advance_damage(D, Dt, 1e-5, 30e-6, 10.0);
    EXPECT_GE(next, D);
    D = next;
  }
}

TEST(Damage, CappedAtOneAndOneIsAbsorbing) {
  // Long after a full target, D is within rounding of 1 and never above.
  double D = 0.0;
  for (int i = 0; i < 1000; ++i) {
    D = advance_damage(D, 1.0, 1e-5, 30e-6, 10.0);
    ASSERT_LE(D, 1.0);
  }
  EXPECT_NEAR(D, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(advance_damage(1.0, 0.0, 1.0, 30e-6, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(advance_damage(1.0, 1.0, 1.0, 30e-6, 10.0), 1.0);
  EXPECT_DOUBLE_EQ(damage_rate(1.0, 1.0, 30e-6, 10.0), 0.0);
  // Never passes a target below 1 either.
  EXPECT_LE(advance_damage(0.0, 0.4, 10.0, 30e-6, 10.0), 0.4);
}

TEST(Damage, InvalidArgumentsThrowInputError) {
  EXPECT_THROW(advance_damage(1.2, 0.5, 1e-6, 30e-6, 10.0), InputError);
  EXPECT_THROW(advance_damage(0.2, 0.5, -1e-6, 30e-6, 10.0), InputError);
  EXPECT_THROW(advance_damage(0.2, 0.5, 1e-6, 0.0, 10.0), InputError);
  DamageModel bad;
  bad.delta_bar = 0.0;
  EXPECT_THROW(validate(bad), InputError);
  EXPECT_NO_THROW(validate(DamageModel{}));
}

TEST(TargetDamage, TractionRampKinksAtOnsetAndStrength) {
  const double lo = 1e6, bar = 3e6;
  EXPECT_DOUBLE_EQ(traction_target_damage(0.999e6, lo, bar), 0.0);
  EXPECT_DOUBLE_EQ(traction_target_damage(lo, lo, bar), 0.0);  // s = s_lo: start of the ramp
  EXPECT_DOUBLE_EQ(traction_target_damage(2e6, lo, bar), 0.5);
  EXPECT_NEAR(traction_target_damage(bar * (1 - 1e-12), lo, bar), 1.0, 1e-11);
  EXPECT_DOUBLE_EQ(traction_target_damage(bar, lo, bar), 1.0);  // s = s_bar: full target
  EXPECT_DOUBLE_EQ(traction_target_damage(10 * bar, lo, bar), 1.0);
}

TEST(TargetDamage, JumpRampKinksAtOnsetAndFullJump) {
  const double lo = 10e-6, bar = 50e-6;
  EXPECT_DOUBLE_EQ(jump_target_damage(5e-6, lo, bar), 0.0);
  EXPECT_DOUBLE_EQ(jump_target_damage(lo, lo, bar), 0.0);
  EXPECT_DOUBLE_EQ(jump_target_damage(20e-6, lo, bar), 0.25);
  EXPECT_DOUBLE_EQ(jump_target_damage(bar, lo, bar), 1.0);
}

TEST(TargetDamage, CombinationIsCappedHypotenuseEq11) {
  EXPECT_DOUBLE_EQ(combine_target_damage(0.3, 0.4), 0.5);
  EXPECT_DOUBLE_EQ(combine_target_damage(0.6, 0.8), 1.0);  // exactly on the cap
  EXPECT_DOUBLE_EQ(combine_target_damage(0.8, 0.8), 1.0);  // sqrt(1.28) capped by min(., 1)
  EXPECT_DOUBLE_EQ(combine_target_damage(0.0, 0.7), 0.7);
}

TEST(TargetDamage, EffectiveStressIgnoresCompressionAndWeighsShear) {
  EXPECT_DOUBLE_EQ(effective_stress({3e6, 4e6}, 1.0), 5e6);
  EXPECT_DOUBLE_EQ(effective_stress({-3e6, 4e6}, 1.0), 4e6);   // <s^1>_+ = 0 under compression
  EXPECT_DOUBLE_EQ(effective_stress({-3e6, -4e6}, 0.5), 2e6);  // shear counts either way, times beta_s
  EXPECT_DOUBLE_EQ(effective_stress({-1e6, 0.0}, 1.0), 0.0);
}

// Frictional shear drive: beta_s <|s_t| - mu_s <-s_n>_+>_+. Hand values
// with mu_s = 0.6: s_n = -3 MPa takes 1.8 MPa off the shear.
TEST(TargetDamage, FrictionalShearDriveEqualsThePapersInTensionAndLosesMuTimesPressureInCompression) {
  const auto f = ShearCriterion::frictional(1.0, 0.6);
  EXPECT_DOUBLE_EQ(effective_stress({3e6, 4e6}, f), 5e6);  // s_n >= 0: (8) as printed
  EXPECT_DOUBLE_EQ(effective_stress({3e6, 4e6}, f), effective_stress({3e6, 4e6}, 1.0));
  EXPECT_DOUBLE_EQ(effective_stress({0.0, -4e6}, f), 4e6);     // no friction without contact pressure
  EXPECT_NEAR(effective_stress({-3e6, 4e6}, f), 2.2e6, 1e-6);  // 4 - 0.6 * 3
  EXPECT_NEAR(effective_stress({-3e6, -4e6}, ShearCriterion::frictional(0.5, 0.6)), 1.1e6, 1e-6);
  EXPECT_DOUBLE_EQ(effective_stress({-10e6, 4e6}, f), 0.0);  // friction 6 MPa holds 4 MPa of shear
  EXPECT_DOUBLE_EQ(effective_stress({-3e6, 4e6}, ShearCriterion::paper(1.0)), 4e6);  // paper: no friction
  EXPECT_DOUBLE_EQ(shear_drive(-3e6, -4e6, ShearCriterion::paper(0.5)), 4e6);        // drive is before beta_s
}

// The damage model's keys reach the target damage (10a): 2.2 MPa of
// frictional drive against a strength of 4.4 MPa is D_t = 1/2.
TEST(TargetDamage, TargetDamageUsesTheModelsShearDrive) {
  DamageModel model;
  model.beta_s = 1.0;
  model.shear_drive = ShearDrive::frictional;
  model.shear_friction = 0.6;
  EXPECT_NEAR(target_damage({-3e6, 4e6}, {0.0, 0.0}, model, 4.4e6), 0.5, 1e-12);
  model.shear_drive = ShearDrive::paper;
  EXPECT_NEAR(target_damage({-3e6, 4e6}, {0.0, 0.0}, model, 4.4e6), 4.0 / 4.4, 1e-12);
  model.shear_friction = -0.1;
  EXPECT_THROW(validate(model), InputError);
}

TEST(TargetDamage, EffectiveJumpIgnoresInterpenetration) {
  EXPECT_DOUBLE_EQ(effective_jump({3e-6, 4e-6}, 1.0), 5e-6);
  EXPECT_DOUBLE_EQ(effective_jump({-3e-6, 4e-6}, 1.0), 4e-6);
  EXPECT_DOUBLE_EQ(effective_jump({-3e-6, 0.0}, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(effective_jump({0.0, 4e-6}, 0.5), 2e-6);
}

TEST(TargetDamage, CombinedFromTractionAndJump) {
  DamageModel m;  // s_lo = 0, delta_lo = 0, delta_bar = 50 um, beta = 1
  // s = 1.5 MPa of s_bar = 3 MPa -> 0.5; delta = 20 um of 50 -> 0.4 (opening)
  EXPECT_NEAR(target_damage({1.5e6, 0.0}, {20e-6, 0.0}, m, 3e6), std::sqrt(0.25 + 0.16), 1e-14);
  EXPECT_DOUBLE_EQ(target_damage({-5e6, 0.0}, {-20e-6, 0.0}, m, 3e6), 0.0);  // closed and compressed
}
