#include "sdgfrac/store/merge.hpp"

#include <cmath>
#include <cstring>
#include <map>
#include <optional>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/store/store.hpp"

namespace sdgfrac::store {

namespace fs = std::filesystem;

namespace {

/// A finished realisation of an input store, with where it came from.
struct Finished {
  std::size_t input = 0;
  RealisationRecord row;
  std::vector<std::pair<std::string, double>> metrics;
  std::vector<PerforationRow> perforations;
};

bool same_bits(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return true;  // both NULL
  return std::memcmp(&a, &b, sizeof a) == 0;
}

/// What differs between two results of one realisation ("" if none).
/// wall_time is a measurement, not a result; a failure's reason may hold
/// a measured time, so two failures are the same result.
std::string difference(const Finished& a, const Finished& b) {
  if (a.row.status != b.row.status)
    return std::string("status ") + status_name(a.row.status) + " vs " + status_name(b.row.status);
  if (a.row.status == Status::failed) return {};
  std::map<std::string, double> ma, mb;
  for (const auto& [n, v] : a.metrics) ma[n] = v;
  for (const auto& [n, v] : b.metrics) mb[n] = v;
  ma.erase("wall_time");
  mb.erase("wall_time");
  if (ma.size() != mb.size()) return "different metric names";
  for (const auto& [n, v] : ma) {
    const auto it = mb.find(n);
    if (it == mb.end()) return "metric " + n + " missing";
    if (!same_bits(v, it->second)) return "metric " + n + " differs";
  }
  if (a.perforations.size() != b.perforations.size()) return "different perforation rows";
  for (std::size_t k = 0; k < a.perforations.size(); ++k) {
    const auto& p = a.perforations[k];
    const auto& q = b.perforations[k];
    if (p.perforation != q.perforation || p.active != q.active || !same_bits(p.fracture_length, q.fracture_length) ||
        !same_bits(p.radial_reach, q.radial_reach) || !same_bits(p.activation_time, q.activation_time))
      return "perforation " + std::to_string(p.perforation) + " differs";
  }
  return {};
}

void link_or_copy(const fs::path& from, const fs::path& to) {
  std::error_code ec;
  fs::remove(to, ec);
  fs::create_hard_link(from, to, ec);
  if (ec) fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

bool has_entries(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(dir, ec) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec));
}

}  // namespace

MergeSummary merge_stores(const fs::path& out, const std::vector<fs::path>& inputs) {
  if (inputs.empty()) throw InputError("merge", "STORE", "", "give at least one store to merge");
  if (has_entries(out))
    throw InputError("merge", "OUT", out.string(), "exists and is not an empty directory; merge into a new directory");
  std::vector<Store> stores;
  for (const auto& in : inputs) {
    if (fs::weakly_canonical(in) == fs::weakly_canonical(out))
      throw InputError("merge", "STORE", in.string(), "is OUT itself");
    stores.push_back(Store::open_read_only(in));
  }
  const CampaignRecord campaign = stores[0].campaign();
  for (std::size_t k = 1; k < stores.size(); ++k) {
    const auto c = stores[k].campaign();
    if (c.spec_hash != campaign.spec_hash)
      throw InputError(inputs[k].string(), "spec_hash", c.spec_hash,
                       "differs from " + inputs[0].string() + " (spec hash " + campaign.spec_hash +
                           "): merge combines stores of one campaign");
  }
  // Everything is read and checked before anything is written.
  std::map<std::int64_t, Finished> finished;
  std::map<std::int64_t, std::int64_t> shared;  // copy -> the run it shares
  std::map<int, int> stopped;
  MergeSummary summary;
  summary.stores = static_cast<int>(stores.size());
  for (std::size_t k = 0; k < stores.size(); ++k) {
    const auto copies = stores[k].shared_runs();
    for (const auto& [d, n] : stores[k].stopped_points()) stopped[d] = std::max(stopped[d], n);
    for (auto& r : stores[k].realisations()) {
      if (r.status != Status::done && r.status != Status::failed) continue;
      if (const auto it = copies.find(r.id); it != copies.end()) {
        shared[r.id] = it->second;
        continue;
      }
      Finished f{k, r, stores[k].metrics(r.id), stores[k].perforations(r.id)};
      const auto [it, fresh] = finished.emplace(r.id, f);
      if (fresh) continue;
      if (const auto d = difference(it->second, f); !d.empty())
        throw InputError(inputs[k].string(), "realisation", std::to_string(r.id),
                         "conflicts with the same realisation in " + inputs[it->second.input].string() + " (" + d +
                             "); the stores cannot both be results of this campaign");
      ++summary.duplicates;
    }
  }
  for (auto it = shared.begin(); it != shared.end();)
    it = finished.count(it->second) ? std::next(it) : shared.erase(it);

  std::vector<RealisationRecord> rows = stores[0].realisations();
  for (auto& r : rows) {
    RealisationRecord q;
    q.id = r.id;
    q.design_point_id = r.design_point_id;
    q.realisation_index = r.realisation_index;
    q.parameters_json = r.parameters_json;
    q.seeds_json = r.seeds_json;
    r = std::move(q);
  }
  Store merged = Store::create(out, campaign, stores[0].design_points(), rows);
  for (const auto& [id, f] : finished) {
    Outcome o;
    o.realisation_id = id;
    o.ok = f.row.status == Status::done;
    o.failure_reason = f.row.failure_reason;
    o.host = f.row.host;
    o.rank = f.row.rank.value_or(0);
    o.started_at = f.row.started_at;
    o.finished_at = f.row.finished_at;
    o.wall_time = f.row.wall_time.value_or(std::nan(""));
    o.metrics = f.metrics;
    o.perforations = f.perforations;
    std::string bulk;
    if (!f.row.bulk_file.empty()) {
      const fs::path from = inputs[f.input] / f.row.bulk_file;
      if (fs::exists(from)) {
        link_or_copy(from, out / f.row.bulk_file);
        fs::path xdmf = from;
        xdmf.replace_extension(".xdmf");
        if (fs::exists(xdmf)) link_or_copy(xdmf, (out / f.row.bulk_file).replace_extension(".xdmf"));
        bulk = f.row.bulk_file;
      }
    }
    merged.mark_running(id, o.host, o.rank, o.started_at);
    merged.record(o, bulk);
  }
  for (const auto& [id, first] : shared) merged.record_shared(id, first);
  for (const auto& [d, n] : stopped) merged.set_stopped(d, n);
  for (std::size_t k = 0; k < stores.size(); ++k)
    for (const auto& s : stores[k].sessions()) {
      const auto id = merged.begin_session(s);
      if (!s.finished_at.empty()) merged.end_session(id, s.finished_at);
    }
  summary.finished = static_cast<int>(finished.size() + shared.size());
  summary.queued = static_cast<int>(rows.size()) - summary.finished;
  return summary;
}

}  // namespace sdgfrac::store
