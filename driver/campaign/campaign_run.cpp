#include "sdgfrac/campaign/campaign_run.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <ostream>

#include "sdgfrac/campaign/crash_record.hpp"
#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/store/bulk.hpp"
#include "sdgfrac/version.hpp"

namespace sdgfrac::campaign {

namespace fs = std::filesystem;

namespace {

std::string timestamp_for_dir() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%dT%H%M%SZ", &tm);
  return buf;
}

bool is_previous(const fs::path& p) { return p.filename().string().rfind("previous-", 0) == 0; }

/// Entries a store directory keeps when its contents are moved aside.
bool stays(const fs::path& p) { return is_previous(p) || p.filename() == lock_file_name; }

/// What an interrupted creation of a store in DIR leaves: the database being
/// built, an empty bulk/, the crash record. The same command cleans it up.
bool half_made(const fs::path& p) {
  const std::string name = p.filename().string();
  if (name.rfind(store::creating_name, 0) == 0 || name == crash_file_name) return true;
  std::error_code ec;
  return name == "bulk" && fs::is_directory(p, ec) && fs::is_empty(p, ec);
}

/// Moves every entry of dir (except earlier previous-* folders) into dir/previous-<timestamp>.
std::string move_aside(const fs::path& dir) {
  fs::path target = dir / ("previous-" + timestamp_for_dir());
  for (int k = 1; fs::exists(target); ++k) target = dir / ("previous-" + timestamp_for_dir() + "-" + std::to_string(k));
  std::vector<fs::path> entries;
  for (const auto& e : fs::directory_iterator(dir))
    if (!stays(e.path())) entries.push_back(e.path());
  if (entries.empty()) return {};
  fs::create_directories(target);
  for (const auto& e : entries) fs::rename(e, target / e.filename());
  return target.string();
}

bool has_entries(const fs::path& dir) {
  if (!fs::exists(dir)) return false;
  for (const auto& e : fs::directory_iterator(dir))
    if (!stays(e.path()) && !half_made(e.path())) return true;
  return false;
}

/// Realisations that killed the process with a signal (crash_record.hpp)
/// are failed with that reason instead of being redone (and crashing) again.
int fail_crashed(store::Store& store) {
  int n = 0;
  for (const auto& [id, signal] : take_crash_records(store.dir())) {
    const auto rec = store.realisation(id);
    // Still queued when the main thread had not yet recorded its start.
    if (!rec || (rec->status != store::Status::running && rec->status != store::Status::queued)) continue;
    store::Outcome o;
    o.realisation_id = id;
    o.host = rec->host;
    o.rank = rec->rank.value_or(0);
    o.started_at = rec->started_at;
    o.finished_at = store::utc_now();
    o.wall_time = std::nan("");
    o.failure_reason = "the process died with " + signal + " while running this realisation";
    store.record(o, "");
    ++n;
  }
  return n;
}

}  // namespace

StoreLock::StoreLock(const fs::path& dir) {
  fs::create_directories(dir);
  const fs::path file = dir / lock_file_name;
  fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + file.string());
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw InputError("--store", "DIR", dir.string(),
                     "another `sdgfrac campaign` is running on this store (it holds " + file.string() + ")");
  }
}

StoreLock::~StoreLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

store::CampaignRecord campaign_record(const CampaignSpec& spec, const fs::path& spec_path) {
  store::CampaignRecord c;
  c.name = spec.name;
  c.spec_path = spec_path.string();
  c.spec_text = spec.text;
  c.spec_hash = spec.hash;
  c.master_seed = spec.master_seed;
  c.program_version = sdgfrac::version;
  c.git_revision = sdgfrac::git_revision;
  c.created_at = store::utc_now();
  c.realisations_per_point = spec.realisations_per_point;
  return c;
}

std::vector<store::DesignPointRecord> design_point_records(const std::vector<DesignPoint>& points) {
  std::vector<store::DesignPointRecord> out;
  for (const auto& p : points) {
    store::DesignPointRecord r{p.id, p.label, {}};
    for (const auto& [key, level] : p.factors) r.factors.push_back({key, level.value, level.text});
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<store::RealisationRecord> queued_realisations(const CampaignSpec& spec,
                                                          const std::vector<DesignPoint>& points) {
  std::vector<store::RealisationRecord> out;
  out.reserve(static_cast<std::size_t>(spec.realisation_count()));
  for (const auto& p : points)
    for (int r = 0; r < spec.realisations_per_point; ++r) {
      const auto plan = plan_realisation(spec, p, r);
      store::RealisationRecord rec;
      rec.id = plan.id;
      rec.design_point_id = p.id;
      rec.realisation_index = r;
      rec.parameters_json = parameters_json(p, plan);
      rec.seeds_json = seeds_json(plan.seeds);
      out.push_back(std::move(rec));
    }
  return out;
}

PreparedStore prepare_store(const CampaignSpec& spec, const fs::path& spec_path, const fs::path& dir, bool start_new,
                            bool retry_failed) {
  PreparedStore out;
  if (fs::exists(dir) && !fs::is_directory(dir))
    throw InputError("--store", "DIR", dir.string(), "exists and is not a directory");
  if (store::Store::exists(dir)) {
    auto existing = store::Store::open(dir);
    const auto c = existing.campaign();
    if (c.spec_hash == spec.hash && !start_new) {
      out.store = std::move(existing);
      out.resumed = true;
      out.crashed = fail_crashed(*out.store);
      out.requeued = out.store->requeue_running();
      if (retry_failed) out.requeued += out.store->requeue_failed();
      return out;
    }
    if (!start_new)
      throw InputError(spec.source, "spec_hash", spec.hash,
                       "differs from the campaign '" + c.name + "' in store " + dir.string() + " (spec hash " +
                           c.spec_hash + ", from " + c.spec_path +
                           "); run the unchanged spec to resume, or add --new to start a new campaign (the old "
                           "store is moved to " +
                           (dir / "previous-<timestamp>").string() + ")");
  } else if (has_entries(dir) && !start_new) {
    throw InputError("--store", "DIR", dir.string(),
                     "is not empty and holds no campaign store; give an empty or new directory, or --new to move "
                     "its contents to DIR/previous-<timestamp>");
  }
  if (start_new && fs::exists(dir)) out.moved_aside = move_aside(dir);
  const auto points = design_points(spec);
  out.store = store::Store::create(dir, campaign_record(spec, spec_path), design_point_records(points),
                                   queued_realisations(spec, points));
  return out;
}

std::vector<Job> pending_jobs(const store::Store& store) {
  std::vector<Job> jobs;
  for (const auto& r : store.realisations())
    if (r.status == store::Status::queued) jobs.push_back({r.id, r.design_point_id, r.realisation_index});
  return jobs;
}

StoreSink::StoreSink(store::Store& store, Progress* progress, SharedRuns shared)
    : store_(store), progress_(progress), sharing_(sharing_groups(shared)) {}

int record_finished_shared(store::Store& store, const SharedRuns& shared) {
  int n = 0;
  for (const auto& r : store.realisations()) {
    if (r.status != store::Status::queued) continue;
    const auto it = shared.find(r.id);
    if (it != shared.end() && store.record_shared(r.id, it->second)) ++n;
  }
  return n;
}

std::vector<Job> jobs_to_run(const std::vector<Job>& pending, const SharedRuns& shared) {
  std::vector<Job> out;
  for (const Job& j : pending)
    if (!shared.count(j.id)) out.push_back(j);
  return out;
}

void StoreSink::started(const Job& job, const std::string& host, int rank, const std::string& started_at) {
  store_.mark_running(job.id, host, rank, started_at);
  ++running_;
  if (progress_) progress_->started(running_);
}

void StoreSink::finished(store::Outcome&& outcome) {
  if (outcome.failure_reason == "cancelled") return;  // stays 'running': redone on resume
  std::string bulk_file;
  if (outcome.ok && outcome.bulk) {
    const auto rec = store_.realisation(outcome.realisation_id);
    // Bulk file first, then the transaction that names it: a kill between
    // the two leaves an unreferenced file that the redo overwrites.
    bulk_file = store::write_bulk(store_.dir(), outcome.realisation_id, rec ? rec->design_point_id : -1, *outcome.bulk);
  }
  store_.record(outcome, bulk_file);
  --running_;
  (outcome.ok ? done_ : failed_) += 1;
  if (progress_) progress_->finished(outcome.ok, running_);
  // The realisations with the same effective inputs: the same run, copied.
  if (const auto it = sharing_.find(outcome.realisation_id); it != sharing_.end())
    for (std::int64_t id : it->second)
      if (store_.record_shared(id, outcome.realisation_id)) {
        (outcome.ok ? done_ : failed_) += 1;
        if (progress_) progress_->finished(outcome.ok, running_);
      }
}

void StoreSink::tick() {
  if (progress_) progress_->tick();
}

}  // namespace sdgfrac::campaign
