// A realisation on an h-adaptive mesh (adaptive_realisation.hpp): on a
// crack-free ramp it tracks the run on the default mesh; with cracks, every
// crack edge is a default-mesh edge, the energy balance closes with the
// transfers' share, and the result does not depend on the thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "crack_free_ramp.hpp"
#include "sdgfrac/engine/realisation.hpp"

using namespace sdgfrac;

namespace {

/// A crack-free ramp on a moderately fine mesh that the adaptive mesh coarsens.
RealisationSpec crack_free_ramp() { return test_specs::crack_free_ramp(0.025, 0.2, 3e-3); }

/// A fast Weibull realisation that grows cracks within its first half millisecond.
RealisationSpec cracking() {
  RealisationSpec spec;
  spec.mesh.h_min = 0.025;
  spec.mesh.h_max = 0.2;
  spec.loading.ramp_time = 0.2e-3;
  spec.numerics.end_time = 0.5e-3;
  spec.numerics.adaptive_mesh = true;
  spec.numerics.adaptive_interval = 0.05e-3;
  spec.seeds.strength = 7;
  return spec;
}

}  // namespace

TEST(AdaptiveRealisation, CrackFreeRampTracksTheDefaultMeshRunWithFewerTetrahedra) {
  // The same ramp on the default mesh is the independent answer at 3 ms:
  // vertex stresses of the end snapshot (both on the default mesh) within
  // 0.5 % rms and 2 % at the worst vertex of the fine region (the tips'
  // circle; the perforation tips' singular stress included) of the change
  // since t = 0, energies and input work within 2 %.
  RealisationSpec spec = crack_free_ramp();
  const RealisationResult full = run_realisation(spec);
  spec.numerics.adaptive_mesh = true;
  const RealisationResult adaptive = run_realisation(spec);
  EXPECT_EQ(adaptive.metrics.remeshes, 0);
  EXPECT_EQ(adaptive.metrics.redone_segments, 0);
  EXPECT_LT(adaptive.metrics.tetrahedra, 0.85 * full.metrics.tetrahedra);
  EXPECT_DOUBLE_EQ(adaptive.metrics.simulated_time, full.metrics.simulated_time);
  EXPECT_NEAR(adaptive.metrics.strain_energy, full.metrics.strain_energy, 0.02 * std::abs(full.metrics.strain_energy));
  EXPECT_NEAR(adaptive.metrics.input_work, full.metrics.input_work, 0.02 * std::abs(full.metrics.input_work));

  ASSERT_EQ(adaptive.field_snapshots.size(), full.field_snapshots.size());
  const sdg::PointFields& f = full.field_snapshots.back().fields.vertex;
  const sdg::PointFields& a = adaptive.field_snapshots.back().fields.vertex;
  const sdg::PointFields& f0 = full.field_snapshots.front().fields.vertex;
  ASSERT_EQ(a.stress.size(), f.stress.size());
  double change = 0, worst = 0, square = 0;
  std::size_t n = 0;
  for (std::size_t v = 0; v < full.mesh.vertex_count(); ++v) {
    if (full.mesh.vertices[v].norm() > 0.2 + 1e-9) continue;  // the fine region
    for (int k = 0; k < 3; ++k) {
      const std::size_t i = 3 * v + static_cast<std::size_t>(k);
      change = std::max(change, std::abs(f.stress[i] - f0.stress[i]));
      worst = std::max(worst, std::abs(a.stress[i] - f.stress[i]));
      square += (a.stress[i] - f.stress[i]) * (a.stress[i] - f.stress[i]);
      ++n;
    }
  }
  const double rms = std::sqrt(square / static_cast<double>(n));
  std::printf("  largest change %.3f MPa; adaptive - default: rms %.4f MPa, worst %.4f MPa; tetrahedra %lld / %lld\n",
              change / 1e6, rms / 1e6, worst / 1e6, static_cast<long long>(adaptive.metrics.tetrahedra),
              static_cast<long long>(full.metrics.tetrahedra));
  EXPECT_LT(rms, 0.005 * change);
  EXPECT_LT(worst, 0.02 * change);
}

TEST(AdaptiveRealisation, EveryCrackEdgeIsADefaultMeshEdgeAndTheBalanceCloses) {
  const RealisationResult r = run_realisation(cracking());
  ASSERT_GT(r.growth_events.size(), 3u);
  EXPECT_GE(r.metrics.remeshes, 1);
  // The default mesh's edges, as vertex pairs: an independent list.
  std::set<std::pair<int, int>> edges;
  for (const auto& tri : r.mesh.triangles)
    for (int i = 0; i < 3; ++i)
      edges.insert(std::minmax(tri[static_cast<std::size_t>(i)], tri[static_cast<std::size_t>((i + 1) % 3)]));
  for (const auto& e : r.cracks.edges) EXPECT_TRUE(edges.count(std::minmax(e[0], e[1]))) << e[0] << " " << e[1];
  for (const GrowthEvent& g : r.growth_events) {
    ASSERT_GE(g.edge, 0);
    ASSERT_LT(static_cast<std::size_t>(g.edge), r.mesh.edge_count());
    const auto& v = r.mesh.edges[static_cast<std::size_t>(g.edge)].vertices;
    EXPECT_TRUE(v[0] == g.vertex || v[1] == g.vertex) << "the event's edge is not at its vertex";
  }
  // The transfers take a little energy (an L2 projection never adds any);
  // with it the balance closes about as well as on the default mesh.
  EXPECT_LE(r.metrics.remesh_energy, 0.0);
  RealisationSpec fixed = cracking();
  fixed.numerics.adaptive_mesh = false;
  const RealisationResult full = run_realisation(fixed);
  std::printf(
      "  %zu growth events, %d remeshes, %d redone; balance error %.4f (default mesh %.4f); remesh energy %.3g J/m\n",
      r.growth_events.size(), r.metrics.remeshes, r.metrics.redone_segments, r.metrics.energy_balance_error,
      full.metrics.energy_balance_error, r.metrics.remesh_energy);
  EXPECT_LT(r.metrics.energy_balance_error, full.metrics.energy_balance_error + 0.02);
}

TEST(AdaptiveRealisation, OneAndTwoThreadsGiveIdenticalResults) {
  RealisationSpec two = cracking();
  two.numerics.threads = 2;
  const RealisationResult a = run_realisation(cracking());
  const RealisationResult b = run_realisation(two);
  EXPECT_EQ(a.metrics.tents, b.metrics.tents);
  EXPECT_EQ(a.metrics.remeshes, b.metrics.remeshes);
  EXPECT_EQ(a.metrics.strain_energy, b.metrics.strain_energy);
  EXPECT_EQ(a.metrics.dissipated_energy, b.metrics.dissipated_energy);
  EXPECT_EQ(a.cracks.edges, b.cracks.edges);
  ASSERT_EQ(a.growth_events.size(), b.growth_events.size());
  for (std::size_t k = 0; k < a.growth_events.size(); ++k) {
    EXPECT_EQ(a.growth_events[k].edge, b.growth_events[k].edge);
    EXPECT_EQ(a.growth_events[k].time, b.growth_events[k].time);
  }
}
