// Field snapshots of a realisation (output.fields; docs/store.md, "Field
// snapshots"): recorded at t = 0, at output.snapshot_times and at the end;
// the initial front holds the Kirsch state (cell averages against the
// closed form, averaged here by quadrature), the cracks of each snapshot are
// the network at that time, the energy densities integrate to the run's
// energy history, and nothing depends on the thread count.
#include <gtest/gtest.h>

#include <cmath>

#include "sdgfrac/engine/realisation.hpp"
#include "sdgfrac/sdg/simplex_quadrature.hpp"

using namespace sdgfrac;

namespace {

RealisationSpec fields_spec() {
  RealisationSpec spec;
  spec.mesh.h_min = 0.05;
  spec.mesh.h_max = 0.3;
  spec.numerics.end_time = 40e-6;
  spec.loading.ramp_time = 10e-6;
  spec.in_situ.anisotropy = 2.0;  // sigma_H = 2 sigma_h: a Kirsch field with cos 2 theta terms
  spec.seeds.strength = 42;
  spec.output.fields = true;
  spec.output.snapshot_times = {10e-6, 20e-6};
  return spec;
}

/// Kirsch stress (sxx, syy, sxy) around a traction-free hole of radius a
/// under far-field compression sigma_H along x and sigma_h along y.
Eigen::Vector3d kirsch(double sigma_H, double sigma_h, double a, const mesh::Point& x) {
  const double P = -(sigma_H + sigma_h) / 2, Q = -(sigma_H - sigma_h) / 2;
  const double r2 = x.squaredNorm(), q2 = a * a / r2, q4 = q2 * q2;
  const double theta = std::atan2(x.y(), x.x()), c2 = std::cos(2 * theta), s2 = std::sin(2 * theta);
  const double srr = P * (1 - q2) + Q * (1 - 4 * q2 + 3 * q4) * c2;
  const double stt = P * (1 + q2) - Q * (1 + 3 * q4) * c2;
  const double srt = -Q * (1 + 2 * q2 - 3 * q4) * s2;
  const double c = std::cos(theta), s = std::sin(theta);
  return {srr * c * c + stt * s * s - 2 * srt * s * c, srr * s * s + stt * c * c + 2 * srt * s * c,
          (srr - stt) * s * c + srt * (c * c - s * s)};
}

double integral(const mesh::Mesh& mesh, const std::vector<double>& density) {
  double sum = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t)
    sum += mesh::triangle_area(mesh, static_cast<int>(t)) * density[t];
  return sum;
}

}  // namespace

TEST(FieldSnapshots, RecordedAtTheStartTheSnapshotTimesAndTheEnd) {
  const RealisationSpec spec = fields_spec();
  const RealisationResult r = run_realisation(spec);
  const mesh::Mesh& mesh = r.mesh;
  ASSERT_EQ(r.field_snapshots.size(), 4u);
  const double expected_times[] = {0.0, 10e-6, 20e-6, 40e-6};
  for (std::size_t k = 0; k < 4; ++k) {
    const FieldSnapshot& s = r.field_snapshots[k];
    EXPECT_EQ(s.time, expected_times[k]);
    EXPECT_EQ(s.fields.cell.rows(), mesh.triangle_count());
    EXPECT_EQ(s.fields.corner.rows(), 3 * mesh.triangle_count());
    EXPECT_EQ(s.fields.vertex.rows(), mesh.vertex_count());
    EXPECT_EQ(s.crack_damage.size(), s.crack_edges.size());
    EXPECT_EQ(s.crack_opening.size(), s.crack_edges.size());
  }

  // t = 0: the perforations are the only cracks, fully damaged and closed; the rock is at rest.
  const FieldSnapshot& initial = r.field_snapshots.front();
  std::vector<std::array<int, 2>> perforation_edges;
  for (const mesh::Edge& e : mesh.edges)
    if (e.tag == mesh::EdgeTag::perforation) perforation_edges.push_back(e.vertices);
  EXPECT_EQ(initial.crack_edges, perforation_edges);
  for (std::size_t k = 0; k < initial.crack_edges.size(); ++k) {
    EXPECT_EQ(initial.crack_damage[k], 1.0);
    EXPECT_EQ(initial.crack_opening[k], 0.0);
  }
  for (double v : initial.fields.corner.velocity) EXPECT_EQ(v, 0.0);
  // The initial front is the L2 projection of the Kirsch state onto P_p: its
  // cell averages are the Kirsch state's averages (constants are in P_p),
  // up to the projection's quadrature of a non-polynomial field (11 Pa of 4.85 MPa when written).
  const double a = spec.geometry.wellbore_radius, sh = spec.in_situ.sigma_h, sH = spec.in_situ.sigma_H();
  const sdg::SimplexQuadrature rule = sdg::triangle_quadrature(12);
  double worst = 0;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (std::size_t q = 0; q < rule.points.size(); ++q) {
      mesh::Point x = mesh::Point::Zero();
      for (int i = 0; i < 3; ++i) x += rule.points[q][i] * mesh.vertices[mesh.triangles[t][i]];
      mean += rule.weights[q] * kirsch(sH, sh, a, x);
    }
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(initial.fields.cell.stress[3 * t + c] - mean[c]));
  }
  EXPECT_LT(worst, 1e-5 * sH) << "largest cell-average stress error of the initial front [Pa]";
  EXPECT_GT(sH, 0.0);

  // The end: the crack network of the result.
  const FieldSnapshot& last = r.field_snapshots.back();
  EXPECT_EQ(last.crack_edges, r.cracks.edges);
  EXPECT_EQ(last.crack_damage, r.cracks.damage);
  EXPECT_EQ(last.crack_opening, r.cracks.opening);
  EXPECT_GT(last.crack_edges.size(), perforation_edges.size()) << "cracks grew: the snapshots follow them";

  // Energy densities integrate to the run's energy history (strain relative to t = 0).
  const double initial_strain = integral(mesh, initial.fields.cell.strain_energy_density);
  const double scale = r.metrics.input_work;
  for (const FieldSnapshot& s : r.field_snapshots) {
    const EnergySample* sample = nullptr;
    for (const EnergySample& e : r.energy_history)
      if (e.time == s.time) sample = &e;
    ASSERT_NE(sample, nullptr) << "no energy sample at t = " << s.time;
    EXPECT_NEAR(integral(mesh, s.fields.cell.kinetic_energy_density), sample->kinetic, 1e-9 * scale) << s.time;
    EXPECT_NEAR(integral(mesh, s.fields.cell.strain_energy_density) - initial_strain, sample->strain, 1e-9 * scale)
        << s.time;
  }
  EXPECT_GT(integral(mesh, last.fields.cell.kinetic_energy_density), 0.01 * scale);
}

TEST(FieldSnapshots, NoneWithoutOutputFieldsAndTheSameForAnyThreadCount) {
  RealisationSpec off = fields_spec();
  off.output.fields = false;
  off.numerics.end_time = 20e-6;
  off.output.snapshot_times = {10e-6};
  EXPECT_TRUE(run_realisation(off).field_snapshots.empty());
  RealisationSpec one = off, two = off;
  one.output.fields = two.output.fields = true;
  two.numerics.threads = 2;
  const RealisationResult a = run_realisation(one), b = run_realisation(two);
  ASSERT_EQ(a.field_snapshots.size(), 3u);
  ASSERT_EQ(b.field_snapshots.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    const sdg::FrontFields &x = a.field_snapshots[k].fields, &y = b.field_snapshots[k].fields;
    EXPECT_EQ(x.cell.stress, y.cell.stress);
    EXPECT_EQ(x.cell.strain_energy_density, y.cell.strain_energy_density);
    EXPECT_EQ(x.corner.velocity, y.corner.velocity);
    EXPECT_EQ(x.vertex.stress, y.vertex.stress);
    EXPECT_EQ(x.vertex.kinetic_energy_density, y.vertex.kinetic_energy_density);
    EXPECT_EQ(a.field_snapshots[k].crack_edges, b.field_snapshots[k].crack_edges);
    EXPECT_EQ(a.field_snapshots[k].crack_damage, b.field_snapshots[k].crack_damage);
  }
}
