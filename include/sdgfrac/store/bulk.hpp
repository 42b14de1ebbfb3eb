#pragma once
// Bulk data of one realisation: DIR/bulk/realisation_<id>.h5 in the layout of
// the store contract (docs/store.md) and realisation_<id>.xdmf beside it, so
// that ParaView opens the mesh with the strength field, the edge tags and
// the crack edges with their damage and opening.
#include <cstdint>
#include <filesystem>
#include <string>

#include "sdgfrac/store/outcome.hpp"

namespace sdgfrac::store {

/// Name of the bulk file relative to the store directory ("bulk/realisation_7.h5").
std::string bulk_file_name(std::int64_t realisation_id);

/// Writes the HDF5 file (under a temporary name, renamed when complete) and
/// the XDMF description. Returns bulk_file_name(realisation_id).
std::string write_bulk(const std::filesystem::path& store_dir, std::int64_t realisation_id, int design_point_id,
                       const BulkData& bulk);

/// XDMF 3 text describing the HDF5 file `h5_name` (a name relative to the
/// XDMF file) holding `bulk`.
std::string xdmf_text(const std::string& h5_name, const BulkData& bulk);

}  // namespace sdgfrac::store
