// Stop rules (stop_rules.hpp).
#include "sdgfrac/engine/stop_rules.hpp"

#include <algorithm>
#include <cmath>

#include "sdgfrac/engine/network_options.hpp"
#include "sdgfrac/fracture/crack_metrics.hpp"

namespace sdgfrac {

const char* to_string(StopReason reason) {
  switch (reason) {
    case StopReason::end_time: return "end_time";
    case StopReason::breakdown: return "stop_after_breakdown";
    case StopReason::quiet: return "stop_when_quiet";
  }
  return "?";
}

StopRules::StopRules(const RealisationSpec& spec, const mesh::Mesh& mesh, const fracture::CrackInterface& cracks,
                     const fracture::CrackGrowth& growth)
    : spec_(spec),
      mesh_(mesh),
      cracks_(cracks),
      growth_(growth),
      after_breakdown_(spec.numerics.stop_after_breakdown),
      when_quiet_(spec.numerics.stop_when_quiet) {}

std::vector<double> StopRules::check_times(double start, double end) const {
  std::vector<double> times;
  if (!active()) return times;
  double delta = std::numeric_limits<double>::infinity();
  if (after_breakdown_ > 0) delta = std::min(delta, after_breakdown_);
  if (when_quiet_ > 0) delta = std::min(delta, when_quiet_);
  const double interval = std::max(0.5 * delta, (end - start) / 400);
  for (int k = 1; start + k * interval < end * (1 - 1e-12); ++k) times.push_back(start + k * interval);
  return times;
}

bool StopRules::broken_down() {
  if (std::isfinite(record_.breakdown_time)) return true;
  const fracture::NetworkOptions options = network_options(spec_);  // docs/design.md, "Metrics", as the final metrics
  const CrackNetwork network = cracks_.network();
  const std::vector<double> growth = fracture::perforation_growth(mesh_, network, options);
  if (std::none_of(growth.begin(), growth.end(), [&](double g) { return g >= options.activation_length; }))
    return false;
  Metrics m;
  fracture::activation_from_damage_times(
      mesh_, network, options, [this](double s) { return spec_.loading.pressure(s); }, m);
  double first = std::numeric_limits<double>::infinity();
  for (const PerforationMetrics& p : m.perforations)
    if (std::isfinite(p.activation_time)) first = std::min(first, p.activation_time);
  if (std::isfinite(first)) record_.breakdown_time = first;
  return std::isfinite(first);
}

bool StopRules::should_stop(double t) {
  if (after_breakdown_ > 0 && broken_down() && t >= record_.breakdown_time + after_breakdown_) {
    record_.reason = StopReason::breakdown;
    record_.time = t;
    return true;
  }
  if (when_quiet_ > 0 && t >= spec_.loading.ramp_time) {
    const CrackNetwork network = cracks_.network();
    double last = -std::numeric_limits<double>::infinity();
    for (const GrowthEvent& e : growth_.events()) last = std::max(last, e.time);
    for (double d : network.damaged_at)
      if (std::isfinite(d)) last = std::max(last, d);  // an edge became fully damaged
    if (t >= std::max(spec_.loading.ramp_time, last) + when_quiet_) {
      record_.reason = StopReason::quiet;
      record_.time = t;
      record_.last_growth = std::isfinite(last) ? last : std::numeric_limits<double>::quiet_NaN();
      return true;
    }
  }
  return false;
}

}  // namespace sdgfrac
