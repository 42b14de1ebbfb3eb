// The front and the per-triangle pitch bound (docs/design.md, "Spacetime DG").
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/front.hpp"
#include "test_tent_pitch_meshes.hpp"

namespace sdgfrac::sdg {
namespace {

using mesh::Point;

TEST(Front, BarycentricGradientsHaveLengthOneOverHeightAndSumToZero) {
  // Triangle (0,0), (4,0), (1,3): heights 3 (over the base), and from the
  // area 6: h_i = 2 * 6 / |opposite edge|.
  const Point p0(0, 0), p1(4, 0), p2(1, 3);
  const auto g = barycentric_gradients(p0, p1, p2);
  EXPECT_NEAR(g[2].norm(), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(g[0].norm(), (p2 - p1).norm() / 12.0, 1e-15);
  EXPECT_NEAR(g[1].norm(), (p2 - p0).norm() / 12.0, 1e-15);
  EXPECT_NEAR((g[0] + g[1] + g[2]).norm(), 0.0, 1e-15);
  // lambda_2 grows towards p2: its gradient is +y.
  EXPECT_NEAR(g[2].x(), 0.0, 1e-15);
  EXPECT_GT(g[2].y(), 0.0);
}

TEST(Front, GradientOfLinearTimeFieldIsExact) {
  // tau(x, y) = 1 + 2x - 3y sampled at the vertices has gradient (2, -3).
  const Point p0(0.3, 0.1), p1(1.7, 0.4), p2(0.9, 2.2);
  auto tau = [](const Point& p) { return 1.0 + 2.0 * p.x() - 3.0 * p.y(); };
  const Eigen::Vector2d g = time_gradient(barycentric_gradients(p0, p1, p2), {tau(p0), tau(p1), tau(p2)});
  EXPECT_NEAR(g.x(), 2.0, 1e-13);
  EXPECT_NEAR(g.y(), -3.0, 1e-13);
}

TEST(Front, DegenerateTriangleIsRejected) {
  EXPECT_THROW(barycentric_gradients(Point(0, 0), Point(1, 1), Point(2, 2)), std::invalid_argument);
}

TEST(Front, PitchBoundOnRightTriangleEqualsHandSolvedRoot) {
  // V = (0,0), A = (1,0), B = (0,1), tau(A) = 0, tau(B) = 1/2, slope 1.
  // tau = t + (0 - t) x + (1/2 - t) y, so |grad tau|^2 = t^2 + (1/2 - t)^2 = 1,
  // i.e. 2 t^2 - t - 3/4 = 0 with larger root t = (1 + sqrt(7)) / 4.
  const auto g = barycentric_gradients(Point(0, 0), Point(1, 0), Point(0, 1));
  const double t = causal_time_limit(g, {0.0, 0.0, 0.5}, 0, 1.0);
  EXPECT_NEAR(t, (1.0 + std::sqrt(7.0)) / 4.0, 1e-14);
  // Scaled to physical size: legs a = 2 mm and b = 3 mm, slope s = 0.9 / 2981 s/m,
  // tau(A) = 1 us, tau(B) = 2 us, tau(V) currently 0.5 us (the bound does
  // not depend on it). ((tA - t)/a)^2 + ((tB - t)/b)^2 = s^2  =>
  // (1/a^2 + 1/b^2) t^2 - 2 (tA/a^2 + tB/b^2) t + tA^2/a^2 + tB^2/b^2 - s^2 = 0.
  const double a = 2e-3, b = 3e-3, s = 0.9 / 2981.0, tA = 1e-6, tB = 2e-6;
  const double qa = 1 / (a * a) + 1 / (b * b), qb = -2 * (tA / (a * a) + tB / (b * b)),
               qc = tA * tA / (a * a) + tB * tB / (b * b) - s * s;
  const double expected = (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
  const auto g2 = barycentric_gradients(Point(0, 0), Point(a, 0), Point(0, b));
  EXPECT_NEAR(causal_time_limit(g2, {0.5e-6, tA, tB}, 0, s), expected, 1e-12 * expected);
  // The vertex slot does not matter: same triangle listed from A.
  const auto g3 = barycentric_gradients(Point(a, 0), Point(0, b), Point(0, 0));
  EXPECT_NEAR(causal_time_limit(g3, {tA, tB, 0.5e-6}, 2, s), expected, 1e-12 * expected);
}

TEST(Front, PitchBoundMakesTheTriangleExactlyCritical) {
  const Point x0(0.1, 0.2), x1(0.5, 0.1), x2(0.3, 0.45);
  const auto g = barycentric_gradients(x0, x1, x2);
  const double s = 2.0;
  const double t = causal_time_limit(g, {0.0, 0.3, 0.2}, 0, s);
  EXPECT_NEAR(testing::slope_by_linear_system(x0, x1, x2, t, 0.3, 0.2), s, 1e-12);
  // Slightly below: causal; slightly above: not.
  EXPECT_LT(testing::slope_by_linear_system(x0, x1, x2, t - 1e-6, 0.3, 0.2), s);
  EXPECT_GT(testing::slope_by_linear_system(x0, x1, x2, t + 1e-6, 0.3, 0.2), s);
}

TEST(Front, NoRootWhenTheOtherTwoVerticesAreAlreadyTooSteep) {
  // tau(A) - tau(B) over |AB| = 1 exceeds slope 0.5 whatever V does.
  const auto g = barycentric_gradients(Point(0, 0), Point(1, 0), Point(0, 1));
  EXPECT_EQ(causal_time_limit(g, {0.0, 1.0, 0.0}, 0, 0.5), -std::numeric_limits<double>::infinity());
}

TEST(Front, EdgeSlopeBoundIsNotCausalButTriangleGradientBoundIs) {
  // Right isosceles triangle V = (0,0), A = (1,0), B = (0,1), tau(A) = tau(B) = 0.
  // Edge slopes: t / 1 on both edges, so the edge bound allows t = s.
  // But tau = t (1 - x - y) has |grad tau| = sqrt(2) t: causal only for
  // t <= s / sqrt(2) (the height of V over AB is 1 / sqrt(2)).
  const std::array<Point, 3> x{Point(0, 0), Point(1, 0), Point(0, 1)};
  const double s = 1.0 / 2981.0;
  const double edge_bound = edge_slope_time_limit(x, {0, 0, 0}, 0, s);
  const double triangle_bound = causal_time_limit(barycentric_gradients(x[0], x[1], x[2]), {0, 0, 0}, 0, s);
  EXPECT_NEAR(edge_bound, s, 1e-18);
  EXPECT_NEAR(triangle_bound, s / std::sqrt(2.0), 1e-18);
  EXPECT_LT(triangle_bound, edge_bound);
  // At the edge bound both edge slopes equal s, yet the triangle is steeper.
  const double slope_at_edge_bound = testing::slope_by_linear_system(x[0], x[1], x[2], edge_bound, 0, 0);
  EXPECT_NEAR((edge_bound - 0.0) / (x[1] - x[0]).norm(), s, 1e-18);
  EXPECT_GT(slope_at_edge_bound, 1.4 * s);
  EXPECT_NEAR(testing::slope_by_linear_system(x[0], x[1], x[2], triangle_bound, 0, 0), s, 1e-12 * s);
}

TEST(Front, FlatFrontIsCausalAndReportsItsTime) {
  const mesh::Mesh m = mesh::structured_rectangle(0, 0, 1, 1, 3, 2);
  Front front(m, 2.5e-4);
  EXPECT_TRUE(front.is_flat(2.5e-4));
  EXPECT_EQ(front.min_time(), 2.5e-4);
  EXPECT_EQ(front.max_time(), 2.5e-4);
  for (int t = 0; t < static_cast<int>(m.triangle_count()); ++t) {
    EXPECT_EQ(front.slope(t), 0.0);
    EXPECT_TRUE(front.is_causal(t, 2981.0, 0.9));
  }
}

TEST(Front, IsCausalComparesTheTriangleGradientWithSafetyOverSpeed) {
  // Unit square split into two triangles; raise vertex 0 (0,0) by t: on the
  // triangle (0,0),(1,0),(1,1) tau = t (1 - x) has |grad| = t.
  const mesh::Mesh m = mesh::structured_rectangle(0, 0, 1, 1, 1, 1);
  Front front(m);
  const double c = 2981.0, safety = 0.9;
  front.set_time(0, 0.99 * safety / c);
  for (int t = 0; t < 2; ++t) EXPECT_TRUE(front.is_causal(t, c, safety));
  front.set_time(0, 1.01 * safety / c);
  bool any_non_causal = false;
  for (int t = 0; t < 2; ++t) any_non_causal = any_non_causal || !front.is_causal(t, c, safety);
  EXPECT_TRUE(any_non_causal);
  EXPECT_THROW(front.is_causal(0, -1.0, safety), std::invalid_argument);
  EXPECT_THROW(front.is_causal(0, c, 1.5), std::invalid_argument);
}

}  // namespace
}  // namespace sdgfrac::sdg
