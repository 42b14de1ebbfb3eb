// What a mesh fine only where a run's cracks are would cost, meshed and
// pitched for real (docs/performance.md, "Where the tetrahedra are"): the
// realistic counterpart of analysis/python/adaptive_bound.py's bound, which
// prices everything outside the fine region at zero.
//
//   adaptive_mesh_cost grown=FILE [band=0.025 rate=0.5 merge=0.5e-3 pitch=0.3e-3 c_d=2981 safety=0.9]
//                      [mesh=LAST.h5] [preserve=0|1]
//
// FILE ("adaptive_bound.py --grown FILE" writes it): a first line "t_0 t_1",
// the span of the run's dynamics, then "t x y" per vertex of a grown crack
// edge, in time order. The crack set changes at the growth events; events
// less than `merge` seconds after the first of a group are taken together,
// the whole group's vertices from the group's first time on (so the fine
// region is never smaller than the run's). For each crack set the domain is
// meshed with
//   h(x) = max(h_def(x), min(h_max, h_nuc(x), h_crack(x)))
//   h_nuc(x)   = h_def(x) inside the perforation tips' circle (r <= R), else
//                h_def(R x / |x|) + rate (|x| - R)               (the nucleation zone)
//   h_crack(x) = min over grown vertices y of h_def(y) + rate max(0, |x - y| - band)
// with h_def the default mesh's linear grading, so the mesh is as fine as the
// default one within `band` of every grown vertex and in the nucleation zone,
// and coarsens at `rate` (metres of edge length per metre) away from them.
// Each mesh's causal front is pitched for `pitch` seconds without solving
// (tents do not depend on the solution); its tetrahedra per simulated second,
// integrated over the run's dynamics, against the default mesh's, give the
// speed-up of an ideal h-adaptive run that remeshes at every growth event for
// free and moves its solution for free. The solve costs the same per
// tetrahedron everywhere (docs/performance.md). mesh=LAST.h5 writes the last
// crack set's mesh (with LAST.xdmf; analysis/python/adaptive_mesh_plot.py
// draws it).
//
// preserve=1 builds each mesh as an h-adaptive run would
// (mesh/adaptive_mesh.hpp): the default mesh's own triangles within `band` of
// the nucleation disc and of the grown vertices, and a coarse mesh graded at
// `rate` from that region's boundary elsewhere, instead of meshing the whole
// domain afresh with the size field above.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "key_value_args.hpp"
#include "sdgfrac/mesh/adaptive_mesh.hpp"
#include "sdgfrac/mesh/mesh_output.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/tent_pitcher.hpp"

using namespace sdgfrac;

namespace {

struct Grown {
  double t;
  mesh::Point x;
};

/// Tetrahedra per simulated second of the causal front over `mesh`.
double tetrahedra_rate(const mesh::Mesh& mesh, double pitch_time, double c_d, double safety) {
  const sdg::PitchOptions options{
      .wave_speed = c_d, .safety = safety, .end_time = pitch_time, .flat_times = {}, .threads = 1};
  sdg::TentPitcher pitcher(mesh, options);
  sdg::Tent tent;
  double tetrahedra = 0;
  while (pitcher.next(tent) != sdg::TentPitcher::Step::finished)
    tetrahedra += static_cast<double>(tent.triangles.size());
  return tetrahedra / pitch_time;
}

/// A grown crack vertex y and the default mesh's h_def(y) there.
struct FinePoint {
  mesh::Point y;
  double h;
};

/// The size field of the header comment for the crack vertices `fine`.
double adaptive_size(const mesh::WellboreGeometry& g, const mesh::MeshOptions& def, const std::vector<FinePoint>& fine,
                     double band, double rate, double r_nucleation, const mesh::Point& x) {
  const double h_def = mesh::target_edge_length(g, def, x);
  const double r = x.norm();
  double h =
      r <= r_nucleation ? h_def : mesh::target_edge_length(g, def, x * (r_nucleation / r)) + rate * (r - r_nucleation);
  for (const FinePoint& f : fine) h = std::min(h, f.h + rate * std::max(0.0, (x - f.y).norm() - band));
  return std::max(h_def, std::min(def.h_max, h));
}

}  // namespace

int main(int argc, char** argv) {
  const tools::KeyValues kv = tools::parse_key_values(argc, argv, "adaptive_mesh_cost");
  const auto file = kv.find("grown");
  if (file == kv.end()) {
    std::fprintf(stderr, "adaptive_mesh_cost: grown=FILE is required\n");
    return 2;
  }
  const double band = tools::number(kv, "band", 0.025), rate = tools::number(kv, "rate", 0.5);
  const double merge = tools::number(kv, "merge", 0.5e-3), pitch = tools::number(kv, "pitch", 0.3e-3);
  const double c_d = tools::number(kv, "c_d", 2981.0), safety = tools::number(kv, "safety", 0.9);
  const bool preserve = tools::number(kv, "preserve", 0) != 0;

  std::ifstream in(file->second);
  double t0 = 0, t1 = 0;
  std::vector<Grown> grown;
  if (!(in >> t0 >> t1) || !(t1 > t0)) {
    std::fprintf(stderr, "adaptive_mesh_cost: grown=%s: expected a first line \"t_0 t_1\" with t_1 > t_0\n",
                 file->second.c_str());
    return 2;
  }
  for (Grown e; in >> e.t >> e.x.x() >> e.x.y();) grown.push_back(e);
  if (!in.eof()) {
    std::fprintf(stderr, "adaptive_mesh_cost: grown=%s: expected lines \"t x y\"\n", file->second.c_str());
    return 2;
  }

  const mesh::WellboreGeometry geometry;
  const mesh::MeshOptions def;
  double r_nucleation = 0;  // the perforation tips' circle
  for (int k = 0; k < geometry.perforation_count; ++k)
    r_nucleation = std::max(r_nucleation, (geometry.wellbore_radius + geometry.perforation_length) *
                                              mesh::perforation_direction(geometry, k).norm());

  const mesh::Mesh default_mesh = mesh::make_wellbore_mesh(geometry, def);
  const double default_rate = tetrahedra_rate(default_mesh, pitch, c_d, safety);
  std::printf("# default mesh: %zu triangles, %.4g M tetrahedra per ms\n", default_mesh.triangle_count(),
              default_rate * 1e-9);
  std::printf("# band %.4g m, rate %.3g, merge %.3g ms; dynamics %.4g-%.4g ms\n", band, rate, merge * 1e3, t0 * 1e3,
              t1 * 1e3);
  std::printf(
      "# from [ms]  grown vertices  triangles  smallest angle  M tetrahedra per ms  share of the default  split fine "
      "triangles\n");

  // preserve=1: the grown vertices as default-mesh vertices (they are the default mesh's).
  std::vector<int> grown_vertex;
  auto default_vertex_at = [&default_mesh](const mesh::Point& x) {
    std::size_t best = 0;
    for (std::size_t v = 1; v < default_mesh.vertex_count(); ++v)
      if ((default_mesh.vertices[v] - x).squaredNorm() < (default_mesh.vertices[best] - x).squaredNorm()) best = v;
    return static_cast<int>(best);
  };

  std::vector<FinePoint> fine;
  double cost = 0, from = t0;
  std::size_t next = 0;
  while (true) {
    // The crack set from `from` on: every vertex grown before from + merge.
    for (; next < grown.size() && grown[next].t < from + merge; ++next) {
      fine.push_back({grown[next].x, mesh::target_edge_length(geometry, def, grown[next].x)});
      if (preserve) grown_vertex.push_back(default_vertex_at(grown[next].x));
    }
    mesh::Mesh m;
    int split = 0;  // preserve=1: fine triangles the coarse mesher split
    if (preserve) {
      const std::vector<char> region = mesh::fine_region(default_mesh, r_nucleation, grown_vertex, band);
      mesh::AdaptiveMesh a = mesh::make_adaptive_mesh(default_mesh, region, geometry, def, {.rate = rate});
      m = std::move(a.mesh);
      split = a.split_fine_triangles;
    } else {
      mesh::MeshOptions options = def;
      options.size_field = [&](const mesh::Point& x) {
        return adaptive_size(geometry, def, fine, band, rate, r_nucleation, x);
      };
      m = mesh::make_wellbore_mesh(geometry, options);
    }
    const double rate_now = tetrahedra_rate(m, pitch, c_d, safety);
    const double until = next < grown.size() ? std::max(grown[next].t, from) : t1;
    double angle = 180;
    for (std::size_t t = 0; t < m.triangle_count(); ++t)
      angle = std::min(angle, mesh::triangle_min_angle(m, static_cast<int>(t)) * 180 / std::numbers::pi);
    std::printf("%10.4f  %14zu  %9zu  %14.1f  %19.4f  %.3f  %d\n", from * 1e3, fine.size(), m.triangle_count(), angle,
                rate_now * 1e-9, rate_now / default_rate, split);
    cost += rate_now * (std::min(until, t1) - from);
    if (next >= grown.size() || until >= t1) {
      if (const auto out = kv.find("mesh"); out != kv.end()) mesh::write_mesh_files(out->second, m);
      break;
    }
    from = until;
  }
  std::printf("speed-up of the ideal adaptive run over the default mesh: %.3fx\n", default_rate * (t1 - t0) / cost);
  return 0;
}
