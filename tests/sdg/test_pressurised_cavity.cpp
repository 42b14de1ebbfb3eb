// The exact pressurised-cavity solution (sdg/pressurised_cavity.hpp) and its
// ingredients, each against an independent value: K0/K1 against reference
// values and their asymptotic expansion, the two Laplace inversions against
// transforms with known originals, and the cavity response against its
// static limit, its wave-front arrival and jump, and the other inversion.
#include <gtest/gtest.h>

#include <cmath>

#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/sdg/bessel_k.hpp"
#include "sdgfrac/sdg/laplace_inversion.hpp"
#include "sdgfrac/sdg/pressurised_cavity.hpp"

using namespace sdgfrac;
using namespace sdgfrac::sdg;

namespace {

struct BesselValue {
  int nu;
  Complex z, k;  // K_nu(z)
};

// K_nu(z) from mpmath.besselk at 25 digits.
const BesselValue reference_values[] = {
    {0, {1.0, 0.0}, {0.42102443824070833, 0.0}},
    {1, {1.0, 0.0}, {0.60190723019723457, 0.0}},
    {0, {0.1, 0.0}, {2.4270690247020166, 0.0}},
    {1, {0.1, 0.0}, {9.8538447808706056, 0.0}},
    {0, {10.0, 0.0}, {1.7780062316167652e-5, 0.0}},
    {1, {10.0, 0.0}, {1.8648773453825585e-5, 0.0}},
    {0, {2.0, 3.0}, {-0.082968526567625515, 0.027949603635183424}},
    {1, {2.0, 3.0}, {-0.086499976481281729, 0.039061434005214472}},
    {0, {-1.0, 0.5}, {-0.55211911572941306, -3.4464688824145212}},
    {1, {-1.0, 0.5}, {-1.4421417982485847, -2.0116502950884671}},
    {0, {-3.0, -0.2}, {-2.4367916219987847, 15.102267595660342}},
    {1, {-3.0, -0.2}, {-2.2651342890897873, 12.228601872086471}},
    {0, {0.02, 5.0}, {0.47443266234741681, 0.27435815439878443}},
    {1, {0.02, 5.0}, {0.50404385080480741, 0.22876502181635974}},
    {0, {0.001, -0.002}, {6.2189635313450788, 1.1071406684674873}},
    {1, {0.001, -0.002}, {199.9955333726363, 400.00616539330706}},
};

/// e^z K_nu(z) sqrt(2 z / pi) ~ sum_k a_k(nu) / z^k, a_k = prod_{j=1}^k (4 nu^2 - (2j - 1)^2) / (k! 8^k)
/// (DLMF 10.40.2), truncated at its smallest term: error ~ e^{-2|z|}.
Complex asymptotic_scaled_k(int nu, Complex z) {
  Complex term = 1.0, sum = 1.0;
  for (int k = 1; k < 200; ++k) {
    const Complex next = term * (4.0 * nu * nu - (2.0 * k - 1) * (2.0 * k - 1)) / (8.0 * k * z);
    if (std::abs(next) > std::abs(term)) break;
    term = next;
    sum += term;
  }
  return sum * std::sqrt(M_PI / (2.0 * z));
}

PressurisedCavity paper_rock_cavity(WallLoad load) {
  PressurisedCavity c;
  c.medium = ElasticMedium::from(Material{});
  c.radius = 0.1;
  c.pressure = 1.0e6;
  c.load = load;
  c.ramp_time = 0.5 * c.radius / c.medium.dilatational_speed();
  return c;
}

}  // namespace

TEST(BesselK, MatchesReferenceValuesInTheWholeCutPlane) {
  for (const BesselValue& ref : reference_values) {
    const Complex k = std::exp(-ref.z) * scaled_bessel_k(ref.nu, ref.z);
    EXPECT_LT(std::abs(k - ref.k), 1e-12 * std::abs(ref.k)) << "K" << ref.nu << ref.z;
  }
}

TEST(BesselK, ApproachesItsAsymptoticExpansionForLargeArguments) {
  for (double modulus : {40.0, 300.0})
    for (double angle : {0.0, 0.8, 1.5, 1.65, 2.3, 2.9, -1.2, -3.0})
      for (int nu : {0, 1}) {
        const Complex z = std::polar(modulus, angle);
        const Complex exact = asymptotic_scaled_k(nu, z);
        EXPECT_LT(std::abs(scaled_bessel_k(nu, z) - exact), 1e-8 * std::abs(exact)) << "K" << nu << z;
      }
}

TEST(LaplaceInversion, BothMethodsInvertTransformsWithKnownOriginals) {
  const LaplaceTransform unit_step = [](Complex s) { return 1.0 / s; };
  const LaplaceTransform decay = [](Complex s) { return 1.0 / (s + 2.0); };                // e^{-2t}
  const LaplaceTransform root = [](Complex s) { return 1.0 / std::sqrt(s); };              // 1 / sqrt(pi t)
  const LaplaceTransform ramp_bend = [](Complex s) { return 1.0 / (s * s * (s + 1.0)); };  // t - 1 + e^{-t}
  for (double t : {0.01, 0.5, 2.0, 7.0}) {
    for (auto invert : {invert_talbot, invert_euler}) {
      auto inv = [&](const LaplaceTransform& f) { return invert(f, t, invert == invert_talbot ? 20 : 15); };
      EXPECT_NEAR(inv(unit_step), 1.0, 1e-9) << t;
      EXPECT_NEAR(inv(decay), std::exp(-2 * t), 1e-9) << t;
      EXPECT_NEAR(inv(root), 1.0 / std::sqrt(M_PI * t), 1e-9 / std::sqrt(t)) << t;
      EXPECT_NEAR(inv(ramp_bend), t - 1.0 + std::exp(-t), 1e-9 * (1 + t)) << t;
    }
  }
}

TEST(PressurisedCavity, TendsToTheStaticLameStateUnderAHeldLoad) {
  // t -> inf: sigma_tt(a) -> +p, sigma_rr(a) -> -p, u_r(a) -> p a / (2 mu);
  // at r = 2a: sigma_rr -> -p/4, sigma_tt -> +p/4 (Lame, a^2 / r^2). The
  // approach is ~ (a / c_d t)^2, so 1e-3 at t = 200 a/c_d.
  for (WallLoad load : {WallLoad::step, WallLoad::ramp}) {
    const PressurisedCavity c = paper_rock_cavity(load);
    const double a = c.radius, p = c.pressure, t = 200 * a / c.medium.dilatational_speed();
    const CavityResponse wall = cavity_response(c, a, t), out = cavity_response(c, 2 * a, t);
    EXPECT_NEAR(wall.sigma_rr, -p, 1e-8 * p);
    EXPECT_NEAR(wall.sigma_tt, p, 1e-3 * p);
    EXPECT_NEAR(wall.u_r, p * a / (2 * c.medium.mu), 1e-3 * p * a / (2 * c.medium.mu));
    EXPECT_NEAR(out.sigma_rr, -p / 4, 1e-3 * p);
    EXPECT_NEAR(out.sigma_tt, p / 4, 1e-3 * p);
    EXPECT_LT(std::abs(wall.v_r), 1e-6 * p / (c.medium.density * c.medium.dilatational_speed()));
  }
}

TEST(PressurisedCavity, WallHoopStressJumpsToTheUniaxialStrainValue) {
  // At t = 0+ the wall moves as a plane P wave (1D strain): sigma_rr = -p,
  // sigma_tt = -lambda / (lambda + 2 mu) p, v_r = p / Z_d.
  const PressurisedCavity c = paper_rock_cavity(WallLoad::step);
  const double p = c.pressure, z_d = c.medium.density * c.medium.dilatational_speed();
  const CavityResponse q = cavity_response(c, c.radius, 1e-5 * c.radius / c.medium.dilatational_speed());
  const double lambda = c.medium.lambda, mu = c.medium.mu;
  EXPECT_NEAR(q.sigma_rr, -p, 1e-8 * p);
  EXPECT_NEAR(q.sigma_tt, -lambda / (lambda + 2 * mu) * p, 1e-4 * p);
  EXPECT_NEAR(q.v_r, p / z_d, 1e-4 * p / z_d);
}

TEST(PressurisedCavity, NothingArrivesBeforeThePWaveAndTheFrontCarriesTheCylindricalJump) {
  // Inverting the full transform (front delay included) with the Euler method,
  // which only samples the right half-plane: ~0 before t = (r - a) / c_d. The
  // Euler sum is a Fourier series of an original with a jump at the front:
  // ~1e-3 p off within ~0.1 (r - a) / c_d of it, so the checks keep away.
  const PressurisedCavity c = paper_rock_cavity(WallLoad::step);
  const double a = c.radius, p = c.pressure, c_d = c.medium.dilatational_speed();
  for (double r : {1.5 * a, 2 * a, 4 * a}) {
    const double arrival = (r - a) / c_d;
    for (double fraction : {0.25, 0.5, 0.75}) {
      const double t = fraction * arrival;
      const LaplaceTransform srr = [&](Complex s) { return cavity_transform(c, r, s).sigma_rr; };
      const LaplaceTransform stt = [&](Complex s) { return cavity_transform(c, r, s).sigma_tt; };
      EXPECT_LT(std::abs(invert_euler(srr, t)), 1e-4 * p) << "r/a " << r / a << " t/arrival " << fraction;
      EXPECT_LT(std::abs(invert_euler(stt, t)), 1e-4 * p) << "r/a " << r / a << " t/arrival " << fraction;
      const CavityResponse q = cavity_response(c, r, t);
      EXPECT_EQ(q.sigma_rr, 0.0);
      EXPECT_EQ(q.sigma_tt, 0.0);
    }
    // After the front the full inversion agrees with the delay-free one, to
    // the ~1e-3 p with which the Euler sum represents the jump behind it.
    const double later = 2.5 * arrival;
    const LaplaceTransform srr = [&](Complex s) { return cavity_transform(c, r, s).sigma_rr; };
    EXPECT_NEAR(invert_euler(srr, later), cavity_response(c, r, later).sigma_rr, 2e-3 * p);
    // Just behind the front: the step's plane-wave jump with cylindrical
    // spreading sqrt(a / r), sigma_tt / sigma_rr = lambda / (lambda + 2 mu).
    const CavityResponse front = cavity_response(c, r, arrival + 1e-5 * a / c_d);
    const double lambda = c.medium.lambda, mu = c.medium.mu;
    EXPECT_NEAR(front.sigma_rr, -p * std::sqrt(a / r), 1e-4 * p);
    EXPECT_NEAR(front.sigma_tt, -p * std::sqrt(a / r) * lambda / (lambda + 2 * mu), 1e-4 * p);
  }
}

TEST(PressurisedCavity, TalbotAndEulerInversionsAgree) {
  double worst = 0;
  for (WallLoad load : {WallLoad::step, WallLoad::ramp}) {
    const PressurisedCavity c = paper_rock_cavity(load);
    const double a = c.radius, p = c.pressure, c_d = c.medium.dilatational_speed();
    const double u_scale = p * a / (2 * c.medium.mu), v_scale = p / (c.medium.density * c_d);
    for (double r : {a, 1.3 * a, 2 * a, 3 * a})
      for (double t_over : {0.05, 0.4, 1.0, 1.7, 2.5, 4.0, 6.0, 10.0, 25.0}) {
        const double t = t_over * a / c_d;
        const CavityResponse x = cavity_response(c, r, t, InversionMethod::talbot);
        const CavityResponse y = cavity_response(c, r, t, InversionMethod::euler);
        const double e = std::max({std::abs(x.sigma_rr - y.sigma_rr) / p, std::abs(x.sigma_tt - y.sigma_tt) / p,
                                   std::abs(x.u_r - y.u_r) / u_scale, std::abs(x.v_r - y.v_r) / v_scale});
        worst = std::max(worst, e);
        EXPECT_LT(e, 1e-4) << "r/a " << r / a << " t c_d/a " << t_over;
      }
  }
  std::printf("[ cavity   ] Talbot vs Euler: max difference %.2e (of p, p a/2mu, p/Z_d)\n", worst);
}
