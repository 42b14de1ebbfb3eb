// The wellbore problem without fracture: the Kirsch state stays at rest, and
// a slowly ramped wall pressure approaches Kirsch + the static Lame field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/kirsch.hpp"

using namespace sdgfrac;
using namespace sdgfrac::sdg;

namespace {

const mesh::Mesh& coarse_wellbore_mesh() {
  static const mesh::Mesh m = [] {
    mesh::WellboreGeometry g;
    g.perforation_count = 0;
    mesh::MeshOptions o;
    o.h_min = 0.025;
    o.h_max = 0.25;
    return mesh::make_wellbore_mesh(g, o);
  }();
  return m;
}

struct MaxVelocity : FlatFrontObserver {
  std::vector<double> at;
  void flat_front(const ElastodynamicsRun& run, double) override {
    double vmax = 0;
    for (const State& q : run.cell_averages()) vmax = std::max(vmax, std::hypot(q[3], q[4]));
    at.push_back(vmax);
  }
};

RunSetup wellbore_setup(const InSituStress& in_situ, bool absorbing, std::function<double(double)> wall_pressure) {
  const double a = mesh::WellboreGeometry{}.wellbore_radius;
  RunSetup setup;
  setup.mesh = &coarse_wellbore_mesh();
  auto kirsch = [in_situ, a](const mesh::Point& x) { return kirsch_state(in_situ, a, x); };
  setup.initial = kirsch;
  setup.boundary.outer =
      absorbing ? BoundaryCondition::absorbing([kirsch](const mesh::Point& x, double) { return kirsch(x); })
                : BoundaryCondition::traction_free();
  setup.boundary.wellbore =
      wall_pressure ? BoundaryCondition::pressure(wall_pressure) : BoundaryCondition::traction_free();
  return setup;
}

}  // namespace

TEST(WellboreAtRest, KirschStateWithAbsorbingFarFieldStaysAtRest) {
  const InSituStress in_situ{2.425e6, 1.5};
  ElastodynamicsRun run(wellbore_setup(in_situ, true, {}));
  const Material mat;
  const double v_scale =
      in_situ.sigma_H() / (mat.density * mat.dilatational_speed());  // velocity of a wave of amplitude sigma_H
  MaxVelocity obs;
  run.run(400e-6, {100e-6, 200e-6, 300e-6}, &obs);
  // The P1 projection of the Kirsch field jumps across edges by O(h^2 sigma / a^2)
  // near the hole; those jumps radiate velocities of about (jump) / (2 Z),
  // here < 1 % of sigma_H / Z, which leave through the absorbing boundary.
  for (std::size_t i = 0; i < obs.at.size(); ++i) {
    std::printf("  t = %3zu us: max |v| = %.3e m/s (%.2e of sigma_H / Z)\n", (i + 1) * 100, obs.at[i],
                obs.at[i] / v_scale);
    EXPECT_LT(obs.at[i], 1.5e-2 * v_scale);
  }
  EXPECT_LT(obs.at.back(), 0.5 * obs.at.front());  // decaying, not growing
}

TEST(WellboreAtRest, KirschStateWithTractionFreeOuterBoundaryDoesNotStayAtRest) {
  // The check above can fail: the wrong far-field condition releases the in-situ stress.
  const InSituStress in_situ{2.425e6, 1.5};
  ElastodynamicsRun run(wellbore_setup(in_situ, false, {}));
  const Material mat;
  const double v_scale = in_situ.sigma_H() / (mat.density * mat.dilatational_speed());
  MaxVelocity obs;
  run.run(200e-6, {100e-6}, &obs);
  EXPECT_GT(obs.at.back(), 0.1 * v_scale);
}

TEST(PressurisedHole, SlowRampApproachesKirschPlusStaticLameField) {
  const InSituStress in_situ{2.425e6, 1.5};
  const double a = mesh::WellboreGeometry{}.wellbore_radius, p_max = 10e6, ramp = 150e-6;
  ElastodynamicsRun run(wellbore_setup(in_situ, true, [=](double t) { return p_max * std::min(t / ramp, 1.0); }));
  const double end = 500e-6;
  run.run(end);
  const mesh::Mesh& m = run.mesh();
  // Compare cell averages at several radii with Kirsch + Lame, relative to the Lame amplitude p a^2 / r^2.
  for (double ratio : {1.3, 1.6, 2.0, 2.5}) {
    double err_rr = 0, err_tt = 0, count = 0;
    const double r = ratio * a;
    for (std::size_t t = 0; t < m.triangle_count(); ++t) {
      const auto& tri = m.triangles[t];
      const mesh::Point c = (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0;
      if (std::abs(c.norm() - r) > 0.25 * a) continue;
      const State qh = run.evaluate(static_cast<int>(t), Eigen::Vector3d::Constant(1.0 / 3));
      const State exact = kirsch_state(in_situ, a, c) + lame_pressure_state(p_max, a, c);
      const Eigen::Vector3d ph = polar_stress(qh, c), pe = polar_stress(exact, c);
      const double lame = p_max * a * a / c.squaredNorm();
      err_rr += std::abs(ph[0] - pe[0]) / lame;
      err_tt += std::abs(ph[1] - pe[1]) / lame;
      count += 1;
    }
    ASSERT_GT(count, 3);
    std::printf("  r = %.1f a: mean |error| / (p a^2/r^2): sigma_rr %.3f, sigma_tt %.3f (%g cells)\n", ratio,
                err_rr / count, err_tt / count, count);
    EXPECT_LT(err_rr / count, 0.1);
    EXPECT_LT(err_tt / count, 0.1);
  }
}
