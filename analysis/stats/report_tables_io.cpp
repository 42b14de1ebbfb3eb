// CSV tables and the JSON manifest of a campaign report.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "sdgfrac/analysis/report.hpp"

namespace sdgfrac::analysis {
namespace {

namespace fs = std::filesystem;

std::string number(double x) {
  if (std::isnan(x) || std::isinf(x)) return "";
  std::ostringstream out;
  out << std::setprecision(12) << x;
  return out.str();
}

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string json_string(const std::string& s) {
  std::ostringstream out;
  out << '"';
  for (unsigned char c : s) {
    switch (c) {
      case '"': out << "\\\""; break;
      case '\\': out << "\\\\"; break;
      case '\n': out << "\\n"; break;
      case '\r': out << "\\r"; break;
      case '\t': out << "\\t"; break;
      default:
        if (c < 0x20)
          out << "\\u" << std::hex << std::setw(4) << std::setfill('0') << int(c) << std::dec;
        else
          out << c;
    }
  }
  out << '"';
  return out.str();
}

std::string json_number(double x) { return std::isfinite(x) ? number(x) : "null"; }

class CsvFile {
 public:
  CsvFile(const fs::path& path, const std::vector<std::string>& header) : path_(path), out_(path) {
    if (!out_) throw std::runtime_error("cannot write " + path.string());
    row(header);
  }
  void row(const std::vector<std::string>& fields) {
    for (std::size_t i = 0; i < fields.size(); ++i) out_ << (i ? "," : "") << csv_field(fields[i]);
    out_ << '\n';
  }
  ~CsvFile() = default;
  void close() {
    out_.close();
    if (!out_) throw std::runtime_error("failed writing " + path_.string());
  }

 private:
  fs::path path_;
  std::ofstream out_;
};

std::vector<std::string> proportion_fields(const Proportion& p) {
  return {std::to_string(p.successes), std::to_string(p.trials), number(p.estimate), number(p.interval.lower),
          number(p.interval.upper)};
}

std::vector<std::string> concat(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

const char* method_name(IntervalMethod m) { return m == IntervalMethod::wilson ? "wilson" : "clopper-pearson"; }

}  // namespace

void write_table_files(const StoreSnapshot& store, const CampaignTables& tables, const fs::path& out) {
  const fs::path dir = out / "tables";
  fs::create_directories(dir);
  const std::string method = method_name(tables.options.method);

  {
    std::vector<std::string> header{"design_point_id", "label"};
    for (const auto& f : store.factor_names) header.push_back(f);
    for (const char* h : {"total", "done", "failed", "queued", "running", "count_missing"}) header.push_back(h);
    CsvFile csv(dir / "design_points.csv", header);
    for (std::size_t i = 0; i < tables.points.size(); ++i) {
      const auto& p = tables.points[i];
      std::vector<std::string> row{std::to_string(p.id), p.label};
      for (const auto& f : store.factor_names) {
        const auto it = store.design_points[i].factors.find(f);
        row.push_back(it == store.design_points[i].factors.end() ? "" : it->second.text);
      }
      for (auto v : {p.total, p.done, p.failed, p.queued, p.running, p.count_missing}) row.push_back(std::to_string(v));
      csv.row(row);
    }
    csv.close();
  }
  {
    CsvFile csv(dir / "active_count.csv",
                {"design_point_id", "label", "k", "successes", "trials", "estimate", "lower", "upper", "method"});
    for (const auto& p : tables.points)
      for (std::size_t k = 0; k < p.active_count.size(); ++k)
        csv.row(concat(concat({std::to_string(p.id), p.label, std::to_string(k)}, proportion_fields(p.active_count[k])),
                       {method}));
    csv.close();
  }
  {
    CsvFile csv(dir / "perforation_activation.csv", {"design_point_id", "label", "perforation", "successes", "trials",
                                                     "estimate", "lower", "upper", "method"});
    for (const auto& p : tables.points)
      for (std::size_t j = 0; j < p.perforation_active.size(); ++j)
        csv.row(concat(
            concat({std::to_string(p.id), p.label, std::to_string(j)}, proportion_fields(p.perforation_active[j])),
            {method}));
    csv.close();
  }
  {
    CsvFile csv(
        dir / "perforation_direction.csv",
        {"design_point_id", "label",       "direction",     "perforations", "successes",    "trials",    "estimate",
         "lower",           "upper",       "all_successes", "all_trials",   "all_estimate", "all_lower", "all_upper",
         "none_successes",  "none_trials", "none_estimate", "none_lower",   "none_upper",   "method"});
    for (const auto& p : tables.points)
      for (const auto& g : p.direction_activation) {
        std::string list;
        for (int j : g.perforations) list += (list.empty() ? "" : " ") + std::to_string(j);
        csv.row(concat(
            concat(concat(concat({std::to_string(p.id), p.label, g.direction, list}, proportion_fields(g.pooled)),
                          proportion_fields(g.all_active)),
                   proportion_fields(g.none_active)),
            {method}));
      }
    csv.close();
  }
  {
    CsvFile csv(dir / "metric_summary.csv",
                {"design_point_id", "label", "metric", "count", "missing", "mean", "standard_deviation",
                 "standard_error", "mean_lower", "mean_upper", "min", "q05", "q25", "median", "q75", "q95", "max"});
    for (const auto& p : tables.points)
      for (const auto& m : p.metrics) {
        const auto& s = m.summary;
        csv.row({std::to_string(p.id), p.label, m.metric, std::to_string(s.count), std::to_string(s.missing),
                 number(s.mean), number(s.standard_deviation), number(s.standard_error), number(s.mean_interval.lower),
                 number(s.mean_interval.upper), number(s.minimum), number(s.q05), number(s.q25), number(s.median),
                 number(s.q75), number(s.q95), number(s.maximum)});
      }
    csv.close();
  }
  {
    CsvFile csv(dir / "convergence.csv", {"design_point_id", "k", "n", "successes", "estimate", "lower", "upper"});
    for (const auto& p : tables.points)
      for (const auto& c : p.convergence)
        csv.row({std::to_string(p.id), std::to_string(c.k), std::to_string(c.n), std::to_string(c.estimate.successes),
                 number(c.estimate.estimate), number(c.estimate.interval.lower), number(c.estimate.interval.upper)});
    csv.close();
  }
  {
    CsvFile csv(dir / "required_realisations.csv", {"design_point_id", "label", "quantity", "kind", "estimate", "n",
                                                    "half_width_now", "target_half_width", "required", "additional"});
    for (const auto& p : tables.points)
      for (const auto& q : p.requirements)
        csv.row({std::to_string(p.id), p.label, q.quantity, q.proportion ? "proportion" : "mean", number(q.estimate),
                 std::to_string(q.trials), number(q.half_width_now), number(q.target_half_width),
                 q.required < 0 ? "" : std::to_string(q.required),
                 q.required < 0 ? "" : std::to_string(q.additional())});
    csv.close();
  }
  {
    CsvFile csv(dir / "comparisons.csv",
                {"factor", "group", "quantity", "level", "design_point_id", "n", "estimate", "lower", "upper"});
    for (const auto& c : tables.comparisons)
      csv.row({c.factor, c.group, c.quantity, c.level, std::to_string(c.design_point_id), std::to_string(c.n),
               number(c.estimate), number(c.interval.lower), number(c.interval.upper)});
    csv.close();
  }
  {
    std::vector<std::string> header{"realisation_id",    "design_point_id", "realisation_index", "status",
                                    "bulk_file_present", "wall_time",       "failure_reason"};
    for (const auto& m : store.metric_names) header.push_back(m);
    for (int j = 0; j < tables.perforations; ++j) {
      header.push_back("perforation_" + std::to_string(j) + ".active");
      header.push_back("perforation_" + std::to_string(j) + ".fracture_length");
      header.push_back("perforation_" + std::to_string(j) + ".radial_reach");
    }
    CsvFile csv(dir / "realisations.csv", header);
    for (const auto& r : store.realisations) {
      std::vector<std::string> row{std::to_string(r.id),
                                   std::to_string(r.design_point_id),
                                   std::to_string(r.realisation_index),
                                   r.status,
                                   r.bulk_file_exists ? "1" : "0",
                                   number(r.wall_time),
                                   r.failure_reason};
      for (const auto& m : store.metric_names) row.push_back(number(r.metric(m)));
      for (int j = 0; j < tables.perforations; ++j) {
        const PerforationRecord* found = nullptr;
        for (const auto& p : r.perforations)
          if (p.perforation == j) found = &p;
        row.push_back(found ? (found->active ? "1" : "0") : "");
        row.push_back(found ? number(found->fracture_length) : "");
        row.push_back(found ? number(found->radial_reach) : "");
      }
      csv.row(row);
    }
    csv.close();
  }

  // The manifest the figure generator reads.
  std::ofstream json(out / "report.json");
  if (!json) throw std::runtime_error("cannot write " + (out / "report.json").string());
  const auto& c = store.campaign;
  json << "{\n  \"store\": " << json_string(store.directory.string()) << ",\n";
  json << "  \"campaign\": {\"present\": " << (c.present ? "true" : "false") << ", \"name\": " << json_string(c.name)
       << ", \"spec_path\": " << json_string(c.spec_path) << ", \"spec_hash\": " << json_string(c.spec_hash)
       << ", \"master_seed\": " << json_string(c.master_seed)
       << ", \"program_version\": " << json_string(c.program_version)
       << ", \"git_revision\": " << json_string(c.git_revision) << ", \"created_at\": " << json_string(c.created_at)
       << ", \"realisations_per_point\": " << c.realisations_per_point << "},\n";
  json << "  \"options\": {\"confidence\": " << json_number(tables.options.confidence) << ", \"method\": \"" << method
       << "\", \"half_width\": " << json_number(tables.options.half_width)
       << ", \"mean_relative_half_width\": " << json_number(tables.options.mean_relative_half_width)
       << ", \"gallery\": " << tables.options.gallery << "},\n";
  json << "  \"perforations\": " << tables.perforations << ",\n";
  json << "  \"roles\": {\"ramp_time\": " << json_string(tables.roles.ramp_time)
       << ", \"nucleation\": " << json_string(tables.roles.nucleation)
       << ", \"anisotropy\": " << json_string(tables.roles.anisotropy) << "},\n";
  const auto string_list = [&](const std::vector<std::string>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + json_string(v[i]);
    return s + "]";
  };
  json << "  \"factor_names\": " << string_list(store.factor_names) << ",\n";
  json << "  \"compared_factors\": " << string_list(tables.compared_factors) << ",\n";
  json << "  \"key_metrics\": " << string_list(key_metrics()) << ",\n";
  json << "  \"summarised_metrics\": " << string_list(tables.summarised_metrics) << ",\n";
  json << "  \"design_points\": [";
  for (std::size_t i = 0; i < store.design_points.size(); ++i) {
    const auto& p = store.design_points[i];
    const auto& t = tables.points[i];
    json << (i ? "," : "") << "\n    {\"id\": " << p.id << ", \"label\": " << json_string(p.label)
         << ", \"total\": " << t.total << ", \"done\": " << t.done << ", \"failed\": " << t.failed
         << ", \"factors\": {";
    std::size_t j = 0;
    for (const auto& [name, level] : p.factors)
      json << (j++ ? ", " : "") << json_string(name) << ": {\"value\": " << json_number(level.value)
           << ", \"text\": " << json_string(level.text) << "}";
    json << "}}";
  }
  json << "\n  ],\n  \"gallery\": [";
  for (std::size_t i = 0; i < tables.gallery.size(); ++i) {
    const auto& g = tables.gallery[i];
    const RealisationRecord* r = nullptr;
    for (const auto& x : store.realisations)
      if (x.id == g.realisation_id) r = &x;
    json << (i ? "," : "") << "\n    {\"realisation_id\": " << g.realisation_id
         << ", \"design_point_id\": " << g.design_point_id << ", \"realisation_index\": " << g.realisation_index
         << ", \"active_perforations\": " << json_number(g.active_perforations)
         << ", \"bulk_file\": " << json_string(r ? r->bulk_file.string() : "") << "}";
  }
  json << "\n  ],\n  \"notes\": " << string_list(tables.notes) << ",\n";
  json << "  \"tables\": {\"design_points\": \"tables/design_points.csv\", \"active_count\": "
          "\"tables/active_count.csv\", \"perforation_activation\": \"tables/perforation_activation.csv\", "
          "\"perforation_direction\": \"tables/perforation_direction.csv\", "
          "\"metric_summary\": \"tables/metric_summary.csv\", \"convergence\": \"tables/convergence.csv\", "
          "\"required_realisations\": \"tables/required_realisations.csv\", \"comparisons\": "
          "\"tables/comparisons.csv\", \"realisations\": \"tables/realisations.csv\"}\n}\n";
  json.close();
  if (!json) throw std::runtime_error("failed writing " + (out / "report.json").string());
}

}  // namespace sdgfrac::analysis
