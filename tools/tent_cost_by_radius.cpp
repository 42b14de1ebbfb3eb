// Where the tent solve's work lies on a wellbore mesh: the tetrahedra of the
// causal front's tents (geometry only, no solve: the pitch sequence of a run
// depends only on the mesh, c_d, the safety and the flat times), grouped by
// the distance of the tent's vertex from the wellbore axis. The solve costs
// the same per tetrahedron everywhere (docs/performance.md), so the shares
// are the shares of a run's time, and they bound what a mesh kept fine only
// within a radius R (h-adaptivity, docs/design.md) could save
// (docs/performance.md, "Where the tetrahedra are").
//
//   tent_cost_by_radius [h_min=0.0125 h_max=0.1 end=50e-6 safety=0.9 c_d=2981] [vertices=FILE]
//
// Prints one line per radius r: the shares of vertices, triangles (by
// centroid) and tetrahedra within r, and the speed-up 1 / share(r) that a
// mesh costing nothing beyond r would give. With vertices=FILE it also
// writes "x y tetrahedra" per vertex (analysis/python/adaptive_bound.py).
#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <vector>

#include "key_value_args.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/tent_pitcher.hpp"

using namespace sdgfrac;

int main(int argc, char** argv) {
  const tools::KeyValues kv = tools::parse_key_values(argc, argv, "tent_cost_by_radius");
  mesh::MeshOptions options;
  options.h_min = tools::number(kv, "h_min", options.h_min);
  options.h_max = tools::number(kv, "h_max", options.h_max);
  const mesh::Mesh m = mesh::make_wellbore_mesh({}, options);

  const sdg::PitchOptions pitch{.wave_speed = tools::number(kv, "c_d", 2981.0),
                                .safety = tools::number(kv, "safety", 0.9),
                                .end_time = tools::number(kv, "end", 50e-6),
                                .flat_times = {},
                                .threads = 1};
  sdg::TentPitcher pitcher(m, pitch);
  std::vector<double> tetrahedra(m.vertex_count(), 0.0);  // per tent vertex
  sdg::Tent tent;
  while (pitcher.next(tent) != sdg::TentPitcher::Step::finished)
    tetrahedra[static_cast<std::size_t>(tent.vertex)] += static_cast<double>(tent.triangles.size());

  double total = 0;
  for (double n : tetrahedra) total += n;
  std::printf(
      "# %zu vertices, %zu triangles, %.0f tetrahedra in %.3g s (%.3f tents per vertex per us)\n", m.vertex_count(),
      m.triangle_count(), total, pitch.end_time,
      static_cast<double>(pitcher.tents_pitched()) / static_cast<double>(m.vertex_count()) / (pitch.end_time * 1e6));
  std::vector<double> centroid_r;  // distance of each triangle's centroid from the axis
  for (const std::array<int, 3>& t : m.triangles)
    centroid_r.push_back(((m.vertices[static_cast<std::size_t>(t[0])] + m.vertices[static_cast<std::size_t>(t[1])] +
                           m.vertices[static_cast<std::size_t>(t[2])]) /
                          3.0)
                             .norm());
  std::printf("# r [m]  vertices  triangles  tetrahedra  1/share\n");
  for (double r : {0.125, 0.15, 0.2, 0.25, 0.3, 0.4, 0.5, 0.6, 0.8, 1.0, 1.5}) {
    double vertices = 0, tets = 0;
    for (std::size_t v = 0; v < m.vertex_count(); ++v)
      if (m.vertices[v].norm() <= r) vertices += 1, tets += tetrahedra[v];
    const auto triangles =
        static_cast<double>(std::count_if(centroid_r.begin(), centroid_r.end(), [r](double c) { return c <= r; }));
    std::printf("%7.3f  %8.3f  %9.3f  %10.3f  %7.2f\n", r, vertices / static_cast<double>(m.vertex_count()),
                triangles / static_cast<double>(m.triangle_count()), tets / total, total / tets);
  }
  if (const auto it = kv.find("vertices"); it != kv.end()) {
    std::ofstream out(it->second);
    out.precision(17);
    for (std::size_t v = 0; v < m.vertex_count(); ++v)
      out << m.vertices[v].x() << ' ' << m.vertices[v].y() << ' ' << tetrahedra[v] << '\n';
    if (!out) {
      std::fprintf(stderr, "tent_cost_by_radius: cannot write vertices=%s\n", it->second.c_str());
      return 2;
    }
  }
  return 0;
}
