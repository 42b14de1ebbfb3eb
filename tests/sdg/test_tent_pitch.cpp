// Causal tent pitching: star order, causality after every pitch, progress to
// the end time without locking on graded and on poor meshes, flat fronts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/tent_pitcher.hpp"
#include "sdgfrac/sdg/tent_scheduler.hpp"
#include "test_tent_pitch_meshes.hpp"

namespace sdgfrac::sdg {
namespace {

constexpr double c_d = 2981.0;  // m/s, docs/design.md, "Problem and defaults"

/// Keeps its own copy of the front and checks every tent against it:
/// causality of every star triangle (independent slope formula), the
/// progress invariant, local minimality, consistency of the tent's data.
class CheckingCallback : public TentSolveCallback {
 public:
  CheckingCallback(const mesh::Mesh& m, const PitchOptions& options, double progress_factor)
      : mesh_(m),
        options_(options),
        slope_(options.safety / options.wave_speed),
        gamma_(progress_factor),
        times_(m.vertex_count(), 0.0) {}

  void solve(const Tent& tent) override {
    ++tents;
    tetrahedra += static_cast<std::int64_t>(tent.triangles.size());
    const int v = tent.vertex;
    if (tent.id != tents - 1) ++bad_ids;
    if (tent.t_bottom != times_[v]) ++bad_bottom;
    if (!(tent.t_top > tent.t_bottom)) ++no_progress;
    if (tent.t_top > options_.end_time) ++above_end;
    for (std::size_t n = 0; n < tent.neighbours.size(); ++n) {
      if (tent.neighbour_times[n] != times_[tent.neighbours[n]]) ++bad_neighbour_time;
      if (tent.t_bottom > times_[tent.neighbours[n]]) ++not_local_minimum;
    }
    times_[v] = tent.t_top;
    min_advance_over_height = std::min(min_advance_over_height, (tent.t_top - tent.t_bottom) / slope_);
    for (int k : tent.triangles) {
      const auto& tri = mesh_.triangles[k];
      const std::array<double, 3> t{times_[tri[0]], times_[tri[1]], times_[tri[2]]};
      const double slope = testing::slope_by_linear_system(mesh_.vertices[tri[0]], mesh_.vertices[tri[1]],
                                                           mesh_.vertices[tri[2]], t[0], t[1], t[2]);
      max_slope_ratio = std::max(max_slope_ratio, slope / slope_);
      // Progress invariant: the lowest vertex raised to the middle one.
      std::array<int, 3> order{0, 1, 2};
      std::sort(order.begin(), order.end(), [&](int a, int b) { return t[a] < t[b]; });
      std::array<double, 3> raised = t;
      raised[order[0]] = t[order[1]];
      const double raised_slope = testing::slope_by_linear_system(
          mesh_.vertices[tri[0]], mesh_.vertices[tri[1]], mesh_.vertices[tri[2]], raised[0], raised[1], raised[2]);
      max_raised_slope_ratio = std::max(max_raised_slope_ratio, raised_slope / (gamma_ * slope_));
    }
  }

  void flat_front(double t) override {
    flat_fronts.push_back(t);
    bool flat = std::all_of(times_.begin(), times_.end(), [t](double x) { return x == t; });
    flat_and_exact.push_back(flat);
  }

  const mesh::Mesh& mesh_;
  PitchOptions options_;
  double slope_, gamma_;
  std::vector<double> times_;
  std::int64_t tents = 0, tetrahedra = 0;
  int bad_ids = 0, bad_bottom = 0, no_progress = 0, above_end = 0, bad_neighbour_time = 0, not_local_minimum = 0;
  double max_slope_ratio = 0.0, max_raised_slope_ratio = 0.0;
  double min_advance_over_height = 1e300;
  std::vector<double> flat_fronts;
  std::vector<bool> flat_and_exact;
};

/// The number of tents if every vertex rose by the tallest tent a flat
/// neighbourhood allows, s * h_v (h_v: its smallest height in its star).
double ideal_tent_count(const mesh::Mesh& m, double end_time, double slope) {
  std::vector<double> h(m.vertex_count(), 1e300);
  for (int k = 0; k < static_cast<int>(m.triangle_count()); ++k) {
    const double twice_area = 2.0 * mesh::triangle_area(m, k);
    for (int i = 0; i < 3; ++i) {
      const auto& tri = m.triangles[k];
      const double opposite = (m.vertices[tri[(i + 1) % 3]] - m.vertices[tri[(i + 2) % 3]]).norm();
      h[tri[i]] = std::min(h[tri[i]], twice_area / opposite);
    }
  }
  double count = 0.0;
  for (double hv : h) count += end_time / (slope * hv);
  return count;
}

void expect_causal_progress_to_end(const mesh::Mesh& m, const PitchOptions& options, const char* name) {
  CheckingCallback check(m, options, default_progress_factor);
  const PitchStatistics stats = advance_front(m, options, check);
  const double ideal = ideal_tent_count(m, options.end_time, options.safety / options.wave_speed);
  std::printf(
      "[ %s ] %zu vertices, %zu triangles: %lld tents (%.2f x ideal), max slope / s = %.15f, "
      "max raised slope / (gamma s) = %.6f\n",
      name, m.vertex_count(), m.triangle_count(), static_cast<long long>(stats.tents), stats.tents / ideal,
      check.max_slope_ratio, check.max_raised_slope_ratio);
  EXPECT_EQ(stats.tents, check.tents);
  EXPECT_EQ(stats.tetrahedra, check.tetrahedra);
  EXPECT_EQ(check.bad_ids, 0);
  EXPECT_EQ(check.bad_bottom, 0);
  EXPECT_EQ(check.bad_neighbour_time, 0);
  EXPECT_EQ(check.no_progress, 0);
  EXPECT_EQ(check.above_end, 0);
  EXPECT_EQ(check.not_local_minimum, 0);
  // Causality of every front triangle after every pitch.
  EXPECT_LE(check.max_slope_ratio, 1.0 + 1e-9);
  // The progress invariant the no-lock argument rests on.
  EXPECT_LE(check.max_raised_slope_ratio, 1.0 + 1e-9);
  // Reached the end time: the last flat front is the end time, exactly flat.
  ASSERT_FALSE(check.flat_fronts.empty());
  EXPECT_EQ(check.flat_fronts.back(), options.end_time);
  EXPECT_TRUE(check.flat_and_exact.back());
  // Bounded work: on average a tent is at least a third of the tallest tent
  // a flat neighbourhood allows (gamma < 1 alone costs a factor 1 / gamma).
  EXPECT_LE(static_cast<double>(stats.tents), 3.0 * ideal);
}

TEST(TentPitch, StarIsCounterClockwiseAndEdgeTrianglesAreLeftAndRight) {
  for (const mesh::Mesh& m :
       {testing::poor_mesh(8, 6, 3.0, 0.6, 0.2, 7), mesh::make_wellbore_mesh({}, {.h_min = 0.02, .h_max = 0.2})}) {
    int closed = 0, open = 0;
    for (int v = 0; v < static_cast<int>(m.vertex_count()); ++v) {
      const VertexStar star = vertex_star(m, v);
      const std::size_t n = star.neighbours.size(), nt = star.triangles.size();
      ASSERT_EQ(nt, static_cast<std::size_t>(m.vertex_triangle_offset[v + 1] - m.vertex_triangle_offset[v]));
      bool on_boundary = false;
      for (int i = m.vertex_edge_offset[v]; i < m.vertex_edge_offset[v + 1]; ++i) {
        on_boundary = on_boundary || m.edges[m.vertex_edges[i]].triangles[1] < 0;
      }
      EXPECT_EQ(star.closed, !on_boundary) << "vertex " << v;
      EXPECT_EQ(n, star.closed ? nt : nt + 1) << "vertex " << v;
      (star.closed ? closed : open)++;
      const mesh::Point& x = m.vertices[v];
      for (std::size_t k = 0; k < nt; ++k) {
        const int a = star.neighbours[k], b = star.neighbours[(k + 1) % n];
        const auto& tri = m.triangles[star.triangles[k]];
        EXPECT_EQ(tri[star.vertex_slot[k]], v);
        EXPECT_EQ(tri[(star.vertex_slot[k] + 1) % 3], a);
        EXPECT_EQ(tri[(star.vertex_slot[k] + 2) % 3], b);
        const mesh::Point pa = m.vertices[a] - x, pb = m.vertices[b] - x;
        EXPECT_GT(pa.x() * pb.y() - pa.y() * pb.x(), 0.0) << "triangle " << k << " of vertex " << v;
      }
      for (std::size_t k = 0; k < n; ++k) {
        const mesh::Edge& e = m.edges[star.edges[k]];
        EXPECT_TRUE((e.vertices[0] == v && e.vertices[1] == star.neighbours[k]) ||
                    (e.vertices[1] == v && e.vertices[0] == star.neighbours[k]));
        // Left of V -> n_k is triangles[k], right is triangles[k-1].
        const int left = (k < nt) ? static_cast<int>(k) : -1;
        const int right = (k > 0) ? static_cast<int>(k) - 1 : (star.closed ? static_cast<int>(nt) - 1 : -1);
        EXPECT_EQ(star.edge_triangles[k][0], left) << "vertex " << v << " edge " << k;
        EXPECT_EQ(star.edge_triangles[k][1], right) << "vertex " << v << " edge " << k;
      }
    }
    EXPECT_GT(closed, 0);
    EXPECT_GT(open, 0);
  }
}

TEST(TentPitch, CausalEveryPitchAndReachesEndTimeOnGradedWellboreMesh) {
  // The paper's domain with a small h at the wall (strong grading 4 mm -> 8 cm).
  const mesh::Mesh m = mesh::make_wellbore_mesh({}, {.h_min = 0.004, .h_max = 0.08});
  PitchOptions options{.wave_speed = c_d, .safety = 0.9, .end_time = 30e-6, .flat_times = {}, .threads = 1};
  expect_causal_progress_to_end(m, options, "wellbore h_min 4 mm");
}

TEST(TentPitch, CausalEveryPitchAndReachesEndTimeOnGradedShearedDistortedMesh) {
  const mesh::Mesh m = testing::poor_mesh(24, 16, 3.0, 0.8, 0.2, 2024);
  double largest = 0.0, smallest = 10.0;
  for (int t = 0; t < static_cast<int>(m.triangle_count()); ++t) {
    largest = std::max(largest, testing::largest_angle(m, t));
    smallest = std::min(smallest, mesh::triangle_min_angle(m, t));
  }
  std::printf("[ poor mesh ] angles from %.3f to %.1f degrees\n", smallest * 180 / std::numbers::pi,
              largest * 180 / std::numbers::pi);
  ASSERT_GT(largest, 150.0 * std::numbers::pi / 180);  // really poor: near-degenerate obtuse slivers
  PitchOptions options{.wave_speed = c_d, .safety = 0.9, .end_time = 3e-4, .flat_times = {}, .threads = 1};
  expect_causal_progress_to_end(m, options, "graded sheared distorted");
}

TEST(TentPitch, CausalEveryPitchAndReachesEndTimeOnObtuseMesh) {
  const mesh::Mesh m = testing::obtuse_mesh(20, 30, 2.0);
  double largest = 0.0;
  for (int t = 0; t < static_cast<int>(m.triangle_count()); ++t)
    largest = std::max(largest, testing::largest_angle(m, t));
  std::printf("[ obtuse mesh ] largest angle %.1f degrees\n", largest * 180 / std::numbers::pi);
  ASSERT_GT(largest, 150.0 * std::numbers::pi / 180);
  PitchOptions options{.wave_speed = c_d, .safety = 1.0, .end_time = 2e-3, .flat_times = {}, .threads = 1};
  expect_causal_progress_to_end(m, options, "obtuse");
}

TEST(TentPitch, FrontIsExactlyFlatAtEveryRequestedFlatTime) {
  const mesh::Mesh m = testing::poor_mesh(10, 10, 2.0, 0.3, 0.2, 11);
  PitchOptions options{.wave_speed = c_d,
                       .safety = 0.9,
                       .end_time = 1e-3,
                       .flat_times = {0.0, 1e-4, 2.5e-4, 2.50001e-4, 7e-4},
                       .threads = 1};
  CheckingCallback check(m, options, default_progress_factor);
  advance_front(m, options, check);
  const std::vector<double> expected{0.0, 1e-4, 2.5e-4, 2.50001e-4, 7e-4, 1e-3};
  EXPECT_EQ(check.flat_fronts, expected);
  for (bool flat : check.flat_and_exact) EXPECT_TRUE(flat);
  EXPECT_LE(check.max_slope_ratio, 1.0 + 1e-9);
}

TEST(TentPitch, PlainCausalityLocksAnObtuseTieButTheProgressConstraintDoesNot) {
  // Triangle V = (0,0), A = (1,0), B = (1.5, 0.5): the angle at A is 135
  // degrees. With tau(V) = tau(A) = 0 and tau(B) = tau_B the front rises
  // across VA with slope tau_B / h_B, h_B = 0.5 (height of B over VA).
  mesh::Mesh m;
  m.vertices = {mesh::Point(0, 0), mesh::Point(1, 0), mesh::Point(1.5, 0.5)};
  m.triangles = {{0, 1, 2}};
  mesh::build_topology(m, {});
  const double s = 1.0 / c_d, h_B = 0.5, h_V = 0.5 / std::sqrt(0.5 * 0.5 + 0.5 * 0.5);
  Front front(m);
  const VertexStar star = vertex_star(m, 0);
  // Critical front (slope exactly s): raising V steepens the triangle
  // (obtuse at A), so causality alone lets the lowest vertex V advance by 0.
  front.set_time(2, s * h_B);
  const auto& g = front.barycentric_gradients(0);
  EXPECT_NEAR(causal_time_limit(g, front.triangle_times(0), 0, s), 0.0, 1e-12 * s * h_B);
  // The progress invariant forbids that state for a tie: the front may be at
  // most gamma s steep there; then V advances at least (1 - gamma) s h_V.
  const double gamma = default_progress_factor;
  front.set_time(2, gamma * s * h_B);
  // h_V: height of V over AB = twice the area / |AB| = 0.5 / |AB|.
  EXPECT_NEAR(1.0 / g[0].norm(), h_V, 1e-15);
  EXPECT_GE(pitch_limit(front, star, 0, s, gamma), (1.0 - gamma) * s * h_V);
}

TEST(TentPitch, EveryVertexEventuallyAdvancesFromTheLowestFirst) {
  // Drive the pitcher directly: the pitched vertex is always the lowest of
  // the whole front (ties by index), and tents alternate over the mesh.
  const mesh::Mesh m = testing::obtuse_mesh(6, 6, 1.5);
  PitchOptions options{.wave_speed = c_d, .safety = 0.9, .end_time = 1e-4, .flat_times = {}, .threads = 1};
  TentPitcher pitcher(m, options);
  Tent tent;
  std::vector<int> pitched(m.vertex_count(), 0);
  for (;;) {
    const std::vector<double> before = pitcher.front().times();
    const auto step = pitcher.next(tent);
    if (step != TentPitcher::Step::tent) {
      if (step == TentPitcher::Step::finished) break;
      continue;
    }
    const auto lowest = std::min_element(before.begin(), before.end());
    ASSERT_EQ(tent.vertex, static_cast<int>(lowest - before.begin()));
    ASSERT_EQ(tent.t_bottom, *lowest);
    ++pitched[tent.vertex];
  }
  for (int count : pitched) EXPECT_GT(count, 0);
  EXPECT_TRUE(pitcher.front().is_flat(1e-4));
}

TEST(TentPitch, VertexOfNoTriangleFollowsTheFlatFronts) {
  mesh::Mesh m;
  m.vertices = {mesh::Point(0, 0), mesh::Point(1, 0), mesh::Point(0, 1), mesh::Point(5, 5)};
  m.triangles = {{0, 1, 2}};
  mesh::build_topology(m, {});
  PitchOptions options{.wave_speed = c_d, .safety = 0.9, .end_time = 1e-3, .flat_times = {4e-4}, .threads = 1};
  CheckingCallback check(m, options, default_progress_factor);
  advance_front(m, options, check);
  EXPECT_EQ(check.flat_fronts, (std::vector<double>{4e-4, 1e-3}));
  TentPitcher pitcher(m, options);
  Tent tent;
  while (pitcher.next(tent) != TentPitcher::Step::flat_front) ASSERT_NE(tent.vertex, 3);
  EXPECT_TRUE(pitcher.front().is_flat(4e-4));
}

TEST(TentPitch, InvalidOptionsAreInputErrors) {
  const mesh::Mesh m = mesh::structured_rectangle(0, 0, 1, 1, 2, 2);
  const PitchOptions good{.wave_speed = c_d, .safety = 0.9, .end_time = 1e-3, .flat_times = {}, .threads = 1};
  auto expect_key = [&](PitchOptions bad, const std::string& key) {
    try {
      TentPitcher pitcher(m, bad);
      ADD_FAILURE() << "no error for " << key;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key(), key);
    }
  };
  EXPECT_NO_THROW(TentPitcher(m, good));
  PitchOptions bad = good;
  bad.wave_speed = 0.0;
  expect_key(bad, "wave_speed");
  bad = good;
  bad.safety = 1.2;
  expect_key(bad, "safety");
  bad = good;
  bad.end_time = -1.0;
  expect_key(bad, "end_time");
  bad = good;
  bad.flat_times = {2e-4, 1e-4};
  expect_key(bad, "flat_times");
  bad = good;
  bad.flat_times = {1e-3};
  expect_key(bad, "flat_times");
  bad = good;
  bad.threads = 0;
  expect_key(bad, "threads");
}

}  // namespace
}  // namespace sdgfrac::sdg
