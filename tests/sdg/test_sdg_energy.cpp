// Energy stability and determinism of the tent solve.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"

using namespace sdgfrac::sdg;

namespace {

/// A smooth pulse (velocity and stress bumps, not a travelling wave).
State pulse(const sdgfrac::mesh::Point& x) {
  const double r2 = (x - sdgfrac::mesh::Point(0.45, 0.55)).squaredNorm();
  const double g = std::exp(-r2 / (0.15 * 0.15));
  State q;
  q << 1e6 * g, -0.5e6 * g, 0.3e6 * g, 0.2 * g, -0.1 * g;
  return q;
}

struct EnergyRun {
  std::vector<EnergyRecord> history;
  double boundary_work = 0;
};

EnergyRun traction_free_run(int cells, int order, int threads = 1, std::vector<double>* front_data = nullptr) {
  const sdgfrac::mesh::Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, cells, cells);
  RunSetup setup;
  setup.mesh = &mesh;
  setup.order = order;
  setup.threads = threads;
  setup.boundary.outer = BoundaryCondition::traction_free();
  setup.initial = pulse;
  ElastodynamicsRun run(setup);
  const double cd = run.medium().dilatational_speed();
  std::vector<double> flats;
  for (int i = 1; i < 8; ++i) flats.push_back(i * 0.1 / cd);
  run.run(0.8 / cd, flats);
  if (front_data) *front_data = run.front().data();
  return {run.energy_history(), run.boundary_work()};
}

}  // namespace

TEST(EnergyStability, TotalEnergyNeverIncreasesAcrossFlatFrontsWithTractionFreeBoundaries) {
  for (int order : {1, 2}) {
    const EnergyRun r = traction_free_run(8, order);
    ASSERT_EQ(r.history.size(), 9u);  // t = 0, seven flat fronts, the end
    for (std::size_t i = 1; i < r.history.size(); ++i) {
      const double before = r.history[i - 1].kinetic + r.history[i - 1].strain;
      const double after = r.history[i].kinetic + r.history[i].strain;
      EXPECT_LE(after, before * (1 + 1e-13)) << "order " << order << " front " << i;
    }
    EXPECT_EQ(r.boundary_work, 0.0);  // s* = 0 on every boundary facet
    // Something happened: the pulse reached the boundary and converted energy.
    EXPECT_GT(r.history.back().kinetic, 0.1 * r.history.back().strain);
  }
}

TEST(EnergyStability, EnergyLossFallsWithMeshSize) {
  std::vector<double> loss;
  for (int cells : {6, 12, 24}) {
    const EnergyRun r = traction_free_run(cells, 1);
    const double e0 = r.history.front().kinetic + r.history.front().strain;
    const double e1 = r.history.back().kinetic + r.history.back().strain;
    loss.push_back((e0 - e1) / e0);
    std::printf("  cells %d: relative energy loss %.4e\n", cells, loss.back());
  }
  for (std::size_t i = 1; i < loss.size(); ++i) {
    EXPECT_GT(loss[i], 0.0);
    EXPECT_LT(loss[i], 0.5 * loss[i - 1]);  // at least first order in h
  }
}

TEST(Determinism, OneAndTwoThreadsAndRepeatedRunsGiveBitIdenticalFronts) {
  std::vector<double> one, two, again;
  const EnergyRun a = traction_free_run(10, 1, 1, &one);
  const EnergyRun b = traction_free_run(10, 1, 2, &two);
  const EnergyRun c = traction_free_run(10, 1, 2, &again);
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(two.data(), again.data(), two.size() * sizeof(double)), 0);
  ASSERT_EQ(a.history.size(), b.history.size());
  for (std::size_t i = 0; i < a.history.size(); ++i) {
    EXPECT_EQ(a.history[i].kinetic, b.history[i].kinetic);
    EXPECT_EQ(a.history[i].strain, b.history[i].strain);
  }
}

TEST(EnergyBalance, EnergyGainIsTheBoundaryWorkLessANonNegativeSmallDissipation) {
  // A pressure ramp on every side of a square at rest: the boundary work W
  // (int s*.v* over the boundary facets) goes into kinetic + strain energy,
  // minus the numerical dissipation of the scheme (>= 0, small when resolved).
  const sdgfrac::mesh::Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 12, 12);
  RunSetup setup;
  setup.mesh = &mesh;
  const double cd = sdgfrac::Material{}.dilatational_speed();
  const double ramp = 0.5 / cd;
  setup.boundary.outer = BoundaryCondition::pressure([=](double t) { return 1e6 * std::min(t / ramp, 1.0); });
  ElastodynamicsRun run(setup);
  std::vector<double> flats{0.25 / cd, 0.5 / cd, 0.75 / cd};
  run.run(1.0 / cd, flats);
  const auto& h = run.energy_history();
  ASSERT_EQ(h.size(), 5u);
  for (std::size_t i = 1; i < h.size(); ++i) {
    const double gain = h[i].kinetic + h[i].strain - h[0].kinetic - h[0].strain;
    std::printf("  t = %.2f m/c_d: energy gain %.5e J/m, boundary work %.5e J/m\n", h[i].time * cd, gain, h[i].boundary_work);
    EXPECT_GT(h[i].boundary_work, 0.0);
    EXPECT_LE(gain, h[i].boundary_work * (1 + 1e-12));
    EXPECT_GE(gain, 0.95 * h[i].boundary_work);
  }
}
