// Verification: plane P and S waves on a square without a hole against the
// exact solution (absorbing boundary whose exterior state is the exact
// solution). The energy-norm error (an L2 norm weighted by the compliance
// and the density) at the end time must fall at rate >= p + 0.5. For p = 2
// the tents are pitched with causality safety 0.5: with 0.9 the P wave, which
// then travels along nearly characteristic fronts, converges at only 2.45-2.53
// on these meshes; on finer ones the rate rises to 2.73 and 3.15, so this is
// pre-asymptotic, not a defect (docs/verification-sdg.md).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"
#include "sdgfrac/sdg/plane_wave.hpp"

using namespace sdgfrac::sdg;

namespace {

double plane_wave_error(WaveType type, int order, int cells, double safety, double* relative = nullptr) {
  sdgfrac::sdg::Material material;
  const ElasticMedium medium = ElasticMedium::from(material);
  // One wavelength of 1 m across the unit square, oblique to the mesh.
  PlaneWave wave{medium, type, 0.5, [](double xi) { return 1e-5 * std::sin(2 * M_PI * xi); }};
  const sdgfrac::mesh::Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, cells, cells);
  RunSetup setup;
  setup.mesh = &mesh;
  setup.material = material;
  setup.order = order;
  setup.safety = safety;
  setup.boundary.outer = BoundaryCondition::absorbing(wave);
  setup.initial = [&](const sdgfrac::mesh::Point& x) { return wave(x, 0.0); };
  ElastodynamicsRun run(setup);
  const double end_time = 0.25 / medium.dilatational_speed();
  run.run(end_time);
  const double err = run.energy_norm_error(wave, end_time);
  if (relative) *relative = err / run.energy_norm(wave, end_time);
  return err;
}

void expect_rate(WaveType type, int order, std::vector<int> cells, double safety) {
  std::vector<double> errors;
  for (int n : cells) {
    double rel = 0;
    errors.push_back(plane_wave_error(type, order, n, safety, &rel));
    std::printf("  %s p=%d safety=%.2f cells=%d energy-norm error %.4e (relative %.3e)\n",
                type == WaveType::pressure ? "P" : "S", order, safety, n, errors.back(), rel);
  }
  for (std::size_t i = 1; i < errors.size(); ++i) {
    const double rate = std::log(errors[i - 1] / errors[i]) / std::log(double(cells[i]) / cells[i - 1]);
    std::printf("  rate %.2f\n", rate);
    EXPECT_GE(rate, order + 0.5) << "refinement " << i;
  }
}

}  // namespace

TEST(PlaneWaveConvergence, PressureWaveOrder1ConvergesAtLeastAtRateOnePointFive) {
  expect_rate(WaveType::pressure, 1, {4, 8, 16}, 0.9);
}
TEST(PlaneWaveConvergence, ShearWaveOrder1ConvergesAtLeastAtRateOnePointFive) {
  expect_rate(WaveType::shear, 1, {4, 8, 16}, 0.9);
}
TEST(PlaneWaveConvergence, PressureWaveOrder2ConvergesAtLeastAtRateTwoPointFive) {
  expect_rate(WaveType::pressure, 2, {4, 8, 16}, 0.5);
}
TEST(PlaneWaveConvergence, ShearWaveOrder2ConvergesAtLeastAtRateTwoPointFive) {
  expect_rate(WaveType::shear, 2, {4, 8, 16}, 0.5);
}
// Investigation, not run by default (19 s): at safety 0.9 the p = 2 P wave
// converges at 2.53, 2.73, 3.15 on 8, 16, 32, 64 cells, i.e. the low rates
// on the coarse meshes are pre-asymptotic (docs/verification-sdg.md).
// Run with --gtest_also_run_disabled_tests --gtest_filter='*Safety09*'.
TEST(PlaneWaveConvergence, DISABLED_PressureWaveOrder2AtSafety09ReachesRateThreeOnFinerMeshes) {
  expect_rate(WaveType::pressure, 2, {8, 16, 32, 64}, 0.9);
}
