// The precision stop rule (campaign/stop_rule.hpp, docs/campaigns.md
// "Stopping at a target precision"): its looks, its order-independence, and
// the coverage of the interval it stops on, by simulation of Bernoulli
// sequences (the nominal 95 % must hold at whichever look stops).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sdgfrac/campaign/seeds.hpp"
#include "sdgfrac/campaign/stop_rule.hpp"

using namespace sdgfrac;
using namespace sdgfrac::campaign;

namespace {

PrecisionTarget target(double half_width, int min, int every) {
  PrecisionTarget t;
  t.half_width = half_width;
  t.min_realisations = min;
  t.check_every = every;
  return t;
}

RuleInput bernoulli(bool active) {
  RuleInput r;
  r.finished = r.done = true;
  r.active = {active};
  return r;
}

/// n Bernoulli(p) draws from SplitMix64 words (the project's unit_interval), reproducible everywhere.
std::vector<RuleInput> sequence(double p, int n, std::uint64_t seed) {
  std::vector<RuleInput> out;
  for (int i = 0; i < n; ++i) out.push_back(bernoulli(unit_interval(splitmix64(seed * 1000003 + i)) < p));
  return out;
}

struct Coverage {
  double coverage = 0;
  double mean_stop = 0;
};

/// Replications of the rule on Bernoulli(p) sequences: the fraction whose
/// interval at the stop (or at max when it never stops) contains p.
Coverage simulate(const PrecisionTarget& t, int max_count, double p, int replications) {
  Coverage c;
  for (int k = 0; k < replications; ++k) {
    const auto seq = sequence(p, max_count, 7919ULL * (k + 1) + static_cast<std::uint64_t>(p * 1e6));
    const PrecisionState s = evaluate_precision(t, max_count, seq);
    EXPECT_TRUE(s.complete);
    c.coverage += s.last.activation.at(0).contains(p) ? 1 : 0;
    c.mean_stop += s.stopped_at ? s.stopped_at : max_count;
  }
  c.coverage /= replications;
  c.mean_stop /= replications;
  return c;
}

}  // namespace

TEST(StopRule, LooksAtMinThenEveryKAndAtTheMaximum) {
  EXPECT_EQ(precision_looks(target(0.1, 10, 10), 35), (std::vector<int>{10, 20, 30, 35}));
  EXPECT_EQ(precision_looks(target(0.1, 10, 10), 30), (std::vector<int>{10, 20, 30}));
  EXPECT_EQ(precision_looks(target(0.1, 50, 10), 50), (std::vector<int>{50}));
  // Bonferroni over J looks: 1 - 0.05 / J per look.
  EXPECT_DOUBLE_EQ(per_look_confidence(target(0.1, 10, 10), 35), 1 - 0.05 / 4);
}

TEST(StopRule, StopsAtTheFirstLookWhoseClopperPearsonIntervalIsNarrowEnough) {
  // All inactive: the CP interval at level c is [0, 1 - ((1 - c)/2)^(1/n)]
  // (the upper bound solves (1 - u)^n = alpha / 2), so half-width h needs
  // 1 - (alpha/2)^(1/n) <= 2h. Looks 10, 20, ..., 100 (J = 10, alpha = 0.005).
  const auto t = target(0.1, 10, 10);
  std::vector<RuleInput> none(100, bernoulli(false));
  const PrecisionState s = evaluate_precision(t, 100, none);
  int expected = 0;
  for (int n = 10; n <= 100 && !expected; n += 10)
    if (1 - std::pow(0.005 / 2, 1.0 / n) <= 0.2) expected = n;
  ASSERT_EQ(expected, 30);  // 1 - 0.0025^(1/30) = 0.181; at 20: 0.259
  EXPECT_EQ(s.stopped_at, expected);
  EXPECT_NEAR(s.last.activation[0].upper, 1 - std::pow(0.0025, 1.0 / 30), 1e-9);
}

TEST(StopRule, ReadsOnlyTheFinishedPrefixInIndexOrder) {
  const auto t = target(0.1, 10, 10);
  std::vector<RuleInput> rows(100, bernoulli(false));
  // Realisation 25 not finished: the look at 30 cannot be taken, whatever
  // finished after it (later indices that completed earlier do not count).
  rows[25] = RuleInput{};
  PrecisionState s = evaluate_precision(t, 100, rows);
  EXPECT_EQ(s.stopped_at, 0);
  EXPECT_FALSE(s.complete);
  EXPECT_EQ(s.release_below, 30);
  // Results beyond the stopping look are ignored: activations at 30 .. 99 change nothing.
  rows[25] = bernoulli(false);
  for (int i = 30; i < 100; ++i) rows[static_cast<std::size_t>(i)] = bernoulli(true);
  s = evaluate_precision(t, 100, rows);
  EXPECT_EQ(s.stopped_at, 30);
  EXPECT_EQ(s.last.used, 30);
  // Nothing finished: the first look's realisations may run.
  s = evaluate_precision(t, 100, std::vector<RuleInput>(100));
  EXPECT_EQ(s.release_below, 10);
}

TEST(StopRule, FailedRealisationsCountAsFinishedButGiveNoResult) {
  const auto t = target(0.1, 10, 10);
  std::vector<RuleInput> rows(100, bernoulli(false));
  for (int i = 0; i < 10; ++i) rows[static_cast<std::size_t>(i)].done = false;  // failed
  const PrecisionState s = evaluate_precision(t, 100, rows);
  // 20 done realisations by the look at 30 -> too few; 30 by the look at 40.
  EXPECT_EQ(s.stopped_at, 40);
  EXPECT_EQ(s.last.used, 30);
}

TEST(StopRule, LengthTargetUsesTheStudentIntervalOfTheMean) {
  PrecisionTarget t;
  t.length_half_width = 0.01;
  t.min_realisations = 4;
  t.check_every = 4;
  std::vector<RuleInput> rows(8);
  for (int i = 0; i < 8; ++i) {
    rows[static_cast<std::size_t>(i)].finished = rows[static_cast<std::size_t>(i)].done = true;
    rows[static_cast<std::size_t>(i)].fracture_length = 0.1 + 0.001 * (i % 2);
  }
  // Looks 4 and 8 (level 0.975): at n = 4 the values 0.1, 0.101, 0.1, 0.101
  // have s = 0.000577, t_{3, 0.9875} = 4.177 -> half-width 0.00121 <= 0.01.
  const PrecisionState s = evaluate_precision(t, 8, rows);
  EXPECT_EQ(s.stopped_at, 4);
  EXPECT_NEAR(s.last.length.half_width(), 4.1765 * std::sqrt(1.0 / 3.0) * 0.001 / 2, 2e-6);
}

// The verification: coverage at p = 0.02, 0.1, 0.5 at least the
// nominal 95 % minus a slack of 3 binomial standard errors of the
// simulation (1500 replications: 3 sqrt(0.95 x 0.05 / 1500) = 0.017).
TEST(StopRule, CoverageAtTheStopIsAtLeastNominal) {
  const auto t = target(0.08, 20, 20);  // looks 20, 40, ..., 400: J = 20
  const int replications = 1500;
  const double slack = 3 * std::sqrt(0.95 * 0.05 / replications);
  for (double p : {0.02, 0.1, 0.5}) {
    const Coverage c = simulate(t, 400, p, replications);
    std::printf("p = %.2f: coverage %.4f, mean stop %.1f realisations\n", p, c.coverage, c.mean_stop);
    EXPECT_GE(c.coverage, 0.95 - slack) << "p = " << p;
  }
}

// The check can fail: the normal (Wald) interval p -+ 1.96 sqrt(p (1 - p) / n),
// looked at after every realisation and stopped on the same half-width,
// covers far less than 95 % at p = 0.02 (a run of zeros gives it zero width).
TEST(StopRule, RepeatedNormalIntervalUndercovers) {
  const int replications = 1500, max_count = 400;
  const double slack = 3 * std::sqrt(0.95 * 0.05 / replications);
  int covered = 0;
  for (int k = 0; k < replications; ++k) {
    const auto seq = sequence(0.02, max_count, 7919ULL * (k + 1) + 20000);
    std::int64_t active = 0;
    analysis::Interval last{0, 1};
    for (int n = 1; n <= max_count; ++n) {
      active += seq[static_cast<std::size_t>(n - 1)].active[0] ? 1 : 0;
      const double p = static_cast<double>(active) / n, h = 1.959963984540054 * std::sqrt(p * (1 - p) / n);
      last = {p - h, p + h};
      if (n >= 20 && last.half_width() <= 0.08) break;
    }
    covered += last.contains(0.02) ? 1 : 0;
  }
  const double coverage = static_cast<double>(covered) / replications;
  std::printf("normal interval at every realisation, p = 0.02: coverage %.4f\n", coverage);
  EXPECT_LT(coverage, 0.95 - slack);
}
