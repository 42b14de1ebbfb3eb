#pragma once
// A campaign specification (docs/campaigns.md): a realisation spec file (the
// fixed parameters, tables [geometry] ... [metrics]) plus the reserved tables
//   [campaign]             name, master_seed, realisations_per_point, workers,
//                          wall_time_limit, perturb_mesh, target_half_width,
//                          target_length_half_width, min_realisations, check_every
//   [grid]                 dotted key = [levels ...]  (full factorial, in the order written)
//   [linked.NAME]          dotted keys = [levels ...] of equal length: one factor whose
//                          levels are the columns (the keys vary together)
//   [sample."dotted.key"]  distribution = "uniform" | "log_uniform" | "normal" |
//                          "truncated_normal" | "weibull", with its parameters
//   [store]                bulk = "none" | "cracks" | "fields"
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sdgfrac/campaign/distribution.hpp"
#include "sdgfrac/engine/realisation_spec.hpp"

namespace sdgfrac::campaign {

/// The tables a campaign file adds to a realisation spec.
const std::vector<std::string>& reserved_tables();

/// One level of a grid factor.
struct FactorLevel {
  std::string text;             ///< as written: "10us", "weibull", "1.5", "true"
  std::optional<double> value;  ///< SI value for numeric keys (1/0 for booleans), none for choices
  std::string source;           ///< file:line
};

struct GridFactor {
  std::string key;  ///< dotted RealisationSpec key
  std::vector<FactorLevel> levels;
  /// Name of the [linked.NAME] group: consecutive factors of one group take
  /// their k-th levels together (one axis of the factorial); empty for [grid].
  std::string linked;
};

struct SampledParameter {
  std::string key;
  Distribution distribution;
  std::string source;
};

/// Stop adding realisations to a design point once its estimates are precise
/// enough ([campaign] target_half_width ..., docs/campaigns.md "Stopping at a
/// target precision"). Not part of the spec hash: it decides how many
/// realisations run, never what one of them gives.
struct PrecisionTarget {
  double half_width = 0.0;         ///< of every perforation's activation probability; 0: no stop rule
  double length_half_width = 0.0;  ///< [m] of the mean fracture_length metric; 0: not used
  int min_realisations = 10;       ///< first look
  int check_every = 10;            ///< looks at min, min + k, min + 2k, ... and realisations_per_point
  double confidence = 0.95;        ///< simultaneous over all looks (Bonferroni)
  bool active() const { return half_width > 0 || length_half_width > 0; }
};

enum class BulkPolicy { none, cracks, fields };
const char* bulk_policy_name(BulkPolicy p);

struct CampaignSpec {
  std::string name;
  std::uint64_t master_seed = 0;
  int realisations_per_point = 1;
  int workers = 0;               ///< 0: default (hardware concurrency); not part of the hash
  double wall_time_limit = 0.0;  ///< per realisation [s]; 0: none
  bool perturb_mesh = false;     ///< draw the "mesh" stream (Seeds::mesh, MeshOptions::perturbation_seed)
  BulkPolicy bulk = BulkPolicy::cracks;
  PrecisionTarget target;        ///< not part of the hash
  RealisationSpec fixed;         ///< the fixed parameters
  std::vector<GridFactor> grid;  ///< [grid] keys and [linked.*] groups in the order written; the first varies slowest
  std::vector<SampledParameter> samples;  ///< in the order written

  std::string source;  ///< file name used in messages
  std::string text;    ///< the file's text, stored with the campaign
  std::string hash;    ///< of canonical_text()

  /// Product of the axes' level counts, in 64 bits, saturating at INT64_MAX.
  std::int64_t design_point_count() const;
  /// design_point_count() x realisations_per_point, saturating at INT64_MAX.
  std::int64_t realisation_count() const;
  /// The axes of the factorial: [first, first + count) of `grid` (a [grid]
  /// key alone, or a linked group), each with its number of levels.
  struct Axis {
    std::size_t first = 0, count = 1;
    int levels = 1;
  };
  std::vector<Axis> axes() const;
};

/// The largest campaign accepted: parse_campaign_spec refuses more
/// realisations (design points x realisations_per_point) than this, before
/// anything is allocated (docs/campaigns.md, "Limits").
inline constexpr std::int64_t max_realisations = 1000000;

/// Parses campaign text; `source` names it in messages. Throws InputError
/// ("file:line: key = 'value': problem") for unknown keys, wrong types and
/// impossible values, including every realisation spec the campaign implies
/// (each grid level and sampled value is applied and validated).
CampaignSpec parse_campaign_spec(const std::string& text, const std::string& source);

/// Reads and parses a campaign file (InputError if unreadable).
CampaignSpec load_campaign_spec(const std::filesystem::path& file);

/// Everything that determines the campaign's results, in canonical form:
/// the fixed spec (spec::to_toml) and the reserved tables, without comments,
/// formatting, `name` or `workers`. Equal canonical texts = same campaign.
std::string canonical_text(const CampaignSpec& spec);

/// 128-bit hex digest (two independent 64-bit hash chains) of a text.
std::string digest(std::string_view text);

}  // namespace sdgfrac::campaign
