#pragma once
// The job source of a campaign with a precision target ([campaign]
// target_half_width ..., stop_rule.hpp): it releases a design point's
// realisations up to the rule's next look, and when they have all finished
// evaluates the rule on the store's rows in index order; a met target stops
// the design point (its later realisations stay queued, recorded in the
// store's stopped_points table). State lives in the store only, so a killed
// and resumed campaign stops at the same count.
#include <map>
#include <optional>
#include <vector>

#include "sdgfrac/campaign/campaign_spec.hpp"
#include "sdgfrac/campaign/scheduler.hpp"
#include "sdgfrac/campaign/stop_rule.hpp"
#include "sdgfrac/store/store.hpp"

namespace sdgfrac::campaign {

/// The rule's inputs of one design point from the store, by realisation index.
std::vector<RuleInput> rule_inputs(const store::Store& store, int design_point_id, int realisations_per_point);

class PrecisionJobs : public JobSource {
 public:
  /// `jobs`: the pending jobs in the order to run them (longest first).
  PrecisionJobs(const CampaignSpec& spec, store::Store& store, std::vector<Job> jobs);
  std::optional<Job> next() override;
  void finished(const Job& job) override;
  /// Design points the rule stopped: id -> state.
  const std::map<int, PrecisionState>& states() const { return states_; }

 private:
  void evaluate(int design_point_id);
  const CampaignSpec& spec_;
  store::Store& store_;
  std::vector<Job> jobs_;
  std::vector<bool> taken_;
  std::size_t first_open_ = 0;
  std::map<int, PrecisionState> states_;
  std::map<int, int> outstanding_;  ///< handed out, not yet finished, per design point
};

}  // namespace sdgfrac::campaign
