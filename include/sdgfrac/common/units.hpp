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

/// Why `text` is no quantity of dimension `d` ("not a number", "unit km is
/// not a time", "1e400 is too large for a double", "1e308h is too large in
/// SI (overflows)", "1e-310s is below the smallest normal double"), or ""
/// when parse_quantity accepts it. Subnormal results are refused: they lose
/// precision and make downstream quotients overflow.
std::string quantity_problem(std::string_view text, Dimension d);

/// True for 0 and for finite doubles of normal magnitude.
bool is_normal_or_zero(double x);

/// The units accepted for a dimension, for error messages ("s, ms, us, ns").
std::string accepted_units(Dimension d);

}  // namespace sdgfrac
