#include "sdgfrac/sdg/tent_scheduler.hpp"

#include <chrono>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <queue>
#include <thread>

#include "sdgfrac/sdg/tent_pitcher.hpp"

namespace sdgfrac::sdg {

namespace {

using Clock = std::chrono::steady_clock;

constexpr int batch_size = 64;                     // tents pitched between polls of keep_going()
constexpr std::int64_t window_size = tent_window;  // tents pitched but not yet retired (memory bound)
constexpr double progress_period = 0.5;            // [s] of wall time between progress() calls

/// Calls progress() about every progress_period seconds.
class ProgressReporter {
 public:
  explicit ProgressReporter(TentSolveCallback& callback) : callback_(callback), last_(Clock::now()) {}
  void poll(double min_time, std::int64_t done) {
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_).count() >= progress_period) {
      last_ = now;
      callback_.progress(min_time, done);
    }
  }
  void final(double min_time, std::int64_t done) { callback_.progress(min_time, done); }

 private:
  TentSolveCallback& callback_;
  Clock::time_point last_;
};

/// One thread: pitch, solve, pitch, ... in the pitch order.
PitchStatistics run_serial(TentPitcher& pitcher, TentSolveCallback& callback) {
  PitchStatistics stats;
  ProgressReporter reporter(callback);
  Tent tent;
  for (int in_batch = 0;; ++in_batch) {
    if (in_batch == batch_size) {
      in_batch = 0;
      reporter.poll(pitcher.min_time(), stats.tents);
      if (!callback.keep_going()) break;
    }
    const TentPitcher::Step step = pitcher.next(tent);
    if (step == TentPitcher::Step::finished) break;
    if (step == TentPitcher::Step::flat_front) {
      callback.flat_front(pitcher.flat_time());
      if (!callback.keep_going()) break;  // a stop asked for at the flat front ends the run on it
      continue;
    }
    callback.solve(tent);
    ++stats.tents;
    stats.tetrahedra += static_cast<std::int64_t>(tent.triangles.size());
  }
  reporter.final(pitcher.min_time(), stats.tents);
  return stats;
}

/// Several threads: the calling thread pitches tents into a window of slots
/// and records the dependency graph; threads - 1 workers, and the calling
/// thread whenever the window is full, solve the tents whose predecessors
/// have all completed, earliest id first.
class ParallelRun {
 public:
  ParallelRun(const mesh::Mesh& mesh, TentPitcher& pitcher, TentSolveCallback& callback, int threads)
      : pitcher_(pitcher),
        callback_(callback),
        threads_(threads),
        slots_(static_cast<std::size_t>(window_size)),
        last_touch_(mesh.triangle_count(), -1) {}

  PitchStatistics run() {
    std::vector<std::thread> workers;
    // Whatever happens below, stop and join the workers before leaving.
    struct Joiner {
      ParallelRun& run;
      std::vector<std::thread>& workers;
      ~Joiner() {
        {
          std::lock_guard<std::mutex> lock(run.mutex_);
          run.stop_ = true;
        }
        run.work_cv_.notify_all();
        for (auto& w : workers) w.join();
      }
    } joiner{*this, workers};
    // The calling thread is one of the `threads_` solvers: it solves ready
    // tents whenever the window is full or it waits for a flat front.
    for (int i = 1; i < threads_; ++i) workers.emplace_back([this] { work(); });

    ProgressReporter reporter(callback_);
    bool finished = false;
    while (!finished) {
      // 1. Room in the window for a batch.
      std::int64_t room;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        help_until(lock, [this] {
          retire();
          return next_id_ - oldest_ <= window_size - batch_size;
        });
        room = window_size - (next_id_ - oldest_);
      }
      // 2. Pitch into free slots (no worker looks at them yet).
      std::int64_t pitched = 0;
      TentPitcher::Step step = TentPitcher::Step::tent;
      while (pitched < std::min<std::int64_t>(room, batch_size)) {
        step = pitcher_.next(slot(next_id_ + pitched).tent);
        if (step != TentPitcher::Step::tent) break;
        ++pitched;
      }
      // 3. Register them in the dependency graph.
      {
        std::lock_guard<std::mutex> lock(mutex_);
        for (std::int64_t k = 0; k < pitched; ++k) enqueue(next_id_++);
      }
      // 4. Flat front: everything below must be solved first.
      if (step != TentPitcher::Step::tent) {
        drain();
        if (step == TentPitcher::Step::flat_front) {
          callback_.flat_front(pitcher_.flat_time());
        } else {
          finished = true;
        }
      }
      std::int64_t done;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        done = completed_;
      }
      reporter.poll(pitcher_.min_time(), done);
      if (!finished && !callback_.keep_going()) {
        drain();
        finished = true;
      }
    }
    PitchStatistics stats;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stats.tents = completed_;
      stats.tetrahedra = tetrahedra_;
    }
    reporter.final(pitcher_.min_time(), stats.tents);
    return stats;
  }

 private:
  struct Slot {
    Tent tent;
    int waiting = 0;  // predecessors not yet completed
    bool done = true;
    std::vector<std::int64_t> successors;  // tents waiting for this one
  };

  Slot& slot(std::int64_t id) { return slots_[static_cast<std::size_t>(id % window_size)]; }

  // --- everything below runs with mutex_ held, except solve() in work() ---

  /// Adds tent `id` (already pitched into its slot) to the graph: it waits
  /// for the last earlier tent on each triangle of its star.
  void enqueue(std::int64_t id) {
    Slot& s = slot(id);
    s.done = false;
    s.waiting = 0;
    s.successors.clear();
    std::int64_t predecessors[64];
    int count = 0;
    for (int triangle : s.tent.triangles) {
      std::int64_t& last = last_touch_[static_cast<std::size_t>(triangle)];
      const std::int64_t p = last;
      last = id;
      if (p < oldest_ || slot(p).done) continue;  // retired or completed
      bool seen = false;
      for (int j = 0; j < count; ++j) seen = seen || predecessors[j] == p;
      if (seen) continue;
      if (count < 64) predecessors[count++] = p;
      slot(p).successors.push_back(id);
      ++s.waiting;
    }
    if (s.waiting == 0) {
      ready_.push(id);
      work_cv_.notify_one();
    }
  }

  /// Advances oldest_ past completed tents, freeing their slots.
  void retire() {
    while (oldest_ < next_id_ && slot(oldest_).done) ++oldest_;
  }

  /// The calling thread: solves ready tents until `done()` holds, sleeping
  /// only when nothing is ready. Rethrows a worker's exception.
  template <class Predicate>
  void help_until(std::unique_lock<std::mutex>& lock, Predicate done) {
    for (;;) {
      if (error_) std::rethrow_exception(error_);
      if (done()) return;
      if (solve_one(lock, false)) continue;
      coordinator_waiting_ = true;
      coordinator_cv_.wait(lock, [&] { return error_ || !ready_.empty() || done(); });
      coordinator_waiting_ = false;
    }
  }

  /// Waits until every registered tent has completed.
  void drain() {
    std::unique_lock<std::mutex> lock(mutex_);
    help_until(lock, [this] { return completed_ == next_id_; });
    retire();
  }

  /// Solves the earliest ready tent, if any (called with the lock held; it
  /// is released during solve()). A solve's exception is recorded in error_
  /// and rethrown.
  bool solve_one(std::unique_lock<std::mutex>& lock, bool worker) {
    if (ready_.empty()) return false;
    const std::int64_t id = ready_.top();
    ready_.pop();
    Slot& s = slot(id);
    lock.unlock();
    try {
      callback_.solve(s.tent);
    } catch (...) {
      lock.lock();
      if (!error_) error_ = std::current_exception();
      coordinator_cv_.notify_one();
      work_cv_.notify_all();
      throw;
    }
    lock.lock();
    s.done = true;
    ++completed_;
    tetrahedra_ += static_cast<std::int64_t>(s.tent.triangles.size());
    int woken = 0;
    for (std::int64_t successor : s.successors) {
      if (--slot(successor).waiting == 0) {
        ready_.push(successor);
        // A worker takes one of the new tents itself; wake others for the rest.
        if (!worker || woken++ > 0) work_cv_.notify_one();
      }
    }
    if (coordinator_waiting_) coordinator_cv_.notify_one();
    return true;
  }

  void work() {
    std::unique_lock<std::mutex> lock(mutex_);
    for (;;) {
      work_cv_.wait(lock, [this] { return stop_ || error_ || !ready_.empty(); });
      if (stop_ || error_) return;
      try {
        solve_one(lock, true);
      } catch (...) {
        return;  // recorded in error_; the calling thread rethrows it
      }
    }
  }

  TentPitcher& pitcher_;
  TentSolveCallback& callback_;
  const int threads_;
  std::vector<Slot> slots_;
  std::vector<std::int64_t> last_touch_;  // per triangle: last tent whose star holds it (coordinator only)

  std::mutex mutex_;
  std::condition_variable work_cv_, coordinator_cv_;
  std::priority_queue<std::int64_t, std::vector<std::int64_t>, std::greater<std::int64_t>> ready_;
  std::int64_t next_id_ = 0;  // next tent id to register
  std::int64_t oldest_ = 0;   // oldest tent id not yet retired
  std::int64_t completed_ = 0;
  std::int64_t tetrahedra_ = 0;
  bool stop_ = false;
  bool coordinator_waiting_ = false;
  std::exception_ptr error_;
};

}  // namespace

PitchStatistics advance_front(const mesh::Mesh& mesh, const PitchOptions& options, TentSolveCallback& callback) {
  const auto start = Clock::now();
  TentPitcher pitcher(mesh, options);
  PitchStatistics stats;
  if (options.threads == 1) {
    stats = run_serial(pitcher, callback);
  } else {
    ParallelRun run(mesh, pitcher, callback, options.threads);
    stats = run.run();
  }
  stats.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return stats;
}

}  // namespace sdgfrac::sdg
