#include "sdgfrac/campaign/scheduler.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <exception>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>
#include <variant>

#ifdef SDGFRAC_WITH_MPI
#include <mpi.h>
#endif

#include "sdgfrac/campaign/execute.hpp"
#include "sdgfrac/store/store.hpp"

namespace sdgfrac::campaign {

namespace {

enum Tag : int { tag_hello = 1, tag_job = 2, tag_result = 3, tag_stop = 4 };

RealisationPlan plan_for(const CampaignSpec& spec, const std::vector<DesignPoint>& points, const Job& job) {
  return plan_realisation(spec, points.at(job.design_point_id), job.realisation_index);
}

/// The source shared by the worker threads, the MPI feed and the
/// coordinator, with the count of jobs in flight: the dispatch is over when
/// the source has nothing and nothing is in flight (a source may release
/// more jobs when one finishes).
class SharedSource {
 public:
  explicit SharedSource(JobSource& source) : source_(source) {}
  /// A job, or nullopt when there is none now (`over` then says whether
  /// there will never be one).
  std::optional<Job> take(bool& over) {
    std::lock_guard lock(mutex_);
    return take_locked(over);
  }
  /// Blocks until a job is available or the dispatch is over (or cancelled).
  std::optional<Job> wait(const std::atomic<bool>& cancel) {
    std::unique_lock lock(mutex_);
    while (!cancel.load()) {
      bool over = false;
      if (auto job = take_locked(over)) return job;
      if (over) return std::nullopt;
      cv_.wait_for(lock, std::chrono::milliseconds(100));
    }
    return std::nullopt;
  }
  void finished(const Job& job) {
    {
      std::lock_guard lock(mutex_);
      --in_flight_;
      source_.finished(job);
    }
    cv_.notify_all();
  }
  bool over() {
    std::lock_guard lock(mutex_);
    if (peeked_) return false;
    if (in_flight_ > 0) return false;
    peeked_ = source_.next();
    return !peeked_;
  }
  void wake() { cv_.notify_all(); }

 private:
  std::optional<Job> take_locked(bool& over) {
    std::optional<Job> job;
    if (peeked_)
      job.swap(peeked_);
    else
      job = source_.next();
    if (job) ++in_flight_;
    over = !job && in_flight_ == 0;
    return job;
  }
  std::mutex mutex_;
  std::condition_variable cv_;
  JobSource& source_;
  std::optional<Job> peeked_;
  long in_flight_ = 0;
};

struct Started {
  Job job;
  std::string started_at;
};
struct Finished {
  Job job;
  store::Outcome outcome;
};
using Event = std::variant<Started, Finished>;

/// Events from the local worker threads to the coordinating thread.
class EventQueue {
 public:
  void push(Event e) {
    {
      std::lock_guard lock(mutex_);
      events_.push_back(std::move(e));
    }
    cv_.notify_one();
  }
  /// Waits up to `timeout` for events; returns all available.
  std::deque<Event> take(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    cv_.wait_for(lock, timeout, [&] { return !events_.empty(); });
    std::deque<Event> out;
    out.swap(events_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Event> events_;
};

#ifdef SDGFRAC_WITH_MPI
void send_job(int dest, const Job& job) {
  const std::int64_t msg[3] = {job.id, job.design_point_id, job.realisation_index};
  MPI_Send(msg, 3, MPI_INT64_T, dest, tag_job, MPI_COMM_WORLD);
}
void send_stop(int dest) { MPI_Send(nullptr, 0, MPI_CHAR, dest, tag_stop, MPI_COMM_WORLD); }

std::vector<char> receive_bytes(const MPI_Status& probed) {
  int count = 0;
  MPI_Get_count(&probed, MPI_CHAR, &count);
  std::vector<char> buf(static_cast<std::size_t>(count));
  MPI_Recv(buf.data(), count, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  return buf;
}
#endif

}  // namespace

int mpi_world_size() {
#ifdef SDGFRAC_WITH_MPI
  int init = 0;
  MPI_Initialized(&init);
  if (!init) return 1;
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
#else
  return 1;
#endif
}

int mpi_world_rank() {
#ifdef SDGFRAC_WITH_MPI
  int init = 0;
  MPI_Initialized(&init);
  if (!init) return 0;
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
#else
  return 0;
#endif
}

MpiSession::MpiSession() {
#ifdef SDGFRAC_WITH_MPI
  const bool launched = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK");
  if (!launched) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#endif
}

MpiSession::~MpiSession() {
#ifdef SDGFRAC_WITH_MPI
  if (active_) MPI_Finalize();
#endif
}

bool MpiSession::broadcast(bool ok, std::string& text) const {
#ifdef SDGFRAC_WITH_MPI
  if (!active_) return ok;
  std::int64_t head[2] = {ok ? 1 : 0, static_cast<std::int64_t>(text.size())};
  MPI_Bcast(head, 2, MPI_INT64_T, 0, MPI_COMM_WORLD);
  if (rank_ != 0) text.resize(static_cast<std::size_t>(head[1]));
  if (head[1] > 0) MPI_Bcast(text.data(), static_cast<int>(head[1]), MPI_CHAR, 0, MPI_COMM_WORLD);
  return head[0] != 0;
#else
  return ok;
#endif
}

void MpiSession::abort(int status) const {
#ifdef SDGFRAC_WITH_MPI
  if (active_) MPI_Abort(MPI_COMM_WORLD, status);
#endif
  // _Exit, not exit: after a fatal error (a full disk ...) library teardown
  // can crash on the state the error left (HDF5 retries closing a file whose
  // close failed, from its atexit handler). The store needs no teardown: it
  // is consistent after every transaction, as after a kill.
  std::cout.flush();
  std::cerr.flush();
  std::fflush(nullptr);
  std::_Exit(status);
}

void run_jobs(const CampaignSpec& spec, const std::vector<DesignPoint>& points, const std::vector<Job>& jobs,
              const DispatchOptions& options, Sink& sink) {
  JobList list(jobs);
  run_jobs(spec, points, list, options, sink);
}

void run_jobs(const CampaignSpec& spec, const std::vector<DesignPoint>& points, JobSource& job_source,
              const DispatchOptions& options, Sink& sink) {
  SharedSource source(job_source);
  EventQueue events;
  std::atomic<bool> cancel{false};
  const std::string host = host_name();
  const int world = options.use_mpi ? mpi_world_size() : 1;
  const int threads = (world == 1 && options.local_workers < 1) ? 1 : options.local_workers;

  std::vector<std::thread> workers;
  for (int w = 0; w < threads; ++w)
    workers.emplace_back([&] {
      while (!cancel.load()) {
        auto job = source.wait(cancel);
        if (!job) break;
        events.push(Started{*job, store::utc_now()});
        auto outcome = execute_realisation(plan_for(spec, points, *job), spec.bulk, host, options.rank, &cancel);
        events.push(Finished{*job, std::move(outcome)});
      }
    });

  try {
#ifdef SDGFRAC_WITH_MPI
    int remote_active = world - 1;  // ranks not yet told to stop
    std::map<int, std::string> remote_host;
    std::map<int, Job> remote_job;
    std::vector<int> idle;  // ranks waiting for a job the source holds back
    // Gives rank r a job; parks it when the source has none now; stops it
    // when there will be none.
    auto feed = [&](int r) {
      bool over = false;
      if (auto job = source.take(over)) {
        remote_job[r] = *job;
        send_job(r, *job);
        sink.started(*job, remote_host[r], r, store::utc_now());
      } else if (over) {
        remote_job.erase(r);
        send_stop(r);
        --remote_active;
      } else {
        remote_job.erase(r);
        idle.push_back(r);
      }
    };
#endif
    auto last_tick = std::chrono::steady_clock::now();
    while (true) {
      bool polled_mpi = false;
#ifdef SDGFRAC_WITH_MPI
      if (world > 1) {
        int flag = 1;
        MPI_Status st;
        while (true) {
          MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
          if (!flag) break;
          polled_mpi = true;
          auto bytes = receive_bytes(st);
          const int r = st.MPI_SOURCE;
          if (st.MPI_TAG == tag_hello) {
            remote_host[r] = std::string(bytes.begin(), bytes.end());
          } else if (st.MPI_TAG == tag_result) {
            auto outcome = store::decode(bytes);
            sink.finished(std::move(outcome));
            source.finished(remote_job.at(r));
          }
          feed(r);
        }
        // Parked ranks: jobs the last results released, or the end.
        std::vector<int> parked;
        parked.swap(idle);
        for (int r : parked) feed(r);
      }
#endif
      // Local events; with remote ranks, wait briefly so MPI is polled often.
      auto batch =
          events.take(world > 1 ? std::chrono::milliseconds(polled_mpi ? 0 : 1) : std::chrono::milliseconds(500));
      for (auto& e : batch) {
        if (auto* s = std::get_if<Started>(&e)) {
          sink.started(s->job, host, options.rank, s->started_at);
        } else {
          auto& f = std::get<Finished>(e);
          sink.finished(std::move(f.outcome));
          source.finished(f.job);
        }
      }
      const auto now = std::chrono::steady_clock::now();
      if (now - last_tick > std::chrono::seconds(1)) {
        sink.tick();
        last_tick = now;
      }
      if (source.over()) {
#ifdef SDGFRAC_WITH_MPI
        if (remote_active > 0) {
          for (int r : idle) feed(r);
          idle.clear();
          if (remote_active > 0) continue;
        }
#endif
        break;
      }
    }
  } catch (...) {
    cancel.store(true);
    source.wake();
    for (auto& t : workers) t.join();
    throw;  // MPI ranks are aborted by the caller
  }
  source.wake();
  for (auto& t : workers) t.join();
}

void run_mpi_worker(const CampaignSpec& spec, const std::vector<DesignPoint>& points, int rank) {
#ifdef SDGFRAC_WITH_MPI
  const std::string host = host_name();
  MPI_Send(host.data(), static_cast<int>(host.size()), MPI_CHAR, 0, tag_hello, MPI_COMM_WORLD);
  while (true) {
    MPI_Status st;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    if (st.MPI_TAG == tag_stop) {
      MPI_Recv(nullptr, 0, MPI_CHAR, 0, tag_stop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      return;
    }
    std::int64_t msg[3];
    MPI_Recv(msg, 3, MPI_INT64_T, 0, tag_job, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const Job job{msg[0], static_cast<int>(msg[1]), static_cast<int>(msg[2])};
    const auto outcome = execute_realisation(plan_for(spec, points, job), spec.bulk, host, rank);
    const auto bytes = store::encode(outcome);
    MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, 0, tag_result, MPI_COMM_WORLD);
  }
#else
  (void)spec;
  (void)points;
  (void)rank;
#endif
}

}  // namespace sdgfrac::campaign
