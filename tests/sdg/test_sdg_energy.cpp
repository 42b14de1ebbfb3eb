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
  const double cd = sdgfrac::sdg::Material{}.dilatational_speed();
  const double ramp = 0.5 / cd;
  setup.boundary.outer = BoundaryCondition::pressure([=](double t) { return 1e6 * std::min(t / ramp, 1.0); });
  ElastodynamicsRun run(setup);
  std::vector<double> flats{0.25 / cd, 0.5 / cd, 0.75 / cd};
  run.run(1.0 / cd, flats);
  const auto& h = run.energy_history();
  ASSERT_EQ(h.size(), 5u);
  for (std::size_t i = 1; i < h.size(); ++i) {
    const double gain = h[i].kinetic + h[i].strain - h[0].kinetic - h[0].strain;
    std::printf("  t = %.2f m/c_d: energy gain %.5e J/m, boundary work %.5e J/m\n", h[i].time * cd, gain,
                h[i].boundary_work);
    EXPECT_GT(h[i].boundary_work, 0.0);
    EXPECT_LE(gain, h[i].boundary_work * (1 + 1e-12));
    EXPECT_GE(gain, 0.95 * h[i].boundary_work);
  }
}

namespace {

/// A crack along x = 0.5 with faces in separation under a prescribed normal traction.
class SeparatedMidline : public EdgeTargetModel {
 public:
  explicit SeparatedMidline(const sdgfrac::mesh::Mesh& m) : mesh_(m) {}
  bool overrides(int e) const override {
    const auto& ed = mesh_.edges[e];
    return ed.triangles[1] >= 0 && std::abs(mesh_.vertices[ed.vertices[0]].x() - 0.5) < 1e-12 &&
           std::abs(mesh_.vertices[ed.vertices[1]].x() - 0.5) < 1e-12;
  }
  RiemannTarget target(const EdgePoint&, const RiemannSide& plus, const RiemannSide& minus, DamageView) const override {
    return separation_target(plus, minus, Eigen::Vector2d(-3e5, 0.0));
  }

 private:
  const sdgfrac::mesh::Mesh& mesh_;
};

struct AuditedRun {
  double energy_change = 0, boundary_work = 0, numerical = 0, interface = 0;
  double closure() const { return boundary_work - energy_change - numerical - interface; }
};

/// A loaded square (pressure ramp on the outer boundary and the initial pulse), audited.
AuditedRun audited_run(const sdgfrac::mesh::Mesh& mesh, int order, EdgeTargetModel* model, bool absorbing,
                       int threads = 2) {
  RunSetup setup;
  setup.mesh = &mesh;
  setup.order = order;
  setup.threads = threads;
  setup.initial = pulse;
  setup.boundary.outer = absorbing
                             ? BoundaryCondition::absorbing([](const sdgfrac::mesh::Point&, double) {
                                 State q;
                                 q << -1e6, -2e6, 0.0, 0.0, 0.0;
                                 return q;
                               })
                             : BoundaryCondition::pressure([](double t) { return 2e6 * std::min(t / 1e-4, 1.0); });
  setup.edge_model = model;
  setup.energy_audit = true;
  ElastodynamicsRun run(setup);
  const double e0 = run.energy().total();
  run.run(0.8 / run.medium().dilatational_speed());
  return {run.energy().total() - e0, run.boundary_work(), run.numerical_dissipation(), run.interface_work()};
}

}  // namespace

// The discrete energy identity of the scheme (docs/formulation.md, "Energy
// audit"): the work through the boundary equals the change of energy plus
// the upwind dissipation of the inflow jumps and of the facet targets plus
// the work the interfaces take, to round-off (the loads are polynomial in t
// and x here except the in-situ exterior state, which is constant).
TEST(EnergyAudit, BoundaryWorkEqualsEnergyChangePlusNumericalDissipation) {
  const sdgfrac::mesh::Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 8, 8);
  for (int order : {1, 2})
    for (bool absorbing : {false, true}) {
      const AuditedRun r = audited_run(mesh, order, nullptr, absorbing);
      const double scale = std::abs(r.energy_change) + std::abs(r.boundary_work) + r.numerical;
      std::printf("  order %d %s: work %.6e, energy change %.6e, numerical %.6e, closure %.2e\n", order,
                  absorbing ? "absorbing" : "pressure", r.boundary_work, r.energy_change, r.numerical, r.closure());
      EXPECT_GT(r.numerical, 0.0);
      EXPECT_EQ(r.interface, 0.0);  // bonded facets take nothing
      EXPECT_LT(std::abs(r.closure()), 1e-9 * scale)
          << "order " << order << (absorbing ? " absorbing" : " pressure") << ": work " << r.boundary_work
          << ", energy change " << r.energy_change << ", numerical " << r.numerical;
    }
}

TEST(EnergyAudit, CrackFacetsCloseTheBalanceWithTheirInterfaceWork) {
  const sdgfrac::mesh::Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 8, 8);
  SeparatedMidline crack(mesh);
  for (int order : {1, 2}) {
    const AuditedRun r = audited_run(mesh, order, &crack, false);
    const double scale = std::abs(r.energy_change) + std::abs(r.boundary_work) + r.numerical + std::abs(r.interface);
    std::printf("  order %d: work %.6e, energy change %.6e, numerical %.6e, interface %.6e, closure %.2e\n", order,
                r.boundary_work, r.energy_change, r.numerical, r.interface, r.closure());
    EXPECT_GT(std::abs(r.interface), 1e-3 * scale);  // the pressurised crack does work
    EXPECT_LT(std::abs(r.closure()), 1e-9 * scale) << "order " << order << ": interface work " << r.interface;
  }
}

TEST(EnergyAudit, TalliesAreTheSameForOneAndTwoThreads) {
  const sdgfrac::mesh::Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 8, 8);
  SeparatedMidline crack(mesh);
  const AuditedRun one = audited_run(mesh, 1, &crack, false, 1), two = audited_run(mesh, 1, &crack, false, 2);
  EXPECT_EQ(one.numerical, two.numerical);
  EXPECT_EQ(one.interface, two.interface);
  EXPECT_EQ(one.boundary_work, two.boundary_work);
}
