// A single tent built by hand (a vertex star of a structured mesh, flat
// neighbours at t = 0): the DG solve reproduces exact polynomial solutions
// of degree <= p to round-off, interior and at an absorbing boundary.
#include <gtest/gtest.h>

#include <cmath>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/plane_wave.hpp"
#include "sdgfrac/sdg/tent_solver.hpp"

using namespace sdgfrac::sdg;
using sdgfrac::mesh::Mesh;

namespace {

Tent star_tent(const Mesh& mesh, int v, double height) {
  Tent tent;
  tent.vertex = v;
  tent.t_bottom = 0;
  tent.t_top = height;
  for (int i = mesh.vertex_neighbour_offset[v]; i < mesh.vertex_neighbour_offset[v + 1]; ++i) {
    tent.neighbours.push_back(mesh.vertex_neighbours[i]);
    tent.neighbour_times.push_back(0.0);
  }
  for (int i = mesh.vertex_triangle_offset[v]; i < mesh.vertex_triangle_offset[v + 1]; ++i)
    tent.triangles.push_back(mesh.vertex_triangles[i]);
  for (int i = mesh.vertex_edge_offset[v]; i < mesh.vertex_edge_offset[v + 1]; ++i)
    tent.edges.push_back(mesh.vertex_edges[i]);
  return tent;
}

/// Max over the tent's top faces of |q_h - q_exact| at the vertices, relative to |q_exact|.
double top_error(const Mesh& mesh, const FrontSolution& front, const Tent& tent, const PlaneWave& wave) {
  double err = 0, scale = 0;
  for (int t : tent.triangles) {
    const auto& tri = mesh.triangles[t];
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d l = Eigen::Vector3d::Zero();
      l[i] = 1;
      const double time = tri[i] == tent.vertex ? tent.t_top : 0.0;
      const State exact = wave(mesh.vertices[tri[i]], time);
      err = std::max(err, (front.evaluate(t, l) - exact).cwiseAbs().maxCoeff());
      scale = std::max(scale, exact.cwiseAbs().maxCoeff());
    }
  }
  return err / scale;
}

void check_polynomial_wave(int order, WaveType type, bool boundary_vertex) {
  sdgfrac::sdg::Material material;
  const ElasticMedium medium = ElasticMedium::from(material);
  // Degree-p profile: w(xi) = a + b xi + c xi^2 (c = 0 for p = 1).
  const double c2 = order >= 2 ? 3e-4 : 0.0;
  PlaneWave wave{medium, type, 0.3, [c2](double xi) { return 1e-5 + 2e-4 * xi + c2 * xi * xi; }};
  const Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 4, 4);
  const int v = boundary_vertex ? 2 : 12;  // on the bottom side, or interior
  ASSERT_EQ((mesh.vertex_tags[v] & sdgfrac::mesh::vertex_outer_boundary) != 0, boundary_vertex);
  BoundaryConditions bc;
  bc.outer = BoundaryCondition::absorbing(wave);
  TentSolverSetup setup;
  setup.mesh = &mesh;
  setup.medium = medium;
  setup.boundary = &bc;
  auto solver = make_tent_solver(order, setup);
  FrontSolution front(order, mesh.triangle_count());
  front.project(mesh, [&](const sdgfrac::mesh::Point& x) { return wave(x, 0.0); });
  const double h = 0.25;
  const Tent tent = star_tent(mesh, v, 0.9 * h / (2 * medium.dilatational_speed()));
  solver->solve(tent, front, nullptr);
  EXPECT_LT(top_error(mesh, front, tent, wave), 1e-9) << "order " << order;
}

}  // namespace

TEST(SingleTent, ReproducesLinearPlaneWavesExactlyAtAnInteriorVertex) {
  check_polynomial_wave(1, WaveType::pressure, false);
  check_polynomial_wave(1, WaveType::shear, false);
}

TEST(SingleTent, ReproducesQuadraticPlaneWavesExactlyWithOrderTwo) {
  check_polynomial_wave(2, WaveType::pressure, false);
  check_polynomial_wave(2, WaveType::shear, false);
  check_polynomial_wave(3, WaveType::pressure, false);
}

TEST(SingleTent, ReproducesPlaneWavesAtAnAbsorbingBoundaryWithExactExteriorState) {
  check_polynomial_wave(1, WaveType::pressure, true);
  check_polynomial_wave(2, WaveType::shear, true);
}

TEST(SingleTent, QuadraticWaveIsNotReproducedByOrderOne) {
  // The checks above can fail: a degree-1 basis cannot hold a quadratic wave.
  sdgfrac::sdg::Material material;
  const ElasticMedium medium = ElasticMedium::from(material);
  PlaneWave wave{medium, WaveType::pressure, 0.3, [](double xi) { return 1e-5 + 2e-4 * xi + 3e-3 * xi * xi; }};
  const Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 4, 4);
  BoundaryConditions bc;
  TentSolverSetup setup;
  setup.mesh = &mesh;
  setup.medium = medium;
  setup.boundary = &bc;
  auto solver = make_tent_solver(1, setup);
  FrontSolution front(1, mesh.triangle_count());
  front.project(mesh, [&](const sdgfrac::mesh::Point& x) { return wave(x, 0.0); });
  const Tent tent = star_tent(mesh, 12, 0.9 * 0.25 / (2 * medium.dilatational_speed()));
  solver->solve(tent, front, nullptr);
  EXPECT_GT(top_error(mesh, front, tent, wave), 1e-4);
}
