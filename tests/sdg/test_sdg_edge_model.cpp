// The edge-target hook and the fast (capacitance) tent solve.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/tent_scheduler.hpp"

using namespace sdgfrac::sdg;
using sdgfrac::mesh::Mesh;

namespace {

State pulse(const sdgfrac::mesh::Point& x) {
  const double g = std::exp(-(x - sdgfrac::mesh::Point(0.4, 0.5)).squaredNorm() / 0.04);
  State q;
  q << 1e6 * g, 0.2e6 * g, -0.3e6 * g, 0.1 * g, 0.05 * g;
  return q;
}

/// Interior edges on the line x = 0.5 of a structured unit square.
bool on_midline(const Mesh& m, int e) {
  const auto& ed = m.edges[e];
  return ed.triangles[1] >= 0 && std::abs(m.vertices[ed.vertices[0]].x() - 0.5) < 1e-12 &&
         std::abs(m.vertices[ed.vertices[1]].x() - 0.5) < 1e-12;
}

/// A crack along x = 0.5: bonded, or separation with a prescribed normal traction.
class MidlineCrack : public EdgeTargetModel {
 public:
  MidlineCrack(const Mesh& m, bool separated, double normal_traction)
      : mesh_(m), separated_(separated), s_(normal_traction) {}
  bool overrides(int e) const override { return on_midline(mesh_, e); }
  RiemannTarget target(const EdgePoint&, const RiemannSide& plus, const RiemannSide& minus, DamageView) const override {
    return separated_ ? separation_target(plus, minus, Eigen::Vector2d(s_, 0.0)) : bonded_target(plus, minus);
  }
  void advance(const EdgeSweep& sweep) override {
    // Swept time, integrated along the edge: int_0^1 (t_new - t_old) ds (both linear in s).
    swept[sweep.edge] += 0.5 * ((sweep.upper_at_0 - sweep.lower_at_0) + (sweep.upper_at_1 - sweep.lower_at_1));
    RiemannSide p, m;
    sweep.traces(0.5, 0.5 * (sweep.t_old(0.5) + sweep.t_new(0.5)), p, m);
    max_opening_rate =
        std::max(max_opening_rate, std::abs(target(EdgePoint{}, p, m, DamageView::committed).velocity_minus[0] -
                                            target(EdgePoint{}, p, m, DamageView::committed).velocity_plus[0]));
  }
  std::map<int, double> swept;
  double max_opening_rate = 0;

 private:
  const Mesh& mesh_;
  bool separated_;
  double s_;
};

std::vector<double> run_with(const Mesh& mesh, EdgeTargetModel* model,
                             std::function<State(const sdgfrac::mesh::Point&)> init, BoundaryCondition outer,
                             double end_time) {
  RunSetup setup;
  setup.mesh = &mesh;
  setup.initial = std::move(init);
  setup.boundary.outer = std::move(outer);
  setup.edge_model = model;
  ElastodynamicsRun run(setup);
  run.run(end_time);
  return run.front().data();
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double d = 0, s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    d = std::max(d, std::abs(a[i] - b[i]));
    s = std::max(s, std::abs(a[i]));
  }
  return d / s;
}

}  // namespace

TEST(EdgeTargetModel, ModelReturningBondedTargetsReproducesTheDefaultSolve) {
  const Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 6, 6);
  const double t_end = 0.3 / 2981.0;
  MidlineCrack bonded(mesh, false, 0.0);
  const auto with_model = run_with(mesh, &bonded, pulse, BoundaryCondition::traction_free(), t_end);
  const auto without = run_with(mesh, nullptr, pulse, BoundaryCondition::traction_free(), t_end);
  EXPECT_LT(max_relative_difference(without, with_model), 1e-10);
}

TEST(EdgeTargetModel, EverySweptEdgePointIsAdvancedExactlyOverTheRunTime) {
  const Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 6, 6);
  const double t_end = 0.3 / 2981.0;
  MidlineCrack crack(mesh, false, 0.0);
  run_with(mesh, &crack, pulse, BoundaryCondition::traction_free(), t_end);
  int midline_edges = 0;
  for (std::size_t e = 0; e < mesh.edge_count(); ++e) midline_edges += on_midline(mesh, static_cast<int>(e));
  EXPECT_EQ(static_cast<int>(crack.swept.size()), midline_edges);
  for (const auto& [edge, swept] : crack.swept) EXPECT_NEAR(swept, t_end, 1e-12 * t_end) << "edge " << edge;
}

TEST(EdgeTargetModel, SeparatedCrackWithMatchingTractionKeepsUniformStressAndFreeCrackOpens) {
  const Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 6, 6);
  State uniform;
  uniform << -1e6, -0.5e6, 0.0, 0.0, 0.0;
  auto init = [&](const sdgfrac::mesh::Point&) { return uniform; };
  auto outer = BoundaryCondition::absorbing([&](const sdgfrac::mesh::Point&, double) { return uniform; });
  const double t_end = 0.3 / 2981.0;
  // S = sigma_xx n.n = -1 MPa on the crack x = 0.5: the uniform state is a solution.
  MidlineCrack matching(mesh, true, -1e6);
  const auto kept = run_with(mesh, &matching, init, outer, t_end);
  for (std::size_t i = 0; i < kept.size(); i += 5) EXPECT_NEAR(kept[i], -1e6, 1e-6 * 1e6);
  EXPECT_LT(matching.max_opening_rate, 1e-9);
  // A traction-free crack in compressed rock: faces move, the stress changes.
  MidlineCrack free_crack(mesh, true, 0.0);
  const auto released = run_with(mesh, &free_crack, init, outer, t_end);
  EXPECT_GT(max_relative_difference(kept, released), 0.1);
  EXPECT_GT(free_crack.max_opening_rate, 0.01);
}

namespace {
class TwoSolvers : public TentSolveCallback {
 public:
  TwoSolvers(const TentSolver& a, const TentSolver& b, FrontSolution& fa, FrontSolution& fb)
      : a_(a), b_(b), fa_(fa), fb_(fb) {}
  void solve(const Tent& t) override {
    a_.solve(t, fa_, nullptr);
    b_.solve(t, fb_, nullptr);
  }
  const TentSolver &a_, &b_;
  FrontSolution &fa_, &fb_;
};

/// Largest relative difference between the capacitance (fast) and the dense
/// reference tent solves over 0.2 / c_d of a pressurised square, with an
/// optional edge model on both.
double capacitance_vs_dense_difference(const Mesh& mesh, int order, EdgeTargetModel* model) {
  BoundaryConditions bc;
  bc.outer = BoundaryCondition::pressure([](double t) { return 1e6 * t * 1e4; });
  TentSolverSetup fast, dense;
  fast.mesh = dense.mesh = &mesh;
  fast.medium = dense.medium = ElasticMedium::from(sdgfrac::sdg::Material{});
  fast.boundary = dense.boundary = &bc;
  fast.edge_model = dense.edge_model = model;
  dense.dense_reference = true;
  auto a = make_tent_solver(order, fast), b = make_tent_solver(order, dense);
  FrontSolution fa(order, mesh.triangle_count()), fb(order, mesh.triangle_count());
  fa.project(mesh, pulse);
  fb.project(mesh, pulse);
  TwoSolvers both(*a, *b, fa, fb);
  PitchOptions options{.wave_speed = fast.medium.dilatational_speed(),
                       .safety = 0.9,
                       .end_time = 0.2 / 2981.0,
                       .flat_times = {},
                       .threads = 1};
  advance_front(mesh, options, both);
  return max_relative_difference(fb.data(), fa.data());
}
}  // namespace

TEST(TentSystem, CapacitanceSolveAgreesWithDenseSolveOfTheAssembledTentMatrix) {
  const Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 5, 5);
  for (int order : {1, 2}) EXPECT_LT(capacitance_vs_dense_difference(mesh, order, nullptr), 1e-11) << "order " << order;
}

// A separated crack: its facets do not couple the two sides at all (rank 0).
// Tolerance 1e-9: with the separated crack the p = 2 tent systems are worse
// conditioned; the difference was 1.2e-10 with rank-4 couplings, and
// 1.7e-10 when the capacitance system is instead solved by a dense
// full-pivoting LU (checked once), so it is the conditioning, not the block
// elimination.
TEST(TentSystem, CapacitanceSolveWithSeparatedModelFacetsAgreesWithDenseSolve) {
  const Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 6, 6);
  MidlineCrack crack(mesh, true, -1e5);
  for (int order : {1, 2}) EXPECT_LT(capacitance_vs_dense_difference(mesh, order, &crack), 1e-9) << "order " << order;
}

namespace {
/// Affine targets that hear the other side's traction alone (not through
/// its characteristic s + sign Z v): not physical, but the one kind of
/// model whose facets need rank-4 couplings, and run-time capacitance
/// blocks (the general path of TentSystem::solve).
class CrossCoupledCrack : public EdgeTargetModel {
 public:
  explicit CrossCoupledCrack(const Mesh& m) : mesh_(m) {}
  bool overrides(int e) const override { return on_midline(mesh_, e); }
  RiemannTarget target(const EdgePoint&, const RiemannSide& plus, const RiemannSide& minus, DamageView) const override {
    RiemannTarget t = bonded_target(plus, minus);
    t.traction += 0.1 * (minus.traction - plus.traction);
    return t;
  }

 private:
  const Mesh& mesh_;
};
}  // namespace

TEST(TentSystem, CapacitanceSolveWithRankFourModelFacetsAgreesWithDenseSolve) {
  const Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 6, 6);
  CrossCoupledCrack crack(mesh);
  for (int order : {1, 2}) EXPECT_LT(capacitance_vs_dense_difference(mesh, order, &crack), 1e-9) << "order " << order;
}

// A model that declares a uniform jacobian (one map per facet, the kernel's
// default path) gives the solve of the per-point path.
namespace {
class BlendedCrack : public EdgeTargetModel {
 public:
  BlendedCrack(const Mesh& m, bool uniform) : mesh_(m), uniform_(uniform) {}
  bool overrides(int e) const override { return on_midline(mesh_, e); }
  bool uniform_jacobian(int, DamageView) const override { return uniform_; }
  RiemannTarget target(const EdgePoint& at, const RiemannSide& plus, const RiemannSide& minus,
                       DamageView) const override {
    const RiemannTarget b = bonded_target(plus, minus);
    const RiemannTarget s = separation_target(plus, minus, Eigen::Vector2d(-2e5 * (1 + 1e4 * at.t), 0.0));
    RiemannTarget t;  // (5) with D = 0.4
    t.traction = 0.6 * b.traction + 0.4 * s.traction;
    t.velocity_plus = 0.6 * b.velocity_plus + 0.4 * s.velocity_plus;
    t.velocity_minus = 0.6 * b.velocity_minus + 0.4 * s.velocity_minus;
    return t;
  }

 private:
  const Mesh& mesh_;
  bool uniform_;
};
}  // namespace

TEST(EdgeTargetModel, UniformJacobianPathEqualsThePerPointPath) {
  const Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 6, 6);
  const double t_end = 0.3 / 2981.0;
  BlendedCrack per_point(mesh, false), uniform(mesh, true);
  const auto a = run_with(mesh, &per_point, pulse, BoundaryCondition::traction_free(), t_end);
  const auto b = run_with(mesh, &uniform, pulse, BoundaryCondition::traction_free(), t_end);
  const auto bonded = run_with(mesh, nullptr, pulse, BoundaryCondition::traction_free(), t_end);
  EXPECT_LT(max_relative_difference(a, b), 1e-10);
  EXPECT_GT(max_relative_difference(a, bonded), 1e-3);  // the crack does change the solution
}
