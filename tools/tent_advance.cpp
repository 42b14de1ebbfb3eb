// How close the pitcher comes to the tallest tents the front allows
// (docs/performance.md, "Tent pitching near its limit"). Pitches the default
// mesh's causal front without solving and gives, per vertex V, the mean
// advance of its pitches over s h_V, where s = safety / c_d is the causal
// slope and h_V the smallest height of V's star triangles over their edges
// opposite V: raising V alone by s h_V from a flat star makes it exactly
// critical. On a star whose neighbours stand level, a pitch advances by at
// most 2 s h_V (from s h_V below them to s h_V above); the three-level
// pattern of a triangular lattice (each triangle at T, T + d, T + 2 d, its
// lowest vertex raised to T + 3 d, slope sqrt(3) d / h) gives sqrt(3) = 1.73.
//
//   tent_advance [progress=0.75 end=1e-3 c_d=2981 safety=0.9]
#include <algorithm>
#include <cstdio>
#include <vector>

#include "key_value_args.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/tent_pitcher.hpp"

using namespace sdgfrac;

int main(int argc, char** argv) {
  const tools::KeyValues kv = tools::parse_key_values(argc, argv, "tent_advance");
  const double progress = tools::number(kv, "progress", sdg::default_progress_factor);
  const mesh::Mesh m = mesh::make_wellbore_mesh({}, {});
  const sdg::PitchOptions options{.wave_speed = tools::number(kv, "c_d", 2981.0),
                                  .safety = tools::number(kv, "safety", 0.9),
                                  .end_time = tools::number(kv, "end", 1e-3),
                                  .flat_times = {},
                                  .threads = 1};
  sdg::TentPitcher pitcher(m, options, progress);
  std::vector<double> advance(m.vertex_count(), 0.0), pitches(m.vertex_count(), 0.0);
  sdg::Tent tent;
  double tetrahedra = 0;
  while (pitcher.next(tent) != sdg::TentPitcher::Step::finished) {
    advance[static_cast<std::size_t>(tent.vertex)] += tent.t_top - tent.t_bottom;
    pitches[static_cast<std::size_t>(tent.vertex)] += 1;
    tetrahedra += static_cast<double>(tent.triangles.size());
  }
  std::vector<double> ratio;  // mean advance / (s h_V), per pitched vertex
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const sdg::VertexStar& star = pitcher.star(static_cast<int>(v));
    if (star.triangles.empty()) continue;
    double h = 1e300;
    for (std::size_t k = 0; k < star.triangles.size(); ++k) {
      const auto& g = pitcher.front().barycentric_gradients(star.triangles[k]);
      h = std::min(h, 1.0 / g[static_cast<std::size_t>(star.vertex_slot[k])].norm());
    }
    ratio.push_back(advance[v] / pitches[v] / (pitcher.slope() * h));
  }
  std::sort(ratio.begin(), ratio.end());
  auto at = [&ratio](double f) { return ratio[static_cast<std::size_t>(f * static_cast<double>(ratio.size() - 1))]; };
  std::printf(
      "progress %.2f: %.4f M tetrahedra per ms; advance per pitch / (s h_V): min %.3f, 10 %% %.3f, median "
      "%.3f, 90 %% %.3f, max %.3f\n",
      progress, tetrahedra / (options.end_time * 1e3) * 1e-6, ratio.front(), at(0.1), at(0.5), at(0.9), ratio.back());
  return 0;
}
