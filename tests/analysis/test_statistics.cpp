// Statistics of campaign reports against independent values: published
// interval tables, closed forms, binomial tail probabilities and GSL.
#include "sdgfrac/analysis/statistics.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

namespace sa = sdgfrac::analysis;

namespace {

double round_to(double x, int decimals) {
  const double scale = std::pow(10.0, decimals);
  return std::round(x * scale) / scale;
}

}  // namespace

TEST(Wilson, ThreeOfFiftyIsTwoPointOneToSixteenPointTwoPercent) {
  const auto ci = sa::wilson_interval(3, 50);
  EXPECT_DOUBLE_EQ(round_to(ci.lower, 3), 0.021);
  EXPECT_DOUBLE_EQ(round_to(ci.upper, 3), 0.162);
}

TEST(Wilson, ZeroOfHundredIsZeroToThreePointSevenPercent) {
  const auto ci = sa::wilson_interval(0, 100);
  EXPECT_EQ(ci.lower, 0.0);
  EXPECT_DOUBLE_EQ(round_to(ci.upper, 3), 0.037);
  // Closed form at k = 0: upper = z^2 / (n + z^2).
  const double z = 1.959963984540054;
  EXPECT_NEAR(ci.upper, z * z / (100 + z * z), 1e-12);
}

TEST(Wilson, MatchesNewcombe1998TableOne) {
  // Newcombe, Stat. Med. 17 (1998) 857, Table I, method 3 (score interval).
  struct Case {
    int k, n;
    double lo, hi;
  };
  for (const Case c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605}, Case{0, 20, 0.0, 0.1611},
                       Case{1, 29, 0.0061, 0.1718}}) {
    const auto ci = sa::wilson_interval(c.k, c.n);
    EXPECT_NEAR(ci.lower, c.lo, 6e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(ci.upper, c.hi, 6e-5) << c.k << "/" << c.n;
  }
}

TEST(Wilson, AllSuccessesMirrorNoSuccesses) {
  const auto none = sa::wilson_interval(0, 37, 0.9);
  const auto all = sa::wilson_interval(37, 37, 0.9);
  EXPECT_NEAR(all.lower, 1.0 - none.upper, 1e-14);
  EXPECT_EQ(all.upper, 1.0);
}

TEST(Wilson, WiderAtHigherConfidenceAndNoTrialsGivesUnitInterval) {
  EXPECT_GT(sa::wilson_interval(7, 40, 0.99).half_width(), sa::wilson_interval(7, 40, 0.95).half_width());
  const auto empty = sa::wilson_interval(0, 0);
  EXPECT_EQ(empty.lower, 0.0);
  EXPECT_EQ(empty.upper, 1.0);
}

TEST(ClopperPearson, ThreeOfFiftyMatchesPublishedBetaQuantiles) {
  const auto ci = sa::clopper_pearson_interval(3, 50);
  EXPECT_NEAR(ci.lower, 0.0125, 5e-5);
  EXPECT_NEAR(ci.upper, 0.1655, 5e-5);
}

TEST(ClopperPearson, MatchesNewcombe1998TableOne) {
  // Newcombe (1998), Table I, method 5 (exact).
  struct Case {
    int k, n;
    double lo, hi;
  };
  for (const Case c : {Case{81, 263, 0.2527, 0.3676}, Case{15, 148, 0.0578, 0.1617}, Case{0, 20, 0.0, 0.1684},
                       Case{1, 29, 0.0009, 0.1776}}) {
    const auto ci = sa::clopper_pearson_interval(c.k, c.n);
    EXPECT_NEAR(ci.lower, c.lo, 6e-5) << c.k << "/" << c.n;
    EXPECT_NEAR(ci.upper, c.hi, 6e-5) << c.k << "/" << c.n;
  }
}

TEST(ClopperPearson, BoundsAreWhereTheBinomialTailsEqualHalfAlpha) {
  // Definition of the exact interval: P(X >= k | p_lo) = alpha/2 = P(X <= k | p_hi).
  const double alpha = 0.1;
  for (const auto& [k, n] : {std::pair{3, 50}, std::pair{17, 40}, std::pair{1, 9}, std::pair{99, 100}}) {
    const auto ci = sa::clopper_pearson_interval(k, n, 1.0 - alpha);
    EXPECT_NEAR(gsl_cdf_binomial_Q(k - 1, ci.lower, n), alpha / 2, 1e-9) << k << "/" << n;
    EXPECT_NEAR(gsl_cdf_binomial_P(k, ci.upper, n), alpha / 2, 1e-9) << k << "/" << n;
  }
}

TEST(ClopperPearson, NoSuccessesHasClosedFormUpperBound) {
  // P(X = 0 | p) = (1 - p)^n = alpha / 2.
  for (int n : {1, 5, 30, 400}) {
    const auto ci = sa::clopper_pearson_interval(0, n);
    EXPECT_EQ(ci.lower, 0.0);
    EXPECT_NEAR(ci.upper, 1.0 - std::pow(0.025, 1.0 / n), 1e-12);
  }
}

TEST(ClopperPearson, ContainsTheWilsonIntervalForModerateCounts) {
  // The exact interval is conservative: wider than the score interval here.
  for (int k : {2, 5, 10, 25}) {
    EXPECT_GT(sa::clopper_pearson_interval(k, 50).half_width(), sa::wilson_interval(k, 50).half_width());
  }
}

TEST(Proportion, RejectsImpossibleCountsAndConfidence) {
  EXPECT_THROW(sa::wilson_interval(5, 4), std::invalid_argument);
  EXPECT_THROW(sa::wilson_interval(-1, 4), std::invalid_argument);
  EXPECT_THROW(sa::clopper_pearson_interval(1, 4, 1.0), std::invalid_argument);
  EXPECT_THROW(sa::wilson_interval(1, 4, 0.0), std::invalid_argument);
}

TEST(Moments, AgreeWithGslOnRandomData) {
  std::mt19937_64 rng(20261213);
  std::lognormal_distribution<double> law(0.0, 0.8);
  for (std::size_t n : {2u, 3u, 10u, 101u, 1000u}) {
    std::vector<double> x(n);
    for (double& v : x) v = 0.3 * law(rng);
    std::vector<double> sorted = x;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_NEAR(sa::mean(x), gsl_stats_mean(x.data(), 1, n), 1e-13);
    EXPECT_NEAR(sa::standard_deviation(x), gsl_stats_sd(x.data(), 1, n), 1e-12);
    EXPECT_NEAR(sa::standard_error(x), gsl_stats_sd(x.data(), 1, n) / std::sqrt(double(n)), 1e-12);
    for (double p : {0.0, 0.05, 0.25, 0.5, 0.75, 0.95, 1.0}) {
      EXPECT_NEAR(sa::quantile_sorted(sorted, p), gsl_stats_quantile_from_sorted_data(sorted.data(), 1, n, p), 1e-13)
          << "n = " << n << ", p = " << p;
    }
    const auto s = sa::summarize(x);
    EXPECT_EQ(s.count, static_cast<std::int64_t>(n));
    EXPECT_NEAR(s.median, gsl_stats_median_from_sorted_data(sorted.data(), 1, n), 1e-13);
    EXPECT_EQ(s.minimum, sorted.front());
    EXPECT_EQ(s.maximum, sorted.back());
  }
}

TEST(Summary, LeavesOutMissingValuesAndCountsThem) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> x{1.0, nan, 2.0, 3.0, nan, 6.0};
  const auto s = sa::summarize(x);
  EXPECT_EQ(s.count, 4);
  EXPECT_EQ(s.missing, 2);
  EXPECT_DOUBLE_EQ(s.mean, 3.0);
  EXPECT_DOUBLE_EQ(s.standard_deviation, std::sqrt(14.0 / 3.0));  // (4 + 1 + 0 + 9) / 3
  // 95 % mean interval with Student t, 3 degrees of freedom: t = 3.182446.
  EXPECT_NEAR(s.mean_interval.half_width(), 3.182446305 * std::sqrt(14.0 / 3.0) / 2.0, 1e-6);
  EXPECT_DOUBLE_EQ(s.median, 2.5);
}

TEST(Summary, EmptyAndSingleSamplesGiveNaNSpreads) {
  const auto empty = sa::summarize(std::vector<double>{});
  EXPECT_EQ(empty.count, 0);
  EXPECT_TRUE(std::isnan(empty.mean));
  const auto one = sa::summarize(std::vector<double>{4.0});
  EXPECT_EQ(one.mean, 4.0);
  EXPECT_TRUE(std::isnan(one.standard_deviation));
  EXPECT_TRUE(std::isnan(one.standard_error));
  EXPECT_EQ(one.median, 4.0);
}

TEST(SampleSize, ProportionIsTheRootOfTheWilsonHalfWidthQuadratic) {
  // W^2 (n + z^2)^2 = z^2 (p (1 - p) n + z^2 / 4): the larger root, rounded up.
  const double z = 1.959963984540054;
  for (double p : {0.0, 0.06, 0.3, 0.5, 0.97}) {
    for (double w : {0.02, 0.05, 0.1}) {
      const double a = w * w, b = 2 * w * w * z * z - z * z * p * (1 - p),
                   c = w * w * z * z * z * z - z * z * z * z / 4;
      const double root = (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
      EXPECT_EQ(sa::realisations_for_proportion(p, w), static_cast<std::int64_t>(std::ceil(root)))
          << "p = " << p << ", W = " << w;
    }
  }
  // Wald's n = z^2 p (1 - p) / W^2 is the large-n limit: 384.1 at p = 0.5, W = 0.05.
  EXPECT_NEAR(static_cast<double>(sa::realisations_for_proportion(0.5, 0.05)), 384.1, 5.0);
}

TEST(SampleSize, MeanUsesStudentTAndBracketsTheTarget) {
  for (double s : {0.5, 1.0, 3.0}) {
    for (double w : {0.1, 0.4}) {
      const auto n = sa::realisations_for_mean(s, w);
      const auto half = [&](std::int64_t m) {
        return gsl_cdf_tdist_Pinv(0.975, double(m - 1)) * s / std::sqrt(double(m));
      };
      EXPECT_LE(half(n), w);
      if (n > 2) {
        EXPECT_GT(half(n - 1), w);
      }
      // Large-sample limit (z s / W)^2 from below.
      EXPECT_GE(static_cast<double>(n), std::pow(1.959963984540054 * s / w, 2.0));
    }
  }
  EXPECT_EQ(sa::realisations_for_mean(0.0, 0.1), 2);
  EXPECT_THROW(sa::realisations_for_mean(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(sa::realisations_for_proportion(0.5, 0.0), std::invalid_argument);
}

TEST(Convergence, RunningProportionCountsSuccessesSoFar) {
  const bool outcomes[] = {true, false, false, true, true};
  const auto run = sa::running_proportion(outcomes);
  ASSERT_EQ(run.size(), 5u);
  EXPECT_DOUBLE_EQ(run[0].estimate, 1.0);
  EXPECT_DOUBLE_EQ(run[2].estimate, 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(run[4].estimate, 3.0 / 5.0);
  EXPECT_EQ(run[4].trials, 5);
  const auto last = sa::wilson_interval(3, 5);
  EXPECT_DOUBLE_EQ(run[4].interval.lower, last.lower);
}
