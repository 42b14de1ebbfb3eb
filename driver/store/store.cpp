#include "sdgfrac/store/store.hpp"

#include <sqlite3.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <stdexcept>

#include "sdgfrac/common/errors.hpp"

namespace sdgfrac::store {

namespace fs = std::filesystem;

namespace {

constexpr const char* schema = R"sql(
CREATE TABLE campaign (id INTEGER PRIMARY KEY CHECK (id = 1), name TEXT NOT NULL, spec_path TEXT, spec_text TEXT NOT NULL,
  spec_hash TEXT NOT NULL, master_seed INTEGER NOT NULL, program_version TEXT NOT NULL, git_revision TEXT NOT NULL,
  created_at TEXT NOT NULL, realisations_per_point INTEGER NOT NULL);
CREATE TABLE design_points (id INTEGER PRIMARY KEY, label TEXT NOT NULL);
CREATE TABLE design_point_factors (design_point_id INTEGER NOT NULL REFERENCES design_points(id), name TEXT NOT NULL,
  value REAL, text TEXT, PRIMARY KEY (design_point_id, name));
CREATE TABLE realisations (id INTEGER PRIMARY KEY, design_point_id INTEGER NOT NULL REFERENCES design_points(id),
  realisation_index INTEGER NOT NULL, status TEXT NOT NULL CHECK (status IN ('queued','running','done','failed')),
  parameters_json TEXT NOT NULL,
  seeds_json TEXT NOT NULL,
  host TEXT, rank INTEGER, started_at TEXT, finished_at TEXT, wall_time REAL, failure_reason TEXT, bulk_file TEXT,
  UNIQUE (design_point_id, realisation_index));
CREATE TABLE metrics (realisation_id INTEGER NOT NULL REFERENCES realisations(id), name TEXT NOT NULL, value REAL,
  PRIMARY KEY (realisation_id, name));
CREATE TABLE perforations (realisation_id INTEGER NOT NULL REFERENCES realisations(id), perforation INTEGER NOT NULL,
  active INTEGER NOT NULL, fracture_length REAL, radial_reach REAL, activation_time REAL,
  PRIMARY KEY (realisation_id, perforation));
CREATE TABLE sessions (id INTEGER PRIMARY KEY, started_at TEXT NOT NULL, finished_at TEXT, host TEXT,
  ranks INTEGER NOT NULL, workers INTEGER NOT NULL);
CREATE INDEX realisations_status ON realisations(status);
)sql";

[[noreturn]] void fail(sqlite3* db, const std::string& what) {
  throw std::runtime_error("store: " + what + ": " + (db ? sqlite3_errmsg(db) : "cannot open"));
}

void exec(sqlite3* db, const char* sql) {
  char* err = nullptr;
  if (sqlite3_exec(db, sql, nullptr, nullptr, &err) != SQLITE_OK) {
    std::string msg = err ? err : "?";
    sqlite3_free(err);
    std::string statement(sql);
    if (statement.size() > 60) statement = statement.substr(0, 57) + "...";
    throw std::runtime_error(std::string("store: ") + msg + " in: " + statement);
  }
}

/// A prepared statement with positional binding (1-based) and column reads.
class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) fail(db, std::string("prepare ") + sql);
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement(const Statement&) = delete;
  Statement& operator=(const Statement&) = delete;

  Statement& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(stmt_, i, v)); }
  Statement& bind(int i, int v) { return check(sqlite3_bind_int64(stmt_, i, v)); }
  Statement& bind(int i, const std::string& v) {
    return check(sqlite3_bind_text(stmt_, i, v.data(), static_cast<int>(v.size()), SQLITE_TRANSIENT));
  }
  Statement& bind_text_or_null(int i, const std::string& v) {
    return v.empty() ? check(sqlite3_bind_null(stmt_, i)) : bind(i, v);
  }
  /// NaN (not computed) is stored as NULL.
  Statement& bind_real(int i, double v) {
    return std::isnan(v) ? check(sqlite3_bind_null(stmt_, i)) : check(sqlite3_bind_double(stmt_, i, v));
  }
  Statement& bind(int i, std::optional<double> v) { return v ? bind_real(i, *v) : check(sqlite3_bind_null(stmt_, i)); }

  /// Steps once: true while a row is available.
  bool step() {
    const int rc = sqlite3_step(stmt_);
    if (rc == SQLITE_ROW) return true;
    if (rc == SQLITE_DONE) return false;
    fail(db_, "step");
  }
  void run() {
    while (step()) {
    }
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }
  void reset() {
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }

  bool is_null(int c) const { return sqlite3_column_type(stmt_, c) == SQLITE_NULL; }
  std::int64_t integer(int c) const { return sqlite3_column_int64(stmt_, c); }
  double real(int c) const { return is_null(c) ? std::nan("") : sqlite3_column_double(stmt_, c); }
  std::string text(int c) const {
    const auto* p = sqlite3_column_text(stmt_, c);
    return p ? std::string(reinterpret_cast<const char*>(p), sqlite3_column_bytes(stmt_, c)) : std::string();
  }

 private:
  Statement& check(int rc) {
    if (rc != SQLITE_OK) fail(db_, "bind");
    return *this;
  }
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

/// Commits on commit(), rolls back if destroyed first (an exception).
class Transaction {
 public:
  explicit Transaction(sqlite3* db) : db_(db) { exec(db_, "BEGIN IMMEDIATE"); }
  ~Transaction() {
    if (db_) sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
  }
  void commit() {
    exec(db_, "COMMIT");
    db_ = nullptr;
  }

 private:
  sqlite3* db_;
};

sqlite3* open_database(const fs::path& file, int flags) {
  sqlite3* db = nullptr;
  if (sqlite3_open_v2(file.c_str(), &db, flags, nullptr) != SQLITE_OK) {
    std::string msg = db ? sqlite3_errmsg(db) : "cannot open";
    sqlite3_close(db);
    throw std::runtime_error("store: cannot open " + file.string() + ": " + msg);
  }
  sqlite3_busy_timeout(db, 10000);
  exec(db, "PRAGMA journal_mode=WAL");
  exec(db, "PRAGMA synchronous=NORMAL");  // WAL + NORMAL: durable at checkpoints, never corrupt
  exec(db, "PRAGMA foreign_keys=ON");
  return db;
}

/// A damaged or foreign database file: exit status 2 with what SQLite found.
[[noreturn]] void refuse_damaged(const fs::path& dir, const std::string& what) {
  throw InputError(dir.string(), "store", "",
                   std::string(database_name) + " is damaged or not a campaign database (" + what +
                       "); restore it from a copy, or start over with `sdgfrac campaign SPEC --store DIR --new`");
}

/// PRAGMA quick_check (b-tree structure, record formats, NOT NULL / CHECK
/// constraints) and the campaign row; refuses a damaged store.
void check_integrity(sqlite3* db, const fs::path& dir) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db, "PRAGMA quick_check(3)", -1, &stmt, nullptr) != SQLITE_OK)
    refuse_damaged(dir, sqlite3_errmsg(db));
  std::string problems;
  int rc = 0;
  while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
    const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
    const std::string row = text ? text : "";
    if (row != "ok") problems += (problems.empty() ? "" : "; ") + row;
  }
  const std::string error = rc == SQLITE_DONE ? "" : sqlite3_errmsg(db);
  sqlite3_finalize(stmt);
  if (!error.empty()) refuse_damaged(dir, error);
  if (!problems.empty()) refuse_damaged(dir, "quick_check: " + problems);
  if (sqlite3_prepare_v2(db, "SELECT COUNT(*) FROM campaign", -1, &stmt, nullptr) != SQLITE_OK)
    refuse_damaged(dir, sqlite3_errmsg(db));
  rc = sqlite3_step(stmt);
  const bool one = rc == SQLITE_ROW && sqlite3_column_int64(stmt, 0) == 1;
  sqlite3_finalize(stmt);
  if (!one) refuse_damaged(dir, "no campaign row");
}

/// Opens for reading only. A WAL database on a read-only file system whose
/// -wal / -shm files are gone (a cleanly closed store) cannot be opened
/// that way; it is then opened immutable, which is exact because no WAL
/// content exists and nothing can write it.
sqlite3* open_read_only_database(const fs::path& file, const fs::path& dir) {
  for (bool immutable : {false, true}) {
    sqlite3* db = nullptr;
    const std::string name = immutable ? "file:" + file.string() + "?immutable=1" : file.string();
    const int flags = SQLITE_OPEN_READONLY | (immutable ? SQLITE_OPEN_URI : 0);
    if (sqlite3_open_v2(name.c_str(), &db, flags, nullptr) == SQLITE_OK) {
      sqlite3_busy_timeout(db, 10000);
      const int rc = sqlite3_exec(db, "SELECT COUNT(*) FROM sqlite_master", nullptr, nullptr, nullptr);
      if (rc == SQLITE_OK) return db;
      const int code = sqlite3_errcode(db) & 0xff;
      const std::string msg = sqlite3_errmsg(db);
      sqlite3_close(db);
      if (code == SQLITE_NOTADB || code == SQLITE_CORRUPT) refuse_damaged(dir, msg);
      if (!immutable && (code == SQLITE_CANTOPEN || code == SQLITE_READONLY)) continue;
      throw std::runtime_error("store: cannot read " + file.string() + ": " + msg);
    }
    sqlite3_close(db);
  }
  throw std::runtime_error("store: cannot open " + file.string() + " for reading");
}

RealisationRecord read_realisation(const Statement& s) {
  RealisationRecord r;
  r.id = s.integer(0);
  r.design_point_id = static_cast<int>(s.integer(1));
  r.realisation_index = static_cast<int>(s.integer(2));
  r.status = status_from_name(s.text(3));
  r.parameters_json = s.text(4);
  r.seeds_json = s.text(5);
  r.host = s.text(6);
  if (!s.is_null(7)) r.rank = static_cast<int>(s.integer(7));
  r.started_at = s.text(8);
  r.finished_at = s.text(9);
  if (!s.is_null(10)) r.wall_time = s.real(10);
  r.failure_reason = s.text(11);
  r.bulk_file = s.text(12);
  return r;
}

constexpr const char* realisation_columns =
    "SELECT id, design_point_id, realisation_index, status, parameters_json, seeds_json, host, rank, started_at, "
    "finished_at, wall_time, failure_reason, bulk_file FROM realisations";

}  // namespace

const char* status_name(Status s) {
  switch (s) {
    case Status::queued: return "queued";
    case Status::running: return "running";
    case Status::done: return "done";
    case Status::failed: return "failed";
  }
  return "?";
}

Status status_from_name(const std::string& s) {
  if (s == "queued") return Status::queued;
  if (s == "running") return Status::running;
  if (s == "done") return Status::done;
  if (s == "failed") return Status::failed;
  throw std::runtime_error("store: unknown status '" + s + "'");
}

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const auto t = std::chrono::system_clock::to_time_t(now);
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  char out[48];
  std::snprintf(out, sizeof out, "%s.%03dZ", buf, static_cast<int>(ms));
  return out;
}

bool Store::exists(const fs::path& dir) { return fs::is_regular_file(dir / database_name); }

Store::Store(fs::path dir, sqlite3* db) : dir_(std::move(dir)), db_(db) {}
Store::Store(Store&& o) noexcept : dir_(std::move(o.dir_)), db_(o.db_) { o.db_ = nullptr; }
Store& Store::operator=(Store&& o) noexcept {
  if (this != &o) {
    if (db_) sqlite3_close(db_);
    dir_ = std::move(o.dir_);
    db_ = o.db_;
    o.db_ = nullptr;
  }
  return *this;
}
Store::~Store() {
  if (db_) sqlite3_close(db_);
}

Store Store::create(const fs::path& dir, const CampaignRecord& c, const std::vector<DesignPointRecord>& points,
                    const std::vector<RealisationRecord>& realisations) {
  if (exists(dir)) throw std::logic_error("store: " + dir.string() + " already holds a campaign");
  fs::create_directories(dir);
  // Build the database under a temporary name and rename it into place, so
  // that a store either has its complete campaign definition or no database.
  const fs::path tmp = dir / creating_name;
  remove_half_made(dir);
  // A failure here (a full disk ...) leaves no half-made store behind.
  struct Cleanup {
    const fs::path& dir;
    bool armed = true;
    ~Cleanup() {
      if (armed) remove_half_made(dir);
    }
  } cleanup{dir};
  {
    sqlite3* raw = open_database(tmp, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE);
    Store s(dir, raw);
    exec(raw, schema);
    Transaction tx(raw);
    Statement ic(raw,
                 "INSERT INTO campaign (id, name, spec_path, spec_text, spec_hash, master_seed, program_version, "
                 "git_revision, created_at, realisations_per_point) VALUES (1, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
    ic.bind(1, c.name).bind_text_or_null(2, c.spec_path).bind(3, c.spec_text).bind(4, c.spec_hash);
    ic.bind(5, static_cast<std::int64_t>(c.master_seed)).bind(6, c.program_version).bind(7, c.git_revision);
    ic.bind(8, c.created_at).bind(9, c.realisations_per_point);
    ic.run();
    Statement ip(raw, "INSERT INTO design_points (id, label) VALUES (?, ?)");
    Statement ifc(raw, "INSERT INTO design_point_factors (design_point_id, name, value, text) VALUES (?, ?, ?, ?)");
    for (const auto& p : points) {
      ip.bind(1, p.id).bind(2, p.label);
      ip.run();
      for (const auto& f : p.factors) {
        ifc.bind(1, p.id).bind(2, f.name).bind(3, f.value).bind(4, f.text);
        ifc.run();
      }
    }
    Statement ir(raw,
                 "INSERT INTO realisations (id, design_point_id, realisation_index, status, parameters_json, "
                 "seeds_json) VALUES (?, ?, ?, 'queued', ?, ?)");
    for (const auto& r : realisations) {
      ir.bind(1, r.id).bind(2, r.design_point_id).bind(3, r.realisation_index).bind(4, r.parameters_json);
      ir.bind(5, r.seeds_json);
      ir.run();
    }
    tx.commit();
    exec(raw, "PRAGMA wal_checkpoint(TRUNCATE)");
    exec(raw, "PRAGMA journal_mode=DELETE");  // fold the WAL in before the rename
  }
  fs::rename(tmp, dir / database_name);
  cleanup.armed = false;
  fs::create_directories(dir / "bulk");
  return open(dir);
}

void remove_half_made(const fs::path& dir) {
  std::error_code ignored;
  for (const char* suffix : {"", "-wal", "-shm", "-journal"})
    fs::remove(dir / (std::string(creating_name) + suffix), ignored);
}

Store Store::open(const fs::path& dir) {
  if (!exists(dir))
    throw InputError(dir.string(), "store", "", "no campaign store here (no " + std::string(database_name) + ")");
  sqlite3* db = nullptr;
  try {
    db = open_database(dir / database_name, SQLITE_OPEN_READWRITE);
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    if (what.find("not a database") != std::string::npos || what.find("malformed") != std::string::npos)
      refuse_damaged(dir, what);
    throw;
  }
  Store s(dir, db);
  check_integrity(db, dir);
  return s;
}

Store Store::open_read_only(const fs::path& dir) {
  if (!exists(dir))
    throw InputError(dir.string(), "store", "", "no campaign store here (no " + std::string(database_name) + ")");
  Store s(dir, open_read_only_database(dir / database_name, dir));
  check_integrity(s.db_, dir);
  return s;
}

CampaignRecord Store::campaign() const {
  Statement s(db_,
              "SELECT name, spec_path, spec_text, spec_hash, master_seed, program_version, git_revision, created_at, "
              "realisations_per_point FROM campaign WHERE id = 1");
  if (!s.step()) throw std::runtime_error("store: no campaign row");
  CampaignRecord c;
  c.name = s.text(0);
  c.spec_path = s.text(1);
  c.spec_text = s.text(2);
  c.spec_hash = s.text(3);
  c.master_seed = static_cast<std::uint64_t>(s.integer(4));
  c.program_version = s.text(5);
  c.git_revision = s.text(6);
  c.created_at = s.text(7);
  c.realisations_per_point = static_cast<int>(s.integer(8));
  return c;
}

std::vector<DesignPointRecord> Store::design_points() const {
  std::vector<DesignPointRecord> out;
  Statement s(db_, "SELECT id, label FROM design_points ORDER BY id");
  while (s.step()) out.push_back({static_cast<int>(s.integer(0)), s.text(1), {}});
  Statement f(db_,
              "SELECT design_point_id, name, value, text FROM design_point_factors ORDER BY design_point_id, rowid");
  while (f.step()) {
    const int id = static_cast<int>(f.integer(0));
    for (auto& p : out)
      if (p.id == id) {
        FactorRecord r{f.text(1), std::nullopt, f.text(3)};
        if (!f.is_null(2)) r.value = f.real(2);
        p.factors.push_back(std::move(r));
      }
  }
  return out;
}

std::vector<RealisationRecord> Store::realisations() const {
  std::vector<RealisationRecord> out;
  Statement s(db_, (std::string(realisation_columns) + " ORDER BY id").c_str());
  while (s.step()) out.push_back(read_realisation(s));
  return out;
}

std::vector<RealisationRecord> Store::realisations_of(int design_point_id) const {
  std::vector<RealisationRecord> out;
  Statement s(db_,
              (std::string(realisation_columns) + " WHERE design_point_id = ? ORDER BY realisation_index").c_str());
  s.bind(1, design_point_id);
  while (s.step()) out.push_back(read_realisation(s));
  return out;
}

std::optional<RealisationRecord> Store::realisation(std::int64_t id) const {
  Statement s(db_, (std::string(realisation_columns) + " WHERE id = ?").c_str());
  s.bind(1, id);
  if (!s.step()) return std::nullopt;
  return read_realisation(s);
}

std::vector<std::pair<std::string, double>> Store::metrics(std::int64_t id) const {
  std::vector<std::pair<std::string, double>> out;
  Statement s(db_, "SELECT name, value FROM metrics WHERE realisation_id = ? ORDER BY rowid");
  s.bind(1, id);
  while (s.step()) out.emplace_back(s.text(0), s.real(1));
  return out;
}

std::vector<PerforationRow> Store::perforations(std::int64_t id) const {
  std::vector<PerforationRow> out;
  Statement s(db_,
              "SELECT perforation, active, fracture_length, radial_reach, activation_time FROM perforations "
              "WHERE realisation_id = ? ORDER BY perforation");
  s.bind(1, id);
  while (s.step()) out.push_back({static_cast<int>(s.integer(0)), s.integer(1) != 0, s.real(2), s.real(3), s.real(4)});
  return out;
}

std::vector<SessionRecord> Store::sessions() const {
  std::vector<SessionRecord> out;
  Statement s(db_, "SELECT id, started_at, finished_at, host, ranks, workers FROM sessions ORDER BY id");
  while (s.step())
    out.push_back({s.integer(0), s.text(1), s.text(2), s.text(3), static_cast<int>(s.integer(4)),
                   static_cast<int>(s.integer(5))});
  return out;
}

int Store::requeue_running() {
  Transaction tx(db_);
  exec(db_, "DELETE FROM metrics WHERE realisation_id IN (SELECT id FROM realisations WHERE status = 'running')");
  exec(db_, "DELETE FROM perforations WHERE realisation_id IN (SELECT id FROM realisations WHERE status = 'running')");
  exec(db_,
       "UPDATE realisations SET status = 'queued', host = NULL, rank = NULL, started_at = NULL, finished_at = NULL, "
       "wall_time = NULL, failure_reason = NULL, bulk_file = NULL WHERE status = 'running'");
  const int n = sqlite3_changes(db_);
  tx.commit();
  return n;
}

int Store::requeue_failed() {
  Transaction tx(db_);
  exec(db_, "DELETE FROM metrics WHERE realisation_id IN (SELECT id FROM realisations WHERE status = 'failed')");
  exec(db_, "DELETE FROM perforations WHERE realisation_id IN (SELECT id FROM realisations WHERE status = 'failed')");
  exec(db_,
       "UPDATE realisations SET status = 'queued', host = NULL, rank = NULL, started_at = NULL, finished_at = NULL, "
       "wall_time = NULL, failure_reason = NULL, bulk_file = NULL WHERE status = 'failed'");
  const int n = sqlite3_changes(db_);
  tx.commit();
  return n;
}

void Store::mark_running(std::int64_t id, const std::string& host, int rank, const std::string& started_at) {
  Statement s(db_, "UPDATE realisations SET status = 'running', host = ?, rank = ?, started_at = ? WHERE id = ?");
  s.bind(1, host).bind(2, rank).bind(3, started_at).bind(4, id);
  s.run();
}

void Store::record(const Outcome& o, const std::string& bulk_file) {
  Transaction tx(db_);
  {
    Statement d1(db_, "DELETE FROM metrics WHERE realisation_id = ?");
    d1.bind(1, o.realisation_id);
    d1.run();
    Statement d2(db_, "DELETE FROM perforations WHERE realisation_id = ?");
    d2.bind(1, o.realisation_id);
    d2.run();
  }
  Statement u(db_,
              "UPDATE realisations SET status = ?, host = ?, rank = ?, started_at = ?, finished_at = ?, wall_time = ?, "
              "failure_reason = ?, bulk_file = ? WHERE id = ?");
  u.bind(1, std::string(o.ok ? "done" : "failed")).bind(2, o.host).bind(3, o.rank).bind(4, o.started_at);
  u.bind(5, o.finished_at).bind_real(6, o.wall_time).bind_text_or_null(7, o.failure_reason);
  u.bind_text_or_null(8, bulk_file).bind(9, o.realisation_id);
  u.run();
  if (sqlite3_changes(db_) != 1) throw std::runtime_error("store: no realisation " + std::to_string(o.realisation_id));
  Statement im(db_, "INSERT INTO metrics (realisation_id, name, value) VALUES (?, ?, ?)");
  for (const auto& [name, value] : o.metrics) {
    im.bind(1, o.realisation_id).bind(2, name).bind_real(3, value);
    im.run();
  }
  Statement ip(db_,
               "INSERT INTO perforations (realisation_id, perforation, active, fracture_length, radial_reach, "
               "activation_time) VALUES (?, ?, ?, ?, ?, ?)");
  for (const auto& p : o.perforations) {
    ip.bind(1, o.realisation_id).bind(2, p.perforation).bind(3, p.active ? 1 : 0).bind_real(4, p.fracture_length);
    ip.bind_real(5, p.radial_reach).bind_real(6, p.activation_time);
    ip.run();
  }
  tx.commit();
}

bool Store::record_shared(std::int64_t id, std::int64_t same_as) {
  const auto first = realisation(same_as);
  if (!first || (first->status != Status::done && first->status != Status::failed)) return false;
  exec(db_,
       "CREATE TABLE IF NOT EXISTS shared_runs (realisation_id INTEGER PRIMARY KEY REFERENCES realisations(id), "
       "same_run_as INTEGER NOT NULL REFERENCES realisations(id))");
  Transaction tx(db_);
  const char* steps[] = {
      "DELETE FROM metrics WHERE realisation_id = ?1 AND ?2 = ?2",  // (every statement binds both)
      "DELETE FROM perforations WHERE realisation_id = ?1 AND ?2 = ?2",
      "UPDATE realisations SET (status, host, rank, started_at, finished_at, wall_time, failure_reason, bulk_file) = "
      "(SELECT status, host, rank, started_at, finished_at, 0, failure_reason, bulk_file FROM realisations WHERE id = "
      "?2) "
      "WHERE id = ?1",
      "INSERT INTO metrics (realisation_id, name, value) SELECT ?1, name, value FROM metrics WHERE realisation_id = ?2",
      "INSERT INTO perforations (realisation_id, perforation, active, fracture_length, radial_reach, activation_time) "
      "SELECT ?1, perforation, active, fracture_length, radial_reach, activation_time FROM perforations "
      "WHERE realisation_id = ?2",
      "INSERT OR REPLACE INTO shared_runs (realisation_id, same_run_as) VALUES (?1, ?2)"};
  for (const char* sql : steps) {
    Statement s(db_, sql);
    s.bind(1, id).bind(2, same_as);
    s.run();
  }
  tx.commit();
  return true;
}

std::map<std::int64_t, std::int64_t> Store::shared_runs() const {
  std::map<std::int64_t, std::int64_t> out;
  Statement t(db_, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = 'shared_runs'");
  if (!t.step() || t.integer(0) == 0) return out;
  Statement s(db_, "SELECT realisation_id, same_run_as FROM shared_runs ORDER BY realisation_id");
  while (s.step()) out[s.integer(0)] = s.integer(1);
  return out;
}

namespace {
bool has_table(sqlite3* db, const char* name) {
  Statement t(db, "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = ?");
  t.bind(1, std::string(name));
  return t.step() && t.integer(0) > 0;
}
}  // namespace

std::optional<std::pair<int, int>> Store::shard() const {
  if (!has_table(db_, "shard")) return std::nullopt;
  Statement s(db_, "SELECT shard_index, shard_count FROM shard WHERE id = 1");
  if (!s.step()) return std::nullopt;
  return std::pair{static_cast<int>(s.integer(0)), static_cast<int>(s.integer(1))};
}

void Store::set_shard(int index, int count) {
  exec(db_,
       "CREATE TABLE IF NOT EXISTS shard (id INTEGER PRIMARY KEY CHECK (id = 1), shard_index INTEGER NOT NULL, "
       "shard_count INTEGER NOT NULL)");
  Statement s(db_, "INSERT OR REPLACE INTO shard (id, shard_index, shard_count) VALUES (1, ?, ?)");
  s.bind(1, index).bind(2, count);
  s.run();
}

std::map<int, int> Store::stopped_points() const {
  std::map<int, int> out;
  if (!has_table(db_, "stopped_points")) return out;
  Statement s(db_, "SELECT design_point_id, realisations FROM stopped_points ORDER BY design_point_id");
  while (s.step()) out[static_cast<int>(s.integer(0))] = static_cast<int>(s.integer(1));
  return out;
}

void Store::set_stopped(int design_point_id, int count) {
  exec(db_,
       "CREATE TABLE IF NOT EXISTS stopped_points (design_point_id INTEGER PRIMARY KEY REFERENCES "
       "design_points(id), realisations INTEGER NOT NULL)");
  if (count <= 0) {
    Statement s(db_, "DELETE FROM stopped_points WHERE design_point_id = ?");
    s.bind(1, design_point_id);
    s.run();
    return;
  }
  Statement s(db_, "INSERT OR REPLACE INTO stopped_points (design_point_id, realisations) VALUES (?, ?)");
  s.bind(1, design_point_id).bind(2, count);
  s.run();
}

std::int64_t Store::begin_session(const SessionRecord& r) {
  Statement s(db_, "INSERT INTO sessions (started_at, host, ranks, workers) VALUES (?, ?, ?, ?)");
  s.bind(1, r.started_at).bind(2, r.host).bind(3, r.ranks).bind(4, r.workers);
  s.run();
  return sqlite3_last_insert_rowid(db_);
}

void Store::end_session(std::int64_t id, const std::string& finished_at) {
  Statement s(db_, "UPDATE sessions SET finished_at = ? WHERE id = ?");
  s.bind(1, finished_at).bind(2, id);
  s.run();
}

}  // namespace sdgfrac::store
