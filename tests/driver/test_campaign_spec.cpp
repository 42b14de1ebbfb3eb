// Campaign spec parsing: examples parse; every bad-input class is one
// InputError naming file:line, key and value.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "sdgfrac/campaign/campaign_spec.hpp"
#include "sdgfrac/campaign/design.hpp"
#include "sdgfrac/campaign/shared_runs.hpp"
#include "sdgfrac/common/errors.hpp"

using namespace sdgfrac;
using namespace sdgfrac::campaign;

namespace {

const std::string base = R"(
[campaign]
master_seed = 7
realisations_per_point = 3

[mesh]
h_min = "0.05m"
h_max = "0.2m"

[numerics]
end_time = "20us"
)";

/// Parses and returns the error message, or "" if it parsed.
std::string error_of(const std::string& text) {
  try {
    (void)parse_campaign_spec(text, "bad.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

void expect_error(const std::string& text, int line, const std::string& key, const std::string& value) {
  const std::string msg = error_of(text);
  SCOPED_TRACE(text);
  ASSERT_FALSE(msg.empty()) << "parsed without error";
  EXPECT_NE(msg.find("bad.toml:" + std::to_string(line)), std::string::npos) << msg;
  EXPECT_NE(msg.find(key), std::string::npos) << msg;
  if (!value.empty()) {
    EXPECT_NE(msg.find("'" + value + "'"), std::string::npos) << msg;
  }
  EXPECT_EQ(msg.find('\n'), std::string::npos) << "one line: " << msg;
}

}  // namespace

TEST(CampaignSpec, EveryExampleInCampaignsParses) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SDGFRAC_SOURCE_DIR) + "/campaigns")) {
    if (e.path().extension() != ".toml") continue;
    SCOPED_TRACE(e.path().string());
    const auto spec = load_campaign_spec(e.path());
    EXPECT_GE(spec.realisation_count(), 1);
    EXPECT_EQ(spec.hash.size(), 32u);
    ++n;
  }
  EXPECT_GE(n, 3);
}

TEST(CampaignSpec, GridIsTheFullFactorialInTheOrderWrittenFirstFactorSlowest) {
  // Keys written out of alphabetical order: the order written must win.
  const auto spec = parse_campaign_spec(base + R"(
[grid]
"nucleation.model" = ["weibull", "deterministic"]
"loading.ramp_time" = ["10us", "1ms", "100ms"]
)",
                                        "g.toml");
  ASSERT_EQ(spec.grid.size(), 2u);
  EXPECT_EQ(spec.grid[0].key, "nucleation.model");
  EXPECT_EQ(spec.design_point_count(), 6);
  EXPECT_EQ(spec.realisation_count(), 18);
  const auto points = design_points(spec);
  EXPECT_EQ(points[0].label, "nucleation.model=weibull loading.ramp_time=10us");
  EXPECT_EQ(points[2].label, "nucleation.model=weibull loading.ramp_time=100ms");
  EXPECT_EQ(points[3].label, "nucleation.model=deterministic loading.ramp_time=10us");
  EXPECT_DOUBLE_EQ(*points[4].factors[1].second.value, 1e-3);
  EXPECT_FALSE(points[4].factors[0].second.value.has_value());  // a choice has no number
  const auto plan = plan_realisation(spec, points[4], 2);
  EXPECT_EQ(plan.spec.nucleation.model, NucleationModel::deterministic);
  EXPECT_DOUBLE_EQ(plan.spec.loading.ramp_time, 1e-3);
  EXPECT_EQ(plan.id, 4 * 3 + 2 + 1);
}

TEST(CampaignSpec, DottedGridKeysWithoutQuotesMeanTheSame) {
  const auto a = parse_campaign_spec(base + "[grid]\n\"in_situ.anisotropy\" = [1, 1.5]\n", "a.toml");
  const auto b = parse_campaign_spec(base + "[grid]\nin_situ.anisotropy = [1, 1.5]\n", "b.toml");
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(b.grid.at(0).key, "in_situ.anisotropy");
}

TEST(CampaignSpec, HashIgnoresCommentsAndWorkersButNotParameters) {
  const auto a = parse_campaign_spec(base, "a.toml");
  const auto b = parse_campaign_spec("# a comment\n" + base + "[loading]\n", "b.toml");
  const auto c = parse_campaign_spec(base + "[loading]\nramp_time = \"1ms\"\n", "c.toml");
  std::string with_workers = base;
  with_workers.replace(with_workers.find("master_seed"), 0, "workers = 3\n");
  const auto d = parse_campaign_spec(with_workers, "d.toml");
  EXPECT_EQ(a.hash, b.hash);
  EXPECT_EQ(a.hash, d.hash);
  EXPECT_NE(a.hash, c.hash);
}

TEST(CampaignSpec, SampledValuesFollowTheDistributionAndAreReproducible) {
  const auto spec = parse_campaign_spec(base + R"(
[sample."material.youngs_modulus"]
distribution = "uniform"
low = "15GPa"
high = "30GPa"
)",
                                        "s.toml");
  const auto points = design_points(spec);
  for (int r = 0; r < 3; ++r) {
    const auto p1 = plan_realisation(spec, points[0], r);
    const auto p2 = plan_realisation(spec, points[0], r);
    EXPECT_GE(p1.spec.material.youngs_modulus, 15e9);
    EXPECT_LE(p1.spec.material.youngs_modulus, 30e9);
    EXPECT_EQ(p1.spec.material.youngs_modulus, p2.spec.material.youngs_modulus);
    EXPECT_EQ(p1.sampled.at(0).second, p1.spec.material.youngs_modulus);
  }
  EXPECT_NE(plan_realisation(spec, points[0], 0).spec.material.youngs_modulus,
            plan_realisation(spec, points[0], 1).spec.material.youngs_modulus);
}

TEST(CampaignSpec, UnknownKeyInCampaignTableNamesFileLineKeyAndValue) {
  expect_error("[campaign]\nmaster_seed = 1\nrealisations_per_point = 2\nrealisations_per_piont = 3\n", 4,
               "campaign.realisations_per_piont", "3");
}

TEST(CampaignSpec, UnknownKeyInFixedSpecIsRefusedWithItsLine) {
  const std::string msg = error_of(base + "[loading]\nramp_tme = \"10us\"\n");
  EXPECT_NE(msg.find("bad.toml:13"), std::string::npos) << msg;
  EXPECT_NE(msg.find("ramp_tme"), std::string::npos) << msg;
}

TEST(CampaignSpec, WrongTypesAreRefused) {
  expect_error("[campaign]\nmaster_seed = \"seven\"\nrealisations_per_point = 2\n", 2, "campaign.master_seed", "seven");
  expect_error("[campaign]\nmaster_seed = 1\nrealisations_per_point = 2.5\n", 3, "campaign.realisations_per_point",
               "2.5");
  expect_error(base + "[grid]\n\"loading.ramp_time\" = \"10us\"\n", 13, "grid.loading.ramp_time", "10us");
  expect_error(base + "[grid]\n\"loading.ramp_time\" = [\"10 parsecs\"]\n", 13, "loading.ramp_time", "10 parsecs");
}

TEST(CampaignSpec, ImpossibleValuesAreRefused) {
  // nu >= 0.5 as a fixed value, as a grid level, and reached by a sampled distribution.
  expect_error(base + "[material]\npoisson_ratio = 0.5\n", 13, "material.poisson_ratio", "0.5");
  expect_error(base + "[grid]\n\"material.poisson_ratio\" = [0.2, 0.6]\n", 13, "material.poisson_ratio", "0.6");
  const std::string sampled =
      error_of(base + "[sample.\"material.poisson_ratio\"]\ndistribution = \"uniform\"\nlow = 0.3\nhigh = 0.7\n");
  EXPECT_NE(sampled.find("bad.toml:12"), std::string::npos) << sampled;
  EXPECT_NE(sampled.find("material.poisson_ratio"), std::string::npos) << sampled;
  // Negative times.
  expect_error(base + "[grid]\n\"loading.ramp_time\" = [\"-10us\"]\n", 13, "loading.ramp_time", "-10us");
  expect_error("[campaign]\nmaster_seed = 1\nrealisations_per_point = 1\nwall_time_limit = \"-1s\"\n", 4,
               "campaign.wall_time_limit", "-1s");
  expect_error("[campaign]\nmaster_seed = 1\nrealisations_per_point = 0\n", 3, "campaign.realisations_per_point", "0");
}

TEST(CampaignSpec, EmptyGridIsRefused) {
  expect_error(base + "[grid]\n\"loading.ramp_time\" = []\n", 13, "grid.loading.ramp_time", "[]");
}

TEST(CampaignSpec, BadDistributionsAreRefused) {
  expect_error(base + "[sample.\"loading.peak_pressure\"]\ndistribution = \"gaussian\"\nmean = 1\n", 13,
               "sample.loading.peak_pressure.distribution", "gaussian");
  expect_error(
      base + "[sample.\"loading.peak_pressure\"]\ndistribution = \"uniform\"\nlow = \"40MPa\"\nhihg = \"50MPa\"\n", 15,
      "sample.loading.peak_pressure.hihg", "50MPa");
  const std::string reversed = error_of(
      base + "[sample.\"loading.peak_pressure\"]\ndistribution = \"uniform\"\nlow = \"50MPa\"\nhigh = \"40MPa\"\n");
  EXPECT_NE(reversed.find("bad.toml:12"), std::string::npos) << reversed;
  EXPECT_NE(reversed.find("low < high"), std::string::npos) << reversed;
  expect_error(base + "[sample.\"nucleation.model\"]\ndistribution = \"uniform\"\nlow = 1\nhigh = 2\n", 12,
               "sample.nucleation.model", "");
}

TEST(CampaignSpec, MissingCampaignTableAndExplicitSeedsAreRefused) {
  EXPECT_NE(error_of("[mesh]\nh_min = 0.05\n").find("[campaign]"), std::string::npos);
  expect_error(base + "[seeds]\nstrength = 3\n", 12, "seeds", "");
}

TEST(CampaignSpec, TomlSyntaxErrorsNameTheLine) {
  const std::string msg = error_of("[campaign]\nmaster_seed = = 1\n");
  EXPECT_NE(msg.find("bad.toml:2"), std::string::npos) << msg;
}

TEST(CampaignSpec, PerturbMeshDrawsTheMeshStreamIntoTheMeshSeed) {
  std::string text = base;
  text.replace(text.find("master_seed"), 0, "perturb_mesh = true\n");
  const auto on = parse_campaign_spec(text, "m.toml");
  const auto off = parse_campaign_spec(base, "m.toml");
  const auto p_on = plan_realisation(on, design_points(on)[0], 1);
  const auto p_off = plan_realisation(off, design_points(off)[0], 1);
  EXPECT_NE(p_on.spec.seeds.mesh, 0u);
  // One mesh seed: seeds.mesh, which run_realisation hands to the mesher.
  EXPECT_EQ(p_on.spec.mesh.perturbation_seed, 0u);
  EXPECT_EQ(p_on.spec.seeds.mesh, derive_seed(7, 0, 1, "mesh"));
  EXPECT_EQ(p_off.spec.seeds.mesh, 0u);
  // The strength stream does not depend on the mesh switch.
  EXPECT_EQ(p_on.spec.seeds.strength, p_off.spec.seeds.strength);
  EXPECT_NE(on.hash, off.hash);
}

TEST(CampaignSpec, SeedsJsonRoundTrips) {
  const auto s = realisation_seeds(1, 2, 3, true);
  const auto back = parse_seeds_json(seeds_json(s));
  EXPECT_EQ(back.strength, s.strength);
  EXPECT_EQ(back.mesh, s.mesh);
  EXPECT_EQ(back.sample, s.sample);
  EXPECT_THROW(parse_seeds_json("{\"strength\": \"1\"}"), std::runtime_error);
}

TEST(CampaignSpec, LinkedKeysVaryTogetherAsOneFactorInTheOrderWritten) {
  const auto spec = parse_campaign_spec(base + R"(
[grid]
"nucleation.model" = ["weibull", "deterministic"]

[linked.ramp]
"loading.ramp_time" = ["10us", "1ms", "100ms"]
"numerics.end_time" = ["800us", "800us", "145ms"]
)",
                                        "l.toml");
  ASSERT_EQ(spec.grid.size(), 3u);
  EXPECT_EQ(spec.design_point_count(), 6);  // 2 models x 3 columns, not 2 x 3 x 2
  const auto points = design_points(spec);
  EXPECT_EQ(points[0].label, "nucleation.model=weibull loading.ramp_time=10us numerics.end_time=800us");
  EXPECT_EQ(points[2].label, "nucleation.model=weibull loading.ramp_time=100ms numerics.end_time=145ms");
  EXPECT_EQ(points[4].label, "nucleation.model=deterministic loading.ramp_time=1ms numerics.end_time=800us");
  const auto plan = plan_realisation(spec, points[5], 0);
  EXPECT_DOUBLE_EQ(plan.spec.loading.ramp_time, 0.1);
  EXPECT_DOUBLE_EQ(plan.spec.numerics.end_time, 0.145);
  // The same levels as a [grid] are another campaign (another hash).
  const auto crossed = parse_campaign_spec(base + R"(
[grid]
"nucleation.model" = ["weibull", "deterministic"]
"loading.ramp_time" = ["10us", "1ms", "100ms"]
"numerics.end_time" = ["800us", "145ms"]
)",
                                           "g.toml");
  EXPECT_EQ(crossed.design_point_count(), 12);
  EXPECT_NE(crossed.hash, spec.hash);
}

TEST(CampaignSpec, BadLinkedGroupsAreOneLineErrorsNamingFileLineKeyAndValue) {
  expect_error(base + "[linked.ramp]\n\"loading.ramp_time\" = [\"10us\", \"1ms\"]\n\"numerics.end_time\" = [\"1ms\"]\n",
               14, "linked.ramp.numerics.end_time", "[1ms]");
  expect_error(
      base +
          "[linked.ramp]\n\"loading.ramp_time\" = [\"10us\", \"10us\"]\n\"numerics.end_time\" = [\"1ms\", \"1ms\"]\n",
      13, "linked.ramp", "loading.ramp_time=10us numerics.end_time=1ms");
  expect_error(base + "[linked.ramp]\n\"loading.ramp_tim\" = [\"10us\"]\n", 13, "linked.ramp.loading.ramp_tim", "");
  expect_error(base + "[linked.ramp]\n\"loading.ramp_time\" = [\"10us\", \"-1ms\"]\n", 13, "loading.ramp_time", "-1ms");
  expect_error(base + "[grid]\n\"loading.ramp_time\" = [\"10us\"]\n[linked.ramp]\n\"loading.ramp_time\" = [\"1ms\"]\n",
               15, "linked.ramp.loading.ramp_time", "");
  expect_error(base + "[linked]\nramp = 3\n", 13, "linked.ramp", "3");
}

TEST(SharedRuns, DeterministicRealisationsShareOneRunUnlessTheMeshIsPerturbedOrTheyDrawStrengths) {
  const std::string det = base + "[nucleation]\nmodel = \"deterministic\"\n[grid]\n\"in_situ.anisotropy\" = [1, 1.5]\n";
  const auto spec = parse_campaign_spec(det, "d.toml");
  const SharedRuns shared = shared_runs(spec, design_points(spec));
  EXPECT_EQ(shared, (SharedRuns{{2, 1}, {3, 1}, {5, 4}, {6, 4}}));  // 3 realisations per point
  std::string perturbed = det;
  perturbed.replace(perturbed.find("master_seed"), 0, "perturb_mesh = true\n");
  const auto p = parse_campaign_spec(perturbed, "p.toml");
  EXPECT_TRUE(shared_runs(p, design_points(p)).empty());
  const auto w = parse_campaign_spec(base, "w.toml");  // Weibull: own strength field each
  EXPECT_TRUE(shared_runs(w, design_points(w)).empty());
}
