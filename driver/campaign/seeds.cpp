#include "sdgfrac/campaign/seeds.hpp"

namespace sdgfrac::campaign {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

namespace {
// One link of the chain: absorb a word into the state. The link index keeps
// the tuple ordered ((a, b) and (b, a) give different chains).
std::uint64_t absorb(std::uint64_t state, std::uint64_t word, std::uint64_t link) {
  return splitmix64(state ^ splitmix64(word + link * 0xd1b54a32d192ed03ULL));
}
}  // namespace

std::uint64_t derive_seed(std::uint64_t master_seed, std::uint64_t design_point, std::uint64_t realisation_index,
                          std::string_view stream) {
  std::uint64_t h = splitmix64(master_seed);
  h = absorb(h, design_point, 1);
  h = absorb(h, realisation_index, 2);
  h = absorb(h, fnv1a64(stream), 3);
  return h == 0 ? 1 : h;
}

std::uint64_t derive_substream(std::uint64_t seed, std::string_view name) {
  std::uint64_t h = absorb(splitmix64(seed), fnv1a64(name), 4);
  return h == 0 ? 1 : h;
}

double unit_interval(std::uint64_t word) {
  // 52 bits: (k + 1/2) 2^-52 is exact for every k < 2^52, so the largest
  // value is 1 - 2^-53 < 1 (with 53 bits, 1 - 2^-54 would round to 1).
  return (static_cast<double>(word >> 12) + 0.5) * 0x1.0p-52;
}

std::vector<std::pair<std::string, std::uint64_t>> RealisationSeeds::named() const {
  return {{"strength", strength}, {"mesh", mesh}, {"sample", sample}};
}

RealisationSeeds realisation_seeds(std::uint64_t master_seed, std::uint64_t design_point,
                                   std::uint64_t realisation_index, bool perturb_mesh) {
  RealisationSeeds s;
  s.strength = derive_seed(master_seed, design_point, realisation_index, "strength");
  s.mesh = perturb_mesh ? derive_seed(master_seed, design_point, realisation_index, "mesh") : 0;
  s.sample = derive_seed(master_seed, design_point, realisation_index, "sample");
  return s;
}

}  // namespace sdgfrac::campaign
