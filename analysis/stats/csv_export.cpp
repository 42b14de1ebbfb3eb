#include "sdgfrac/analysis/csv_export.hpp"

#include <cmath>
#include <cstdio>
#include <ostream>

namespace sdgfrac::analysis {

namespace {

std::string number(double x) {
  if (std::isnan(x)) return "";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string field(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

int perforation_count(const StoreSnapshot& store) {
  int n = 0;
  for (const auto& r : store.realisations)
    for (const auto& p : r.perforations) n = std::max(n, p.perforation + 1);
  return n;
}

const char* perforation_fields[] = {"active", "fracture_length", "radial_reach", "activation_time"};

}  // namespace

std::vector<std::string> export_columns(const StoreSnapshot& store) {
  std::vector<std::string> c = {"realisation_id", "design_point_id", "realisation_index", "status", "label"};
  c.insert(c.end(), store.factor_names.begin(), store.factor_names.end());
  c.insert(c.end(), store.metric_names.begin(), store.metric_names.end());
  for (int k = 0; k < perforation_count(store); ++k)
    for (const char* f : perforation_fields) c.push_back("perforation_" + std::to_string(k) + "_" + f);
  c.push_back("failure_reason");
  return c;
}

void write_csv(const StoreSnapshot& store, std::ostream& out) {
  const auto columns = export_columns(store);
  for (std::size_t k = 0; k < columns.size(); ++k) out << (k ? "," : "") << field(columns[k]);
  out << "\n";
  const int perforations = perforation_count(store);
  for (const auto& r : store.realisations) {
    const DesignPointRecord* p = store.design_point(r.design_point_id);
    std::vector<std::string> row = {std::to_string(r.id), std::to_string(r.design_point_id),
                                    std::to_string(r.realisation_index), r.status, p ? p->label : ""};
    for (const auto& name : store.factor_names) {
      const auto it = p ? p->factors.find(name) : decltype(p->factors.end()){};
      if (!p || it == p->factors.end())
        row.emplace_back();
      else
        row.push_back(std::isnan(it->second.value) ? it->second.text : number(it->second.value));
    }
    for (const auto& name : store.metric_names) {
      const auto it = r.metrics.find(name);
      row.push_back(it == r.metrics.end() ? "" : number(it->second));
    }
    for (int k = 0; k < perforations; ++k) {
      const PerforationRecord* q = nullptr;
      for (const auto& x : r.perforations)
        if (x.perforation == k) q = &x;
      if (!q) {
        row.insert(row.end(), 4, "");
        continue;
      }
      row.push_back(q->active ? "1" : "0");
      row.push_back(number(q->fracture_length));
      row.push_back(number(q->radial_reach));
      row.push_back(number(q->activation_time));
    }
    row.push_back(r.failure_reason);
    for (std::size_t k = 0; k < row.size(); ++k) out << (k ? "," : "") << field(row[k]);
    out << "\n";
  }
}

}  // namespace sdgfrac::analysis
