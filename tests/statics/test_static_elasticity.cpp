// Static elasticity on the wellbore mesh against exact solutions: Lame
// (pressure in the hole), Kirsch (in-situ stress), the pressurised slit faces,
// and the convergence rates of P1 and P2.
#include <gtest/gtest.h>

#include <cstdio>

#include <cmath>
#include <numbers>

#include "sdgfrac/mesh/wellbore_mesh.hpp"
#include "sdgfrac/sdg/kirsch.hpp"
#include "sdgfrac/statics/static_elasticity.hpp"

using namespace sdgfrac;
using namespace sdgfrac::statics;
using sdg::InSituStress;
using sdg::Material;

namespace {

// The wall's points stay on the chords of the input polygon: these checks are of
// the solver against the circle's exact solution with the load and the free
// wall on straight sides, which is the circle's problem away from the
// polygon's corners only. A Steiner point put on the circle makes a corner in
// the middle of an input chord, next to the mid-points of its short chords
// (there the chord problem differs from the circle's by up to 5 %).
mesh::Mesh hole_mesh(double domain, double h_min, double h_max, int perforations = 0) {
  mesh::WellboreGeometry g;
  g.domain_size = domain;
  g.perforation_count = perforations;
  mesh::MeshOptions o;
  o.h_min = h_min;
  o.h_max = h_max;
  o.wall_on_circle = false;
  o.split_wall_fans = false;  // the mesh these checks were set on (docs/statics.md)
  return mesh::make_wellbore_mesh(g, o);
}

StressField stress_of(std::function<sdg::State(const mesh::Point&)> state) {
  return [state](const mesh::Point& x) -> Eigen::Vector3d { return state(x).head<3>(); };
}

constexpr double a = 0.1;  // WellboreGeometry's default radius

double polar(const Eigen::Vector3d& stress, const mesh::Point& x, int c) {
  sdg::State q = sdg::State::Zero();
  q.head<3>() = stress;
  return sdg::polar_stress(q, x)[c];
}

// Largest |polar component c of the field - exact| over the wall vertices
// (star averages), relative to `scale`.
double wall_vertex_error(const mesh::Mesh& m, const StaticField& field, const StressField& exact, int c, double scale) {
  double worst = 0;
  for (std::size_t v = 0; v < m.vertex_count(); ++v) {
    if (!(m.vertex_tags[v] & mesh::vertex_wellbore_wall)) continue;
    const mesh::Point x = m.vertices[v];
    worst = std::max(worst, std::abs(polar(field.vertex_stress(static_cast<int>(v)), x, c) - polar(exact(x), x, c)));
  }
  return worst / scale;
}

// The same at the mid-point of every wall edge (the value of its triangle):
// the wall's point nearest the circle, away from the polygon's corners.
double wall_midpoint_error(const mesh::Mesh& m, const StaticField& field, const StressField& exact, int c,
                           double scale) {
  double worst = 0;
  for (const mesh::Edge& e : m.edges) {
    if (e.tag != mesh::EdgeTag::wellbore_wall) continue;
    const int t = e.triangles[0];
    Eigen::Vector3d L = Eigen::Vector3d::Zero();
    for (int i = 0; i < 3; ++i)
      if (m.triangles[t][i] == e.vertices[0] || m.triangles[t][i] == e.vertices[1]) L[i] = 0.5;
    const mesh::Point x = 0.5 * (m.vertices[e.vertices[0]] + m.vertices[e.vertices[1]]);
    const mesh::Point on_circle = a * x.normalized();
    worst = std::max(worst, std::abs(polar(field.stress(t, L), x, c) - polar(exact(on_circle), x, c)));
  }
  return worst / scale;
}

// L2 norm of the stress error over the mesh, by a 6-point rule of degree 4.
double stress_l2_error(const mesh::Mesh& m, const StaticField& field, const StressField& exact) {
  const double pa = 0.445948490915965, wa = 0.223381589678011, pb = 0.091576213509771, wb = 0.109951743655322;
  const std::array<std::pair<Eigen::Vector3d, double>, 6> rule = {{{{pa, pa, 1 - 2 * pa}, wa},
                                                                   {{pa, 1 - 2 * pa, pa}, wa},
                                                                   {{1 - 2 * pa, pa, pa}, wa},
                                                                   {{pb, pb, 1 - 2 * pb}, wb},
                                                                   {{pb, 1 - 2 * pb, pb}, wb},
                                                                   {{1 - 2 * pb, pb, pb}, wb}}};
  double sum = 0;
  for (int t = 0; t < static_cast<int>(m.triangle_count()); ++t) {
    const auto& tri = m.triangles[t];
    for (const auto& [L, w] : rule) {
      const mesh::Point x = L[0] * m.vertices[tri[0]] + L[1] * m.vertices[tri[1]] + L[2] * m.vertices[tri[2]];
      const Eigen::Vector3d e = field.stress(t, L) - exact(x);
      sum += w * mesh::triangle_area(m, t) * (e[0] * e[0] + e[1] * e[1] + 2 * e[2] * e[2]);
    }
  }
  return std::sqrt(sum);
}

}  // namespace

TEST(StaticElasticity, LameWallStressesOfAPressurisedHoleWithinOnePercentForP2) {
  const double p = 10e6;
  const mesh::Mesh m = hole_mesh(2.0, 0.0125, 0.1);
  const StaticProblem problem(m, Material{}, 2);
  StaticLoad load;
  load.wall = pressure_traction(p);
  const StressField lame = stress_of([p](const mesh::Point& x) { return sdg::lame_pressure_state(p, a, x); });
  load.outer = traction_of(lame);  // the infinite medium's traction on the square
  const StaticField field = problem.solve(load);
  EXPECT_LT(wall_midpoint_error(m, field, lame, 0, p), 0.01);  // sigma_rr = -p
  EXPECT_LT(wall_midpoint_error(m, field, lame, 1, p), 0.01);  // sigma_tt = +p
  // At the polygon's corners the pressure on straight sides is not the
  // circle's problem (docs/statics.md: ~9 % in sigma_tt at the default
  // h_min); with the exact traction on the sides the vertex values agree too.
  load.wall = traction_of(lame);
  const StaticField exact_sides = problem.solve(load);
  EXPECT_LT(wall_vertex_error(m, exact_sides, lame, 0, p), 0.01);
  EXPECT_LT(wall_vertex_error(m, exact_sides, lame, 1, p), 0.01);
}

TEST(StaticElasticity, LameWallStressesOnTheEnginesWallWithThePressureOnTheCircleNormal) {
  // The engine's mesh (wall vertices on the circle, mesh.wall_on_circle) and
  // the engine's wall load with the curved wall (-p along the circle's normal,
  // the quasi-static start's static loads): vertex and mid-point values.
  // Measured 2026-12-15: vertices rr 0.75 %, tt 1.4 %; mid-points rr 0.86 %,
  // tt 2.5 %: the polygon is not the circle (sagitta h^2 / 8a = 0.2 % of a),
  // where -p n on the chords misses by 9 % at the corners (docs/statics.md).
  const double p = 10e6;
  mesh::WellboreGeometry g;
  g.perforation_count = 0;
  const mesh::Mesh m = mesh::make_wellbore_mesh(g, mesh::MeshOptions{});
  StaticLoad load;
  load.wall = [p](const mesh::Point& x, const Eigen::Vector2d&) -> Eigen::Vector2d { return p * x.normalized(); };
  const StressField lame = stress_of([p](const mesh::Point& x) { return sdg::lame_pressure_state(p, a, x); });
  load.outer = traction_of(lame);
  const StaticField field = StaticProblem(m, Material{}, 2).solve(load);
  const double rr = wall_vertex_error(m, field, lame, 0, p), tt = wall_vertex_error(m, field, lame, 1, p);
  const double mid_rr = wall_midpoint_error(m, field, lame, 0, p), mid_tt = wall_midpoint_error(m, field, lame, 1, p);
  std::printf("  vertices: rr %.4f tt %.4f; mid-points: rr %.4f tt %.4f (max |error| / p)\n", rr, tt, mid_rr, mid_tt);
  EXPECT_LT(tt, 0.02);
  EXPECT_LT(rr, 0.01);
  EXPECT_LT(mid_tt, 0.03);
  EXPECT_LT(mid_rr, 0.01);
}

TEST(StaticElasticity, LameWallStressOnALargeTractionFreeDomainWithinOnePercentForP2) {
  // Outer boundary traction-free at 40 radii: the finite-domain correction to
  // sigma_tt(a) = p is of order (a / b)^2 ~ 1e-3.
  const double p = 1.0;
  const mesh::Mesh m = hole_mesh(8.0, 0.0125, 0.8);
  const StaticProblem problem(m, Material{}, 2);
  const StaticField field = problem.solve(StaticLoad::unit_wellbore_pressure());
  const StressField lame = stress_of([p](const mesh::Point& x) { return sdg::lame_pressure_state(p, a, x); });
  EXPECT_LT(wall_midpoint_error(m, field, lame, 1, p), 0.01);
  EXPECT_LT(wall_midpoint_error(m, field, lame, 0, p), 0.01);
  EXPECT_LT(field.load_imbalance(), 1e-12);  // a closed polygon under pressure is in equilibrium
}

TEST(StaticElasticity, KirschWallStressesUnderAnisotropicInSituStressWithinOnePercentForP2) {
  InSituStress in_situ;
  in_situ.anisotropy = 2.0;
  const double scale = 3 * in_situ.sigma_H() - in_situ.sigma_h;  // largest |sigma_tt| at the wall
  const StressField kirsch = stress_of([in_situ](const mesh::Point& x) { return sdg::kirsch_state(in_situ, a, x); });
  {  // default square, carrying the Kirsch traction
    const mesh::Mesh m = hole_mesh(2.0, 0.0125, 0.1);
    StaticLoad load;
    load.outer = traction_of(kirsch);
    const StaticField field = StaticProblem(m, Material{}, 2).solve(load);
    EXPECT_LT(wall_midpoint_error(m, field, kirsch, 1, scale), 0.01);
  }
  {  // large square carrying the uniform far field
    const mesh::Mesh m = hole_mesh(8.0, 0.0125, 0.8);
    StaticLoad load;
    const Eigen::Vector3d far(-in_situ.sigma_H(), -in_situ.sigma_h, 0.0);
    load.outer = traction_of([far](const mesh::Point&) { return far; });
    const StaticField field = StaticProblem(m, Material{}, 2).solve(load);
    EXPECT_LT(wall_midpoint_error(m, field, kirsch, 1, scale), 0.01);
  }
}

TEST(StaticElasticity, LameDisplacementWithTheImpedanceGaugeHasNoRigidMotion) {
  // u_r = p a^2 / (2 mu r) in the infinite medium (plane strain); the square
  // carries the exact traction, and the symmetric problem has no rigid motion.
  const double p = 10e6;
  const Material material;
  const mesh::Mesh m = hole_mesh(2.0, 0.0125, 0.1);
  StaticLoad load;
  load.wall = pressure_traction(p);
  load.outer = traction_of(stress_of([p](const mesh::Point& x) { return sdg::lame_pressure_state(p, a, x); }));
  const StaticProblem problem(m, material, 2);
  for (RigidBodyGauge gauge : {RigidBodyGauge::outer_impedance, RigidBodyGauge::zero_momentum}) {
    const StaticField field = problem.solve(load, gauge);
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      const mesh::Point x = m.vertices[v];
      const Eigen::Vector2d exact = p * a * a / (2 * material.mu() * x.squaredNorm()) * x;
      const double wall_value = p * a / (2 * material.mu());
      ASSERT_LT((field.vertex_displacement(static_cast<int>(v)) - exact).norm(), 0.01 * wall_value) << "vertex " << v;
    }
  }
}

TEST(StaticElasticity, StressErrorConvergesAtOrderOneForP1AndTwoForP2) {
  const double p = 1.0;
  const StressField lame = stress_of([p](const mesh::Point& x) { return sdg::lame_pressure_state(p, a, x); });
  StaticLoad load;
  // The exact traction on every side: Lame's field restricted to the polygonal
  // domain is then the exact solution, free of the polygon's corner effect.
  load.wall = traction_of(lame);
  load.outer = traction_of(lame);
  for (int order : {1, 2}) {
    std::vector<double> error, size;
    for (double h : {0.04, 0.02, 0.01}) {
      const mesh::Mesh m = hole_mesh(2.0, h, 8 * h);
      const StaticField field = StaticProblem(m, Material{}, order).solve(load);
      error.push_back(stress_l2_error(m, field, lame));
      size.push_back(1.0 / std::sqrt(static_cast<double>(m.triangle_count())));  // h ~ N^(-1/2)
    }
    for (int k = 0; k + 1 < 3; ++k) {
      const double rate = std::log(error[k] / error[k + 1]) / std::log(size[k] / size[k + 1]);
      EXPECT_GT(rate, order - 0.3) << "order " << order << ", step " << k;
      EXPECT_LT(error[k + 1], error[k]);
    }
  }
}

TEST(StaticElasticity, PerforationFacesAreFreeSlitsCarryingThePressure) {
  const mesh::Mesh m = hole_mesh(2.0, 0.0125, 0.1, 4);
  const StaticProblem problem(m, Material{}, 2);
  const StaticField field = problem.solve(StaticLoad::unit_wellbore_pressure());
  const LagrangeSpace& space = problem.space();
  int checked = 0;
  for (int k = 0; k < 4; ++k) {
    const int tip = m.perforation_tips[k], root = m.perforation_roots[k];
    EXPECT_EQ(space.vertex_nodes(tip).size(), 1u) << "the slit closes at the tip";
    EXPECT_EQ(space.vertex_nodes(root).size(), 2u);
    const mesh::Point dir = mesh::perforation_direction(mesh::WellboreGeometry{}, k);
    const Eigen::Vector2d n(-dir.y(), dir.x());
    for (std::size_t v = 0; v < m.vertex_count(); ++v) {
      if (!(m.vertex_tags[v] & mesh::vertex_perforation) || (m.vertex_tags[v] & mesh::vertex_perforation_tip) ||
          (m.vertex_tags[v] & mesh::vertex_wellbore_wall))
        continue;
      const mesh::Point x = m.vertices[v];
      if (std::abs(x.dot(n)) > 1e-9 || x.dot(dir) < 0) continue;  // not on perforation k
      const std::vector<int> nodes = space.vertex_nodes(static_cast<int>(v));
      ASSERT_EQ(nodes.size(), 2u);
      // The faces open (the pressure pushes them apart) ...
      const double opening = std::abs(
          (field.nodal_displacement().segment<2>(2 * nodes[0]) - field.nodal_displacement().segment<2>(2 * nodes[1]))
              .dot(n));
      EXPECT_GT(opening, 0.0);
      // ... and each carries the normal traction -p n (sigma_nn = -1 Pa) away from the ends.
      const double r = x.norm();
      if (r < a + 0.03 || r > a + 0.07) continue;
      for (int node : nodes) {
        const Eigen::Vector3d s = field.side_stress(static_cast<int>(v), node);
        const double snn = s[0] * n.x() * n.x() + s[1] * n.y() * n.y() + 2 * s[2] * n.x() * n.y();
        EXPECT_NEAR(snn, -1.0, 0.1) << "vertex " << v;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 8);
}

TEST(StaticElasticity, StressAtAPointEqualsTheStressOfItsTriangle) {
  const mesh::Mesh m = hole_mesh(2.0, 0.025, 0.2, 4);
  const StaticProblem problem(m, Material{}, 2);
  const StaticField field = problem.solve(StaticLoad::unit_wellbore_pressure());
  const Eigen::Vector3d L(0.2, 0.3, 0.5);
  for (int t : {0, 17, static_cast<int>(m.triangle_count()) - 1}) {
    const auto& tri = m.triangles[t];
    const mesh::Point x = L[0] * m.vertices[tri[0]] + L[1] * m.vertices[tri[1]] + L[2] * m.vertices[tri[2]];
    EXPECT_LT((field.stress_at(x) - field.stress(t, L)).norm(), 1e-12);
  }
  EXPECT_THROW(field.stress_at(mesh::Point(5.0, 5.0)), std::out_of_range);
  EXPECT_THROW(field.stress_at(mesh::Point(0.0, 0.0)), std::out_of_range);  // in the hole
}

TEST(StaticElasticity, PerforatedWallStressOfTheDefaultMeshAgreesWithARefinedSolveWithinOnePercent) {
  // Unit pressure on the wall and the four perforation faces: the hoop stress
  // next to the wall between the perforations (45, 135, ... deg) on the
  // default mesh (h_min 12.5 mm) against the same solve at h_min 6.25 mm.
  // (With the faces pressurised the wedges between the slits are pushed
  // together: the hoop stress there is about -p, not the +p of Lame.)
  const StaticLoad load = StaticLoad::unit_wellbore_pressure();
  const mesh::Mesh coarse = hole_mesh(2.0, 0.0125, 0.1, 4), fine = hole_mesh(2.0, 0.00625, 0.05, 4);
  const StaticField fc = StaticProblem(coarse, Material{}, 2).solve(load);
  const StaticField ff = StaticProblem(fine, Material{}, 2).solve(load);
  for (int k = 0; k < 4; ++k) {
    const double theta = std::numbers::pi / 4 + k * std::numbers::pi / 2;
    const mesh::Point x = 1.02 * a * mesh::Point(std::cos(theta), std::sin(theta));
    const double reference = polar(ff.stress_at(x), x, 1);
    EXPECT_GT(std::abs(reference), 0.5) << "of the order of p at the wall";
    EXPECT_NEAR(polar(fc.stress_at(x), x, 1), reference, 0.01 * std::abs(reference)) << "theta " << theta;
  }
}
