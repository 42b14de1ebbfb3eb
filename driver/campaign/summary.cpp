#include "sdgfrac/campaign/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <ostream>

namespace sdgfrac::campaign {

std::vector<PointSummary> point_summaries(const analysis::StoreSnapshot& store) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<PointSummary> out;
  for (const auto& d : store.design_points) {
    PointSummary p{d.id, d.label, 0, 0, 0, 0, 0, 0, nan, nan};
    const auto stop = store.stopped_points.find(d.id);
    if (stop != store.stopped_points.end()) p.stopped_at = static_cast<int>(stop->second);
    double wall = 0, active = 0;
    int walls = 0, actives = 0;
    for (const auto& r : store.realisations) {
      if (r.design_point_id != d.id) continue;
      if (r.status == "done") {
        ++p.done;
        if (!std::isnan(r.wall_time)) wall += r.wall_time, ++walls;
        if (const double a = r.metric("active_perforations"); !std::isnan(a)) active += a, ++actives;
      } else if (r.status == "failed") {
        ++p.failed;
      } else if (r.status == "running") {
        ++p.running;
      } else if (p.stopped_at > 0 && r.realisation_index >= p.stopped_at) {
        ++p.not_needed;
      } else {
        ++p.queued;
      }
    }
    if (walls) p.mean_wall_time = wall / walls;
    if (actives) p.mean_active = active / actives;
    out.push_back(std::move(p));
  }
  return out;
}

void print_summary(const analysis::StoreSnapshot& store, std::ostream& out, std::size_t max_failures) {
  const auto points = point_summaries(store);
  const bool stops = !store.stopped_points.empty();
  std::size_t w = 11;
  for (const auto& p : points) w = std::max(w, p.label.size());
  char line[1024];
  std::snprintf(line, sizeof line, "%4s  %-*s  %6s  %6s  %7s  %12s  %10s%s\n", "dp", static_cast<int>(w),
                "design point", "done", "failed", "pending", "mean active", "mean wall", stops ? "  stopped at" : "");
  out << line;
  for (const auto& p : points) {
    char act[32] = "-", wall[32] = "-", stop[32] = "";
    if (!std::isnan(p.mean_active)) std::snprintf(act, sizeof act, "%.3f", p.mean_active);
    if (std::isfinite(p.mean_wall_time)) std::snprintf(wall, sizeof wall, "%.3g s", p.mean_wall_time);
    if (stops) std::snprintf(stop, sizeof stop, "  %10s", p.stopped_at ? std::to_string(p.stopped_at).c_str() : "-");
    std::snprintf(line, sizeof line, "%4d  %-*s  %6d  %6d  %7d  %12s  %10s%s\n", p.id, static_cast<int>(w),
                  p.label.c_str(), p.done, p.failed, p.queued + p.running, act, wall, stop);
    out << line;
  }
  std::vector<const analysis::RealisationRecord*> failed;
  for (const auto& r : store.realisations)
    if (r.status == "failed") failed.push_back(&r);
  std::sort(failed.begin(), failed.end(), [](auto* a, auto* b) { return a->id < b->id; });
  if (!failed.empty()) out << "failures:\n";
  for (std::size_t k = 0; k < failed.size() && k < max_failures; ++k)
    out << "  realisation " << failed[k]->id << " (design point " << failed[k]->design_point_id << ", index "
        << failed[k]->realisation_index << "): " << failed[k]->failure_reason << "\n";
  if (failed.size() > max_failures) out << "  ... and " << failed.size() - max_failures << " more (sdgfrac status)\n";
}

}  // namespace sdgfrac::campaign
