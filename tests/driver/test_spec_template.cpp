// `sdgfrac spec` (spec/spec_template.hpp): the commented default spec names
// every key of the registry once, with a comment, and parses back to the
// defaults, also over a spec whose every key was changed first.
#include <gtest/gtest.h>

#include <toml++/toml.h>

#include <map>
#include <sstream>

#include "sdgfrac/spec/realisation_spec_io.hpp"
#include "sdgfrac/spec/spec_template.hpp"

using namespace sdgfrac;

namespace {

/// Every key set to a value other than its default (valid for set_key).
RealisationSpec every_key_changed() {
  RealisationSpec s;
  const RealisationSpec d;
  for (const auto& k : spec::realisation_keys()) {
    const std::string now = spec::get_key(d, k.key);
    switch (k.kind) {
      case spec::ValueKind::number:
        spec::set_number(s, k.key, std::strtod(now.c_str(), nullptr) * 0.7 + 0.11, "t");
        break;
      case spec::ValueKind::integer: spec::set_key(s, k.key, std::to_string(std::stoll(now) % 2 + 2), "t"); break;
      case spec::ValueKind::boolean: spec::set_key(s, k.key, now == "true" ? "false" : "true", "t"); break;
      case spec::ValueKind::choice: spec::set_key(s, k.key, k.choices.at(k.choices.at(0) == now ? 1 : 0), "t"); break;
      case spec::ValueKind::number_list: spec::set_key(s, k.key, "[1e-6, 2e-6]", "t"); break;
    }
  }
  return s;
}

}  // namespace

TEST(SpecTemplate, EveryKeyChangedDiffersFromTheDefaultsEverywhere) {
  // The test below is only as strong as this: every key really changed.
  const RealisationSpec changed = every_key_changed(), d;
  for (const auto& k : spec::realisation_keys())
    EXPECT_NE(spec::get_key(changed, k.key), spec::get_key(d, k.key)) << k.key;
}

TEST(SpecTemplate, PrintedDefaultsParseBackToTheDefaults) {
  const std::string text = spec::commented_toml(RealisationSpec{});
  const toml::table doc = toml::parse(std::string_view(text), std::string_view("spec.toml"));
  RealisationSpec parsed = every_key_changed();
  spec::apply_toml(parsed, doc, "spec.toml");
  EXPECT_EQ(spec::to_toml(parsed), spec::to_toml(RealisationSpec{}));
  spec::validate(parsed, "spec.toml");  // the defaults as printed are a valid spec
}

TEST(SpecTemplate, EveryKeyOnceWithItsMeaningUnitAndDefault) {
  const std::string text = spec::commented_toml(RealisationSpec{});
  std::map<std::string, int> seen;
  std::istringstream in(text);
  std::string line, table, comment;
  while (std::getline(in, line)) {
    if (line.rfind("[", 0) == 0)
      table = line.substr(1, line.size() - 2);
    else if (line.rfind("# ", 0) == 0)
      comment = line;
    else if (const auto eq = line.find(" = "); eq != std::string::npos) {
      const std::string key = table + "." + line.substr(0, eq);
      ++seen[key];
      const auto* info = spec::find_key(key);
      ASSERT_NE(info, nullptr) << key;
      EXPECT_NE(comment.find(info->help), std::string::npos) << key << ": " << comment;
      EXPECT_NE(comment.find("default "), std::string::npos) << key;
      if (info->kind == spec::ValueKind::number) {
        EXPECT_NE(comment.find(std::string("[") + spec::si_unit(info->dimension) + "]"), std::string::npos) << key;
      }
      comment.clear();
    }
  }
  EXPECT_EQ(seen.size(), spec::realisation_keys().size());
  for (const auto& [key, n] : seen) EXPECT_EQ(n, 1) << key;
}

TEST(SpecTemplate, ShowsTheDefaultInTheCommentAndTheValueOfTheSpec) {
  RealisationSpec s;
  s.loading.ramp_time = 1e-3;
  const std::string text = spec::commented_toml(s);
  EXPECT_NE(text.find("default 1e-04\nramp_time = 0.001\n"), std::string::npos);
}
