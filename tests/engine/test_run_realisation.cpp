// One realisation end to end on a coarse mesh: reproducible bit for bit,
// independent of the thread count, and stopped by the wall-time limit.
#include <gtest/gtest.h>

#include <cmath>

#include "sdgfrac/engine/realisation.hpp"

using namespace sdgfrac;

namespace {

RealisationSpec tiny_spec() {
  RealisationSpec spec;
  spec.mesh.h_min = 0.05;
  spec.mesh.h_max = 0.3;
  spec.numerics.end_time = 40e-6;
  spec.loading.ramp_time = 10e-6;
  spec.seeds.strength = 42;
  return spec;
}

}  // namespace

TEST(RunRealisation, SameSpecGivesBitIdenticalMetrics) {
  const RealisationResult a = run_realisation(tiny_spec());
  const RealisationResult b = run_realisation(tiny_spec());
  const auto ma = named_metrics(a.metrics), mb = named_metrics(b.metrics);
  ASSERT_EQ(ma.size(), mb.size());
  for (std::size_t k = 0; k < ma.size(); ++k) {
    if (ma[k].first == "wall_time") continue;
    if (std::isnan(ma[k].second)) {
      EXPECT_TRUE(std::isnan(mb[k].second)) << ma[k].first;
    } else {
      EXPECT_EQ(ma[k].second, mb[k].second) << ma[k].first;
    }
  }
  EXPECT_EQ(a.cracks.edges, b.cracks.edges);
  EXPECT_EQ(a.vertex_strength, b.vertex_strength);
  EXPECT_GT(a.metrics.tents, 0);
  EXPECT_TRUE(std::isfinite(a.metrics.kinetic_energy));
  EXPECT_GT(a.metrics.input_work, 0.0) << "the pressurised wellbore does work on the rock";
}

TEST(RunRealisation, OneAndTwoThreadsGiveIdenticalResults) {
  RealisationSpec two = tiny_spec();
  two.numerics.threads = 2;
  const RealisationResult a = run_realisation(tiny_spec());
  const RealisationResult b = run_realisation(two);
  EXPECT_EQ(a.metrics.tents, b.metrics.tents);
  EXPECT_EQ(a.metrics.kinetic_energy, b.metrics.kinetic_energy);
  EXPECT_EQ(a.metrics.strain_energy, b.metrics.strain_energy);
  EXPECT_EQ(a.metrics.dissipated_energy, b.metrics.dissipated_energy);
  EXPECT_EQ(a.cracks.edges, b.cracks.edges);
  EXPECT_EQ(a.cracks.damage, b.cracks.damage);
  // The growth events, in their (time, edge) order, field by field.
  ASSERT_GT(a.growth_events.size(), 0u);
  ASSERT_EQ(a.growth_events.size(), b.growth_events.size());
  for (std::size_t k = 0; k < a.growth_events.size(); ++k) {
    const GrowthEvent &x = a.growth_events[k], &y = b.growth_events[k];
    EXPECT_EQ(x.edge, y.edge);
    EXPECT_EQ(x.vertex, y.vertex);
    EXPECT_EQ(x.time, y.time);
    EXPECT_EQ(x.crack_angle, y.crack_angle);
    EXPECT_EQ(x.misalignment, y.misalignment);
    EXPECT_EQ(x.effective_stress, y.effective_stress);
    EXPECT_EQ(x.at_tip, y.at_tip);
    EXPECT_EQ(x.from_vertex, y.from_vertex);
    EXPECT_EQ(x.tent, y.tent);
  }
  EXPECT_EQ(a.deferred_growth, b.deferred_growth);
}

// The result lists one growth event per new crack edge, sorted by (time,
// edge), each edge within nucleation.max_misalignment of its request.
TEST(RunRealisation, GrowthEventsListEveryNewCrackEdgeWithItsMisalignment) {
  const RealisationResult r = run_realisation(tiny_spec());
  std::size_t new_edges = 0;
  for (const auto& pair : r.cracks.edges) {
    const auto a = static_cast<std::size_t>(pair[0]);
    for (int k = r.mesh.vertex_edge_offset[a]; k < r.mesh.vertex_edge_offset[a + 1]; ++k) {
      const mesh::Edge& edge = r.mesh.edges[static_cast<std::size_t>(r.mesh.vertex_edges[static_cast<std::size_t>(k)])];
      if ((edge.vertices[0] == pair[1] || edge.vertices[1] == pair[1]) && edge.tag != mesh::EdgeTag::perforation)
        ++new_edges;
    }
  }
  EXPECT_EQ(r.growth_events.size(), new_edges);
  for (std::size_t k = 0; k < r.growth_events.size(); ++k) {
    const GrowthEvent& e = r.growth_events[k];
    EXPECT_GE(e.misalignment, 0.0);
    EXPECT_LE(e.misalignment, tiny_spec().nucleation.max_misalignment);
    EXPECT_GT(e.effective_stress, r.vertex_strength[static_cast<std::size_t>(e.vertex)]);
    if (k > 0) {
      const GrowthEvent& p = r.growth_events[k - 1];
      EXPECT_TRUE(p.time < e.time || (p.time == e.time && p.edge < e.edge));
    }
  }
}

TEST(RunRealisation, DifferentStrengthSeedsGiveDifferentStrengthFields) {
  RealisationSpec other = tiny_spec();
  other.seeds.strength = 43;
  other.numerics.end_time = 5e-6;
  RealisationSpec base = tiny_spec();
  base.numerics.end_time = 5e-6;
  EXPECT_NE(run_realisation(base).vertex_strength, run_realisation(other).vertex_strength);
}

TEST(RunRealisation, WallTimeLimitAbortsTheRun) {
  RealisationSpec spec = tiny_spec();
  spec.numerics.wall_time_limit = 1e-9;
  EXPECT_THROW(run_realisation(spec), RunAborted);
}
