// Statistics tables of a campaign report from a store snapshot.
#include "sdgfrac/analysis/campaign_tables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <span>
#include <sstream>
#include <stdexcept>

namespace sdgfrac::analysis {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string join_ids(const std::vector<std::int64_t>& ids, std::size_t limit = 12) {
  std::ostringstream out;
  for (std::size_t i = 0; i < ids.size() && i < limit; ++i) out << (i ? ", " : "") << ids[i];
  if (ids.size() > limit) out << ", ... (" << ids.size() << " in all)";
  return out.str();
}

// The active-perforation count K of a finished realisation: the metric, or
// (when the metric is NULL / absent) the number of active perforation rows.
double active_count(const RealisationRecord& r, int perforations) {
  const double k = r.metric("active_perforations");
  if (!std::isnan(k)) return k;
  if (static_cast<int>(r.perforations.size()) == perforations && perforations > 0) {
    int active = 0;
    for (const auto& p : r.perforations) active += p.active ? 1 : 0;
    return active;
  }
  return nan;
}

int perforation_count(const StoreSnapshot& store, int fallback) {
  int count = 0;
  bool any = false;
  for (const auto& r : store.realisations) {
    for (const auto& p : r.perforations) {
      count = std::max(count, p.perforation + 1);
      any = true;
    }
  }
  if (!any) count = fallback;
  for (const auto& r : store.realisations) {
    const double k = r.metric("active_perforations");
    if (!std::isnan(k)) count = std::max(count, static_cast<int>(k));
  }
  return count;
}

std::vector<double> metric_values(const std::vector<const RealisationRecord*>& done, const std::string& metric) {
  std::vector<double> values;
  values.reserve(done.size());
  const auto dot = metric.find('.');
  if (metric.rfind("perforation_", 0) == 0 && dot != std::string::npos) {
    const int j = std::stoi(metric.substr(12, dot - 12));
    const std::string field = metric.substr(dot + 1);
    for (const auto* r : done) {
      double v = nan;
      for (const auto& p : r->perforations)
        if (p.perforation == j)
          v = field == "fracture_length" ? p.fracture_length
              : field == "radial_reach"  ? p.radial_reach
                                         : p.activation_time;
      values.push_back(v);
    }
  } else {
    for (const auto* r : done) values.push_back(r->metric(metric));
  }
  return values;
}

Requirement proportion_requirement(const std::string& quantity, const Proportion& p, const TableOptions& o) {
  Requirement q;
  q.quantity = quantity;
  q.proportion = true;
  q.estimate = p.estimate;
  q.trials = p.trials;
  q.half_width_now = p.interval.half_width();
  q.target_half_width = o.half_width;
  // With no data yet plan for the worst case p = 1/2.
  q.required = realisations_for_proportion(p.trials > 0 ? p.estimate : 0.5, o.half_width, o.confidence);
  return q;
}

Requirement mean_requirement(const MetricSummary& m, const TableOptions& o) {
  Requirement q;
  q.quantity = "mean " + m.metric;
  q.proportion = false;
  q.estimate = m.summary.mean;
  q.trials = m.summary.count;
  q.half_width_now = m.summary.mean_interval.half_width();
  q.target_half_width = o.mean_relative_half_width * std::abs(m.summary.mean);
  if (m.summary.count >= 2 && q.target_half_width > 0.0 && !std::isnan(m.summary.standard_deviation))
    q.required = realisations_for_mean(m.summary.standard_deviation, q.target_half_width, o.confidence);
  return q;
}

std::string level_text(const DesignPointRecord& p, const std::string& factor) {
  const auto it = p.factors.find(factor);
  return it == p.factors.end() ? std::string("(none)") : it->second.text;
}

double level_value(const DesignPointRecord& p, const std::string& factor) {
  const auto it = p.factors.find(factor);
  return it == p.factors.end() ? nan : it->second.value;
}

void add_comparisons(const StoreSnapshot& store, const CampaignTables& tables, const std::string& factor,
                     std::vector<ComparisonEntry>& out) {
  // Group design points by the levels of every other factor.
  std::map<std::string, std::vector<std::size_t>> groups;
  for (std::size_t i = 0; i < store.design_points.size(); ++i) {
    std::string key;
    for (const auto& other : store.factor_names) {
      if (other == factor) continue;
      key += (key.empty() ? "" : "; ") + other + "=" + level_text(store.design_points[i], other);
    }
    groups[key.empty() ? "(all)" : key].push_back(i);
  }
  for (auto& [group, members] : groups) {
    if (members.size() < 2) continue;
    std::stable_sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) {
      const double va = level_value(store.design_points[a], factor), vb = level_value(store.design_points[b], factor);
      if (!std::isnan(va) && !std::isnan(vb) && va != vb) return va < vb;
      return level_text(store.design_points[a], factor) < level_text(store.design_points[b], factor);
    });
    for (std::size_t i : members) {
      const auto& point = tables.points[i];
      const std::string level = level_text(store.design_points[i], factor);
      const std::string& group_label = group;  // a structured binding: clang does not capture it
      const auto add = [&](const std::string& quantity, std::int64_t n, double estimate, Interval ci) {
        out.push_back({factor, group_label, quantity, level, point.id, n, estimate, ci});
      };
      for (std::size_t k = 0; k < point.active_count.size(); ++k) {
        const auto& p = point.active_count[k];
        add("P(K = " + std::to_string(k) + ")", p.trials, p.estimate, p.interval);
      }
      add("P(K >= 1)", point.any_active.trials, point.any_active.estimate, point.any_active.interval);
      for (const char* name : {"active_perforations", "crack_count", "microcracks", "branching_events",
                               "fracture_length", "radial_reach"}) {
        if (const auto* m = point.metric(name))
          add("mean " + m->metric, m->summary.count, m->summary.mean, m->summary.mean_interval);
      }
    }
  }
}

std::vector<GalleryPick> choose_gallery(const StoreSnapshot& store, const std::vector<DesignPointTable>& points,
                                        int wanted, int perforations) {
  // Per design point: finished realisations with a bulk file, the most
  // frequent K first (a typical pattern), then the others, by index.
  std::vector<std::vector<GalleryPick>> candidates(store.design_points.size());
  for (std::size_t i = 0; i < store.design_points.size(); ++i) {
    const auto& point = points[i];
    int mode = -1;
    std::int64_t best = -1;
    for (std::size_t k = 0; k < point.active_count.size(); ++k)
      if (point.active_count[k].successes > best) best = point.active_count[k].successes, mode = static_cast<int>(k);
    std::vector<GalleryPick> typical, other;
    for (const auto& r : store.realisations) {
      if (r.design_point_id != point.id || !r.done() || !r.bulk_file_exists) continue;
      const double k = active_count(r, perforations);
      GalleryPick pick{r.id, r.design_point_id, r.realisation_index, k};
      (static_cast<int>(k) == mode ? typical : other).push_back(pick);
    }
    candidates[i] = typical;
    candidates[i].insert(candidates[i].end(), other.begin(), other.end());
  }
  // Spread over the design points: round robin over an evenly spaced order.
  std::vector<std::size_t> order;
  const std::size_t d = candidates.size();
  if (d == 0 || wanted <= 0) return {};
  const std::size_t stride = std::max<std::size_t>(1, d / std::min<std::size_t>(d, static_cast<std::size_t>(wanted)));
  for (std::size_t offset = 0; offset < stride; ++offset)
    for (std::size_t i = offset; i < d; i += stride) order.push_back(i);
  std::vector<GalleryPick> gallery;
  for (std::size_t round = 0; gallery.size() < static_cast<std::size_t>(wanted); ++round) {
    bool any = false;
    for (std::size_t i : order) {
      if (round < candidates[i].size() && gallery.size() < static_cast<std::size_t>(wanted)) {
        gallery.push_back(candidates[i][round]);
        any = true;
      }
    }
    if (!any) break;
  }
  return gallery;
}

}  // namespace

const std::vector<std::string>& key_metrics() {
  static const std::vector<std::string> names{"crack_count", "microcracks", "branching_events", "fracture_length",
                                              "radial_reach"};
  return names;
}

const MetricSummary* DesignPointTable::metric(const std::string& name) const {
  for (const auto& m : metrics)
    if (m.metric == name) return &m;
  return nullptr;
}

const Requirement* DesignPointTable::binding_proportion_requirement() const {
  const Requirement* best = nullptr;
  for (const auto& q : requirements)
    if (q.proportion && (!best || q.required > best->required)) best = &q;
  return best;
}

bool perforation_along_sigma_H(int j, int perforations, double theta_0) {
  const double theta = theta_0 + 2.0 * std::numbers::pi * j / perforations;
  return std::abs(std::cos(theta)) > std::abs(std::sin(theta)) + 1e-12;  // sigma_H is along x
}

FactorRoles recognise_factors(const std::vector<std::string>& names) {
  FactorRoles roles;
  for (const auto& n : names) {
    if (roles.ramp_time.empty() && (n == "loading.ramp_time" || ends_with(n, "ramp_time"))) roles.ramp_time = n;
    if (roles.nucleation.empty() &&
        (n == "nucleation.model" || (n.find("nucleation") != std::string::npos && ends_with(n, "model"))))
      roles.nucleation = n;
    if (roles.anisotropy.empty() && (n == "in_situ.anisotropy" || ends_with(n, "anisotropy"))) roles.anisotropy = n;
  }
  return roles;
}

CampaignTables compute_tables(const StoreSnapshot& store, const TableOptions& options) {
  normal_critical_value(options.confidence);  // validates the confidence
  if (!(options.half_width > 0.0 && options.half_width < 0.5))
    throw std::invalid_argument("proportion half-width must lie in (0, 0.5)");
  if (!(options.mean_relative_half_width > 0.0)) throw std::invalid_argument("mean relative half-width must be > 0");
  if (options.gallery < 0) throw std::invalid_argument("gallery size must be >= 0");

  CampaignTables tables;
  tables.options = options;
  tables.perforations = perforation_count(store, options.default_perforations);
  tables.roles = recognise_factors(store.factor_names);
  const int P = tables.perforations;

  // Metrics to summarise: the key ones, every other store metric, then per perforation.
  for (const auto& name : key_metrics()) tables.summarised_metrics.push_back(name);
  for (const auto& name : store.metric_names)
    if (std::find(tables.summarised_metrics.begin(), tables.summarised_metrics.end(), name) ==
        tables.summarised_metrics.end())
      tables.summarised_metrics.push_back(name);
  for (int j = 0; j < P; ++j)
    for (const char* field : {"fracture_length", "radial_reach", "activation_time"})
      tables.summarised_metrics.push_back("perforation_" + std::to_string(j) + "." + field);

  std::map<std::string, std::vector<std::int64_t>> failures;  // reason -> realisation ids
  std::vector<std::int64_t> missing_bulk, unfinished, not_needed;
  std::map<std::string, std::int64_t> metric_missing;

  for (const auto& record : store.design_points) {
    DesignPointTable point;
    point.id = record.id;
    point.label = record.label;
    std::vector<const RealisationRecord*> done;
    for (const auto& r : store.realisations) {
      if (r.design_point_id != record.id) continue;
      ++point.total;
      if (r.status == "done") {
        ++point.done;
        done.push_back(&r);
        if (!r.bulk_file_exists) missing_bulk.push_back(r.id);
      } else if (r.status == "failed") {
        ++point.failed;
        failures[r.failure_reason.empty() ? "(no reason recorded)" : r.failure_reason].push_back(r.id);
      } else if (const auto stop = store.stopped_points.find(record.id);
                 r.status == "queued" && stop != store.stopped_points.end() && r.realisation_index >= stop->second) {
        ++point.queued;
        not_needed.push_back(r.id);
      } else {
        (r.status == "running" ? point.running : point.queued) += 1;
        unfinished.push_back(r.id);
      }
    }

    // Distribution of K: counts over finished realisations with a known K.
    std::vector<double> counts;
    for (const auto* r : done) counts.push_back(active_count(*r, P));
    std::int64_t known = 0, any = 0;
    std::vector<std::int64_t> histogram(P + 1, 0);
    for (double k : counts) {
      if (std::isnan(k)) {
        ++point.count_missing;
        continue;
      }
      ++known;
      histogram[std::clamp(static_cast<int>(k), 0, P)] += 1;
      any += k >= 1 ? 1 : 0;
    }
    for (int k = 0; k <= P; ++k)
      point.active_count.push_back(estimate_proportion(histogram[k], known, options.confidence, options.method));
    point.any_active = estimate_proportion(any, known, options.confidence, options.method);

    for (int j = 0; j < P; ++j) {
      std::int64_t trials = 0, active = 0;
      for (const auto* r : done)
        for (const auto& p : r->perforations)
          if (p.perforation == j) {
            ++trials;
            active += p.active ? 1 : 0;
          }
      point.perforation_active.push_back(estimate_proportion(active, trials, options.confidence, options.method));
    }

    // Activation by perforation direction: along sigma_H (x) vs across.
    {
      const auto angle = record.factors.find("geometry.perforation_angle");
      const double theta_0 =
          angle != record.factors.end() && std::isfinite(angle->second.value) ? angle->second.value : 0.0;
      for (bool along : {true, false}) {
        DirectionActivation group;
        group.direction = along ? "along sigma_H" : "across sigma_H";
        for (int j = 0; j < P; ++j)
          if (perforation_along_sigma_H(j, P, theta_0) == along) group.perforations.push_back(j);
        if (group.perforations.empty()) continue;
        std::int64_t pairs = 0, active_pairs = 0, realisations = 0, all = 0, none = 0;
        for (const auto* r : done) {
          int seen = 0, active = 0;
          for (const auto& p : r->perforations)
            if (std::find(group.perforations.begin(), group.perforations.end(), p.perforation) !=
                group.perforations.end())
              ++seen, active += p.active ? 1 : 0;
          if (seen != static_cast<int>(group.perforations.size())) continue;  // rows missing: left out
          ++realisations, pairs += seen, active_pairs += active;
          all += active == seen ? 1 : 0;
          none += active == 0 ? 1 : 0;
        }
        group.pooled = estimate_proportion(active_pairs, pairs, options.confidence, options.method);
        group.all_active = estimate_proportion(all, realisations, options.confidence, options.method);
        group.none_active = estimate_proportion(none, realisations, options.confidence, options.method);
        point.direction_activation.push_back(group);
      }
    }

    for (const auto& name : tables.summarised_metrics) {
      const auto values = metric_values(done, name);
      MetricSummary m{name, summarize(values, options.confidence)};
      if (m.summary.missing > 0 && name.rfind("perforation_", 0) != 0) metric_missing[name] += m.summary.missing;
      point.metrics.push_back(m);
    }

    // Realisations needed for the requested half-widths.
    for (int k = 0; k <= P; ++k)
      point.requirements.push_back(
          proportion_requirement("P(K = " + std::to_string(k) + ")", point.active_count[k], options));
    for (int j = 0; j < P; ++j)
      point.requirements.push_back(proportion_requirement("P(perforation " + std::to_string(j) + " active)",
                                                          point.perforation_active[j], options));
    for (const auto& name : key_metrics())
      if (const auto* m = point.metric(name)) point.requirements.push_back(mean_requirement(*m, options));

    // Monte Carlo convergence of P(K = k) in realisation-index order.
    for (int k = 0; k <= P; ++k) {
      std::size_t n = 0;
      const auto outcomes = std::make_unique<bool[]>(counts.size());
      for (double c : counts)
        if (!std::isnan(c)) outcomes[n++] = static_cast<int>(c) == k;
      const auto run = running_proportion(std::span<const bool>(outcomes.get(), n), options.confidence, options.method);
      for (std::size_t i = 0; i < run.size(); ++i)
        point.convergence.push_back({k, static_cast<std::int64_t>(i + 1), run[i]});
    }
    if (point.done == 0)
      tables.notes.push_back("design point " + std::to_string(point.id) + " (" + point.label +
                             ") has no finished realisations yet");
    // Identical repeats (e.g. deterministic nucleation without mesh perturbation): say so.
    bool identical = point.done >= 2;
    for (const auto& name : key_metrics()) {
      const auto* m = point.metric(name);
      if (!m || m->summary.count < 2 || m->summary.standard_deviation != 0.0) identical = false;
    }
    for (std::size_t k = 0; identical && k < point.active_count.size(); ++k)
      if (point.active_count[k].successes != 0 && point.active_count[k].successes != point.active_count[k].trials)
        identical = false;
    if (identical)
      tables.notes.push_back("design point " + std::to_string(point.id) + " (" + point.label + "): all " +
                             std::to_string(point.done) +
                             " finished realisations have identical outcomes (a deterministic model repeats one "
                             "run): its probabilities are 0 or 1 and its intervals reflect only the count");
    tables.points.push_back(std::move(point));
  }

  // Comparisons: the recognised factors first, then any other factor with two or more levels.
  std::vector<std::string> compared;
  for (const auto& f : {tables.roles.nucleation, tables.roles.anisotropy})
    if (!f.empty()) compared.push_back(f);
  for (const auto& f : store.factor_names)
    if (f != tables.roles.ramp_time && std::find(compared.begin(), compared.end(), f) == compared.end())
      compared.push_back(f);
  for (const auto& f : compared) {
    std::set<std::string> levels;
    for (const auto& p : store.design_points) levels.insert(level_text(p, f));
    if (levels.size() < 2) continue;
    const auto before = tables.comparisons.size();
    add_comparisons(store, tables, f, tables.comparisons);
    if (tables.comparisons.size() > before) tables.compared_factors.push_back(f);
  }

  if (options.gallery_ids.empty()) {
    tables.gallery = choose_gallery(store, tables.points, options.gallery, P);
  } else {
    for (const auto id : options.gallery_ids) {
      const auto it = std::find_if(store.realisations.begin(), store.realisations.end(),
                                   [&](const RealisationRecord& r) { return r.id == id; });
      if (it == store.realisations.end())
        tables.notes.push_back("gallery: realisation " + std::to_string(id) + " is not in the store");
      else if (!it->done())
        tables.notes.push_back("gallery: realisation " + std::to_string(id) + " is " + it->status + ", not drawn");
      else if (!it->bulk_file_exists)
        tables.notes.push_back("gallery: realisation " + std::to_string(id) + " has no bulk file");
      else
        tables.gallery.push_back({it->id, it->design_point_id, it->realisation_index, active_count(*it, P)});
    }
  }

  // What is missing, in plain words.
  if (!store.campaign.present) tables.notes.push_back("the campaign table has no row: provenance unknown");
  for (const auto& t : store.missing_tables) tables.notes.push_back("table '" + t + "' is absent from the store");
  if (store.design_points.empty()) tables.notes.push_back("the store has no design points");
  if (store.design_points.size() == 1) tables.notes.push_back("a single design point: no comparison across factors");
  if (tables.roles.ramp_time.empty())
    tables.notes.push_back(
        "factor loading.ramp_time is absent: probabilities are plotted per design point instead "
        "of against the ramp time");
  if (tables.roles.nucleation.empty())
    tables.notes.push_back("factor nucleation.model is absent: no deterministic vs stochastic comparison");
  else if (std::find(tables.compared_factors.begin(), tables.compared_factors.end(), tables.roles.nucleation) ==
           tables.compared_factors.end())
    tables.notes.push_back("factor nucleation.model has a single level: no deterministic vs stochastic comparison");
  if (tables.roles.anisotropy.empty())
    tables.notes.push_back("factor in_situ.anisotropy is absent: no anisotropy comparison");
  else if (std::find(tables.compared_factors.begin(), tables.compared_factors.end(), tables.roles.anisotropy) ==
           tables.compared_factors.end())
    tables.notes.push_back("factor in_situ.anisotropy has a single level: no anisotropy comparison");
  for (const auto& [reason, ids] : failures)
    tables.notes.push_back(std::to_string(ids.size()) + " realisation(s) failed (" + reason + "): ids " +
                           join_ids(ids) + "; left out of every statistic");
  if (!unfinished.empty())
    tables.notes.push_back(std::to_string(unfinished.size()) +
                           " realisation(s) queued or running (campaign still running or interrupted): ids " +
                           join_ids(unfinished));
  if (!not_needed.empty())
    tables.notes.push_back(
        std::to_string(not_needed.size()) + " realisation(s) not run: the precision target stopped " +
        std::to_string(store.stopped_points.size()) +
        " design point(s) (docs/campaigns.md, \"Stopping at a target precision\"): ids " + join_ids(not_needed));
  if (!missing_bulk.empty())
    tables.notes.push_back("bulk HDF5 file missing for " + std::to_string(missing_bulk.size()) +
                           " finished realisation(s): ids " + join_ids(missing_bulk) +
                           "; they are left out of the gallery and energy histories");
  std::int64_t count_missing = 0;
  for (const auto& p : tables.points) count_missing += p.count_missing;
  if (count_missing > 0)
    tables.notes.push_back("active_perforations unknown (NULL or absent, no perforation rows) for " +
                           std::to_string(count_missing) + " finished realisation(s): left out of P(K = k)");
  for (const auto& [name, missing] : metric_missing) {
    if (name == "active_perforations") continue;
    tables.notes.push_back("metric " + name + " is missing (NULL or absent) in " + std::to_string(missing) +
                           " finished realisation(s)");
  }
  if ((options.gallery > 0 || !options.gallery_ids.empty()) && tables.gallery.empty())
    tables.notes.push_back("no finished realisation with a bulk file: the crack-pattern gallery is empty");
  return tables;
}

}  // namespace sdgfrac::analysis
