#pragma once
// Longest work first (docs/campaigns.md, "Order of the work"): the relative
// cost of a realisation estimated from its spec alone, and the order of the
// jobs by it (dearest design point first), so that a campaign does not end
// with one long realisation on one worker. The order never changes a result:
// every realisation's plan is a pure function of its (design point, index).
#include <vector>

#include "sdgfrac/campaign/campaign_spec.hpp"
#include "sdgfrac/campaign/design.hpp"
#include "sdgfrac/campaign/scheduler.hpp"

namespace sdgfrac::campaign {

/// Simulated time the run is expected to reach [s]: numerics.end_time,
/// shortened by the stop rules (stop_after_breakdown: breakdown taken at
/// t_r, the latest of docs/quasi-static-start.md's 0.55-0.75 t_r;
/// stop_when_quiet: from t_r on).
double expected_simulated_time(const RealisationSpec& spec);

/// Relative cost of one realisation: estimated triangles x tent layers at
/// the wall (simulated time x c_d / h_min) x (p + 1)(p + 2)(p + 3) / 6
/// basis functions per tetrahedron. A ranking, not a time.
double estimated_cost(const RealisationSpec& spec);

/// estimated_cost of each design point's realisation 0, by design point id.
std::vector<double> design_point_costs(const CampaignSpec& spec, const std::vector<DesignPoint>& points);

/// The jobs ordered dearest design point first (ties by id), and within a
/// design point by realisation index.
std::vector<Job> longest_first(std::vector<Job> jobs, const std::vector<double>& costs);

}  // namespace sdgfrac::campaign
