#include "sdgfrac/campaign/precision_jobs.hpp"

#include <cmath>

namespace sdgfrac::campaign {

std::vector<RuleInput> rule_inputs(const store::Store& store, int design_point_id, int realisations_per_point) {
  std::vector<RuleInput> out(static_cast<std::size_t>(realisations_per_point));
  for (const auto& r : store.realisations_of(design_point_id)) {
    if (r.realisation_index < 0 || r.realisation_index >= realisations_per_point) continue;
    RuleInput& in = out[static_cast<std::size_t>(r.realisation_index)];
    in.finished = r.status == store::Status::done || r.status == store::Status::failed;
    in.done = r.status == store::Status::done;
    if (!in.done) continue;
    for (const auto& p : store.perforations(r.id)) {
      if (p.perforation >= static_cast<int>(in.active.size()))
        in.active.resize(static_cast<std::size_t>(p.perforation) + 1, false);
      if (p.perforation >= 0) in.active[static_cast<std::size_t>(p.perforation)] = p.active;
    }
    for (const auto& [name, value] : store.metrics(r.id))
      if (name == "fracture_length") in.fracture_length = value;
  }
  return out;
}

PrecisionJobs::PrecisionJobs(const CampaignSpec& spec, store::Store& store, std::vector<Job> jobs)
    : spec_(spec), store_(store), jobs_(std::move(jobs)), taken_(jobs_.size(), false) {
  for (const Job& j : jobs_)
    if (!states_.count(j.design_point_id)) evaluate(j.design_point_id);
}

void PrecisionJobs::evaluate(int d) {
  const auto inputs = rule_inputs(store_, d, spec_.realisations_per_point);
  const PrecisionState s = evaluate_precision(spec_.target, spec_.realisations_per_point, inputs);
  const auto before = states_.find(d);
  if (before == states_.end() || before->second.stopped_at != s.stopped_at) store_.set_stopped(d, s.stopped_at);
  states_[d] = s;
}

std::optional<Job> PrecisionJobs::next() {
  while (first_open_ < jobs_.size() && taken_[first_open_]) ++first_open_;
  for (std::size_t k = first_open_; k < jobs_.size(); ++k) {
    if (taken_[k]) continue;
    const PrecisionState& s = states_.at(jobs_[k].design_point_id);
    if (s.complete || jobs_[k].realisation_index >= s.release_below) continue;
    taken_[k] = true;
    ++outstanding_[jobs_[k].design_point_id];
    return jobs_[k];
  }
  return std::nullopt;
}

void PrecisionJobs::finished(const Job& job) {
  // The look's realisations are all finished only once none is outstanding:
  // evaluate then (a read of the design point's rows), not after every result.
  if (--outstanding_[job.design_point_id] <= 0) evaluate(job.design_point_id);
}

}  // namespace sdgfrac::campaign
