// The quasi-static start (docs/quasi-static-start.md) and the stop rules
// (docs/quasi-static-start.md, "Stop rules") on a coarse mesh.
#include <gtest/gtest.h>

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/QR>

#include "sdgfrac/engine/quasi_static_start.hpp"
#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/engine/stop_rules.hpp"
#include "sdgfrac/engine/wellbore_boundary.hpp"
#include "sdgfrac/fracture/crack_growth.hpp"
#include "sdgfrac/fracture/strength.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/kirsch.hpp"

using namespace sdgfrac;

namespace {

RealisationSpec coarse_spec() {
  RealisationSpec spec;
  spec.mesh.h_min = 0.05;
  spec.mesh.h_max = 0.3;
  spec.seeds.strength = 42;
  return spec;
}

mesh::Mesh mesh_of(const RealisationSpec& spec) { return mesh::make_wellbore_mesh(spec.geometry, spec.mesh); }

}  // namespace

TEST(QuasiStaticStart, AutoIsOnWhenTheRampIsTenWaveTransitTimesOrLonger) {
  RealisationSpec spec;
  const double transit = (2.0 / std::sqrt(2.0) - 0.1) / std::sqrt(spec.material.mu() / spec.material.density);
  EXPECT_NEAR(wave_transit_time(spec), transit, 1e-15);
  spec.loading.ramp_time = 9.9 * transit;
  EXPECT_FALSE(quasi_static_start_requested(spec));
  spec.loading.ramp_time = 10.0 * transit;
  EXPECT_TRUE(quasi_static_start_requested(spec));
  spec.numerics.quasi_static_start = QuasiStaticStart::off;
  EXPECT_FALSE(quasi_static_start_requested(spec));
  spec.loading.ramp_time = 100e-6;
  spec.numerics.quasi_static_start = QuasiStaticStart::on;
  EXPECT_TRUE(quasi_static_start_requested(spec));
}

TEST(QuasiStaticStart, PerforationsUnderIsotropicInSituStressCloseAndOpenAtPEqualSigmaH) {
  // Kirsch + Lame for a hydrostatic sigma_h: the hoop stress -sigma_h (1 + a^2/r^2)
  // + p a^2/r^2 reaches -p at p = sigma_h at every r (closing pressure), and at
  // p = sigma_h the open problem is the uniform state -sigma_h: no opening anywhere.
  RealisationSpec spec = coarse_spec();
  spec.mesh.h_min = 0.025;
  spec.mesh.h_max = 0.2;
  spec.numerics.quasi_static_lag = QuasiStaticLag::none;  // the static fields alone (no ramp)
  const mesh::Mesh mesh = mesh_of(spec);
  const QuasiStaticField field(spec, mesh);
  EXPECT_NEAR(field.closing_pressure(), spec.in_situ.sigma_h, 0.02 * spec.in_situ.sigma_h);
  EXPECT_NEAR(field.opening_pressure(), spec.in_situ.sigma_h, 0.02 * spec.in_situ.sigma_h);
}

TEST(QuasiStaticStart, RunStartsWhereThePressureIsGammaTimesTheFirstNucleationPressure) {
  RealisationSpec spec = coarse_spec();
  spec.loading.ramp_time = 10e-3;
  spec.nucleation.model = NucleationModel::deterministic;
  spec.numerics.quasi_static_start = QuasiStaticStart::on;
  const mesh::Mesh mesh = mesh_of(spec);
  const QuasiStaticField field(spec, mesh);
  const std::vector<double> strength = fracture::sample_strength_field(mesh, spec.nucleation, spec.seeds.strength);
  const NucleationPrediction first = predict_first_nucleation(field, strength, spec);
  ASSERT_GE(first.vertex, 0);
  // Deterministic strength s_bar: the wall between the perforations reaches
  // s_bar in tension at p = 2 sigma_h + s_bar at the latest (Kirsch + Lame hoop stress).
  EXPECT_LT(first.pressure, 2 * spec.in_situ.sigma_h + spec.nucleation.deterministic_strength);
  EXPECT_GT(first.pressure, field.opening_pressure());
  const QuasiStaticRecord plan = plan_quasi_static_start(spec, field, first);
  ASSERT_TRUE(plan.used);
  EXPECT_EQ(plan.branch, PerforationBranch::open);
  EXPECT_DOUBLE_EQ(plan.start_pressure, spec.numerics.quasi_static_gamma * first.pressure);
  EXPECT_DOUBLE_EQ(plan.start_time, spec.loading.ramp_time * plan.start_pressure / spec.loading.peak_pressure);

  spec.numerics.end_time = plan.start_time + 20e-6;
  const RealisationResult r = run_realisation(spec);
  EXPECT_EQ(r.metrics.quasi_static_start, 1);
  EXPECT_DOUBLE_EQ(r.metrics.start_time, plan.start_time);
  EXPECT_DOUBLE_EQ(r.metrics.predicted_nucleation_pressure, first.pressure);
  EXPECT_EQ(r.metrics.predicted_nucleation_vertex, first.vertex);
  EXPECT_DOUBLE_EQ(r.energy_history.front().time, plan.start_time);
  EXPECT_DOUBLE_EQ(r.metrics.simulated_time, spec.numerics.end_time);
  EXPECT_EQ(r.metrics.stop_reason, 0);
  EXPECT_TRUE(r.growth_events.empty()) << "below gamma p_1 < p_1 nothing nucleates in 20 us";
}

TEST(QuasiStaticStart, StartStateOfAnUnperforatedHoleIsAnEquilibriumOfTheDynamicScheme) {
  // Rock too strong to break, no perforations: started from the static state
  // at p_0 = gamma p_max, 50 us of a 10 ms ramp add strain energy and next to
  // no waves (a start off equilibrium releases waves of the energy of its
  // stress error, here comparable to the energy added). With perforations the P2 static
  // field and the P1 dynamic one differ at the tips; that transient is
  // measured in docs/quasi-static-start.md.
  RealisationSpec spec = coarse_spec();
  spec.geometry.perforation_count = 0;
  spec.loading.ramp_time = 10e-3;
  spec.nucleation.model = NucleationModel::deterministic;
  spec.nucleation.deterministic_strength = 1e9;
  spec.numerics.quasi_static_start = QuasiStaticStart::on;
  const double t0 = spec.numerics.quasi_static_gamma * spec.loading.ramp_time;  // p_1 = inf: gamma p_max
  spec.numerics.end_time = t0 + 50e-6;
  const RealisationResult r = run_realisation(spec);
  ASSERT_EQ(r.metrics.quasi_static_start, 1);
  EXPECT_NEAR(r.metrics.start_time, t0, 1e-15);
  EXPECT_FALSE(std::isfinite(r.metrics.predicted_nucleation_pressure));
  // Measured against the work the load put in over those 50 us: with the
  // curved wall the strain energy first dips a little as the P2 static stress
  // settles onto the P1 front, so its change is no measure of the load.
  ASSERT_GT(r.metrics.input_work, 0.0);
  EXPECT_LT(r.metrics.kinetic_energy, 0.1 * r.metrics.input_work);
}

// The steady ramp (numerics.quasi_static_lag = steady_ramp): on a ramp the
// absorbing outer boundary's dashpots push back on the moving rock, and a run
// from rest settles, once its start-up waves have left, on sigma_0 + p(t)
// sigma_1 + (dp/dt) sigma_2 rather than on the static state at p(t). The
// full dynamic run of an unperforated hole (10 ms ramp to 80 MPa, coarse
// mesh, no fracture) is the independent value: its mean wall hoop stress
// trails the static state's, and the lag is the steady ramp's
// (docs/quasi-static-start.md, "The steady ramp").
TEST(QuasiStaticStart, RampedRunFromRestSettlesOnTheSteadyRampState) {
  RealisationSpec spec;
  spec.geometry.perforation_count = 0;
  spec.mesh.h_min = 0.025;
  spec.mesh.h_max = 0.2;
  spec.loading.ramp_time = 10e-3;
  const mesh::Mesh mesh = mesh_of(spec);
  RealisationSpec no_lag = spec;
  no_lag.numerics.quasi_static_lag = QuasiStaticLag::none;
  const QuasiStaticField steady(spec, mesh), without(no_lag, mesh);
  const double a = spec.geometry.wellbore_radius;
  auto hoop = [&](const Eigen::Matrix2d& s, int v) {
    const mesh::Point x = mesh.vertices[v].normalized() * a;
    sdg::State q = sdg::State::Zero();
    q.head<3>() << s(0, 0), s(1, 1), s(0, 1);
    return sdg::polar_stress(q, x)[1];
  };
  struct Lag : sdg::FlatFrontObserver {
    std::function<void(const sdg::ElastodynamicsRun&, double)> f;
    void flat_front(const sdg::ElastodynamicsRun& run, double t) override { f(run, t); }
  } observer;
  std::vector<double> measured, predicted;
  observer.f = [&](const sdg::ElastodynamicsRun& run, double t) {
    const double p = spec.loading.pressure(t);
    double lag = 0, steady_lag = 0;  // mean over the wall of static - dynamic, static - steady ramp [Pa]
    int n = 0;
    for (std::size_t k = 0; k < mesh.vertex_count(); ++k) {
      if (!(mesh.vertex_tags[k] & mesh::vertex_wellbore_wall)) continue;
      const int v = static_cast<int>(k);
      const double s = hoop(without.vertex_stress(v, p, PerforationBranch::closed), v);
      lag += s - hoop(fracture::vertex_stress(mesh, run.front(), v), v);
      steady_lag += s - hoop(steady.vertex_stress(v, p, PerforationBranch::closed), v);
      ++n;
    }
    measured.push_back(lag / n), predicted.push_back(steady_lag / n);
    std::printf(
        "  t = %.1f ms, p = %.1f MPa: mean wall hoop lag of the run %.4f MPa (%.3f %% of p), steady ramp %.4f MPa\n",
        t * 1e3, p / 1e6, lag / n / 1e6, 100 * lag / n / p, steady_lag / n / 1e6);
  };
  sdg::ElastodynamicsRun run(wellbore_run_setup(spec, mesh));
  run.run(6e-3, {1e-3, 2e-3, 3e-3, 4e-3, 5e-3}, &observer);
  ASSERT_EQ(measured.size(), 6u);
  // The run's lag, static - dynamic, is alpha p + beta from 1 ms on: alpha p
  // the scheme's held state against the stationary one at the wall (a mesh
  // effect, docs/formulation.md), beta constant in time, the ramp's. Least
  // squares over t = 1 .. 6 ms.
  Eigen::Matrix<double, 6, 2> A;
  Eigen::Matrix<double, 6, 1> b;
  for (int k = 0; k < 6; ++k) A(k, 0) = spec.loading.pressure((k + 1) * 1e-3), A(k, 1) = 1.0, b[k] = measured[k];
  const Eigen::Vector2d fit = A.colPivHouseholderQr().solve(b);
  const double residual = (A * fit - b).cwiseAbs().maxCoeff();
  std::printf("  run's lag = %.5f p + %.4f MPa (largest residual %.4f MPa); the steady ramp's lag %.4f MPa\n", fit[0],
              fit[1] / 1e6, residual / 1e6, predicted[0] / 1e6);
  EXPECT_NEAR(predicted[5], predicted[0], 1e-6 * predicted[0]);  // (dp/dt) sigma_2: constant
  EXPECT_GT(predicted[0], 0.0);                                  // the rock trails the static state
  EXPECT_LT(residual, 0.1 * predicted[0]);                       // the run's lag is linear in p: transients gone
  EXPECT_NEAR(fit[1], predicted[0], 0.3 * predicted[0]);         // and its constant part the steady ramp's
}

TEST(QuasiStaticStart, OpenPerforationFacesStartApartAndClosedOnesTouching) {
  RealisationSpec spec = coarse_spec();
  spec.numerics.quasi_static_lag = QuasiStaticLag::none;  // the static fields alone (no ramp)
  const mesh::Mesh mesh = mesh_of(spec);
  const QuasiStaticField field(spec, mesh);
  const double p = 4 * spec.in_situ.sigma_h;  // well above p_open ~ sigma_h
  int checked = 0;
  for (std::size_t e = 0; e < mesh.edge_count(); ++e) {
    if (mesh.edges[e].tag != mesh::EdgeTag::perforation) continue;
    EXPECT_GT(field.perforation_jump(static_cast<int>(e), 0.5, p, PerforationBranch::open)[0], 0.0) << "edge " << e;
    EXPECT_NEAR(field.perforation_jump(static_cast<int>(e), 0.5, p, PerforationBranch::closed).norm(), 0.0, 1e-15);
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

namespace {

/// Runs spec with stop_after_breakdown = delta and checks that it stopped
/// delta after the first activation the metrics report, within the rule's
/// check interval delta / 2.
void expect_stop_after_breakdown(RealisationSpec spec, double ramp_time, double end_time, double delta) {
  spec.loading.ramp_time = ramp_time;
  spec.numerics.end_time = end_time;
  spec.numerics.stop_after_breakdown = delta;
  const RealisationResult r = run_realisation(spec);
  double first = INFINITY;
  for (const PerforationMetrics& p : r.metrics.perforations)
    if (std::isfinite(p.activation_time)) first = std::min(first, p.activation_time);
  ASSERT_TRUE(std::isfinite(first)) << "no breakdown";
  EXPECT_EQ(r.metrics.stop_reason, static_cast<int>(StopReason::breakdown));
  EXPECT_GE(r.metrics.simulated_time, first + delta);
  EXPECT_LE(r.metrics.simulated_time, first + 1.5 * delta + 1e-12);
  EXPECT_LT(r.metrics.simulated_time, end_time);
}

}  // namespace

TEST(StopRules, StopAfterBreakdownEndsTheRunDeltaAfterTheFirstActivation) {
  expect_stop_after_breakdown(coarse_spec(), 10e-6, 400e-6, 20e-6);
}

TEST(StopRules, StopAfterBreakdownCountsCracksInTheNearTipProcessZone) {
  // The breakdown the rule waits for is the one the metrics report, cracks of
  // the near-tip process zone included (docs/fracture.md, "Activation"). Here
  // the first activation is at 14.3 ms; a rule that counted connected cracks
  // only ran on to 38.8 ms.
  expect_stop_after_breakdown(coarse_spec(), 100e-3, 120e-3, 1e-3);
}

TEST(StopRules, StopWhenQuietEndsTheRunDeltaAfterTheLastGrowthAtPeakPressure) {
  RealisationSpec spec = coarse_spec();
  spec.loading.ramp_time = 10e-6;
  spec.numerics.end_time = 2e-3;
  spec.numerics.stop_when_quiet = 30e-6;
  const RealisationResult r = run_realisation(spec);
  double last = spec.loading.ramp_time;
  for (const GrowthEvent& e : r.growth_events) last = std::max(last, e.time);
  for (double d : r.cracks.damaged_at)
    if (std::isfinite(d)) last = std::max(last, d);
  EXPECT_EQ(r.metrics.stop_reason, static_cast<int>(StopReason::quiet));
  EXPECT_GE(r.metrics.simulated_time, last + 30e-6);
  EXPECT_LE(r.metrics.simulated_time, last + 30e-6 + 15e-6 + 1e-12);
  EXPECT_LT(r.metrics.simulated_time, spec.numerics.end_time);
}

TEST(StopRules, WithoutRulesOrBeforeThemTheRunEndsAtTheEndTime) {
  RealisationSpec spec = coarse_spec();
  spec.loading.ramp_time = 10e-6;
  spec.numerics.end_time = 30e-6;
  spec.numerics.stop_when_quiet = 1e-3;
  const RealisationResult r = run_realisation(spec);
  EXPECT_EQ(r.metrics.stop_reason, 0);
  EXPECT_DOUBLE_EQ(r.metrics.simulated_time, 30e-6);
}

TEST(QuasiStaticStart, StartAndStopRulesGiveTheSameResultOnOneAndTwoThreads) {
  RealisationSpec spec = coarse_spec();
  spec.loading.ramp_time = 2e-3;
  spec.numerics.quasi_static_start = QuasiStaticStart::on;
  spec.numerics.end_time = 1.5e-3;
  spec.numerics.stop_after_breakdown = 20e-6;
  RealisationSpec two = spec;
  two.numerics.threads = 2;
  const RealisationResult a = run_realisation(spec), b = run_realisation(two);
  ASSERT_EQ(a.metrics.quasi_static_start, 1);
  ASSERT_EQ(a.metrics.stop_reason, static_cast<int>(StopReason::breakdown));  // both rules in play
  EXPECT_EQ(a.metrics.start_time, b.metrics.start_time);
  EXPECT_EQ(a.metrics.simulated_time, b.metrics.simulated_time);
  EXPECT_EQ(a.metrics.stop_reason, b.metrics.stop_reason);
  EXPECT_EQ(a.metrics.tents, b.metrics.tents);
  EXPECT_EQ(a.metrics.strain_energy, b.metrics.strain_energy);
  EXPECT_EQ(a.cracks.edges, b.cracks.edges);
}

// The prediction of the first nucleation from the scheme's own stationary
// stress (numerics.quasi_static_stress = stationary, the default) names the
// vertex where the full dynamic run from t = 0 nucleates first. With the
// steady ramp's lag (numerics.quasi_static_lag = steady_ramp, the default)
// it is within 3 % of the run's pressure (0.7-2.1 % below: on this mesh the
// dynamic scheme's wall stress runs about 1 % of p above its stationary
// state, the alpha of RampedRunFromRestSettlesOnTheSteadyRampState), and
// closer than without it, which is 3-5 % early. The P2 static
// stress named a perforation tip instead in each of these seeds (its tip
// singularity; docs/quasi-static-start.md). Mesh 25 mm / 0.2 m.
TEST(QuasiStaticStart, PredictedFirstNucleationIsTheFullDynamicRunsFirst) {
  for (const std::uint64_t seed : {1u, 3u, 5u}) {
    RealisationSpec spec;
    spec.mesh.h_min = 0.025;
    spec.mesh.h_max = 0.2;
    spec.seeds.strength = seed;
    spec.loading.ramp_time = 10e-3;
    spec.numerics.quasi_static_start = QuasiStaticStart::off;
    spec.numerics.end_time = 1.6e-3;  // p = 12.8 MPa
    const RealisationResult full = run_realisation(spec);
    ASSERT_FALSE(full.growth_events.empty()) << "seed " << seed;
    const int first_vertex = full.growth_events.front().vertex;
    const double first_p = spec.loading.pressure(full.growth_events.front().time);
    struct Variant {
      const char* name;
      QuasiStaticStress stress;
      QuasiStaticLag lag;
    };
    double error[2] = {0, 0};  // |p_1 - first_p| with and without the lag
    int k = 0;
    for (const Variant& variant :
         {Variant{"stationary, steady ramp", QuasiStaticStress::stationary, QuasiStaticLag::steady_ramp},
          Variant{"stationary, no lag", QuasiStaticStress::stationary, QuasiStaticLag::none},
          Variant{"fe, no lag", QuasiStaticStress::fe, QuasiStaticLag::none}}) {
      RealisationSpec s = spec;
      s.numerics.quasi_static_stress = variant.stress;
      s.numerics.quasi_static_lag = variant.lag;
      const QuasiStaticField field(s, full.mesh);
      const NucleationPrediction p = predict_first_nucleation(field, full.vertex_strength, s);
      std::printf("  seed %d, %s: predicted vertex %d at %.3f MPa; the full run's first: vertex %d at %.3f MPa\n",
                  static_cast<int>(seed), variant.name, p.vertex, p.pressure / 1e6, first_vertex, first_p / 1e6);
      if (variant.stress == QuasiStaticStress::fe) continue;  // printed for comparison only
      EXPECT_EQ(p.vertex, first_vertex) << "seed " << seed << ", " << variant.name;
      error[k++] = std::abs(p.pressure - first_p);
      if (variant.lag == QuasiStaticLag::none) {
        EXPECT_LT(p.pressure, first_p) << "seed " << seed;
        EXPECT_GT(p.pressure, 0.92 * first_p) << "seed " << seed;
      }
    }
    EXPECT_LT(error[0], 0.03 * first_p) << "seed " << seed;
    EXPECT_LT(error[0], error[1]) << "seed " << seed;
  }
}

// Started from the scheme's stationary state, a run with perforations
// releases far less kinetic energy than from the P2 static state, whose tip
// stresses the P1 front cannot hold (the start transient of
// docs/quasi-static-start.md).
TEST(QuasiStaticStart, StationaryStartReleasesLessKineticEnergyThanTheStaticSolves) {
  double kinetic[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    RealisationSpec spec = coarse_spec();
    spec.loading.ramp_time = 10e-3;
    spec.nucleation.model = NucleationModel::deterministic;
    spec.nucleation.deterministic_strength = 1e9;  // nothing breaks: p_1 = inf, start at gamma p_max
    spec.numerics.quasi_static_start = QuasiStaticStart::on;
    spec.numerics.quasi_static_stress = k == 0 ? QuasiStaticStress::stationary : QuasiStaticStress::fe;
    spec.numerics.end_time = spec.numerics.quasi_static_gamma * spec.loading.ramp_time + 50e-6;
    const RealisationResult r = run_realisation(spec);
    ASSERT_EQ(r.metrics.quasi_static_start, 1);
    kinetic[k] = r.metrics.kinetic_energy;
    std::printf("  %s start: kinetic energy after 50 us %.3f J/m, input work %.3f J/m\n", k == 0 ? "stationary" : "fe",
                r.metrics.kinetic_energy, r.metrics.input_work);
  }
  EXPECT_LT(kinetic[0], 0.5 * kinetic[1]);
}
