// Shared runs of identical realisations (shared_runs.hpp).
#include "sdgfrac/campaign/shared_runs.hpp"

#include "sdgfrac/spec/realisation_spec_io.hpp"

namespace sdgfrac::campaign {

RealisationSpec effective_inputs(RealisationSpec spec) {
  if (spec.nucleation.model == NucleationModel::deterministic) spec.seeds.strength = 0;  // no draws, eq. (12) unused
  return spec;
}

std::string effective_input_key(const RealisationSpec& spec) { return digest(spec::to_toml(effective_inputs(spec))); }

SharedRuns shared_runs(const CampaignSpec& spec, const std::vector<DesignPoint>& points) {
  SharedRuns shared;
  std::map<std::string, std::int64_t> first;
  for (const auto& p : points)
    for (int r = 0; r < spec.realisations_per_point; ++r) {
      const RealisationPlan plan = plan_realisation(spec, p, r);
      const auto [it, fresh] = first.try_emplace(effective_input_key(plan.spec), plan.id);
      if (!fresh) shared[plan.id] = it->second;
    }
  return shared;
}

std::map<std::int64_t, std::vector<std::int64_t>> sharing_groups(const SharedRuns& shared) {
  std::map<std::int64_t, std::vector<std::int64_t>> groups;
  for (const auto& [id, first] : shared) groups[first].push_back(id);
  return groups;
}

}  // namespace sdgfrac::campaign
