// Snapshot output: HDF5 datasets and the XDMF time series read back.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/mesh/mesh.hpp"
#include "sdgfrac/sdg/snapshot_writer.hpp"

using namespace sdgfrac::sdg;

TEST(SnapshotWriter, WritesCellAveragesEnergyHistoryAndXdmfTimeSeries) {
  const auto dir = std::filesystem::temp_directory_path() / "sdgfrac_test_sdg_output";
  std::filesystem::create_directories(dir);
  const auto h5 = dir / "run.h5";
  const sdgfrac::mesh::Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 4, 4);
  RunSetup setup;
  setup.mesh = &mesh;
  // Uniform state: the cell averages and the energy density are known exactly.
  State uniform;
  uniform << -2e6, -1e6, 0.5e6, 0.0, 0.0;
  setup.initial = [&](const sdgfrac::mesh::Point&) { return uniform; };
  setup.boundary.outer = BoundaryCondition::absorbing([&](const sdgfrac::mesh::Point&, double) { return uniform; });
  ElastodynamicsRun run(setup);
  const double t_end = 0.2 / run.medium().dilatational_speed();
  {
    SnapshotWriter writer(h5, mesh);
    run.run(t_end, {0.5 * t_end}, &writer);
    writer.finish(run.energy_history());
    EXPECT_EQ(writer.snapshots(), 2u);
  }
  sdgfrac::io::Hdf5File file(h5, sdgfrac::io::Hdf5File::Mode::read_only);
  std::vector<std::size_t> dims;
  const auto stress = file.read_doubles("/snapshots/1/stress", &dims);
  ASSERT_EQ(dims, (std::vector<std::size_t>{mesh.triangle_count(), 3}));
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) EXPECT_NEAR(stress[3 * t], -2e6, 1e-3);
  const auto e = file.read_doubles("/snapshots/1/energy_density");
  EXPECT_NEAR(e[0], run.medium().energy_density(uniform), 1e-9 * run.medium().energy_density(uniform));
  EXPECT_NEAR(file.read_double_attribute("/snapshots/1", "time"), t_end, 1e-15);
  const auto times = file.read_doubles("/energy/time");
  ASSERT_EQ(times.size(), 3u);  // t = 0, the flat front, the end
  const auto strain = file.read_doubles("/energy/strain");
  EXPECT_NEAR(strain[2], run.medium().energy_density(uniform), 1e-9 * strain[2]);  // unit square
  std::ifstream xdmf(dir / "run.xdmf");
  std::stringstream text;
  text << xdmf.rdbuf();
  EXPECT_NE(text.str().find("energy_density"), std::string::npos);
  EXPECT_NE(text.str().find("Temporal"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(ElastodynamicsRun, InvalidOrderOrMaterialIsAnInputError) {
  const sdgfrac::mesh::Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 2, 2);
  RunSetup setup;
  setup.mesh = &mesh;
  setup.order = 4;
  EXPECT_THROW(ElastodynamicsRun{setup}, sdgfrac::InputError);
  setup.order = 1;
  setup.material.poisson_ratio = 0.5;
  EXPECT_THROW(ElastodynamicsRun{setup}, sdgfrac::InputError);
}

TEST(ElastodynamicsRun, ProgressLineReportsSimulatedTimeAndTentRate) {
  const sdgfrac::mesh::Mesh mesh = sdgfrac::mesh::structured_rectangle(0, 0, 1, 1, 3, 3);
  RunSetup setup;
  setup.mesh = &mesh;
  setup.progress_line = true;
  ElastodynamicsRun run(setup);
  testing::internal::CaptureStderr();
  run.run(0.1 / run.medium().dilatational_speed());
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("sdg: t = "), std::string::npos) << err;
  EXPECT_NE(err.find("tents/s"), std::string::npos) << err;
}
