// The bounds checked before meshing (mesh::validate): the triangle-count
// estimate against meshes actually built, and the stop callback.
#include <gtest/gtest.h>

#include <cstdio>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/mesh/wellbore_mesh.hpp"

using namespace sdgfrac::mesh;

namespace {
struct Case {
  double domain_size, h_min, h_max;
  int perforations;
};
}  // namespace

TEST(MeshLimits, TriangleEstimateIsWithinAFactorOfTwoOfTheMesh) {
  for (const Case c : {Case{2.0, 0.0125, 0.1, 4}, Case{2.0, 0.05, 0.2, 4}, Case{2.0, 0.02, 0.02, 4},
                       Case{6.0, 0.0125, 0.3, 4}, Case{2.0, 0.0125, 0.1, 0}, Case{3.0, 0.01, 0.25, 8}}) {
    WellboreGeometry g;
    g.domain_size = c.domain_size;
    g.perforation_count = c.perforations;
    MeshOptions m;
    m.h_min = c.h_min;
    m.h_max = c.h_max;
    const double estimate = estimated_triangle_count(g, m);
    const double actual = static_cast<double>(make_wellbore_mesh(g, m).triangle_count());
    std::printf("%g %g %g: estimate %g actual %g ratio %g\n", c.domain_size, c.h_min, c.h_max, estimate, actual,
                estimate / actual);
    EXPECT_GT(estimate, 0.5 * actual) << "domain " << c.domain_size << " h " << c.h_min << ".." << c.h_max;
    EXPECT_LT(estimate, 2.0 * actual) << "domain " << c.domain_size << " h " << c.h_min << ".." << c.h_max;
  }
}

TEST(MeshLimits, TooManyTrianglesIsRefusedBeforeMeshing) {
  WellboreGeometry g;
  g.domain_size = 1000;
  MeshOptions m;
  EXPECT_GT(estimated_triangle_count(g, m), max_triangles);
  EXPECT_THROW(validate(g, m), sdgfrac::InputError);
}

TEST(MeshLimits, StepwiseRefinementGivesTheSameMeshAndStops) {
  WellboreGeometry g;
  MeshOptions m;
  m.h_min = 0.05;
  m.h_max = 0.2;
  const Mesh whole = make_wellbore_mesh(g, m);
  int asked = 0;
  const Mesh stepwise = make_wellbore_mesh(g, m, [&asked] { return ++asked > 0; });
  EXPECT_GT(asked, 1);
  EXPECT_EQ(whole.vertices, stepwise.vertices);
  EXPECT_EQ(whole.triangles, stepwise.triangles);
  EXPECT_THROW(make_wellbore_mesh(g, m, [] { return false; }), MeshingStopped);
}
