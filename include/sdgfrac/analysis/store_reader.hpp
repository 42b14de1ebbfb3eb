#pragma once
// Read-only snapshot of a campaign store (docs/store.md): campaign.sqlite
// (campaign, design_points, design_point_factors, realisations, metrics,
// perforations) plus the location of each realisation's HDF5 bulk file. Works
// on a finished store and on one a campaign is still writing (WAL readers see
// one consistent transaction). NULL metrics read as NaN.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sdgfrac/store/perforation_row.hpp"

namespace sdgfrac::analysis {

/// The store is unreadable or not a campaign store (missing file or tables).
struct StoreError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CampaignInfo {
  bool present = false;  ///< false when the campaign table has no row
  std::string name, spec_path, spec_hash, program_version, git_revision, created_at;
  std::string master_seed;  ///< decimal (uint64 stored as INTEGER)
  std::int64_t realisations_per_point = 0;
};

/// One grid factor's level at a design point: numeric value (NaN if none) and text.
struct FactorLevel {
  double value = 0.0;
  std::string text;
};

struct DesignPointRecord {
  int id = 0;
  std::string label;
  std::map<std::string, FactorLevel> factors;
};

/// A row of the perforations table; NaN where NULL. The store's own type.
using PerforationRecord = store::PerforationRow;

struct RealisationRecord {
  std::int64_t id = 0;
  int design_point_id = 0;
  std::int64_t realisation_index = 0;
  std::string status;  ///< queued, running, done, failed
  std::string failure_reason;
  std::string host;
  double wall_time = 0.0;           ///< NaN when NULL
  std::filesystem::path bulk_file;  ///< absolute; the contract's default path when the column is NULL
  bool bulk_file_exists = false;
  std::map<std::string, double> metrics;        ///< rows present in `metrics`; NULL -> NaN
  std::vector<PerforationRecord> perforations;  ///< sorted by perforation index

  /// Metric value, NaN when the row is absent or NULL.
  double metric(const std::string& name) const;
  bool done() const { return status == "done"; }
};

/// One `sdgfrac campaign` invocation on the store (table sessions).
struct SessionInfo {
  std::string started_at, finished_at, host;  ///< finished_at empty: running or killed
  int ranks = 1;
  int workers = 1;
};

struct StoreSnapshot {
  std::filesystem::path directory;
  CampaignInfo campaign;
  std::vector<DesignPointRecord> design_points;  ///< by id
  std::vector<RealisationRecord> realisations;   ///< by (design point, realisation index)
  std::vector<std::string> factor_names;         ///< sorted, union over design points
  std::vector<std::string> metric_names;         ///< in the order the store lists them
  std::vector<std::string> missing_tables;       ///< optional tables absent from the file
  /// Design points the precision target stopped: id -> the count it stopped
  /// at (table stopped_points, docs/campaigns.md); their realisations from
  /// that index on stay queued, not needed.
  std::map<int, std::int64_t> stopped_points;
  std::vector<SessionInfo> sessions;  ///< by id
  /// The shard (i, n) of a `--shard i/n` store (table shard); none for a whole campaign.
  std::optional<std::pair<int, int>> shard;

  const DesignPointRecord* design_point(int id) const;
};

/// Reads DIR/campaign.sqlite. Throws StoreError when the file is absent or
/// lacks the design_points / realisations tables.
StoreSnapshot read_store(const std::filesystem::path& directory);

}  // namespace sdgfrac::analysis
