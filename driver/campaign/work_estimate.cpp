#include "sdgfrac/campaign/work_estimate.hpp"

#include <algorithm>
#include <cmath>

namespace sdgfrac::campaign {

double expected_simulated_time(const RealisationSpec& s) {
  double t = s.numerics.end_time;
  if (s.numerics.stop_after_breakdown > 0) t = std::min(t, s.loading.ramp_time + s.numerics.stop_after_breakdown);
  if (s.numerics.stop_when_quiet > 0) t = std::min(t, s.loading.ramp_time + s.numerics.stop_when_quiet);
  return t;
}

double estimated_cost(const RealisationSpec& s) {
  const double triangles = mesh::estimated_triangle_count(s.geometry, s.mesh);
  const double layers = expected_simulated_time(s) * s.material.dilatational_speed() / s.mesh.h_min;
  const double p = s.numerics.order;
  return triangles * layers * (p + 1) * (p + 2) * (p + 3) / 6.0;
}

std::vector<double> design_point_costs(const CampaignSpec& spec, const std::vector<DesignPoint>& points) {
  std::vector<double> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(estimated_cost(plan_realisation(spec, p, 0).spec));
  return out;
}

std::vector<Job> longest_first(std::vector<Job> jobs, const std::vector<double>& costs) {
  auto cost = [&](const Job& j) {
    const auto d = static_cast<std::size_t>(j.design_point_id);
    return d < costs.size() ? costs[d] : 0.0;
  };
  std::stable_sort(jobs.begin(), jobs.end(), [&](const Job& a, const Job& b) {
    const double ca = cost(a), cb = cost(b);
    if (ca != cb) return ca > cb;
    return a.id < b.id;
  });
  return jobs;
}

}  // namespace sdgfrac::campaign
