// Static limit of the wellbore problem (issue: wall stress drift): the wall
// pressure ramped to p and held, no perforations, no fracture, absorbing far
// field against the Kirsch state (r_s = 1.5). Once the waves have left, the
// SDG state must be the static one and stay there: the hoop and radial stress
// at every wall vertex and in the annuli r = 2a, 3a against an independent
// static solution: Kirsch (exact for the hole in the square carrying the Kirsch
// traction) + p x the unit-pressure field of a P2 finite-element solve on a
// much finer mesh of the same domain (statics/, docs/statics.md; its own mesh
// convergence is checked here too). docs/verification-sdg.md, "Wall stress
// under a held pressure".
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>

#include "sdgfrac/engine/quasi_static_start.hpp"
#include "sdgfrac/engine/static_reference.hpp"
#include "sdgfrac/engine/wellbore_boundary.hpp"
#include "sdgfrac/fracture/crack_growth.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/compatibility_projection.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/kirsch.hpp"
#include "sdgfrac/sdg/simplex_quadrature.hpp"
#include "sdgfrac/statics/static_elasticity.hpp"

using namespace sdgfrac;

namespace {

constexpr double pressure = 10e6;  // p [Pa]

RealisationSpec wall_spec(double h_min, double h_max, int order, bool curved_wall) {
  RealisationSpec spec;
  spec.geometry.perforation_count = 0;
  spec.mesh.h_min = h_min;
  spec.mesh.h_max = h_max;
  spec.in_situ = {2.425e6, 1.5};
  spec.numerics.order = order;
  spec.numerics.curved_wall = curved_wall;
  spec.mesh.wall_on_circle = curved_wall;  // false: the old engine, chords under -p n on the mesh of the time
  spec.mesh.split_wall_fans = curved_wall;
  spec.loading.peak_pressure = pressure;
  const double transit = spec.geometry.wellbore_radius / sdg::ElasticMedium::from(spec.material).dilatational_speed();
  spec.loading.ramp_time = 20 * transit;  // a / c_p = 33.5 us: ramped over 0.67 ms, then held
  return spec;
}

double transit_time(const RealisationSpec& spec) {
  return spec.geometry.wellbore_radius / sdg::ElasticMedium::from(spec.material).dilatational_speed();
}

/// The static state: Kirsch + p (Lame + the square's P2 correction), static_reference.hpp.
const UnperforatedWellboreStatics& reference(double h_min) {
  static std::map<double, std::unique_ptr<UnperforatedWellboreStatics>> cache;
  auto& slot = cache[h_min];
  if (!slot) slot = std::make_unique<UnperforatedWellboreStatics>(mesh::WellboreGeometry{}, Material{}, h_min);
  return *slot;
}

/// Static (sigma_rr, sigma_tt) at x.
Eigen::Vector2d static_polar(const RealisationSpec& spec, const mesh::Point& x, double h_min_reference = 0.006) {
  sdg::State q = sdg::State::Zero();
  q.head<3>() = reference(h_min_reference).stress(spec.in_situ, pressure, x);
  return sdg::polar_stress(q, x).head<2>();
}

/// Polar (sigma_rr, sigma_tt) of the vertex stress nucleation uses (fracture::vertex_stress).
Eigen::Vector2d vertex_polar(const mesh::Mesh& m, const sdg::FrontSolution& front, int v, const mesh::Point& x) {
  const Eigen::Matrix2d s = fracture::vertex_stress(m, front, v);
  sdg::State q = sdg::State::Zero();
  q.head<3>() << s(0, 0), s(1, 1), s(0, 1);
  return sdg::polar_stress(q, x).head<2>();
}

struct Errors {
  double wall_hoop = 0, wall_radial = 0, annulus = 0;  ///< largest |error| / p
};

/// Largest errors of a stress field on the front against the static state.
Errors static_errors(const RealisationSpec& spec, const mesh::Mesh& m, const sdg::FrontSolution& front) {
  const double a = spec.geometry.wellbore_radius;
  Errors e;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    if (!(m.vertex_tags[v] & mesh::vertex_wellbore_wall)) continue;
    // The point of the circle the vertex stands for (Steiner points of the
    // mesher sit on the chords, inside the circle).
    const mesh::Point x = m.vertices[v].normalized() * a * (1 + 1e-9);
    const Eigen::Vector2d h = vertex_polar(m, front, static_cast<int>(v), x);
    const Eigen::Vector2d s = static_polar(spec, x);
    if (std::getenv("WALL_STATIC_VERBOSE"))
      std::printf("    vertex %zu at %.1f deg: hoop %.4f p (static %.4f p), radial %.4f p (static %.4f p)\n", v,
                  std::atan2(x.y(), x.x()) * 180 / M_PI, h[1] / pressure, s[1] / pressure, h[0] / pressure,
                  s[0] / pressure);
    e.wall_radial = std::max(e.wall_radial, std::abs(h[0] - s[0]) / pressure);
    e.wall_hoop = std::max(e.wall_hoop, std::abs(h[1] - s[1]) / pressure);
  }
  for (std::size_t k = 0; k < m.triangle_count(); ++k) {
    const auto& tri = m.triangles[k];
    const mesh::Point c = (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0;
    const double r = c.norm() / a;
    if (std::abs(r - 2) > 0.1 && std::abs(r - 3) > 0.1) continue;
    const Eigen::Vector2d h =
        sdg::polar_stress(front.evaluate(static_cast<int>(k), Eigen::Vector3d::Constant(1.0 / 3)), c).head<2>();
    e.annulus = std::max(e.annulus, (h - static_polar(spec, c)).cwiseAbs().maxCoeff() / pressure);
  }
  return e;
}

struct StaticLimit : sdg::FlatFrontObserver {
  RealisationSpec spec;
  std::vector<double> times;
  std::vector<Errors> errors;
  /// The errors at the end once the incompatible self-stress is removed
  /// (sdg::CompatibilityProjection applied to the final front), the strain
  /// energy that removed and the final front's strain energy [J/m].
  Errors compatible;
  double incompatible_energy = 0, strain_energy = 0;
  /// The scheme's stationary state solved directly (sdg::CompatibilityProjection::
  /// stationary_forces + minimiser): its errors, and the largest difference
  /// of its vertex stress (fracture::vertex_stress, any component) from the
  /// held front's over every vertex, / p.
  Errors stationary;
  double held_minus_stationary = 0;
  void flat_front(const sdg::ElastodynamicsRun& run, double t) override {
    const Errors e = static_errors(spec, run.mesh(), run.front());
    times.push_back(t);
    errors.push_back(e);
    std::printf("  t = %7.1f a/c_p: wall hoop %.4f, wall radial %.4f, annuli 2a/3a %.4f (max |error| / p)\n",
                t / transit_time(spec), e.wall_hoop, e.wall_radial, e.annulus);
  }
};

/// Runs to each of `transits` (in a / c_p) and returns the errors there.
StaticLimit run_static_limit(double h_min, double h_max, int order, bool curved_wall, std::vector<double> transits,
                             std::uint64_t mesh_seed = 0) {
  StaticLimit obs;
  obs.spec = wall_spec(h_min, h_max, order, curved_wall);
  obs.spec.mesh.perturbation_seed = mesh_seed;
  const mesh::Mesh mesh = mesh::make_wellbore_mesh(obs.spec.geometry, obs.spec.mesh);
  const sdg::RunSetup setup = wellbore_run_setup(obs.spec, mesh);
  sdg::ElastodynamicsRun run(setup);
  std::vector<double> flats;
  for (std::size_t i = 0; i + 1 < transits.size(); ++i) flats.push_back(transits[i] * transit_time(obs.spec));
  run.run(transits.back() * transit_time(obs.spec), flats, &obs);
  if (curved_wall) {
    const sdg::CompatibilityProjection projection(mesh, run.medium(), order, setup.boundary,
                                                  sdg::free_face_flags(mesh, setup.boundary, {}));
    sdg::FrontSolution projected = run.front();
    obs.incompatible_energy = projection.apply(projected);
    obs.strain_energy = run.energy().strain;
    obs.compatible = static_errors(obs.spec, mesh, projected);
    std::printf(
        "  without its incompatible self-stress (%.2e of the strain energy): wall hoop %.4f, wall radial %.4f, "
        "annuli %.4f (max |error| / p)\n",
        obs.incompatible_energy / obs.strain_energy, obs.compatible.wall_hoop, obs.compatible.wall_radial,
        obs.compatible.annulus);
    // Diagnostic: the member of the held state's stationary family (same B
    // sigma: the same forces) nearest, in the energy norm, to the best linear
    // stress per triangle, sigma_best + C (sigma_held - sigma_best) with C the
    // projection's compatible part: what the family allows at the wall.
    const double a = obs.spec.geometry.wellbore_radius;
    sdg::FrontSolution best(order, mesh.triangle_count());
    best.project(mesh, [&](const mesh::Point& x) {
      sdg::State q = sdg::State::Zero();
      q.head<3>() = reference(0.006).stress(obs.spec.in_situ, pressure,
                                            x.norm() < a ? mesh::Point(x.normalized() * a * (1 + 1e-9)) : x);
      return q;
    });
    sdg::FrontSolution nearest(order, mesh.triangle_count());
    for (std::size_t k = 0; k < nearest.data().size(); ++k)
      nearest.coefficients(0)[k] = run.front().data()[k] - best.data()[k];
    projection.apply(nearest);
    for (std::size_t k = 0; k < nearest.data().size(); ++k) nearest.coefficients(0)[k] += best.data()[k];
    // The quasi-static start's state (QuasiStaticField, the default
    // quasi_static_stress = stationary): the P2 static solve on this mesh
    // moved to the nearest stationary state of the scheme.
    RealisationSpec held = obs.spec;  // a held load: no ramp velocity, no dashpot force on the outer boundary
    held.numerics.quasi_static_lag = QuasiStaticLag::none;
    const QuasiStaticField quasi_static(held, mesh);
    const sdg::FrontSolution stationary = *quasi_static.stationary_front(pressure, PerforationBranch::closed);
    obs.stationary = static_errors(obs.spec, mesh, stationary);
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
      const Eigen::Matrix2d d = fracture::vertex_stress(mesh, run.front(), static_cast<int>(v)) -
                                quasi_static.vertex_stress(static_cast<int>(v), pressure, PerforationBranch::closed);
      if (std::getenv("WALL_STATIC_VERBOSE") && d.cwiseAbs().maxCoeff() > 0.01 * pressure)
        std::printf("    vertex %zu at r = %.4f m, %.1f deg, tags %u: held - stationary = (%.4f, %.4f, %.4f) p\n", v,
                    mesh.vertices[v].norm(), std::atan2(mesh.vertices[v].y(), mesh.vertices[v].x()) * 180 / M_PI,
                    mesh.vertex_tags[v], d(0, 0) / pressure, d(1, 1) / pressure, d(0, 1) / pressure);
      obs.held_minus_stationary = std::max(obs.held_minus_stationary, d.cwiseAbs().maxCoeff() / pressure);
    }
    {  // the same for the P2 stress itself (numerics.quasi_static_stress = fe), for comparison
      RealisationSpec fe = held;
      fe.numerics.quasi_static_stress = QuasiStaticStress::fe;
      const QuasiStaticField p2(fe, mesh);
      double diff = 0;
      for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
        const Eigen::Matrix2d d = fracture::vertex_stress(mesh, run.front(), static_cast<int>(v)) -
                                  p2.vertex_stress(static_cast<int>(v), pressure, PerforationBranch::closed);
        diff = std::max(diff, d.cwiseAbs().maxCoeff() / pressure);
      }
      std::printf("  the P2 static stress on this mesh: largest vertex-stress difference from the held front %.4f p\n",
                  diff);
    }
    {  // how far the held state is from a stationary state of its own loads
      double self_stress = 0;
      for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
        const int vi = static_cast<int>(v);
        const Eigen::Matrix2d d =
            fracture::vertex_stress(mesh, run.front(), vi) - fracture::vertex_stress(mesh, projected, vi);
        self_stress = std::max(self_stress, d.cwiseAbs().maxCoeff());
      }
      const Eigen::VectorXd f = projection.stationary_forces(setup.boundary, transits.back() * transit_time(obs.spec));
      std::printf(
          "  held state: its self-stress (held - compatible part) up to %.4f p at a vertex; its forces - the loads': "
          "max %.2e of max |f| %.2e\n",
          self_stress / pressure, (projection.constraints(run.front()) - f).cwiseAbs().maxCoeff(),
          f.cwiseAbs().maxCoeff());
    }
    std::printf(
        "  the quasi-static start's stationary state: wall hoop %.4f, wall radial %.4f, annuli %.4f (max |error| "
        "/ p); largest vertex-stress difference from the held front %.4f p\n",
        obs.stationary.wall_hoop, obs.stationary.wall_radial, obs.stationary.annulus, obs.held_minus_stationary);
    const Errors eb = static_errors(obs.spec, mesh, best), en = static_errors(obs.spec, mesh, nearest);
    std::printf(
        "  best linear stress per triangle: wall hoop %.4f; the held family's member nearest to it: wall hoop "
        "%.4f, wall radial %.4f, annuli %.4f (max |error| / p)\n",
        eb.wall_hoop, en.wall_hoop, en.wall_radial, en.annulus);
  }
  return obs;
}

}  // namespace

TEST(WallStaticLimit, ReferenceIsMeshConverged) {
  // The P2 correction at h_min = 6 mm against one at 3 mm, at the wall and at 2a.
  RealisationSpec spec = wall_spec(0.025, 0.2, 1, true);
  double worst = 0;
  for (double angle = 0; angle < 2 * M_PI; angle += 0.1)
    for (double r : {0.1 * (1 + 1e-9), 0.2}) {
      const mesh::Point x = r * mesh::Point(std::cos(angle), std::sin(angle));
      worst = std::max(worst,
                       (static_polar(spec, x, 0.006) - static_polar(spec, x, 0.003)).cwiseAbs().maxCoeff() / pressure);
    }
  std::printf("  largest difference 6 mm vs 3 mm reference: %.2e p\n", worst);
  EXPECT_LT(worst, 1e-3);
  // And the square's effect is there: the mean wall hoop stress of the
  // pressure part is above Lame's p (about 1.018 p; a ring of outer radius
  // 1 m would give (b^2 + a^2) / (b^2 - a^2) = 1.020 p).
  double mean = 0;
  int n = 0;
  for (double angle = 0; angle < 2 * M_PI; angle += 0.05, ++n) {
    const mesh::Point x = 0.1 * (1 + 1e-9) * mesh::Point(std::cos(angle), std::sin(angle));
    mean += (static_polar(spec, x)[1] - sdg::polar_stress(sdg::kirsch_state(spec.in_situ, 0.1, x), x)[1]) / pressure;
  }
  EXPECT_NEAR(mean / n, 1.018, 0.004);
}

namespace {

/// Largest wall-vertex hoop error / p of the best linear stress on each
/// triangle: the L2 projection of the static state onto P1 per triangle (the
/// SDG front's space at p = 1), read at the vertex and averaged over its star
/// as fracture::vertex_stress reads the front. What a linear stress on these
/// wall elements can do at a vertex, whatever the scheme. The triangles along
/// a chord reach inside the circle, where Kirsch and Lame continue smoothly and
/// the square's 2 % correction is read at the radius a.
double best_linear_wall_error(double h_min, double h_max) {
  const RealisationSpec spec = wall_spec(h_min, h_max, 1, true);
  const mesh::Mesh m = mesh::make_wellbore_mesh(spec.geometry, spec.mesh);
  const double a = spec.geometry.wellbore_radius;
  const sdg::SimplexQuadrature rule = sdg::triangle_quadrature(8);
  auto exact = [&](const mesh::Point& x) {
    return reference(0.006).stress(spec.in_situ, pressure,
                                   x.norm() < a ? mesh::Point(x.normalized() * a * (1 + 1e-9)) : x);
  };
  auto corner_value = [&](int t, int corner) {  // the P1 projection on t at its vertex `corner`
    const auto& tri = m.triangles[static_cast<std::size_t>(t)];
    Eigen::Matrix3d rhs = Eigen::Matrix3d::Zero();  // rows: basis L_i; columns: stress components
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      const Eigen::Vector3d L = rule.points[q].head<3>();
      const mesh::Point x = L[0] * m.vertices[tri[0]] + L[1] * m.vertices[tri[1]] + L[2] * m.vertices[tri[2]];
      rhs += rule.weights[q] * L * exact(x).transpose();
    }
    Eigen::Matrix3d mass = Eigen::Matrix3d::Constant(1.0 / 12);  // (1 + delta_ij) / 12, divided by the area
    mass.diagonal().setConstant(1.0 / 6);
    return Eigen::Vector3d(mass.inverse().row(corner) * rhs);
  };
  double worst = 0;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    if (!(m.vertex_tags[v] & mesh::vertex_wellbore_wall)) continue;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double area = 0;
    for (int k = m.vertex_triangle_offset[v]; k < m.vertex_triangle_offset[v + 1]; ++k) {
      const int t = m.vertex_triangles[static_cast<std::size_t>(k)];
      int corner = 0;
      while (m.triangles[static_cast<std::size_t>(t)][corner] != static_cast<int>(v)) ++corner;
      const double w = mesh::triangle_area(m, t);
      sum += w * corner_value(t, corner);
      area += w;
    }
    const mesh::Point x = m.vertices[v].normalized() * a * (1 + 1e-9);
    sdg::State q = sdg::State::Zero();
    q.head<3>() = sum / area;
    worst = std::max(worst, std::abs(sdg::polar_stress(q, x)[1] - static_polar(spec, x)[1]) / pressure);
  }
  std::printf(
      "  best linear stress per triangle (P1 projection of the static state): wall hoop %.4f (max |error| / p)\n",
      worst);
  return worst;
}

void expect_static(const StaticLimit& obs, double wall_tolerance, double annulus_tolerance) {
  ASSERT_FALSE(obs.errors.empty());
  for (std::size_t i = 0; i < obs.errors.size(); ++i) {
    EXPECT_LT(obs.errors[i].wall_hoop, wall_tolerance) << "t = " << obs.times[i];
    EXPECT_LT(obs.errors[i].wall_radial, wall_tolerance) << "t = " << obs.times[i];
    EXPECT_LT(obs.errors[i].annulus, annulus_tolerance) << "t = " << obs.times[i];
  }
}

}  // namespace

// At p = 1 on the coarse mesh (25 mm wall elements, a = 0.1 m) the scheme's
// own static state misses the wall-vertex hoop stress by 8 %, while the best
// linear stress per triangle misses by 0.9 % (best_linear_wall_error): the
// error is the scheme's (docs/verification-sdg.md), it falls like h^2.3, and
// the 2 % target holds from the default mesh on (p = 1) and on the coarse mesh
// at p = 2. Here: the radial wall stress and the annuli within 2 %, and the
// state stays put from 100 to 1000 a/c_p (3.4 ms to 33.5 ms). And the error is
// not an incompatible self-equilibrated stress (the stationary modes of the
// velocity-stress form, the first suspect): removing every such field
// from the held state (sdg::CompatibilityProjection) takes a negligible part of
// its strain energy and leaves the wall error where it was
// (docs/formulation.md, "Compatibility projection").
TEST(WallStaticLimit, CoarseMeshOrder1StaysStaticTo1000Transits) {
  const StaticLimit obs = run_static_limit(0.025, 0.2, 1, true, {100, 1000});
  ASSERT_EQ(obs.errors.size(), 2u);
  for (const Errors& e : obs.errors) {
    EXPECT_LT(e.wall_radial, 0.02);
    EXPECT_LT(e.annulus, 0.02);
  }
  EXPECT_LT(obs.errors.back().wall_hoop, obs.errors.front().wall_hoop + 0.005);
  EXPECT_LT(obs.errors.back().annulus, obs.errors.front().annulus + 0.005);
  EXPECT_LT(obs.incompatible_energy, 1e-3 * obs.strain_energy);
  EXPECT_NEAR(obs.compatible.wall_hoop, obs.errors.back().wall_hoop, 0.005);
  // The quasi-static start's state (the P2 static stress moved to the nearest
  // stationary state of the scheme) is the held state to within 0.028 p at
  // every vertex (the P2 stress itself: 0.059 p), and has its wall error.
  EXPECT_LT(obs.held_minus_stationary, 0.04);
  EXPECT_NEAR(obs.stationary.wall_hoop, obs.errors.back().wall_hoop, 0.005);
}

// A perturbed coarse mesh (seed 1) has four wall vertices whose star is two
// triangles; on it the wall error rose from 0.070 p at 3.35 ms to 0.119 p at
// 13.4 ms and on (`tools/wall_drift mesh_seed=1 split_fans=0 ...`,
// docs/verification-sdg.md "Late creep"). With mesh.split_wall_fans (the
// default) it holds.
TEST(WallStaticLimit, PerturbedCoarseMeshOrder1StaysStaticTo1000Transits) {
  const StaticLimit obs = run_static_limit(0.025, 0.2, 1, true, {100, 1000}, 1);
  ASSERT_EQ(obs.errors.size(), 2u);
  for (const Errors& e : obs.errors) {
    EXPECT_LT(e.wall_radial, 0.02);
    EXPECT_LT(e.annulus, 0.02);
  }
  EXPECT_LT(obs.errors.back().wall_hoop, obs.errors.front().wall_hoop + 0.005);
}

// Held to 1000 a/c_p: before mesh.split_wall_fans the one two-triangle wall
// vertex of this mesh crept after about 25 ms, to 0.0239 p at 1000 a/c_p
// (docs/verification-sdg.md, "Late creep"); now 0.0132 / 0.0133 p. About 6
// core-minutes.
TEST(WallStaticLimit, CoarseMeshOrder2StaysStaticTo1000Transits) {
  const StaticLimit obs = run_static_limit(0.025, 0.2, 2, true, {100, 1000});
  expect_static(obs, 0.02, 0.02);
  EXPECT_LT(obs.held_minus_stationary, 0.04);  // 0.027 p (the P2 stress itself: 0.036 p)
}

// The default mesh within 2 % at p = 1, and the wall error falls at least like
// h^1.8 from the coarse mesh (a linear stress: h^2 at best).
TEST(WallStaticLimit, DefaultMeshOrder1IsStaticAt100TransitsAndConverges) {
  best_linear_wall_error(0.0125, 0.1);
  const StaticLimit fine = run_static_limit(0.0125, 0.1, 1, true, {100});
  expect_static(fine, 0.02, 0.02);
  best_linear_wall_error(0.025, 0.2);
  const StaticLimit coarse = run_static_limit(0.025, 0.2, 1, true, {100});
  ASSERT_FALSE(coarse.errors.empty());
  const double rate = std::log2(coarse.errors.back().wall_hoop / fine.errors.back().wall_hoop);
  std::printf("  wall hoop error rate from h_min = 25 mm to 12.5 mm: %.2f\n", rate);
  EXPECT_GT(rate, 1.8);
}

// The slowest test of the suite (about 4 minutes of one core), kept in CI: it is
// the p = 2 static limit on the default mesh.
TEST(WallStaticLimit, DefaultMeshOrder2IsStaticAt100Transits) {
  expect_static(run_static_limit(0.0125, 0.1, 2, true, {100}), 0.02, 0.02);
}

TEST(WallStaticLimit, ChordLoadedWallLeavesTheStaticState) {
  // The check can fail: the old treatment (-p n on every chord) is far off by 100 a/c_p.
  const StaticLimit obs = run_static_limit(0.025, 0.2, 1, false, {100});
  EXPECT_GT(obs.errors.back().wall_hoop, 0.2);
}
