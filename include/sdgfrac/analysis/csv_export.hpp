#pragma once
// `sdgfrac export DIR --format csv` (docs/store.md, "Export"): one row per
// realisation with its design factors, metrics and per-perforation rows
// side by side (the store's metric and perforation tables pivoted and
// joined with design_point_factors), for pandas, R or a spreadsheet.
#include <iosfwd>
#include <string>
#include <vector>

#include "sdgfrac/analysis/store_reader.hpp"

namespace sdgfrac::analysis {

/// Column names in order: realisation_id, design_point_id,
/// realisation_index, status, label, the factors (sorted), the metrics (the
/// store's order), then perforation_<k>_active, _fracture_length,
/// _radial_reach, _activation_time for k = 0 .. the largest perforation
/// index, and failure_reason.
std::vector<std::string> export_columns(const StoreSnapshot& store);

/// Writes the header and one row per realisation (by design point, index).
/// Numbers at 17 significant digits (exact doubles), NULL / NaN as an empty
/// cell, a text factor as its level, active as 1 / 0; fields holding a comma,
/// quote or line break are quoted (RFC 4180).
void write_csv(const StoreSnapshot& store, std::ostream& out);

}  // namespace sdgfrac::analysis
