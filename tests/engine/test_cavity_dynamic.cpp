// The engine's wellbore problem without perforations, fracture or in-situ
// stress (wellbore_run_setup, numerics.curved_wall) under a wall pressure
// ramped over t_r = 0.5 a/c_d, against the exact response of a pressurised
// circular cavity in an infinite medium (sdg/pressurised_cavity.hpp) over
// the first 10 a/c_d, before the outer boundary's reflections return
// (2 (1 m - a) / c_d = 18 a/c_d). Figures and the choice of the ramp:
// docs/verification-sdg.md, "Pressurised cavity: dynamic response".
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/engine/wellbore_boundary.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/front_fields.hpp"
#include "sdgfrac/sdg/kirsch.hpp"
#include "sdgfrac/sdg/pressurised_cavity.hpp"
#include "sdgfrac/statics/triangle_locator.hpp"

using namespace sdgfrac;
using namespace sdgfrac::sdg;

namespace {

struct MeshSize {
  double h_min, h_max;
};
constexpr MeshSize coarse{0.025, 0.2};
constexpr MeshSize default_mesh{0.0125, 0.1};

/// Largest errors / p over the flat fronts, each at the points the test compares.
struct CavityErrors {
  double wall_vertex_hoop = 0;  ///< any wall vertex, every flat front
  double wall_mean_hoop = 0;    ///< the mean over the wall vertices, every flat front
  double ring_stress = 0;       ///< sigma_rr, sigma_tt at r = 2a, 24 angles, fronts off the ramp front's passage
  double ring_front = 0;        ///< the same while the ramp front passes r = 2a (t in [a, a + t_r c_d + a/2] / c_d)
};

/// The triangle holding x and x's barycentric coordinates in it.
std::pair<int, Eigen::Vector3d> locate(const mesh::Mesh& m, const mesh::Point& x) {
  const statics::MeshLocation at = statics::TriangleLocator(m).locate(x);
  if (at.triangle < 0) {
    ADD_FAILURE() << "point outside the mesh";
    return {0, {1, 0, 0}};
  }
  return {at.triangle, at.barycentric};
}

struct CavityComparison : FlatFrontObserver {
  PressurisedCavity cavity;
  std::vector<mesh::Point> ring;
  std::vector<std::pair<int, Eigen::Vector3d>> ring_points;
  double front_passing_from = 0, front_passing_to = 0;
  CavityErrors errors;

  void flat_front(const ElastodynamicsRun& run, double t) override {
    const mesh::Mesh& m = run.mesh();
    const double a = cavity.radius, p = cavity.pressure;
    const CavityResponse wall = cavity_response(cavity, a, t), out = cavity_response(cavity, 2 * a, t);
    // Wall: vertex values, the star-area-weighted front polynomials at the vertex.
    const FrontFields fields = front_fields(m, run.front(), run.medium());
    double mean = 0;
    int n = 0;
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      if (!(m.vertex_tags[v] & mesh::vertex_wellbore_wall)) continue;
      State q = State::Zero();
      for (int i = 0; i < 3; ++i) q[i] = fields.vertex.stress[3 * v + i];
      const double hoop = polar_stress(q, m.vertices[v])[1];
      errors.wall_vertex_hoop = std::max(errors.wall_vertex_hoop, std::abs(hoop - wall.sigma_tt) / p);
      mean += hoop, ++n;
    }
    errors.wall_mean_hoop = std::max(errors.wall_mean_hoop, std::abs(mean / n - wall.sigma_tt) / p);
    // r = 2a: point values of the front polynomials.
    const bool passing = t >= front_passing_from && t <= front_passing_to;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Eigen::Vector3d polar = polar_stress(run.evaluate(ring_points[k].first, ring_points[k].second), ring[k]);
      const double e = std::max(std::abs(polar[0] - out.sigma_rr), std::abs(polar[1] - out.sigma_tt)) / p;
      double& slot = passing ? errors.ring_front : errors.ring_stress;
      slot = std::max(slot, e);
    }
  }
};

CavityErrors compare_with_exact_cavity(MeshSize size, int order, double pressure) {
  RealisationSpec spec;
  spec.geometry.perforation_count = 0;
  spec.mesh.h_min = size.h_min;
  spec.mesh.h_max = size.h_max;
  spec.in_situ.sigma_h = 0;
  spec.numerics.order = order;
  spec.numerics.threads = 1;
  spec.numerics.curved_wall = true;
  const double a = spec.geometry.wellbore_radius, c_d = spec.material.dilatational_speed(), unit = a / c_d;
  spec.loading.peak_pressure = pressure;
  spec.loading.ramp_time = 0.5 * unit;  // t_r
  const mesh::Mesh mesh = mesh::make_wellbore_mesh(spec.geometry, spec.mesh);

  CavityComparison obs;
  obs.cavity.medium = ElasticMedium::from(spec.material);
  obs.cavity.radius = a;
  obs.cavity.pressure = pressure;
  obs.cavity.load = WallLoad::ramp;
  obs.cavity.ramp_time = spec.loading.ramp_time;
  obs.front_passing_from = unit;  // the ramp front reaches 2a at a / c_d, has passed at (a + t_r c_d) / c_d
  obs.front_passing_to = unit + spec.loading.ramp_time + 0.5 * unit;
  for (int k = 0; k < 24; ++k) {
    const double theta = (k + 0.5) * 2 * M_PI / 24;
    obs.ring.emplace_back(2 * a * std::cos(theta), 2 * a * std::sin(theta));
    obs.ring_points.push_back(locate(mesh, obs.ring.back()));
  }
  std::vector<double> flats;
  for (int k = 1; k < 20; ++k) flats.push_back(0.5 * k * unit);
  ElastodynamicsRun run(wellbore_run_setup(spec, mesh));
  run.run(10 * unit, flats, &obs);
  std::printf(
      "[ cavity   ] h_min %g, p = %d: largest error / P over 0.5..10 a/c_d: wall vertex hoop %.4f, wall mean hoop "
      "%.4f, "
      "r = 2a %.4f (%.4f while the ramp front passes)\n",
      size.h_min, order, obs.errors.wall_vertex_hoop, obs.errors.wall_mean_hoop, obs.errors.ring_stress,
      obs.errors.ring_front);
  return obs.errors;
}

}  // namespace

// p = 2 reaches the 2 % on both meshes: every wall vertex's hoop
// stress, and sigma_rr, sigma_tt at r = 2a once the ramp front has passed
// (while it passes, the front's kink is smeared over a cell: printed, not
// checked). P = 1 MPa and P = 2 MPa give the same relative errors (linear
// problem), so the pressure varies across the tests.
TEST(DynamicCavity, Order2CoarseMeshWallHoopStressWithinTwoPercentOfTheExactRampResponse) {
  const CavityErrors e = compare_with_exact_cavity(coarse, 2, 1e6);
  EXPECT_LT(e.wall_vertex_hoop, 0.02);
  EXPECT_LT(e.wall_mean_hoop, 0.02);
  EXPECT_LT(e.ring_stress, 0.02);
}

TEST(DynamicCavity, Order2DefaultMeshWallHoopStressWithinTwoPercentOfTheExactRampResponse) {
  const CavityErrors e = compare_with_exact_cavity(default_mesh, 2, 2e6);
  EXPECT_LT(e.wall_vertex_hoop, 0.02);
  EXPECT_LT(e.wall_mean_hoop, 0.02);
  EXPECT_LT(e.ring_stress, 0.02);
}

// p = 1 misses 2 % at single wall vertices (measured: 9.4 % coarse, 2.5 %
// default; the mean over the wall and r = 2a are within 2 % on the default
// mesh): the vertex error grows in time and falls as h^2 (a second-order
// phase error of P1, not a wrong stationary state; docs/verification-sdg.md).
// Checked: the measured bounds, and the h^2 fall from the coarse to the
// default mesh (h_min halved).
TEST(DynamicCavity, Order1WallVertexErrorFallsAsHSquaredAndTheWallMeanIsWithinTwoPercent) {
  const CavityErrors c = compare_with_exact_cavity(coarse, 1, 1e6);
  const CavityErrors d = compare_with_exact_cavity(default_mesh, 1, 2e6);
  EXPECT_LT(d.wall_vertex_hoop, 0.03);
  EXPECT_LT(d.wall_mean_hoop, 0.02);
  EXPECT_LT(d.ring_stress, 0.02);
  EXPECT_LT(c.wall_vertex_hoop, 0.11);
  EXPECT_LT(c.ring_stress, 0.025);
  EXPECT_GT(c.wall_vertex_hoop / d.wall_vertex_hoop, 3.0);
}
