#pragma once
// One field snapshot of a realisation (output.fields, output.snapshot_times;
// docs/store.md, "Field snapshots"): the fields of a flat front and the crack
// network at that time.
#include <array>
#include <vector>

#include "sdgfrac/sdg/front_fields.hpp"

namespace sdgfrac {

struct FieldSnapshot {
  double time = 0;          ///< the flat front's time [s]
  sdg::FrontFields fields;  ///< cell, corner and star-averaged vertex values
  /// Crack edges at that time (perforations included), vertex pairs, in mesh edge order.
  std::vector<std::array<int, 2>> crack_edges;
  std::vector<double> crack_damage;   ///< mean D per crack edge
  std::vector<double> crack_opening;  ///< mean normal jump per crack edge [m]
};

}  // namespace sdgfrac
