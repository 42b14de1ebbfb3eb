// The crack set alone: which edges are cracks, when they were made, how they
// meet at vertices and connect to the wellbore wall (on hand-built grids).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "crack_mesh.hpp"
#include "sdgfrac/fracture/crack_interface.hpp"
#include "sdgfrac/fracture/crack_set.hpp"

using namespace sdgfrac;
using namespace sdgfrac::fracture;

namespace {
std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}
}  // namespace

TEST(CrackSet, PerforationsAreTheFirstCracksMadeAtTimeZeroAndPressurised) {
  // 8 x 8 grid, two perforations of two cells from the centre (the wall) along +x and +y.
  auto g = grid::make_grid_cracks(8, 2, 2);
  const CrackSet cracks(g.mesh);
  const std::vector<int> expected =
      sorted({g.edge(4, 4, 5, 4), g.edge(5, 4, 6, 4), g.edge(4, 4, 4, 5), g.edge(4, 5, 4, 6)});
  EXPECT_EQ(cracks.crack_count(), 4u);
  EXPECT_EQ(cracks.crack_edges(), expected);
  for (int e : expected) {
    EXPECT_TRUE(cracks.is_crack(e));
    EXPECT_TRUE(cracks.is_perforation(e));
    EXPECT_EQ(cracks.created(e), 0.0);
    EXPECT_TRUE(cracks.connected_to_wellbore(e));
    EXPECT_TRUE(cracks.pressurised(e));  // whatever pressure_in_new_cracks says
  }
  const int other = g.edge(1, 1, 2, 1);
  EXPECT_FALSE(cracks.is_crack(other));
  EXPECT_THROW(cracks.created(other), std::invalid_argument);
  EXPECT_THROW(cracks.pressurised(other), std::invalid_argument);
  const std::vector<bool> flags = cracks.cracked_edges();
  ASSERT_EQ(flags.size(), g.mesh.edge_count());
  EXPECT_EQ(std::count(flags.begin(), flags.end(), true), 4);
  for (int e : expected) EXPECT_TRUE(flags[static_cast<std::size_t>(e)]);
}

TEST(CrackSet, NewCracksKeepTheirCreationTimesAndAreListedByEdgeIndex) {
  auto g = grid::make_grid_cracks(8, 0, 0);
  CrackSet cracks(g.mesh);
  EXPECT_EQ(cracks.crack_count(), 0u);
  const int a = g.edge(1, 2, 2, 2), b = g.edge(5, 6, 5, 7);
  const int first = std::max(a, b), second = std::min(a, b);  // made out of index order
  cracks.add(first, 4e-6);
  cracks.add(second, 1.5e-6);
  EXPECT_EQ(cracks.created(first), 4e-6);
  EXPECT_EQ(cracks.created(second), 1.5e-6);
  EXPECT_FALSE(cracks.is_perforation(first));
  EXPECT_EQ(cracks.crack_edges(), (std::vector<int>{second, first}));
  EXPECT_EQ(cracks.crack_count(), 2u);
}

TEST(CrackSet, OnlyInteriorEdgesThatAreNotCracksCanBeAdded) {
  auto g = grid::make_grid_cracks(8, 1, 2);
  CrackSet cracks(g.mesh);
  EXPECT_THROW(cracks.add(g.edge(0, 0, 1, 0), 0.0), std::invalid_argument);  // outer boundary
  EXPECT_THROW(cracks.add(g.edge(4, 4, 5, 4), 0.0), std::invalid_argument);  // a perforation
  const int e = g.edge(2, 2, 2, 3);
  cracks.add(e, 1e-6);
  EXPECT_THROW(cracks.add(e, 2e-6), std::invalid_argument);
  EXPECT_EQ(cracks.created(e), 1e-6);  // the failed add changed nothing
  EXPECT_EQ(cracks.crack_count(), 2u + 1u);
}

TEST(CrackSet, TwoCracksJoinedAtAVertexAreBothCracksOfThatVertexOnly) {
  auto g = grid::make_grid_cracks(8, 0, 0);
  CrackSet cracks(g.mesh);
  const int a = g.edge(2, 3, 3, 3), b = g.edge(3, 3, 3, 4);  // an L with its corner at (3, 3)
  cracks.add(a, 0.0);
  cracks.add(b, 1e-6);
  EXPECT_EQ(sorted(cracks.crack_edges_at(g.id(3, 3))), sorted({a, b}));
  EXPECT_EQ(cracks.crack_edges_at(g.id(2, 3)), std::vector<int>{a});
  EXPECT_EQ(cracks.crack_edges_at(g.id(3, 4)), std::vector<int>{b});
  EXPECT_TRUE(cracks.crack_edges_at(g.id(6, 6)).empty());
  // Neither reaches the wall (the centre, (4, 4)).
  EXPECT_FALSE(cracks.connected_to_wellbore(a));
  EXPECT_FALSE(cracks.connected_to_wellbore(b));
}

TEST(CrackSet, ACrackJoiningAPerforationTipConnectsWhatItTouchesToTheWellbore) {
  // Perforation 0 runs (4, 4) -> (6, 4); the wall is the centre vertex (4, 4).
  auto g = grid::make_grid_cracks(8, 1, 2);
  CrackSet cracks(g.mesh, /*pressure_in_new_cracks=*/true);
  const int isolated = g.edge(7, 4, 7, 5);  // touches neither the wall nor the perforation
  const int at_wall = g.edge(3, 4, 4, 4);   // touches the wall vertex directly
  cracks.add(isolated, 0.0);
  cracks.add(at_wall, 0.0);
  EXPECT_FALSE(cracks.connected_to_wellbore(isolated));
  EXPECT_FALSE(cracks.pressurised(isolated));
  EXPECT_TRUE(cracks.connected_to_wellbore(at_wall));
  EXPECT_TRUE(cracks.pressurised(at_wall));
  // The bridge (6, 4) - (7, 4) joins the perforation tip to the isolated crack at (7, 4).
  const int bridge = g.edge(6, 4, 7, 4);
  cracks.add(bridge, 2e-6);
  EXPECT_TRUE(cracks.connected_to_wellbore(bridge));
  EXPECT_TRUE(cracks.connected_to_wellbore(isolated));
  EXPECT_TRUE(cracks.pressurised(isolated));
  // Without pressure in new cracks the connection is the same, the faces stay unloaded.
  CrackSet dry(g.mesh);
  dry.add(isolated, 0.0);
  dry.add(bridge, 0.0);
  EXPECT_TRUE(dry.connected_to_wellbore(isolated));
  EXPECT_FALSE(dry.pressurised(isolated));
  EXPECT_TRUE(dry.pressurised(g.edge(4, 4, 5, 4)));  // the perforation still is
}

TEST(CrackInterface, AddCrackMakesTheEdgeInBothPartsAndAFailedOneChangesNeither) {
  auto g = grid::make_grid_cracks(8, 0, 0);
  CrackInterface cracks(g.mesh, DamageModel{}, sdg::Loading{}, std::vector<double>(g.mesh.vertex_count(), 3e6));
  const int e = g.edge(2, 2, 3, 2);
  cracks.add_crack(e, 3e-6, 1e-6);
  EXPECT_EQ(cracks.crack_set().created(e), 1e-6);  // the earlier front time
  const EdgeQuadrature& rule = cracks.state().quadrature();
  const std::vector<InterfacePoint> points = cracks.state().points(e);
  ASSERT_EQ(points.size(), rule.points.size());
  for (std::size_t q = 0; q < points.size(); ++q) {
    EXPECT_DOUBLE_EQ(points[q].time, (1 - rule.points[q]) * 3e-6 + rule.points[q] * 1e-6);  // on the front
    EXPECT_EQ(points[q].damage, 0.0);
  }
  EXPECT_THROW(cracks.add_crack(e, 0.0, 0.0), std::invalid_argument);
  EXPECT_EQ(cracks.crack_set().created(e), 1e-6);
  for (std::size_t q = 0; q < points.size(); ++q) EXPECT_EQ(cracks.state().points(e)[q].time, points[q].time);
  const CrackNetwork net = cracks.network();
  ASSERT_EQ(net.edges.size(), 1u);
  EXPECT_EQ(net.edges[0], g.mesh.edges[static_cast<std::size_t>(e)].vertices);
  EXPECT_EQ(net.perforation[0], -1);
  EXPECT_TRUE(std::isinf(net.damaged_at[0]));
}
