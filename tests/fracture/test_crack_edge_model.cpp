// The fracture layer through the tent kernel's edge-target hook: a line of
// crack edges across the unit square. Undamaged (D = 0) it must leave a plane
// P pulse exactly as bonded material does; fully debonded with free faces
// (D = 1, S = 0) it must reflect the pulse as a free surface (exact solution:
// incident + inverted reflected pulse on the left, rest on the right) and
// open by twice the pulse's displacement.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sdgfrac/fracture/crack_edge_model.hpp"
#include "sdgfrac/fracture/crack_interface.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/plane_wave.hpp"
#include "tensile_pulse.hpp"

using namespace sdgfrac;
using namespace sdgfrac::fracture;
using sdg::Loading;
using sdg::Material;
using sdg::State;

namespace {

using pulse_test::amplitude, pulse_test::width, pulse_test::x_crack, pulse_test::pulse;

/// The 16 x 16 crack line, and the pulse reflected from a free surface at
/// x_crack: P wave along -x with w_r(eta) = -w(2 x0 + eta).
struct CrackLine : pulse_test::CrackLine {
  sdg::PlaneWave reflected{medium, sdg::WaveType::pressure, M_PI, [](double eta) { return -pulse(2 * x_crack + eta); }};
  explicit CrackLine(bool tag_as_perforation) : pulse_test::CrackLine(16, tag_as_perforation) {}
};

}  // namespace

TEST(CrackEdgeModelInKernel, UndamagedCrackLineIsInvisibleToAPlaneWave) {
  CrackLine s(false);
  ASSERT_EQ(s.line.size(), 16u);
  auto run_with = [&](bool with_cracks) {
    Loading loading;
    CrackInterface cracks(s.mesh, DamageModel{}, loading,
                          std::vector<double>(s.mesh.vertex_count(), std::numeric_limits<double>::infinity()));
    for (int e : s.line) cracks.add_crack(e, 0.0, 0.0);
    CrackEdgeModel model(cracks.state());
    sdg::RunSetup setup;
    setup.mesh = &s.mesh;
    setup.material = s.material;
    setup.boundary.outer = sdg::BoundaryCondition::absorbing(s.incident);
    setup.initial = [&](const mesh::Point& x) { return s.incident(x, 0.0); };
    if (with_cracks) setup.edge_model = &model;
    sdg::ElastodynamicsRun run(setup);
    run.run(s.end_time());
    for (int e : s.line) EXPECT_EQ(cracks.state().damage_at(e, 0.5), 0.0);  // strength infinite strength: never damaged
    return run.energy_norm_error(s.incident, s.end_time()) / run.energy_norm(s.incident, s.end_time());
  };
  const double bonded = run_with(false), cracked = run_with(true);
  std::printf("relative energy-norm error: bonded %.6e, D = 0 crack line %.6e\n", bonded, cracked);
  EXPECT_NEAR(cracked, bonded, 1e-9 * bonded);
}

TEST(CrackEdgeModelInKernel, DebondedFreeCrackReflectsLikeAFreeSurfaceAndOpensByTwiceThePulse) {
  CrackLine s(true);
  Loading loading;
  loading.peak_pressure = 0.0;  // dry faces: S = 0
  CrackInterface cracks(s.mesh, DamageModel{}, loading,
                        std::vector<double>(s.mesh.vertex_count(), std::numeric_limits<double>::infinity()));
  CrackEdgeModel model(cracks.state());
  auto exact = [&](const mesh::Point& x, double t) -> State {
    if (x.x() > x_crack) return State::Zero();
    return s.incident(x, t) + s.reflected(x, t);
  };
  sdg::RunSetup setup;
  setup.mesh = &s.mesh;
  setup.material = s.material;
  setup.boundary.outer = sdg::BoundaryCondition::absorbing(exact);
  setup.initial = [&](const mesh::Point& x) { return exact(x, 0.0); };
  setup.edge_model = &model;
  sdg::ElastodynamicsRun run(setup);
  run.run(s.end_time());
  const double rel = run.energy_norm_error(exact, s.end_time()) / run.energy_norm(exact, s.end_time());
  // Opening: delta^1 = int 2 c_d w dt at the face = 2 int w dxi = amplitude * width.
  double opening = 0;
  for (int e : s.line) opening += cracks.state().points(e)[1].jump[0] / s.line.size();
  const double expected = amplitude * width;
  std::printf("free crack: relative energy-norm error %.4e; mean opening %.4e m (exact %.4e); dissipated %.3e J/m\n",
              rel, opening, expected, cracks.state().dissipated_energy());
  EXPECT_LT(rel, 0.15);  // the bonded plane-wave run on this mesh errs by 0.145
  EXPECT_NEAR(opening, expected, 0.03 * expected);
  // Pulse energy (lambda + 2 mu) A^2 (3/8) width per unit height.
  const double pulse_energy = (s.medium.lambda + 2 * s.medium.mu) * amplitude * amplitude * 0.375 * width;
  // s* = S = 0 on open free faces: no dissipation, up to the lag of the contact mode
  // (one tent) in the noise ahead of the pulse.
  EXPECT_LT(std::abs(cracks.state().dissipated_energy()), 1e-6 * pulse_energy);
  // Nothing crosses the open crack: the right half stays at rest.
  const auto averages = run.cell_averages();
  double right = 0, left = 0;
  for (std::size_t t = 0; t < s.mesh.triangle_count(); ++t) {
    double cx = 0;
    for (int v : s.mesh.triangles[t]) cx += s.mesh.vertices[v].x() / 3;
    const double e = s.medium.energy_density(averages[t]) * mesh::triangle_area(s.mesh, static_cast<int>(t));
    (cx > x_crack ? right : left) += e;
  }
  std::printf("cell-average energy: left %.4e J/m, right %.4e J/m (pulse %.4e J/m)\n", left, right, pulse_energy);
  EXPECT_LT(right, 1e-3 * left);
}

TEST(CrackEdgeModelInKernel, CrackStateIsBitIdenticalOnOneAndTwoThreads) {
  // docs/design.md, "Entry point": same spec, same numbers, whatever the scheduling. Damaging
  // crack line (finite strength) so that D, jump, energies and modes all move.
  CrackLine s(false);
  auto run_on = [&](int threads) {
    Loading loading;
    CrackInterface cracks(s.mesh, DamageModel{}, loading, std::vector<double>(s.mesh.vertex_count(), 0.1e6));
    for (int e : s.line) cracks.add_crack(e, 0.0, 0.0);
    CrackEdgeModel model(cracks.state());
    sdg::RunSetup setup;
    setup.mesh = &s.mesh;
    setup.material = s.material;
    setup.threads = threads;
    setup.boundary.outer = sdg::BoundaryCondition::absorbing(s.incident);
    setup.initial = [&](const mesh::Point& x) { return s.incident(x, 0.0); };
    setup.edge_model = &model;
    sdg::ElastodynamicsRun run(setup);
    run.run(s.end_time());
    std::vector<double> state;
    for (int e : s.line)
      for (const auto& p : cracks.state().points(e))
        state.insert(state.end(), {p.damage, p.jump[0], p.jump[1], p.time, p.dissipated, p.fluid_work});
    state.push_back(cracks.state().dissipated_energy());
    return state;
  };
  const auto one = run_on(1), two = run_on(2);
  ASSERT_EQ(one.size(), two.size());
  for (std::size_t i = 0; i < one.size(); ++i) ASSERT_EQ(one[i], two[i]) << i;
  double max_damage = 0;
  for (std::size_t i = 0; i + 1 < one.size(); i += 6) max_damage = std::max(max_damage, one[i]);
  std::printf("damaging crack line: max D %.3f, dissipated %.4e J/m\n", max_damage, one.back());
  EXPECT_GT(max_damage, 0.1);  // the pulse (0.22 MPa) damages the 0.1 MPa-strong line
  EXPECT_GT(one.back(), 0.0);  // and that dissipates energy
}
