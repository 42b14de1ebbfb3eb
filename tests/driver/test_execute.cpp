// Failure capture around one realisation: the cancel observer, the engine's
// wall-time limit, and which result values make a realisation failed
// (docs/design.md, "Campaigns and store", issue 5).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "sdgfrac/campaign/execute.hpp"

using namespace sdgfrac;
using namespace sdgfrac::campaign;

TEST(CancelObserver, StopsTheRunOnlyWhenCancelled) {
  std::atomic<bool> cancel{false};
  CancelObserver o(&cancel);
  EXPECT_TRUE(o.keep_going());
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_TRUE(o.keep_going());
  EXPECT_GE(o.elapsed(), 0.02);
  cancel = true;
  EXPECT_FALSE(o.keep_going());
  EXPECT_TRUE(CancelObserver(nullptr).keep_going());
}

TEST(ExecuteRealisation, TheEnginesWallTimeLimitFailsTheRealisation) {
  // The limit is enforced once, by run_realisation (it polls while meshing):
  // a 1 ns limit fails the realisation with the engine's reason inside.
  RealisationPlan plan;
  plan.id = 3;
  plan.spec.mesh.h_min = 0.075;
  plan.spec.mesh.h_max = 0.4;
  plan.spec.numerics.end_time = 1e-6;
  plan.spec.numerics.wall_time_limit = 1e-9;
  const auto o = execute_realisation(plan, BulkPolicy::none, "test", 0);
  EXPECT_FALSE(o.ok);
  EXPECT_NE(o.failure_reason.find("wall-time limit of 1e-09 s exceeded (wall-time limit of"), std::string::npos)
      << o.failure_reason;
  EXPECT_NE(o.failure_reason.find("reached while meshing"), std::string::npos) << o.failure_reason;
  // Without the limit the same plan is done.
  plan.spec.numerics.wall_time_limit = 0;
  EXPECT_TRUE(execute_realisation(plan, BulkPolicy::none, "test", 0).ok);
}

TEST(ResultDefect, NaNMetricsMeanNotComputedAndAreNoFailure) {
  RealisationResult r;
  r.metrics.breakdown_pressure = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(result_defect(r), "");
}

TEST(ResultDefect, InfiniteMetricOrNaNInTheFieldsIsAFailure) {
  RealisationResult a;
  a.metrics.fracture_length = std::numeric_limits<double>::infinity();
  EXPECT_NE(result_defect(a).find("fracture_length"), std::string::npos);
  RealisationResult b;
  b.vertex_strength = {1e6, std::nan(""), 2e6};
  EXPECT_NE(result_defect(b).find("/strength at 1"), std::string::npos);
  RealisationResult c;
  c.cracks.damage = {0.5};
  c.cracks.opening = {std::numeric_limits<double>::infinity()};
  EXPECT_NE(result_defect(c).find("/cracks/opening"), std::string::npos);
  RealisationResult d;
  d.energy_history.push_back({1e-6, std::nan(""), 0, 0, 0});
  EXPECT_NE(result_defect(d).find("/energy"), std::string::npos);
}
