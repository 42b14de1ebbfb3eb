#pragma once
// The one TOML schema of a realisation (docs/design.md, "Command line"): every field of
// RealisationSpec has a dotted key ("loading.ramp_time") with a kind and a
// physical dimension. `simulate` specs, the fixed part of campaign specs,
// grid factors, sampled parameters and `--set key=value` all go through it.
#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sdgfrac/common/units.hpp"
#include "sdgfrac/engine/realisation_spec.hpp"

namespace sdgfrac::spec {

enum class ValueKind { number, integer, boolean, choice, number_list };

struct KeyInfo {
  std::string key;  ///< dotted path, "table.name"
  ValueKind kind;
  Dimension dimension;               ///< for numbers and number lists
  std::vector<std::string> choices;  ///< for choices
  std::string help;                  ///< one line, with the paper's symbol
};

/// All keys, in schema order.
const std::vector<KeyInfo>& realisation_keys();
/// The key's description, or nullptr if there is no such key.
const KeyInfo* find_key(std::string_view dotted);

/// Sets one key from text: "10us", "2.425MPa", "weibull", "true", "[1e-4, 2e-4]".
/// Throws InputError(source, key, text, problem).
void set_key(RealisationSpec& spec, const std::string& key, const std::string& text, const std::string& source);
/// Sets a number or integer key from a value already in SI (sampled parameters).
void set_number(RealisationSpec& spec, const std::string& key, double value_in_si, const std::string& source);
/// The key's current value as text that set_key accepts (SI, full precision).
std::string get_key(const RealisationSpec& spec, const std::string& key);

/// Applies the tables of a parsed TOML document. Top-level tables named in
/// `reserved_tables` are skipped (a campaign's own tables); anything else
/// unknown is refused with "file:line". Values: numbers in SI, strings with
/// units, booleans, choice strings, arrays for lists.
void apply_toml(RealisationSpec& spec, const toml::table& document, const std::string& file,
                const std::vector<std::string>& reserved_tables = {});

/// Parses "key=value" (a --set override) and applies it.
void apply_override(RealisationSpec& spec, const std::string& assignment);

/// Defaults, then the file (if not empty), then the overrides; validated.
RealisationSpec load_realisation_spec(const std::filesystem::path& file, const std::vector<std::string>& overrides);

/// Bounds on derived sizes, checked by validate() before anything is allocated.
inline constexpr std::size_t max_snapshots = 1000;  ///< output.snapshot_times entries
inline constexpr double max_flat_fronts = 1e6;      ///< end_time / energy_interval
inline constexpr double max_tent_layers = 1e7;      ///< end_time c_d / h_min

/// Physical and numerical consistency (nu < 0.5, positive times, mesh
/// geometry ...). Throws InputError naming `source` and the key.
void validate(const RealisationSpec& spec, const std::string& source);

/// Canonical TOML text of the whole spec; apply_toml of it gives the spec back exactly.
std::string to_toml(const RealisationSpec& spec);

}  // namespace sdgfrac::spec
