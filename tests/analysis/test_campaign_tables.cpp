// Campaign tables from a small store written with plain SQL: counts, NULLs,
// failures and fall-backs follow the store contract (docs/store.md).
#include "sdgfrac/analysis/campaign_tables.hpp"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;
namespace sa = sdgfrac::analysis;

namespace {

const char* const schema = R"sql(
CREATE TABLE campaign (id INTEGER PRIMARY KEY CHECK (id = 1), name TEXT NOT NULL, spec_path TEXT, spec_text TEXT NOT NULL,
  spec_hash TEXT NOT NULL, master_seed INTEGER NOT NULL, program_version TEXT NOT NULL, git_revision TEXT NOT NULL,
  created_at TEXT NOT NULL, realisations_per_point INTEGER NOT NULL);
CREATE TABLE design_points (id INTEGER PRIMARY KEY, label TEXT NOT NULL);
CREATE TABLE design_point_factors (design_point_id INTEGER NOT NULL, name TEXT NOT NULL, value REAL, text TEXT,
  PRIMARY KEY (design_point_id, name));
CREATE TABLE realisations (id INTEGER PRIMARY KEY, design_point_id INTEGER NOT NULL, realisation_index INTEGER NOT NULL,
  status TEXT NOT NULL, parameters_json TEXT NOT NULL, seeds_json TEXT NOT NULL, host TEXT, rank INTEGER,
  started_at TEXT, finished_at TEXT, wall_time REAL, failure_reason TEXT, bulk_file TEXT,
  UNIQUE (design_point_id, realisation_index));
CREATE TABLE metrics (realisation_id INTEGER NOT NULL, name TEXT NOT NULL, value REAL, PRIMARY KEY (realisation_id, name));
CREATE TABLE perforations (realisation_id INTEGER NOT NULL, perforation INTEGER NOT NULL, active INTEGER NOT NULL,
  fracture_length REAL, radial_reach REAL, activation_time REAL, PRIMARY KEY (realisation_id, perforation));
INSERT INTO campaign VALUES (1, 'sql-store', NULL, '', 'h', 7, '0.1.0', 'abc', '2026-12-13', 4);
INSERT INTO design_points VALUES (0, 'deterministic'), (1, 'weibull');
INSERT INTO design_point_factors VALUES (0, 'loading.ramp_time', 1e-5, '10us'), (0, 'nucleation.model', NULL, 'deterministic'),
  (1, 'loading.ramp_time', 1e-5, '10us'), (1, 'nucleation.model', NULL, 'weibull');
INSERT INTO realisations (id, design_point_id, realisation_index, status, parameters_json, seeds_json, failure_reason) VALUES
  (1, 0, 0, 'done', '{}', '{}', NULL), (2, 0, 1, 'done', '{}', '{}', NULL), (3, 0, 2, 'failed', '{}', '{}', 'NaN'),
  (4, 1, 0, 'done', '{}', '{}', NULL), (5, 1, 1, 'done', '{}', '{}', NULL), (6, 1, 2, 'done', '{}', '{}', NULL),
  (7, 1, 3, 'done', '{}', '{}', NULL), (8, 1, 4, 'queued', '{}', '{}', NULL);
INSERT INTO metrics VALUES (1, 'active_perforations', 4), (2, 'active_perforations', 4), (4, 'active_perforations', 1),
  (5, 'active_perforations', 2), (6, 'active_perforations', 2), (7, 'active_perforations', NULL),
  (1, 'crack_count', 5), (2, 'crack_count', 7), (4, 'crack_count', 3), (5, 'crack_count', NULL), (6, 'crack_count', 4),
  (7, 'crack_count', 8);
INSERT INTO perforations VALUES
  (1, 0, 1, 0.3, 0.4, 1e-6), (1, 1, 1, 0.3, 0.4, 1e-6), (1, 2, 1, 0.3, 0.4, 1e-6), (1, 3, 1, 0.3, 0.4, 1e-6),
  (2, 0, 1, 0.5, 0.6, 1e-6), (2, 1, 1, 0.1, 0.2, 1e-6), (2, 2, 1, 0.2, 0.3, 1e-6), (2, 3, 1, 0.4, 0.5, 1e-6),
  (4, 0, 1, 0.2, 0.3, 1e-6), (4, 1, 0, 0, 0.1, NULL), (4, 2, 0, 0, 0.1, NULL), (4, 3, 0, 0, 0.1, NULL),
  (5, 0, 1, 0.2, 0.3, 1e-6), (5, 1, 0, 0, 0.1, NULL), (5, 2, 1, 0.2, 0.3, 1e-6), (5, 3, 0, 0, 0.1, NULL),
  (6, 0, 0, 0, 0.1, NULL), (6, 1, 1, 0.2, 0.3, 1e-6), (6, 2, 0, 0, 0.1, NULL), (6, 3, 1, 0.2, 0.3, 1e-6),
  (7, 0, 1, 0.2, 0.3, 1e-6), (7, 1, 1, 0.2, 0.3, 1e-6), (7, 2, 0, 0, 0.1, NULL), (7, 3, 0, 0, NULL, NULL);
)sql";

class SqlStore : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sdgfrac_tables_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "bulk");
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open((dir_ / "campaign.sqlite").c_str(), &db), SQLITE_OK);
    char* error = nullptr;
    const int rc = sqlite3_exec(db, schema, nullptr, nullptr, &error);
    const std::string message = error ? error : "";
    sqlite3_free(error);
    sqlite3_close(db);
    ASSERT_EQ(rc, SQLITE_OK) << message;
    std::ofstream(dir_ / "bulk" / "realisation_1.h5") << "placeholder";  // existence is all the tables check
    tables_ = sa::compute_tables(sa::read_store(dir_), {});
  }
  void TearDown() override { fs::remove_all(dir_); }

  bool noted(const std::string& words) const {
    return std::any_of(tables_.notes.begin(), tables_.notes.end(),
                       [&](const std::string& n) { return n.find(words) != std::string::npos; });
  }

  fs::path dir_;
  sa::CampaignTables tables_;
};

}  // namespace

TEST_F(SqlStore, StatusCountsLeaveFailedAndQueuedOut) {
  ASSERT_EQ(tables_.points.size(), 2u);
  EXPECT_EQ(tables_.points[0].done, 2);
  EXPECT_EQ(tables_.points[0].failed, 1);
  EXPECT_EQ(tables_.points[1].done, 4);
  EXPECT_EQ(tables_.points[1].queued, 1);
  EXPECT_EQ(tables_.perforations, 4);
}

TEST_F(SqlStore, ActiveCountDistributionFallsBackOnPerforationRowsForNullMetric) {
  // dp 1: K = 1, 2, 2 from the metric, K = 2 from realisation 7's perforation rows.
  const auto& k = tables_.points[1].active_count;
  ASSERT_EQ(k.size(), 5u);
  EXPECT_EQ(k[1].successes, 1);
  EXPECT_EQ(k[2].successes, 3);
  EXPECT_EQ(k[2].trials, 4);
  const auto ci = sa::wilson_interval(3, 4);
  EXPECT_DOUBLE_EQ(k[2].interval.lower, ci.lower);
  EXPECT_DOUBLE_EQ(k[2].interval.upper, ci.upper);
  EXPECT_EQ(tables_.points[0].active_count[4].successes, 2);
  EXPECT_DOUBLE_EQ(tables_.points[1].any_active.estimate, 1.0);
}

TEST_F(SqlStore, PerforationActivationCountsActiveRows) {
  const auto& p = tables_.points[1].perforation_active;
  EXPECT_EQ(p[0].successes, 3);  // realisations 4, 5, 7
  EXPECT_EQ(p[1].successes, 2);  // 6, 7
  EXPECT_EQ(p[2].successes, 1);  // 5
  EXPECT_EQ(p[3].trials, 4);
}

TEST_F(SqlStore, MetricSummariesSkipNullValues) {
  const auto* cracks = tables_.points[1].metric("crack_count");
  ASSERT_NE(cracks, nullptr);
  EXPECT_EQ(cracks->summary.count, 3);
  EXPECT_EQ(cracks->summary.missing, 1);
  EXPECT_DOUBLE_EQ(cracks->summary.mean, 5.0);                           // (3 + 4 + 8) / 3
  EXPECT_DOUBLE_EQ(cracks->summary.standard_deviation, std::sqrt(7.0));  // (4 + 1 + 9) / 2
  const auto* reach = tables_.points[1].metric("perforation_3.radial_reach");
  ASSERT_NE(reach, nullptr);
  EXPECT_EQ(reach->summary.count, 3);  // realisation 7's is NULL
  EXPECT_DOUBLE_EQ(tables_.points[0].metric("perforation_0.fracture_length")->summary.mean, 0.4);
}

TEST_F(SqlStore, RequirementsUseTheWilsonSampleSize) {
  const auto& reqs = tables_.points[1].requirements;
  const auto it =
      std::find_if(reqs.begin(), reqs.end(), [](const sa::Requirement& q) { return q.quantity == "P(K = 2)"; });
  ASSERT_NE(it, reqs.end());
  EXPECT_EQ(it->required, sa::realisations_for_proportion(0.75, 0.05));
  EXPECT_EQ(it->additional(), it->required - 4);
}

TEST_F(SqlStore, ComparesNucleationModelsAtEqualRampTime) {
  ASSERT_EQ(tables_.compared_factors.size(), 1u);
  EXPECT_EQ(tables_.compared_factors[0], "nucleation.model");
  int found = 0;
  for (const auto& c : tables_.comparisons)
    if (c.quantity == "P(K = 4)" && c.group == "loading.ramp_time=10us") {
      ++found;
      EXPECT_DOUBLE_EQ(c.estimate, c.level == "deterministic" ? 1.0 : 0.0);
    }
  EXPECT_EQ(found, 2);
}

TEST_F(SqlStore, NotesSayWhatIsMissing) {
  EXPECT_TRUE(noted("1 realisation(s) failed (NaN)"));
  EXPECT_TRUE(noted("queued or running"));
  EXPECT_TRUE(noted("bulk HDF5 file missing for 5"));
  EXPECT_TRUE(noted("metric crack_count is missing (NULL or absent) in 1"));
  EXPECT_TRUE(noted("in_situ.anisotropy is absent"));
  ASSERT_EQ(tables_.gallery.size(), 1u);  // only realisation 1 has a bulk file
  EXPECT_EQ(tables_.gallery[0].realisation_id, 1);
}

TEST(StoreReader, DirectoryWithoutStoreIsAStoreError) {
  EXPECT_THROW(sa::read_store(fs::temp_directory_path() / "no_such_sdgfrac_store"), sa::StoreError);
}

TEST_F(SqlStore, ChosenGalleryRealisationsAreDrawnOrExplained) {
  sa::TableOptions options;
  options.gallery_ids = {1, 3, 4, 99};
  const auto tables = sa::compute_tables(sa::read_store(dir_), options);
  ASSERT_EQ(tables.gallery.size(), 1u);
  EXPECT_EQ(tables.gallery[0].realisation_id, 1);
  const auto said = [&](const std::string& words) {
    return std::any_of(tables.notes.begin(), tables.notes.end(),
                       [&](const std::string& n) { return n.find(words) != std::string::npos; });
  };
  EXPECT_TRUE(said("realisation 3 is failed"));
  EXPECT_TRUE(said("realisation 4 has no bulk file"));
  EXPECT_TRUE(said("realisation 99 is not in the store"));
}

TEST_F(SqlStore, IdenticalRepeatsOfADesignPointAreNoted) {
  EXPECT_FALSE(noted("identical outcomes"));  // dp 0 differs in crack_count (5, 7)
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open((dir_ / "campaign.sqlite").c_str(), &db), SQLITE_OK);
  const int rc = sqlite3_exec(db,
                              "UPDATE metrics SET value = 5 WHERE realisation_id = 2 AND name = 'crack_count';"
                              "INSERT INTO metrics VALUES (1, 'microcracks', 1), (2, 'microcracks', 1),"
                              " (1, 'branching_events', 0), (2, 'branching_events', 0), (1, 'fracture_length', 0.5),"
                              " (2, 'fracture_length', 0.5), (1, 'radial_reach', 0.2), (2, 'radial_reach', 0.2);",
                              nullptr, nullptr, nullptr);
  sqlite3_close(db);
  ASSERT_EQ(rc, SQLITE_OK);
  const auto tables = sa::compute_tables(sa::read_store(dir_), {});
  const auto count = std::count_if(tables.notes.begin(), tables.notes.end(), [](const std::string& n) {
    return n.find("identical outcomes") != std::string::npos;
  });
  EXPECT_EQ(count, 1);
  EXPECT_TRUE(std::any_of(tables.notes.begin(), tables.notes.end(), [](const std::string& n) {
    return n.find("design point 0 (deterministic): all 2 finished realisations have identical") != std::string::npos;
  }));
}

// Activation by direction (sigma_H along x): perforations 0 and 2 (+x, -x)
// are along sigma_H, 1 and 3 across. Weibull point, realisations 4-7:
// along 1+2+0+1 = 4 of 8 pairs, all active in 1 of 4 (r5), none in 1 (r6);
// across 0+0+2+1 = 3 of 8, all in 1 (r6), none in 2 (r4, r5). Wilson 95 %
// for 4 of 8: 0.5 -+ 1.96 sqrt(1/32 + 1.96^2/256) / (1 + 1.96^2/8) = [0.2152, 0.7848].
TEST_F(SqlStore, ActivationByDirectionGroupsPerforationsAlongAndAcrossSigmaH) {
  const auto& groups = tables_.points[1].direction_activation;
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].direction, "along sigma_H");
  EXPECT_EQ(groups[0].perforations, (std::vector<int>{0, 2}));
  EXPECT_EQ(groups[0].pooled.successes, 4);
  EXPECT_EQ(groups[0].pooled.trials, 8);
  EXPECT_NEAR(groups[0].pooled.interval.lower, 0.2152, 1e-3);
  EXPECT_NEAR(groups[0].pooled.interval.upper, 0.7848, 1e-3);
  EXPECT_EQ(groups[0].all_active.successes, 1);
  EXPECT_EQ(groups[0].all_active.trials, 4);
  EXPECT_EQ(groups[0].none_active.successes, 1);
  EXPECT_EQ(groups[1].direction, "across sigma_H");
  EXPECT_EQ(groups[1].perforations, (std::vector<int>{1, 3}));
  EXPECT_EQ(groups[1].pooled.successes, 3);
  EXPECT_EQ(groups[1].all_active.successes, 1);
  EXPECT_EQ(groups[1].none_active.successes, 2);
  // Deterministic point: all four active in both realisations.
  EXPECT_EQ(tables_.points[0].direction_activation[0].all_active.successes, 2);
  EXPECT_EQ(tables_.points[0].direction_activation[1].none_active.successes, 0);
}

TEST(ActivationByDirection, PerforationDirectionFollowsThePhasingAndTheFirstAngle) {
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(sa::perforation_along_sigma_H(j, 4, 0.0), j % 2 == 0) << j;
    EXPECT_EQ(sa::perforation_along_sigma_H(j, 4, M_PI / 2), j % 2 == 1) << j;
  }
  EXPECT_TRUE(sa::perforation_along_sigma_H(0, 1, 0.3));   // 17 deg off x
  EXPECT_FALSE(sa::perforation_along_sigma_H(0, 1, 1.0));  // 57 deg off x
}
