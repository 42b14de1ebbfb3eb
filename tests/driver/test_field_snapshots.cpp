// Field snapshots in the bulk file (docs/store.md, "Field snapshots"): what
// is read back from the HDF5 equals the run's own front at that flat front,
// recomputed here from the front's Bernstein coefficients and the material
// constants: cell averages are the means of the coefficients, corner values
// the vertex coefficients, vertex values the area-weighted star means (what
// nucleation compares to strength), strain the plane-strain compliance, the
// energy densities sigma : eps / 2 and rho |v|^2 / 2.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "sdgfrac/engine/field_recorder.hpp"
#include "sdgfrac/fracture/crack_growth.hpp"
#include "sdgfrac/io/hdf5_file.hpp"
#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/bernstein_basis.hpp"
#include "sdgfrac/store/bulk.hpp"
#include "sdgfrac/store/outcome.hpp"

namespace fs = std::filesystem;
using namespace sdgfrac;

namespace {

constexpr double youngs_modulus = 30e9, poisson_ratio = 0.25, density = 2600.0;

/// A smooth stress and velocity bump: waves leave it in every direction.
sdg::State pulse(const mesh::Point& x) {
  const double g = std::exp(-(x - mesh::Point(0.4, 0.55)).squaredNorm() / (0.2 * 0.2));
  sdg::State q;
  q << 2e6 * g, -1e6 * g, 0.6e6 * g, 0.3 * g, -0.2 * g;
  return q;
}

/// What the test keeps of the run's front at a flat front.
struct FrontCopy : sdg::FlatFrontObserver {
  FieldRecorder* recorder = nullptr;
  std::vector<double> times;
  std::vector<std::vector<double>> coefficients;                ///< FrontSolution::data() per flat front
  std::vector<std::vector<Eigen::Matrix2d>> nucleation_stress;  ///< fracture::vertex_stress per vertex
  std::vector<double> strain_energy, kinetic_energy;            ///< the run's energy() [J/m]

  void flat_front(const sdg::ElastodynamicsRun& run, double t) override {
    recorder->flat_front(run, t);
    times.push_back(t);
    coefficients.push_back(run.front().data());
    std::vector<Eigen::Matrix2d> s;
    for (std::size_t v = 0; v < run.mesh().vertex_count(); ++v)
      s.push_back(fracture::vertex_stress(run.mesh(), run.front(), static_cast<int>(v)));
    nucleation_stress.push_back(s);
    const sdg::FrontEnergy e = run.energy();
    strain_energy.push_back(e.strain);
    kinetic_energy.push_back(e.kinetic);
  }
};

/// Plane-strain strain (eps_xx, eps_yy, eps_xy) of a stress, from E and nu.
Eigen::Vector3d plane_strain(double sxx, double syy, double sxy) {
  const double E = youngs_modulus, nu = poisson_ratio;
  return {(1 + nu) / E * ((1 - nu) * sxx - nu * syy), (1 + nu) / E * ((1 - nu) * syy - nu * sxx), (1 + nu) / E * sxy};
}

/// Checks a state row (velocity, strain, stress, energies) read back against q (5 components).
void expect_row(const std::string& what, const std::vector<double>* read, std::size_t row,
                const Eigen::Matrix<double, 5, 1>& q, double sed, double ked) {
  const double stress_scale = 1e6, strain_scale = stress_scale / youngs_modulus, energy_scale = 10.0;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(read[2][3 * row + c], q[c], 1e-9 * stress_scale) << what << " stress " << row;
  for (int c = 0; c < 2; ++c) EXPECT_NEAR(read[0][2 * row + c], q[3 + c], 1e-12) << what << " velocity " << row;
  const Eigen::Vector3d eps = plane_strain(q[0], q[1], q[2]);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(read[1][3 * row + c], eps[c], 1e-9 * strain_scale) << what << " strain " << row;
  EXPECT_NEAR(read[3][row], sed, 1e-9 * energy_scale) << what << " strain energy density " << row;
  EXPECT_NEAR(read[4][row], ked, 1e-9 * energy_scale) << what << " kinetic energy density " << row;
}

double strain_energy_of(const Eigen::Matrix<double, 5, 1>& q) {
  const Eigen::Vector3d eps = plane_strain(q[0], q[1], q[2]);
  return 0.5 * (q[0] * eps[0] + q[1] * eps[1] + 2 * q[2] * eps[2]);
}
double kinetic_energy_of(const Eigen::Matrix<double, 5, 1>& q) { return 0.5 * density * (q[3] * q[3] + q[4] * q[4]); }

}  // namespace

TEST(FieldSnapshots, BulkFileHoldsTheFrontPolynomialsAtEachSnapshotTime) {
  const int p = 2;
  mesh::Mesh mesh = mesh::structured_rectangle(0, 0, 1, 1, 5, 5);
  // Interior vertices moved: triangles of different areas, so that the star mean's weights matter.
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v)
    if (mesh.vertex_tags[v] == mesh::vertex_interior)
      mesh.vertices[v] +=
          0.05 * mesh::Point(std::sin(7 * mesh.vertices[v].y() + 1), std::cos(5 * mesh.vertices[v].x()));
  sdg::RunSetup setup;
  setup.mesh = &mesh;
  setup.order = p;
  setup.material = {youngs_modulus, poisson_ratio, density};
  setup.boundary.outer = sdg::BoundaryCondition::traction_free();
  setup.initial = pulse;
  sdg::ElastodynamicsRun run(setup);
  const double cd = run.medium().dilatational_speed();
  const double t_end = 0.3 / cd;
  const std::vector<double> snapshot_times{0.1 / cd, t_end};
  const std::vector<double> flat_times{0.05 / cd, 0.1 / cd, 0.2 / cd};  // 0.05 and 0.2: flat fronts, no snapshot
  fracture::CrackInterface cracks(mesh, DamageModel{}, Loading{}, std::vector<double>(mesh.vertex_count(), 1e6));
  FieldRecorder recorder(cracks, snapshot_times);
  FrontCopy copy;
  copy.recorder = &recorder;
  run.run(t_end, flat_times, &copy);
  ASSERT_EQ(copy.times.size(), 4u);

  RealisationResult result;
  result.mesh = mesh;
  result.vertex_strength.assign(mesh.vertex_count(), 1e6);
  result.field_snapshots = recorder.take();
  const fs::path dir = fs::temp_directory_path() / ("sdgfrac_field_snapshots_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string rel = store::write_bulk(dir, 3, 0, store::bulk_from_result(result));
  io::Hdf5File file(dir / rel, io::Hdf5File::Mode::read_only);

  std::vector<std::size_t> dims;
  EXPECT_EQ(file.read_doubles("/fields/time", &dims), snapshot_times);
  const std::size_t T = mesh.triangle_count(), N = mesh.vertex_count();
  const int nb = sdg::triangle_basis_size(p);
  const std::array<int, 3> corner_index{sdg::triangle_index(p, {p, 0, 0}), sdg::triangle_index(p, {0, p, 0}),
                                        sdg::triangle_index(p, {0, 0, p})};
  const char* names[] = {"velocity", "strain", "stress", "strain_energy_density", "kinetic_energy_density"};
  const std::size_t columns[] = {2, 3, 3, 1, 1};
  for (std::size_t k = 0; k < snapshot_times.size(); ++k) {
    const std::size_t front = k == 0 ? 1 : 3;  // flat fronts 0.05, [0.1], 0.2, [end]
    ASSERT_EQ(copy.times[front], snapshot_times[k]);
    const std::string g = "/fields/" + std::to_string(k);
    EXPECT_EQ(file.read_double_attribute(g, "time"), snapshot_times[k]);
    std::vector<double> cell[5], corner[5], vertex[5];
    for (int f = 0; f < 5; ++f) {
      cell[f] = file.read_doubles(g + "/cell/" + names[f], &dims);
      const std::vector<std::size_t> expected =
          columns[f] == 1 ? std::vector<std::size_t>{T} : std::vector<std::size_t>{T, columns[f]};
      EXPECT_EQ(dims, expected);
      corner[f] = file.read_doubles(g + "/corner/" + names[f], &dims);
      EXPECT_EQ(dims[0], 3 * T);
      vertex[f] = file.read_doubles(g + "/vertex/" + names[f], &dims);
      EXPECT_EQ(dims[0], N);
    }
    const std::vector<double>& c = copy.coefficients[front];
    auto coefficient = [&](std::size_t t, int j, int component) { return c[(t * nb + j) * 5 + component]; };
    // Cell: the average of a Bernstein polynomial over its triangle is the mean of its coefficients.
    double strain_energy = 0, kinetic_energy = 0;
    std::vector<Eigen::Matrix<double, 5, 1>> corners;
    for (std::size_t t = 0; t < T; ++t) {
      Eigen::Matrix<double, 5, 1> mean = Eigen::Matrix<double, 5, 1>::Zero();
      for (int j = 0; j < nb; ++j)
        for (int m = 0; m < 5; ++m) mean[m] += coefficient(t, j, m) / nb;
      // Energy densities: averages of the quadratic forms, checked in the sum against the run's energy().
      const double area = mesh::triangle_area(mesh, static_cast<int>(t));
      strain_energy += area * cell[3][t];
      kinetic_energy += area * cell[4][t];
      expect_row("cell", cell, t, mean, cell[3][t], cell[4][t]);
      // Jensen: the average of a convex density is at least the density of the average.
      EXPECT_GE(cell[3][t], strain_energy_of(mean) * (1 - 1e-12));
      for (int i = 0; i < 3; ++i) {
        Eigen::Matrix<double, 5, 1> q;
        for (int m = 0; m < 5; ++m) q[m] = coefficient(t, corner_index[i], m);
        expect_row("corner", corner, 3 * t + i, q, strain_energy_of(q), kinetic_energy_of(q));
        corners.push_back(q);
      }
    }
    EXPECT_NEAR(strain_energy, copy.strain_energy[front], 1e-10 * copy.strain_energy[front]);
    EXPECT_NEAR(kinetic_energy, copy.kinetic_energy[front], 1e-10 * copy.kinetic_energy[front]);
    EXPECT_GT(kinetic_energy, 0.05 * strain_energy);  // the waves are moving: a field that can be wrong
    // Vertex: area-weighted mean of the corners of the star, as nucleation sees it.
    std::vector<Eigen::Matrix<double, 5, 1>> sum(N, Eigen::Matrix<double, 5, 1>::Zero());
    std::vector<double> area(N, 0.0);
    for (std::size_t t = 0; t < T; ++t)
      for (int i = 0; i < 3; ++i) {
        const int v = mesh.triangles[t][i];
        const double a = mesh::triangle_area(mesh, static_cast<int>(t));
        sum[v] += a * corners[3 * t + i];
        area[v] += a;
      }
    for (std::size_t v = 0; v < N; ++v) {
      const Eigen::Matrix<double, 5, 1> q = sum[v] / area[v];
      expect_row("vertex", vertex, v, q, strain_energy_of(q), kinetic_energy_of(q));
      const Eigen::Matrix2d& s = copy.nucleation_stress[front][v];
      EXPECT_NEAR(vertex[2][3 * v], s(0, 0), 1e-3);
      EXPECT_NEAR(vertex[2][3 * v + 1], s(1, 1), 1e-3);
      EXPECT_NEAR(vertex[2][3 * v + 2], s(0, 1), 1e-3);
    }
    EXPECT_EQ(file.read_int32(g + "/cracks/edges", &dims).size(), 0u);  // no crack on this mesh
  }

  // The XDMF: temporal collections of the snapshots, times that read back exactly.
  std::ifstream x(dir / "bulk/realisation_3.xdmf");
  const std::string text((std::istreambuf_iterator<char>(x)), {});
  EXPECT_NE(text.find("<Grid Name=\"front\" GridType=\"Collection\" CollectionType=\"Temporal\">"), std::string::npos);
  EXPECT_NE(text.find("<Grid Name=\"corners\" GridType=\"Collection\" CollectionType=\"Temporal\">"),
            std::string::npos);
  EXPECT_EQ(text.find("front_cracks"), std::string::npos);  // no crack edges at any time
  const std::regex time_value("<Time Value=\"([^\"]+)\"/>");
  std::vector<double> times;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), time_value); it != std::sregex_iterator(); ++it)
    times.push_back(std::strtod((*it)[1].str().c_str(), nullptr));
  ASSERT_EQ(times.size(), 2 * snapshot_times.size());  // front and corners
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_EQ(times[k], snapshot_times[k % snapshot_times.size()]);
  for (const char* name : {"cell_strain_energy_density", "vertex_kinetic_energy_density", "corner_stress"})
    EXPECT_NE(text.find(std::string("Name=\"") + name + "\""), std::string::npos) << name;
  EXPECT_NE(text.find("realisation_3.h5:/fields/1/corner/stress"), std::string::npos);
  fs::remove_all(dir);
}

TEST(FieldSnapshots, SurviveTheMpiEncodingUnchanged) {
  store::Outcome o;
  o.ok = true;
  store::BulkData b;
  FieldSnapshot s;
  s.time = 1.25e-5;
  s.fields.cell.velocity = {1, 2};
  s.fields.corner.stress = {3, 4, 5, 6, 7, 8, 9, 10, 11};
  s.fields.vertex.kinetic_energy_density = {0.5, 0.25, 0.125};
  s.crack_edges = {{0, 1}};
  s.crack_damage = {0.75};
  s.crack_opening = {1e-6};
  b.fields = {s, s};
  b.fields[1].time = 2e-5;
  o.bulk = b;
  const store::Outcome back = store::decode(store::encode(o));
  ASSERT_TRUE(back.bulk);
  ASSERT_EQ(back.bulk->fields.size(), 2u);
  EXPECT_EQ(back.bulk->fields[1].time, 2e-5);
  EXPECT_EQ(back.bulk->fields[0].fields.cell.velocity, s.fields.cell.velocity);
  EXPECT_EQ(back.bulk->fields[0].fields.corner.stress, s.fields.corner.stress);
  EXPECT_EQ(back.bulk->fields[0].fields.vertex.kinetic_energy_density, s.fields.vertex.kinetic_energy_density);
  EXPECT_EQ(back.bulk->fields[0].crack_edges, s.crack_edges);
  EXPECT_EQ(back.bulk->fields[0].crack_opening, s.crack_opening);
}
