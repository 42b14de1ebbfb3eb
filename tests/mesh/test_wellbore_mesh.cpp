// Properties of the paper's wellbore mesh (Fig. 3): conformity, orientation,
// angles, tags, areas, determinism.
#include <gtest/gtest.h>

#include <cstdint>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"

using namespace sdgfrac::mesh;

namespace {

MeshOptions coarse_options() {
  MeshOptions m;
  m.h_min = 0.02;
  m.h_max = 0.15;
  return m;
}

const Mesh& default_mesh() {
  static const Mesh mesh = make_wellbore_mesh(WellboreGeometry{}, MeshOptions{});
  return mesh;
}

}  // namespace

TEST(WellboreMesh, DefaultSizeIsFiveToTenThousandTriangles) {
  EXPECT_GE(default_mesh().triangle_count(), 5000u);
  EXPECT_LE(default_mesh().triangle_count(), 10000u);
}

TEST(WellboreMesh, EveryTriangleIsCounterClockwise) {
  const Mesh& mesh = default_mesh();
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) ASSERT_GT(triangle_area(mesh, int(t)), 0.0) << t;
}

TEST(WellboreMesh, ConformingEveryInteriorEdgeHasTwoTrianglesOfOppositeOrientation) {
  const Mesh& mesh = default_mesh();
  std::map<std::pair<int, int>, int> directed;
  for (const auto& tri : mesh.triangles)
    for (int i = 0; i < 3; ++i) ++directed[{tri[i], tri[(i + 1) % 3]}];
  for (const auto& [edge, count] : directed) {
    ASSERT_EQ(count, 1) << "directed edge used twice";
    bool has_twin = directed.count({edge.second, edge.first}) > 0;
    const Point& a = mesh.vertices[edge.first];
    const Point& b = mesh.vertices[edge.second];
    double half = 1.0;
    bool on_outer = (std::abs(a.x()) == half && a.x() == b.x()) || (std::abs(a.y()) == half && a.y() == b.y());
    bool on_wall = std::abs(a.norm() - 0.1) < 1e-3 && std::abs(b.norm() - 0.1) < 1e-3;
    if (!has_twin) {
      EXPECT_TRUE(on_outer || on_wall) << "hanging edge inside the domain";
    }
  }
  // Euler characteristic of a square with one hole: V - E + F = 0.
  EXPECT_EQ(long(mesh.vertex_count()) - long(mesh.edge_count()) + long(mesh.triangle_count()), 0);
}

double smallest_angle_deg(const Mesh& mesh) {
  double smallest = std::numbers::pi;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    smallest = std::min(smallest, triangle_min_angle(mesh, int(t)));
  return smallest * 180 / std::numbers::pi;
}

int two_triangle_wall_vertices(const Mesh& mesh) {
  int n = 0;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    if ((mesh.vertex_tags[v] & vertex_wellbore_wall) &&
        mesh.vertex_triangle_offset[v + 1] - mesh.vertex_triangle_offset[v] == 2)
      ++n;
  return n;
}

TEST(WellboreMesh, MinimumAngleAtLeastTwentyFiveDegrees) {
  // CGAL's refinement bound, on the mesh before the wall fans are split.
  MeshOptions m;
  m.split_wall_fans = false;
  EXPECT_GE(smallest_angle_deg(make_wellbore_mesh(WellboreGeometry{}, m)), 25.0 - 1e-9);
}

TEST(WellboreMesh, NoWallVertexHasOnlyTwoTrianglesAndTheSplitKeepsTheAngles) {
  // The mesher leaves wall vertices whose star is two triangles (16 of the
  // default mesh's 88); the wall stress creeps there under a held load
  // (docs/mesh.md). The split gives each a third and costs a few degrees of
  // the 25-degree bound in the triangles it touches.
  for (std::uint64_t seed : {0, 1, 3}) {
    MeshOptions m;
    m.perturbation_seed = seed;
    m.split_wall_fans = false;
    const Mesh before = make_wellbore_mesh(WellboreGeometry{}, m);
    m.split_wall_fans = true;
    const Mesh after = make_wellbore_mesh(WellboreGeometry{}, m);
    const int fans = two_triangle_wall_vertices(before);
    EXPECT_GT(fans, 0) << "seed " << seed;
    EXPECT_EQ(two_triangle_wall_vertices(after), 0) << "seed " << seed;
    EXPECT_EQ(after.vertex_count(), before.vertex_count() + static_cast<std::size_t>(fans));
    EXPECT_EQ(after.triangle_count(), before.triangle_count() + 2 * static_cast<std::size_t>(fans));
    EXPECT_GE(smallest_angle_deg(after), 20.0) << "seed " << seed;
    for (std::size_t t = 0; t < after.triangle_count(); ++t) ASSERT_GT(triangle_area(after, int(t)), 0);
    double sum = 0;
    for (double a : after.patch_area) sum += a;
    double sum_before = 0;
    for (double a : before.patch_area) sum_before += a;
    EXPECT_NEAR(sum, sum_before, 1e-10);  // the same domain
  }
}

// Area of the hole the wall edges enclose (shoelace over the wall edges, which
// have the domain on their left, so the hole on their right).
double wall_polygon_area(const Mesh& mesh) {
  double twice = 0;
  for (const Edge& e : mesh.edges) {
    if (e.tag != EdgeTag::wellbore_wall) continue;
    const Point& a = mesh.vertices[static_cast<std::size_t>(e.vertices[0])];
    const Point& b = mesh.vertices[static_cast<std::size_t>(e.vertices[1])];
    twice -= a.x() * b.y() - a.y() * b.x();
  }
  return 0.5 * twice;
}

TEST(WellboreMesh, PatchAreasSumToSquareMinusHole) {
  const Mesh& mesh = default_mesh();
  double sum = 0;
  for (double a : mesh.patch_area) sum += a;
  const double r = 0.1;
  // The hole is a polygon inscribed in the circle (every wall vertex, the
  // mesher's Steiner points too, on it): its area lies between that of the
  // input polygon of n sides (n >= 2 pi r / h_min) and pi r^2.
  const double n = std::ceil(2 * std::numbers::pi * r / MeshOptions{}.h_min / 4) * 4;
  const double input_polygon = 0.5 * n * r * r * std::sin(2 * std::numbers::pi / n);
  const double hole = wall_polygon_area(mesh);
  EXPECT_GE(hole, input_polygon - 1e-12);
  EXPECT_LE(hole, std::numbers::pi * r * r);
  EXPECT_NEAR(sum, 4.0 - hole, 1e-10);
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    if (mesh.vertex_tags[v] & vertex_wellbore_wall) {
      EXPECT_NEAR(mesh.vertices[v].norm(), r, 1e-14);
    }
  for (double a : mesh.patch_area) EXPECT_GT(a, 0.0);
}

TEST(WellboreMesh, PerforationEdgesAreCollinearWithTheirDirectionAndHaveTheRightLength) {
  const WellboreGeometry g;
  const Mesh& mesh = default_mesh();
  std::vector<double> length(4, 0.0);
  for (const Edge& e : mesh.edges) {
    if (e.tag != EdgeTag::perforation) continue;
    ASSERT_GE(e.perforation, 0);
    ASSERT_LT(e.perforation, 4);
    const Point dir(std::cos(e.perforation * std::numbers::pi / 2), std::sin(e.perforation * std::numbers::pi / 2));
    for (int v : e.vertices) {
      const Point& x = mesh.vertices[v];
      EXPECT_NEAR(x.x() * dir.y() - x.y() * dir.x(), 0.0, 1e-12) << "off the perforation line";
      EXPECT_GE(x.dot(dir), g.wellbore_radius - 1e-12);
      EXPECT_LE(x.dot(dir), g.wellbore_radius + g.perforation_length + 1e-12);
    }
    EXPECT_NE(e.triangles[1], -1) << "a perforation is an interior edge with two faces";
    length[e.perforation] += (mesh.vertices[e.vertices[1]] - mesh.vertices[e.vertices[0]]).norm();
  }
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(length[k], g.perforation_length, 1e-12) << "perforation " << k;
}

TEST(WellboreMesh, BoundaryTagsMatchGeometry) {
  const Mesh& mesh = default_mesh();
  double wall_length = 0, outer_length = 0;
  for (const Edge& e : mesh.edges) {
    const Point& a = mesh.vertices[e.vertices[0]];
    const Point& b = mesh.vertices[e.vertices[1]];
    double len = (b - a).norm();
    switch (e.tag) {
      case EdgeTag::outer_boundary:
        EXPECT_EQ(e.triangles[1], -1);
        EXPECT_TRUE((std::abs(a.x()) == 1.0 && a.x() == b.x()) || (std::abs(a.y()) == 1.0 && a.y() == b.y()));
        outer_length += len;
        break;
      case EdgeTag::wellbore_wall:
        EXPECT_EQ(e.triangles[1], -1);
        EXPECT_LE(a.norm(), 0.1 + 1e-12);
        EXPECT_GE(a.norm(), 0.1 * std::cos(std::numbers::pi / 32) - 1e-12);
        wall_length += len;
        break;
      case EdgeTag::interior:
      case EdgeTag::perforation: EXPECT_NE(e.triangles[1], -1); break;
    }
  }
  EXPECT_NEAR(outer_length, 8.0, 1e-12);
  EXPECT_NEAR(wall_length, 2 * std::numbers::pi * 0.1, 2e-3);
}

TEST(WellboreMesh, PerforationTipsAreTaggedVerticesAtTheTips) {
  const WellboreGeometry g;
  const Mesh& mesh = default_mesh();
  ASSERT_EQ(mesh.perforation_tips.size(), 4u);
  for (int k = 0; k < 4; ++k) {
    int v = mesh.perforation_tips[k];
    EXPECT_TRUE(mesh.vertex_tags[v] & vertex_perforation_tip);
    EXPECT_NEAR((mesh.vertices[v] - 0.2 * perforation_direction(g, k)).norm(), 0.0, 1e-14);
    EXPECT_TRUE(mesh.vertex_tags[mesh.perforation_roots[k]] & vertex_wellbore_wall);
    EXPECT_TRUE(mesh.vertex_tags[mesh.perforation_roots[k]] & vertex_perforation);
  }
  int tips = 0;
  for (auto tag : mesh.vertex_tags) tips += (tag & vertex_perforation_tip) ? 1 : 0;
  EXPECT_EQ(tips, 4);
}

TEST(WellboreMesh, GradedFromHminAtTheWallToHmaxOutside) {
  const Mesh& mesh = default_mesh();
  const MeshOptions m;
  double wall_max = 0, outer_min = 1e9;
  for (const Edge& e : mesh.edges) {
    double len = (mesh.vertices[e.vertices[1]] - mesh.vertices[e.vertices[0]]).norm();
    if (e.tag == EdgeTag::wellbore_wall) wall_max = std::max(wall_max, len);
    if (e.tag == EdgeTag::outer_boundary) outer_min = std::min(outer_min, len);
  }
  EXPECT_LE(wall_max, m.h_min * 1.0001);
  EXPECT_GT(outer_min, 0.3 * m.h_max);
  EXPECT_LE(outer_min, m.h_max * 1.0001);
}

TEST(WellboreMesh, WallVerticesStayOnTheChordsWhenAsked) {
  MeshOptions m = coarse_options();
  m.wall_on_circle = false;
  const Mesh mesh = make_wellbore_mesh(WellboreGeometry{}, m);
  int inside = 0;
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    if ((mesh.vertex_tags[v] & vertex_wellbore_wall) && mesh.vertices[v].norm() < 0.1 * (1 - 1e-9)) ++inside;
  EXPECT_GT(inside, 0);  // the coarse mesh's Steiner points on the wall chords
  double sum = 0;
  for (double a : mesh.patch_area) sum += a;
  EXPECT_NEAR(sum, 4.0 - wall_polygon_area(mesh), 1e-10);
}

TEST(WellboreMesh, IdenticalInputsGiveIdenticalMeshes) {
  const Mesh a = make_wellbore_mesh(WellboreGeometry{}, coarse_options());
  const Mesh b = make_wellbore_mesh(WellboreGeometry{}, coarse_options());
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles, b.triangles);
  for (std::size_t v = 0; v < a.vertices.size(); ++v) EXPECT_EQ(a.vertices[v], b.vertices[v]);
}

TEST(WellboreMesh, PerturbationSeedChangesTheMeshAndKeepsItsQuality) {
  MeshOptions m = coarse_options();
  const Mesh plain = make_wellbore_mesh(WellboreGeometry{}, m);
  m.perturbation_seed = 7;
  const Mesh p7 = make_wellbore_mesh(WellboreGeometry{}, m);
  const Mesh p7again = make_wellbore_mesh(WellboreGeometry{}, m);
  m.perturbation_seed = 8;
  const Mesh p8 = make_wellbore_mesh(WellboreGeometry{}, m);
  EXPECT_NE(plain.vertices.size() == p7.vertices.size() && plain.triangles == p7.triangles, true);
  EXPECT_NE(p7.triangles == p8.triangles && p7.vertices.size() == p8.vertices.size(), true);
  EXPECT_EQ(p7.triangles, p7again.triangles);
  EXPECT_GE(smallest_angle_deg(p7), 20.0);  // 25 from CGAL, less where wall fans were split
  double sum = 0;
  for (double a : p7.patch_area) sum += a;
  EXPECT_NEAR(sum, 4.0 - wall_polygon_area(p7), 1e-10);
}

TEST(WellboreMesh, SizeFieldReplacesTheLinearGrading) {
  // Fine (3 cm) on the right of x = 0.5, coarse (15 cm) elsewhere. The linear
  // grading would give 8-15 cm out there (h_min 2 cm at d = 0 to h_max 15 cm
  // at d = 0.9 m), so edges <= 3 cm on the right can come only from the field.
  MeshOptions m = coarse_options();
  m.size_field = [](const Point& x) { return x.x() > 0.5 ? 0.03 : 0.15; };
  const Mesh mesh = make_wellbore_mesh(WellboreGeometry{}, m);
  const Mesh graded = make_wellbore_mesh(WellboreGeometry{}, coarse_options());
  auto longest_edge = [](const Mesh& of, int t) {
    const auto& tri = of.triangles[t];
    double longest = 0;
    for (int i = 0; i < 3; ++i)
      longest = std::max(longest, (of.vertices[tri[i]] - of.vertices[tri[(i + 1) % 3]]).norm());
    return longest;
  };
  auto right_side = [](const Mesh& of, int t) {
    const auto& tri = of.triangles[t];
    return (of.vertices[tri[0]] + of.vertices[tri[1]] + of.vertices[tri[2]]).x() / 3 > 0.5;
  };
  double longest_right = 0, graded_longest_right = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    if (right_side(mesh, int(t))) longest_right = std::max(longest_right, longest_edge(mesh, int(t)));
  for (std::size_t t = 0; t < graded.triangle_count(); ++t)
    if (right_side(graded, int(t))) graded_longest_right = std::max(graded_longest_right, longest_edge(graded, int(t)));
  EXPECT_LE(longest_right, 0.03 * (1 + 1e-9));
  EXPECT_GT(graded_longest_right, 0.06);
  EXPECT_GE(smallest_angle_deg(mesh), 20.0);
  double sum = 0;
  for (double a : mesh.patch_area) sum += a;
  EXPECT_NEAR(sum, 4.0 - wall_polygon_area(mesh), 1e-10);
  EXPECT_DOUBLE_EQ(target_edge_length(WellboreGeometry{}, m, Point(0.9, 0.0)), 0.03);
}

TEST(WellboreMesh, BadInputNamesTheOption) {
  auto expect_refused = [](WellboreGeometry g, MeshOptions m, const std::string& key) {
    try {
      make_wellbore_mesh(g, m);
      ADD_FAILURE() << "accepted bad " << key;
    } catch (const sdgfrac::InputError& e) {
      EXPECT_EQ(e.key(), key);
    }
  };
  WellboreGeometry g;
  MeshOptions m = coarse_options();
  g.wellbore_radius = 0;
  expect_refused(g, m, "geometry.wellbore_radius");
  g = {};
  g.wellbore_radius = -0.1;
  expect_refused(g, m, "geometry.wellbore_radius");
  g = {};
  g.perforation_length = 0.95;
  expect_refused(g, m, "geometry.perforation_length");
  g = {};
  g.perforation_count = 40;
  expect_refused(g, m, "geometry.perforation_count");
  g = {};
  m.h_min = 0.2;
  m.h_max = 0.1;
  expect_refused(g, m, "mesh.h_min");
}
