// Longest work first (campaign/work_estimate.hpp): the cost estimate grows
// with what makes a run dear, the stop rules shorten the expected simulated
// time, and the order puts the dearest design point first.
#include <gtest/gtest.h>

#include "sdgfrac/campaign/campaign_spec.hpp"
#include "sdgfrac/campaign/design.hpp"
#include "sdgfrac/campaign/work_estimate.hpp"

using namespace sdgfrac;
using namespace sdgfrac::campaign;

TEST(WorkEstimate, ExpectedSimulatedTimeIsTheEndTimeCutByTheStopRules) {
  RealisationSpec s;
  s.numerics.end_time = 0.12;
  s.loading.ramp_time = 0.1;
  EXPECT_DOUBLE_EQ(expected_simulated_time(s), 0.12);
  s.numerics.stop_after_breakdown = 0.002;
  EXPECT_DOUBLE_EQ(expected_simulated_time(s), 0.102);
  s.numerics.stop_when_quiet = 0.001;
  EXPECT_DOUBLE_EQ(expected_simulated_time(s), 0.101);
}

TEST(WorkEstimate, CostIsTrianglesTimesLayersTimesBasisSize) {
  RealisationSpec s;
  const double base = estimated_cost(s);
  const double layers = s.numerics.end_time * s.material.dilatational_speed() / s.mesh.h_min;
  EXPECT_NEAR(base, mesh::estimated_triangle_count(s.geometry, s.mesh) * layers * 4, 1e-9 * base);  // p = 1: 2*3*4/6
  RealisationSpec longer = s;
  longer.numerics.end_time *= 2;
  EXPECT_NEAR(estimated_cost(longer), 2 * base, 1e-9 * base);
  RealisationSpec p2 = s;
  p2.numerics.order = 2;
  EXPECT_NEAR(estimated_cost(p2), base * 10.0 / 4.0, 1e-9 * base);  // 3*4*5/6 = 10 basis functions
  RealisationSpec finer = s;
  finer.mesh.h_min /= 2;
  EXPECT_GT(estimated_cost(finer), 2 * base);  // more triangles and more layers
}

TEST(WorkEstimate, LongestFirstOrdersByDesignPointCostThenId) {
  const std::vector<Job> jobs = {{1, 0, 0}, {2, 0, 1}, {3, 1, 0}, {4, 1, 1}, {5, 2, 0}, {6, 2, 1}};
  const auto order = longest_first(jobs, {1.0, 3.0, 1.0});
  std::vector<std::int64_t> ids;
  for (const auto& j : order) ids.push_back(j.id);
  EXPECT_EQ(ids, (std::vector<std::int64_t>{3, 4, 1, 2, 5, 6}));
}

TEST(WorkEstimate, TheSlowRampsOfALinkedFactorComeFirst) {
  const auto spec = parse_campaign_spec(R"(
[campaign]
master_seed = 1
realisations_per_point = 2
[linked.ramp]
"loading.ramp_time" = ["10us", "100ms", "1ms"]
"numerics.end_time" = ["800us", "120ms", "1.1ms"]
"numerics.stop_after_breakdown" = ["0s", "2ms", "0s"]
)",
                                        "t.toml");
  const auto points = design_points(spec);
  const auto costs = design_point_costs(spec, points);
  ASSERT_EQ(costs.size(), 3u);
  // 100 ms ramp: 102 ms simulated > 1.1 ms > 0.8 ms.
  EXPECT_GT(costs[1], costs[2]);
  EXPECT_GT(costs[2], costs[0]);
  std::vector<Job> jobs;
  for (int d = 0; d < 3; ++d)
    for (int r = 0; r < 2; ++r) jobs.push_back({realisation_id(spec, d, r), d, r});
  EXPECT_EQ(longest_first(jobs, costs).front().design_point_id, 1);
}
