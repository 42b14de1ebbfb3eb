// Do tents repeat? If the front's times were kept on a grid of step
// Delta = 2^-q s, a tent would be fixed by its vertex and the integer offsets
// of its top and its neighbours' times from its bottom, and a crack-free
// tent's factorised system (the LU of its D_k and its capacitance matrix,
// about 60 % of the solve, docs/performance.md) could be cached and reused
// whenever the same tent came again. This pitches the default mesh's causal
// front that way, without solving, and counts how often a tent's key has
// been seen before (docs/performance.md, "Tent pitching near its limit").
//
//   tent_recurrence [q=21 end=2e-3 c_d=2981 safety=0.9 progress=0.75]
//
// Each pitch is the pitcher's (lowest vertex first, the bound of
// tent_pitcher.hpp), rounded down to the grid. Prints, at eighths of `end`,
// the tents, the distinct keys, the tetrahedra per simulated ms and the
// share of the tetrahedra whose tent had been seen before.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <queue>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "key_value_args.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/tent_pitcher.hpp"

using namespace sdgfrac;

int main(int argc, char** argv) {
  const tools::KeyValues kv = tools::parse_key_values(argc, argv, "tent_recurrence");
  const int q = static_cast<int>(tools::number(kv, "q", 21));
  const double end = tools::number(kv, "end", 2e-3);
  const double slope = sdg::causal_slope(tools::number(kv, "c_d", 2981.0), tools::number(kv, "safety", 0.9));
  const double progress = tools::number(kv, "progress", sdg::default_progress_factor);
  const double delta = std::ldexp(1.0, -q);

  const mesh::Mesh m = mesh::make_wellbore_mesh({}, {});
  sdg::Front front(m, 0.0);
  std::vector<sdg::VertexStar> stars;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) stars.push_back(sdg::vertex_star(m, static_cast<int>(v)));
  std::vector<std::int64_t> k(m.vertex_count(), 0);  // tau(v) = k(v) delta
  using Entry = std::pair<std::int64_t, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (std::size_t v = 0; v < m.vertex_count(); ++v)
    if (!stars[v].triangles.empty()) queue.emplace(0, static_cast<int>(v));

  std::unordered_map<std::string, std::int64_t> seen;
  std::int64_t tents = 0;
  double tetrahedra = 0, repeated = 0;
  const auto k_end = static_cast<std::int64_t>(std::floor(end / delta));
  std::int64_t next_report = k_end / 8;
  while (!queue.empty()) {
    // (named copies, not a structured binding: the lambda below captures them, which clang 14 cannot)
    const std::int64_t k_old = queue.top().first;
    const int v = queue.top().second;
    queue.pop();
    if (k_old >= k_end) continue;
    const sdg::VertexStar& star = stars[static_cast<std::size_t>(v)];
    auto k_new = static_cast<std::int64_t>(std::floor(sdg::pitch_limit(front, star, v, slope, progress) / delta));
    k_new = std::min(k_new, k_end);
    auto causal = [&](std::int64_t at) {
      front.set_time(v, static_cast<double>(at) * delta);
      bool ok = true;
      for (int t : star.triangles) ok = ok && front.slope(t) <= slope;
      front.set_time(v, static_cast<double>(k_old) * delta);
      return ok;
    };
    while (k_new > k_old && !causal(k_new)) --k_new;
    if (k_new <= k_old) {
      std::fprintf(stderr, "tent_recurrence: q=%d: vertex %d locked at t = %.6g s (the grid is too coarse)\n", q, v,
                   static_cast<double>(k_old) * delta);
      return 1;
    }
    std::string key;
    auto put = [&key](std::int64_t x) { key.append(reinterpret_cast<const char*>(&x), sizeof x); };
    put(v);
    put(k_new - k_old);
    for (int n : star.neighbours) put(k[static_cast<std::size_t>(n)] - k_old);
    const auto n_tets = static_cast<double>(star.triangles.size());
    if (++seen[key] > 1) repeated += n_tets;
    tetrahedra += n_tets;
    ++tents;
    k[static_cast<std::size_t>(v)] = k_new;
    front.set_time(v, static_cast<double>(k_new) * delta);
    queue.emplace(k_new, v);
    if (k_old >= next_report) {
      const double t = static_cast<double>(k_old) * delta;
      std::printf("t = %.3f ms: %lld tents, %zu distinct, %.3f M tetrahedra per ms, %.3f of them repeated\n", t * 1e3,
                  static_cast<long long>(tents), seen.size(), tetrahedra / (t * 1e3) * 1e-6, repeated / tetrahedra);
      next_report += k_end / 8;
    }
  }
  std::printf(
      "q = %d (Delta = %.4g us), %.3g ms: %lld tents, %zu distinct (%.2f tents per key), %.4f M tetrahedra "
      "per ms, %.4f of them repeated\n",
      q, delta * 1e6, end * 1e3, static_cast<long long>(tents), seen.size(),
      static_cast<double>(tents) / static_cast<double>(seen.size()), tetrahedra / (end * 1e3) * 1e-6,
      repeated / tetrahedra);
  return 0;
}
