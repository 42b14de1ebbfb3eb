#pragma once
// No repeated identical runs (docs/campaigns.md, "Shared runs"): realisations
// whose effective inputs are identical (the deterministic model draws no
// random numbers, so without mesh perturbation or sampled parameters all
// realisations of a design point are one run) are computed once. The first
// (lowest id) runs; every other keeps its own row, filled with a copy of the
// first's outcome and marked in the store's shared_runs table as the same
// run, so counts, resume and reports stay honest.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "sdgfrac/campaign/design.hpp"
#include "sdgfrac/engine/realisation_spec.hpp"

namespace sdgfrac::campaign {

/// The spec with the inputs the engine does not use cleared: the strength
/// seed of the deterministic model (no Weibull draws).
RealisationSpec effective_inputs(RealisationSpec spec);

/// Digest of the canonical text of effective_inputs(spec).
std::string effective_input_key(const RealisationSpec& spec);

/// Realisation id -> the lowest id with the same effective inputs, for every
/// realisation that is not itself the lowest of its group.
using SharedRuns = std::map<std::int64_t, std::int64_t>;
SharedRuns shared_runs(const CampaignSpec& spec, const std::vector<DesignPoint>& points);

/// The inverse: first id -> the ids that share its run.
std::map<std::int64_t, std::vector<std::int64_t>> sharing_groups(const SharedRuns& shared);

}  // namespace sdgfrac::campaign
