#include "sdgfrac/campaign/stop_rule.hpp"

#include <algorithm>
#include <cmath>

namespace sdgfrac::campaign {

std::vector<int> precision_looks(const PrecisionTarget& t, int max_count) {
  std::vector<int> out;
  const int every = std::max(1, t.check_every);
  for (long n = std::min(std::max(1, t.min_realisations), max_count); n < max_count; n += every)
    out.push_back(static_cast<int>(n));
  out.push_back(max_count);
  return out;
}

double per_look_confidence(const PrecisionTarget& t, int max_count) {
  const double looks = static_cast<double>(precision_looks(t, max_count).size());
  return 1.0 - (1.0 - t.confidence) / looks;
}

LookEstimates estimate_at_look(const PrecisionTarget& t, int max_count, std::span<const RuleInput> by_index,
                               int count) {
  LookEstimates e;
  e.count = count;
  const double level = per_look_confidence(t, max_count);
  std::vector<std::int64_t> active;
  std::vector<double> lengths;
  for (int i = 0; i < count && i < static_cast<int>(by_index.size()); ++i) {
    const RuleInput& r = by_index[static_cast<std::size_t>(i)];
    if (!r.done) continue;
    ++e.used;
    if (active.size() < r.active.size()) active.resize(r.active.size(), 0);
    for (std::size_t k = 0; k < r.active.size(); ++k) active[k] += r.active[k] ? 1 : 0;
    if (!std::isnan(r.fracture_length)) lengths.push_back(r.fracture_length);
  }
  e.met = e.used > 0;
  for (std::int64_t k : active) {
    e.activation.push_back(analysis::clopper_pearson_interval(k, e.used, level));
    if (t.half_width > 0 && !(e.activation.back().half_width() <= t.half_width)) e.met = false;
  }
  if (t.half_width > 0 && active.empty()) e.met = false;  // no perforation rows: nothing to be precise about
  if (t.length_half_width > 0) {
    if (lengths.size() >= 2) {
      e.length = analysis::summarize(lengths, level).mean_interval;
      if (!(e.length.half_width() <= t.length_half_width)) e.met = false;
    } else {
      e.met = false;
    }
  }
  return e;
}

PrecisionState evaluate_precision(const PrecisionTarget& t, int max_count, std::span<const RuleInput> by_index) {
  PrecisionState s;
  int finished_prefix = 0;  // indices 0 .. finished_prefix - 1 are all finished
  while (finished_prefix < max_count && finished_prefix < static_cast<int>(by_index.size()) &&
         by_index[static_cast<std::size_t>(finished_prefix)].finished)
    ++finished_prefix;
  for (int n : precision_looks(t, max_count)) {
    if (finished_prefix < n) {
      s.release_below = n;
      return s;
    }
    s.last = estimate_at_look(t, max_count, by_index, n);
    if (s.last.met) {
      s.stopped_at = n;
      s.release_below = n;
      s.complete = true;
      return s;
    }
  }
  s.release_below = max_count;
  s.complete = true;
  return s;
}

}  // namespace sdgfrac::campaign
