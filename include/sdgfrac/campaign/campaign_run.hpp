#pragma once
// One `sdgfrac campaign` run on rank 0: prepare the store (create, resume, or
// refuse a changed spec), list the pending realisations, and record outcomes
// as they arrive (bulk file first, then one SQLite transaction).
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "sdgfrac/campaign/campaign_spec.hpp"
#include "sdgfrac/campaign/design.hpp"
#include "sdgfrac/campaign/progress.hpp"
#include "sdgfrac/campaign/scheduler.hpp"
#include "sdgfrac/campaign/shared_runs.hpp"
#include "sdgfrac/store/store.hpp"

namespace sdgfrac::campaign {

/// DIR/campaign.lock, held (flock) by the one `sdgfrac campaign` process
/// that may write the store; a second one is refused with InputError
/// instead of redoing the first one's running realisations. Creates DIR.
inline constexpr const char* lock_file_name = "campaign.lock";
class StoreLock {
 public:
  explicit StoreLock(const std::filesystem::path& dir);
  ~StoreLock();
  StoreLock(const StoreLock&) = delete;
  StoreLock& operator=(const StoreLock&) = delete;

 private:
  int fd_ = -1;
};

struct PreparedStore {
  std::optional<store::Store> store;
  bool resumed = false;     ///< the store already held this campaign
  int requeued = 0;         ///< 'running' (and with retry_failed 'failed') realisations queued again
  int crashed = 0;          ///< 'running' realisations that killed the last run with a signal, now failed
  std::string moved_aside;  ///< with start_new: where the old contents went ("" if nothing moved)
};

/// - DIR without a store, empty or absent: creates the store.
/// - DIR with a store of the same campaign (same spec hash): resumes.
/// - DIR with a store of another spec, or non-empty without a store: refused
///   with InputError unless `start_new`, which moves DIR's contents to
///   DIR/previous-<UTC timestamp>/ (nothing is deleted) and creates the store.
PreparedStore prepare_store(const CampaignSpec& spec, const std::filesystem::path& spec_path,
                            const std::filesystem::path& dir, bool start_new, bool retry_failed);

/// The store rows of a new campaign.
store::CampaignRecord campaign_record(const CampaignSpec& spec, const std::filesystem::path& spec_path);
std::vector<store::DesignPointRecord> design_point_records(const std::vector<DesignPoint>& points);
std::vector<store::RealisationRecord> queued_realisations(const CampaignSpec& spec,
                                                          const std::vector<DesignPoint>& points);

/// Queued realisations of the store, in id order.
std::vector<Job> pending_jobs(const store::Store& store);

/// Writes outcomes to the store and keeps the progress display up to date.
class StoreSink : public Sink {
 public:
  /// `shared`: realisations that share the run of an earlier one
  /// (shared_runs.hpp); each is recorded right after the one it shares.
  StoreSink(store::Store& store, Progress* progress, SharedRuns shared = {});
  void started(const Job& job, const std::string& host, int rank, const std::string& started_at) override;
  void finished(store::Outcome&& outcome) override;
  void tick() override;
  int done() const { return done_; }
  int failed() const { return failed_; }

 private:
  store::Store& store_;
  Progress* progress_;
  std::map<std::int64_t, std::vector<std::int64_t>> sharing_;
  int done_ = 0, failed_ = 0, running_ = 0;
};

/// Records every queued realisation whose shared run is already finished
/// (a run killed between the first's record and the copies). Returns how many.
int record_finished_shared(store::Store& store, const SharedRuns& shared);

/// The pending jobs without the realisations that share another's run.
std::vector<Job> jobs_to_run(const std::vector<Job>& pending, const SharedRuns& shared);

}  // namespace sdgfrac::campaign
