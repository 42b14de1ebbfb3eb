// Topology of structured meshes, checked against counts known in closed form.
#include <gtest/gtest.h>

#include "sdgfrac/mesh/mesh.hpp"

using namespace sdgfrac::mesh;

TEST(MeshTopology, StructuredRectangleCountsFollowEuler) {
  const int nx = 5, ny = 3;
  Mesh mesh = structured_rectangle(0, 0, 2.0, 1.0, nx, ny);
  EXPECT_EQ(mesh.vertex_count(), std::size_t((nx + 1) * (ny + 1)));
  EXPECT_EQ(mesh.triangle_count(), std::size_t(2 * nx * ny));
  EXPECT_EQ(mesh.edge_count(), std::size_t(nx * (ny + 1) + ny * (nx + 1) + nx * ny));
  int boundary = 0;
  for (const Edge& e : mesh.edges) boundary += e.tag == EdgeTag::outer_boundary;
  EXPECT_EQ(boundary, 2 * (nx + ny));
}

TEST(MeshTopology, PatchAreasSumToTheRectangleArea) {
  Mesh mesh = structured_rectangle(-1, -1, 2.0, 3.0, 4, 6);
  double sum = 0;
  for (double a : mesh.patch_area) sum += a;
  EXPECT_NEAR(sum, 6.0, 1e-13);
  // With alternating diagonals, an interior vertex with i + j even is the
  // corner of 8 half-cells, one with i + j odd of 4 (cells 0.5 x 0.5).
  const double half_cell = 0.5 * 0.5 / 2;
  EXPECT_NEAR(mesh.patch_area[2 * 5 + 2], 8 * half_cell / 3, 1e-14);
  EXPECT_NEAR(mesh.patch_area[2 * 5 + 1], 4 * half_cell / 3, 1e-14);
}

TEST(MeshTopology, EdgeSidesAreLeftAndRight) {
  Mesh mesh = structured_rectangle(0, 0, 1.0, 1.0, 3, 3);
  for (const Edge& e : mesh.edges) {
    const auto& left = mesh.triangles[e.triangles[0]];
    bool found = false;
    for (int i = 0; i < 3; ++i) found |= left[i] == e.vertices[0] && left[(i + 1) % 3] == e.vertices[1];
    EXPECT_TRUE(found) << "left triangle does not traverse v0 -> v1";
    if (e.triangles[1] >= 0) {
      const auto& right = mesh.triangles[e.triangles[1]];
      bool reverse = false;
      for (int i = 0; i < 3; ++i) reverse |= right[i] == e.vertices[1] && right[(i + 1) % 3] == e.vertices[0];
      EXPECT_TRUE(reverse);
    }
  }
}

TEST(MeshTopology, TriangleEdgesAreOppositeTheirVertex) {
  Mesh mesh = structured_rectangle(0, 0, 1.0, 1.0, 2, 2);
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    for (int i = 0; i < 3; ++i) {
      const Edge& e = mesh.edges[mesh.triangle_edges[t][i]];
      EXPECT_NE(e.vertices[0], mesh.triangles[t][i]);
      EXPECT_NE(e.vertices[1], mesh.triangles[t][i]);
    }
}

TEST(MeshTopology, RejectsClockwiseTriangles) {
  Mesh mesh;
  mesh.vertices = {{0, 0}, {1, 0}, {0, 1}};
  mesh.triangles = {{0, 2, 1}};
  EXPECT_THROW(build_topology(mesh, {}), std::invalid_argument);
}
