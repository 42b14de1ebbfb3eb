// The working mesh of an h-adaptive run (adaptive_mesh.hpp): the default
// mesh's own triangles in the fine region, a conforming coarser mesh
// elsewhere, covering the same domain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "sdgfrac/mesh/adaptive_mesh.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"

using namespace sdgfrac::mesh;

namespace {

const Mesh& default_mesh() {
  static const Mesh mesh = make_wellbore_mesh(WellboreGeometry{}, MeshOptions{});
  return mesh;
}

/// The perforation tips' circle of the default geometry: 0.1 + 0.1 m.
constexpr double tips_radius = 0.2;

/// A straight "crack" of default-mesh vertices: those within 1 cm of the
/// segment from (0.2, 0) to (0.5, 0.1).
std::vector<int> crack_along_a_line(const Mesh& m) {
  const Point a(0.2, 0.0), b(0.5, 0.1);
  std::vector<int> out;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    const Point& x = m.vertices[v];
    const double s = std::clamp((x - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    if ((x - (a + s * (b - a))).norm() < 0.01) out.push_back(static_cast<int>(v));
  }
  return out;
}

double area(const Mesh& m) {
  double sum = 0;
  for (std::size_t t = 0; t < m.triangle_count(); ++t) sum += triangle_area(m, static_cast<int>(t));
  return sum;
}

double boundary_length(const Mesh& m, EdgeTag tag) {
  double sum = 0;
  for (const Edge& e : m.edges)
    if (e.tag == tag)
      sum += (m.vertices[static_cast<std::size_t>(e.vertices[1])] - m.vertices[static_cast<std::size_t>(e.vertices[0])])
                 .norm();
  return sum;
}

struct Case {
  std::vector<char> fine;
  AdaptiveMesh adaptive;
};

const Case& nucleation_and_crack() {
  static const Case c = [] {
    Case k;
    k.fine = fine_region(default_mesh(), tips_radius, crack_along_a_line(default_mesh()), 0.025);
    k.adaptive = make_adaptive_mesh(default_mesh(), k.fine, WellboreGeometry{}, MeshOptions{});
    return k;
  }();
  return c;
}

}  // namespace

TEST(FineRegion, HoldsTheNucleationDiscAndTheCrackBandAndNothingFar) {
  const Mesh& m = default_mesh();
  const std::vector<int> crack = crack_along_a_line(m);
  ASSERT_GT(crack.size(), 10u);
  const std::vector<char> fine = fine_region(m, tips_radius, crack, 0.025);
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const auto& tri = m.triangles[t];
    double nearest = 1e9;  // distance of the triangle's nearest vertex from the disc or the crack
    for (int v : tri) {
      const Point& x = m.vertices[static_cast<std::size_t>(v)];
      nearest = std::min(nearest, std::max(0.0, x.norm() - tips_radius));
      for (int c : crack) nearest = std::min(nearest, (x - m.vertices[static_cast<std::size_t>(c)]).norm());
    }
    if (nearest <= 0.025) {
      EXPECT_TRUE(fine[t]) << "triangle " << t << " near the cracks is coarse";
    } else if (nearest > 0.025 + 2 * 0.1) {  // beyond the closing's reach (an edge of h_max at most)
      EXPECT_FALSE(fine[t]) << "triangle " << t << " far from everything is fine";
    }
  }
}

TEST(AdaptiveMesh, FineTrianglesAreTheDefaultMeshsOwnVertexForVertex) {
  const Case& c = nucleation_and_crack();
  const Mesh& w = c.adaptive.mesh;
  std::size_t kept = 0;
  for (std::size_t t = 0; t < w.triangle_count(); ++t) {
    const int d = c.adaptive.default_triangle[t];
    if (d < 0) continue;
    ++kept;
    ASSERT_TRUE(c.fine[static_cast<std::size_t>(d)]);
    for (int i = 0; i < 3; ++i) {
      const int v = w.triangles[t][static_cast<std::size_t>(i)];
      const int dv = default_mesh().triangles[static_cast<std::size_t>(d)][static_cast<std::size_t>(i)];
      EXPECT_EQ(c.adaptive.default_vertex[static_cast<std::size_t>(v)], dv);
      EXPECT_EQ(w.vertices[static_cast<std::size_t>(v)], default_mesh().vertices[static_cast<std::size_t>(dv)]);
    }
  }
  std::size_t fine_count = 0;
  for (char f : c.fine) fine_count += f ? 1 : 0;
  EXPECT_EQ(kept + static_cast<std::size_t>(c.adaptive.split_fine_triangles), fine_count);
  EXPECT_LT(c.adaptive.split_fine_triangles, static_cast<int>(fine_count / 20)) << "most boundary edges are kept";
}

TEST(AdaptiveMesh, CoversTheSameDomainWithFewerTriangles) {
  const Case& c = nucleation_and_crack();
  const Mesh& w = c.adaptive.mesh;
  const double square = 4.0, hole = std::numbers::pi * 0.01;  // the 2 m square less the r = 0.1 m hole
  EXPECT_NEAR(area(w), area(default_mesh()), 1e-12 * square);
  EXPECT_NEAR(area(w), square - hole, 2e-3 * hole);  // the inscribed wall polygon
  for (std::size_t t = 0; t < w.triangle_count(); ++t) ASSERT_GT(triangle_area(w, static_cast<int>(t)), 0.0);
  EXPECT_NEAR(boundary_length(w, EdgeTag::outer_boundary), 8.0, 1e-12);
  EXPECT_NEAR(boundary_length(w, EdgeTag::wellbore_wall), boundary_length(default_mesh(), EdgeTag::wellbore_wall),
              1e-12);
  EXPECT_NEAR(boundary_length(w, EdgeTag::perforation), boundary_length(default_mesh(), EdgeTag::perforation), 1e-12);
  EXPECT_LT(w.triangle_count(), default_mesh().triangle_count() * 8 / 10);
}

TEST(AdaptiveMesh, EveryDefaultEdgeInsideTheFineRegionIsAnEdgeWithItsTagAndNumber) {
  const Case& c = nucleation_and_crack();
  const Mesh& d = default_mesh();
  const Mesh& w = c.adaptive.mesh;
  std::map<int, int> working_of_default;
  for (std::size_t e = 0; e < w.edge_count(); ++e)
    if (c.adaptive.default_edge[e] >= 0) working_of_default[c.adaptive.default_edge[e]] = static_cast<int>(e);
  for (std::size_t e = 0; e < d.edge_count(); ++e) {
    const Edge& de = d.edges[e];
    const bool inside = c.fine[static_cast<std::size_t>(de.triangles[0])] &&
                        (de.triangles[1] < 0 || c.fine[static_cast<std::size_t>(de.triangles[1])]);
    if (!inside) continue;
    const auto it = working_of_default.find(static_cast<int>(e));
    ASSERT_NE(it, working_of_default.end()) << "default edge " << e << " lost";
    const Edge& we = w.edges[static_cast<std::size_t>(it->second)];
    EXPECT_EQ(we.tag, de.tag);
    EXPECT_EQ(we.perforation, de.perforation);
    for (int i = 0; i < 2; ++i)
      EXPECT_EQ(w.vertex_tags[static_cast<std::size_t>(we.vertices[static_cast<std::size_t>(i)])],
                d.vertex_tags[static_cast<std::size_t>(
                    c.adaptive.default_vertex[static_cast<std::size_t>(we.vertices[static_cast<std::size_t>(i)])])]);
  }
  for (std::size_t k = 0; k < d.perforation_tips.size(); ++k)
    EXPECT_EQ(c.adaptive.default_vertex[static_cast<std::size_t>(w.perforation_tips[k])], d.perforation_tips[k]);
}

TEST(AdaptiveMesh, CoarsePartKeepsTheDefaultAngleBoundAndGradesAwayFromTheFineRegion) {
  const Case& c = nucleation_and_crack();
  const Mesh& w = c.adaptive.mesh;
  double smallest = 180;
  double largest_edge_near = 0;  // coarse edges with a vertex within 5 cm of the disc's edge
  for (std::size_t t = 0; t < w.triangle_count(); ++t) {
    if (c.adaptive.default_triangle[t] >= 0) continue;
    smallest = std::min(smallest, triangle_min_angle(w, static_cast<int>(t)) * 180 / std::numbers::pi);
    for (int i = 0; i < 3; ++i) {
      const Point& a = w.vertices[static_cast<std::size_t>(w.triangles[t][static_cast<std::size_t>(i)])];
      const Point& b = w.vertices[static_cast<std::size_t>(w.triangles[t][static_cast<std::size_t>((i + 1) % 3)])];
      if (std::abs(a.norm() - tips_radius - 0.04) < 0.05 && std::abs(a.y()) > 0.2)
        largest_edge_near = std::max(largest_edge_near, (b - a).norm());
    }
  }
  EXPECT_GE(smallest, 20.7);  // CGAL's guaranteed bound; the mesher asks for 25
  // Next to the region (~6 cm out) h <= h_def + rate * distance + one edge of slack.
  const double h_def = target_edge_length(WellboreGeometry{}, MeshOptions{}, Point(0, tips_radius + 0.025));
  EXPECT_LE(largest_edge_near, 1.5 * (h_def + 0.5 * 0.09));
}

TEST(AdaptiveMesh, AllFineGivesTheDefaultMeshBack) {
  const std::vector<char> all(default_mesh().triangle_count(), 1);
  const AdaptiveMesh a = make_adaptive_mesh(default_mesh(), all, WellboreGeometry{}, MeshOptions{});
  ASSERT_EQ(a.mesh.triangle_count(), default_mesh().triangle_count());
  EXPECT_EQ(a.split_fine_triangles, 0);
  for (std::size_t t = 0; t < a.mesh.triangle_count(); ++t) EXPECT_EQ(a.default_triangle[t], static_cast<int>(t));
  for (std::size_t e = 0; e < a.mesh.edge_count(); ++e) EXPECT_GE(a.default_edge[e], 0);
}

TEST(AdaptiveMesh, IsDeterministic) {
  const Case& c = nucleation_and_crack();
  const AdaptiveMesh again = make_adaptive_mesh(default_mesh(), c.fine, WellboreGeometry{}, MeshOptions{});
  EXPECT_EQ(again.mesh.vertices, c.adaptive.mesh.vertices);
  EXPECT_EQ(again.mesh.triangles, c.adaptive.mesh.triangles);
}

TEST(AdaptiveMesh, RejectsAFineRegionWithoutTheWallOrOfTheWrongSize) {
  std::vector<char> none(default_mesh().triangle_count(), 0);
  EXPECT_THROW(make_adaptive_mesh(default_mesh(), none, WellboreGeometry{}, MeshOptions{}), std::invalid_argument);
  none.pop_back();
  EXPECT_THROW(make_adaptive_mesh(default_mesh(), none, WellboreGeometry{}, MeshOptions{}), std::invalid_argument);
  EXPECT_THROW(fine_region(default_mesh(), tips_radius, {-1}, 0.025), std::invalid_argument);
}

TEST(AdaptiveMesh, IslandsOfFineTrianglesStayConformingWhereTheMesherSplitsTheirEdges) {
  // Far single fine triangles, each a component of its own with all three
  // edges constrained: the coarse mesher around them may split their edges.
  const Mesh& d = default_mesh();
  std::vector<char> fine = fine_region(d, tips_radius, {}, 0.0);
  int islands = 0;
  for (std::size_t t = 0; t < d.triangle_count(); t += 37) {
    const auto& tri = d.triangles[t];
    const Point c = (d.vertices[static_cast<std::size_t>(tri[0])] + d.vertices[static_cast<std::size_t>(tri[1])] +
                     d.vertices[static_cast<std::size_t>(tri[2])]) /
                    3;
    if (c.norm() > 0.5 && std::max(std::abs(c.x()), std::abs(c.y())) < 0.85) {
      fine[t] = 1;
      ++islands;
    }
  }
  ASSERT_GT(islands, 20);
  const AdaptiveMesh a = make_adaptive_mesh(d, fine, WellboreGeometry{}, MeshOptions{});
  ASSERT_GT(a.split_fine_triangles, 0) << "the case no longer exercises the split fans";
  EXPECT_NEAR(area(a.mesh), area(d), 1e-12 * 4.0);
  EXPECT_NEAR(boundary_length(a.mesh, EdgeTag::outer_boundary), 8.0, 1e-12);  // no hanging edge inside
  for (std::size_t t = 0; t < a.mesh.triangle_count(); ++t)
    ASSERT_GT(triangle_area(a.mesh, static_cast<int>(t)), 1e-12) << "a sliver in a split fan";
}

TEST(FineRegion, RingsReachAsManyTrianglesAsTheStarsOfTheStars) {
  const Mesh& m = default_mesh();
  int v = 0;  // a vertex far from the disc
  for (std::size_t i = 0; i < m.vertex_count(); ++i)
    if ((m.vertices[i] - Point(0.6, 0.3)).norm() < (m.vertices[static_cast<std::size_t>(v)] - Point(0.6, 0.3)).norm())
      v = static_cast<int>(i);
  const std::vector<char> disc = fine_region(m, tips_radius, {}, 0.0);
  auto ring_count = [&](int rings) {
    const std::vector<char> fine = fine_region(m, tips_radius, {v}, 0.0, rings);
    std::set<int> added;
    for (std::size_t t = 0; t < fine.size(); ++t)
      if (fine[t] && !disc[t]) added.insert(static_cast<int>(t));
    return added;
  };
  // Independent count: ring 1 is v's star; ring 2 the triangles touching v or a neighbour of v.
  std::set<int> star, star_of_star;
  std::set<int> neighbours{v};
  for (int k = m.vertex_neighbour_offset[static_cast<std::size_t>(v)];
       k < m.vertex_neighbour_offset[static_cast<std::size_t>(v) + 1]; ++k)
    neighbours.insert(m.vertex_neighbours[static_cast<std::size_t>(k)]);
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    for (int u : m.triangles[t]) {
      if (u == v) star.insert(static_cast<int>(t));
      if (neighbours.count(u)) star_of_star.insert(static_cast<int>(t));
    }
  const std::set<int> one = ring_count(1), two = ring_count(2);
  EXPECT_TRUE(std::includes(one.begin(), one.end(), star.begin(), star.end()));
  EXPECT_TRUE(std::includes(two.begin(), two.end(), star_of_star.begin(), star_of_star.end()));
  EXPECT_LE(one.size(), star.size() + 6);  // only the closing adds, a few notches at most
  EXPECT_LE(two.size(), star_of_star.size() + 12);
  EXPECT_GT(two.size(), one.size());
}
