// The wellbore without perforations, fracture or in-situ stress, under a
// wall pressure ramped over t_r (or a step), against the exact response of
// a pressurised circular cavity in an infinite medium
// (sdg/pressurised_cavity.hpp; docs/verification-sdg.md "Pressurised
// cavity: dynamic response").
//
//   cavity_dynamic [key=value ...]
//     h_min=0.025 h_max=0.2 order=1 ramp=0.5 end=10 every=0.25 safety=0.9
//     angles=24 curved=1
//   (ramp, end, every in units of a/c_d; ramp=0 is a step; curved=0 loads the
//   wall polygon's chords with -p n instead of the circle, numerics.curved_wall)
//
// One line per flat front: t c_d / a; exact wall hoop stress / P; the mean,
// min and max over the wall vertices of the SDG vertex hoop stress / P (the
// star-area-weighted front polynomials at the vertex); the largest wall-
// vertex hoop error / P; at r = 2a the exact sigma_rr, sigma_tt / P and the
// largest errors / P of the SDG point values at `angles` angles.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "key_value_args.hpp"
#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/engine/wellbore_boundary.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/front_fields.hpp"
#include "sdgfrac/sdg/kirsch.hpp"
#include "sdgfrac/sdg/pressurised_cavity.hpp"
#include "sdgfrac/statics/triangle_locator.hpp"

using namespace sdgfrac;
using namespace sdgfrac::sdg;

namespace {

/// The triangle holding x and x's barycentric coordinates in it.
std::pair<int, Eigen::Vector3d> locate(const mesh::Mesh& m, const mesh::Point& x) {
  const statics::MeshLocation at = statics::TriangleLocator(m).locate(x);
  if (at.triangle < 0) {
    std::fprintf(stderr, "cavity_dynamic: point (%g, %g) outside the mesh\n", x.x(), x.y());
    std::exit(2);
  }
  return {at.triangle, at.barycentric};
}

struct Comparison : FlatFrontObserver {
  PressurisedCavity cavity;
  double time_unit = 1;  // a / c_d
  std::vector<mesh::Point> ring;
  std::vector<std::pair<int, Eigen::Vector3d>> ring_points;
  void flat_front(const ElastodynamicsRun& run, double t) override {
    const mesh::Mesh& m = run.mesh();
    const double a = cavity.radius, p = cavity.pressure;
    const CavityResponse wall = cavity_response(cavity, a, t), out = cavity_response(cavity, 2 * a, t);
    const FrontFields fields = front_fields(m, run.front(), run.medium());
    double mean = 0, lo = 1e300, hi = -1e300, wall_error = 0;
    int n = 0;
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      if (!(m.vertex_tags[v] & mesh::vertex_wellbore_wall)) continue;
      State q = State::Zero();
      for (int i = 0; i < 3; ++i) q[i] = fields.vertex.stress[3 * v + i];
      const double hoop = polar_stress(q, m.vertices[v])[1] / p;
      mean += hoop, lo = std::min(lo, hoop), hi = std::max(hi, hoop), ++n;
      wall_error = std::max(wall_error, std::abs(hoop - wall.sigma_tt / p));
    }
    double rr_error = 0, tt_error = 0;
    for (std::size_t k = 0; k < ring.size(); ++k) {
      const Eigen::Vector3d polar =
          polar_stress(run.evaluate(ring_points[k].first, ring_points[k].second), ring[k]) / p;
      rr_error = std::max(rr_error, std::abs(polar[0] - out.sigma_rr / p));
      tt_error = std::max(tt_error, std::abs(polar[1] - out.sigma_tt / p));
    }
    std::printf("%7.3f  %9.5f  %9.5f %9.5f %9.5f  %8.5f   %9.5f %9.5f  %8.5f %8.5f\n", t / time_unit, wall.sigma_tt / p,
                mean / n, lo, hi, wall_error, out.sigma_rr / p, out.sigma_tt / p, rr_error, tt_error);
    std::fflush(stdout);
  }
};

}  // namespace

int main(int argc, char** argv) {
  const tools::KeyValues kv = tools::parse_key_values(argc, argv, "cavity_dynamic");
  RealisationSpec spec;
  spec.geometry.perforation_count = 0;
  spec.mesh.h_min = tools::number(kv, "h_min", 0.025);
  spec.mesh.h_max = tools::number(kv, "h_max", 0.2);
  spec.in_situ.sigma_h = 0;
  spec.numerics.order = static_cast<int>(tools::number(kv, "order", 1));
  spec.numerics.causality_safety = tools::number(kv, "safety", 0.9);
  spec.numerics.threads = 1;
  spec.numerics.curved_wall = tools::number(kv, "curved", 1) != 0;
  const double a = spec.geometry.wellbore_radius, c_d = spec.material.dilatational_speed(), unit = a / c_d;
  const double ramp = tools::number(kv, "ramp", 0.5) * unit, end = tools::number(kv, "end", 10) * unit,
               every = tools::number(kv, "every", 0.25) * unit;
  spec.loading.peak_pressure = 1e6;
  // A step is the limit t_r -> 0 of the ramp; the engine's loading is the ramp min(t / t_r, 1).
  spec.loading.ramp_time = ramp > 0 ? ramp : 1e-3 * unit;
  const mesh::Mesh mesh = mesh::make_wellbore_mesh(spec.geometry, spec.mesh);

  Comparison obs;
  obs.cavity.medium = ElasticMedium::from(spec.material);
  obs.cavity.radius = a;
  obs.cavity.pressure = spec.loading.peak_pressure;
  obs.cavity.load = ramp > 0 ? WallLoad::ramp : WallLoad::step;
  obs.cavity.ramp_time = ramp;
  obs.time_unit = unit;
  const int angles = static_cast<int>(tools::number(kv, "angles", 24));
  for (int k = 0; k < angles; ++k) {
    const double theta = (k + 0.5) * 2 * M_PI / angles;
    obs.ring.emplace_back(2 * a * std::cos(theta), 2 * a * std::sin(theta));
    obs.ring_points.push_back(locate(mesh, obs.ring.back()));
  }
  std::printf(
      "# cavity_dynamic: %zu vertices, %zu triangles, h_min %g, h_max %g, p = %d, t_r = %g a/c_d, a/c_d = %.4g s, %s "
      "wall\n",
      mesh.vertex_count(), mesh.triangle_count(), spec.mesh.h_min, spec.mesh.h_max, spec.numerics.order, ramp / unit,
      unit, spec.numerics.curved_wall ? "curved" : "chord");
  {
    // The approximation floor: the L2 projection onto P_p of the static Lame
    // field (the state the wall approaches), at the wall vertices as above.
    FrontSolution lame(spec.numerics.order, mesh.triangle_count());
    lame.project(mesh, [&](const mesh::Point& x) { return lame_pressure_state(1.0, a, x); });
    const FrontFields fields = front_fields(mesh, lame, ElasticMedium::from(spec.material));
    double worst = 0;
    for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
      if (!(mesh.vertex_tags[v] & mesh::vertex_wellbore_wall)) continue;
      State q = State::Zero();
      for (int i = 0; i < 3; ++i) q[i] = fields.vertex.stress[3 * v + i];
      worst = std::max(worst, std::abs(polar_stress(q, mesh.vertices[v])[1] - 1.0));
    }
    std::printf("# P%d projection of the static Lame field: largest wall-vertex hoop error %.5f P\n",
                spec.numerics.order, worst);
  }
  std::printf(
      "# t_cd/a  wall_exact  wall_mean  wall_min  wall_max  wall_maxerr  r2a_srr  r2a_stt  r2a_srr_maxerr  "
      "r2a_stt_maxerr (all / P)\n");
  std::vector<double> flats;
  for (double t = every; t < end - 0.5 * every; t += every) flats.push_back(t);
  ElastodynamicsRun run(wellbore_run_setup(spec, mesh));
  run.run(end, flats, &obs);
  return 0;
}
