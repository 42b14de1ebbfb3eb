#pragma once
// Stopping a design point at a target precision (docs/campaigns.md,
// "Stopping at a target precision"). The rule looks at fixed counts
// n_1 < n_2 < ... < n_J (min_realisations, + check_every, ..., and
// realisations_per_point) and only at the realisations with index < n_j, in
// index order; at look j every perforation's activation probability gets a
// Clopper-Pearson interval at confidence 1 - alpha / J (and, if asked, the
// mean fracture length a Student-t interval at the same level). By the union
// bound the intervals at all J looks hold together with probability >= 1 -
// alpha, so the interval at whichever look stops is valid whatever the rule
// did before. The decision is a pure function of the results in index order:
// the same count whatever the threads, ranks, completion order or resumes.
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "sdgfrac/analysis/statistics.hpp"
#include "sdgfrac/campaign/campaign_spec.hpp"

namespace sdgfrac::campaign {

/// The counts at which the rule looks, ascending, the last = max_count.
std::vector<int> precision_looks(const PrecisionTarget& target, int max_count);

/// Confidence of each look's intervals: 1 - (1 - confidence) / J.
double per_look_confidence(const PrecisionTarget& target, int max_count);

/// What the rule reads of one realisation.
struct RuleInput {
  bool finished = false;     ///< done or failed
  bool done = false;         ///< done: its results count (a failed one has none)
  std::vector<bool> active;  ///< per perforation
  double fracture_length = std::numeric_limits<double>::quiet_NaN();  ///< NaN: not computed
};

/// The intervals of one look over the done realisations with index < count.
struct LookEstimates {
  int count = 0;                               ///< n_j
  std::int64_t used = 0;                       ///< done realisations among them
  std::vector<analysis::Interval> activation;  ///< per perforation (CP at per_look_confidence)
  analysis::Interval length{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  bool met = false;  ///< every requested half-width <= its target
};

LookEstimates estimate_at_look(const PrecisionTarget& target, int max_count, std::span<const RuleInput> by_index,
                               int count);

struct PrecisionState {
  int stopped_at = 0;     ///< the look count where the rule was met; 0: not (yet) met
  int release_below = 0;  ///< realisation indices below this may run now
  bool complete = false;  ///< stopped, or every realisation up to max_count finished
  LookEstimates last;     ///< the estimates of the last look evaluated (count 0 if none)
};

/// The rule on the results of one design point, by realisation index
/// (size max_count): the first look whose realisations are all finished and
/// whose estimates meet the targets stops it; otherwise the realisations
/// below the first look not yet all finished may run.
PrecisionState evaluate_precision(const PrecisionTarget& target, int max_count, std::span<const RuleInput> by_index);

}  // namespace sdgfrac::campaign
