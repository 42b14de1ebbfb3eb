// The parallel tent scheduler: the tent sequence does not depend on the thread
// count, solves respect the dependency graph, results are identical for 1 and
// 2 threads, flat fronts come after everything below them.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <mutex>
#include <stdexcept>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/tent_scheduler.hpp"
#include "test_tent_pitch_meshes.hpp"

namespace sdgfrac::sdg {
namespace {

constexpr double c_d = 2981.0;

struct TentRecord {
  int vertex = -1;
  double t_bottom = 0, t_top = 0;
  std::vector<double> neighbour_times;
  std::vector<int> triangles;
  bool operator==(const TentRecord&) const = default;
};

/// Records every tent by id (thread-safe).
class RecordingCallback : public TentSolveCallback {
 public:
  void solve(const Tent& tent) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (records.size() <= static_cast<std::size_t>(tent.id)) records.resize(tent.id + 1);
    records[tent.id] = {tent.vertex, tent.t_bottom, tent.t_top, tent.neighbour_times, tent.triangles};
  }
  void flat_front(double t) override { flats.push_back(t); }
  void progress(double, std::int64_t done) override { last_progress = done; }
  std::vector<TentRecord> records;
  std::vector<double> flats;
  std::int64_t last_progress = -1;
  std::mutex mutex_;
};

PitchOptions options_for(int threads, double end_time = 2e-4) {
  return PitchOptions{
      .wave_speed = c_d, .safety = 0.9, .end_time = end_time, .flat_times = {5e-5, 1e-4}, .threads = threads};
}

const mesh::Mesh& test_mesh() {
  static const mesh::Mesh m = mesh::make_wellbore_mesh({}, {.h_min = 0.02, .h_max = 0.1});
  return m;
}

TEST(TentSched, TentSequenceIsIdenticalForOneAndTwoThreadsAndRepeatedRuns) {
  const mesh::Mesh& m = test_mesh();
  RecordingCallback one, two, two_again, three;
  const PitchStatistics s1 = advance_front(m, options_for(1), one);
  const PitchStatistics s2 = advance_front(m, options_for(2), two);
  advance_front(m, options_for(2), two_again);
  advance_front(m, options_for(3), three);
  ASSERT_GT(s1.tents, 1000);
  EXPECT_EQ(s1.tents, s2.tents);
  EXPECT_EQ(s1.tetrahedra, s2.tetrahedra);
  EXPECT_EQ(static_cast<std::int64_t>(one.records.size()), s1.tents);
  EXPECT_TRUE(one.records == two.records);
  EXPECT_TRUE(two.records == two_again.records);
  EXPECT_TRUE(one.records == three.records);
  const std::vector<double> flats{5e-5, 1e-4, 2e-4};
  EXPECT_EQ(one.flats, flats);
  EXPECT_EQ(two.flats, flats);
  EXPECT_EQ(two.last_progress, s2.tents);
}

/// Checks, at the start of every solve, that every earlier tent whose star
/// shares a triangle has finished and that no such tent runs at the same
/// time; also computes an order-dependent "solution" per triangle.
class DependencyCheckingCallback : public TentSolveCallback {
 public:
  DependencyCheckingCallback(const mesh::Mesh& m, const std::vector<TentRecord>& sequence)
      : sequence_(sequence),
        finished_(sequence.size()),
        busy_(m.triangle_count()),
        value_(m.triangle_count(), 0.0),
        last_toucher_(m.triangle_count(), -1),
        predecessors_(sequence.size()) {
    for (auto& f : finished_) f.store(false);
    for (auto& b : busy_) b.store(0);
    // Independent of the scheduler: from the serial sequence, the earlier
    // tents sharing a triangle with each tent.
    for (std::size_t id = 0; id < sequence.size(); ++id) {
      for (int k : sequence[id].triangles) {
        if (last_toucher_[k] >= 0) predecessors_[id].push_back(last_toucher_[k]);
        last_toucher_[k] = static_cast<std::int64_t>(id);
      }
    }
  }

  void solve(const Tent& tent) override {
    const auto id = static_cast<std::size_t>(tent.id);
    if (id >= sequence_.size() || sequence_[id].vertex != tent.vertex) ++wrong_tent;
    for (std::int64_t p : predecessors_[id]) {
      if (!finished_[static_cast<std::size_t>(p)].load(std::memory_order_acquire)) ++started_too_early;
    }
    // Bounded window: everything tent_window tents back has completed.
    if (tent.id >= tent_window && !finished_[id - tent_window].load(std::memory_order_acquire)) ++outside_window;
    for (int k : tent.triangles) {
      if (busy_[k].fetch_add(1) != 0) ++overlapping;
    }
    const int now = ++running_;
    int seen = max_running_.load();
    while (now > seen && !max_running_.compare_exchange_weak(seen, now)) {
    }
    // Order-dependent update: every star triangle gets a function of all of
    // them and of the tent (like a tent solve reading its inflow).
    double sum = 0.0;
    for (int k : tent.triangles) sum += value_[k];
    for (std::size_t j = 0; j < tent.triangles.size(); ++j) {
      double& v = value_[tent.triangles[j]];
      v = std::sin(1.3 * v + 0.7 * sum + 1e3 * tent.t_top + 0.01 * static_cast<double>(j));
    }
    // A little work so that independent tents overlap in time.
    volatile double x = 0.0;
    for (int i = 0; i < 200; ++i) x = x + std::sqrt(static_cast<double>(i));
    --running_;
    for (int k : tent.triangles) busy_[k].fetch_sub(1);
    finished_[id].store(true, std::memory_order_release);
  }

  void flat_front(double t) override {
    for (std::size_t id = 0; id < sequence_.size(); ++id) {
      const bool below = sequence_[id].t_top <= t;
      if (below != finished_[id].load()) ++flat_front_mismatch;
    }
  }

  const std::vector<TentRecord>& sequence_;
  std::vector<std::atomic<bool>> finished_;
  std::vector<std::atomic<int>> busy_;
  std::vector<double> value_;
  std::vector<std::int64_t> last_toucher_;
  std::vector<std::vector<std::int64_t>> predecessors_;
  std::atomic<int> wrong_tent{0}, started_too_early{0}, overlapping{0}, flat_front_mismatch{0}, outside_window{0};
  std::atomic<int> running_{0}, max_running_{0};
};

TEST(TentSched, SolvesRespectTheDependencyGraphStayInTheWindowAndGiveIdenticalNumbers) {
  const mesh::Mesh& m = test_mesh();
  RecordingCallback serial;
  advance_front(m, options_for(1), serial);
  DependencyCheckingCallback one(m, serial.records), two(m, serial.records);
  advance_front(m, options_for(1), one);
  advance_front(m, options_for(2), two);
  std::printf("[ sched ] %zu tents, at most %d solves at once with 2 threads\n", serial.records.size(),
              two.max_running_.load());
  for (const auto* run : {&one, &two}) {
    EXPECT_EQ(run->wrong_tent.load(), 0);
    EXPECT_EQ(run->started_too_early.load(), 0);
    EXPECT_EQ(run->overlapping.load(), 0);
    EXPECT_EQ(run->flat_front_mismatch.load(), 0);
    EXPECT_EQ(run->outside_window.load(), 0);
    for (const auto& f : run->finished_) EXPECT_TRUE(f.load());
  }
  // Bitwise identical order-dependent results.
  ASSERT_EQ(one.value_.size(), two.value_.size());
  EXPECT_EQ(std::memcmp(one.value_.data(), two.value_.data(), one.value_.size() * sizeof(double)), 0);
}

TEST(TentSched, IndependentTentsDoNotShareATriangle) {
  // The dependency relation is "stars share a triangle", which for a
  // conforming mesh is "same vertex or neighbours".
  const mesh::Mesh& m = test_mesh();
  for (int v = 0; v < static_cast<int>(m.vertex_count()); ++v) {
    std::vector<bool> near(m.vertex_count(), false);
    near[v] = true;
    for (int i = m.vertex_neighbour_offset[v]; i < m.vertex_neighbour_offset[v + 1]; ++i)
      near[m.vertex_neighbours[i]] = true;
    for (int i = m.vertex_triangle_offset[v]; i < m.vertex_triangle_offset[v + 1]; ++i) {
      for (int w : m.triangles[m.vertex_triangles[i]]) EXPECT_TRUE(near[w]);
    }
  }
}

class StoppingCallback : public TentSolveCallback {
 public:
  void solve(const Tent&) override { ++solved; }
  bool keep_going() override { return solved.load() < 500; }
  std::atomic<std::int64_t> solved{0};
  int flats = 0;
  void flat_front(double) override { ++flats; }
};

TEST(TentSched, KeepGoingFalseStopsTheRunEarly) {
  const mesh::Mesh& m = test_mesh();
  for (int threads : {1, 2}) {
    StoppingCallback stop;
    PitchOptions options = options_for(threads, 1e-2);
    options.flat_times.clear();
    const PitchStatistics stats = advance_front(m, options, stop);
    EXPECT_EQ(stats.tents, stop.solved.load());
    EXPECT_GE(stats.tents, 500);
    EXPECT_LT(stats.tents, 500 + 2048);  // stops within a batch and a window
    EXPECT_EQ(stop.flats, 0);
  }
}

class ThrowingCallback : public TentSolveCallback {
 public:
  void solve(const Tent& tent) override {
    if (tent.id == 300) throw std::runtime_error("solve failed on purpose");
  }
};

TEST(TentSched, AnExceptionInSolveStopsTheRunAndIsRethrown) {
  const mesh::Mesh& m = test_mesh();
  for (int threads : {1, 2}) {
    ThrowingCallback fail;
    EXPECT_THROW(advance_front(m, options_for(threads), fail), std::runtime_error);
  }
}

}  // namespace
}  // namespace sdgfrac::sdg
