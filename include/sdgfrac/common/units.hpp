#pragma once
// Physical quantities written with units at the spec boundary ("10us",
// "2.425MPa", "0.1 m"). Everything inside the program is SI.
#include <optional>
#include <string>
#include <string_view>

namespace sdgfrac {

enum class Dimension { dimensionless, length, time, stress, density, area, energy_per_area, angle, speed };

/// Name of a dimension for messages ("time", "stress" ...).
const char* dimension_name(Dimension d);

/// Value in SI of a number with an optional unit suffix of dimension `d`.
/// Returns nullopt when the text is not a number, the unit is unknown, or the
/// unit is of another dimension. A bare number is taken as already SI.
std::optional<double> parse_quantity(std::string_view text, Dimension d);

/// The units accepted for a dimension, for error messages ("s, ms, us, ns").
std::string accepted_units(Dimension d);

}  // namespace sdgfrac
