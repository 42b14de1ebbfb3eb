#pragma once
// Dispatch of a campaign's realisations with dynamic scheduling (run times
// differ ~100x between ramp times): each free worker takes the next job of
// the source (the pending realisations, longest first: work_estimate.hpp;
// with a precision target, only those up to the next look: precision_jobs.hpp). Workers are threads of this process
// and, under mpirun, the other ranks (rank 0 coordinates and owns the store; each other rank runs one realisation at a
// time and sends its Outcome to rank 0). All calls of the Sink happen on the calling (coordinating) thread.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sdgfrac/campaign/campaign_spec.hpp"
#include "sdgfrac/campaign/design.hpp"
#include "sdgfrac/store/outcome.hpp"

namespace sdgfrac::campaign {

struct Job {
  std::int64_t id = 0;
  int design_point_id = 0;
  int realisation_index = 0;
};

class Sink {
 public:
  virtual ~Sink() = default;
  virtual void started(const Job& job, const std::string& host, int rank, const std::string& started_at) = 0;
  virtual void finished(store::Outcome&& outcome) = 0;
  /// Called about once a second while waiting (progress display).
  virtual void tick() {}
};

/// Where the dispatcher takes its jobs from. next() is called under the
/// dispatcher's lock (never concurrently); finished() on the coordinating
/// thread after the sink recorded the outcome, under the same lock. A source
/// may hold jobs back (a stop rule waiting for a look): the dispatch ends
/// when next() has nothing and no job is in flight.
class JobSource {
 public:
  virtual ~JobSource() = default;
  virtual std::optional<Job> next() = 0;
  virtual void finished(const Job& job) { (void)job; }
};

/// Every job of a list, in its order.
class JobList : public JobSource {
 public:
  explicit JobList(std::vector<Job> jobs) : jobs_(std::move(jobs)) {}
  std::optional<Job> next() override {
    if (next_ >= jobs_.size()) return std::nullopt;
    return jobs_[next_++];
  }

 private:
  std::vector<Job> jobs_;
  std::size_t next_ = 0;
};

struct DispatchOptions {
  int local_workers = 1;  ///< threads of this process running realisations (0 allowed under MPI)
  bool use_mpi = false;   ///< MPI_COMM_WORLD has other ranks: they work too
  int rank = 0;
};

/// Runs every job and reports to the sink. If the sink throws, the running
/// realisations are cancelled (not reported), workers stop, and it rethrows.
void run_jobs(const CampaignSpec& spec, const std::vector<DesignPoint>& points, JobSource& source,
              const DispatchOptions& options, Sink& sink);
/// The same with every job of a list, in its order.
void run_jobs(const CampaignSpec& spec, const std::vector<DesignPoint>& points, const std::vector<Job>& jobs,
              const DispatchOptions& options, Sink& sink);

/// The loop of an MPI worker rank (rank > 0): asks rank 0 for jobs until told to stop.
void run_mpi_worker(const CampaignSpec& spec, const std::vector<DesignPoint>& points, int rank);

/// MPI_COMM_WORLD size when this process was started by mpirun and MPI is
/// initialised, else 1.
int mpi_world_size();
int mpi_world_rank();

/// Initialises MPI only when launched by Open MPI's mpirun (OMPI_COMM_WORLD_SIZE
/// or PMIX_RANK in the environment), so the plain binary needs no MPI runtime.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Rank 0 sends `text` (and ok) to every rank; others receive it. Returns ok.
  bool broadcast(bool ok, std::string& text) const;
  [[noreturn]] void abort(int status) const;

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace sdgfrac::campaign
