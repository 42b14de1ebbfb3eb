// How a crack grown from one perforation changes the opening stress ahead of
// the other three (docs/validation.md, row 3 notes): a static plane-strain
// solve (engine/statics, P2) of the wellbore with its perforations as slits
// and perforation 0 extended by a straight chain of mesh edges of length L,
// under the in-situ (Kirsch) stress and a wellbore pressure p, the extension's
// faces either traction-free (dry, the engine's default) or under p (fluid,
// loading.pressure_in_new_cracks).
//
//   perforation_interaction [key=value ...]
//     h_min=0.025 h_max=0.2 ratio=1 (r_s) pressure=18e6 lengths=0,0.05,0.1,0.2,0.4
//
// Prints, for each L and both crack kinds, the opening stress sigma_nn (n
// normal to the perforation) at h_min and 2 h_min ahead of the tips of
// perforations 1, 2 (opposite) and 3, and their change from L = 0.
// Total stress = Kirsch(x) + correction (wall, perforation and crack faces
// made traction-free against it) + p x unit field (wall, perforation faces,
// and the extension's faces when fluid); the outer boundary carries the
// Kirsch traction, a traction boundary as in the static checks.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "key_value_args.hpp"
#include "sdgfrac/engine/realisation_spec.hpp"
#include "sdgfrac/engine/wellbore_boundary.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/statics/static_elasticity.hpp"

using namespace sdgfrac;

namespace {

std::vector<double> numbers(const tools::KeyValues& kv, const std::string& key, const std::string& fallback) {
  const auto it = kv.find(key);
  std::stringstream in(it == kv.end() ? fallback : it->second);
  std::vector<double> out;
  for (std::string item; std::getline(in, item, ',');) out.push_back(std::stod(item));
  return out;
}

/// The mesh edges of a straight-as-possible path from perforation 0's tip
/// outwards along its direction, until the path reaches L beyond the tip:
/// at each vertex the edge best aligned with the direction (cosine > 0.8).
std::vector<int> extension_edges(const mesh::Mesh& m, const mesh::Point& direction, double length) {
  std::vector<std::vector<int>> vertex_edges(m.vertex_count());
  for (int e = 0; e < static_cast<int>(m.edge_count()); ++e)
    for (int v : m.edges[e].vertices) vertex_edges[v].push_back(e);
  std::vector<int> path;
  int v = m.perforation_tips[0];
  const double start = m.vertices[v].dot(direction);
  while (m.vertices[v].dot(direction) < start + length * (1 - 1e-9)) {
    int best = -1, next = -1;
    double best_cos = 0.8;
    for (int e : vertex_edges[v]) {
      const int w = m.edges[e].vertices[0] == v ? m.edges[e].vertices[1] : m.edges[e].vertices[0];
      const mesh::Point d = m.vertices[w] - m.vertices[v];
      const double c = d.dot(direction) / d.norm();
      if (c > best_cos && m.edges[e].tag == mesh::EdgeTag::interior) best_cos = c, best = e, next = w;
    }
    if (best < 0) break;  // no edge ahead: the path ends here
    path.push_back(best);
    v = next;
  }
  return path;
}

double normal_stress(const Eigen::Vector3d& s, const mesh::Point& n) {
  return s[0] * n.x() * n.x() + s[1] * n.y() * n.y() + 2 * s[2] * n.x() * n.y();
}

struct Case {
  double reached = 0;              ///< the extension's length beyond the tip [m]
  std::vector<double> opening[2];  ///< sigma_nn ahead of tips 1..3, at h_min and 2 h_min [Pa]
};

Case solve(const RealisationSpec& spec, const mesh::Mesh& m, double length, bool fluid, double p) {
  const mesh::Point e0 = mesh::perforation_direction(spec.geometry, 0);
  const std::vector<int> path = length > 0 ? extension_edges(m, e0, length) : std::vector<int>{};
  std::vector<bool> slit(m.edge_count(), false);
  for (std::size_t e = 0; e < m.edge_count(); ++e) slit[e] = m.edges[e].tag == mesh::EdgeTag::perforation;
  for (int e : path) slit[e] = true;
  const statics::StaticProblem problem(m, spec.material, 2, slit);
  const statics::StressField minus_kirsch = [&spec](const mesh::Point& x) -> Eigen::Vector3d {
    return -wellbore_initial_state(spec, x).head<3>();
  };
  statics::StaticLoad correction;
  correction.wall = statics::traction_of(minus_kirsch);
  correction.perforation = statics::traction_of(minus_kirsch);
  correction.crack = statics::traction_of(minus_kirsch);
  statics::StaticLoad unit = statics::StaticLoad::unit_wellbore_pressure();
  if (fluid) unit.crack = statics::pressure_traction(1.0);
  const auto gauge = statics::RigidBodyGauge::zero_momentum;  // the stress does not depend on it
  const statics::StaticField in_situ = problem.solve(correction, gauge), unit_field = problem.solve(unit, gauge);
  Case out;
  if (!path.empty()) {
    const mesh::Edge& last = m.edges[path.back()];
    out.reached = std::max(m.vertices[last.vertices[0]].dot(e0), m.vertices[last.vertices[1]].dot(e0)) -
                  m.vertices[m.perforation_tips[0]].dot(e0);
  }
  for (int k = 1; k < spec.geometry.perforation_count; ++k) {
    const mesh::Point ek = mesh::perforation_direction(spec.geometry, k), nk(-ek.y(), ek.x());
    for (int j = 0; j < 2; ++j) {
      const mesh::Point x = m.vertices[m.perforation_tips[k]] + (j + 1) * spec.mesh.h_min * ek;
      const Eigen::Vector3d s = -minus_kirsch(x) + in_situ.stress_at(x) + p * unit_field.stress_at(x);
      out.opening[j].push_back(normal_stress(s, nk));
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const auto kv = tools::parse_key_values(argc, argv, "perforation_interaction");
  RealisationSpec spec;
  spec.mesh.h_min = tools::number(kv, "h_min", 0.025);
  spec.mesh.h_max = tools::number(kv, "h_max", 0.2);
  spec.in_situ.anisotropy = tools::number(kv, "ratio", 1.0);
  const double p = tools::number(kv, "pressure", 18e6);
  const mesh::Mesh m = mesh::make_wellbore_mesh(spec.geometry, spec.mesh);
  std::printf(
      "# %zu triangles, h_min %.4g m, r_s %.3g, p %.4g MPa; sigma_nn [MPa] ahead of the tips of perforations "
      "1, 2 (opposite 0), 3 at h_min | 2 h_min; change from L = 0 in brackets\n",
      m.triangle_count(), spec.mesh.h_min, spec.in_situ.anisotropy, p / 1e6);
  const Case base = solve(spec, m, 0.0, false, p);
  for (double length : numbers(kv, "lengths", "0,0.05,0.1,0.2,0.4"))
    for (bool fluid : {false, true}) {
      if (length == 0 && fluid) continue;
      const Case c = length == 0 ? base : solve(spec, m, length, fluid, p);
      std::printf("%-5s L = %.3f m:", length == 0 ? "none" : (fluid ? "fluid" : "dry"), c.reached);
      for (int j = 0; j < 2; ++j) {
        for (std::size_t k = 0; k < c.opening[j].size(); ++k)
          std::printf("  %7.3f [%+6.3f]", c.opening[j][k] / 1e6, (c.opening[j][k] - base.opening[j][k]) / 1e6);
        if (j == 0) std::printf("  |");
      }
      std::printf("\n");
    }
  return 0;
}
