// Contact modes and macroscopic targets, checked against the characteristic
// relations written out here (s* = s+ + Z+ (v*+ - v+) = s- - Z- (v*- - v-)).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sdgfrac/fracture/contact.hpp"

using namespace sdgfrac::fracture;
using Eigen::Vector2d;

namespace {

const double rho = 2500, cd = 2981, cs = 1826;

RiemannSide side(Vector2d s, Vector2d v, double scale = 1.0) {
  return {s, v, Vector2d(scale * rho * cd, scale * rho * cs)};
}

// Residuals of the characteristics carried from each side (relative to the traction scale).
void expect_characteristics(const RiemannSide& p, const RiemannSide& m, const RiemannTarget& t) {
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(t.traction[i], p.traction[i] + p.impedance[i] * (t.velocity_plus[i] - p.velocity[i]), 1e-6)
        << "side + component " << i;
    EXPECT_NEAR(t.traction[i], m.traction[i] - m.impedance[i] * (t.velocity_minus[i] - m.velocity[i]), 1e-6)
        << "side - component " << i;
  }
}

}  // namespace

TEST(Contact, SeparationTractionEqualsPrescribedPressure) {
  const auto p = side({2e6, 1e6}, {0.1, 0.0}), m = side({1e6, -3e5}, {-0.1, 0.05});
  const Vector2d S(-7e6, 0.0);  // pressurised face, S^1 = -p
  ContactMode mode;
  const RiemannTarget t = debonded_target(p, m, S, 0.6, &mode);
  EXPECT_EQ(mode, ContactMode::separation);
  EXPECT_EQ(t.traction[0], -7e6);
  EXPECT_EQ(t.traction[1], 0.0);
  expect_characteristics(p, m, t);
  EXPECT_GT(t.velocity_minus[0] - t.velocity_plus[0], 0.0);  // faces open
}

TEST(Contact, CompressedFacesSelectContactAndDoNotInterpenetrate) {
  const auto p = side({-5e6, 0.5e6}, {0.0, 0.0}), m = side({-5e6, 0.5e6}, {0.0, 0.0});
  ContactMode mode;
  const RiemannTarget t = debonded_target(p, m, Vector2d::Zero(), 0.6, &mode);
  EXPECT_EQ(mode, ContactMode::contact_stick);  // |0.5| <= 0.6 * 5
  EXPECT_DOUBLE_EQ(t.velocity_plus[0], t.velocity_minus[0]);
  EXPECT_NEAR(t.traction[0], -5e6, 1e-6);
  EXPECT_NEAR(t.traction[1], 0.5e6, 1e-6);
  expect_characteristics(p, m, t);
}

TEST(Contact, StickInsideFrictionConeEqualsBondedSolution) {
  const auto p = side({-4e6, 1e6}, {0.02, 0.01}), m = side({-6e6, 1.5e6}, {-0.01, -0.02});
  // Stick (bonded) traction computed here from the characteristics.
  const double zp = p.impedance[1], zm = m.impedance[1];
  const double st = (zm * 1e6 + zp * 1.5e6) / (zp + zm) + zp * zm * (-0.02 - 0.01) / (zp + zm);
  const double sn_z = p.impedance[0], sn_w = m.impedance[0];
  const double sn = (sn_w * -4e6 + sn_z * -6e6) / (sn_z + sn_w) + sn_z * sn_w * (-0.01 - 0.02) / (sn_z + sn_w);
  ASSERT_LT(std::abs(st), 0.6 * std::abs(sn));  // the case is inside the cone
  ContactMode mode;
  const RiemannTarget t = contact_target(p, m, Vector2d::Zero(), 0.6, &mode);
  EXPECT_EQ(mode, ContactMode::contact_stick);
  EXPECT_NEAR(t.traction[1], st, 1e-6);
  EXPECT_NEAR(t.traction[0], sn, 1e-6);
  EXPECT_DOUBLE_EQ(t.velocity_plus[1], t.velocity_minus[1]);  // no slip
  expect_characteristics(p, m, t);
}

TEST(Contact, SlipTangentialTractionEqualsCoulombLimit) {
  const double mu = 0.6;
  // Tangential velocity jump drives a stick traction far outside the cone.
  const auto p = side({-2e6, 0.0}, {0.0, -1.0}), m = side({-2e6, 0.0}, {0.0, 1.0});
  ContactMode mode;
  const RiemannTarget t = contact_target(p, m, Vector2d::Zero(), mu, &mode);
  EXPECT_EQ(mode, ContactMode::contact_slip);
  EXPECT_NEAR(t.traction[0], -2e6, 1e-6);                // normal part bonded
  EXPECT_NEAR(std::abs(t.traction[1]), mu * 2e6, 1e-6);  // |s_t| = mu_f |s_n|
  const double slip = t.velocity_minus[1] - t.velocity_plus[1];
  EXPECT_GT(slip, 0.0);
  EXPECT_GT(t.traction[1] * slip, 0.0);  // friction power s_t w > 0: dissipates
  EXPECT_DOUBLE_EQ(t.velocity_plus[0], t.velocity_minus[0]);
  expect_characteristics(p, m, t);
  // Mirror: the opposite slip gives the opposite friction traction.
  const RiemannTarget r =
      contact_target(side({-2e6, 0.0}, {0.0, 1.0}), side({-2e6, 0.0}, {0.0, -1.0}), Vector2d::Zero(), mu);
  EXPECT_NEAR(r.traction[1], -t.traction[1], 1e-6);
}

TEST(Contact, SlipSwitchesToStickExactlyAtTheConeEdge) {
  // Stick traction s_ST^2 = Z/2 * (v- - v+) for identical sides at rest in shear-free contact.
  const double z = rho * cs, sn = -1e6, mu = 0.5;
  const double w_edge = 2 * mu * std::abs(sn) / z;  // jump giving |s_ST^2| = mu |s_n|
  ContactMode below, above;
  contact_target(side({sn, 0}, {0, 0}), side({sn, 0}, {0, 0.99 * w_edge}), Vector2d::Zero(), mu, &below);
  const RiemannTarget t =
      contact_target(side({sn, 0}, {0, 0}), side({sn, 0}, {0, 1.01 * w_edge}), Vector2d::Zero(), mu, &above);
  EXPECT_EQ(below, ContactMode::contact_stick);
  EXPECT_EQ(above, ContactMode::contact_slip);
  EXPECT_NEAR(t.traction[1], mu * std::abs(sn), 1e-6);
}

TEST(Contact, PressurisedCrackStaysInContactOnlyWhenClosedHarderThanPressure) {
  const Vector2d S(-5e6, 0.0);  // p = 5 MPa in the crack
  ContactMode mode;
  // Rock squeezes the faces at 4 MPa < p: the fluid opens them.
  debonded_target(side({-4e6, 0}, {0, 0}), side({-4e6, 0}, {0, 0}), S, 0.6, &mode);
  EXPECT_EQ(mode, ContactMode::separation);
  // At 6 MPa > p: contact, friction from the solid contact pressure 1 MPa.
  const RiemannTarget t = debonded_target(side({-6e6, 2e6}, {0, 0}), side({-6e6, 2e6}, {0, 0}), S, 0.6, &mode);
  EXPECT_EQ(mode, ContactMode::contact_slip);
  EXPECT_NEAR(t.traction[0], -6e6, 1e-6);
  EXPECT_NEAR(t.traction[1], 0.6 * 1e6, 1e-6);
}

TEST(Contact, MacroscopicTargetsInterpolateBondedAndDebonded) {
  const auto p = side({1e6, 2e5}, {0.05, 0.0}), m = side({2e6, -1e5}, {-0.02, 0.01});
  const Vector2d S = Vector2d::Zero();
  const RiemannTarget b = sdgfrac::sdg::bonded_target(p, m);
  const RiemannTarget d = sdgfrac::sdg::separation_target(p, m, S);
  const InterfaceTargets t0 = interface_targets(p, m, 0.0, S, 0.6);
  const InterfaceTargets t1 = interface_targets(p, m, 1.0, S, 0.6);
  const InterfaceTargets tq = interface_targets(p, m, 0.25, S, 0.6);
  EXPECT_EQ(t1.debonded_mode, ContactMode::separation);
  EXPECT_TRUE(t0.macroscopic.traction.isApprox(b.traction));
  EXPECT_TRUE(t1.macroscopic.traction.isApprox(S) || t1.macroscopic.traction.norm() < 1e-9);
  EXPECT_TRUE(t1.macroscopic.velocity_plus.isApprox(d.velocity_plus));
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(tq.macroscopic.traction[i], 0.75 * b.traction[i] + 0.25 * d.traction[i], 1e-6);                  // (5a)
    EXPECT_NEAR(tq.macroscopic.velocity_plus[i], 0.75 * b.velocity_plus[i] + 0.25 * d.velocity_plus[i], 1e-12);  // (5b)
    EXPECT_NEAR(tq.macroscopic.velocity_minus[i], 0.75 * b.velocity_minus[i] + 0.25 * d.velocity_minus[i], 1e-12);
  }
  // Blends of two characteristic-consistent states are consistent (the relations are linear).
  expect_characteristics(p, m, tq.macroscopic);
}

TEST(Contact, DebondedInterfaceNeverTakesEnergyBackFromPressureFreeFaces) {
  // Dry crack (S = 0): every debonded mode's power s*.w is >= 0 (separation: 0,
  // stick: 0, slip: friction work > 0).
  for (double vt : {-2.0, -0.1, 0.0, 0.3, 3.0})
    for (double sn : {-3e6, -1e5, 1e5, 2e6}) {
      const auto p = side({sn, 1e5}, {0.01, vt}), m = side({sn, -2e5}, {-0.01, -vt});
      const RiemannTarget t = debonded_target(p, m, Vector2d::Zero(), 0.6);
      const Vector2d w = t.velocity_minus - t.velocity_plus;
      EXPECT_GE(t.traction.dot(w), -1e-9) << "vt=" << vt << " sn=" << sn;
    }
}

TEST(LaggedMode, TargetsInAFixedModeAreAffineInTheTraces) {
  // The tent kernel identifies the targets as an affine map of the traces;
  // for every fixed mode: T(a x + (1 - a) y) = a T(x) + (1 - a) T(y).
  const auto x0 = side({-3e6, 1e6}, {0.1, -0.2}), x1 = side({-1e6, -2e6}, {0.0, 0.3});
  const auto y0 = side({2e6, 0.5e6}, {-0.3, 0.1}), y1 = side({-4e6, 3e6}, {0.2, 0.0});
  const double a = 0.3;
  auto mix = [&](const RiemannSide& p, const RiemannSide& q) {
    return RiemannSide{a * p.traction + (1 - a) * q.traction, a * p.velocity + (1 - a) * q.velocity, p.impedance};
  };
  const Vector2d S(-2e6, 0.0);
  for (DebondedMode mode : {DebondedMode{ContactMode::separation, 0}, DebondedMode{ContactMode::contact_stick, 0},
                            DebondedMode{ContactMode::contact_slip, 1}, DebondedMode{ContactMode::contact_slip, -1}}) {
    const auto tx = interface_targets_in_mode(x0, x1, 0.7, S, 0.6, mode).macroscopic;
    const auto ty = interface_targets_in_mode(y0, y1, 0.7, S, 0.6, mode).macroscopic;
    const auto tm = interface_targets_in_mode(mix(x0, y0), mix(x1, y1), 0.7, S, 0.6, mode).macroscopic;
    EXPECT_LT((tm.traction - (a * tx.traction + (1 - a) * ty.traction)).norm(), 1e-6) << to_string(mode.mode);
    EXPECT_LT((tm.velocity_plus - (a * tx.velocity_plus + (1 - a) * ty.velocity_plus)).norm(), 1e-12);
    EXPECT_LT((tm.velocity_minus - (a * tx.velocity_minus + (1 - a) * ty.velocity_minus)).norm(), 1e-12);
  }
}

TEST(LaggedMode, FixedModeEqualsSelectedSolutionWhenTheModeIsRight) {
  const Vector2d S(-1e6, 0.0);
  const RiemannSide cases[][2] = {
      {side({2e6, 1e5}, {0, 0}), side({1e6, 0}, {0, 0})},      // opens
      {side({-5e6, 1e6}, {0, 0}), side({-5e6, 1e6}, {0, 0})},  // stick
      {side({-3e6, 0}, {0, -1}), side({-3e6, 0}, {0, 1})},     // slip, +
      {side({-3e6, 0}, {0, 1}), side({-3e6, 0}, {0, -1})},     // slip, -
  };
  for (const auto& c : cases) {
    const DebondedMode mode = select_debonded_mode(c[0], c[1], S, 0.6);
    ContactMode selected;
    const RiemannTarget direct = debonded_target(c[0], c[1], S, 0.6, &selected);
    EXPECT_EQ(mode.mode, selected);
    const RiemannTarget fixed = debonded_target_in_mode(c[0], c[1], S, 0.6, mode);
    EXPECT_LT((fixed.traction - direct.traction).norm(), 1e-6);
    EXPECT_LT((fixed.velocity_plus - direct.velocity_plus).norm(), 1e-12);
    EXPECT_LT((fixed.velocity_minus - direct.velocity_minus).norm(), 1e-12);
  }
}

TEST(Contact, OpenGapMeansSeparationEvenUnderCompression) {
  // Faces 2 um apart, pushed together: no contact until the gap closes.
  const auto p = side({-3e6, 1e6}, {0.1, 0}), m = side({-3e6, 1e6}, {-0.1, 0});
  ContactMode closed, open;
  debonded_target(p, m, Vector2d::Zero(), 0.6, &closed, 0.0);
  const RiemannTarget t = debonded_target(p, m, Vector2d::Zero(), 0.6, &open, 2e-6);
  EXPECT_NE(closed, ContactMode::separation);
  EXPECT_EQ(open, ContactMode::separation);
  EXPECT_EQ(t.traction, Vector2d::Zero());
  EXPECT_LT(t.velocity_minus[0] - t.velocity_plus[0], 0.0);  // the gap closes
  EXPECT_EQ(select_debonded_mode(p, m, Vector2d::Zero(), 0.6, 2e-6).mode, ContactMode::separation);
}

TEST(LaggedMode, ClosedFormAffineMapEqualsTheTargetsInEveryMode) {
  // interface_affine_in_mode is what the tent kernel solves with; it must be
  // interface_targets_in_mode(...).macroscopic, for every mode and D.
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> stress(-5e6, 5e6), velocity(-2.0, 2.0), unit(0.0, 1.0);
  const Vector2d z(rho * cd, rho * cs), S(-6e6, 0.0);
  const std::vector<DebondedMode> modes{{ContactMode::separation, 0.0},
                                        {ContactMode::contact_stick, 0.0},
                                        {ContactMode::contact_slip, 1.0},
                                        {ContactMode::contact_slip, -1.0}};
  for (const DebondedMode& mode : modes)
    for (int trial = 0; trial < 20; ++trial) {
      const double D = trial == 0 ? 0.0 : (trial == 1 ? 1.0 : unit(rng));
      const RiemannSide p{{stress(rng), stress(rng)}, {velocity(rng), velocity(rng)}, z};
      const RiemannSide m{{stress(rng), stress(rng)}, {velocity(rng), velocity(rng)}, z};
      const RiemannTarget expected = interface_targets_in_mode(p, m, D, S, 0.6, mode).macroscopic;
      const RiemannTarget got = interface_affine_in_mode(z, z, D, S, 0.6, mode).apply(p, m);
      for (int i = 0; i < 2; ++i) {
        EXPECT_NEAR(got.traction[i], expected.traction[i], 1e-7) << to_string(mode.mode) << " D " << D;
        EXPECT_NEAR(got.velocity_plus[i], expected.velocity_plus[i], 1e-12) << to_string(mode.mode);
        EXPECT_NEAR(got.velocity_minus[i], expected.velocity_minus[i], 1e-12) << to_string(mode.mode);
      }
    }
}

TEST(LaggedMode, ModeChangeTractionIsTheJumpOfTheLawTimesD) {
  const double mu = 0.5, sn = -1e6, z = rho * cs;
  const DebondedMode separation{ContactMode::separation, 0.0}, stick{ContactMode::contact_stick, 0.0},
      slip{ContactMode::contact_slip, 1.0};
  // Just past the cone's edge (SlipSwitchesToStickExactlyAtTheConeEdge): the
  // stick traction is 1.01 mu |s_n|, the slip one mu |s_n|.
  const double w_edge = 2 * mu * std::abs(sn) / z;
  const auto p = side({sn, 0}, {0, 0}), m = side({sn, 0}, {0, 1.01 * w_edge});
  EXPECT_NEAR(mode_change_traction(p, m, 0.5, Vector2d::Zero(), mu, stick, slip), 0.5 * 0.01 * mu * std::abs(sn), 1e-6);
  EXPECT_EQ(mode_change_traction(p, m, 0.5, Vector2d::Zero(), mu, slip, slip), 0.0);
  // Identical sides at rest under compression and shear: stick carries the
  // traces' traction, separation the open faces' S = 0.
  const auto q = side({-5e6, 0.5e6}, {0, 0});
  EXPECT_NEAR(mode_change_traction(q, q, 0.8, Vector2d::Zero(), mu, stick, separation), 0.8 * std::hypot(5e6, 0.5e6),
              1e-6);
  EXPECT_EQ(mode_change_traction(q, q, 0.0, Vector2d::Zero(), mu, stick, separation), 0.0);  // intact: bonded
  // At zero contact pressure separation and slip agree (the law is continuous there).
  const auto r = side({0, 1e6}, {0, 0});
  EXPECT_NEAR(mode_change_traction(r, r, 1.0, Vector2d::Zero(), mu, separation, slip), 0.0, 1e-6);
}
