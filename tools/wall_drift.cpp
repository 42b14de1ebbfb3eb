// Wall stress under a ramped and held wellbore pressure, no fracture: the
// history of the wall-vertex error against the static solution
// (docs/verification-sdg.md, "Wall stress under a held pressure").
//
//   wall_drift [key=value ...]
//     h_min=0.025 h_max=0.2 order=1 ramp=5e-3 pressure=10e6 end=20e-3
//     every=1e-3 safety=0.9 in_situ=0 ratio=1 threads=1
//     initial=kirsch|lame wall=curved|chord|... profile=0 vertices=0 on_circle=1
//     project=0 (the compatibility projection's interval [s]; 0: none)
//     mesh_seed=0 (mesh.perturbation_seed: random Steiner points, another mesh)
//     split_fans=1 (mesh.split_wall_fans: no wall vertex with a two-triangle star; 0: the old mesh)
//
// Prints one line per flat front: time, max and RMS wall-vertex hoop error
// relative to p, mean wall hoop stress / p, RMS error of the first ring of
// cells / p, max |v|. Reference: the static state at p(t) of the square with
// the hole (engine/static_reference.hpp: Kirsch + p (Lame + a P2 correction)).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "key_value_args.hpp"
#include "sdgfrac/engine/static_reference.hpp"
#include "sdgfrac/fracture/crack_growth.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/kirsch.hpp"

using namespace sdgfrac;
using namespace sdgfrac::sdg;

namespace {

/// Polar stress of the vertex stress nucleation uses (fracture::vertex_stress).
Eigen::Vector3d vertex_polar(const ElastodynamicsRun& run, int v, const mesh::Point& x) {
  const Eigen::Matrix2d s = fracture::vertex_stress(run.mesh(), run.front(), v);
  State q = State::Zero();
  q.head<3>() << s(0, 0), s(1, 1), s(0, 1);
  return polar_stress(q, x);
}

struct Drift : FlatFrontObserver {
  InSituStress in_situ;
  double a = 0.1, p = 0, ramp = 0;
  std::function<double(double)> pressure;
  bool profile = false;
  const UnperforatedWellboreStatics* statics = nullptr;
  /// The static state at p(t) (static_reference.hpp), at the circle point x stands for when |x| < a.
  State exact(const mesh::Point& x, double t) const {
    State q = State::Zero();
    q.head<3>() =
        statics->stress(in_situ, pressure(t), x.norm() < a ? mesh::Point(x.normalized() * a * (1 + 1e-9)) : x);
    return q;
  }
  void flat_front(const ElastodynamicsRun& run, double t) override {
    const mesh::Mesh& m = run.mesh();
    double emax = 0, esq = 0, hoop = 0;
    int nw = 0;
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      if (!(m.vertex_tags[v] & mesh::vertex_wellbore_wall)) continue;
      const mesh::Point& x = m.vertices[v];
      const double h = vertex_polar(run, static_cast<int>(v), x)[1];
      const double err = (h - polar_stress(exact(x, t), x)[1]) / p;
      emax = std::max(emax, std::abs(err));
      esq += err * err;
      hoop += h / p;
      ++nw;
    }
    double ring = 0, vmax = 0;
    int nr = 0;
    const auto avg = run.cell_averages();
    for (std::size_t k = 0; k < m.triangle_count(); ++k) {
      vmax = std::max(vmax, std::hypot(avg[k][3], avg[k][4]));
      const auto& tri = m.triangles[k];
      const mesh::Point c = (m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0;
      if (c.norm() > a + 0.02) continue;
      const double err = (polar_stress(avg[k], c)[1] - polar_stress(exact(c, t), c)[1]) / p;
      ring += err * err;
      ++nr;
    }
    if (profile) {
      // RMS |v| in radial bins, and where the largest wall error sits.
      double bins[6] = {0}, counts[6] = {0};
      const double edges[6] = {0.11, 0.13, 0.2, 0.4, 0.7, 10};
      for (std::size_t k = 0; k < m.triangle_count(); ++k) {
        const auto& tri = m.triangles[k];
        const double r = ((m.vertices[tri[0]] + m.vertices[tri[1]] + m.vertices[tri[2]]) / 3.0).norm();
        int b = 0;
        while (r > edges[b]) ++b;
        bins[b] += avg[k][3] * avg[k][3] + avg[k][4] * avg[k][4];
        counts[b] += 1;
      }
      std::printf("#   |v| rms by r<=(0.11,0.13,0.2,0.4,0.7,..):");
      for (int b = 0; b < 6; ++b) std::printf(" %.2e", std::sqrt(bins[b] / std::max(counts[b], 1.0)));
      std::printf("\n");
    }
    std::printf("%10.4e  max %8.4f  rms %8.4f  hoop/p %8.4f  ring_rms %8.4f  vmax %9.3e  projected %9.3e J/m\n", t,
                emax, std::sqrt(esq / nw), hoop / nw, std::sqrt(ring / std::max(nr, 1)), vmax, run.projected_energy());
    std::fflush(stdout);
  }
};

}  // namespace

int main(int argc, char** argv) {
  const auto kv = tools::parse_key_values(argc, argv, "wall_drift");
  mesh::WellboreGeometry g;
  g.perforation_count = 0;
  mesh::MeshOptions o;
  o.h_min = tools::number(kv, "h_min", 0.025);
  o.h_max = tools::number(kv, "h_max", 0.2);
  o.wall_on_circle = tools::number(kv, "on_circle", 1) != 0;  // 0: the mesher's wall points stay on the chords
  o.perturbation_seed = static_cast<std::uint64_t>(tools::number(kv, "mesh_seed", 0));
  o.split_wall_fans = tools::number(kv, "split_fans", 1) != 0;
  const mesh::Mesh mesh = mesh::make_wellbore_mesh(g, o);
  int two_triangle_wall_vertices = 0;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    if ((mesh.vertex_tags[v] & mesh::vertex_wellbore_wall) &&
        mesh.vertex_triangle_offset[v + 1] - mesh.vertex_triangle_offset[v] == 2)
      ++two_triangle_wall_vertices;
  std::printf("# wall vertices whose star has two triangles: %d\n", two_triangle_wall_vertices);
  const double ramp = tools::number(kv, "ramp", 5e-3), p_max = tools::number(kv, "pressure", 10e6);
  const double end = tools::number(kv, "end", 20e-3), every = tools::number(kv, "every", 1e-3);
  const InSituStress in_situ{tools::number(kv, "in_situ", 0.0), tools::number(kv, "ratio", 1.0)};
  auto pressure = [=](double t) { return p_max * std::min(t / ramp, 1.0); };

  RunSetup setup;
  setup.mesh = &mesh;
  setup.order = static_cast<int>(tools::number(kv, "order", 1));
  setup.safety = tools::number(kv, "safety", 0.9);
  setup.threads = static_cast<int>(tools::number(kv, "threads", 1));
  setup.compatibility_interval = tools::number(kv, "project", 0.0);
  const double a = g.wellbore_radius;
  // initial=kirsch (default): the in-situ state, wall unloaded; initial=lame:
  // Kirsch + the static Lame field of p_max (to start from the held state).
  const std::string initial = kv.count("initial") ? kv.at("initial") : "kirsch";
  const double p0 = initial == "lame" ? p_max : 0.0;
  auto kirsch = [in_situ, a, p0](const mesh::Point& x) -> State {
    return kirsch_state(in_situ, a, x) + lame_pressure_state(p0, a, x);
  };
  setup.initial = kirsch;
  setup.boundary.outer = BoundaryCondition::absorbing([kirsch](const mesh::Point& x, double) { return kirsch(x); });
  setup.boundary.wellbore = BoundaryCondition::pressure(pressure);
  if (kv.count("wall") && kv.at("wall") == "absorbing")  // diagnostic: the exact held state as the wall's exterior
    setup.boundary.wellbore =
        BoundaryCondition::absorbing([kirsch](const mesh::Point& x, double) { return kirsch(x); });
  if (kv.count("wall") && kv.at("wall") == "circle_normal") {  // -p n with the circle's normal at the point
    setup.boundary.wellbore.traction = [pressure](const mesh::Point& x, double t,
                                                  const Eigen::Vector2d&) -> Eigen::Vector2d {
      return pressure(t) * x.normalized();  // S = -p n, n = -x / |x| (out of the body, into the hole)
    };
  }
  if (kv.count("wall") && kv.at("wall") == "curved")  // the circle's normal, sigma* n on the chords
    setup.boundary.wellbore.true_normal = [](const mesh::Point& x) -> Eigen::Vector2d { return -x.normalized(); };
  if (kv.count("wall") &&
      kv.at("wall") == "lame_traction")  // diagnostic: traction of the exact held state on the chords
    setup.boundary.wellbore =
        BoundaryCondition::traction_of([kirsch](const mesh::Point& x, double) { return kirsch(x); });
  std::printf("# wall_drift: %zu vertices, %zu triangles, p = %d, ramp %g s, p_max %g Pa, in-situ %g Pa (r_s %g)\n",
              mesh.vertex_count(), mesh.triangle_count(), setup.order, ramp, p_max, in_situ.sigma_h,
              in_situ.anisotropy);
  const UnperforatedWellboreStatics statics(g, setup.material);
  Drift obs;
  obs.statics = &statics;
  obs.in_situ = in_situ;
  obs.a = a;
  obs.p = p_max;
  obs.ramp = ramp;
  obs.pressure = pressure;
  obs.profile = tools::number(kv, "profile", 0) != 0;
  std::vector<double> flats;
  for (double t = every; t < end - 0.5 * every; t += every) flats.push_back(t);
  ElastodynamicsRun run(setup);
  run.run(end, flats, &obs);
  if (tools::number(kv, "vertices", 0) != 0) {
    // Per wall vertex at the end: angle, the two chord lengths, hoop error / p.
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
      if (!(mesh.vertex_tags[v] & mesh::vertex_wellbore_wall)) continue;
      const mesh::Point& x = mesh.vertices[v];
      std::vector<double> chords;
      for (int k = mesh.vertex_edge_offset[v]; k < mesh.vertex_edge_offset[v + 1]; ++k) {
        const auto& e = mesh.edges[mesh.vertex_edges[k]];
        if (e.tag == mesh::EdgeTag::wellbore_wall)
          chords.push_back((mesh.vertices[e.vertices[0]] - mesh.vertices[e.vertices[1]]).norm());
      }
      const double err = (vertex_polar(run, static_cast<int>(v), x)[1] - polar_stress(obs.exact(x, end), x)[1]) / p_max;
      std::printf("# vertex %5zu  angle %7.2f deg  chords %.4f %.4f  star %d  hoop error/p %8.4f\n", v,
                  std::atan2(x.y(), x.x()) * 180 / M_PI, chords.size() > 0 ? chords[0] : 0.0,
                  chords.size() > 1 ? chords[1] : 0.0,
                  mesh.vertex_triangle_offset[v + 1] - mesh.vertex_triangle_offset[v], err);
    }
  }
  return 0;
}
