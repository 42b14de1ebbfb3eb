#pragma once
// Runs one planned realisation and turns whatever happens into an Outcome:
// done with metrics, or failed with a reason (an exception, a non-finite
// value in the result, the per-realisation wall-time limit, cancellation).
#include <atomic>
#include <string>

#include "sdgfrac/campaign/campaign_spec.hpp"
#include "sdgfrac/campaign/design.hpp"
#include "sdgfrac/store/outcome.hpp"

namespace sdgfrac::campaign {

/// Stops a run (Observer::keep_going -> false, so run_realisation throws
/// RunAborted) once `cancel` is set, and measures the wall time since it was
/// made. The wall-time limit (numerics.wall_time_limit, set from [campaign]
/// wall_time_limit by the plan) is the engine's: run_realisation polls it
/// while meshing and per tent and throws RunAborted past it.
class CancelObserver : public Observer {
 public:
  explicit CancelObserver(const std::atomic<bool>* cancel);
  bool keep_going() override;
  double elapsed() const;

 private:
  const std::atomic<bool>* cancel_;
  double start_;
};

/// Reason a result cannot be stored as done ("non-finite metric x = inf",
/// "NaN in /strength"), or empty. NaN metrics mean "not computed" and are
/// allowed (stored as NULL); infinities and NaN in the bulk arrays are not.
std::string result_defect(const RealisationResult& result);

store::Outcome execute_realisation(const RealisationPlan& plan, BulkPolicy bulk, const std::string& host, int rank,
                                   const std::atomic<bool>* cancel = nullptr);

/// This machine's host name.
std::string host_name();

}  // namespace sdgfrac::campaign
