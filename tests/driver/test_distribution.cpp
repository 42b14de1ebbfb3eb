// Sampled-parameter distributions: inverse CDFs against closed forms.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "sdgfrac/campaign/distribution.hpp"
#include "sdgfrac/campaign/seeds.hpp"

using namespace sdgfrac::campaign;

TEST(Distribution, UniformQuantileIsLinear) {
  Distribution d{DistributionKind::uniform, 2.0, 6.0};
  EXPECT_DOUBLE_EQ(quantile(d, 0.25), 3.0);
}

TEST(Distribution, LogUniformMedianIsTheGeometricMean) {
  Distribution d{DistributionKind::log_uniform, 1e-5, 1.0};
  EXPECT_NEAR(quantile(d, 0.5), std::sqrt(1e-5), 1e-15);
  EXPECT_NEAR(quantile(d, 0.2), std::pow(10.0, -4.0), 1e-15);  // one decade of five
}

TEST(Distribution, NormalQuantileAt975IsMeanPlus196StdDev) {
  Distribution d;
  d.kind = DistributionKind::normal;
  d.mean = 10;
  d.std_dev = 2;
  EXPECT_NEAR(quantile(d, 0.975), 10 + 2 * 1.959963984540054, 1e-9);
  EXPECT_NEAR(quantile(d, 0.5), 10, 1e-12);
}

TEST(Distribution, TruncatedNormalStaysInsideAndIsSymmetricAboutTheMean) {
  Distribution d;
  d.kind = DistributionKind::truncated_normal;
  d.mean = 0.2;
  d.std_dev = 0.1;
  d.low = 0.1;
  d.high = 0.3;
  EXPECT_NEAR(quantile(d, 0.5), 0.2, 1e-12);
  for (int i = 0; i < 1000; ++i) {
    const double x = quantile(d, unit_interval(derive_substream(1, std::to_string(i))));
    EXPECT_GE(x, 0.1);
    EXPECT_LE(x, 0.3);
  }
  // One-sided truncation at the mean: the median of the upper half-normal is mean + 0.6745 sd.
  d.low = 0.2;
  d.high = 10.0;
  EXPECT_NEAR(quantile(d, 0.5), 0.2 + 0.1 * 0.6744897501960817, 1e-9);
}

TEST(Distribution, WeibullMedianIsScaleTimesLn2ToTheOneOverM) {
  Distribution d;
  d.kind = DistributionKind::weibull;
  d.shape = 4;
  d.scale = 3.8e6;
  d.location = 0.5e6;
  EXPECT_NEAR(quantile(d, 0.5), 0.5e6 + 3.8e6 * std::pow(std::log(2.0), 0.25), 1e-6);
}

TEST(Distribution, SampleMeanOfWeibullMatchesGammaFormula) {
  Distribution d;
  d.kind = DistributionKind::weibull;
  d.shape = 2;
  d.scale = 1;
  double sum = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) sum += quantile(d, unit_interval(derive_substream(3, std::to_string(i))));
  const double mean = std::tgamma(1 + 1.0 / 2);
  const double sd = std::sqrt(std::tgamma(1 + 2.0 / 2) - mean * mean);
  EXPECT_NEAR(sum / n, mean, 5 * sd / std::sqrt(n));
}

TEST(Distribution, ImpossibleParametersAreRefused) {
  EXPECT_THROW(check_distribution({DistributionKind::uniform, 2, 1}), std::invalid_argument);
  EXPECT_THROW(check_distribution({DistributionKind::log_uniform, 0, 1}), std::invalid_argument);
  Distribution n;
  n.kind = DistributionKind::normal;
  n.std_dev = 0;
  EXPECT_THROW(check_distribution(n), std::invalid_argument);
  Distribution w;
  w.kind = DistributionKind::weibull;
  w.shape = -1;
  w.scale = 1;
  EXPECT_THROW(check_distribution(w), std::invalid_argument);
  Distribution t;
  t.kind = DistributionKind::truncated_normal;
  t.mean = 0;
  t.std_dev = 1;
  t.low = 50;
  t.high = 60;  // no mass
  EXPECT_THROW(check_distribution(t), std::invalid_argument);
}
