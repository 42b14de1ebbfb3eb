#pragma once
// Monte Carlo statistics of a campaign (docs/design.md, "Campaigns and store"; docs/reports.md): binomial
// proportions with Wilson and Clopper-Pearson intervals, sample moments and
// quantiles with standard errors, and the number of realisations a design
// point needs for a requested interval half-width. The driver's end-of-
// campaign summary and `sdgfrac report` both use these; nothing else in the
// project computes them (Python only draws what these produce).
#include <cstdint>
#include <span>
#include <vector>

namespace sdgfrac::analysis {

/// A closed interval [lower, upper].
struct Interval {
  double lower = 0.0;
  double upper = 0.0;
  double half_width() const { return 0.5 * (upper - lower); }
  bool contains(double x) const { return lower <= x && x <= upper; }
};

enum class IntervalMethod { wilson, clopper_pearson };

/// Two-sided standard normal quantile z with P(|Z| <= z) = confidence.
/// Throws std::invalid_argument unless 0 < confidence < 1.
double normal_critical_value(double confidence);

/// Wilson score interval for a binomial proportion k/n:
///   centre = (p + z^2/(2n)) / (1 + z^2/n),
///   half   = z / (1 + z^2/n) * sqrt(p (1 - p) / n + z^2 / (4 n^2)),  p = k/n.
/// n = 0 gives [0, 1]. Throws std::invalid_argument for k < 0, k > n or a bad confidence.
Interval wilson_interval(std::int64_t successes, std::int64_t trials, double confidence = 0.95);

/// Clopper-Pearson ("exact") interval from Beta quantiles with alpha = 1 - confidence:
///   lower = B^-1(alpha/2; k, n - k + 1)   (0 when k = 0),
///   upper = B^-1(1 - alpha/2; k + 1, n - k) (1 when k = n).
Interval clopper_pearson_interval(std::int64_t successes, std::int64_t trials, double confidence = 0.95);

/// Interval by the chosen method.
Interval proportion_interval(std::int64_t successes, std::int64_t trials, double confidence, IntervalMethod method);

/// A binomial proportion with its interval (estimate = k / n, NaN when n = 0).
struct Proportion {
  std::int64_t successes = 0;
  std::int64_t trials = 0;
  double estimate = 0.0;
  Interval interval;
};

Proportion estimate_proportion(std::int64_t successes, std::int64_t trials, double confidence = 0.95,
                               IntervalMethod method = IntervalMethod::wilson);

/// Arithmetic mean; NaN for an empty sample.
double mean(std::span<const double> values);
/// Sample standard deviation (divisor n - 1); NaN for fewer than two values.
double standard_deviation(std::span<const double> values);
/// Standard error of the mean, s / sqrt(n); NaN for fewer than two values.
double standard_error(std::span<const double> values);
/// Quantile of sorted data by linear interpolation between order statistics
/// (Hyndman-Fan type 7, the definition of gsl_stats_quantile_from_sorted_data):
/// h = p (n - 1), Q = x[floor h] + (h - floor h) (x[floor h + 1] - x[floor h]).
/// NaN for empty data; throws std::invalid_argument unless 0 <= p <= 1.
double quantile_sorted(std::span<const double> sorted, double p);

/// Summary of one metric over the realisations of a design point. NaN values
/// (metrics not computed, NULL in the store) are left out and counted in `missing`.
struct SampleSummary {
  std::int64_t count = 0;    ///< values used
  std::int64_t missing = 0;  ///< NaN values left out
  double mean = 0, standard_deviation = 0, standard_error = 0;
  Interval mean_interval;  ///< mean -+ t_{n-1} s / sqrt(n) at the requested confidence
  double minimum = 0, q05 = 0, q25 = 0, median = 0, q75 = 0, q95 = 0, maximum = 0;
};

SampleSummary summarize(std::span<const double> values, double confidence = 0.95);

/// Smallest n whose Wilson interval at estimate p has half-width <= half_width
/// (the Wilson half-width decreases monotonically in n for fixed p). Throws
/// std::invalid_argument unless 0 <= p <= 1 and 0 < half_width < 0.5.
std::int64_t realisations_for_proportion(double p, double half_width, double confidence = 0.95);

/// Smallest n (>= 2) with t_{n-1} s / sqrt(n) <= half_width, the mean's
/// interval half-width for sample standard deviation s. Returns 2 when s = 0.
/// Throws std::invalid_argument for s < 0 or half_width <= 0.
std::int64_t realisations_for_mean(double standard_deviation, double half_width, double confidence = 0.95);

/// Running estimate of a proportion: after each of the outcomes in order,
/// the estimate k_i / i and its interval (Monte Carlo convergence).
std::vector<Proportion> running_proportion(std::span<const bool> outcomes, double confidence = 0.95,
                                           IntervalMethod method = IntervalMethod::wilson);

}  // namespace sdgfrac::analysis
