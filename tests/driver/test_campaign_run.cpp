// Store preparation for `sdgfrac campaign`: create, resume (interrupted
// realisations redone), refuse a changed spec, --new moves the old store
// aside, one writer at a time.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "sdgfrac/campaign/campaign_run.hpp"
#include "sdgfrac/common/errors.hpp"

using namespace sdgfrac;
using namespace sdgfrac::campaign;
namespace fs = std::filesystem;

namespace {

const std::string text = R"(
[campaign]
master_seed = 11
realisations_per_point = 3
[grid]
"loading.ramp_time" = ["10us", "1ms"]
[mesh]
h_min = "0.05m"
h_max = "0.2m"
)";

fs::path fresh(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("sdgfrac_run_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST(PrepareStore, NewStoreHoldsEveryRealisationQueuedWithItsSeeds) {
  const auto dir = fresh("new");
  const auto spec = parse_campaign_spec(text, "c.toml");
  auto p = prepare_store(spec, "c.toml", dir, false, false);
  EXPECT_FALSE(p.resumed);
  const auto rs = p.store->realisations();
  ASSERT_EQ(rs.size(), 6u);
  EXPECT_EQ(rs[4].design_point_id, 1);
  EXPECT_EQ(rs[4].realisation_index, 1);
  EXPECT_EQ(parse_seeds_json(rs[4].seeds_json).strength, derive_seed(11, 1, 1, "strength"));
  EXPECT_EQ(rs[4].parameters_json, "{\"loading.ramp_time\": 0.001}");
  EXPECT_EQ(pending_jobs(*p.store).size(), 6u);
  EXPECT_EQ(p.store->campaign().spec_hash, spec.hash);
  EXPECT_EQ(p.store->campaign().spec_text, text);
  const auto dp = p.store->design_points();
  ASSERT_EQ(dp.size(), 2u);
  EXPECT_EQ(dp[1].factors.at(0).text, "1ms");
  fs::remove_all(dir);
}

TEST(PrepareStore, SameSpecResumesAndRequeuesInterruptedRealisations) {
  const auto dir = fresh("resume");
  const auto spec = parse_campaign_spec(text, "c.toml");
  {
    auto p = prepare_store(spec, "c.toml", dir, false, false);
    p.store->mark_running(2, "h", 0, store::utc_now());
    store::Outcome done;
    done.realisation_id = 1;
    done.ok = true;
    done.metrics = {{"active_perforations", 3}};
    p.store->record(done, "");
  }
  // Comments and formatting do not make it another campaign.
  auto p = prepare_store(parse_campaign_spec("# resumed\n" + text, "c.toml"), "c.toml", dir, false, false);
  EXPECT_TRUE(p.resumed);
  EXPECT_EQ(p.requeued, 1);
  const auto jobs = pending_jobs(*p.store);
  ASSERT_EQ(jobs.size(), 5u);  // 1 done is kept, the running one is redone
  EXPECT_EQ(jobs[0].id, 2);
  fs::remove_all(dir);
}

TEST(PrepareStore, ChangedSpecIsRefusedAndNewMovesTheOldStoreAside) {
  const auto dir = fresh("changed");
  { auto p = prepare_store(parse_campaign_spec(text, "c.toml"), "c.toml", dir, false, false); }
  std::string changed = text;
  changed.replace(changed.find("master_seed = 11"), 16, "master_seed = 12");
  const auto spec2 = parse_campaign_spec(changed, "c2.toml");
  try {
    (void)prepare_store(spec2, "c2.toml", dir, false, false);
    ADD_FAILURE() << "a changed spec was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--new"), std::string::npos) << e.what();
  }
  auto p = prepare_store(spec2, "c2.toml", dir, true, false);
  EXPECT_FALSE(p.resumed);
  ASSERT_FALSE(p.moved_aside.empty());
  EXPECT_TRUE(fs::exists(fs::path(p.moved_aside) / "campaign.sqlite"));  // kept, not deleted
  EXPECT_EQ(p.store->campaign().master_seed, 12u);
  fs::remove_all(dir);
}

TEST(PrepareStore, NonEmptyDirectoryWithoutAStoreIsRefused) {
  const auto dir = fresh("nonempty");
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "mine";
  EXPECT_THROW((void)prepare_store(parse_campaign_spec(text, "c.toml"), "c.toml", dir, false, false), InputError);
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  fs::remove_all(dir);
}

TEST(StoreLock, ASecondWriterIsRefusedUntilTheFirstLetsGo) {
  const auto dir = fresh("lock");
  {
    StoreLock first(dir);
    EXPECT_THROW(StoreLock second(dir), InputError);
  }
  EXPECT_NO_THROW(StoreLock again(dir));
  fs::remove_all(dir);
}
