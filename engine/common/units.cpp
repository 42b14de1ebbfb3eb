#include "sdgfrac/common/units.hpp"

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <string>

namespace sdgfrac {

namespace {

/// A unit: SI value = number * multiplier / divisor. Sub-units divide by an
/// exact power of ten so that "10us" gives exactly the double nearest 1e-5.
struct Unit {
  std::string_view symbol;
  Dimension dimension;
  double multiplier;
  double divisor = 1.0;
};

constexpr double deg = std::numbers::pi / 180.0;

constexpr std::array units{
    Unit{"m", Dimension::length, 1.0},
    Unit{"cm", Dimension::length, 1.0, 1e2},
    Unit{"mm", Dimension::length, 1.0, 1e3},
    Unit{"um", Dimension::length, 1.0, 1e6},
    Unit{"s", Dimension::time, 1.0},
    Unit{"ms", Dimension::time, 1.0, 1e3},
    Unit{"us", Dimension::time, 1.0, 1e6},
    Unit{"ns", Dimension::time, 1.0, 1e9},
    Unit{"min", Dimension::time, 60.0},
    Unit{"h", Dimension::time, 3600.0},
    Unit{"Pa", Dimension::stress, 1.0},
    Unit{"kPa", Dimension::stress, 1e3},
    Unit{"MPa", Dimension::stress, 1e6},
    Unit{"GPa", Dimension::stress, 1e9},
    Unit{"kg/m^3", Dimension::density, 1.0},
    Unit{"kg/m3", Dimension::density, 1.0},
    Unit{"m^2", Dimension::area, 1.0},
    Unit{"m2", Dimension::area, 1.0},
    Unit{"cm^2", Dimension::area, 1.0, 1e4},
    Unit{"mm^2", Dimension::area, 1.0, 1e6},
    Unit{"J/m^2", Dimension::energy_per_area, 1.0},
    Unit{"J/m2", Dimension::energy_per_area, 1.0},
    Unit{"deg", Dimension::angle, deg},
    Unit{"rad", Dimension::angle, 1.0},
    Unit{"m/s", Dimension::speed, 1.0},
    Unit{"km/s", Dimension::speed, 1e3},
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

}  // namespace

const char* dimension_name(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return "dimensionless";
    case Dimension::length: return "length";
    case Dimension::time: return "time";
    case Dimension::stress: return "stress";
    case Dimension::density: return "density";
    case Dimension::area: return "area";
    case Dimension::energy_per_area: return "energy per area";
    case Dimension::angle: return "angle";
    case Dimension::speed: return "speed";
  }
  return "?";
}

bool is_normal_or_zero(double x) { return x == 0 || std::isnormal(x); }

namespace {

/// The parse of parse_quantity with the reason of a refusal.
std::optional<double> parse(std::string_view text, Dimension d, std::string& problem) {
  text = trim(text);
  if (text.empty()) {
    problem = "empty";
    return std::nullopt;
  }
  double number = 0.0;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+' && last - first > 1 && first[1] != '-') ++first;
  auto [end, ec] = std::from_chars(first, last, number);
  if (ec == std::errc::result_out_of_range) {
    problem = "the number is outside the range of normal doubles (about 2.2e-308 to 1.8e308)";
    return std::nullopt;
  }
  if (ec != std::errc{} || !std::isfinite(number)) {
    problem = "not a number";
    return std::nullopt;
  }
  std::string_view suffix = trim(std::string_view(end, static_cast<size_t>(last - end)));
  double value = number;
  if (!suffix.empty()) {
    const Unit* unit = nullptr;
    for (const Unit& u : units)
      if (u.symbol == suffix) unit = &u;
    if (!unit) {
      problem = "unknown unit '" + std::string(suffix) + "'";
      return std::nullopt;
    }
    if (unit->dimension != d) {
      problem = "'" + std::string(suffix) + "' is a unit of " + dimension_name(unit->dimension) + ", not of " +
                dimension_name(d);
      return std::nullopt;
    }
    value = number * unit->multiplier / unit->divisor;
  }
  if (!std::isfinite(value)) {
    problem = "overflows to infinity in SI units";
    return std::nullopt;
  }
  if (!is_normal_or_zero(value)) {
    problem = "below the smallest normal double (about 2.2e-308) in SI units";
    return std::nullopt;
  }
  return value;
}

}  // namespace

std::optional<double> parse_quantity(std::string_view text, Dimension d) {
  std::string problem;
  return parse(text, d, problem);
}

std::string quantity_problem(std::string_view text, Dimension d) {
  std::string problem;
  return parse(text, d, problem) ? std::string() : problem;
}

std::string accepted_units(Dimension d) {
  std::string list;
  for (const Unit& u : units)
    if (u.dimension == d) list += (list.empty() ? "" : ", ") + std::string(u.symbol);
  return list.empty() ? "a plain number" : list + " (or a plain SI number)";
}

}  // namespace sdgfrac
