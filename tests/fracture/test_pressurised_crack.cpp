// A pressurised straight crack through the tent kernel (issue 4's
// verification): the pressure's work on the opening (fluid work, energy.hpp)
// must reappear as kinetic + strain energy, and under a slow ramp the crack
// must open to Sneddon's static profile: max opening 4 p a (1 - nu^2) / E for
// half-length a, plane strain.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "sdgfrac/fracture/crack_edge_model.hpp"
#include "sdgfrac/fracture/crack_interface.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"

using namespace sdgfrac;
using namespace sdgfrac::fracture;
using sdg::Loading;
using sdg::Material;

namespace {

// A square [-L/2, L/2]^2, n x n cells, with the crack |x| <= a on y = 0
// tagged as a perforation (fully debonded, pressurised faces).
struct CrackedSquare {
  mesh::Mesh mesh;
  std::vector<int> crack;
  CrackedSquare(double L, int n, double a) {
    mesh = mesh::structured_rectangle(-L / 2, -L / 2, L, L, n, n);
    std::vector<mesh::TaggedEdge> tagged;
    for (const auto& e : mesh.edges) {
      const auto& p = mesh.vertices[e.vertices[0]];
      const auto& q = mesh.vertices[e.vertices[1]];
      if (std::abs(p.y()) < 1e-12 && std::abs(q.y()) < 1e-12 && std::abs(p.x()) <= a + 1e-12 &&
          std::abs(q.x()) <= a + 1e-12)
        tagged.push_back({e.vertices[0], e.vertices[1], mesh::EdgeTag::perforation, 0});
    }
    mesh::build_topology(mesh, tagged);
    for (std::size_t e = 0; e < mesh.edge_count(); ++e)
      if (mesh.edges[e].tag == mesh::EdgeTag::perforation) crack.push_back(static_cast<int>(e));
  }
};

struct CrackRun {
  double fluid_work, dissipated, kinetic, strain, boundary_work, max_opening;
};

CrackRun run_crack(const CrackedSquare& geo, const Loading& loading, double end_time) {
  Material material;
  CrackInterface cracks(geo.mesh, DamageModel{}, loading, std::vector<double>(geo.mesh.vertex_count(), 3e6));
  CrackEdgeModel model(cracks.state());
  sdg::RunSetup setup;
  setup.mesh = &geo.mesh;
  setup.material = material;
  setup.boundary.outer = sdg::BoundaryCondition::absorbing({});  // exterior at rest
  setup.edge_model = &model;
  sdg::ElastodynamicsRun run(setup);
  run.run(end_time);
  const auto e = run.energy();
  CrackRun r{
      cracks.state().fluid_work(), cracks.state().dissipated_energy(), e.kinetic, e.strain, run.boundary_work(), 0.0};
  for (int edge : geo.crack)
    for (const auto& p : cracks.state().points(edge)) r.max_opening = std::max(r.max_opening, p.jump[0]);
  return r;
}

}  // namespace

TEST(PressurisedCrack, FluidWorkOnTheOpeningBecomesKineticPlusStrainEnergy) {
  Loading loading;
  loading.peak_pressure = 1e6;
  loading.ramp_time = 20e-6;
  const double end = 100e-6;
  double residual[2];
  CrackRun r{};
  for (int level = 0; level < 2; ++level) {
    const CrackedSquare geo(1.0, 16 << level, 0.25);
    ASSERT_EQ(geo.crack.size(), 8u << level);
    r = run_crack(geo, loading, end);
    residual[level] = (r.fluid_work + r.boundary_work - r.kinetic - r.strain - r.dissipated) / r.fluid_work;
    std::printf(
        "%dx%d: fluid work %.5e J/m, boundary work %.3e, K + U %.5e, dissipated %.3e; (W - K - U - D)/W = %.4f\n",
        16 << level, 16 << level, r.fluid_work, r.boundary_work, r.kinetic + r.strain, r.dissipated, residual[level]);
  }
  const double stored = r.kinetic + r.strain;
  EXPECT_LT(residual[1], 0.75 * residual[0]);           // the imbalance is discretisation error: it falls with h
  EXPECT_GT(r.fluid_work, 0.0);                         // the pressure works on an opening crack
  EXPECT_NEAR(r.dissipated, 0.0, 1e-9 * r.fluid_work);  // D = 1, s* = S
  // Upwind SDG dissipates a little numerically: stored energy within 5 % below the work.
  EXPECT_LE(stored, 1.001 * (r.fluid_work + r.boundary_work));
  EXPECT_GT(stored, 0.95 * (r.fluid_work + r.boundary_work));
}

TEST(PressurisedCrack, SlowRampOpensToSneddonsStaticProfile) {
  // Crack of half-length a = 0.1 m in a 1 m square (40 x 40, h = a / 4),
  // p ramped to 1 MPa over 0.6 ms (18 times the time c_d needs for a), held
  // to 0.9 ms; the far boundary absorbs what the ramp radiates. The finite
  // square (crack 1/5 of its side) is more compliant than Sneddon's infinite
  // plate by a few per cent.
  const double a = 0.1, p = 1e6;
  const CrackedSquare geo(1.0, 40, a);
  ASSERT_EQ(geo.crack.size(), 8u);
  Loading loading;
  loading.peak_pressure = p;
  loading.ramp_time = 0.6e-3;
  const auto t0 = std::chrono::steady_clock::now();
  Material material;
  CrackInterface cracks(geo.mesh, DamageModel{}, loading, std::vector<double>(geo.mesh.vertex_count(), 3e6));
  CrackEdgeModel model(cracks.state());
  sdg::RunSetup setup;
  setup.mesh = &geo.mesh;
  setup.material = material;
  setup.boundary.outer = sdg::BoundaryCondition::absorbing({});
  setup.edge_model = &model;
  sdg::ElastodynamicsRun run(setup);
  run.run(0.9e-3);
  const double nu = material.poisson_ratio, E = material.youngs_modulus;
  const double w_max = 4 * p * a * (1 - nu * nu) / E;  // Sneddon, plane strain
  double worst = 0;
  for (int edge : geo.crack) {
    const EdgeFrame f = edge_frame(geo.mesh, edge);
    const auto& pts = cracks.state().points(edge);
    for (std::size_t q = 0; q < pts.size(); ++q) {
      const double x = (f.origin + cracks.state().quadrature().points[q] * f.length * f.tangent).x();
      const double sneddon = w_max * std::sqrt(std::max(0.0, 1 - x * x / (a * a)));
      const double opening = pts[q].jump[0];  // delta^1 = (u- - u+) . n > 0: open, either orientation
      if (std::abs(x) < 0.75 * a) worst = std::max(worst, std::abs(opening - sneddon) / w_max);
      if (x > 0) std::printf("  x = %+.4f  opening %.4e  Sneddon %.4e\n", x, opening, sneddon);
    }
  }
  std::printf("Sneddon max opening %.4e m; worst |error| / w_max on |x| < 0.75 a: %.3f; %.1f s\n", w_max, worst,
              std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  EXPECT_LT(worst, 0.10);
}
