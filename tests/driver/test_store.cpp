// The store contract (docs/store.md): schema, transactional records, NaN as
// NULL, requeue of interrupted realisations, bulk HDF5 layout, MPI codec.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "sdgfrac/analysis/store_reader.hpp"
#include "sdgfrac/campaign/summary.hpp"
#include "sdgfrac/io/hdf5_file.hpp"
#include "sdgfrac/store/bulk.hpp"
#include "sdgfrac/store/outcome.hpp"
#include "sdgfrac/store/store.hpp"

using namespace sdgfrac::store;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("sdgfrac_store_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

Store make_store(const fs::path& dir) {
  CampaignRecord c;
  c.name = "t";
  c.spec_text = "[campaign]\n";
  c.spec_hash = "abc";
  c.master_seed = 5;
  c.program_version = "0";
  c.git_revision = "g";
  c.created_at = utc_now();
  c.realisations_per_point = 2;
  std::vector<DesignPointRecord> points{{0, "a", {{"loading.ramp_time", 1e-5, "10us"}}},
                                        {1, "b", {{"nucleation.model", std::nullopt, "weibull"}}}};
  std::vector<RealisationRecord> rs;
  for (int i = 0; i < 4; ++i) {
    RealisationRecord r;
    r.id = i + 1;
    r.design_point_id = i / 2;
    r.realisation_index = i % 2;
    r.parameters_json = "{}";
    r.seeds_json = "{\"strength\": \"1\", \"mesh\": \"0\", \"sample\": \"2\"}";
    rs.push_back(r);
  }
  return Store::create(dir, c, points, rs);
}

Outcome done_outcome(std::int64_t id) {
  Outcome o;
  o.realisation_id = id;
  o.ok = true;
  o.host = "h";
  o.rank = 1;
  o.started_at = utc_now();
  o.finished_at = utc_now();
  o.wall_time = 0.25;
  o.metrics = {{"active_perforations", 2}, {"breakdown_pressure", std::nan("")}, {"fracture_length", 0.1 + 0.2}};
  o.perforations = {{0, true, 0.5, 0.6, 1e-4}, {1, false, 0, 0, std::nan("")}};
  return o;
}

std::string scalar(const fs::path& db, const std::string& sql) {
  sqlite3* h = nullptr;
  sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(h, sql.c_str(), -1, &s, nullptr);
  std::string out;
  if (sqlite3_step(s) == SQLITE_ROW && sqlite3_column_text(s, 0))
    out = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
  sqlite3_finalize(s);
  sqlite3_close(h);
  return out;
}

}  // namespace

TEST(Store, CreatesTheContractTablesInWalMode) {
  const auto dir = fresh_dir("schema");
  auto store = make_store(dir);
  const auto db = dir / "campaign.sqlite";
  EXPECT_EQ(scalar(db, "PRAGMA journal_mode"), "wal");
  for (const char* t : {"campaign", "design_points", "design_point_factors", "realisations", "metrics", "perforations"})
    EXPECT_EQ(scalar(db, std::string("SELECT COUNT(*) FROM sqlite_master WHERE type='table' AND name='") + t + "'"),
              "1")
        << t;
  EXPECT_EQ(scalar(db, "SELECT COUNT(*) FROM realisations WHERE status='queued'"), "4");
  EXPECT_EQ(scalar(db, "SELECT value IS NULL FROM design_point_factors WHERE name='nucleation.model'"), "1");
  EXPECT_TRUE(fs::is_directory(dir / "bulk"));
  fs::remove_all(dir);
}

TEST(Store, RecordStoresMetricsExactlyAndNaNAsNull) {
  const auto dir = fresh_dir("record");
  auto store = make_store(dir);
  store.mark_running(3, "h", 1, utc_now());
  store.record(done_outcome(3), "bulk/realisation_3.h5");
  const auto m = store.metrics(3);
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].first, "active_perforations");
  EXPECT_TRUE(std::isnan(m[1].second));
  EXPECT_EQ(m[2].second, 0.1 + 0.2);  // bit for bit, not 0.3
  EXPECT_EQ(scalar(dir / "campaign.sqlite", "SELECT value IS NULL FROM metrics WHERE name='breakdown_pressure'"), "1");
  const auto p = store.perforations(3);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_TRUE(p[0].active);
  EXPECT_TRUE(std::isnan(p[1].activation_time));
  const auto r = store.realisation(3);
  EXPECT_EQ(r->status, Status::done);
  EXPECT_EQ(r->bulk_file, "bulk/realisation_3.h5");
  EXPECT_EQ(*r->wall_time, 0.25);
  // Recording again replaces, never duplicates.
  store.record(done_outcome(3), "");
  EXPECT_EQ(store.metrics(3).size(), 3u);
  fs::remove_all(dir);
}

TEST(Store, AFailedRecordLeavesNoPartialRows) {
  const auto dir = fresh_dir("rollback");
  auto store = make_store(dir);
  auto o = done_outcome(2);
  o.metrics.push_back({"active_perforations", 1});  // duplicate name: violates the primary key mid-transaction
  EXPECT_ANY_THROW(store.record(o, ""));
  EXPECT_TRUE(store.metrics(2).empty());
  EXPECT_TRUE(store.perforations(2).empty());
  EXPECT_EQ(store.realisation(2)->status, Status::queued);
  fs::remove_all(dir);
}

TEST(Store, InterruptedRealisationsGoBackToTheQueue) {
  const auto dir = fresh_dir("requeue");
  {
    auto store = make_store(dir);
    store.mark_running(1, "h", 0, utc_now());
    store.mark_running(2, "h", 0, utc_now());
    store.record(done_outcome(2), "");
  }  // "killed" with 1 running
  auto store = Store::open(dir);
  EXPECT_EQ(store.requeue_running(), 1);
  std::map<Status, int> counts;
  for (const auto& r : store.realisations()) ++counts[r.status];
  EXPECT_EQ(counts[Status::queued], 3);
  EXPECT_EQ(counts[Status::done], 1);
  EXPECT_EQ(counts[Status::running], 0);
  fs::remove_all(dir);
}

TEST(Store, PointSummariesCountByStatusFromTheReadOnlyReader) {
  const auto dir = fresh_dir("summary");
  auto store = make_store(dir);
  store.record(done_outcome(1), "");
  auto f = done_outcome(2);
  f.ok = false;
  f.metrics.clear();
  f.perforations.clear();
  f.failure_reason = "exception: boom";
  store.record(f, "");
  // Read back by the one read-only reader (analysis::read_store), as status does.
  const auto s = sdgfrac::campaign::point_summaries(sdgfrac::analysis::read_store(dir));
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].done, 1);
  EXPECT_EQ(s[0].failed, 1);
  EXPECT_EQ(s[1].queued, 2);
  EXPECT_DOUBLE_EQ(s[0].mean_active, 2.0);
  EXPECT_DOUBLE_EQ(s[0].mean_wall_time, 0.25);
  EXPECT_TRUE(std::isnan(s[1].mean_active));
  EXPECT_EQ(store.realisation(2)->failure_reason, "exception: boom");
  // A stop (precision target) at 1 makes design point 1's second realisation not needed.
  store.set_stopped(1, 1);
  const auto t = sdgfrac::campaign::point_summaries(sdgfrac::analysis::read_store(dir));
  EXPECT_EQ(t[1].stopped_at, 1);
  EXPECT_EQ(t[1].queued, 1);
  EXPECT_EQ(t[1].not_needed, 1);
  fs::remove_all(dir);
}

TEST(Store, OutcomeSurvivesTheMpiEncodingUnchanged) {
  auto o = done_outcome(9);
  BulkData b;
  b.vertices = {0, 0, 1, 0, 0, 1};
  b.triangles = {0, 1, 2};
  b.edge_vertices = {0, 1, 1, 2, 2, 0};
  b.edge_tags = {1, 0, 3};
  b.strength = {1e6, 2e6, 3e6};
  b.crack_edges = {1, 2};
  b.crack_damage = {0.99};
  b.crack_opening = {1e-5};
  b.crack_damaged_at = {-1.0};
  b.crack_perforation = {-1};
  b.energy_time = {0, 1e-5};
  b.energy_input_work = b.energy_kinetic = b.energy_strain = b.energy_dissipated = {0, 1};
  b.growth_edge = {1};
  b.growth_vertex = {2};
  b.growth_from_vertex = {-1};
  b.growth_at_tip = {0};
  b.growth_time = {3e-6};
  b.growth_crack_angle = {0.5};
  b.growth_misalignment = {0.1};
  b.growth_effective_stress = {3.1e6};
  b.jump_time = {1e-6, 2e-6};
  b.jump_limit = {4, 6};
  b.jump_landing = {-1.0, 5e-6};
  o.bulk = b;
  const auto bytes = encode(o);
  const auto back = decode(bytes);
  EXPECT_EQ(back.realisation_id, 9);
  ASSERT_EQ(back.metrics.size(), o.metrics.size());
  EXPECT_EQ(back.metrics[2].second, o.metrics[2].second);
  EXPECT_TRUE(std::isnan(back.metrics[1].second));
  EXPECT_EQ(back.perforations[0].activation_time, 1e-4);
  ASSERT_TRUE(back.bulk);
  EXPECT_EQ(back.bulk->strength, b.strength);
  EXPECT_EQ(back.bulk->crack_perforation, b.crack_perforation);
  EXPECT_EQ(back.bulk->crack_damaged_at, b.crack_damaged_at);
  EXPECT_EQ(back.bulk->growth_from_vertex, b.growth_from_vertex);
  EXPECT_EQ(back.bulk->growth_misalignment, b.growth_misalignment);
  EXPECT_EQ(back.bulk->growth_effective_stress, b.growth_effective_stress);
  EXPECT_EQ(back.bulk->jump_time, b.jump_time);
  EXPECT_EQ(back.bulk->jump_limit, b.jump_limit);
  EXPECT_EQ(back.bulk->jump_landing, b.jump_landing);
  std::vector<char> truncated(bytes.begin(), bytes.end() - 3);
  EXPECT_THROW(decode(truncated), std::runtime_error);
}

TEST(Store, BulkFileHasTheContractLayoutAndXdmfReferencesIt) {
  const auto dir = fresh_dir("bulk");
  fs::create_directories(dir);
  BulkData b;
  b.vertices = {0, 0, 1, 0, 0, 1, 1, 1};
  b.triangles = {0, 1, 2, 1, 3, 2};
  b.edge_vertices = {0, 1, 1, 2, 2, 0, 1, 3, 3, 2};
  b.edge_tags = {1, 0, 1, 1, 1};
  b.strength = {1, 2, 3, 4};
  b.crack_edges = {1, 2};
  b.crack_damage = {1.0};
  b.crack_opening = {2e-5};
  b.crack_damaged_at = {3.5e-6};
  b.crack_perforation = {0};
  b.growth_edge = {1};
  b.growth_vertex = {1};
  b.growth_from_vertex = {-1};
  b.growth_at_tip = {0};
  b.growth_time = {4e-6};
  b.growth_crack_angle = {2.0};
  b.growth_misalignment = {0.2};
  b.growth_effective_stress = {2.5e6};
  b.jump_time = {1e-6, 2e-6, 3e-6};
  b.jump_limit = {2, 4, 10};
  b.jump_landing = {-1.0, -1.0, 9e-6};
  const auto rel = write_bulk(dir, 7, 3, b);
  EXPECT_EQ(rel, "bulk/realisation_7.h5");
  sdgfrac::io::Hdf5File f(dir / rel, sdgfrac::io::Hdf5File::Mode::read_only);
  std::vector<std::size_t> dims;
  EXPECT_EQ(f.read_doubles("/mesh/vertices", &dims), b.vertices);
  EXPECT_EQ(dims, (std::vector<std::size_t>{4, 2}));
  EXPECT_EQ(f.read_int32("/mesh/triangles", &dims), b.triangles);
  EXPECT_EQ(dims, (std::vector<std::size_t>{2, 3}));
  EXPECT_EQ(f.read_int32("/mesh/edge_tags"), b.edge_tags);
  EXPECT_EQ(f.read_doubles("/strength"), b.strength);
  EXPECT_EQ(f.read_int32("/cracks/edges"), b.crack_edges);
  EXPECT_EQ(f.read_doubles("/cracks/opening"), b.crack_opening);
  EXPECT_EQ(f.read_doubles("/cracks/damaged_at"), b.crack_damaged_at);
  EXPECT_TRUE(f.exists("/energy/dissipated"));
  EXPECT_EQ(f.read_int32("/growth/edge"), b.growth_edge);
  EXPECT_EQ(f.read_int32("/growth/from_vertex"), b.growth_from_vertex);
  EXPECT_EQ(f.read_doubles("/growth/misalignment"), b.growth_misalignment);
  EXPECT_EQ(f.read_doubles("/growth/time"), b.growth_time);
  EXPECT_EQ(f.read_doubles("/quiet_jump/time"), b.jump_time);
  EXPECT_EQ(f.read_int32("/quiet_jump/limit"), b.jump_limit);
  EXPECT_EQ(f.read_doubles("/quiet_jump/landing"), b.jump_landing);
  EXPECT_EQ(f.read_double_attribute("/", "realisation_id"), 7);
  EXPECT_EQ(f.read_double_attribute("/", "design_point_id"), 3);
  std::ifstream x(dir / "bulk/realisation_7.xdmf");
  std::string text((std::istreambuf_iterator<char>(x)), {});
  EXPECT_NE(text.find("realisation_7.h5:/mesh/triangles"), std::string::npos);
  EXPECT_NE(text.find("TopologyType=\"Triangle\" NumberOfElements=\"2\""), std::string::npos);
  EXPECT_NE(text.find("realisation_7.h5:/cracks/edges"), std::string::npos);
  EXPECT_NE(text.find("Name=\"strength\""), std::string::npos);
  EXPECT_NE(text.find("realisation_7.h5:/cracks/damaged_at"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "bulk/realisation_7.h5.partial"));
  fs::remove_all(dir);
}
