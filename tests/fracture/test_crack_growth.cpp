// Nucleation and propagation after a tent: requests become crack edges along
// the requested directions, forward from tips, once per request.
#include <gtest/gtest.h>

#include <cmath>

#include "crack_mesh.hpp"
#include "sdgfrac/fracture/crack_growth.hpp"

using namespace sdgfrac;
using namespace sdgfrac::fracture;
using sdg::Loading;
using sdg::Material;

namespace {
constexpr double pi = 3.14159265358979323846;

Eigen::Matrix2d stress(double sxx, double syy, double sxy) {
  Eigen::Matrix2d s;
  s << sxx, sxy, sxy, syy;
  return s;
}

Eigen::Vector2d edge_direction(const mesh::Mesh& m, int edge, int from) {
  const auto& v = m.edges[edge].vertices;
  return (m.vertices[v[0] == from ? v[1] : v[0]] - m.vertices[from]).normalized();
}
}  // namespace

TEST(CrackGrowth, TensionNucleatesOneEdgeAcrossTheLoadAndOnlyOnce) {
  auto g = grid::make_grid_cracks(12, 0, 0);
  CrackInterface cracks(g.mesh, DamageModel{}, Loading{}, std::vector<double>(g.mesh.vertex_count(), 3e6));
  CrackGrowth growth(cracks);
  const int V = g.id(3, 4);  // an odd vertex: axis edges only
  auto front = [](int) { return 2e-6; };
  const auto made = growth.check_vertex(V, 5e-6, stress(4e6, 0, 0), front);
  ASSERT_EQ(made.size(), 1u);
  EXPECT_NEAR(std::abs(edge_direction(g.mesh, made[0].edge, V).y()), 1.0, 1e-12);  // crack along y
  EXPECT_NEAR(made[0].misalignment, 0.0, 1e-12);
  EXPECT_NEAR(made[0].effective_stress, 4e6, 1e-3);
  EXPECT_FALSE(made[0].at_tip);
  EXPECT_TRUE(cracks.crack_set().is_crack(made[0].edge));
  // Its points start on the front: t_top at V, 2 us at the far vertex.
  const auto& ev = g.mesh.edges[made[0].edge].vertices;
  const double t0 = ev[0] == V ? 5e-6 : 2e-6, t1 = ev[1] == V ? 5e-6 : 2e-6;
  const auto& pts = cracks.state().points(made[0].edge);
  for (std::size_t q = 0; q < pts.size(); ++q) {
    const double xi = cracks.state().quadrature().points[q];
    EXPECT_NEAR(pts[q].time, (1 - xi) * t0 + xi * t1, 1e-18);
    EXPECT_EQ(pts[q].damage, 0.0);
  }
  // Still above strength at the next tent: V is now the end of a crack, and
  // the crack grows on the other way along the same line (bilateral growth) ...
  const auto other = growth.check_vertex(V, 6e-6, stress(4e6, 0, 0), front);
  ASSERT_EQ(other.size(), 1u);
  EXPECT_TRUE(other[0].at_tip);
  EXPECT_NEAR(edge_direction(g.mesh, other[0].edge, V).dot(edge_direction(g.mesh, made[0].edge, V)), -1.0, 1e-12);
  // ... after which both ways are served: nothing new.
  EXPECT_TRUE(growth.check_vertex(V, 7e-6, stress(4e6, 0, 0), front).empty());
  // Below strength: nothing.
  EXPECT_TRUE(growth.check_vertex(g.id(8, 9), 6e-6, stress(2.9e6, 0, 0), front).empty());
  EXPECT_EQ(growth.events().size(), 2u);
}

TEST(CrackGrowth, PerforationTipPropagatesForwardAlongItsLine) {
  auto g = grid::make_grid_cracks(12, 1, 2);  // perforation along +x, tip (8,6)
  CrackInterface cracks(g.mesh, DamageModel{}, Loading{}, std::vector<double>(g.mesh.vertex_count(), 3e6));
  CrackGrowth growth(cracks);
  const int tip = g.mesh.perforation_tips[0];
  ASSERT_EQ(tip, g.id(8, 6));
  const auto away = growth_direction(cracks.crack_set(), tip);
  ASSERT_TRUE(away.has_value());
  EXPECT_NEAR(away->x(), 1.0, 1e-12);
  // Opening stress across the perforation's line: the crack runs along x, forward.
  const auto made = growth.check_vertex(tip, 1e-5, stress(0, 5e6, 0), [](int) { return 0.0; });
  ASSERT_EQ(made.size(), 1u);
  EXPECT_EQ(made[0].edge, g.edge(8, 6, 9, 6));
  EXPECT_TRUE(made[0].at_tip);
  EXPECT_NEAR(made[0].misalignment, 0.0, 1e-12);
  // The new tip continues at its own pitch; the old tip is served.
  EXPECT_TRUE(growth.check_vertex(tip, 2e-5, stress(0, 5e6, 0), [](int) { return 0.0; }).empty());
  const auto next = growth.check_vertex(g.id(9, 6), 2e-5, stress(0, 5e6, 0), [](int) { return 0.0; });
  ASSERT_EQ(next.size(), 1u);
  EXPECT_EQ(next[0].edge, g.edge(9, 6, 10, 6));
}

TEST(CrackGrowth, TipGrowsOnlyForwardAlongAnObliqueRequest) {
  auto g = grid::make_grid_cracks(12, 1, 2);
  CrackInterface cracks(g.mesh, DamageModel{}, Loading{}, std::vector<double>(g.mesh.vertex_count(), 3e6));
  CrackGrowth growth(cracks);
  const int tip = g.mesh.perforation_tips[0];  // (8,6), an even vertex: both diagonals
  // Tension T along (1,1)/sqrt2: the crack line is at 135 deg. Both diagonals
  // (7,7) and (9,5) lie on it; only (9,5) is ahead of the tip.
  const double T = 5e6;
  const auto made = growth.check_vertex(tip, 1e-5, stress(T / 2, T / 2, T / 2), [](int) { return 0.0; });
  ASSERT_EQ(made.size(), 1u);
  EXPECT_EQ(made[0].edge, g.edge(8, 6, 9, 5));
  EXPECT_NEAR(made[0].misalignment, 0.0, 1e-12);
}

TEST(CrackGrowth, ConjugateShearRequestsBranchIntoTwoEdges) {
  auto g = grid::make_grid_cracks(12, 0, 0);
  DamageModel paper;  // (8) as printed with beta_s = 1: shear counts under compression
  paper.shear_drive = ShearDrive::paper;
  paper.beta_s = 1.0;
  CrackInterface cracks(g.mesh, paper, Loading{}, std::vector<double>(g.mesh.vertex_count(), 3e6));
  CrackGrowth growth(cracks);
  const int V = g.id(6, 6);  // even vertex: both diagonals
  // Uniaxial compression 10 MPa along y: maxima C/2 = 5 MPa on planes at 45 and 135 deg.
  const auto made = growth.check_vertex(V, 1e-5, stress(0, -10e6, 0), [](int) { return 0.0; });
  ASSERT_EQ(made.size(), 2u);
  for (const auto& e : made) {
    const Eigen::Vector2d d = edge_direction(g.mesh, e.edge, V);
    EXPECT_NEAR(std::abs(d.x()), std::abs(d.y()), 1e-12);  // diagonal edges
    EXPECT_NEAR(e.misalignment, 0.0, 1e-12);
  }
  EXPECT_NE(made[0].edge, made[1].edge);
  EXPECT_NEAR(line_misalignment(made[0].crack_angle, made[1].crack_angle), pi / 2, 1e-12);
}

TEST(CrackGrowth, VertexStressIsTheFrontStressAndCheckTentUsesNeighbourTimes) {
  auto g = grid::make_grid_cracks(12, 0, 0);
  sdg::FrontSolution front(1, g.mesh.triangle_count());
  // A linear stress field: the area-weighted corner average at V is its value at V.
  front.project(g.mesh, [](const mesh::Point& x) {
    sdg::State q;
    q << 4e6 + 1e6 * x.x(), -1e6 + 2e6 * x.y(), 0.5e6 * x.x(), 0.0, 0.0;
    return q;
  });
  const int V = g.id(3, 4);
  const mesh::Point xv = g.mesh.vertices[V];
  const Eigen::Matrix2d s = vertex_stress(g.mesh, front, V);
  EXPECT_NEAR(s(0, 0), 4e6 + 1e6 * xv.x(), 1e-3);
  EXPECT_NEAR(s(1, 1), -1e6 + 2e6 * xv.y(), 1e-3);
  EXPECT_NEAR(s(0, 1), 0.5e6 * xv.x(), 1e-3);
  EXPECT_EQ(s(0, 1), s(1, 0));
  // A tent at V to 5 us with neighbours at 1..4 us.
  CrackInterface cracks(g.mesh, DamageModel{}, Loading{}, std::vector<double>(g.mesh.vertex_count(), 3e6));
  CrackGrowth growth(cracks);
  sdg::Tent tent;
  tent.vertex = V;
  tent.t_bottom = 0, tent.t_top = 5e-6;
  for (int k = g.mesh.vertex_neighbour_offset[V]; k < g.mesh.vertex_neighbour_offset[V + 1]; ++k) {
    tent.neighbours.push_back(g.mesh.vertex_neighbours[k]);
    tent.neighbour_times.push_back(1e-6 * static_cast<double>(tent.neighbours.size()));
  }
  const auto made = growth.check_tent(tent, front);  // sigma_xx ~ 3.3 MPa > 3 MPa: a crack along y
  ASSERT_EQ(made.size(), 1u);
  const auto& ev = g.mesh.edges[made[0].edge].vertices;
  const int far = ev[0] == V ? ev[1] : ev[0];
  double far_time = -1;
  for (std::size_t k = 0; k < tent.neighbours.size(); ++k)
    if (tent.neighbours[k] == far) far_time = tent.neighbour_times[k];
  const auto& pts = cracks.state().points(made[0].edge);
  const double xi = cracks.state().quadrature().points[0];
  const double t_v0 = ev[0] == V ? 5e-6 : far_time, t_v1 = ev[1] == V ? 5e-6 : far_time;
  EXPECT_NEAR(pts[0].time, (1 - xi) * t_v0 + xi * t_v1, 1e-18);
}

// c_R / c_s from the Rayleigh equation against its closed forms: for
// nu = 1/4 (k^2 = 1/3) x^2 = 2 - 2/sqrt(3), the classical 0.9194; for nu = 0
// (k^2 = 1/2) x^2 = 3 - sqrt(5), 0.8740; and 0.9110 for nu = 0.2 (the
// paper's rock, tabulated). The value solves the unsquared equation.
TEST(CrackGrowth, RayleighSpeedSolvesTheRayleighEquation) {
  EXPECT_NEAR(rayleigh_speed_ratio(0.25), std::sqrt(2 - 2 / std::sqrt(3.0)), 1e-12);
  EXPECT_NEAR(rayleigh_speed_ratio(0.25), 0.9194, 5e-5);
  EXPECT_NEAR(rayleigh_speed_ratio(0.0), std::sqrt(3 - std::sqrt(5.0)), 1e-12);
  EXPECT_NEAR(rayleigh_speed_ratio(0.2), 0.9110, 5e-5);
  for (double nu : {-0.5, 0.0, 0.1, 0.25, 0.3, 0.45, 0.49}) {
    const double x = rayleigh_speed_ratio(nu), x2 = x * x;
    const double k2 = (1 - 2 * nu) / (2 * (1 - nu));
    EXPECT_NEAR((2 - x2) * (2 - x2), 4 * std::sqrt(1 - x2) * std::sqrt(1 - k2 * x2), 1e-12) << nu;
    EXPECT_GT(x, 0.0);
    EXPECT_LT(x, 1.0);
  }
  Material rock;  // E 20 GPa, nu 0.2, rho 2500: c_s = 1825.7 m/s
  EXPECT_NEAR(rayleigh_speed(rock), 0.9110 * 1825.7, 0.5);
  EXPECT_THROW(rayleigh_speed_ratio(0.5), std::invalid_argument);
  EXPECT_THROW(rayleigh_speed_ratio(-1.0), std::invalid_argument);
}

TEST(CrackGrowth, TipSpeedLimitMustBePositive) {
  auto g = grid::make_grid_cracks(4, 0, 0);
  CrackInterface cracks(g.mesh, DamageModel{}, Loading{}, std::vector<double>(g.mesh.vertex_count(), 3e6));
  GrowthOptions options;
  options.max_tip_speed = 0;
  EXPECT_THROW(CrackGrowth(cracks, options), std::invalid_argument);
}

// A crack vertex reached at t_V may make an edge of length L only from
// t_V + L / c_lim on; before that the request waits (deferred), and the tip it
// makes is reached at the time of the edge.
TEST(CrackGrowth, TipAdvancesOneEdgeNoSoonerThanItsLengthOverTheSpeedLimit) {
  auto g = grid::make_grid_cracks(12, 1, 2);  // perforation along +x, tip (8,6), cells of h = 1/6
  CrackInterface cracks(g.mesh, DamageModel{}, Loading{}, std::vector<double>(g.mesh.vertex_count(), 3e6));
  GrowthOptions options;
  options.max_tip_speed = 1000;  // h / c_lim = 166.7 us
  CrackGrowth growth(cracks, options);
  const double h = 2.0 / 12, step = h / 1000;
  const int tip = g.mesh.perforation_tips[0];
  EXPECT_EQ(growth.arrival(tip).time, 0.0);  // a perforation is there from the start
  auto front = [](int) { return 0.0; };
  const Eigen::Matrix2d opening = stress(0, 5e6, 0);
  EXPECT_TRUE(growth.check_vertex(tip, 0.99 * step, opening, front).empty());
  EXPECT_EQ(growth.deferred(), 1);
  const auto made = growth.check_vertex(tip, 1.01 * step, opening, front, 17);
  ASSERT_EQ(made.size(), 1u);
  EXPECT_EQ(made[0].edge, g.edge(8, 6, 9, 6));
  EXPECT_TRUE(made[0].at_tip);
  EXPECT_EQ(made[0].from_vertex, tip);
  EXPECT_EQ(made[0].tent, 17);
  // The new tip (9,6) was reached at 1.01 step: its next edge waits until 2.01 steps.
  const int next = g.id(9, 6);
  EXPECT_TRUE(growth.check_vertex(next, 2.0 * step, opening, front).empty());
  EXPECT_EQ(growth.arrival(next).time, 1.01 * step);
  EXPECT_EQ(growth.deferred(), 2);
  const auto more = growth.check_vertex(next, 2.02 * step, opening, front);
  ASSERT_EQ(more.size(), 1u);
  EXPECT_EQ(more[0].edge, g.edge(9, 6, 10, 6));
}

// A fresh vertex V whose crack request takes the edge to a crack vertex W is
// that crack advancing from W to V: it obeys W's tip-speed limit. A nucleus
// away from every crack is not limited.
TEST(CrackGrowth, NucleusJoiningACrackIsThatCrackAdvancing) {
  auto g = grid::make_grid_cracks(12, 1, 2);
  CrackInterface cracks(g.mesh, DamageModel{}, Loading{}, std::vector<double>(g.mesh.vertex_count(), 3e6));
  GrowthOptions options;
  options.max_tip_speed = 1000;
  CrackGrowth growth(cracks, options);
  const double step = (2.0 / 12) / 1000;
  const int tip = g.mesh.perforation_tips[0], V = g.id(9, 6);
  auto front = [](int) { return 0.0; };
  const Eigen::Matrix2d opening = stress(0, 5e6, 0);  // crack line along x
  // Set-up: of V's two edges on the line, the tie-break takes the one to the tip.
  const auto choice = best_aligned_edge(g.mesh, V, 0.0, cracks.crack_set().cracked_edges());
  ASSERT_TRUE(choice.has_value());
  ASSERT_EQ(choice->far_vertex, tip);
  EXPECT_TRUE(growth.check_vertex(V, 0.5 * step, opening, front).empty());
  EXPECT_EQ(growth.deferred(), 1);
  const auto made = growth.check_vertex(V, 1.5 * step, opening, front);
  ASSERT_EQ(made.size(), 1u);
  EXPECT_EQ(made[0].edge, g.edge(8, 6, 9, 6));
  EXPECT_FALSE(made[0].at_tip);
  EXPECT_EQ(made[0].from_vertex, tip);
  // Far from any crack a nucleus forms at once.
  const auto nucleus = growth.check_vertex(g.id(3, 3), 0.01 * step, opening, front);
  ASSERT_EQ(nucleus.size(), 1u);
  EXPECT_EQ(nucleus[0].from_vertex, -1);
  EXPECT_EQ(growth.deferred(), 1);
}

// A nucleus may not join a crack tip from behind (the tip's forward rule):
// the edge from a fresh vertex to the tip must lie ahead of the tip.
TEST(CrackGrowth, NucleusDoesNotJoinATipFromBehind) {
  auto g = grid::make_grid_cracks(12, 1, 2);  // tip (8,6), forward +x
  CrackInterface cracks(g.mesh, DamageModel{}, Loading{}, std::vector<double>(g.mesh.vertex_count(), 3e6));
  CrackGrowth growth(cracks);
  const int tip = g.mesh.perforation_tips[0], V = g.id(7, 7);  // above and behind the tip; (7,7)-(8,6) is a diagonal
  const double line = 3 * pi / 4;                              // the crack line through (7,7) and (8,6)
  const auto choice = best_aligned_edge(g.mesh, V, line, cracks.crack_set().cracked_edges());
  ASSERT_TRUE(choice.has_value());
  ASSERT_EQ(choice->far_vertex, tip) << "set-up: the tie-break must take the diagonal to the tip";
  // Tension along (1,1)/sqrt2: the crack line at 135 deg.
  const double T = 5e6;
  const auto made = growth.check_vertex(V, 1e-5, stress(T / 2, T / 2, T / 2), [](int) { return 0.0; });
  for (const auto& e : made) EXPECT_NE(e.edge, g.edge(7, 7, 8, 6));
}

TEST(CrackGrowth, WouldGrowSaysWhatCheckVertexWouldDoAndChangesNothing) {
  // The quiet-stretch jump's prediction (engine/quiet_jump.hpp) asks would_grow;
  // check_vertex on the same stress is the independent answer.
  auto g = grid::make_grid_cracks(12, 0, 0);
  CrackInterface cracks(g.mesh, DamageModel{}, Loading{}, std::vector<double>(g.mesh.vertex_count(), 3e6));
  CrackGrowth growth(cracks);
  const int V = g.id(3, 4);
  auto front = [](int) { return 2e-6; };
  EXPECT_FALSE(growth.would_grow(V, stress(2.9e6, 0, 0)));  // below strength
  EXPECT_TRUE(growth.would_grow(V, stress(4e6, 0, 0)));
  EXPECT_TRUE(growth.events().empty());
  EXPECT_TRUE(cracks.crack_set().crack_edges().empty());
  ASSERT_EQ(growth.check_vertex(V, 5e-6, stress(4e6, 0, 0), front).size(), 1u);
  EXPECT_TRUE(growth.would_grow(V, stress(4e6, 0, 0)));  // the other way along the line is still open
  ASSERT_EQ(growth.check_vertex(V, 6e-6, stress(4e6, 0, 0), front).size(), 1u);
  EXPECT_FALSE(growth.would_grow(V, stress(4e6, 0, 0)));  // both ways served
  EXPECT_TRUE(growth.check_vertex(V, 7e-6, stress(4e6, 0, 0), front).empty());
  // A request across the crack: whatever check_vertex does, would_grow said it first.
  const bool predicted = growth.would_grow(V, stress(0, 4e6, 0));
  EXPECT_EQ(predicted, !growth.check_vertex(V, 8e-6, stress(0, 4e6, 0), front).empty());
  // A request the tip-speed limit would defer still counts: the growth is imminent.
  CrackInterface slow_cracks(g.mesh, DamageModel{}, Loading{}, std::vector<double>(g.mesh.vertex_count(), 3e6));
  GrowthOptions slow;
  slow.max_tip_speed = 1.0;  // m/s
  CrackGrowth limited(slow_cracks, slow);
  ASSERT_EQ(limited.check_vertex(V, 5e-6, stress(4e6, 0, 0), front).size(), 1u);
  EXPECT_TRUE(limited.check_vertex(V, 6e-6, stress(4e6, 0, 0), front).empty());  // deferred
  EXPECT_TRUE(limited.would_grow(V, stress(4e6, 0, 0)));
}
