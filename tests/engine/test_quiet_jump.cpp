// The quiet-stretch jump (engine/quiet_jump.hpp; docs/quiet-jump.md): its
// pure parts against closed forms, and a jumped
// run against the full run of the same realisation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "crack_free_ramp.hpp"
#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/engine/quasi_static_start.hpp"
#include "sdgfrac/engine/quiet_jump.hpp"
#include "sdgfrac/engine/realisation.hpp"

using namespace sdgfrac;

TEST(QuietJump, AutoIsOnForRampsOfTwoHundredTransitsOrLongerAndNeverWithTheAudit) {
  RealisationSpec spec;
  spec.numerics.quiet_jump = QuietJump::automatic;
  const double transit = wave_transit_time(spec);
  spec.loading.ramp_time = 199 * transit;
  EXPECT_FALSE(quiet_jump_requested(spec));
  spec.loading.ramp_time = 200 * transit;
  EXPECT_TRUE(quiet_jump_requested(spec));
  spec.numerics.energy_audit = true;
  EXPECT_FALSE(quiet_jump_requested(spec));
  spec.numerics.energy_audit = false;
  spec.numerics.quiet_jump = QuietJump::off;
  EXPECT_FALSE(quiet_jump_requested(spec));
  spec.loading.ramp_time = 1e-3;
  spec.numerics.quiet_jump = QuietJump::on;
  EXPECT_TRUE(quiet_jump_requested(spec));
  const QuietJumpOptions o = quiet_jump_options(spec);
  EXPECT_DOUBLE_EQ(o.settle, transit);
  EXPECT_DOUBLE_EQ(o.window, 1.5 * transit);
  EXPECT_DOUBLE_EQ(o.lead, transit);
  EXPECT_DOUBLE_EQ(o.interval, 0.5 * transit);
}

TEST(QuietJump, ExtrapolatedFrontMovesStressesAtTheirRateAndHoldsVelocities) {
  // Two triangles' worth of blocks (sxx, syy, sxy, vx, vy).
  const std::vector<double> b = {2, 2, 5, 4.5, 6, -3, 1, 1, 2, 2};
  const std::vector<double> rate = {1, 0, 2, 7, 7, -2, 1, 0, 7, 7};
  const std::vector<double> c = extrapolate_front(b, rate, 2.5);
  const std::vector<double> expected = {4.5, 2, 10, 4.5, 6, -8, 3.5, 1, 2, 2};
  ASSERT_EQ(c.size(), expected.size());
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_DOUBLE_EQ(c[i], expected[i]) << i;
  EXPECT_THROW(extrapolate_front(b, std::vector<double>(5, 0.0), 1.0), std::invalid_argument);
}

TEST(QuietJump, FittedRateIsTheLeastSquaresSlope) {
  // y = 3 + 2 t exactly, and a zero-mean wobble (+e, -2e, +e at t = 0, 1, 2)
  // that a least-squares line through three equally spaced points ignores.
  const std::vector<double> t = {0.0, 1.0, 2.0};
  const std::vector<double> y0 = {3.0, 1.0 + 0.5}, y1 = {5.0, 1.0 - 1.0}, y2 = {7.0, 1.0 + 0.5};
  const std::vector<double> r = fitted_rate(t, {&y0, &y1, &y2});
  EXPECT_NEAR(r[0], 2.0, 1e-15);
  EXPECT_NEAR(r[1], 0.0, 1e-15);
  EXPECT_THROW(fitted_rate({1.0}, {&y0}), std::invalid_argument);
  EXPECT_THROW(fitted_rate({1.0, 1.0}, {&y0, &y1}), std::invalid_argument);
}

TEST(QuietJump, PressureIntegralIsTheRampsClosedForm) {
  sdg::Loading l;
  l.peak_pressure = 80e6;
  l.ramp_time = 1.0;
  // int_{t0}^{t1} p_max s / t_r ds on the ramp, and past t_r the held p_max.
  EXPECT_NEAR(pressure_integral(l, 0.1, 0.3), 80e6 * (0.09 - 0.01) / 2, 1e-6);
  EXPECT_NEAR(pressure_integral(l, 1.0, 1.5), 80e6 * 0.5, 1e-6);
  EXPECT_NEAR(pressure_integral(l, 0.5, 1.5), 80e6 * (0.375 + 0.5), 80e6 * 1e-4);  // the kink costs Simpson a little
}

namespace {

/// A coarse, crack-free realisation on a slow ramp.
RealisationSpec crack_free_ramp() { return test_specs::crack_free_ramp(0.05, 0.3, 9e-3); }

double largest(const std::vector<double>& x) {
  double m = 0;
  for (double v : x) m = std::max(m, std::abs(v));
  return m;
}

}  // namespace

TEST(QuietJump, CrackFreeJumpedRunLandsOnTheFullRunsSteadyRamp) {
  // The quasi-static start puts the rock on the steady ramp at 0.25 ms; the
  // perforations open at p = sigma_h (0.6 ms), a change of their faces'
  // mode, after which the planner waits a transit, measures the rates over
  // the next one and jumps to lead before the next predicted event (or the
  // end). The full run from the same start is the independent answer at
  // 9 ms: stress differences (against the change since t = 0) within
  // 5 % at the worst vertex and 0.3 % rms, energies within 1 %.
  RealisationSpec spec = crack_free_ramp();
  spec.numerics.quiet_jump = QuietJump::off;
  const RealisationResult full = run_realisation(spec);
  spec.numerics.quiet_jump = QuietJump::on;
  const RealisationResult jumped = run_realisation(spec);
  ASSERT_GE(jumped.metrics.quiet_jumps, 1);
  EXPECT_LT(jumped.metrics.tetrahedra, 0.8 * full.metrics.tetrahedra);
  EXPECT_DOUBLE_EQ(jumped.metrics.simulated_time, full.metrics.simulated_time);
  EXPECT_TRUE(jumped.growth_events.empty());

  ASSERT_FALSE(full.field_snapshots.empty());
  ASSERT_FALSE(jumped.field_snapshots.empty());
  const sdg::PointFields& f = full.field_snapshots.back().fields.vertex;
  const sdg::PointFields& j = jumped.field_snapshots.back().fields.vertex;
  EXPECT_DOUBLE_EQ(full.field_snapshots.back().time, 9e-3);
  EXPECT_DOUBLE_EQ(jumped.field_snapshots.back().time, 9e-3);
  const sdg::PointFields& f0 = full.field_snapshots.front().fields.vertex;  // t = 0: the in-situ state
  std::vector<double> change(f.stress.size()), error(f.stress.size());
  for (std::size_t i = 0; i < f.stress.size(); ++i) {
    change[i] = f.stress[i] - f0.stress[i];
    error[i] = j.stress[i] - f.stress[i];
  }
  std::printf(
      "  largest stress change %.3f MPa, largest difference jumped - full %.4f MPa; "
      "%d jumps over %.2f ms; tetrahedra %lld against %lld\n",
      largest(change) / 1e6, largest(error) / 1e6, jumped.metrics.quiet_jumps, jumped.metrics.jumped_time * 1e3,
      static_cast<long long>(jumped.metrics.tetrahedra), static_cast<long long>(full.metrics.tetrahedra));
  double square = 0;
  for (double e : error) square += e * e;
  const double rms = std::sqrt(square / static_cast<double>(error.size()));
  const std::size_t worst = static_cast<std::size_t>(
      std::max_element(error.begin(), error.end(), [](double x, double y) { return std::abs(x) < std::abs(y); }) -
      error.begin());
  const mesh::Point& at = jumped.mesh.vertices[worst / 3];
  std::printf("  rms difference %.4f MPa; the largest at vertex %zu (%.3f, %.3f) m, stress component %zu\n", rms / 1e6,
              worst / 3, at.x(), at.y(), worst % 3);
  // The largest difference (about 3 %) sits at the tip of the -y
  // perforation, where the full run's own stress is not yet linear in time
  // over the window (a near-tip transient several transits long on this
  // coarse mesh, docs/quiet-jump.md); a jump
  // that did not extrapolate would miss by the change over the jump, 15-20 %.
  EXPECT_LT(largest(error), 0.05 * largest(change));
  EXPECT_LT(rms, 0.003 * largest(change));
  EXPECT_NEAR(jumped.metrics.strain_energy, full.metrics.strain_energy, 0.01 * std::abs(full.metrics.strain_energy));
  EXPECT_NEAR(jumped.metrics.input_work, full.metrics.input_work, 0.01 * std::abs(full.metrics.input_work));
  EXPECT_LT(jumped.metrics.energy_balance_error, full.metrics.energy_balance_error + 0.01);
}

TEST(QuietJump, JumpedRunIsTheSameOnOneAndTwoThreads) {
  // The jump is planned on flat fronts from quantities summed in a fixed
  // order, and the tent order does not depend on threads: the same bits.
  RealisationSpec spec = crack_free_ramp();
  spec.numerics.quiet_jump = QuietJump::on;
  const RealisationResult one = run_realisation(spec);
  spec.numerics.threads = 2;
  const RealisationResult two = run_realisation(spec);
  ASSERT_GE(one.metrics.quiet_jumps, 1);
  EXPECT_EQ(one.metrics.quiet_jumps, two.metrics.quiet_jumps);
  EXPECT_EQ(one.metrics.jumped_time, two.metrics.jumped_time);
  EXPECT_EQ(one.metrics.tetrahedra, two.metrics.tetrahedra);
  EXPECT_EQ(one.metrics.strain_energy, two.metrics.strain_energy);
  EXPECT_EQ(one.metrics.input_work, two.metrics.input_work);
  EXPECT_EQ(one.field_snapshots.back().fields.vertex.stress, two.field_snapshots.back().fields.vertex.stress);
}

TEST(QuietJump, DecisionsFollowThePlannersTimingsAndAddUpToItsJumps) {
  // The planner's record (jump_decision.hpp) against the rules of
  // quiet_jump.hpp, on the crack-free ramp: nothing grows or damages, so
  // only the start's and the landings' settle, the contact changes of the
  // perforation faces, the window and the horizon (or a contact change
  // ahead) may limit a front; the jumps it records are the ones taken.
  RealisationSpec spec = crack_free_ramp();
  spec.numerics.quiet_jump = QuietJump::on;
  const QuietJumpOptions o = quiet_jump_options(spec);
  const RealisationResult r = run_realisation(spec);
  const std::vector<JumpDecision>& d = r.jump_decisions;
  ASSERT_GE(r.metrics.quiet_jumps, 1);
  ASSERT_FALSE(d.empty());
  int jumps = 0;
  double window_from = -1;                           // the window's first front, -1 while settling
  double jumped = 0, anchor = r.metrics.start_time;  // the start or the last landing
  const double slack = 1e-12;
  for (std::size_t i = 0; i < d.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "decision " << i << " at " << d[i].time << " s: " << to_string(d[i].limit));
    EXPECT_GT(d[i].time, anchor);
    EXPECT_LT(d[i].time, spec.loading.ramp_time);
    if (i > 0) {
      EXPECT_GT(d[i].time, d[i - 1].time);
    }
    // Within `settle` of the start or a landing, the front settles.
    if (d[i].time < anchor + o.settle - slack) {
      EXPECT_TRUE(d[i].limit == JumpLimit::settle_landing || d[i].limit == JumpLimit::settle_contact);
    }
    const JumpLimit l = d[i].limit;
    EXPECT_TRUE(l == JumpLimit::settle_landing || l == JumpLimit::settle_contact || l == JumpLimit::window ||
                l == JumpLimit::contact_ahead || l == JumpLimit::horizon);
    // The window starts at the first quiet front and must span `window` before a decision.
    const bool settling = l == JumpLimit::settle_landing || l == JumpLimit::settle_contact;
    if (settling) window_from = -1;
    if (!settling && window_from < 0) window_from = d[i].time;
    if (l == JumpLimit::window) {
      EXPECT_LT(d[i].time - window_from, o.window);
    } else if (!settling) {
      EXPECT_GE(d[i].time - window_from, o.window - 1e-9 * d[i].time);
    }
    if (d[i].landing >= 0) {
      ++jumps;
      EXPECT_GE(d[i].landing - d[i].time, o.min_jump - slack);
      EXPECT_NE(l, JumpLimit::window);
      jumped += d[i].landing - d[i].time;
      anchor = d[i].landing;
      window_from = -1;
    }
  }
  EXPECT_EQ(jumps, r.metrics.quiet_jumps);
  EXPECT_NEAR(jumped, r.metrics.jumped_time, 1e-12);
  // The run's start is a landing: its first front settles.
  EXPECT_EQ(d.front().limit, JumpLimit::settle_landing);
}
