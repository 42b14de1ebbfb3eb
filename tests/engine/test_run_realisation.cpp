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
