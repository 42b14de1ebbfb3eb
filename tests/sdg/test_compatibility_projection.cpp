// The compatibility projection (compatibility_projection.hpp):
// compatible stresses are orthogonal to the self-stress space and survive it
// unchanged; the forces (B sigma) are kept; the energy split is Pythagoras';
// applying it twice removes nothing more.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/compatibility_projection.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"

using namespace sdgfrac;
using namespace sdgfrac::sdg;

namespace {

ElasticMedium medium() { return ElasticMedium::from(Material{}); }

/// sigma = C eps(u) for a polynomial displacement u of degree p + 1 (stress of degree p).
State compatible_stress(const mesh::Point& x, int p) {
  const ElasticMedium m = medium();
  // u = (x^{p+1} + x y^p, y^{p+1} - x^p y) scaled; its strain by hand.
  const double X = x.x(), Y = x.y();
  const double q = p + 1;
  const double exx = q * std::pow(X, p) + std::pow(Y, p);
  const double eyy = q * std::pow(Y, p) - std::pow(X, p);
  const double exy = 0.5 * (p * X * std::pow(Y, p - 1) - p * std::pow(X, p - 1) * Y);
  const double tr = exx + eyy;
  State s = State::Zero();
  s[0] = 1e-4 * (m.lambda * tr + 2 * m.mu * exx);
  s[1] = 1e-4 * (m.lambda * tr + 2 * m.mu * eyy);
  s[2] = 1e-4 * 2 * m.mu * exy;
  return s;
}

double max_abs(const std::vector<double>& a) {
  double r = 0;
  for (double v : a) r = std::max(r, std::abs(v));
  return r;
}

BoundaryConditions free_boundary() { return {}; }

}  // namespace

class CompatibilityProjectionOrder : public ::testing::TestWithParam<int> {};

TEST_P(CompatibilityProjectionOrder, LeavesACompatibleStressUnchanged) {
  const int p = GetParam();
  const mesh::Mesh m = mesh::structured_rectangle(0, 0, 1, 1, 4, 3);
  FrontSolution front(p, m.triangle_count());
  front.project(m, [p](const mesh::Point& x) { return compatible_stress(x, p); });
  const std::vector<double> before = front.data();
  const CompatibilityProjection projection(m, medium(), p, free_boundary(), free_face_flags(m, free_boundary(), {}));
  const double removed = projection.apply(front);
  double diff = 0;
  for (std::size_t k = 0; k < before.size(); ++k) diff = std::max(diff, std::abs(front.data()[k] - before[k]));
  EXPECT_LT(diff, 1e-9 * max_abs(before)) << "p = " << p;
  EXPECT_LT(removed, 1e-12);
}

TEST_P(CompatibilityProjectionOrder, KeepsTheForcesAndSplitsTheEnergy) {
  const int p = GetParam();
  // 8 x 8 cells: at p = 1 the self-stress space of a small mesh is empty
  // (more constraints than stress coefficients).
  const mesh::Mesh m = mesh::structured_rectangle(0, 0, 1, 1, 8, 8);
  FrontSolution front(p, m.triangle_count());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1e6, 1e6);
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    for (int k = 0; k < 5 * front.face_size(); ++k) front.coefficients(static_cast<int>(t))[k] = u(rng);
  const std::vector<double> before = front.data();
  // Free faces on a few interior edges as well (a crack set).
  std::vector<char> free = free_face_flags(m, free_boundary(), {});
  for (std::size_t e = 0; e < m.edge_count(); e += 11)
    if (m.edges[e].triangles[1] >= 0) free[e] = 1;
  const CompatibilityProjection projection(m, medium(), p, free_boundary(), free);
  const Eigen::VectorXd forces = projection.constraints(front);
  const double removed = projection.apply(front);
  // B sigma (weak divergence, traction jumps, boundary and face tractions) is kept.
  EXPECT_LT((projection.constraints(front) - forces).norm(), 1e-9 * forces.norm());
  // Velocities untouched.
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    for (int i = 0; i < front.face_size(); ++i)
      for (int k = 3; k < 5; ++k)
        EXPECT_EQ(front.coefficients(static_cast<int>(t))[5 * i + k],
                  before[t * 5 * static_cast<std::size_t>(front.face_size()) + 5 * static_cast<std::size_t>(i) + k]);
  // Something was removed from a random field, and applying it again removes nothing.
  EXPECT_GT(removed, 0.0);
  const std::vector<double> once = front.data();
  EXPECT_LT(projection.apply(front), 1e-10 * removed);
  double diff = 0;
  for (std::size_t k = 0; k < once.size(); ++k) diff = std::max(diff, std::abs(front.data()[k] - once[k]));
  EXPECT_LT(diff, 1e-8 * max_abs(once));
}

/// An equilibrated, compatible stress of degree p from an Airy function phi with
/// biharmonic phi = 0 (sxx = phi_yy, syy = phi_xx, sxy = -phi_xy): bending
/// (phi = y^3) for p = 1, phi = x^2 y^2 - x^4 / 3 for p = 2, phi = Re z^5 for p = 3.
State airy_stress(const mesh::Point& x, int p) {
  State q = State::Zero();
  const double X = x.x(), Y = x.y();
  if (p == 1) q[0] = 6e6 * Y;
  if (p == 2) q.head<3>() << 2e6 * X * X, 2e6 * (Y * Y - 2 * X * X), -4e6 * X * Y;
  if (p == 3)
    q.head<3>() << 1e6 * (60 * X * Y * Y - 20 * X * X * X), 1e6 * (20 * X * X * X - 60 * X * Y * Y),
        1e6 * (60 * X * X * Y - 20 * Y * Y * Y);
  return q;
}

// The scheme's stationary state under the traction of an exact static
// solution of degree p is that solution: it satisfies every constraint and,
// compatible, minimises the complementary energy among the stresses that do.
// The same with the solution as the exterior state of an absorbing boundary,
// and with a crack set of free faces (traction-free faces carry the
// solution's traction only where it is zero: here none are free).
TEST_P(CompatibilityProjectionOrder, StationaryStateOfAnExactStaticSolutionIsThatSolution) {
  const int p = GetParam();
  const mesh::Mesh m = mesh::structured_rectangle(-0.5, -0.3, 0.5, 0.4, 5, 4);
  const auto exact = [p](const mesh::Point& x, double) { return airy_stress(x, p); };
  FrontSolution expected(p, m.triangle_count());
  expected.project(m, [&](const mesh::Point& x) { return exact(x, 0); });
  for (const BoundaryCondition& bc : {BoundaryCondition::traction_of(exact), BoundaryCondition::absorbing(exact)}) {
    BoundaryConditions boundary;
    boundary.outer = bc;
    const CompatibilityProjection projection(m, medium(), p, boundary, free_face_flags(m, boundary, {}));
    FrontSolution front(p, m.triangle_count());
    projection.nearest_stationary(projection.stationary_forces(boundary, 0.0), front);
    double diff = 0;
    for (std::size_t k = 0; k < front.data().size(); ++k)
      diff = std::max(diff, std::abs(front.data()[k] - expected.data()[k]));
    EXPECT_LT(diff, 1e-8 * max_abs(expected.data())) << "p = " << p;
    // The forces of the stationary state are the loads': B sigma = f.
    const Eigen::VectorXd f = projection.stationary_forces(boundary, 0.0);
    EXPECT_LT((projection.constraints(front) - f).cwiseAbs().maxCoeff(), 1e-8 * f.cwiseAbs().maxCoeff());
    // From any other stress: onto the loads' forces, and there it stays.
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1e6, 1e6);
    for (std::size_t k = 0; k < front.data().size(); ++k) front.coefficients(0)[k] = u(rng);
    projection.nearest_stationary(f, front);
    EXPECT_LT((projection.constraints(front) - f).cwiseAbs().maxCoeff(), 1e-8 * f.cwiseAbs().maxCoeff());
    const std::vector<double> once = front.data();
    projection.nearest_stationary(f, front);
    double moved = 0;
    for (std::size_t k = 0; k < once.size(); ++k) moved = std::max(moved, std::abs(front.data()[k] - once[k]));
    EXPECT_LT(moved, 1e-8 * max_abs(once));
  }
}

// It can fail: a load that is not an exact solution's (a uniform pressure on
// one side only is not in equilibrium with the rest free) is not matched.
TEST(CompatibilityProjection, StationaryStateOfUnbalancedLoadsMissesThem) {
  const mesh::Mesh m = mesh::structured_rectangle(0, 0, 1, 1, 4, 4);
  BoundaryConditions boundary;
  boundary.outer = BoundaryCondition::traction_of([](const mesh::Point& x, double) {
    State q = State::Zero();
    if (x.x() < 1e-9) q[0] = -1e6;
    return q;
  });
  const CompatibilityProjection projection(m, medium(), 1, boundary, free_face_flags(m, boundary, {}));
  FrontSolution front(1, m.triangle_count());
  const Eigen::VectorXd f = projection.stationary_forces(boundary, 0.0);
  projection.nearest_stationary(f, front);
  EXPECT_GT((projection.constraints(front) - f).cwiseAbs().maxCoeff(), 1e-3 * f.cwiseAbs().maxCoeff());
}

INSTANTIATE_TEST_SUITE_P(Orders, CompatibilityProjectionOrder, ::testing::Values(1, 2, 3));

TEST(CompatibilityProjectionRun, LeavesEveryVelocityUnchanged) {
  // What it removes exerts no force: with straight (absorbing) boundaries each
  // removed field is an exact stationary solution of the discrete scheme, so
  // a run with projections has the same velocities as one without, and its
  // stress differs by the removed fields only. Initial state: a velocity
  // pulse and the self-equilibrated, incompatible sigma_xx = A sin(pi y).
  const mesh::Mesh m = mesh::structured_rectangle(0, 0, 1, 1, 6, 6);
  auto run_with = [&m](double interval) {
    RunSetup setup;
    setup.mesh = &m;
    setup.order = 1;
    setup.boundary.outer = BoundaryCondition::absorbing({});
    setup.initial = [](const mesh::Point& x) {
      State q = State::Zero();
      q[0] = 1e6 * std::sin(M_PI * x.y());
      q[3] = std::exp(-40 * (x - mesh::Point(0.5, 0.5)).squaredNorm());
      return q;
    };
    setup.compatibility_interval = interval;
    auto run = std::make_unique<ElastodynamicsRun>(setup);
    run->run(4e-4, {5e-5, 1e-4, 1.5e-4, 2e-4, 2.5e-4, 3e-4, 3.5e-4});  // the same flat fronts in both
    return run;
  };
  const auto plain = run_with(0.0), projected = run_with(5e-5);
  EXPECT_EQ(plain->projection_count(), 0);
  EXPECT_EQ(projected->projection_count(), 7);  // at 50, 100, ..., 350 us
  EXPECT_EQ(projected->projection_factorisations(), 1);
  EXPECT_GT(projected->projected_energy(), 0.0);
  double vmax = 0, dv = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    for (int i = 0; i < plain->front().face_size(); ++i)
      for (int k = 3; k < 5; ++k) {
        const double a = plain->front().coefficients(static_cast<int>(t))[5 * i + k];
        const double b = projected->front().coefficients(static_cast<int>(t))[5 * i + k];
        vmax = std::max(vmax, std::abs(a));
        dv = std::max(dv, std::abs(a - b));
      }
  EXPECT_GT(vmax, 1e-3);
  EXPECT_LT(dv, 1e-9 * vmax);
}
