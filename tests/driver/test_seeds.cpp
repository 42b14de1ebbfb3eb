// Seed derivation (docs/design.md, "Campaigns and store"): counter-based, per (master, design point,
// realisation, stream); no collisions; independent of how many are derived.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <unordered_set>

#include "sdgfrac/campaign/seeds.hpp"

using namespace sdgfrac::campaign;

TEST(Seeds, SplitMix64MatchesThePublishedFirstOutputsForSeedZero) {
  // SplitMix64 (Vigna's reference splitmix64.c) seeded with 0: state advances
  // by the golden gamma, each output is the finaliser of the state.
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
}

TEST(Seeds, Fnv1aMatchesPublishedTestVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(Seeds, NoCollisionsOverTwoHundredThousandTuples) {
  // 50 design points x 1000 realisations x 4 streams, and a second master seed.
  std::unordered_set<std::uint64_t> seen;
  std::size_t n = 0;
  for (std::uint64_t master : {1ULL, 2ULL})
    for (std::uint64_t dp = 0; dp < 50; ++dp)
      for (std::uint64_t r = 0; r < 1000; ++r)
        for (const char* stream : {"strength", "mesh", "sample", "other"}) {
          seen.insert(derive_seed(master, dp, r, stream));
          ++n;
        }
  EXPECT_EQ(n, 400000u);
  EXPECT_EQ(seen.size(), n);
}

TEST(Seeds, NeighbouringTuplesDoNotShareSeedsLikeSeedPlusIndexWould) {
  // seed + index would make (dp, r + 1) equal (dp + 1, r) patterns or
  // (master + 1, r) equal (master, r + 1): the chain keeps them apart.
  EXPECT_NE(derive_seed(10, 0, 1, "strength"), derive_seed(11, 0, 0, "strength"));
  EXPECT_NE(derive_seed(10, 0, 1, "strength"), derive_seed(10, 1, 0, "strength"));
  EXPECT_NE(derive_seed(10, 2, 3, "strength"), derive_seed(10, 3, 2, "strength"));
  EXPECT_NE(derive_seed(10, 0, 0, "strength"), derive_seed(10, 0, 0, "mesh"));
}

TEST(Seeds, DerivationIsAPureFunctionOfTheTuple) {
  // Derived in any order, alone or after many others (as on any rank or thread).
  const auto alone = realisation_seeds(99, 7, 123, true);
  for (int r = 0; r < 1000; ++r) (void)realisation_seeds(99, 3, r, true);
  const auto later = realisation_seeds(99, 7, 123, true);
  EXPECT_EQ(alone.strength, later.strength);
  EXPECT_EQ(alone.mesh, later.mesh);
  EXPECT_EQ(alone.sample, later.sample);
  EXPECT_EQ(alone.strength, derive_seed(99, 7, 123, "strength"));
}

TEST(Seeds, MeshStreamIsZeroUnlessTheCampaignPerturbsMeshes) {
  EXPECT_EQ(realisation_seeds(1, 0, 0, false).mesh, 0u);
  EXPECT_NE(realisation_seeds(1, 0, 0, true).mesh, 0u);
}

TEST(Seeds, UnitIntervalIsOpenAndUniformInTheMean) {
  EXPECT_GT(unit_interval(0), 0.0);
  EXPECT_LT(unit_interval(~0ULL), 1.0);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = unit_interval(derive_substream(5, "u" + std::to_string(i)));
    sum += u;
    sum2 += u * u;
  }
  // mean 1/2, variance 1/12; 5 standard errors.
  EXPECT_NEAR(sum / n, 0.5, 5 * std::sqrt(1.0 / 12 / n));
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12, 0.002);
}
