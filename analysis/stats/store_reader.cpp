// Read-only snapshot of a campaign store through the SQLite C API.
#include "sdgfrac/analysis/store_reader.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>

namespace sdgfrac::analysis {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// sdgfrac::named_metrics order (include/sdgfrac/engine/realisation.hpp).
constexpr const char* known_metric_order[] = {"active_perforations",
                                              "crack_count",
                                              "microcracks",
                                              "branching_events",
                                              "fracture_length",
                                              "damage_weighted_length",
                                              "radial_reach",
                                              "breakdown_pressure",
                                              "input_work",
                                              "kinetic_energy",
                                              "strain_energy",
                                              "dissipated_energy",
                                              "energy_balance_error",
                                              "weakest_strength",
                                              "tents",
                                              "tetrahedra",
                                              "triangles",
                                              "simulated_time",
                                              "wall_time"};

struct Database {
  sqlite3* handle = nullptr;
  ~Database() {
    if (handle) sqlite3_close(handle);
  }
};

struct Statement {
  sqlite3_stmt* handle = nullptr;
  Statement(sqlite3* db, const std::string& sql) {
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &handle, nullptr) != SQLITE_OK)
      throw StoreError("store query failed (" + std::string(sqlite3_errmsg(db)) + "): " + sql);
  }
  ~Statement() { sqlite3_finalize(handle); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  bool step() {
    const int rc = sqlite3_step(handle);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    throw StoreError("store read failed: " + std::string(sqlite3_errmsg(sqlite3_db_handle(handle))));
  }
  bool null(int column) const { return sqlite3_column_type(handle, column) == SQLITE_NULL; }
  std::int64_t integer(int column) const { return sqlite3_column_int64(handle, column); }
  double real(int column) const { return null(column) ? nan : sqlite3_column_double(handle, column); }
  std::string text(int column) const {
    const auto* p = sqlite3_column_text(handle, column);
    return p ? reinterpret_cast<const char*>(p) : std::string();
  }
};

void execute(sqlite3* db, const char* sql) {
  char* message = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &message) != SQLITE_OK) {
    std::string m = message ? message : "unknown error";
    sqlite3_free(message);
    throw StoreError(std::string("store statement failed (") + m + "): " + sql);
  }
}

std::set<std::string> table_names(sqlite3* db) {
  std::set<std::string> names;
  Statement s(db, "SELECT name FROM sqlite_master WHERE type = 'table'");
  while (s.step()) names.insert(s.text(0));
  return names;
}

std::set<std::string> column_names(sqlite3* db, const std::string& table) {
  std::set<std::string> names;
  Statement s(db, "PRAGMA table_info(" + table + ")");
  while (s.step()) names.insert(s.text(1));
  return names;
}

CampaignInfo read_campaign(sqlite3* db) {
  CampaignInfo info;
  Statement s(db,
              "SELECT name, spec_path, spec_hash, CAST(master_seed AS TEXT), program_version, git_revision, "
              "created_at, realisations_per_point FROM campaign ORDER BY id LIMIT 1");
  if (s.step()) {
    info.present = true;
    info.name = s.text(0);
    info.spec_path = s.text(1);
    info.spec_hash = s.text(2);
    info.master_seed = s.text(3);
    info.program_version = s.text(4);
    info.git_revision = s.text(5);
    info.created_at = s.text(6);
    info.realisations_per_point = s.integer(7);
  }
  return info;
}

}  // namespace

double RealisationRecord::metric(const std::string& name) const {
  const auto it = metrics.find(name);
  return it == metrics.end() ? nan : it->second;
}

const DesignPointRecord* StoreSnapshot::design_point(int id) const {
  for (const auto& p : design_points)
    if (p.id == id) return &p;
  return nullptr;
}

StoreSnapshot read_store(const std::filesystem::path& directory) {
  namespace fs = std::filesystem;
  const fs::path file = directory / "campaign.sqlite";
  if (!fs::is_regular_file(file)) throw StoreError("no campaign.sqlite in " + directory.string());

  Database db;
  // Read only. A WAL database on a read-only file system without its -wal /
  // -shm files (a cleanly closed store) only opens immutable, which is exact
  // then: there is no WAL content and nothing can write.
  for (bool immutable : {false, true}) {
    if (db.handle) sqlite3_close(db.handle);
    db.handle = nullptr;
    const std::string name = immutable ? "file:" + file.string() + "?immutable=1" : file.string();
    if (sqlite3_open_v2(name.c_str(), &db.handle, SQLITE_OPEN_READONLY | (immutable ? SQLITE_OPEN_URI : 0), nullptr) !=
        SQLITE_OK)
      throw StoreError("cannot open " + file.string() + ": " +
                       (db.handle ? sqlite3_errmsg(db.handle) : "out of memory"));
    sqlite3_busy_timeout(db.handle, 10000);
    if (sqlite3_exec(db.handle, "SELECT COUNT(*) FROM sqlite_master", nullptr, nullptr, nullptr) == SQLITE_OK) break;
    const int code = sqlite3_errcode(db.handle) & 0xff;
    if (immutable || (code != SQLITE_CANTOPEN && code != SQLITE_READONLY))
      throw StoreError(file.string() + " cannot be read (" + sqlite3_errmsg(db.handle) +
                       "): damaged or not a campaign database");
  }
  // The structure of the file, before anything is read from it.
  {
    Statement check(db.handle, "PRAGMA quick_check(3)");
    std::string problems;
    while (check.step())
      if (check.text(0) != "ok") problems += (problems.empty() ? "" : "; ") + check.text(0);
    if (!problems.empty()) throw StoreError(file.string() + " is damaged (quick_check: " + problems + ")");
  }
  // One read transaction: a consistent snapshot while a campaign still writes.
  execute(db.handle, "BEGIN");

  StoreSnapshot store;
  store.directory = fs::absolute(directory).lexically_normal();
  const auto tables = table_names(db.handle);
  for (const char* required : {"design_points", "realisations"})
    if (!tables.count(required))
      throw StoreError(file.string() + " is not a campaign store: table '" + required + "' is missing");
  for (const char* optional : {"campaign", "design_point_factors", "metrics", "perforations"})
    if (!tables.count(optional)) store.missing_tables.push_back(optional);

  if (tables.count("campaign")) store.campaign = read_campaign(db.handle);

  {
    Statement s(db.handle, "SELECT id, label FROM design_points ORDER BY id");
    while (s.step()) store.design_points.push_back({static_cast<int>(s.integer(0)), s.text(1), {}});
  }
  std::set<std::string> factor_names;
  if (tables.count("design_point_factors")) {
    Statement s(db.handle, "SELECT design_point_id, name, value, text FROM design_point_factors");
    while (s.step()) {
      const int id = static_cast<int>(s.integer(0));
      for (auto& p : store.design_points)
        if (p.id == id) {
          FactorLevel level{s.real(2), s.text(3)};
          if (level.text.empty() && !std::isnan(level.value)) level.text = s.text(2);
          p.factors[s.text(1)] = level;
        }
      factor_names.insert(s.text(1));
    }
  }
  store.factor_names.assign(factor_names.begin(), factor_names.end());

  {
    const auto columns = column_names(db.handle, "realisations");
    const auto col = [&](const char* name) { return columns.count(name) ? std::string(name) : std::string("NULL"); };
    Statement s(db.handle, "SELECT id, design_point_id, realisation_index, status, " + col("failure_reason") + ", " +
                               col("host") + ", " + col("wall_time") + ", " + col("bulk_file") +
                               " FROM realisations ORDER BY design_point_id, realisation_index, id");
    while (s.step()) {
      RealisationRecord r;
      r.id = s.integer(0);
      r.design_point_id = static_cast<int>(s.integer(1));
      r.realisation_index = s.integer(2);
      r.status = s.text(3);
      r.failure_reason = s.text(4);
      r.host = s.text(5);
      r.wall_time = s.real(6);
      const fs::path bulk = s.null(7) || s.text(7).empty()
                                ? fs::path("bulk") / ("realisation_" + std::to_string(r.id) + ".h5")
                                : fs::path(s.text(7));
      r.bulk_file = bulk.is_absolute() ? bulk : (store.directory / bulk).lexically_normal();
      std::error_code ec;
      r.bulk_file_exists = fs::is_regular_file(r.bulk_file, ec);
      store.realisations.push_back(std::move(r));
    }
  }
  std::map<std::int64_t, std::size_t> by_id;
  for (std::size_t i = 0; i < store.realisations.size(); ++i) by_id[store.realisations[i].id] = i;

  if (tables.count("metrics")) {
    // The contract's order (sdgfrac::named_metrics) first, any other names after, sorted.
    std::vector<std::string> found;
    Statement names(db.handle, "SELECT DISTINCT name FROM metrics ORDER BY name");
    while (names.step()) found.push_back(names.text(0));
    for (const char* known : known_metric_order)
      if (std::find(found.begin(), found.end(), known) != found.end()) store.metric_names.push_back(known);
    for (const auto& name : found)
      if (std::find(store.metric_names.begin(), store.metric_names.end(), name) == store.metric_names.end())
        store.metric_names.push_back(name);
    Statement s(db.handle, "SELECT realisation_id, name, value FROM metrics");
    while (s.step()) {
      const auto it = by_id.find(s.integer(0));
      if (it != by_id.end()) store.realisations[it->second].metrics[s.text(1)] = s.real(2);
    }
  }
  if (tables.count("perforations")) {
    Statement s(db.handle,
                "SELECT realisation_id, perforation, active, fracture_length, radial_reach, activation_time "
                "FROM perforations ORDER BY realisation_id, perforation");
    while (s.step()) {
      const auto it = by_id.find(s.integer(0));
      if (it == by_id.end()) continue;
      store.realisations[it->second].perforations.push_back(
          {static_cast<int>(s.integer(1)), s.integer(2) != 0, s.real(3), s.real(4), s.real(5)});
    }
  }
  if (tables.count("sessions")) {
    Statement s(db.handle, "SELECT started_at, finished_at, host, ranks, workers FROM sessions ORDER BY id");
    while (s.step())
      store.sessions.push_back(
          {s.text(0), s.text(1), s.text(2), static_cast<int>(s.integer(3)), static_cast<int>(s.integer(4))});
  }
  if (tables.count("shard")) {
    Statement s(db.handle, "SELECT shard_index, shard_count FROM shard WHERE id = 1");
    if (s.step()) store.shard = std::pair{static_cast<int>(s.integer(0)), static_cast<int>(s.integer(1))};
  }
  if (tables.count("stopped_points")) {
    Statement s(db.handle, "SELECT design_point_id, realisations FROM stopped_points");
    while (s.step()) store.stopped_points[static_cast<int>(s.integer(0))] = s.integer(1);
  }
  execute(db.handle, "COMMIT");
  return store;
}

}  // namespace sdgfrac::analysis
