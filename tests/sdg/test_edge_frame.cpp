// The local frame of a mesh edge (sdg/edge_frame.hpp): the orientation the
// tent kernel and the crack interfaces share.
#include <gtest/gtest.h>

#include <cmath>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/edge_frame.hpp"

using namespace sdgfrac;
using Eigen::Vector2d;

TEST(EdgeFrame, RotationHasColumnsNormalAndTangentAndTangentRunsFromVertex0To1) {
  const mesh::Mesh m = mesh::structured_rectangle(0, 0, 2, 1, 4, 3);
  for (std::size_t e = 0; e < m.edge_count(); ++e) {
    const auto& v = m.edges[e].vertices;
    const sdg::EdgeFrame f = sdg::edge_frame(m, static_cast<int>(e));
    const Vector2d d = m.vertices[v[1]] - m.vertices[v[0]];
    EXPECT_EQ(f.origin, m.vertices[v[0]]);
    EXPECT_NEAR(f.length, std::hypot(d.x(), d.y()), 1e-15);
    EXPECT_NEAR((f.tangent * f.length - d).norm(), 0.0, 1e-15);
    // n is the tangent rotated by -90 degrees: the tangent is n rotated by +90.
    EXPECT_NEAR((f.n - Vector2d(f.tangent.y(), -f.tangent.x())).norm(), 0.0, 1e-15);
    EXPECT_EQ(f.R.col(0), f.n);
    EXPECT_EQ(f.R.col(1), f.tangent);
    EXPECT_NEAR(f.R(0, 0) * f.R(1, 1) - f.R(0, 1) * f.R(1, 0), 1.0, 1e-15);  // a rotation
    const Vector2d g(0.3, -0.7);
    EXPECT_NEAR((f.to_local(g) - f.R.transpose() * g).norm(), 0.0, 1e-15);
    EXPECT_NEAR((f.to_global(f.to_local(g)) - g).norm(), 0.0, 1e-15);
  }
}

TEST(EdgeFrame, NormalOfAHorizontalEdgePointsDownIntoItsMinusSide) {
  // The bottom-left square's lower edge runs (0,0) -> (1,0) or back; side + is
  // on its left, so n = (0, -1) for (0,0) -> (1,0).
  const mesh::Mesh m = mesh::structured_rectangle(0, 0, 1, 1, 1, 1);
  int checked = 0;
  for (std::size_t e = 0; e < m.edge_count(); ++e) {
    const auto& v = m.edges[e].vertices;
    const Vector2d a = m.vertices[v[0]], b = m.vertices[v[1]];
    if (a.y() != 0.0 || b.y() != 0.0) continue;
    const sdg::EdgeFrame f = sdg::edge_frame(m, static_cast<int>(e));
    const double sign = b.x() > a.x() ? 1.0 : -1.0;
    EXPECT_EQ(f.n, Vector2d(0.0, -sign));
    EXPECT_EQ(f.tangent, Vector2d(sign, 0.0));
    ++checked;
  }
  EXPECT_EQ(checked, 1);
}
