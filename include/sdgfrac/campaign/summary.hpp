#pragma once
// The per-design-point summary that `sdgfrac campaign` prints at the end and
// `sdgfrac status` prints any time, from the one read-only reader of a store
// (analysis::read_store, which `report` and `export` use too).
#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

#include "sdgfrac/analysis/store_reader.hpp"

namespace sdgfrac::campaign {

struct PointSummary {
  int id = 0;
  std::string label;
  int queued = 0, running = 0, done = 0, failed = 0;
  int not_needed = 0;     ///< queued beyond the count the precision target stopped it at
  int stopped_at = 0;     ///< 0: not stopped
  double mean_wall_time;  ///< over done realisations [s]; NaN if none
  double mean_active;     ///< mean active_perforations over done ones (NULL skipped); NaN if none
};

/// By design point id.
std::vector<PointSummary> point_summaries(const analysis::StoreSnapshot& store);

/// Per design point: done / failed / pending, mean active perforations,
/// mean wall time (and where a precision target stopped it); then the
/// failures with their reasons (at most max_failures).
void print_summary(const analysis::StoreSnapshot& store, std::ostream& out, std::size_t max_failures = 50);

}  // namespace sdgfrac::campaign
