// Crack-network metrics on hand-built networks of a 12 x 12 grid of [-1, 1]^2
// (cell h = 1/6) with four perforations of two cells from the centre vertex
// (standing in for a wellbore of radius 0). Answers counted by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "crack_mesh.hpp"
#include "sdgfrac/fracture/crack_metrics.hpp"

using namespace sdgfrac;
using namespace sdgfrac::fracture;

namespace {

const double h = 1.0 / 6.0;

struct Builder {
  grid::GridCracks g = grid::make_grid_cracks(12, 4, 2);
  CrackNetwork net;
  Builder() {
    for (std::size_t e = 0; e < g.mesh.edge_count(); ++e)
      if (g.mesh.edges[e].tag == mesh::EdgeTag::perforation) add(static_cast<int>(e), 1.0);
  }
  void add(int edge, double D) {
    net.edges.push_back(g.mesh.edges[edge].vertices);
    net.damage.push_back(D);
    net.opening.push_back(0.0);
    net.perforation.push_back(-1);
  }
  void path(int i, int j, int di, int dj, int steps, double D = 1.0) {
    for (int e : g.path(i, j, di, dj, steps)) add(e, D);
  }
};

NetworkOptions options() {
  NetworkOptions o;
  o.wellbore_radius = 0.0;
  return o;
}

}  // namespace

TEST(CrackMetrics, UngrownPerforationsGiveNoCracksAndTheirOwnReach) {
  Builder b;
  NetworkMetrics m;
  network_metrics(b.g.mesh, b.net, options(), m);
  EXPECT_EQ(m.active_perforations, 0);
  EXPECT_EQ(m.crack_count, 0);
  EXPECT_EQ(m.microcracks, 0);
  EXPECT_EQ(m.branching_events, 0);  // the centre has degree 4 but is on the wall
  EXPECT_EQ(m.fracture_length, 0.0);
  EXPECT_EQ(m.damage_weighted_length, 0.0);
  ASSERT_EQ(m.perforations.size(), 4u);
  for (const auto& p : m.perforations) EXPECT_NEAR(p.radial_reach, 2 * h, 1e-12);
}

TEST(CrackMetrics, HandBuiltNetworkWithGrowthBranchingMicrocrackAndPartialDamage) {
  Builder b;
  b.path(8, 6, 1, 0, 2);        // perforation 0 (+x, tip (8,6)) grows straight 2 cells
  b.path(6, 8, 0, 1, 1);        // perforation 1 (+y, tip (6,8)) grows 1 cell to (6,9) ...
  b.path(6, 9, -1, 0, 2);       // ... and branches left ...
  b.path(6, 9, 1, 0, 2);        // ... and right: a T at (6,9)
  b.path(1, 1, 1, 0, 2);        // a microcrack far from everything
  b.path(4, 6, -1, 0, 1, 0.5);  // half-damaged edge at perforation 2's tip (4,6)
  NetworkMetrics m;
  network_metrics(b.g.mesh, b.net, options(), m);
  EXPECT_EQ(m.active_perforations, 2);
  EXPECT_TRUE(m.perforations[0].active);
  EXPECT_TRUE(m.perforations[1].active);
  EXPECT_FALSE(m.perforations[2].active);  // D = 0.5 is not part of the crack graph
  EXPECT_FALSE(m.perforations[3].active);
  EXPECT_EQ(m.crack_count, 1 + 3);  // straight crack; stem + two branches
  EXPECT_EQ(m.microcracks, 1);
  EXPECT_EQ(m.branching_events, 1);                       // (6,9)
  EXPECT_NEAR(m.fracture_length, 9 * h, 1e-12);           // 2 + 5 + 2 cells, D = 1
  EXPECT_NEAR(m.damage_weighted_length, 9.5 * h, 1e-12);  // + 0.5 x one cell
  EXPECT_NEAR(m.perforations[0].fracture_length, 2 * h, 1e-12);
  EXPECT_NEAR(m.perforations[1].fracture_length, 5 * h, 1e-12);
  EXPECT_NEAR(m.perforations[0].radial_reach, 4 * h, 1e-12);                // (10,6)
  EXPECT_NEAR(m.perforations[1].radial_reach, std::sqrt(13.0) * h, 1e-12);  // (4,9) and (8,9)
  EXPECT_NEAR(m.perforations[2].radial_reach, 2 * h, 1e-12);
  EXPECT_NEAR(m.radial_reach, 4 * h, 1e-12);  // the microcrack does not count
  // Edge ownership.
  assign_perforations(b.g.mesh, b.net, options());
  const std::size_t n = b.net.edges.size();
  EXPECT_EQ(b.net.perforation[8], 0);       // first grown edge
  EXPECT_EQ(b.net.perforation[n - 3], -1);  // microcrack
  EXPECT_EQ(b.net.perforation[n - 1], 2);   // the half-damaged edge touches perforation 2
  const auto growth = perforation_growth(b.g.mesh, b.net, options());
  EXPECT_NEAR(growth[0], 2 * h, 1e-12);
  EXPECT_NEAR(growth[1], 5 * h, 1e-12);
  EXPECT_EQ(growth[2], 0.0);
}

TEST(CrackMetrics, ActivationNeedsGrowthOfAtLeastTheActivationLength) {
  Builder b;
  b.path(8, 6, 1, 0, 1);  // one cell, h = 0.1667 m
  NetworkOptions o = options();
  o.activation_length = 0.2;
  NetworkMetrics m;
  network_metrics(b.g.mesh, b.net, o, m);
  EXPECT_EQ(m.active_perforations, 0);
  o.activation_length = h;  // exactly reached
  network_metrics(b.g.mesh, b.net, o, m);
  EXPECT_EQ(m.active_perforations, 1);
}

TEST(CrackMetrics, BranchAtThePerforationTipAndLoopsCountOnce) {
  Builder b;
  b.path(6, 4, 1, 0, 2);   // perforation 3 (-y, tip (6,4)) branches at its tip: right ...
  b.path(6, 4, -1, 0, 2);  // ... and left
  // A closed square loop of four cells, isolated: one microcrack, one crack-free component.
  b.path(1, 9, 1, 0, 1), b.path(2, 9, 0, 1, 1), b.path(2, 10, -1, 0, 1), b.path(1, 10, 0, -1, 1);
  // A loop hanging off perforation 0's tip: stem (8,6)-(9,6), loop (9,6)-(10,6)-(10,7)-(9,7)-(9,6).
  b.path(8, 6, 1, 0, 1);
  b.path(9, 6, 1, 0, 1), b.path(10, 6, 0, 1, 1), b.path(10, 7, -1, 0, 1), b.path(9, 7, 0, -1, 1);
  NetworkMetrics m;
  network_metrics(b.g.mesh, b.net, options(), m);
  EXPECT_EQ(m.branching_events, 2);  // tip (6,4) has degree 3; (9,6) has degree 3
  EXPECT_EQ(m.crack_count, 2 + 2);   // two branches at the tip; stem + loop
  EXPECT_EQ(m.microcracks, 1);
  EXPECT_EQ(m.active_perforations, 2);
}

TEST(CrackMetrics, ActivationTimesComeFromTheEdgesDamageTimes) {
  // Perforation 0 (+x, tip (8,6)) grows 2 cells = 0.333 m, one edge at 3e-4 s
  // and one at 5e-4 s; perforation 1 grows one cell at 2e-4 s; a third edge
  // beyond perforation 1 is damaged only to 0.5 (never in the graph).
  // L_act = 0.25 m: perforation 0 is active from 5e-4 s (growth h, then 2h),
  // perforation 1 never (h = 0.167 m); with L_act = 0.1 m, 1 activates at
  // 2e-4 s and 0 at 3e-4 s, and the breakdown is p(2e-4).
  Builder b;
  b.net.damaged_at.assign(b.net.edges.size(), 0.0);  // perforations
  auto timed = [&](int i, int j, int di, int dj, double t, double D = 1.0) {
    b.path(i, j, di, dj, 1, D);
    b.net.damaged_at.push_back(D >= fully_damaged ? t : std::numeric_limits<double>::infinity());
  };
  timed(8, 6, 1, 0, 3e-4);
  timed(9, 6, 1, 0, 5e-4);
  timed(6, 8, 0, 1, 2e-4);
  timed(6, 9, 0, 1, 1e-4, 0.5);
  auto pressure = [](double t) { return 1e11 * t; };  // 10 MPa at 1e-4 s
  NetworkOptions o = options();
  o.activation_length = 0.25;
  NetworkMetrics m;
  activation_from_damage_times(b.g.mesh, b.net, o, pressure, m);
  ASSERT_EQ(m.perforations.size(), 4u);
  EXPECT_DOUBLE_EQ(m.perforations[0].activation_time, 5e-4);
  EXPECT_TRUE(std::isnan(m.perforations[1].activation_time));
  EXPECT_TRUE(std::isnan(m.perforations[2].activation_time));
  EXPECT_DOUBLE_EQ(m.breakdown_pressure, 50e6);
  o.activation_length = 0.1;
  activation_from_damage_times(b.g.mesh, b.net, o, pressure, m);
  EXPECT_DOUBLE_EQ(m.perforations[0].activation_time, 3e-4);
  EXPECT_DOUBLE_EQ(m.perforations[1].activation_time, 2e-4);
  EXPECT_DOUBLE_EQ(m.breakdown_pressure, 20e6);
  // Growth at each time agrees with network_at.
  EXPECT_NEAR(perforation_growth(b.g.mesh, network_at(b.net, 4e-4), o)[0], h, 1e-12);
  EXPECT_NEAR(perforation_growth(b.g.mesh, network_at(b.net, 1.0), o)[0], 2 * h, 1e-12);
}

TEST(CrackMetrics, NoGrowthMeansNoActivationAndNoBreakdown) {
  Builder b;
  b.net.damaged_at.assign(b.net.edges.size(), 0.0);
  NetworkMetrics m;
  activation_from_damage_times(
      b.g.mesh, b.net, options(), [](double) { return 1.0; }, m);
  EXPECT_TRUE(std::isnan(m.breakdown_pressure));
  for (const auto& p : m.perforations) EXPECT_TRUE(std::isnan(p.activation_time));
  Builder untimed;
  EXPECT_THROW(activation_from_damage_times(
                   untimed.g.mesh, untimed.net, options(), [](double) { return 1.0; }, m),
               std::invalid_argument);
}

TEST(CrackMetrics, NetworkEdgeThatIsNoMeshEdgeIsRejected) {
  Builder b;
  b.net.edges.push_back({0, 100});
  b.net.damage.push_back(1.0);
  NetworkMetrics m;
  EXPECT_THROW(network_metrics(b.g.mesh, b.net, options(), m), std::invalid_argument);
}

// The near-tip process zone (docs/fracture.md, "Crack-network metrics"): a
// crack that starts within l_pz of a perforation tip, inside the 30-degree
// cone about the perforation's direction, started at that tip. Here
// l_pz = 2 h (2 h_min of the grid) and L_act = 0.25 m (1.5 h).
namespace {
NetworkOptions with_process_zone() {
  NetworkOptions o = options();
  o.activation_length = 0.25;
  o.process_zone_length = 2 * h;
  return o;
}
}  // namespace

TEST(CrackMetrics, ProcessZoneConnectedCrackCountsAsBefore) {
  Builder b;
  b.path(8, 6, 1, 0, 2);  // perforation 0 (+x, tip (8,6)) grows 2 cells from its tip
  NetworkMetrics m;
  network_metrics(b.g.mesh, b.net, with_process_zone(), m);
  EXPECT_TRUE(m.perforations[0].active);
  EXPECT_EQ(m.active_perforations, 1);
  EXPECT_EQ(m.microcracks, 0);
  EXPECT_NEAR(perforation_growth(b.g.mesh, b.net, with_process_zone())[0], 2 * h, 1e-12);
}

TEST(CrackMetrics, CrackStartingOneElementAheadOfTheTipActivatesThePerforation) {
  Builder b;
  b.path(9, 6, 1, 0, 2);  // (9,6) -> (11,6): the edge (8,6)-(9,6) at the tip is not cracked
  NetworkOptions o = with_process_zone();
  NetworkMetrics m;
  network_metrics(b.g.mesh, b.net, o, m);
  EXPECT_TRUE(m.perforations[0].active);  // its nearest vertex is h ahead, on the axis
  EXPECT_EQ(m.microcracks, 0);
  EXPECT_NEAR(m.perforations[0].fracture_length, 2 * h, 1e-12);
  EXPECT_NEAR(m.perforations[0].radial_reach, 5 * h, 1e-12);  // (11,6)
  assign_perforations(b.g.mesh, b.net, o);
  EXPECT_EQ(b.net.perforation.back(), 0);
  // Without the zone (connected cracks only, the rule before 2026-12-15) it is a microcrack.
  o.process_zone_length = 0;
  network_metrics(b.g.mesh, b.net, o, m);
  EXPECT_FALSE(m.perforations[0].active);
  EXPECT_EQ(m.microcracks, 1);
  // Three cells ahead (3 h > l_pz) is too far.
  Builder far;
  far.path(11, 6, 1, 0, 1);
  far.path(11, 6, 0, 1, 1);
  network_metrics(far.g.mesh, far.net, with_process_zone(), m);
  EXPECT_FALSE(m.perforations[0].active);
  EXPECT_EQ(m.microcracks, 1);
}

TEST(CrackMetrics, OffAxisMicrocrackNextToTheTipDoesNotCount) {
  Builder b;
  // (8,7) -> (9,7) -> (10,7) -> (10,8), seen from the tip (8,6): (8,7) h away at 90 deg to the
  // axis, (9,7) 1.41 h at 45 deg, (10,8) 2.83 h at 45 deg, (10,7) at 26.6 deg but 2.24 h > l_pz
  // away: no vertex in the zone, although the crack is longer than L_act and next to the tip.
  b.path(8, 7, 1, 0, 2);
  b.path(10, 7, 0, 1, 1);
  NetworkMetrics m;
  network_metrics(b.g.mesh, b.net, with_process_zone(), m);
  EXPECT_FALSE(m.perforations[0].active);
  EXPECT_EQ(m.active_perforations, 0);
  EXPECT_EQ(m.microcracks, 1);
  EXPECT_EQ(perforation_growth(b.g.mesh, b.net, with_process_zone())[0], 0.0);
}

TEST(CrackMetrics, BranchJoiningTwoPerforationsGrowsBoth) {
  Builder b;
  // From perforation 0's tip (8,6) up to (8,8) and across to perforation 1's tip (6,8): 4 cells.
  b.path(8, 6, 0, 1, 2);
  b.path(8, 8, -1, 0, 2);
  NetworkMetrics m;
  NetworkOptions o = with_process_zone();
  o.activation_length = 0.5;  // 3 h: reached only by counting the whole 4 h branch for each
  network_metrics(b.g.mesh, b.net, o, m);
  EXPECT_TRUE(m.perforations[0].active);
  EXPECT_TRUE(m.perforations[1].active);
  EXPECT_FALSE(m.perforations[2].active);
  EXPECT_EQ(m.microcracks, 0);
  const auto growth = perforation_growth(b.g.mesh, b.net, o);
  EXPECT_NEAR(growth[0], 4 * h, 1e-12);
  EXPECT_NEAR(growth[1], 4 * h, 1e-12);
}

TEST(CrackMetrics, ActivationTimeOfACrackStartedAheadOfTheTip) {
  Builder b;
  b.net.damaged_at.assign(b.net.edges.size(), 0.0);
  b.path(9, 6, 1, 0, 1), b.net.damaged_at.push_back(2e-4);  // one element ahead of tip 0
  b.path(10, 6, 1, 0, 1), b.net.damaged_at.push_back(3e-4);
  NetworkMetrics m;
  activation_from_damage_times(
      b.g.mesh, b.net, with_process_zone(), [](double t) { return 1e11 * t; }, m);
  EXPECT_DOUBLE_EQ(m.perforations[0].activation_time, 3e-4);  // growth h at 2e-4, 2 h >= 1.5 h at 3e-4
  EXPECT_DOUBLE_EQ(m.breakdown_pressure, 30e6);
  EXPECT_TRUE(std::isnan(m.perforations[1].activation_time));
}
