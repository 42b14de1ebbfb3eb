#include "sdgfrac/spec/spec_template.hpp"

#include <charconv>
#include <cstdlib>

#include "sdgfrac/spec/realisation_spec_io.hpp"

namespace sdgfrac::spec {

const char* si_unit(Dimension d) {
  switch (d) {
    case Dimension::dimensionless: return "-";
    case Dimension::length: return "m";
    case Dimension::time: return "s";
    case Dimension::stress: return "Pa";
    case Dimension::density: return "kg/m^3";
    case Dimension::area: return "m^2";
    case Dimension::energy_per_area: return "J/m^2";
    case Dimension::angle: return "rad";
    case Dimension::speed: return "m/s";
  }
  return "?";
}

namespace {

/// The shortest text that reads back as the same double (0.1, not 0.10000000000000001).
std::string shortest(const std::string& si) {
  const double x = std::strtod(si.c_str(), nullptr);
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

std::string value_text(const KeyInfo& info, const RealisationSpec& spec) {
  const std::string v = get_key(spec, info.key);
  if (info.kind == ValueKind::choice) return "\"" + v + "\"";
  if (info.kind == ValueKind::number) return shortest(v);
  return v;
}

std::string kind_text(const KeyInfo& info) {
  switch (info.kind) {
    case ValueKind::integer: return "integer";
    case ValueKind::boolean: return "true or false";
    case ValueKind::choice: {
      std::string s = "one of ";
      for (std::size_t k = 0; k < info.choices.size(); ++k) s += (k ? ", " : "") + info.choices[k];
      return s;
    }
    case ValueKind::number_list:
      return std::string("list of ") + dimension_name(info.dimension) + "s [" + si_unit(info.dimension) + "]";
    case ValueKind::number: return std::string(dimension_name(info.dimension)) + " [" + si_unit(info.dimension) + "]";
  }
  return "";
}

}  // namespace

std::string commented_toml(const RealisationSpec& spec, const RealisationSpec& defaults) {
  std::string out =
      "# sdgfrac realisation spec (`sdgfrac spec`): every key, generated from the key registry.\n"
      "# Each key: its meaning; its kind [SI unit]; its default. A bare number is SI;\n"
      "# a string with a unit is accepted too (\"10us\", \"2.425MPa\", \"0.05m\"). Units:\n";
  for (Dimension d : {Dimension::length, Dimension::time, Dimension::stress, Dimension::density, Dimension::area,
                      Dimension::energy_per_area, Dimension::angle, Dimension::speed})
    out += std::string("#   ") + dimension_name(d) + ": " + accepted_units(d) + "\n";
  out += "# Keys left out keep their defaults.\n";
  std::string table;
  for (const KeyInfo& info : realisation_keys()) {
    const std::string t = info.key.substr(0, info.key.find('.'));
    if (t != table) {
      out += "\n";
      if (t == "seeds")
        out +=
            "# For `sdgfrac simulate`: a campaign derives its seeds from campaign.master_seed\n"
            "# (docs/campaigns.md, \"Seeds\"); delete this table in a campaign file.\n";
      out += "[" + t + "]\n";
      table = t;
    }
    out += "# " + info.help + "; " + kind_text(info) + "; default " + value_text(info, defaults) + "\n";
    out += info.key.substr(info.key.find('.') + 1) + " = " + value_text(info, spec) + "\n";
  }
  return out;
}

}  // namespace sdgfrac::spec
