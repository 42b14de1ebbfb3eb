#include "sdgfrac/campaign/shards.hpp"

#include <algorithm>
#include <charconv>

#include "sdgfrac/campaign/work_estimate.hpp"
#include "sdgfrac/common/errors.hpp"

namespace sdgfrac::campaign {

namespace {
constexpr int max_shards = 100000;

bool parse_int(const std::string& text, int& out) {
  if (text.empty()) return false;
  const auto res = std::from_chars(text.data(), text.data() + text.size(), out);
  return res.ec == std::errc() && res.ptr == text.data() + text.size();
}
}  // namespace

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  if (slash == std::string::npos || !parse_int(text.substr(0, slash), s.index) ||
      !parse_int(text.substr(slash + 1), s.count))
    throw InputError("--shard", "i/n", text, "expected i/n with integers 1 <= i <= n (shard i of n)");
  if (s.count < 1 || s.count > max_shards)
    throw InputError("--shard", "i/n", text, "n must be in 1 .. " + std::to_string(max_shards));
  if (s.index < 1 || s.index > s.count)
    throw InputError("--shard", "i/n", text, "i must be in 1 .. n = " + std::to_string(s.count));
  return s;
}

std::set<std::int64_t> shard_members(const CampaignSpec& spec, const std::vector<DesignPoint>& points,
                                     const SharedRuns& shared, const std::vector<double>& costs, const Shard& shard) {
  std::set<std::int64_t> out;
  if (spec.target.active()) {
    std::vector<int> order;
    for (const auto& p : points) order.push_back(p.id);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return costs.at(a) > costs.at(b); });
    std::vector<double> load(static_cast<std::size_t>(shard.count), 0.0);
    for (int d : order) {
      const auto k = static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
      load[k] += costs.at(d) * spec.realisations_per_point;
      if (static_cast<int>(k) + 1 != shard.index) continue;
      for (int r = 0; r < spec.realisations_per_point; ++r) out.insert(realisation_id(spec, d, r));
    }
    return out;
  }
  // The runs: every realisation that does not share an earlier one's run.
  std::vector<Job> runs;
  for (const auto& p : points)
    for (int r = 0; r < spec.realisations_per_point; ++r) {
      const std::int64_t id = realisation_id(spec, p.id, r);
      if (!shared.count(id)) runs.push_back({id, p.id, r});
    }
  runs = longest_first(std::move(runs), costs);
  const auto groups = sharing_groups(shared);
  for (std::size_t k = 0; k < runs.size(); ++k) {
    if (static_cast<int>(k % static_cast<std::size_t>(shard.count)) + 1 != shard.index) continue;
    out.insert(runs[k].id);
    if (const auto it = groups.find(runs[k].id); it != groups.end()) out.insert(it->second.begin(), it->second.end());
  }
  return out;
}

}  // namespace sdgfrac::campaign
