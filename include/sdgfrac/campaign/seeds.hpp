#pragma once
// Seeds of a campaign's random streams (docs/design.md, "Campaigns and store"). Every stream of a
// realisation is a pure function of (master seed, design point, realisation
// index, stream name): a hash chain of SplitMix64 finalisers over the tuple.
// No sequential generator is shared between realisations, so a realisation's
// seeds do not depend on the number of processes, the order of completion or
// on which other realisations exist, and any one can be rerun alone.
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace sdgfrac::campaign {

/// SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijection of 64-bit words
/// with full avalanche.
std::uint64_t splitmix64(std::uint64_t x);

/// FNV-1a 64-bit hash of a byte string (stream and parameter names).
std::uint64_t fnv1a64(std::string_view text);

/// Seed of stream `stream` of realisation `realisation_index` of design point
/// `design_point`. Never 0 (0 means "no perturbation" for the mesh stream).
std::uint64_t derive_seed(std::uint64_t master_seed, std::uint64_t design_point, std::uint64_t realisation_index,
                          std::string_view stream);

/// A sub-stream of a seed named by `name` (one per sampled parameter).
std::uint64_t derive_substream(std::uint64_t seed, std::string_view name);

/// Uniform number in the open interval (0, 1) from a 64-bit word: the upper
/// 52 bits, centred in their cell.
double unit_interval(std::uint64_t word);

/// The derived seeds of one realisation, by stream name.
struct RealisationSeeds {
  std::uint64_t strength = 0;  ///< -> Seeds::strength (Weibull strength field)
  std::uint64_t mesh = 0;      ///< -> Seeds::mesh; 0 unless the campaign perturbs meshes
  std::uint64_t sample = 0;    ///< sampled parameters of the realisation
  /// (name, seed) pairs in a fixed order, for the store.
  std::vector<std::pair<std::string, std::uint64_t>> named() const;
};

/// The seeds of one realisation. `perturb_mesh` decides whether the mesh
/// stream is drawn (otherwise 0: the unperturbed mesh).
RealisationSeeds realisation_seeds(std::uint64_t master_seed, std::uint64_t design_point,
                                   std::uint64_t realisation_index, bool perturb_mesh);

}  // namespace sdgfrac::campaign
