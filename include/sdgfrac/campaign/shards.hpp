#pragma once
// Job arrays (docs/cluster.md): `sdgfrac campaign SPEC --store DIR_i --shard i/n`
// runs a deterministic subset of the campaign into its own store, and
// `sdgfrac merge` combines the n stores. The subset is a pure function of the
// spec and (i, n): every array task computes the same partition.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "sdgfrac/campaign/campaign_spec.hpp"
#include "sdgfrac/campaign/design.hpp"
#include "sdgfrac/campaign/shared_runs.hpp"

namespace sdgfrac::campaign {

struct Shard {
  int index = 1;  ///< 1 .. count
  int count = 1;
  bool whole() const { return count == 1; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// "i/n" with 1 <= i <= n <= 100000; InputError naming --shard otherwise.
Shard parse_shard(const std::string& text);

/// The realisation ids of a shard. The runs (a realisation with the ones
/// that share its run, shared_runs.hpp) in longest-first order (dearest
/// design point first, then by id) are dealt round robin: run k goes to
/// shard k mod n + 1. With a precision target whole design points are dealt
/// instead (the stop rule reads a design point's realisations in order):
/// dearest first (cost x realisations_per_point), each to the shard with the
/// least work so far (ties: the lowest shard).
std::set<std::int64_t> shard_members(const CampaignSpec& spec, const std::vector<DesignPoint>& points,
                                     const SharedRuns& shared, const std::vector<double>& costs, const Shard& shard);

}  // namespace sdgfrac::campaign
