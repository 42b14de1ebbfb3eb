#pragma once
// The field snapshots of a realisation's bulk file (docs/store.md, "Field
// snapshots"): /fields/time, /fields/<k>/{cell,corner,vertex}/<field>,
// /fields/<k>/cracks/..., the corner mesh /mesh/corner_vertices and
// /mesh/corner_triangles, and their XDMF temporal collections.
#include <vector>

#include "sdgfrac/io/hdf5_file.hpp"
#include "sdgfrac/io/xdmf.hpp"
#include "sdgfrac/store/outcome.hpp"

namespace sdgfrac::store {

/// Throws std::runtime_error unless every snapshot has the mesh's sizes.
void check_field_sizes(const BulkData& bulk);

/// Writes the snapshots of `bulk` into `file` (nothing when it has none).
void write_fields(io::Hdf5File& file, const BulkData& bulk);

/// Three XDMF temporal collections, one grid per snapshot: "front" (the
/// triangles with the cell_* and vertex_* fields), "corners" (the corner
/// mesh with the corner_* fields) and "front_cracks" (that time's crack
/// edges with damage and opening; times without crack edges left out).
std::vector<io::XdmfSeries> field_series(const BulkData& bulk);

}  // namespace sdgfrac::store
