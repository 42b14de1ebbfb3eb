// Parsing of campaign files: the fixed realisation spec goes through the
// realisation schema (spec::apply_toml); this file handles the reserved
// tables [campaign], [grid], [sample.*] and [store].
#include "sdgfrac/campaign/campaign_spec.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "sdgfrac/campaign/design.hpp"
#include "sdgfrac/campaign/seeds.hpp"
#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/common/units.hpp"
#include "sdgfrac/spec/realisation_spec_io.hpp"

namespace sdgfrac::campaign {

namespace {

std::string at(const std::string& file, const toml::source_region& r) {
  return r.begin.line ? file + ":" + std::to_string(r.begin.line) : file;
}

std::string shortest(double x) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

/// A TOML value as the text a user wrote (for messages and set_key).
std::string value_text(const toml::node& node) {
  if (auto s = node.as_string()) return s->get();
  if (auto i = node.as_integer()) return std::to_string(i->get());
  if (auto f = node.as_floating_point()) return shortest(f->get());
  if (auto b = node.as_boolean()) return b->get() ? "true" : "false";
  if (auto a = node.as_array()) {
    std::string t = "[";
    for (std::size_t k = 0; k < a->size(); ++k) t += (k ? ", " : "") + value_text(*a->get(k));
    return t + "]";
  }
  if (auto t = node.as_table()) {
    std::ostringstream s;
    s << *t;
    return s.str();
  }
  return "?";
}

const char* type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::array: return "an array";
    case toml::node_type::table: return "a table";
    default: return "a date/time";
  }
}

[[noreturn]] void refuse(const std::string& file, const toml::node& node, const std::string& key,
                         const std::string& problem) {
  throw InputError(at(file, node.source()), key, value_text(node), problem);
}

std::int64_t integer_value(const std::string& file, const toml::node& node, const std::string& key, std::int64_t min) {
  auto i = node.as_integer();
  if (!i) refuse(file, node, key, std::string("expected an integer, got ") + type_name(node));
  if (i->get() < min) refuse(file, node, key, "must be >= " + std::to_string(min));
  return i->get();
}

/// A number with an optional unit: 1e-5, "10us". SI result.
double quantity_value(const std::string& file, const toml::node& node, const std::string& key, Dimension d) {
  if (auto f = node.as_floating_point()) {
    if (!std::isfinite(f->get())) refuse(file, node, key, "must be finite");
    if (!is_normal_or_zero(f->get())) refuse(file, node, key, "below the smallest normal double (about 2.2e-308)");
    return f->get();
  }
  if (auto i = node.as_integer()) return static_cast<double>(i->get());
  if (auto s = node.as_string()) {
    if (auto v = parse_quantity(s->get(), d)) return *v;
    refuse(file, node, key,
           std::string("not a ") + dimension_name(d) + " (" + quantity_problem(s->get(), d) +
               "; accepted units: " + accepted_units(d) + ")");
  }
  refuse(file, node, key, std::string("expected a number or a quantity with units, got ") + type_name(node));
}

const toml::table& table_of(const std::string& file, const toml::node& node, const std::string& key) {
  auto t = node.as_table();
  if (!t) refuse(file, node, key, std::string("expected a table, got ") + type_name(node));
  return *t;
}

void refuse_unknown(const std::string& file, const toml::table& table, const std::string& prefix,
                    const std::vector<std::string>& known) {
  for (auto&& [k, v] : table) {
    const std::string name(k.str());
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      std::string list;
      for (const auto& n : known) list += (list.empty() ? "" : ", ") + n;
      throw InputError(at(file, k.source()), prefix + name, value_text(v),
                       "unknown key (expected one of: " + list + ")");
    }
  }
}

bool before(const toml::source_region& a, const toml::source_region& b) {
  return std::pair(a.begin.line, a.begin.column) < std::pair(b.begin.line, b.begin.column);
}

struct Entry {
  std::string key;
  const toml::node* node;
  toml::source_region where;  // of the key
};

/// A key written twice ("a.b" quoted and a.b dotted, or [sample."a.b"] and
/// [sample.a.b]) is refused, naming both lines: TOML sees two different keys.
void refuse_repeated(const std::string& file, const std::vector<Entry>& entries, const std::string& prefix) {
  for (std::size_t i = 0; i < entries.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (entries[i].key == entries[j].key)
        throw InputError(at(file, entries[i].where), prefix + entries[i].key,
                         entries[i].node->is_table() ? std::string() : value_text(*entries[i].node),
                         "written twice (also at " + at(file, entries[j].where) + "); give it once");
}

/// [grid] with quoted ("loading.ramp_time" = [...]) or dotted (loading.ramp_time = [...]) keys.
void collect_grid(const toml::table& t, const std::string& prefix, std::vector<Entry>& out) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    if (auto sub = v.as_table())
      collect_grid(*sub, key + ".", out);
    else
      out.push_back({key, &v, k.source()});
  }
}

/// [sample."a.b"] or [sample.a.b]: a table holding `distribution` is one parameter.
void collect_samples(const std::string& file, const toml::table& t, const std::string& prefix,
                     std::vector<Entry>& out) {
  for (auto&& [k, v] : t) {
    const std::string key = prefix + std::string(k.str());
    auto sub = v.as_table();
    if (!sub) refuse(file, v, "sample." + key, "expected a table [sample.\"" + key + "\"] with a distribution");
    if (sub->contains("distribution"))
      out.push_back({key, &v, k.source()});
    else
      collect_samples(file, *sub, key + ".", out);
  }
}

Distribution parse_distribution(const std::string& file, const std::string& key, const toml::table& t,
                                const spec::KeyInfo& info) {
  const std::string p = "sample." + key + ".";
  const toml::node& dn = *t.get("distribution");
  auto ds = dn.as_string();
  if (!ds) refuse(file, dn, p + "distribution", "expected a string");
  Distribution d;
  const std::string name = ds->get();
  std::vector<std::string> params;
  if (name == "uniform")
    d.kind = DistributionKind::uniform, params = {"low", "high"};
  else if (name == "log_uniform")
    d.kind = DistributionKind::log_uniform, params = {"low", "high"};
  else if (name == "normal")
    d.kind = DistributionKind::normal, params = {"mean", "std_dev"};
  else if (name == "truncated_normal")
    d.kind = DistributionKind::truncated_normal, params = {"mean", "std_dev", "low", "high"};
  else if (name == "weibull")
    d.kind = DistributionKind::weibull, params = {"shape", "scale", "location"};
  else
    refuse(file, dn, p + "distribution",
           "unknown distribution (expected uniform, log_uniform, normal, truncated_normal or weibull)");
  std::vector<std::string> known = params;
  known.insert(known.begin(), "distribution");
  refuse_unknown(file, t, p, known);
  for (const auto& name_ : params) {
    const toml::node* n = t.get(name_);
    if (!n) {
      if (name_ == "location") continue;  // weibull location defaults to 0
      throw InputError(at(file, t.source()), p + name_, "",
                       std::string("missing parameter of the ") + name + " distribution");
    }
    // The Weibull shape (modulus) is dimensionless; every other parameter has the key's dimension.
    const Dimension dim = name_ == "shape" ? Dimension::dimensionless : info.dimension;
    const double v = quantity_value(file, *n, p + name_, dim);
    if (name_ == "low")
      d.low = v;
    else if (name_ == "high")
      d.high = v;
    else if (name_ == "mean")
      d.mean = v;
    else if (name_ == "std_dev")
      d.std_dev = v;
    else if (name_ == "shape")
      d.shape = v;
    else if (name_ == "scale")
      d.scale = v;
    else if (name_ == "location")
      d.location = v;
  }
  try {
    check_distribution(d);
  } catch (const std::invalid_argument& e) {
    throw InputError(at(file, t.source()), "sample." + key, describe(d), e.what());
  }
  return d;
}

/// The stop rule's keys of [campaign] (docs/campaigns.md, "Stopping at a target precision").
void parse_precision_target(const std::string& file, const toml::table& t, CampaignSpec& c) {
  PrecisionTarget& p = c.target;
  if (auto h = t.get("target_half_width")) {
    p.half_width = quantity_value(file, *h, "campaign.target_half_width", Dimension::dimensionless);
    if (!(p.half_width > 0 && p.half_width < 0.5))
      refuse(file, *h, "campaign.target_half_width", "must be in (0, 0.5)");
  }
  if (auto h = t.get("target_length_half_width")) {
    p.length_half_width = quantity_value(file, *h, "campaign.target_length_half_width", Dimension::length);
    if (!(p.length_half_width > 0) || !std::isfinite(p.length_half_width))
      refuse(file, *h, "campaign.target_length_half_width", "must be a positive length");
  }
  for (const char* key : {"min_realisations", "check_every"}) {
    const toml::node* n = t.get(key);
    if (!n) continue;
    const std::string name = std::string("campaign.") + key;
    if (!p.active()) refuse(file, *n, name, "needs target_half_width or target_length_half_width");
    const auto v = integer_value(file, *n, name, key == std::string("check_every") ? 1 : 2);
    if (v > c.realisations_per_point)
      refuse(file, *n, name,
             "must be at most realisations_per_point (" + std::to_string(c.realisations_per_point) + ")");
    (key == std::string("check_every") ? p.check_every : p.min_realisations) = static_cast<int>(v);
  }
  if (p.active()) p.min_realisations = std::min(p.min_realisations, c.realisations_per_point);
}

void parse_campaign_table(const std::string& file, const toml::table& t, CampaignSpec& c) {
  refuse_unknown(file, t, "campaign.",
                 {"name", "master_seed", "realisations_per_point", "workers", "wall_time_limit", "perturb_mesh",
                  "target_half_width", "target_length_half_width", "min_realisations", "check_every"});
  if (auto n = t.get("name")) {
    auto s = n->as_string();
    if (!s || s->get().empty()) refuse(file, *n, "campaign.name", "expected a non-empty string");
    c.name = s->get();
  }
  const toml::node* seed = t.get("master_seed");
  if (!seed) throw InputError(at(file, t.source()), "campaign.master_seed", "", "missing (an integer >= 0)");
  c.master_seed = static_cast<std::uint64_t>(integer_value(file, *seed, "campaign.master_seed", 0));
  const toml::node* r = t.get("realisations_per_point");
  if (!r) throw InputError(at(file, t.source()), "campaign.realisations_per_point", "", "missing (an integer >= 1)");
  const auto rv = integer_value(file, *r, "campaign.realisations_per_point", 1);
  if (rv > max_realisations)
    refuse(file, *r, "campaign.realisations_per_point", "at most " + std::to_string(max_realisations));
  c.realisations_per_point = static_cast<int>(rv);
  if (auto w = t.get("workers")) {
    const auto wv = integer_value(file, *w, "campaign.workers", 0);
    if (wv > 100000) refuse(file, *w, "campaign.workers", "too large");
    c.workers = static_cast<int>(wv);
  }
  if (auto w = t.get("wall_time_limit")) {
    c.wall_time_limit = quantity_value(file, *w, "campaign.wall_time_limit", Dimension::time);
    if (!(c.wall_time_limit > 0) || !std::isfinite(c.wall_time_limit))
      refuse(file, *w, "campaign.wall_time_limit", "must be a positive time");
  }
  if (auto p = t.get("perturb_mesh")) {
    auto b = p->as_boolean();
    if (!b) refuse(file, *p, "campaign.perturb_mesh", std::string("expected a boolean, got ") + type_name(*p));
    c.perturb_mesh = b->get();
  }
  parse_precision_target(file, t, c);
}

void parse_store_table(const std::string& file, const toml::table& t, CampaignSpec& c) {
  refuse_unknown(file, t, "store.", {"bulk"});
  if (auto b = t.get("bulk")) {
    auto s = b->as_string();
    const std::string v = s ? s->get() : "";
    if (v == "none")
      c.bulk = BulkPolicy::none;
    else if (v == "cracks")
      c.bulk = BulkPolicy::cracks;
    else if (v == "fields")
      c.bulk = BulkPolicy::fields;
    else
      refuse(file, *b, "store.bulk", "expected \"none\", \"cracks\" or \"fields\"");
  }
}

/// One factor of [grid] (prefix "grid.") or one key of a linked group
/// (prefix "linked.NAME.", where levels may repeat: the group's columns must differ).
GridFactor parse_factor(const std::string& file, const Entry& e, const std::string& prefix, const CampaignSpec& c) {
  const std::string gk = prefix + e.key;
  const bool linked = prefix != "grid.";
  const spec::KeyInfo* info = spec::find_key(e.key);
  if (!info) throw InputError(at(file, e.where), gk, value_text(*e.node), "unknown realisation key");
  if (e.key.rfind("seeds.", 0) == 0)
    throw InputError(at(file, e.where), gk, value_text(*e.node),
                     "a campaign derives the seeds from campaign.master_seed; seed keys cannot be grid factors");
  auto arr = e.node->as_array();
  if (!arr) refuse(file, *e.node, gk, std::string("expected an array of levels, got ") + type_name(*e.node));
  if (arr->empty()) refuse(file, *e.node, gk, "empty grid: give at least one level");
  GridFactor f;
  f.key = e.key;
  // Levels are compared by the value they set ("10us" and 1e-5 are one level).
  std::map<std::string, std::string> seen;  // canonical value -> level as written
  for (const auto& level : *arr) {
    FactorLevel l;
    l.text = value_text(level);
    l.source = at(file, level.source().begin.line ? level.source() : e.node->source());
    // The realisation schema checks the level (kind, units, choices).
    RealisationSpec probe = c.fixed;
    spec::set_key(probe, e.key, l.text, l.source);
    const std::string canonical = spec::get_key(probe, e.key);
    if (auto [it, fresh] = seen.emplace(canonical, l.text); !fresh && !linked)
      throw InputError(
          l.source, gk, l.text,
          it->second == l.text ? "level given twice" : "level given twice (equal to '" + it->second + "')");
    if (info->kind == spec::ValueKind::number || info->kind == spec::ValueKind::integer)
      l.value = std::strtod(canonical.c_str(), nullptr);
    else if (info->kind == spec::ValueKind::boolean)
      l.value = canonical == "true" ? 1.0 : 0.0;
    try {
      spec::validate(probe, l.source);
    } catch (const InputError& err) {
      // Name the level when the level itself is what the check refuses.
      if (err.key() == e.key) throw InputError(l.source, gk, l.text, err.problem());
      throw;
    }
    f.levels.push_back(std::move(l));
  }
  return f;
}

/// An axis of the factorial before ordering: its position in the file and its factors.
struct PendingAxis {
  toml::source_region where;
  std::vector<GridFactor> factors;
};

void parse_grid_table(const std::string& file, const toml::table& t, const CampaignSpec& c,
                      std::vector<PendingAxis>& axes) {
  std::vector<Entry> entries;
  collect_grid(t, "", entries);
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return before(a.where, b.where); });
  refuse_repeated(file, entries, "grid.");
  for (const auto& e : entries) axes.push_back({e.where, {parse_factor(file, e, "grid.", c)}});
}

/// [linked.NAME]: keys with level arrays of one length, varying together.
void parse_linked_tables(const std::string& file, const toml::table& t, const CampaignSpec& c,
                         std::vector<PendingAxis>& axes) {
  for (auto&& [name, node] : t) {
    const std::string group(name.str());
    auto table = node.as_table();
    if (!table)
      refuse(file, node, "linked." + group, "expected a table [linked." + group + "] of keys with level arrays");
    std::vector<Entry> entries;
    collect_grid(*table, "", entries);
    if (entries.empty()) refuse(file, node, "linked." + group, "empty group: give at least one key");
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return before(a.where, b.where); });
    refuse_repeated(file, entries, "linked." + group + ".");
    PendingAxis axis{entries.front().where, {}};
    for (const auto& e : entries) {
      GridFactor f = parse_factor(file, e, "linked." + group + ".", c);
      f.linked = group;
      const auto& first = axis.factors.empty() ? f : axis.factors.front();
      if (f.levels.size() != first.levels.size())
        throw InputError(at(file, e.where), "linked." + group + "." + e.key, value_text(*e.node),
                         std::to_string(f.levels.size()) + " levels, but linked." + group + "." + first.key + " has " +
                             std::to_string(first.levels.size()) + " (linked keys take one level per column)");
      axis.factors.push_back(std::move(f));
    }
    std::set<std::string> columns;
    for (std::size_t k = 0; k < axis.factors.front().levels.size(); ++k) {
      std::string column;
      for (const auto& f : axis.factors) column += (column.empty() ? "" : " ") + f.key + "=" + f.levels[k].text;
      if (!columns.insert(column).second)
        throw InputError(axis.factors.front().levels[k].source, "linked." + group, column, "column given twice");
    }
    axes.push_back(std::move(axis));
  }
}

/// The grid and linked axes in the order written; a key in two of them is refused.
void order_axes(const std::string& file, std::vector<PendingAxis> axes, CampaignSpec& c) {
  std::sort(axes.begin(), axes.end(),
            [](const PendingAxis& a, const PendingAxis& b) { return before(a.where, b.where); });
  std::set<std::string> keys;
  for (auto& axis : axes)
    for (auto& f : axis.factors) {
      if (!keys.insert(f.key).second)
        throw InputError(f.levels.front().source, (f.linked.empty() ? "grid." : "linked." + f.linked + ".") + f.key, "",
                         "is a factor twice (in [grid] and [linked.*], or in two groups); give it one role");
      c.grid.push_back(std::move(f));
    }
  (void)file;
}

void parse_sample_tables(const std::string& file, const toml::table& t, CampaignSpec& c) {
  std::vector<Entry> entries;
  collect_samples(file, t, "", entries);
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return before(a.where, b.where); });
  refuse_repeated(file, entries, "sample.");
  for (const auto& e : entries) {
    const spec::KeyInfo* info = spec::find_key(e.key);
    if (!info) throw InputError(at(file, e.where), "sample." + e.key, "", "unknown realisation key");
    if (e.key.rfind("seeds.", 0) == 0)
      throw InputError(at(file, e.where), "sample." + e.key, "",
                       "a campaign derives the seeds from campaign.master_seed; seed keys cannot be sampled");
    if (info->kind != spec::ValueKind::number)
      throw InputError(at(file, e.where), "sample." + e.key, "", "only number keys can be sampled");
    for (const auto& g : c.grid)
      if (g.key == e.key)
        throw InputError(at(file, e.where), "sample." + e.key, "", "is also a grid or linked factor; give it one role");
    c.samples.push_back({e.key, parse_distribution(file, e.key, *e.node->as_table(), *info), at(file, e.where)});
  }
}

/// Re-throws a check of the fixed spec with the line of the offending key.
[[noreturn]] void rethrow_with_line(const InputError& e, const toml::table& doc, const std::string& file) {
  if (auto n = doc.at_path(e.key()).node())
    throw InputError(at(file, n->source()), e.key(), value_text(*n), e.problem());
  throw;
}

}  // namespace

const std::vector<std::string>& reserved_tables() {
  static const std::vector<std::string> names{"campaign", "grid", "linked", "sample", "store"};
  return names;
}

const char* bulk_policy_name(BulkPolicy p) {
  switch (p) {
    case BulkPolicy::none: return "none";
    case BulkPolicy::cracks: return "cracks";
    case BulkPolicy::fields: return "fields";
  }
  return "?";
}

namespace {
std::int64_t saturating_product(std::int64_t a, std::int64_t b) {
  std::int64_t p = 0;
  return __builtin_mul_overflow(a, b, &p) ? std::numeric_limits<std::int64_t>::max() : p;
}
}  // namespace

std::vector<CampaignSpec::Axis> CampaignSpec::axes() const {
  std::vector<Axis> out;
  for (std::size_t f = 0; f < grid.size(); ++f) {
    if (!grid[f].linked.empty() && f > 0 && grid[f - 1].linked == grid[f].linked) {
      ++out.back().count;
      continue;
    }
    out.push_back({f, 1, static_cast<int>(grid[f].levels.size())});
  }
  return out;
}

std::int64_t CampaignSpec::design_point_count() const {
  std::int64_t n = 1;
  for (const auto& a : axes()) n = saturating_product(n, a.levels);
  return n;
}

std::int64_t CampaignSpec::realisation_count() const {
  return saturating_product(design_point_count(), realisations_per_point);
}

CampaignSpec parse_campaign_spec(const std::string& text, const std::string& source) {
  toml::table doc;
  try {
    doc = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw InputError(at(source, e.source()), "toml", "", std::string(e.description()));
  }
  CampaignSpec c;
  c.source = source;
  c.text = text;
  c.name = std::filesystem::path(source).stem().string();
  if (auto s = doc.get("seeds"))
    throw InputError(at(source, s->source()), "seeds", "",
                     "a campaign derives the seeds from campaign.master_seed; remove [seeds]");
  spec::apply_toml(c.fixed, doc, source, reserved_tables());
  try {
    spec::validate(c.fixed, source);
  } catch (const InputError& e) {
    rethrow_with_line(e, doc, source);
  }
  const toml::node* ct = doc.get("campaign");
  if (!ct) throw InputError(source, "campaign", "", "missing [campaign] table (master_seed, realisations_per_point)");
  parse_campaign_table(source, table_of(source, *ct, "campaign"), c);
  if (auto st = doc.get("store")) parse_store_table(source, table_of(source, *st, "store"), c);
  {
    std::vector<PendingAxis> axes;
    if (auto gt = doc.get("grid")) parse_grid_table(source, table_of(source, *gt, "grid"), c, axes);
    if (auto lt = doc.get("linked")) parse_linked_tables(source, table_of(source, *lt, "linked"), c, axes);
    order_axes(source, std::move(axes), c);
  }
  if (auto sa = doc.get("sample")) parse_sample_tables(source, table_of(source, *sa, "sample"), c);
  if (c.realisation_count() > max_realisations) {
    auto count = [](std::int64_t n) {
      return n == std::numeric_limits<std::int64_t>::max() ? std::string("more than 9.2e18") : std::to_string(n);
    };
    throw InputError(source, "campaign.realisations_per_point", std::to_string(c.realisations_per_point),
                     count(c.design_point_count()) +
                         " design points x realisations_per_point = " + count(c.realisation_count()) +
                         " realisations; at most " + std::to_string(max_realisations) + " (docs/campaigns.md, Limits)");
  }
  c.hash = digest(canonical_text(c));
  validate_all_realisations(c);
  return c;
}

CampaignSpec load_campaign_spec(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "campaign spec", "", "cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  return parse_campaign_spec(s.str(), file.string());
}

std::string canonical_text(const CampaignSpec& c) {
  std::ostringstream s;
  s << "# fixed\n" << spec::to_toml(c.fixed);
  s << "[campaign]\nmaster_seed = " << c.master_seed << "\nrealisations_per_point = " << c.realisations_per_point
    << "\nwall_time_limit = " << shortest(c.wall_time_limit)
    << "\nperturb_mesh = " << (c.perturb_mesh ? "true" : "false") << "\n";
  s << "[store]\nbulk = " << bulk_policy_name(c.bulk) << "\n[grid]\n";
  for (const auto& f : c.grid) {
    if (!f.linked.empty()) s << "linked." << f.linked << ": ";
    s << f.key << " =";
    for (const auto& l : f.levels) s << " " << l.text;
    s << "\n";
  }
  s << "[sample]\n";
  for (const auto& p : c.samples) s << p.key << " = " << describe(p.distribution) << "\n";
  return s.str();
}

std::string digest(std::string_view text) {
  std::uint64_t a = fnv1a64(text);
  std::uint64_t b = 0x243f6a8885a308d3ULL;
  for (unsigned char ch : text) b = splitmix64(b ^ ch);
  b = splitmix64(b ^ text.size());
  char buf[40];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return buf;
}

}  // namespace sdgfrac::campaign
