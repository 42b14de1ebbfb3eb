#include "sdgfrac/campaign/design.hpp"

#include <charconv>
#include <cmath>
#include <regex>
#include <stdexcept>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/spec/realisation_spec_io.hpp"

namespace sdgfrac::campaign {

namespace {

std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    if (static_cast<unsigned char>(ch) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", ch);
      out += buf;
      continue;
    }
    out += ch;
  }
  return out + "\"";
}

}  // namespace

std::vector<DesignPoint> design_points(const CampaignSpec& spec) {
  const std::int64_t count = spec.design_point_count();
  // parse_campaign_spec refused bigger campaigns; a spec built otherwise is a program error.
  if (count > max_realisations) throw std::length_error("design_points: too many design points");
  const int n = static_cast<int>(count);
  std::vector<DesignPoint> points;
  points.reserve(static_cast<std::size_t>(n));
  for (int id = 0; id < n; ++id) {
    DesignPoint p;
    p.id = id;
    // Mixed-radix digits of id over the axes (a linked group is one axis), the last fastest.
    std::vector<int> digit(spec.grid.size());
    const auto axes = spec.axes();
    int rest = id;
    for (std::size_t a = axes.size(); a-- > 0;) {
      for (std::size_t f = axes[a].first; f < axes[a].first + axes[a].count; ++f) digit[f] = rest % axes[a].levels;
      rest /= axes[a].levels;
    }
    for (std::size_t f = 0; f < spec.grid.size(); ++f) {
      const auto& level = spec.grid[f].levels[digit[f]];
      p.factors.emplace_back(spec.grid[f].key, level);
      p.label += (p.label.empty() ? "" : " ") + spec.grid[f].key + "=" + level.text;
    }
    if (p.label.empty()) p.label = "fixed";
    points.push_back(std::move(p));
  }
  return points;
}

std::int64_t realisation_id(const CampaignSpec& spec, int design_point, int realisation_index) {
  return std::int64_t(design_point) * spec.realisations_per_point + realisation_index + 1;
}

RealisationPlan plan_realisation(const CampaignSpec& spec, const DesignPoint& point, int realisation_index) {
  RealisationPlan plan;
  plan.id = realisation_id(spec, point.id, realisation_index);
  plan.design_point_id = point.id;
  plan.realisation_index = realisation_index;
  plan.spec = spec.fixed;
  for (const auto& [key, level] : point.factors) spec::set_key(plan.spec, key, level.text, level.source);
  plan.seeds = realisation_seeds(spec.master_seed, point.id, realisation_index, spec.perturb_mesh);
  for (const auto& s : spec.samples) {
    // One uniform per parameter from the realisation's "sample" stream and the
    // parameter's name: adding a parameter does not change the others' draws.
    const double u = unit_interval(derive_substream(plan.seeds.sample, s.key));
    const double value = quantile(s.distribution, u);
    spec::set_number(plan.spec, s.key, value, s.source);
    plan.sampled.emplace_back(s.key, value);
  }
  plan.spec.seeds.strength = plan.seeds.strength;
  plan.spec.seeds.mesh = plan.seeds.mesh;  // the engine's mesh seed (run_realisation passes it to the mesher)
  if (spec.wall_time_limit > 0) plan.spec.numerics.wall_time_limit = spec.wall_time_limit;
  plan.spec.output.fields = spec.bulk == BulkPolicy::fields;  // the store's bulk policy decides (docs/campaigns.md)
  return plan;
}

void validate_all_realisations(const CampaignSpec& spec) {
  const auto points = design_points(spec);
  for (const auto& p : points) {
    const std::string where = spec.source + " (design point " + std::to_string(p.id) + ": " + p.label + ")";
    if (spec.samples.empty()) {
      spec::validate(plan_realisation(spec, p, 0).spec, where);
      continue;
    }
    for (int r = 0; r < spec.realisations_per_point; ++r) {
      const auto plan = plan_realisation(spec, p, r);
      try {
        spec::validate(plan.spec, where);
      } catch (const InputError& e) {
        for (std::size_t k = 0; k < spec.samples.size(); ++k)
          if (spec.samples[k].key == e.key())
            throw InputError(spec.samples[k].source + " (realisation " + std::to_string(plan.id) + ", " + p.label + ")",
                             "sample." + e.key(), e.value(),
                             e.problem() + "; the distribution " + describe(spec.samples[k].distribution) +
                                 " reaches impossible values");
        throw;
      }
    }
  }
}

std::string parameters_json(const DesignPoint& point, const RealisationPlan& plan) {
  std::string out = "{";
  auto add = [&](const std::string& key, const std::string& value) {
    out += (out.size() > 1 ? ", " : "") + json_string(key) + ": " + value;
  };
  for (const auto& [key, level] : point.factors)
    add(key, level.value ? json_number(*level.value) : json_string(level.text));
  for (const auto& [key, value] : plan.sampled) add(key, json_number(value));
  return out + "}";
}

std::string seeds_json(const RealisationSeeds& seeds) {
  std::string out = "{";
  for (const auto& [name, value] : seeds.named())
    out += (out.size() > 1 ? ", " : "") + json_string(name) + ": \"" + std::to_string(value) + "\"";
  return out + "}";
}

RealisationSeeds parse_seeds_json(const std::string& json) {
  RealisationSeeds s;
  static const std::regex entry("\"([a-z_]+)\"\\s*:\\s*\"([0-9]+)\"");
  int found = 0;
  for (std::sregex_iterator it(json.begin(), json.end(), entry), end; it != end; ++it) {
    const std::string name = (*it)[1], digits = (*it)[2];
    std::uint64_t v = 0;
    auto res = std::from_chars(digits.data(), digits.data() + digits.size(), v);
    if (res.ec != std::errc()) throw std::runtime_error("seeds_json: bad number for " + name);
    if (name == "strength")
      s.strength = v, ++found;
    else if (name == "mesh")
      s.mesh = v, ++found;
    else if (name == "sample")
      s.sample = v, ++found;
  }
  if (found != 3) throw std::runtime_error("seeds_json: expected strength, mesh and sample in " + json);
  return s;
}

}  // namespace sdgfrac::campaign
