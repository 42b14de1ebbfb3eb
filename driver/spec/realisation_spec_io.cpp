// The key registry of RealisationSpec and its TOML / --set front end.
#include "sdgfrac/spec/realisation_spec_io.hpp"

#include <charconv>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <optional>
#include <sstream>
#include <type_traits>
#include <variant>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/fracture/damage.hpp"

namespace sdgfrac::spec {

namespace {

/// A key's value. Integers are long long, and unsigned long long only above
/// its range (the 64-bit seeds that a campaign derives reach 2^64 - 1).
using Value = std::variant<double, long long, unsigned long long, bool, std::string, std::vector<double>>;

/// Accepted values of an integer key (both ends included).
struct IntegerRange {
  long long min;
  unsigned long long max;
};

struct Entry {
  KeyInfo info;
  std::function<void(RealisationSpec&, const Value&)> set;
  std::function<Value(const RealisationSpec&)> get;
  /// Integer keys: checked before the value is stored, so that it never
  /// wraps in the field's type. Defaults to the range of that type.
  std::optional<IntegerRange> range = std::nullopt;
};

/// The values a field of type T holds exactly.
template <class T>
IntegerRange range_of_type() {
  const long long lo = std::is_signed_v<T> ? static_cast<long long>(std::numeric_limits<T>::min()) : 0;
  return {lo, static_cast<unsigned long long>(std::numeric_limits<T>::max())};
}

/// An integer Value as the field type T (the value is in T's range: checked before).
template <class T>
T integer_as(const Value& v) {
  if (const auto* u = std::get_if<unsigned long long>(&v)) return static_cast<T>(*u);
  return static_cast<T>(std::get<long long>(v));
}

/// A field's integer as a Value: long long where it fits.
template <class T>
Value integer_value(T field) {
  if constexpr (std::is_unsigned_v<T>)
    if (static_cast<unsigned long long>(field) > static_cast<unsigned long long>(std::numeric_limits<long long>::max()))
      return static_cast<unsigned long long>(field);
  return static_cast<long long>(field);
}

template <class Member>
Entry number(std::string key, Dimension d, Member member, std::string help) {
  return {{std::move(key), ValueKind::number, d, {}, std::move(help)},
          [member](RealisationSpec& s, const Value& v) { member(s) = std::get<double>(v); },
          [member](const RealisationSpec& s) { return Value(member(const_cast<RealisationSpec&>(s))); }};
}

/// An integer key; `range` (default: the field type's range) is checked when
/// the key is set, before the value is converted to the field's type.
template <class Member>
Entry integer(std::string key, Member member, std::string help, std::optional<IntegerRange> range = std::nullopt) {
  using Field = std::remove_reference_t<decltype(member(std::declval<RealisationSpec&>()))>;
  const IntegerRange type_range = range_of_type<Field>();
  IntegerRange r = range.value_or(type_range);
  r.min = std::max(r.min, type_range.min);
  r.max = std::min(r.max, type_range.max);
  return {{std::move(key), ValueKind::integer, Dimension::dimensionless, {}, std::move(help)},
          [member](RealisationSpec& s, const Value& v) { member(s) = integer_as<Field>(v); },
          [member](const RealisationSpec& s) { return integer_value<Field>(member(const_cast<RealisationSpec&>(s))); },
          r};
}

template <class Member>
Entry boolean(std::string key, Member member, std::string help) {
  return {{std::move(key), ValueKind::boolean, Dimension::dimensionless, {}, std::move(help)},
          [member](RealisationSpec& s, const Value& v) { member(s) = std::get<bool>(v); },
          [member](const RealisationSpec& s) { return Value(member(const_cast<RealisationSpec&>(s))); }};
}

template <class Enum, class Member>
Entry choice(std::string key, std::vector<std::pair<std::string, Enum>> options, Member member, std::string help) {
  std::vector<std::string> names;
  for (auto& o : options) names.push_back(o.first);
  return {{std::move(key), ValueKind::choice, Dimension::dimensionless, names, std::move(help)},
          [member, options](RealisationSpec& s, const Value& v) {
            for (auto& o : options)
              if (o.first == std::get<std::string>(v)) member(s) = o.second;
          },
          [member, options](const RealisationSpec& s) {
            for (auto& o : options)
              if (o.second == member(const_cast<RealisationSpec&>(s))) return Value(o.first);
            return Value(std::string("?"));
          }};
}

#define FIELD(path) \
  [](RealisationSpec & s) -> auto& { return s.path; }

std::vector<Entry> make_entries() {
  using D = Dimension;
  return {
      number("geometry.domain_size", D::length, FIELD(geometry.domain_size), "side of the square domain"),
      number("geometry.wellbore_radius", D::length, FIELD(geometry.wellbore_radius), "wellbore radius a"),
      integer("geometry.perforation_count", FIELD(geometry.perforation_count), "perforations at equal phasing",
              IntegerRange{0, 64}),
      number("geometry.perforation_length", D::length, FIELD(geometry.perforation_length),
             "perforation length from the wall"),
      number("geometry.perforation_angle", D::angle, FIELD(geometry.perforation_angle),
             "direction of the first perforation (0 = +x)"),
      number("mesh.h_min", D::length, FIELD(mesh.h_min), "edge length at the wall and perforation tips"),
      number("mesh.h_max", D::length, FIELD(mesh.h_max), "edge length at the outer boundary"),
      number("mesh.grading_length", D::length, FIELD(mesh.grading_length),
             "distance over which h grows from h_min to h_max (0 = to the boundary)"),
      number("mesh.min_angle", D::dimensionless, FIELD(mesh.min_angle_deg), "smallest triangle angle [deg]"),
      boolean("mesh.wall_on_circle", FIELD(mesh.wall_on_circle),
              "put the wall points the mesher adds on the circle (false: on the chords of the input polygon)"),
      boolean("mesh.split_wall_fans", FIELD(mesh.split_wall_fans),
              "give every wall vertex at least three triangles (false: keep the mesher's two-triangle wall fans)"),
      number("mesh.perturbation_density", D::dimensionless, FIELD(mesh.perturbation_density),
             "random Steiner points per h^2 when the mesh is perturbed (seeds.mesh != 0)"),
      number("material.youngs_modulus", D::stress, FIELD(material.youngs_modulus), "E"),
      number("material.poisson_ratio", D::dimensionless, FIELD(material.poisson_ratio), "nu (plane strain)"),
      number("material.density", D::density, FIELD(material.density), "rho"),
      number("in_situ.sigma_h", D::stress, FIELD(in_situ.sigma_h), "minimum horizontal stress magnitude (y)"),
      number("in_situ.anisotropy", D::dimensionless, FIELD(in_situ.anisotropy), "r_s = sigma_H / sigma_h"),
      number("loading.peak_pressure", D::stress, FIELD(loading.peak_pressure), "p_max"),
      number("loading.ramp_time", D::time, FIELD(loading.ramp_time), "t_r of p(t) = p_max min(t/t_r, 1)"),
      boolean("loading.pressure_in_new_cracks", FIELD(loading.pressure_in_new_cracks),
              "pressure also acts in new cracks connected to the wellbore"),
      number("damage.relaxation_time", D::time, FIELD(damage.relaxation_time), "tau_r, eq. (6)"),
      number("damage.h_decay", D::dimensionless, FIELD(damage.h_decay), "a in H(x) = exp(-a x), eq. (6)"),
      number("damage.beta_s", D::dimensionless, FIELD(damage.beta_s), "shear stress factor, eq. (8)"),
      choice<ShearDrive>("damage.shear_drive", {{"paper", ShearDrive::paper}, {"frictional", ShearDrive::frictional}},
                         FIELD(damage.shear_drive),
                         "shear term of (8): paper = beta_s |s_t|, frictional = beta_s <|s_t| - mu_s <-s_n>_+>_+"),
      number("damage.mu_s", D::dimensionless, FIELD(damage.shear_friction),
             "friction coefficient of the frictional shear drive, eq. (8)"),
      number("damage.beta_delta", D::dimensionless, FIELD(damage.beta_delta), "displacement mode mixity, eq. (9)"),
      number("damage.s_lo", D::stress, FIELD(damage.s_lo), "onset effective stress, eq. (10a)"),
      number("damage.delta_lo", D::length, FIELD(damage.delta_lo), "onset effective jump, eq. (10b)"),
      number("damage.delta_bar", D::length, FIELD(damage.delta_bar), "full-damage effective jump, eq. (10b)"),
      number("damage.friction", D::dimensionless, FIELD(damage.friction), "Coulomb coefficient (contact-slip)"),
      boolean("damage.predictor_corrector", FIELD(damage.predictor_corrector), "solve, update D, solve again per tent"),
      choice<NucleationModel>(
          "nucleation.model",
          {{"deterministic", NucleationModel::deterministic}, {"weibull", NucleationModel::weibull}},
          FIELD(nucleation.model), "constant strength or Weibull field, eq. (12)"),
      number("nucleation.deterministic_strength", D::stress, FIELD(nucleation.deterministic_strength),
             "s_bar of the deterministic model"),
      number("nucleation.weibull_modulus", D::dimensionless, FIELD(nucleation.weibull_modulus), "m, eq. (12)"),
      number("nucleation.weibull_scale", D::stress, FIELD(nucleation.weibull_scale), "s_0, eq. (12)"),
      number("nucleation.weibull_min", D::stress, FIELD(nucleation.weibull_min), "s_min, eq. (12)"),
      number("nucleation.weibull_reference_area", D::area, FIELD(nucleation.weibull_reference_area), "A_0, eq. (12)"),
      number("nucleation.max_misalignment", D::angle, FIELD(nucleation.max_misalignment),
             "largest angle between a requested crack and the mesh edge that takes it"),
      number("nucleation.max_tip_speed", D::speed, FIELD(nucleation.max_tip_speed),
             "c_lim: fastest crack-tip advance (0 = the Rayleigh speed c_R of the material)"),
      integer("numerics.order", FIELD(numerics.order), "p, total degree of the spacetime basis", IntegerRange{1, 3}),
      number("numerics.end_time", D::time, FIELD(numerics.end_time), "simulated time"),
      number("numerics.causality_safety", D::dimensionless, FIELD(numerics.causality_safety),
             "|grad tau| <= safety / c_d"),
      integer("numerics.threads", FIELD(numerics.threads), "threads for the tent solves of one realisation",
              IntegerRange{1, 256}),
      choice<OuterBoundary>("numerics.outer_boundary",
                            {{"absorbing", OuterBoundary::absorbing}, {"traction", OuterBoundary::traction}},
                            FIELD(numerics.outer_boundary), "outer boundary condition"),
      number("numerics.wall_time_limit", D::time, FIELD(numerics.wall_time_limit),
             "wall-time limit of one run (0 = none)"),
      boolean("numerics.energy_audit", FIELD(numerics.energy_audit),
              "split the energy balance into numerical dissipation and interface bookkeeping (slower)"),
      boolean("numerics.curved_wall", FIELD(numerics.curved_wall),
              "load the polygonal wellbore wall as the circle it stands for (false: chords under -p n)"),
      choice<QuasiStaticStart>(
          "numerics.quasi_static_start",
          {{"off", QuasiStaticStart::off}, {"on", QuasiStaticStart::on}, {"auto", QuasiStaticStart::automatic}},
          FIELD(numerics.quasi_static_start),
          "start from the static state at p = gamma p_1 (auto: when t_r >= 10 wave transit times)"),
      number("numerics.quasi_static_gamma", D::dimensionless, FIELD(numerics.quasi_static_gamma),
             "gamma: the quasi-static start is at p = gamma p_1, p_1 the first nucleation pressure"),
      choice<QuasiStaticStress>("numerics.quasi_static_stress",
                                {{"stationary", QuasiStaticStress::stationary}, {"fe", QuasiStaticStress::fe}},
                                FIELD(numerics.quasi_static_stress),
                                "stress of the quasi-static state and of the p_1 prediction: the scheme's own "
                                "stationary state (stationary) or the P2 static solve's (fe)"),
      choice<QuasiStaticLag>("numerics.quasi_static_lag",
                             {{"steady_ramp", QuasiStaticLag::steady_ramp}, {"none", QuasiStaticLag::none}},
                             FIELD(numerics.quasi_static_lag),
                             "the ramp's lag in the quasi-static state: the outer dashpots' force of the ramp "
                             "velocity included (steady_ramp) or not (none)"),
      number("numerics.stop_after_breakdown", D::time, FIELD(numerics.stop_after_breakdown),
             "stop this long after the first perforation activation (0 = never)"),
      number("numerics.stop_when_quiet", D::time, FIELD(numerics.stop_when_quiet),
             "stop when nothing has grown for this long once p = p_max (0 = never)"),
      choice<QuietJump>("numerics.quiet_jump",
                        {{"off", QuietJump::off}, {"on", QuietJump::on}, {"auto", QuietJump::automatic}},
                        FIELD(numerics.quiet_jump),
                        "jump over the quiet stretches between growth events of a slow ramp (auto: when t_r >= "
                        "200 wave transit times)"),
      boolean("numerics.adaptive_mesh", FIELD(numerics.adaptive_mesh),
              "h-adaptive mesh: the default mesh only near the nucleation zone and the cracks, coarser elsewhere"),
      number("numerics.adaptive_band", D::length, FIELD(numerics.adaptive_band),
             "adaptive mesh: the fine region's reach beyond the perforation tips' circle"),
      integer("numerics.adaptive_rings", FIELD(numerics.adaptive_rings),
              "adaptive mesh: rings of default triangles kept around every crack vertex", IntegerRange{1, 20}),
      number("numerics.adaptive_rate", D::dimensionless, FIELD(numerics.adaptive_rate),
             "adaptive mesh: growth of the coarse edge length per metre away from the fine region"),
      number("numerics.adaptive_interval", D::time, FIELD(numerics.adaptive_interval),
             "adaptive mesh: simulated time between the flat fronts that check the cracks and remesh"),
      number("numerics.adaptive_margin", D::dimensionless, FIELD(numerics.adaptive_margin),
             "adaptive mesh: refine around a default vertex once its effective stress reaches this share of s_bar"),
      {{"output.snapshot_times", ValueKind::number_list, D::time, {}, "flat-front snapshot times"},
       [](RealisationSpec& s, const Value& v) { s.output.snapshot_times = std::get<std::vector<double>>(v); },
       [](const RealisationSpec& s) { return Value(s.output.snapshot_times); }},
      number("output.energy_interval", D::time, FIELD(output.energy_interval),
             "energy history sampling (0 = snapshots and end)"),
      boolean("output.fields", FIELD(output.fields), "write field snapshots"),
      integer("seeds.strength", FIELD(seeds.strength), "seed of the Weibull strength stream"),
      integer("seeds.mesh", FIELD(seeds.mesh), "seed of the mesh perturbation (0 = none)"),
      number("metrics.activation_length", D::length, FIELD(activation_length),
             "L_act: growth that makes a perforation active"),
      number("metrics.process_zone_length", D::length, FIELD(process_zone_length),
             "l_pz: a crack starting this close ahead of a perforation tip is that perforation's (0 = 2 h_min)"),
  };
}

#undef FIELD

const std::vector<Entry>& entries() {
  static const std::vector<Entry> all = make_entries();
  return all;
}

const Entry& entry(const std::string& key, const std::string& value, const std::string& source) {
  for (const Entry& e : entries())
    if (e.info.key == key) return e;
  throw InputError(source, key, value, "unknown key");
}

std::string format_number(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

std::string trim(std::string s) {
  auto first = s.find_first_not_of(" \t");
  auto last = s.find_last_not_of(" \t");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

/// Largest accepted magnitude of a number key, by its dimension (SI): far
/// above any physical value, low enough that products of a few of them
/// stay finite. docs/campaigns.md lists them.
double largest_magnitude(Dimension d) {
  switch (d) {
    case Dimension::length: return 1e3;                  // m (the geometry has its own bounds, mesh::validate)
    case Dimension::time: return 1e7;                    // s (about 116 days)
    case Dimension::stress: return 1e13;                 // Pa (10 TPa)
    case Dimension::density: return 1e6;                 // kg/m^3
    case Dimension::area: return 1e6;                    // m^2
    case Dimension::energy_per_area: return 1e12;        // J/m^2
    case Dimension::angle: return 2 * std::numbers::pi;  // rad (360 deg)
    case Dimension::speed: return 1e8;                   // m/s
    case Dimension::dimensionless: return 1e12;
  }
  return 1e12;
}

/// Refuses a number key's value beyond largest_magnitude of its dimension.
void check_magnitude(const KeyInfo& info, double value, const std::string& text, const std::string& source) {
  const double limit = largest_magnitude(info.dimension);
  if (std::abs(value) <= limit) return;
  std::ostringstream shown;
  shown << limit;
  throw InputError(source, info.key, text,
                   std::string("magnitude above the accepted ") + shown.str() + " (SI " +
                       dimension_name(info.dimension) + "; docs/campaigns.md)");
}

double parse_number(const KeyInfo& info, const std::string& text, const std::string& source) {
  auto value = parse_quantity(text, info.dimension);
  if (!value) {
    const std::string problem = quantity_problem(text, info.dimension);
    if (problem.find("double") != std::string::npos || problem.find("infinity") != std::string::npos)
      throw InputError(source, info.key, text, problem);
    throw InputError(
        source, info.key, text,
        std::string("expected a ") + dimension_name(info.dimension) + " in " + accepted_units(info.dimension));
  }
  check_magnitude(info, *value, text, source);
  return *value;
}

Value parse_value(const KeyInfo& info, const std::string& raw, const std::string& source) {
  const std::string text = trim(raw);
  switch (info.kind) {
    case ValueKind::number: return parse_number(info, text, source);
    case ValueKind::integer: {
      long long v = 0;
      auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec == std::errc::result_out_of_range && end == text.data() + text.size()) {
        unsigned long long u = 0;  // above the signed range: an unsigned 64-bit seed?
        const auto [uend, uec] = std::from_chars(text.data(), text.data() + text.size(), u);
        if (uec == std::errc{} && uend == text.data() + text.size()) return u;
        throw InputError(source, info.key, text, "outside the 64-bit integer range");
      }
      if (ec != std::errc{} || end != text.data() + text.size() || text.empty())
        throw InputError(source, info.key, text, "expected an integer");
      return v;
    }
    case ValueKind::boolean:
      if (text == "true") return true;
      if (text == "false") return false;
      throw InputError(source, info.key, text, "expected true or false");
    case ValueKind::choice:
      for (const auto& c : info.choices)
        if (c == text) return text;
      {
        std::string list;
        for (const auto& c : info.choices) list += (list.empty() ? "" : ", ") + c;
        throw InputError(source, info.key, text, "expected one of " + list);
      }
    case ValueKind::number_list: {
      std::string body = text;
      if (!body.empty() && body.front() == '[') body.erase(0, 1);
      if (!body.empty() && body.back() == ']') body.pop_back();
      std::vector<double> list;
      std::stringstream items(body);
      std::string item;
      while (std::getline(items, item, ','))
        if (!trim(item).empty()) list.push_back(parse_number(info, item, source));
      return list;
    }
  }
  return 0.0;
}

std::string location(const std::string& file, const toml::node& node) {
  const auto& where = node.source().begin;
  return where.line ? file + ":" + std::to_string(where.line) : file;
}

/// A TOML node as the text set_key understands, or an error for a wrong type.
std::string node_text(const KeyInfo& info, const toml::node& node, const std::string& where) {
  if (auto s = node.as_string()) return s->get();
  if (auto b = node.as_boolean()) return b->get() ? "true" : "false";
  if (auto i = node.as_integer()) {
    if (info.kind == ValueKind::number || info.kind == ValueKind::integer) return std::to_string(i->get());
  }
  if (auto f = node.as_floating_point()) {
    if (info.kind == ValueKind::number) return format_number(f->get());
    if (info.kind == ValueKind::integer)
      throw InputError(where, info.key, format_number(f->get()), "expected an integer");
  }
  if (auto a = node.as_array()) {
    if (info.kind != ValueKind::number_list) throw InputError(where, info.key, "[...]", "expected a single value");
    std::string text = "[";
    for (const toml::node& item : *a) {
      if (text.size() > 1) text += ",";
      if (auto s = item.as_string())
        text += s->get();
      else if (auto fi = item.as_floating_point())
        text += format_number(fi->get());
      else if (auto ii = item.as_integer())
        text += std::to_string(ii->get());
      else
        throw InputError(where, info.key, "[...]", "list items must be numbers or strings with units");
    }
    return text + "]";
  }
  if (node.is_table()) throw InputError(where, info.key, "{...}", "expected a value, found a table");
  throw InputError(where, info.key, "?", "unsupported value type");
}

void apply_table(RealisationSpec& spec, const toml::table& table, const std::string& prefix, const std::string& file) {
  for (const auto& [name, node] : table) {
    const std::string key = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    const std::string where = location(file, node);
    if (const toml::table* sub = node.as_table()) {
      bool is_prefix = false;
      for (const Entry& e : entries()) is_prefix |= e.info.key.rfind(key + ".", 0) == 0;
      if (!is_prefix) throw InputError(where, key, "", "unknown table");
      apply_table(spec, *sub, key, file);
      continue;
    }
    const Entry& e = entry(key, "", where);
    set_key(spec, key, node_text(e.info, node, where), where);
  }
}

/// Whether an integer Value lies in `range`.
bool in_range(const IntegerRange& range, const Value& v) {
  if (const auto* u = std::get_if<unsigned long long>(&v)) return *u <= range.max;
  const long long i = std::get<long long>(v);
  return i >= range.min && (i < 0 || static_cast<unsigned long long>(i) <= range.max);
}

/// Refuses an integer outside the entry's range, before it is stored.
void check_range(const Entry& e, const Value& value, const std::string& text, const std::string& source) {
  if (!e.range || in_range(*e.range, value)) return;
  throw InputError(source, e.info.key, text,
                   "must be between " + std::to_string(e.range->min) + " and " + std::to_string(e.range->max));
}

[[noreturn]] void refuse(const std::string& source, const std::string& key, double value, const std::string& why) {
  throw InputError(source, key, format_number(value), why);
}

}  // namespace

const std::vector<KeyInfo>& realisation_keys() {
  static const std::vector<KeyInfo> keys = [] {
    std::vector<KeyInfo> out;
    for (const Entry& e : entries()) out.push_back(e.info);
    return out;
  }();
  return keys;
}

const KeyInfo* find_key(std::string_view dotted) {
  for (const KeyInfo& k : realisation_keys())
    if (k.key == dotted) return &k;
  return nullptr;
}

void set_key(RealisationSpec& spec, const std::string& key, const std::string& text, const std::string& source) {
  const Entry& e = entry(key, text, source);
  for (char ch : text)
    if (static_cast<unsigned char>(ch) < 0x20 && ch != ' ' && ch != '\t')
      throw InputError(source, key, text, "contains a control character");
  const Value v = parse_value(e.info, text, source);
  if (e.info.kind == ValueKind::integer) check_range(e, v, trim(text), source);
  e.set(spec, v);
}

void set_number(RealisationSpec& spec, const std::string& key, double value_in_si, const std::string& source) {
  const Entry& e = entry(key, format_number(value_in_si), source);
  if (!std::isfinite(value_in_si)) throw InputError(source, key, format_number(value_in_si), "must be finite");
  if (!is_normal_or_zero(value_in_si))
    throw InputError(source, key, format_number(value_in_si), "below the smallest normal double (about 2.2e-308)");
  if (e.info.kind == ValueKind::number) {
    check_magnitude(e.info, value_in_si, format_number(value_in_si), source);
    e.set(spec, value_in_si);
  } else if (e.info.kind == ValueKind::integer) {
    if (value_in_si != std::floor(value_in_si))
      throw InputError(source, key, format_number(value_in_si), "expected an integer");
    // Compared as doubles first: the conversion is undefined outside the 64-bit ranges.
    constexpr double two_63 = 9223372036854775808.0, two_64 = 18446744073709551616.0;
    if (!(value_in_si >= -two_63 && value_in_si < two_64)) {
      const Value beyond = value_in_si < 0 ? Value(std::numeric_limits<long long>::min())
                                           : Value(std::numeric_limits<unsigned long long>::max());
      check_range(e, beyond, format_number(value_in_si), source);
      throw InputError(source, key, format_number(value_in_si), "outside the 64-bit integer range");
    }
    const Value i = value_in_si >= two_63 ? Value(static_cast<unsigned long long>(value_in_si))
                                          : Value(static_cast<long long>(value_in_si));
    check_range(e, i, format_number(value_in_si), source);
    e.set(spec, i);
  } else {
    throw InputError(source, key, format_number(value_in_si), "is not a numeric key");
  }
}

std::string get_key(const RealisationSpec& spec, const std::string& key) {
  const Entry& e = entry(key, "", "");
  Value v = e.get(spec);
  if (auto d = std::get_if<double>(&v)) return format_number(*d);
  if (auto i = std::get_if<long long>(&v)) return std::to_string(*i);
  if (auto u = std::get_if<unsigned long long>(&v)) return std::to_string(*u);
  if (auto b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (auto s = std::get_if<std::string>(&v)) return *s;
  std::string text = "[";
  for (double x : std::get<std::vector<double>>(v)) text += (text.size() > 1 ? ", " : "") + format_number(x);
  return text + "]";
}

void apply_toml(RealisationSpec& spec, const toml::table& document, const std::string& file,
                const std::vector<std::string>& reserved_tables) {
  toml::table rest;
  for (const auto& [name, node] : document) {
    bool reserved = false;
    for (const auto& r : reserved_tables) reserved |= name.str() == r;
    if (reserved) continue;
    if (!node.is_table())
      throw InputError(location(file, node), std::string(name.str()), "", "expected a table such as [loading]");
  }
  for (const auto& [name, node] : document) {
    bool reserved = false;
    for (const auto& r : reserved_tables) reserved |= name.str() == r;
    if (reserved) continue;
    const std::string key(name.str());
    bool known = false;
    for (const Entry& e : entries()) known |= e.info.key.rfind(key + ".", 0) == 0;
    if (!known) throw InputError(location(file, node), key, "", "unknown table");
    apply_table(spec, *node.as_table(), key, file);
  }
}

void apply_override(RealisationSpec& spec, const std::string& assignment) {
  auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("--set", assignment, "", "expected key=value, e.g. loading.ramp_time=10us");
  set_key(spec, trim(assignment.substr(0, eq)), assignment.substr(eq + 1), "--set");
}

RealisationSpec load_realisation_spec(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  RealisationSpec spec;
  std::string source = "defaults";
  if (!file.empty()) {
    source = file.string();
    toml::table document;
    try {
      document = toml::parse_file(file.string());
    } catch (const toml::parse_error& e) {
      std::string where = source;
      if (e.source().begin.line) where += ":" + std::to_string(e.source().begin.line);
      throw InputError(where, "(syntax)", "", std::string(e.description()));
    }
    apply_toml(spec, document, source);
  }
  for (const auto& o : overrides) apply_override(spec, o);
  validate(spec, overrides.empty() ? source : file.empty() ? std::string("--set") : source + " with --set");
  return spec;
}

void validate(const RealisationSpec& s, const std::string& source) {
  try {
    mesh::validate(s.geometry, s.mesh);
  } catch (const InputError& e) {
    throw InputError(source, e.key(), e.value(), e.problem());
  }
  auto positive = [&](const char* key, double v) {
    if (!(v > 0)) refuse(source, key, v, "must be positive");
  };
  auto non_negative = [&](const char* key, double v) {
    if (!(v >= 0)) refuse(source, key, v, "must not be negative");
  };
  positive("material.youngs_modulus", s.material.youngs_modulus);
  positive("material.density", s.material.density);
  if (!(s.material.poisson_ratio > -1 && s.material.poisson_ratio < 0.5))
    refuse(source, "material.poisson_ratio", s.material.poisson_ratio, "must be in (-1, 0.5)");
  // Derived sizes, bounded before anything is allocated (docs/campaigns.md, "Limits").
  const double c_d = s.material.dilatational_speed();
  if (!(c_d > 0 && c_d <= largest_magnitude(Dimension::speed)))
    refuse(source, "material.youngs_modulus", s.material.youngs_modulus,
           "gives a wave speed c_d = " + format_number(c_d) + " m/s with material.density = " +
               format_number(s.material.density) + " (must be positive and at most 1e8 m/s)");
  non_negative("in_situ.sigma_h", s.in_situ.sigma_h);
  positive("in_situ.anisotropy", s.in_situ.anisotropy);
  non_negative("loading.peak_pressure", s.loading.peak_pressure);
  positive("loading.ramp_time", s.loading.ramp_time);
  try {  // the damage model's own checks (one place: the engine applies the same)
    fracture::validate(s.damage);
  } catch (const InputError& e) {
    throw InputError(source, e.key(), e.value(), e.problem());
  }
  positive("nucleation.deterministic_strength", s.nucleation.deterministic_strength);
  if (!(s.nucleation.deterministic_strength > s.damage.s_lo))
    refuse(source, "nucleation.deterministic_strength", s.nucleation.deterministic_strength, "must exceed damage.s_lo");
  positive("nucleation.weibull_modulus", s.nucleation.weibull_modulus);
  positive("nucleation.weibull_scale", s.nucleation.weibull_scale);
  non_negative("nucleation.weibull_min", s.nucleation.weibull_min);
  if (s.nucleation.model == NucleationModel::weibull && !(s.nucleation.weibull_min >= s.damage.s_lo))
    refuse(source, "nucleation.weibull_min", s.nucleation.weibull_min, "must not be below damage.s_lo");
  positive("nucleation.weibull_reference_area", s.nucleation.weibull_reference_area);
  if (!(s.nucleation.max_misalignment > 0 && s.nucleation.max_misalignment <= std::numbers::pi / 2))
    refuse(source, "nucleation.max_misalignment", s.nucleation.max_misalignment, "must be in (0, 90deg]");
  non_negative("nucleation.max_tip_speed", s.nucleation.max_tip_speed);
  if (s.numerics.order < 1 || s.numerics.order > 3)
    refuse(source, "numerics.order", s.numerics.order, "must be 1, 2 or 3");
  positive("numerics.end_time", s.numerics.end_time);
  if (!(s.numerics.causality_safety > 0 && s.numerics.causality_safety <= 1))
    refuse(source, "numerics.causality_safety", s.numerics.causality_safety, "must be in (0, 1]");
  if (s.numerics.threads < 1 || s.numerics.threads > 256)
    refuse(source, "numerics.threads", s.numerics.threads, "must be between 1 and 256");
  non_negative("numerics.wall_time_limit", s.numerics.wall_time_limit);
  if (!(s.numerics.quasi_static_gamma > 0 && s.numerics.quasi_static_gamma <= 1))
    refuse(source, "numerics.quasi_static_gamma", s.numerics.quasi_static_gamma, "must be in (0, 1]");
  non_negative("numerics.stop_after_breakdown", s.numerics.stop_after_breakdown);
  non_negative("numerics.stop_when_quiet", s.numerics.stop_when_quiet);
  if (s.numerics.quiet_jump == QuietJump::on && s.numerics.energy_audit)
    throw InputError(source, "numerics.quiet_jump", "\"on\"", "cannot be used with numerics.energy_audit = true");
  non_negative("numerics.adaptive_band", s.numerics.adaptive_band);
  if (!(s.numerics.adaptive_rate > 0 && s.numerics.adaptive_rate <= 10))
    refuse(source, "numerics.adaptive_rate", s.numerics.adaptive_rate, "must be in (0, 10]");
  positive("numerics.adaptive_interval", s.numerics.adaptive_interval);
  if (!(s.numerics.adaptive_margin > 0 && s.numerics.adaptive_margin <= 1))
    refuse(source, "numerics.adaptive_margin", s.numerics.adaptive_margin, "must be in (0, 1]");
  if (s.numerics.adaptive_mesh && s.numerics.quiet_jump != QuietJump::off)
    throw InputError(source, "numerics.adaptive_mesh", "true", "cannot be used with numerics.quiet_jump (yet)");
  if (s.numerics.adaptive_mesh && s.numerics.energy_audit)
    throw InputError(source, "numerics.adaptive_mesh", "true", "cannot be used with numerics.energy_audit = true");
  if (s.numerics.adaptive_mesh && s.numerics.end_time / s.numerics.adaptive_interval > max_flat_fronts)
    refuse(source, "numerics.adaptive_interval", s.numerics.adaptive_interval,
           "would check at more than " + format_number(max_flat_fronts) +
               " flat fronts (numerics.end_time / numerics.adaptive_interval)");
  double previous = 0;
  for (double t : s.output.snapshot_times) {
    if (!(t > previous && t < s.numerics.end_time))
      refuse(source, "output.snapshot_times", t, "snapshot times must be ascending, positive and before the end time");
    previous = t;
  }
  non_negative("output.energy_interval", s.output.energy_interval);
  if (s.output.snapshot_times.size() > max_snapshots)
    refuse(source, "output.snapshot_times", static_cast<double>(s.output.snapshot_times.size()),
           "more than " + std::to_string(max_snapshots) + " snapshot times");
  if (s.output.energy_interval > 0 && !(s.numerics.end_time / s.output.energy_interval <= max_flat_fronts))
    refuse(source, "output.energy_interval", s.output.energy_interval,
           "would sample the energy at more than " + format_number(max_flat_fronts) +
               " flat fronts (numerics.end_time / output.energy_interval)");
  // Tent layers at the wall: end_time c_d / h_min; a bound on the work per vertex.
  const double layers = s.numerics.end_time * c_d / s.mesh.h_min;
  if (!(layers <= max_tent_layers))
    refuse(source, "numerics.end_time", s.numerics.end_time,
           "the run would pitch about " + format_number(std::round(layers)) +
               " tent layers at the wall (end_time c_d / "
               "mesh.h_min; at most " +
               format_number(max_tent_layers) + ")");
  positive("metrics.activation_length", s.activation_length);
  non_negative("metrics.process_zone_length", s.process_zone_length);
}

std::string to_toml(const RealisationSpec& spec) {
  std::string out, table;
  for (const Entry& e : entries()) {
    const std::string& key = e.info.key;
    const std::string t = key.substr(0, key.find('.'));
    const std::string name = key.substr(key.find('.') + 1);
    if (t != table) {
      out += (out.empty() ? "[" : "\n[") + t + "]\n";
      table = t;
    }
    std::string value = get_key(spec, key);
    // TOML integers are signed 64-bit: a seed above 2^63 - 1 is written as a string (read back as text).
    if (e.info.kind == ValueKind::choice || std::holds_alternative<unsigned long long>(e.get(spec)))
      value = "\"" + value + "\"";
    out += name + " = " + value + "\n";
  }
  return out;
}

}  // namespace sdgfrac::spec
