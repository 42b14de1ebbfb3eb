// Crack interface state: quadrature, frames, the swept intervals of docs/design.md, "Formulation",
// the point update, perforations and pressure in new cracks.
#include <gtest/gtest.h>

#include <cmath>

#include "crack_mesh.hpp"
#include "sdgfrac/fracture/crack_interface.hpp"
#include "sdgfrac/fracture/damage.hpp"

using namespace sdgfrac;
using namespace sdgfrac::fracture;
using Eigen::Vector2d;
using sdg::Loading;
using sdg::Material;

namespace {
const Vector2d Z(2500 * 2981.0, 2500 * 1826.0);
RiemannSide side(Vector2d s, Vector2d v) { return {s, v, Z}; }
}  // namespace

TEST(EdgeQuadratureRule, GaussLegendreIsExactToDegreeTwoNMinusOne) {
  for (int n = 1; n <= 5; ++n) {
    const EdgeQuadrature r = gauss_legendre(n);
    for (int k = 0; k <= 2 * n - 1; ++k) {
      double sum = 0;
      for (int q = 0; q < n; ++q) sum += r.weights[q] * std::pow(r.points[q], k);
      EXPECT_NEAR(sum, 1.0 / (k + 1), 1e-15) << "n=" << n << " k=" << k;
    }
    double sum = 0;  // and not for 2n
    for (int q = 0; q < n; ++q) sum += r.weights[q] * std::pow(r.points[q], 2 * n);
    EXPECT_GT(std::abs(sum - 1.0 / (2 * n + 1)), 1e-6);
  }
}

TEST(EdgeFrameConvention, NormalPointsFromPlusTriangleToMinusTriangle) {
  const mesh::Mesh m = mesh::structured_rectangle(0, 0, 1, 1, 3, 3);
  int checked = 0;
  for (std::size_t e = 0; e < m.edge_count(); ++e) {
    if (m.edges[e].triangles[1] < 0) continue;
    const EdgeFrame f = edge_frame(m, static_cast<int>(e));
    auto centroid = [&](int t) {
      Vector2d c = Vector2d::Zero();
      for (int v : m.triangles[t]) c += m.vertices[v] / 3.0;
      return c;
    };
    EXPECT_LT(f.n.dot(centroid(m.edges[e].triangles[0]) - f.origin), 0.0);
    EXPECT_GT(f.n.dot(centroid(m.edges[e].triangles[1]) - f.origin), 0.0);
    EXPECT_NEAR(f.to_global(f.to_local(Vector2d(0.3, -0.7))).x(), 0.3, 1e-15);
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(SweptInterval, LengthIsOneMinusSTimesTentHeightAndVanishesAtFarEnd) {
  const SweptInterval a = swept_interval(0.0, 1e-6, 3e-6, 2e-6);
  EXPECT_DOUBLE_EQ(a.start, 1e-6);
  EXPECT_DOUBLE_EQ(a.end, 3e-6);
  const SweptInterval b = swept_interval(0.25, 1e-6, 3e-6, 2e-6);
  EXPECT_NEAR(b.end - b.start, 0.75 * 2e-6, 1e-20);
  const SweptInterval c = swept_interval(1.0, 1e-6, 3e-6, 2e-6);
  EXPECT_DOUBLE_EQ(c.start, 2e-6);
  EXPECT_DOUBLE_EQ(c.end, 2e-6);
}

TEST(InterfacePointUpdate, ConstantTargetsGiveExactJumpDamageAndDissipation) {
  DamageModel model;
  model.shear_drive = ShearDrive::paper;  // the hand values are (8) as printed, beta_s = 1
  model.beta_s = 1.0;
  const double strength = 3e6;
  // Opening interface: tensile traces, some damage: separation part, w > 0.
  const auto plus = side({2e6, 0.5e6}, {0.0, 0.0}), minus = side({2e6, 0.5e6}, {0.0, 0.0});
  const InterfaceTargets t = interface_targets(plus, minus, 0.4, Vector2d::Zero(), 0.6);
  ASSERT_EQ(t.debonded_mode, ContactMode::separation);
  InterfacePoint p;
  p.damage = 0.4;
  p.time = 1e-6;
  const double dt = 2e-6;
  const InterfacePoint q = advance_point(p, t, t, p.time + dt, model, strength, DamageTargetRule::lagged);
  // w = D (v_S- - v_S+) with v_S± = v± ± (0 - s±)/Z±: w^i = 0.4 * 2 s^i / Z^i.
  const Vector2d w(0.4 * 2 * 2e6 / Z[0], 0.4 * 2 * 0.5e6 / Z[1]);
  EXPECT_NEAR(q.jump[0], w[0] * dt, 1e-18);
  EXPECT_NEAR(q.jump[1], w[1] * dt, 1e-18);
  EXPECT_DOUBLE_EQ(q.time, 3e-6);
  // D_t from the bonded traction (2, 0.5) MPa and the initial (zero) jump: |s| / s_bar.
  const double Dt = std::hypot(2e6, 0.5e6) / strength;
  EXPECT_NEAR(q.damage, advance_damage(0.4, Dt, dt, model.relaxation_time, model.h_decay), 1e-15);
  // Dissipation (s* - 0) . w dt with s* = 0.6 s_B (separation carries S = 0).
  EXPECT_NEAR(q.dissipated, 0.6 * (2e6 * w[0] + 0.5e6 * w[1]) * dt, 1e-12);
  EXPECT_GT(q.dissipated, 0.0);
  EXPECT_EQ(q.fluid_work, 0.0);
}

TEST(InterfacePointUpdate, TrapezoidalRuleAveragesStartAndEndTargetDamage) {
  DamageModel model;
  model.delta_bar = 1.0;                  // jump damage negligible here
  model.shear_drive = ShearDrive::paper;  // shear counts whatever the compression
  model.beta_s = 1.0;
  const auto p0 = side({-5e6, 0.6e6}, {0, 0}), p1 = side({-5e6, 1.8e6}, {0, 0});  // stick contact: w = 0
  const InterfaceTargets a = interface_targets(p0, p0, 0.0, Vector2d::Zero(), 0.6);
  const InterfaceTargets b = interface_targets(p1, p1, 0.0, Vector2d::Zero(), 0.6);
  InterfacePoint p;
  const InterfacePoint q = advance_point(p, a, b, 1e-5, model, 3e6, DamageTargetRule::trapezoidal);
  const double Dt = 0.5 * (0.6e6 / 3e6 + 1.8e6 / 3e6);  // shear-only effective stress, beta_s = 1
  EXPECT_NEAR(q.damage, advance_damage(0.0, Dt, 1e-5, model.relaxation_time, model.h_decay), 1e-15);
  const InterfacePoint r = advance_point(p, a, b, 1e-5, model, 3e6, DamageTargetRule::lagged);
  EXPECT_NEAR(r.damage, advance_damage(0.0, 0.2, 1e-5, model.relaxation_time, model.h_decay), 1e-15);
  EXPECT_DOUBLE_EQ(corrector_damage(0.2, 0.4), 0.3);
}

TEST(InterpolatedDamage, ReproducesLinearProfilesAndStaysWithinZeroAndOne) {
  const EdgeQuadrature r = gauss_legendre(3);
  std::vector<InterfacePoint> pts(3);
  for (int q = 0; q < 3; ++q) pts[q].damage = 0.2 + 0.5 * r.points[q];
  for (double xi : {0.0, 0.1, 0.5, 0.9, 1.0}) EXPECT_NEAR(interpolate_damage(r, pts, xi), 0.2 + 0.5 * xi, 1e-14);
  pts[0].damage = 0.0, pts[1].damage = 1.0, pts[2].damage = 1.0;  // a step: the parabola overshoots 1
  for (double xi = 0; xi <= 1; xi += 0.05) {
    EXPECT_LE(interpolate_damage(r, pts, xi), 1.0);
    EXPECT_GE(interpolate_damage(r, pts, xi), 0.0);
  }
}

TEST(CrackInterfaceState, FacetsFromBothEndsCoverTheEdgeHistoryExactly) {
  // Tents alternately at both ends of a crack edge, with stick-contact traces
  // (w = 0, D_t constant 0.5): every point must sweep the whole history, so D
  // ends at the closed form over the total time, whatever the tent sizes.
  auto g = grid::make_grid_cracks(4, 0, 0);
  DamageModel model;
  model.shear_drive = ShearDrive::paper;  // D_t = beta_s |s_t| / s_bar = 0.5 under compression: (8) as printed
  model.beta_s = 1.0;
  Loading loading;
  CrackInterface cracks(g.mesh, model, loading, std::vector<double>(g.mesh.vertex_count(), 3e6));
  const int e = g.edge(2, 2, 3, 2);
  cracks.add_crack(e, 0.0, 0.0);
  const int v0 = g.mesh.edges[e].vertices[0], v1 = g.mesh.edges[e].vertices[1];
  auto traces = [](double, double) { return std::pair{side({-5e6, 1.5e6}, {0, 0}), side({-5e6, 1.5e6}, {0, 0})}; };
  double t0 = 0, t1 = 0;  // front times of v0, v1
  const double steps[] = {1e-6, 2.5e-6, 0.7e-6, 3e-6, 1.1e-6, 2e-6};
  for (int k = 0; k < 6; ++k) {
    if (k % 2 == 0) {
      const double top = t1 + steps[k];
      cracks.state().advance_facet(e, v0, t0, top, t1, traces);
      t0 = top;
    } else {
      const double top = t0 + steps[k];
      cracks.state().advance_facet(e, v1, t1, top, t0, traces);
      t1 = top;
    }
  }
  const auto& pts = cracks.state().points(e);
  const EdgeQuadrature& r = cracks.state().quadrature();
  for (std::size_t q = 0; q < pts.size(); ++q) {
    const double T = (1 - r.points[q]) * t0 + r.points[q] * t1;  // the front above the point
    EXPECT_NEAR(pts[q].time, T, 1e-18);
    EXPECT_NEAR(pts[q].damage, advance_damage(0.0, 0.5, T, model.relaxation_time, model.h_decay), 1e-13);
    EXPECT_EQ(pts[q].jump.norm(), 0.0);
  }
  // A facet that does not start where the points are is a causality error.
  EXPECT_THROW(cracks.state().advance_facet(e, v0, t0 + 1e-6, t0 + 2e-6, t1, traces), std::logic_error);
}

TEST(Perforations, AreFullyDebondedAndCarryTheWellborePressure) {
  auto g = grid::make_grid_cracks(8, 4, 2);
  Loading loading;
  loading.peak_pressure = 40e6;  // 40 MPa over 100 us
  CrackInterface cracks(g.mesh, DamageModel{}, loading, std::vector<double>(g.mesh.vertex_count(), 3e6));
  ASSERT_EQ(cracks.crack_set().crack_count(), 8u);
  const int e = g.edge(4, 4, 5, 4);
  EXPECT_TRUE(cracks.crack_set().pressurised(e));
  EXPECT_DOUBLE_EQ(cracks.state().damage_at(e, 0.3), 1.0);
  const Vector2d S = cracks.state().open_traction(e, 50e-6);
  EXPECT_DOUBLE_EQ(S[0], -20e6);  // S^1 = -p(t)
  EXPECT_DOUBLE_EQ(S[1], 0.0);
  // Initially closed (stick contact, the in-situ state): the contact traction is the rock's.
  const auto rock = side({-2.425e6, 0}, {0, 0});
  EXPECT_EQ(cracks.state().mode_at(e, 0.5).mode, ContactMode::contact_stick);
  EXPECT_NEAR(cracks.state().targets(e, 0.5, 1e-6, rock, rock).macroscopic.traction[0], -2.425e6, 1e-6);
  // Rock under 2.4 MPa compression, p = 20 MPa: the traces select separation ...
  EXPECT_EQ(select_debonded_mode(rock, rock, S, 0.6).mode, ContactMode::separation);
  // ... and once a tent has advanced the points there, the (lagged) targets carry exactly S.
  const int v = g.mesh.edges[e].vertices[0];
  auto traces = [&](double, double) { return std::pair{rock, rock}; };
  cracks.state().advance_facet(e, v, 0.0, 50e-6, 0.0, traces);
  EXPECT_EQ(cracks.state().mode_at(e, 0.0).mode, ContactMode::separation);
  const InterfaceTargets open = cracks.state().targets(e, 0.0, 50e-6, rock, rock);
  EXPECT_EQ(open.macroscopic.traction, S);
  EXPECT_GT(open.jump_rate()[0], 0.0);  // the faces open
  EXPECT_DOUBLE_EQ(cracks.state().points(e)[1].damage, 1.0);
  // Fluid work over a facet of an opening perforation: the pressure working on the opening.
  loading.ramp_time = 1e-12;  // p = 40 MPa at once
  CrackInterface flat(g.mesh, DamageModel{}, loading, std::vector<double>(g.mesh.vertex_count(), 3e6));
  flat.state().advance_facet(e, v, 0.0, 1e-6, 0.0, traces);  // closed -> selects separation
  flat.state().advance_facet(e, v, 1e-6, 2e-6, 0.0, [&](double xi, double t) { return std::pair{rock, rock}; });
  // Second facet: points at xi swept [(1-s) 1us, (1-s) 2us] in separation, p = 40 MPa:
  // fluid work p w^1 (1-s) 1us per length, mean (1-s) over the Gauss points = 1/2.
  const double w = 2 * (40e6 - 2.425e6) / Z[0];  // opening rate of the separation solution
  const double first = 0.0;                      // first facet: stick contact, no opening
  EXPECT_NEAR(flat.state().fluid_work(), first + 40e6 * w * 0.5e-6 * edge_frame(g.mesh, e).length, 1e-9);
  EXPECT_NEAR(flat.state().dissipated_energy(), 0.0, 1e-12);  // s* = S: no dissipation
}

TEST(Perforations, PressureEntersNewCracksOnlyWhenConnectedAndEnabled) {
  auto g = grid::make_grid_cracks(8, 1, 2);
  Loading loading;
  loading.peak_pressure = 40e6;
  const std::vector<double> strength(g.mesh.vertex_count(), 3e6);
  const int grown = g.edge(6, 4, 7, 4);     // continues perforation 0 from its tip
  const int isolated = g.edge(2, 7, 3, 7);  // a microcrack
  CrackInterface off(g.mesh, DamageModel{}, loading, strength);
  off.add_crack(grown, 0, 0);
  off.add_crack(isolated, 0, 0);
  EXPECT_FALSE(off.crack_set().pressurised(grown));
  EXPECT_EQ(off.state().open_traction(grown, 1e-3), Vector2d::Zero());
  loading.pressure_in_new_cracks = true;
  CrackInterface on(g.mesh, DamageModel{}, loading, strength);
  on.add_crack(isolated, 0, 0);
  on.add_crack(grown, 0, 0);
  EXPECT_TRUE(on.crack_set().pressurised(grown));
  EXPECT_FALSE(on.crack_set().pressurised(isolated));
  EXPECT_DOUBLE_EQ(on.state().open_traction(grown, 1e-3)[0], -40e6);
  EXPECT_DOUBLE_EQ(on.state().damage_at(grown, 0.5), 0.0);  // new cracks start bonded
  EXPECT_THROW(on.add_crack(grown, 0, 0), std::invalid_argument);
  EXPECT_THROW(on.add_crack(g.edge(0, 0, 1, 0), 0, 0), std::invalid_argument);  // outer boundary
}

TEST(InterfacePointJump, ExtrapolatesAtTheRatesBetweenTwoStatesAndNeverHeals) {
  InterfacePoint a, b;
  a.time = 1.0e-3, b.time = 1.5e-3;
  a.damage = 0.2, b.damage = 0.25;
  a.jump = Vector2d(1e-6, -2e-6), b.jump = Vector2d(2e-6, -1e-6);
  a.dissipated = 3.0, b.dissipated = 3.5;
  a.fluid_work = 1.0, b.fluid_work = 2.0;
  b.mode.mode = ContactMode::contact_slip;
  // To t = 2.5 ms: twice the span from a to b, so twice each increment.
  const InterfacePoint c = extrapolate_point(a, b, 2.5e-3, 3.0);
  EXPECT_DOUBLE_EQ(c.time, 2.5e-3);
  EXPECT_NEAR(c.damage, 0.35, 1e-15);
  EXPECT_NEAR(c.jump.x(), 4e-6, 1e-21);
  EXPECT_NEAR(c.jump.y(), 1e-6, 1e-21);
  EXPECT_NEAR(c.dissipated, 4.5, 1e-14);
  EXPECT_NEAR(c.fluid_work, 2.0 + 3.0 * 1.0, 1e-14);  // work_ratio x its increment
  EXPECT_EQ(c.mode.mode, ContactMode::contact_slip);
  // D stays in [D_b, 1]: a falling D is held, a steep one stops at 1.
  a.damage = 0.3;
  EXPECT_DOUBLE_EQ(extrapolate_point(a, b, 2.5e-3, 1.0).damage, 0.25);
  a.damage = 0.0, b.damage = 0.6;
  EXPECT_DOUBLE_EQ(extrapolate_point(a, b, 2.5e-3, 1.0).damage, 1.0);
  EXPECT_THROW(extrapolate_point(b, a, 2.5e-3, 1.0), std::invalid_argument);
}
