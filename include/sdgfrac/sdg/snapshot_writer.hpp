#pragma once
// Flat-front output (docs/design.md, "Spacetime DG", "Campaigns and store"): field snapshots in one HDF5 file plus an
// XDMF temporal collection beside it (ParaView), and the energy history.
//
// The DG fields are discontinuous across every edge, so snapshots hold CELL
// AVERAGES per triangle (exact averages of the degree-p traces):
//   /mesh/vertices (V x 2), /mesh/triangles (T x 3, int32)
//   /snapshots/<k>/velocity (T x 2), stress (T x 3: sxx, syy, sxy),
//   energy_density (T: the average of e over the triangle), attribute "time"
//   /energy/{time, kinetic, strain, boundary_work} (samples at flat fronts)
#include <filesystem>
#include <vector>

#include "sdgfrac/io/hdf5_file.hpp"
#include "sdgfrac/sdg/elastodynamics_run.hpp"

namespace sdgfrac::sdg {

class SnapshotWriter final : public FlatFrontObserver {
 public:
  /// Creates (truncates) `h5_path` and writes the mesh; the XDMF goes to
  /// h5_path with extension .xdmf.
  SnapshotWriter(const std::filesystem::path& h5_path, const mesh::Mesh& mesh);

  /// Writes a snapshot of the current flat front of `run` at time t.
  void flat_front(const ElastodynamicsRun& run, double t) override;
  /// Writes the energy history and the XDMF file.
  void finish(const std::vector<EnergyRecord>& history);

  std::size_t snapshots() const { return times_.size(); }

 private:
  io::Hdf5File file_;
  std::filesystem::path h5_path_;
  std::size_t vertices_, triangles_;
  std::vector<double> times_;
};

}  // namespace sdgfrac::sdg
