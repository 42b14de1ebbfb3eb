// Failure capture around one realisation: the wall-clock observer, and which
// result values make a realisation failed (docs/design.md, "Campaigns and store", issue 5).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "sdgfrac/campaign/execute.hpp"

using namespace sdgfrac;
using namespace sdgfrac::campaign;

TEST(WallClockObserver, StopsTheRunOnceTheLimitHasPassed) {
  WallClockObserver o(0.02, nullptr);
  EXPECT_TRUE(o.keep_going());
  std::this_thread::sleep_for(std::chrono::milliseconds(40));
  EXPECT_FALSE(o.keep_going());
  EXPECT_TRUE(o.limit_reached());
  EXPECT_GE(o.elapsed(), 0.04);
}

TEST(WallClockObserver, ZeroLimitNeverStopsButCancellationDoes) {
  std::atomic<bool> cancel{false};
  WallClockObserver o(0.0, &cancel);
  EXPECT_TRUE(o.keep_going());
  cancel = true;
  EXPECT_FALSE(o.keep_going());
  EXPECT_FALSE(o.limit_reached());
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
