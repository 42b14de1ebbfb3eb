#pragma once
// XDMF 3 light-data files that point into an HDF5 file, so that ParaView
// opens meshes, crack networks and snapshot time series.
#include <filesystem>
#include <string>
#include <vector>

namespace sdgfrac::io {

struct XdmfAttribute {
  std::string name;
  std::string center;   ///< "Node" or "Cell"
  std::string dataset;  ///< path inside the HDF5 file
  std::vector<std::size_t> dims;
  bool integer = false;  ///< int32 instead of float64
};

struct XdmfGrid {
  std::string name;
  std::string topology = "Triangle";  ///< "Triangle" or "Polyline" (2 nodes per element)
  std::string topology_dataset;       ///< element connectivity (elements x nodes, int32)
  std::size_t elements = 0;
  std::string geometry_dataset;  ///< vertex coordinates (vertices x 2, float64)
  std::size_t vertices = 0;
  std::vector<XdmfAttribute> attributes;
  double time = -1.0;  ///< >= 0: part of a temporal collection
};

/// A temporal collection of its own: one grid per time (each grid's `time`).
struct XdmfSeries {
  std::string name;
  std::vector<XdmfGrid> steps;
};

/// The XDMF text of the grids, referencing `hdf5_file_name` (a name relative
/// to the XDMF file).
std::string xdmf_text(const std::string& hdf5_file_name, const std::vector<XdmfGrid>& grids);

/// The same, followed by one temporal collection (GridType="Collection"
/// CollectionType="Temporal") per series with steps, each step's <Time> the
/// shortest text that reads back as the same double. ParaView shows each
/// series as one block under the series' name, the same at every time.
std::string xdmf_text(const std::string& hdf5_file_name, const std::vector<XdmfGrid>& grids,
                      const std::vector<XdmfSeries>& series);

/// Writes `xdmf_path` with the grids, referencing `hdf5_file` by its file name
/// (the two files live side by side). Grids with time >= 0 form one temporal
/// collection; the others are listed as they are.
void write_xdmf(const std::filesystem::path& xdmf_path, const std::filesystem::path& hdf5_file,
                const std::vector<XdmfGrid>& grids);

}  // namespace sdgfrac::io
