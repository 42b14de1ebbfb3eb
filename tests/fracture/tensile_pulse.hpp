#pragma once
// The incident wave of the crack-line tests: a sin^2 tensile pulse of
// displacement amplitude 1e-5 m on [0.1, 0.4] at t = 0, moving +x towards a
// line of crack edges at x = 0.5 (peak sigma_xx = (lambda + 2 mu) amplitude
// = 0.22 MPa for the reference material).
#include <cmath>
#include <vector>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/plane_wave.hpp"

namespace sdgfrac::fracture::pulse_test {

inline constexpr double amplitude = 1e-5, width = 0.3, x_crack = 0.5;

inline double pulse(double xi) {
  const double a = 0.1;
  if (xi <= a || xi >= a + width) return 0.0;
  const double s = std::sin(M_PI * (xi - a) / width);
  return amplitude * s * s;
}

/// The unit square in n x n cells with the line of interior edges on
/// x = x_crack listed in `line`; tagged as a perforation if asked.
inline mesh::Mesh crack_line_mesh(int n, bool tag_as_perforation, std::vector<int>& line) {
  mesh::Mesh mesh = mesh::structured_rectangle(0, 0, 1, 1, n, n);
  std::vector<mesh::TaggedEdge> tagged;
  for (std::size_t e = 0; e < mesh.edge_count(); ++e) {
    const auto& v = mesh.edges[e].vertices;
    if (std::abs(mesh.vertices[v[0]].x() - x_crack) < 1e-12 && std::abs(mesh.vertices[v[1]].x() - x_crack) < 1e-12) {
      line.push_back(static_cast<int>(e));
      if (tag_as_perforation) tagged.push_back({v[0], v[1], mesh::EdgeTag::perforation, 0});
    }
  }
  if (tag_as_perforation) mesh::build_topology(mesh, tagged);
  return mesh;
}

/// The reference material, its incident pulse and the n x n crack-line mesh.
struct CrackLine {
  sdg::Material material;
  sdg::ElasticMedium medium = sdg::ElasticMedium::from(material);
  sdg::PlaneWave incident{medium, sdg::WaveType::pressure, 0.0, pulse};
  mesh::Mesh mesh;
  std::vector<int> line;  // interior edges on x = x_crack

  CrackLine(int n, bool tag_as_perforation) { mesh = crack_line_mesh(n, tag_as_perforation, line); }
  /// The pulse has crossed the line completely.
  double end_time() const { return 0.45 / medium.dilatational_speed(); }
};

}  // namespace sdgfrac::fracture::pulse_test
