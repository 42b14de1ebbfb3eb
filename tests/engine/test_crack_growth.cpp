// Crack nucleation at a pitched vertex (paper Fig. 2) on a front with a known
// stress field: the crack takes the mesh edge along the plane of maximum
// effective stress, only above the vertex strength, and a tip grows forward.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sdgfrac/engine/crack_growth.hpp"
#include "sdgfrac/sdg/tent_pitcher.hpp"

using namespace sdgfrac;

namespace {

struct GrowthBench {
  mesh::Mesh mesh = mesh::structured_rectangle(-1, -1, 2, 2, 8, 8);
  std::vector<double> strength = std::vector<double>(mesh.vertex_count(), 3e6);
  fracture::CrackInterface cracks{mesh, DamageModel{}, Loading{}, strength};
  sdg::FrontSolution front{1, mesh.triangle_count()};

  sdg::Tent tent_at(int v, double t_top) const {
    const sdg::VertexStar star = sdg::vertex_star(mesh, v);
    sdg::Tent tent;
    tent.vertex = v;
    tent.t_bottom = 0;
    tent.t_top = t_top;
    tent.neighbours = star.neighbours;
    tent.neighbour_times.assign(star.neighbours.size(), 0.0);
    tent.triangles = star.triangles;
    tent.edges = star.edges;
    return tent;
  }
  void uniform_stress(double sxx, double syy, double sxy) {
    front.project(mesh, [=](const mesh::Point&) {
      sdg::State q;
      q << sxx, syy, sxy, 0, 0;
      return q;
    });
  }
  int centre() const { return 4 * 9 + 4; }  // vertex (4, 4) of the 9 x 9 grid: (0, 0)
  double edge_angle(int e) const {
    const auto& ev = mesh.edges[e].vertices;
    mesh::Point d = mesh.vertices[ev[1]] - mesh.vertices[ev[0]];
    return std::atan2(d.y(), d.x());
  }
};

}  // namespace

TEST(CrackGrowth, VertexStressOfAUniformFieldIsThatField) {
  GrowthBench s;
  s.uniform_stress(1e6, -2e6, 0.5e6);
  Eigen::Matrix2d sigma = vertex_stress(s.mesh, s.front, s.tent_at(s.centre(), 1e-6));
  EXPECT_NEAR(sigma(0, 0), 1e6, 1e-6);
  EXPECT_NEAR(sigma(1, 1), -2e6, 1e-6);
  EXPECT_NEAR(sigma(0, 1), 0.5e6, 1e-6);
}

TEST(CrackGrowth, UniaxialTensionAboveStrengthOpensTheEdgeNormalToIt) {
  GrowthBench s;
  s.uniform_stress(4e6, 0, 0);  // tension along x: the crack runs along y
  CrackGrowth growth(s.mesh, s.cracks, 1.0, 30 * std::numbers::pi / 180);
  growth.after_tent(s.tent_at(s.centre(), 1e-6), s.front);
  ASSERT_EQ(s.cracks.crack_count(), 1u);
  const int e = s.cracks.crack_edges()[0];
  EXPECT_NEAR(std::abs(std::cos(s.edge_angle(e))), 0.0, 1e-12) << "crack edge is not vertical";
  EXPECT_NEAR(growth.misalignment()[e], 0.0, 1e-9);
}

TEST(CrackGrowth, BelowStrengthNothingNucleates) {
  GrowthBench s;
  s.uniform_stress(2.9e6, 0, 0);  // below s_bar = 3 MPa
  CrackGrowth growth(s.mesh, s.cracks, 1.0, 30 * std::numbers::pi / 180);
  growth.after_tent(s.tent_at(s.centre(), 1e-6), s.front);
  EXPECT_EQ(s.cracks.crack_count(), 0u);
  s.uniform_stress(-10e6, -10e6, 0);  // compression never nucleates, eq. (8)
  growth.after_tent(s.tent_at(s.centre(), 1e-6), s.front);
  EXPECT_EQ(s.cracks.crack_count(), 0u);
}

TEST(CrackGrowth, ATipGrowsForwardAndAVertexInsideACrackDoesNot) {
  GrowthBench s;
  s.uniform_stress(4e6, 0, 0);
  CrackGrowth growth(s.mesh, s.cracks, 1.0, 30 * std::numbers::pi / 180);
  const int v = s.centre();
  growth.after_tent(s.tent_at(v, 1e-6), s.front);
  ASSERT_EQ(s.cracks.crack_count(), 1u);
  const int first = s.cracks.crack_edges()[0];
  const auto& ev = s.mesh.edges[first].vertices;
  const int far = ev[0] == v ? ev[1] : ev[0];
  // V is now a tip whose crack runs to `far`: the next request must go the other way.
  growth.after_tent(s.tent_at(v, 2e-6), s.front);
  ASSERT_EQ(s.cracks.crack_count(), 2u);
  const int second = s.cracks.crack_edges()[1];
  const auto& ev2 = s.mesh.edges[second].vertices;
  const int far2 = ev2[0] == v ? ev2[1] : ev2[0];
  const mesh::Point a = s.mesh.vertices[far] - s.mesh.vertices[v];
  const mesh::Point b = s.mesh.vertices[far2] - s.mesh.vertices[v];
  EXPECT_LT(a.dot(b), 0.0) << "the tip did not grow forward";
  // With two crack edges V is inside the crack: no further requests.
  growth.after_tent(s.tent_at(v, 3e-6), s.front);
  EXPECT_EQ(s.cracks.crack_count(), 2u);
}

TEST(CrackGrowth, OuterBoundaryVerticesNeverNucleate) {
  GrowthBench s;
  s.uniform_stress(10e6, 10e6, 0);
  CrackGrowth growth(s.mesh, s.cracks, 1.0, 30 * std::numbers::pi / 180);
  growth.after_tent(s.tent_at(4, 1e-6), s.front);  // (4, 0) on the bottom side
  EXPECT_EQ(s.cracks.crack_count(), 0u);
}
