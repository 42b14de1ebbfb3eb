#pragma once
// Design points (the full factorial of the grid, first factor slowest) and
// the plan of one realisation: its id, derived seeds, sampled parameters and
// the complete RealisationSpec the engine runs. A plan is a pure function of
// (campaign spec, design point, realisation index): every rank, thread and
// `sdgfrac rerun` builds the same one.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "sdgfrac/campaign/campaign_spec.hpp"
#include "sdgfrac/campaign/seeds.hpp"

namespace sdgfrac::campaign {

struct DesignPoint {
  int id = 0;
  std::string label;  ///< "loading.ramp_time=10us nucleation.model=weibull", "fixed" without a grid
  std::vector<std::pair<std::string, FactorLevel>> factors;  ///< (key, level) in grid order
};

std::vector<DesignPoint> design_points(const CampaignSpec& spec);

/// Realisation ids: design_point * realisations_per_point + index + 1.
std::int64_t realisation_id(const CampaignSpec& spec, int design_point, int realisation_index);

struct RealisationPlan {
  std::int64_t id = 0;
  int design_point_id = 0;
  int realisation_index = 0;
  RealisationSeeds seeds;
  std::vector<std::pair<std::string, double>> sampled;  ///< (key, SI value) in [sample] order
  RealisationSpec spec;
};

/// Fixed spec, then the design point's levels, then the sampled values, the
/// derived seeds and the campaign's wall-time limit. Not validated.
RealisationPlan plan_realisation(const CampaignSpec& spec, const DesignPoint& point, int realisation_index);

/// Validates every realisation spec of the campaign (spec::validate); a
/// refused sampled value names its [sample] line and the realisation.
void validate_all_realisations(const CampaignSpec& spec);

/// {"loading.ramp_time": 1e-05, "nucleation.model": "weibull", ...}: factor
/// values (SI numbers, or the text of choices) and sampled values.
std::string parameters_json(const DesignPoint& point, const RealisationPlan& plan);
/// {"strength": "123...", "mesh": "0", "sample": "..."} (decimal strings).
std::string seeds_json(const RealisationSeeds& seeds);
/// Inverse of seeds_json (throws std::runtime_error on malformed text).
RealisationSeeds parse_seeds_json(const std::string& json);

}  // namespace sdgfrac::campaign
