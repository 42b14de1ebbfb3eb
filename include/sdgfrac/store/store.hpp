#pragma once
// The campaign store (docs/design.md, "Campaigns and store", schema in docs/store.md): DIR/campaign.sqlite
// in WAL mode and DIR/bulk/realisation_<id>.{h5,xdmf}. Every change is one
// SQLite transaction, and a realisation's results (status, metrics,
// perforation rows, bulk file name) are committed together, so a killed run
// leaves a consistent store: realisations are queued, running (in flight when
// it died; redone on resume), done or failed.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sdgfrac/store/outcome.hpp"

struct sqlite3;

namespace sdgfrac::store {

inline constexpr const char* database_name = "campaign.sqlite";
/// The database while Store::create builds it (renamed to database_name last).
inline constexpr const char* creating_name = "campaign.sqlite.creating";

/// Removes what an interrupted Store::create left (campaign.sqlite.creating*).
void remove_half_made(const std::filesystem::path& dir);

struct CampaignRecord {
  std::string name;
  std::string spec_path;
  std::string spec_text;
  std::string spec_hash;
  std::uint64_t master_seed = 0;
  std::string program_version;
  std::string git_revision;
  std::string created_at;
  int realisations_per_point = 0;
};

struct FactorRecord {
  std::string name;
  std::optional<double> value;  ///< SI value of a numeric factor
  std::string text;             ///< as written ("10us", "weibull")
};

struct DesignPointRecord {
  int id = 0;
  std::string label;
  std::vector<FactorRecord> factors;
};

enum class Status { queued, running, done, failed };
const char* status_name(Status s);
Status status_from_name(const std::string& s);

struct RealisationRecord {
  std::int64_t id = 0;
  int design_point_id = 0;
  int realisation_index = 0;
  Status status = Status::queued;
  std::string parameters_json;
  std::string seeds_json;
  std::string host;
  std::optional<int> rank;
  std::string started_at, finished_at;
  std::optional<double> wall_time;
  std::string failure_reason;
  std::string bulk_file;
};

/// One invocation of `sdgfrac campaign` on the store (additive table `sessions`).
struct SessionRecord {
  std::int64_t id = 0;
  std::string started_at, finished_at, host;
  int ranks = 1;
  int workers = 1;  ///< concurrent realisations in total
};

class Store {
 public:
  /// True when DIR holds a campaign database.
  static bool exists(const std::filesystem::path& dir);
  /// Creates DIR (and DIR/bulk), the schema, and the campaign, design point
  /// and queued realisation rows in one transaction, under creating_name,
  /// renamed into place last; on failure nothing of it is left. DIR must not
  /// hold a store.
  static Store create(const std::filesystem::path& dir, const CampaignRecord& campaign,
                      const std::vector<DesignPointRecord>& design_points,
                      const std::vector<RealisationRecord>& realisations);
  /// Opens an existing store for reading and writing; throws InputError when
  /// DIR holds none or its database fails PRAGMA quick_check.
  static Store open(const std::filesystem::path& dir);
  /// Opens an existing store for reading only (status, rerun): works on a
  /// read-only file system. Same checks as open().
  static Store open_read_only(const std::filesystem::path& dir);

  Store(Store&&) noexcept;
  Store& operator=(Store&&) noexcept;
  ~Store();

  const std::filesystem::path& dir() const { return dir_; }

  CampaignRecord campaign() const;
  std::vector<DesignPointRecord> design_points() const;
  std::vector<RealisationRecord> realisations() const;
  std::optional<RealisationRecord> realisation(std::int64_t id) const;
  /// The realisations of one design point, by realisation index.
  std::vector<RealisationRecord> realisations_of(int design_point_id) const;
  /// Metrics of a realisation in stored order; NULL read back as NaN.
  std::vector<std::pair<std::string, double>> metrics(std::int64_t id) const;
  std::vector<PerforationRow> perforations(std::int64_t id) const;
  std::vector<SessionRecord> sessions() const;

  /// Realisations left 'running' by a killed run go back to 'queued'
  /// (their partial rows, if any, are removed). Returns how many.
  int requeue_running();
  /// 'failed' -> 'queued' (for --retry-failed). Returns how many.
  int requeue_failed();
  void mark_running(std::int64_t id, const std::string& host, int rank, const std::string& started_at);
  /// Records a finished realisation (done or failed) in one transaction.
  void record(const Outcome& outcome, const std::string& bulk_file);
  /// Realisation `id` is the same run as `same_as` (identical effective
  /// inputs; campaign/shared_runs.hpp): in one transaction, its row takes
  /// same_as's status, host, times, failure reason and bulk file (wall_time
  /// 0: nothing ran), its metric and perforation rows are copies of
  /// same_as's, and the additive table shared_runs records the pair. Does
  /// nothing (returns false) while same_as is not finished.
  bool record_shared(std::int64_t id, std::int64_t same_as);
  /// The recorded pairs (id -> same_as); empty for a store without the table.
  std::map<std::int64_t, std::int64_t> shared_runs() const;

  /// The shard this store runs (`sdgfrac campaign --shard i/n`): (i, n), or
  /// nullopt for a whole campaign (additive table `shard`).
  std::optional<std::pair<int, int>> shard() const;
  void set_shard(int index, int count);

  /// Design points the precision target stopped (docs/campaigns.md): id ->
  /// the realisation count it stopped at (additive table `stopped_points`).
  std::map<int, int> stopped_points() const;
  /// Records (or, with count 0, removes) the stop of a design point.
  void set_stopped(int design_point_id, int count);

  std::int64_t begin_session(const SessionRecord& session);
  void end_session(std::int64_t id, const std::string& finished_at);

 private:
  Store(std::filesystem::path dir, sqlite3* db);
  std::filesystem::path dir_;
  sqlite3* db_ = nullptr;
};

/// Current UTC time as ISO 8601 with milliseconds ("2026-12-13T16:05:00.123Z").
std::string utc_now();

}  // namespace sdgfrac::store
