// Monte Carlo statistics: proportions, moments, quantiles, sample sizes.
#include "sdgfrac/analysis/statistics.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sdgfrac::analysis {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void check_confidence(double confidence) {
  if (!(confidence > 0.0 && confidence < 1.0))
    throw std::invalid_argument("confidence must lie in (0, 1), got " + std::to_string(confidence));
}

void check_counts(std::int64_t k, std::int64_t n) {
  if (n < 0 || k < 0 || k > n)
    throw std::invalid_argument("binomial counts need 0 <= k <= n, got k = " + std::to_string(k) +
                                ", n = " + std::to_string(n));
}

// Wilson half-width at proportion p and (real) sample size n:
// z sqrt(p (1 - p) n + z^2 / 4) / (n + z^2), the Wilson half above multiplied by n/n.
double wilson_half_width(double p, double n, double z) {
  return z * std::sqrt(p * (1.0 - p) * n + 0.25 * z * z) / (n + z * z);
}

// Smallest integer n in [lo, ...) with fits(n), for fits monotone (false ... true).
template <class Fits>
std::int64_t smallest_fitting(std::int64_t lo, Fits fits) {
  if (fits(lo)) return lo;
  std::int64_t bad = lo, good = std::max<std::int64_t>(2 * lo, lo + 1);
  while (!fits(good)) {
    bad = good;
    if (good > (std::int64_t{1} << 60))
      throw std::invalid_argument("requested half-width needs over 2^60 realisations");
    good *= 2;
  }
  while (good - bad > 1) {
    const std::int64_t mid = bad + (good - bad) / 2;
    (fits(mid) ? good : bad) = mid;
  }
  return good;
}

}  // namespace

double normal_critical_value(double confidence) {
  check_confidence(confidence);
  return gsl_cdf_ugaussian_Pinv(0.5 * (1.0 + confidence));
}

Interval wilson_interval(std::int64_t successes, std::int64_t trials, double confidence) {
  check_counts(successes, trials);
  const double z = normal_critical_value(confidence);
  if (trials == 0) return {0.0, 1.0};
  const double n = static_cast<double>(trials);
  const double p = static_cast<double>(successes) / n;
  const double centre = (p + z * z / (2.0 * n)) / (1.0 + z * z / n);
  const double half = wilson_half_width(p, n, z);
  // Exact 0 / 1 at the ends (rounding would otherwise leave 1e-17 there).
  const double lower = successes == 0 ? 0.0 : std::max(0.0, centre - half);
  const double upper = successes == trials ? 1.0 : std::min(1.0, centre + half);
  return {lower, upper};
}

Interval clopper_pearson_interval(std::int64_t successes, std::int64_t trials, double confidence) {
  check_counts(successes, trials);
  check_confidence(confidence);
  if (trials == 0) return {0.0, 1.0};
  const double alpha = 1.0 - confidence;
  const double k = static_cast<double>(successes), n = static_cast<double>(trials);
  const double lower = successes == 0 ? 0.0 : gsl_cdf_beta_Pinv(0.5 * alpha, k, n - k + 1.0);
  const double upper = successes == trials ? 1.0 : gsl_cdf_beta_Pinv(1.0 - 0.5 * alpha, k + 1.0, n - k);
  return {lower, upper};
}

Interval proportion_interval(std::int64_t successes, std::int64_t trials, double confidence, IntervalMethod method) {
  return method == IntervalMethod::wilson ? wilson_interval(successes, trials, confidence)
                                          : clopper_pearson_interval(successes, trials, confidence);
}

Proportion estimate_proportion(std::int64_t successes, std::int64_t trials, double confidence, IntervalMethod method) {
  Proportion result;
  result.successes = successes;
  result.trials = trials;
  result.interval = proportion_interval(successes, trials, confidence, method);
  result.estimate = trials > 0 ? static_cast<double>(successes) / static_cast<double>(trials) : nan;
  return result;
}

double mean(std::span<const double> values) {
  if (values.empty()) return nan;
  // Two-pass mean (a running correction keeps the sum accurate for large n).
  double sum = 0.0;
  for (double v : values) sum += v;
  double m = sum / static_cast<double>(values.size());
  double correction = 0.0;
  for (double v : values) correction += v - m;
  return m + correction / static_cast<double>(values.size());
}

double standard_deviation(std::span<const double> values) {
  if (values.size() < 2) return nan;
  const double m = mean(values);
  double squares = 0.0;
  for (double v : values) squares += (v - m) * (v - m);
  return std::sqrt(squares / static_cast<double>(values.size() - 1));
}

double standard_error(std::span<const double> values) {
  if (values.size() < 2) return nan;
  return standard_deviation(values) / std::sqrt(static_cast<double>(values.size()));
}

double quantile_sorted(std::span<const double> sorted, double p) {
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("quantile level must lie in [0, 1]");
  if (sorted.empty()) return nan;
  const double h = p * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(h));
  if (i + 1 >= sorted.size()) return sorted.back();
  const double delta = h - static_cast<double>(i);
  return (1.0 - delta) * sorted[i] + delta * sorted[i + 1];
}

SampleSummary summarize(std::span<const double> values, double confidence) {
  check_confidence(confidence);
  std::vector<double> sorted;
  sorted.reserve(values.size());
  for (double v : values)
    if (!std::isnan(v)) sorted.push_back(v);
  std::sort(sorted.begin(), sorted.end());

  SampleSummary s;
  s.count = static_cast<std::int64_t>(sorted.size());
  s.missing = static_cast<std::int64_t>(values.size()) - s.count;
  s.mean = mean(sorted);
  s.standard_deviation = standard_deviation(sorted);
  s.standard_error = standard_error(sorted);
  if (s.count >= 2) {
    const double t = gsl_cdf_tdist_Pinv(0.5 * (1.0 + confidence), static_cast<double>(s.count - 1));
    s.mean_interval = {s.mean - t * s.standard_error, s.mean + t * s.standard_error};
  } else {
    s.mean_interval = {nan, nan};
  }
  s.minimum = sorted.empty() ? nan : sorted.front();
  s.maximum = sorted.empty() ? nan : sorted.back();
  s.q05 = quantile_sorted(sorted, 0.05);
  s.q25 = quantile_sorted(sorted, 0.25);
  s.median = quantile_sorted(sorted, 0.50);
  s.q75 = quantile_sorted(sorted, 0.75);
  s.q95 = quantile_sorted(sorted, 0.95);
  return s;
}

std::int64_t realisations_for_proportion(double p, double half_width, double confidence) {
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("proportion must lie in [0, 1]");
  if (!(half_width > 0.0 && half_width < 0.5)) throw std::invalid_argument("half-width must lie in (0, 0.5)");
  const double z = normal_critical_value(confidence);
  return smallest_fitting(
      1, [&](std::int64_t n) { return wilson_half_width(p, static_cast<double>(n), z) <= half_width; });
}

std::int64_t realisations_for_mean(double standard_deviation, double half_width, double confidence) {
  if (!(standard_deviation >= 0.0)) throw std::invalid_argument("standard deviation must be >= 0");
  if (!(half_width > 0.0)) throw std::invalid_argument("half-width must be > 0");
  check_confidence(confidence);
  if (standard_deviation == 0.0) return 2;
  const double level = 0.5 * (1.0 + confidence);
  return smallest_fitting(2, [&](std::int64_t n) {
    const double t = gsl_cdf_tdist_Pinv(level, static_cast<double>(n - 1));
    return t * standard_deviation / std::sqrt(static_cast<double>(n)) <= half_width;
  });
}

std::vector<Proportion> running_proportion(std::span<const bool> outcomes, double confidence, IntervalMethod method) {
  std::vector<Proportion> result;
  result.reserve(outcomes.size());
  std::int64_t k = 0;
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    if (outcomes[i]) ++k;
    result.push_back(estimate_proportion(k, static_cast<std::int64_t>(i + 1), confidence, method));
  }
  return result;
}

}  // namespace sdgfrac::analysis
