// The predictor-corrector tent solve (sdg/predictor_corrector_solver.hpp,
// docs/predictor-corrector.md) with the crack interfaces of the fracture
// layer, on a line of crack edges across the unit square hit by a plane
// tensile P pulse:
//  - with nothing to correct it is the plain solve, bit for bit;
//  - the damage it computes converges in time at second order where the
//    lagged single solve converges at first order (docs/design.md, "Formulation": the lag errs
//    by (tent duration)/tau_r per tent);
//  - the energy balance of a fracturing run is no worse;
//  - 1 and 2 threads give the same bits.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "sdgfrac/fracture/crack_edge_model.hpp"
#include "sdgfrac/fracture/crack_interface.hpp"
#include "sdgfrac/fracture/damage.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/plane_wave.hpp"
#include "tensile_pulse.hpp"

using namespace sdgfrac;
using namespace sdgfrac::fracture;
using sdg::Loading;
using sdg::Material;
using sdg::State;

namespace {

using pulse_test::amplitude, pulse_test::width, pulse_test::x_crack, pulse_test::pulse;

using pulse_test::CrackLine;

/// a == b element by element (bitwise for doubles), naming the first difference.
::testing::AssertionResult same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << "sizes " << a.size() << " and " << b.size();
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!(a[i] == b[i])) return ::testing::AssertionFailure() << "element " << i << ": " << a[i] << " != " << b[i];
  return ::testing::AssertionSuccess();
}

struct LineRun {
  std::vector<double> front;    ///< the final front solution
  std::vector<double> damage;   ///< D at every point of the line at the end time, edge by edge
  std::vector<double> opening;  ///< delta^1 at the same points [m]
  std::vector<double> state;    ///< every field of every point, then the crack energies
  double balance = 0;           ///< (E0 + W - K - U - D_diss) / E0
  double max_damage = 0;
  double seconds = 0;
  double tents_per_vertex = 0;
};

struct LineOptions {
  bool predictor_corrector = false;
  bool trapezoidal_target = false;  ///< single solve, D_t by the trapezoidal rule (DamageModel flag alone)
  double safety = 0.9;
  int threads = 1;
  double strength = 0.3e6;          ///< s_bar on every vertex [Pa]
  double relaxation_time = 30e-6;   ///< tau_r [s]
  bool add_cracks = true;           ///< the line's edges are bonded (D = 0) crack edges
  bool tag_as_perforation = false;  ///< the line is a fully debonded perforation instead
  int n = 16;
  int order = 1;  ///< p of the spacetime basis
};

LineRun run_line(const LineOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  CrackLine s(o.n, o.tag_as_perforation);
  Loading loading;
  loading.peak_pressure = 0.0;  // dry faces
  DamageModel damage;
  damage.relaxation_time = o.relaxation_time;
  damage.predictor_corrector = o.predictor_corrector || o.trapezoidal_target;
  CrackInterface cracks(s.mesh, damage, loading, std::vector<double>(s.mesh.vertex_count(), o.strength));
  if (o.add_cracks && !o.tag_as_perforation)
    for (int e : s.line) cracks.add_crack(e, 0.0, 0.0);
  CrackEdgeModel model(cracks.state());
  sdg::RunSetup setup;
  setup.mesh = &s.mesh;
  setup.material = s.material;
  setup.safety = o.safety;
  setup.order = o.order;
  setup.threads = o.threads;
  setup.boundary.outer = sdg::BoundaryCondition::absorbing(s.incident);
  setup.initial = [&](const mesh::Point& x) { return s.incident(x, 0.0); };
  setup.edge_model = &model;
  setup.predictor_corrector = o.predictor_corrector;
  sdg::ElastodynamicsRun run(setup);
  const double e0 = run.energy().total();
  const sdg::PitchStatistics stats = run.run(s.end_time());
  LineRun r;
  r.tents_per_vertex = static_cast<double>(stats.tents) / static_cast<double>(s.mesh.vertex_count());
  r.front = run.front().data();
  for (int e : s.line) {
    if (!cracks.crack_set().is_crack(e)) continue;
    for (const auto& p : cracks.state().points(e)) {
      EXPECT_NEAR(p.time, s.end_time(), 1e-12 * s.end_time());
      r.damage.push_back(p.damage);
      r.opening.push_back(p.jump[0]);
      r.max_damage = std::max(r.max_damage, p.damage);
      r.state.insert(r.state.end(), {p.damage, p.jump[0], p.jump[1], p.time, p.dissipated, p.fluid_work});
    }
    EXPECT_FALSE(cracks.state().has_prediction(e));  // every prediction was used and dropped
  }
  r.state.push_back(cracks.state().dissipated_energy());
  r.state.push_back(run.boundary_work());
  const sdg::FrontEnergy e = run.energy();
  r.balance =
      (e0 + run.boundary_work() + cracks.state().fluid_work() - e.total() - cracks.state().dissipated_energy()) / e0;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

/// Root mean square of a - b.
double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

double reference_impedance() {
  const sdg::ElasticMedium medium = sdg::ElasticMedium::from(Material{});
  return medium.impedance()[0];  // rho c_d, eq. (2)
}

/// Relative l2 difference of two front solutions (Bernstein coefficients,
/// blocks of 5 (sxx, syy, sxy, vx, vy) on equal triangles: an L2 norm up to
/// a constant), stresses divided by rho c_d so that both halves of the
/// state count alike (as in the energy).
double front_difference(const std::vector<double>& a, const std::vector<double>& ref, double z) {
  EXPECT_EQ(a.size(), ref.size());
  double diff = 0, norm = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double w = i % 5 < 3 ? 1.0 / z : 1.0;
    diff += w * w * (a[i] - ref[i]) * (a[i] - ref[i]);
    norm += w * w * ref[i] * ref[i];
  }
  return std::sqrt(diff / norm);
}

}  // namespace

TEST(PredictorCorrectorInterface, PredictionChangesNothingCommittedAndCorrectorUsesTheMidpointDamage) {
  CrackLine s(4, false);
  DamageModel damage;
  CrackInterface cracks(s.mesh, damage, Loading{}, std::vector<double>(s.mesh.vertex_count(), 0.1e6));
  const int e = s.line[0];
  cracks.add_crack(e, 0.0, 0.0);
  // Uniform tension 0.2 MPa on both sides, at rest: the bonded traction drives D_t = 1 (strength 0.1 MPa).
  const Eigen::Vector2d z = s.medium.impedance();
  const RiemannSide side{Eigen::Vector2d(0.2e6, 0.0), Eigen::Vector2d::Zero(), z};
  auto traces = [&](double, double) { return std::make_pair(side, side); };
  const double dt = 10e-6;
  auto interval = [&](double) { return SweptInterval{0.0, dt}; };
  const auto before = cracks.state().points(e);
  cracks.state().predict(e, interval, traces);
  ASSERT_TRUE(cracks.state().has_prediction(e));
  const auto& predicted = cracks.state().predicted_damage(e);
  for (std::size_t q = 0; q < before.size(); ++q) {
    EXPECT_EQ(cracks.state().points(e)[q].damage, before[q].damage);  // nothing committed
    EXPECT_EQ(cracks.state().points(e)[q].time, before[q].time);
    // D_t = 1 over the interval: the closed form of (6) from D = 0.
    EXPECT_DOUBLE_EQ(predicted[q], advance_damage(0.0, 1.0, dt, damage.relaxation_time, damage.h_decay));
  }
  EXPECT_GT(predicted[0], 0.1);
  EXPECT_DOUBLE_EQ(cracks.state().damage_at(e, 0.3, sdg::DamageView::predicted),
                   0.5 * predicted[0]);              // (D_old + D_pred)/2, D_old = 0
  EXPECT_EQ(cracks.state().damage_at(e, 0.3), 0.0);  // the lagged damage is untouched
  cracks.state().correct(e, interval, traces);
  EXPECT_FALSE(cracks.state().has_prediction(e));
  for (const auto& p : cracks.state().points(e)) {
    EXPECT_DOUBLE_EQ(p.damage, predicted[0]);  // same traces: the corrector's D_t is the predictor's
    EXPECT_EQ(p.time, dt);
  }
  EXPECT_THROW(cracks.state().correct(e, interval, traces), std::logic_error);  // no prediction left
}

TEST(PredictorCorrectorSolve, WithoutCrackEdgesItIsThePlainSolveBitForBit) {
  LineOptions o;
  o.add_cracks = false;
  const LineRun plain = run_line(o);
  o.predictor_corrector = true;
  const LineRun pc = run_line(o);
  ASSERT_TRUE(same_bits(plain.front, pc.front));
}

TEST(PredictorCorrectorSolve, WithDamageThatCannotChangeItIsThePlainSolveBitForBit) {
  // A fully debonded line (D = 1 stays 1): D_pred = D_old, the corrector
  // re-solves the predictor's system from the restored front, so any error
  // in saving / restoring the front under the star would show here.
  LineOptions o;
  o.tag_as_perforation = true;
  const LineRun plain = run_line(o);
  o.predictor_corrector = true;
  const LineRun pc = run_line(o);
  ASSERT_TRUE(same_bits(plain.front, pc.front));
  ASSERT_TRUE(same_bits(plain.state, pc.state));
}

TEST(PredictorCorrectorSolve, DamageAndOpeningConvergeAtSecondOrderInTimeWhereTheLaggedSolveIsFirstOrder) {
  // Fixed mesh, causality safety s, s/2, s/4: every tent's duration about
  // halves at each step. Three schemes:
  //  lagged:      D^n in the targets (5), D_t(t_old) in the closed form of (6);
  //  trapezoidal: D^n in the targets, mean D_t of the interval's ends (the
  //               DamageModel flag without the re-solve);
  //  PC:          predictor-corrector, D = (D^n + D_pred)/2 in the targets,
  //               trapezoidal D_t from the corrector's traces.
  // Theory (docs/predictor-corrector.md): D^n in the fluxes is late by half
  // a tent, an O(dt) error per unit time, so lagged and trapezoidal are
  // first order; the corrector's mid-tent damage and trapezoidal D_t are
  // O(dt^2): second order. The opening delta^1 = int (v*- - v*+) dt sees the
  // damage of the fluxes directly (w^1 is proportional to D for a bonded /
  // separating mix), so it shows the flux lag at leading order; D itself is
  // dominated by the D_t rule at these tent sizes (the trapezoidal scheme's
  // D error is pre-asymptotic and not asserted). Both are partly
  // bookkeeping (the corrector's jump rates are evaluated at the mid-tent
  // damage); the fields of the final front show what the re-solve itself
  // does to the waves.
  // The bulk has its own time error at fixed h, common to all schemes; on
  // this mesh it converges in s at only 1.3-1.8 for p = 1 (the pitched tents
  // are not self-similar in s), which would blur the corrector's order, so
  // the bulk is p = 2 here (docs/predictor-corrector.md).
  // Reference: PC at s/32, whose error is (1/8)^2 of that at s/4 for a
  // second-order scheme: negligible for all three.
  const double s = 0.8;
  LineOptions o;
  o.order = 2;
  o.predictor_corrector = true;
  o.safety = s / 32;
  const LineRun reference = run_line(o);
  double opening_scale = 0;
  for (double x : reference.opening) opening_scale = std::max(opening_scale, std::abs(x));
  std::printf("reference (PC, p = 2, safety %.4f): max D %.4f, max opening %.3e m, %.1f s\n", o.safety,
              reference.max_damage, opening_scale, reference.seconds);
  ASSERT_GT(reference.max_damage, 0.2);   // the interface damages over the passage of the pulse
  ASSERT_LT(reference.max_damage, 0.95);  // and stays away from D = 1 (no saturation kink)
  ASSERT_GT(opening_scale, 0.0);
  const char* names[3] = {"lagged", "trapezoidal", "PC"};
  const double z = reference_impedance();
  double d_err[3][3], w_err[3][3], f_err[3][3];  // [scheme][level]: D, opening (/ max opening), front
  for (int level = 0; level < 3; ++level) {
    o.safety = s / (1 << level);
    for (int scheme = 0; scheme < 3; ++scheme) {
      o.trapezoidal_target = scheme == 1;
      o.predictor_corrector = scheme == 2;
      const LineRun r = run_line(o);
      d_err[scheme][level] = rms_difference(r.damage, reference.damage);
      w_err[scheme][level] = rms_difference(r.opening, reference.opening) / opening_scale;
      f_err[scheme][level] = front_difference(r.front, reference.front, z);
      std::printf(
          "safety %.3f (%2.0f tents per vertex) %-11s: D error %.3e, opening error %.3e, front error %.3e (%.1f s)\n",
          o.safety, r.tents_per_vertex, names[scheme], d_err[scheme][level], w_err[scheme][level], f_err[scheme][level],
          r.seconds);
    }
  }
  // Observed orders over s -> s/4 (two halvings).
  auto order = [](const double* e) { return 0.5 * std::log2(e[0] / e[2]); };
  for (int scheme = 0; scheme < 3; ++scheme)
    std::printf("observed order over s -> s/4, %-11s: D %.2f, opening %.2f, front %.2f\n", names[scheme],
                order(d_err[scheme]), order(w_err[scheme]), order(f_err[scheme]));
  // Theory: 1, 1 and 2. Margins: 0.4 below for the kinks of the damage law
  // (<D_t - D>_+ in (6), <s^1>_+ in (8)) and the tent sequences; 0.5 above
  // the first-order schemes' 1, whose O(dt^2) terms are not yet small at
  // s = 0.8 (their step orders fall towards 1 with s, docs/predictor-corrector.md).
  EXPECT_GT(order(d_err[0]), 0.6);
  EXPECT_LT(order(d_err[0]), 1.5);
  EXPECT_GT(order(w_err[0]), 0.6);
  EXPECT_LT(order(w_err[0]), 1.5);
  EXPECT_GT(order(w_err[1]), 0.6);
  EXPECT_LT(order(w_err[1]), 1.5);
  EXPECT_GT(order(f_err[0]), 0.6);
  EXPECT_LT(order(f_err[0]), 1.5);
  EXPECT_GT(order(f_err[1]), 0.6);
  EXPECT_LT(order(f_err[1]), 1.5);
  EXPECT_GT(order(d_err[2]), 1.6);
  EXPECT_GT(order(w_err[2]), 1.6);
  EXPECT_GT(order(f_err[2]), 1.6);
  for (int level = 0; level < 3; ++level) {
    EXPECT_LT(d_err[2][level], d_err[0][level]) << "level " << level;
    EXPECT_LT(w_err[2][level], w_err[0][level]) << "level " << level;
    EXPECT_LT(w_err[2][level], w_err[1][level]) << "level " << level;
    EXPECT_LT(f_err[2][level], f_err[1][level]) << "level " << level;
  }
  EXPECT_LT(d_err[2][2], d_err[1][2]);  // on the finest level the re-solve beats the D_t rule alone
}

TEST(PredictorCorrectorSolve, EnergyBalanceOfAFracturingRunIsNoWorse) {
  // Strength 0.1 MPa under the 0.22 MPa pulse: the line breaks (D -> 1).
  LineOptions o;
  o.add_cracks = false;
  const LineRun intact = run_line(o);  // the bulk's own numerical dissipation
  o.add_cracks = true;
  o.strength = 0.1e6;
  const LineRun lagged = run_line(o);
  o.predictor_corrector = true;
  const LineRun pc = run_line(o);
  std::printf(
      "energy balance residual (E0 + W - K - U - D)/E0: intact %.4e; fracturing line (max D %.3f / %.3f): "
      "lagged %.4e, predictor-corrector %.4e\n",
      intact.balance, lagged.max_damage, pc.max_damage, lagged.balance, pc.balance);
  EXPECT_GT(pc.max_damage, 0.9);
  // The residual is the upwind scheme's numerical dissipation plus the
  // time quadrature of the interface bookkeeping; the corrector must not add to it.
  EXPECT_LE(std::abs(pc.balance), std::abs(lagged.balance) * 1.02 + 1e-6);
}

TEST(PredictorCorrectorSolve, OneAndTwoThreadsGiveTheSameBits) {
  LineOptions o;
  o.predictor_corrector = true;
  o.strength = 0.1e6;
  o.threads = 1;
  const LineRun one = run_line(o);
  o.threads = 2;
  const LineRun two = run_line(o);
  ASSERT_TRUE(same_bits(one.state, two.state));
  ASSERT_TRUE(same_bits(one.front, two.front));
  EXPECT_GT(one.max_damage, 0.1);
}

TEST(PredictorCorrectorSolve, RunRefusesAnEdgeModelThatCannotPredict) {
  // A model with only the single-solve interface (can_predict() false): the
  // run cannot re-solve with it and says so instead of silently solving once.
  struct BondedOnly : sdg::EdgeTargetModel {
    bool overrides(int) const override { return true; }
    sdg::RiemannTarget target(const sdg::EdgePoint&, const sdg::RiemannSide& plus, const sdg::RiemannSide& minus,
                              sdg::DamageView) const override {
      return sdg::bonded_target(plus, minus);
    }
  } bonded;
  CrackLine s(4, false);
  sdg::RunSetup setup;
  setup.mesh = &s.mesh;
  setup.edge_model = &bonded;
  setup.predictor_corrector = true;
  EXPECT_THROW(sdg::ElastodynamicsRun run(setup), std::invalid_argument);
  // The crack model can: accepted.
  CrackInterface cracks(s.mesh, DamageModel{}, Loading{}, std::vector<double>(s.mesh.vertex_count(), 1e6));
  CrackEdgeModel model(cracks.state());
  setup.edge_model = &model;
  EXPECT_NO_THROW(sdg::ElastodynamicsRun run(setup));
}
