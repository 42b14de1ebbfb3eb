// The realisation schema: units, keys, TOML files, --set, validation, round trip.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/spec/realisation_spec_io.hpp"

using namespace sdgfrac;

namespace {

std::filesystem::path write_file(const std::string& name, const std::string& text) {
  auto path = std::filesystem::temp_directory_path() / ("sdgfrac_spec_" + name);
  std::ofstream(path) << text;
  return path;
}

template <class F>
InputError expect_input_error(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "", "", "");
}

}  // namespace

TEST(RealisationSpec, DefaultMaterialGivesThePapersWaveSpeeds) {
  // E = 20 GPa, nu = 0.2, rho = 2500: lambda = 5.556 GPa, mu = 8.333 GPa,
  // c_d = 2981 m/s, c_s = 1826 m/s (docs/design.md, "Problem and defaults", eq. (1)).
  Material m;
  EXPECT_NEAR(m.lambda(), 5.556e9, 0.001e9);
  EXPECT_NEAR(m.mu(), 8.333e9, 0.001e9);
  EXPECT_NEAR(m.dilatational_speed(), 2981, 1);
  EXPECT_NEAR(m.shear_speed(), 1826, 1);
}

TEST(RealisationSpec, SetKeyConvertsUnitsToSI) {
  RealisationSpec s;
  spec::set_key(s, "loading.ramp_time", "10us", "test");
  EXPECT_DOUBLE_EQ(s.loading.ramp_time, 10e-6);
  spec::set_key(s, "in_situ.sigma_h", "2.425MPa", "test");
  EXPECT_DOUBLE_EQ(s.in_situ.sigma_h, 2.425e6);
  spec::set_key(s, "mesh.h_min", "5 mm", "test");
  EXPECT_DOUBLE_EQ(s.mesh.h_min, 5e-3);
  spec::set_key(s, "nucleation.model", "deterministic", "test");
  EXPECT_EQ(s.nucleation.model, NucleationModel::deterministic);
  spec::set_key(s, "output.snapshot_times", "[100us, 1ms]", "test");
  ASSERT_EQ(s.output.snapshot_times.size(), 2u);
  EXPECT_DOUBLE_EQ(s.output.snapshot_times[1], 1e-3);
  spec::set_key(s, "geometry.perforation_angle", "90deg", "test");
  EXPECT_DOUBLE_EQ(s.geometry.perforation_angle, M_PI / 2);
}

// The crack-tip speed limit is a speed; 0 (the default) stands for the
// Rayleigh speed of the material, a negative one is refused.
TEST(RealisationSpec, MaxTipSpeedIsASpeedAndZeroMeansRayleigh) {
  RealisationSpec s;
  EXPECT_EQ(s.nucleation.max_tip_speed, 0.0);
  spec::set_key(s, "nucleation.max_tip_speed", "1.2km/s", "test");
  EXPECT_DOUBLE_EQ(s.nucleation.max_tip_speed, 1200.0);
  spec::set_key(s, "nucleation.max_tip_speed", "1500 m/s", "test");
  EXPECT_DOUBLE_EQ(s.nucleation.max_tip_speed, 1500.0);
  EXPECT_EQ(expect_input_error([&] { spec::set_key(s, "nucleation.max_tip_speed", "1500MPa", "test"); }).key(),
            "nucleation.max_tip_speed");
  EXPECT_EQ(expect_input_error([] { spec::load_realisation_spec({}, {"nucleation.max_tip_speed=-1m/s"}); }).key(),
            "nucleation.max_tip_speed");
  EXPECT_NO_THROW(spec::load_realisation_spec({}, {"nucleation.max_tip_speed=0"}));
}

// The shear drive of (8) is a choice, its friction coefficient a
// non-negative number; both are in the canonical TOML.
TEST(RealisationSpec, ShearDriveIsAChoiceAndItsFrictionMustNotBeNegative) {
  RealisationSpec s;
  spec::set_key(s, "damage.shear_drive", "frictional", "test");
  EXPECT_EQ(s.damage.shear_drive, ShearDrive::frictional);
  spec::set_key(s, "damage.mu_s", "0.45", "test");
  EXPECT_DOUBLE_EQ(s.damage.shear_friction, 0.45);
  auto bad = expect_input_error([&] { spec::set_key(s, "damage.shear_drive", "coulomb", "test"); });
  EXPECT_EQ(bad.key(), "damage.shear_drive");
  EXPECT_NE(std::string(bad.what()).find("frictional"), std::string::npos);
  EXPECT_EQ(expect_input_error([] { spec::load_realisation_spec({}, {"damage.mu_s=-0.1"}); }).key(), "damage.mu_s");
  EXPECT_NE(spec::to_toml(s).find("shear_drive = \"frictional\""), std::string::npos);
  EXPECT_NE(spec::to_toml(s).find("mu_s = 0.45"), std::string::npos);
}

TEST(RealisationSpec, RefusesWrongUnitsUnknownKeysAndBadChoices) {
  RealisationSpec s;
  auto e1 = expect_input_error([&] { spec::set_key(s, "loading.ramp_time", "10MPa", "test"); });
  EXPECT_EQ(e1.key(), "loading.ramp_time");
  EXPECT_EQ(e1.value(), "10MPa");
  auto e2 = expect_input_error([&] { spec::set_key(s, "loading.ramptime", "10us", "test"); });
  EXPECT_EQ(e2.key(), "loading.ramptime");
  auto e3 = expect_input_error([&] { spec::set_key(s, "nucleation.model", "gaussian", "test"); });
  EXPECT_NE(std::string(e3.what()).find("weibull"), std::string::npos);
  auto e4 = expect_input_error([&] { spec::set_key(s, "numerics.order", "1.5", "test"); });
  EXPECT_EQ(e4.key(), "numerics.order");
}

TEST(RealisationSpec, TomlFileErrorsNameFileLineKeyAndValue) {
  auto path = write_file("bad_type.toml", "[loading]\nramp_time = \"10us\"\npressure_in_new_cracks = \"yes\"\n");
  auto e = expect_input_error([&] { spec::load_realisation_spec(path, {}); });
  EXPECT_EQ(e.source(), path.string() + ":3");
  EXPECT_EQ(e.key(), "loading.pressure_in_new_cracks");
  EXPECT_EQ(e.value(), "yes");

  auto typo = write_file("typo.toml", "[loading]\n\nramp_tme = \"10us\"\n");
  auto e2 = expect_input_error([&] { spec::load_realisation_spec(typo, {}); });
  EXPECT_EQ(e2.source(), typo.string() + ":3");
  EXPECT_EQ(e2.key(), "loading.ramp_tme");

  auto table = write_file("table.toml", "[loadings]\nramp_time = 1\n");
  EXPECT_EQ(expect_input_error([&] { spec::load_realisation_spec(table, {}); }).key(), "loadings");
}

TEST(RealisationSpec, ValidationRefusesImpossibleValues) {
  EXPECT_EQ(expect_input_error([] { spec::load_realisation_spec({}, {"material.poisson_ratio=0.5"}); }).key(),
            "material.poisson_ratio");
  EXPECT_EQ(expect_input_error([] { spec::load_realisation_spec({}, {"numerics.end_time=-1ms"}); }).key(),
            "numerics.end_time");
  EXPECT_EQ(expect_input_error([] { spec::load_realisation_spec({}, {"loading.ramp_time=0"}); }).key(),
            "loading.ramp_time");
  EXPECT_EQ(expect_input_error([] { spec::load_realisation_spec({}, {"output.snapshot_times=[2ms]"}); }).key(),
            "output.snapshot_times");
  EXPECT_EQ(expect_input_error([] { spec::load_realisation_spec({}, {"geometry.wellbore_radius=0"}); }).key(),
            "geometry.wellbore_radius");
}

TEST(RealisationSpec, CanonicalTomlRoundTripsExactly) {
  RealisationSpec s;
  spec::set_key(s, "loading.ramp_time", "1ms", "t");
  spec::set_number(s, "in_situ.anisotropy", 1.0 / 3.0 + 1.0, "t");
  spec::set_key(s, "nucleation.model", "deterministic", "t");
  spec::set_key(s, "output.snapshot_times", "[1e-4, 3e-4]", "t");
  spec::set_key(s, "seeds.strength", "1234567890123", "t");
  const std::string text = spec::to_toml(s);
  auto path = write_file("round.toml", text);
  RealisationSpec back = spec::load_realisation_spec(path, {});
  EXPECT_EQ(spec::to_toml(back), text);
  EXPECT_EQ(back.in_situ.anisotropy, s.in_situ.anisotropy);  // bitwise
  EXPECT_EQ(back.seeds.strength, 1234567890123u);
  EXPECT_EQ(back.nucleation.model, NucleationModel::deterministic);
  for (const auto& key : spec::realisation_keys()) EXPECT_EQ(spec::get_key(back, key.key), spec::get_key(s, key.key));
}

// A campaign derives 64-bit seeds (docs/store.md, seeds_json); half of them
// lie above 2^63 - 1, and `simulate --set seeds.strength=...` must take them.
TEST(RealisationSpec, SeedsTakeTheWholeUnsigned64BitRange) {
  RealisationSpec s;
  spec::set_key(s, "seeds.strength", "18446744073709551615", "t");  // 2^64 - 1
  EXPECT_EQ(s.seeds.strength, std::numeric_limits<std::uint64_t>::max());
  spec::set_key(s, "seeds.mesh", "9223372036854775808", "t");  // 2^63
  EXPECT_EQ(s.seeds.mesh, std::uint64_t{1} << 63U);
  EXPECT_EQ(spec::get_key(s, "seeds.strength"), "18446744073709551615");

  // TOML integers are signed: the canonical file writes such a seed as a string and reads it back.
  const std::string text = spec::to_toml(s);
  EXPECT_NE(text.find("strength = \"18446744073709551615\""), std::string::npos) << text;
  RealisationSpec back = spec::load_realisation_spec(write_file("big_seed.toml", text), {});
  EXPECT_EQ(back.seeds.strength, s.seeds.strength);
  EXPECT_EQ(back.seeds.mesh, s.seeds.mesh);

  spec::set_number(s, "seeds.strength", 1.8446744073709550e19, "t");  // the largest double below 2^64
  EXPECT_EQ(s.seeds.strength, 18446744073709549568u);

  auto refused = [](const std::string& key, const std::string& value, const std::string& why) {
    RealisationSpec r;
    const InputError e = expect_input_error([&] { spec::set_key(r, key, value, "t"); });
    EXPECT_EQ(e.key(), key);
    EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
  };
  refused("seeds.strength", "18446744073709551616", "outside the 64-bit integer range");  // 2^64
  refused("seeds.strength", "-1", "must be between 0 and 18446744073709551615");
  refused("numerics.threads", "9223372036854775808", "must be between 1 and 256");
  refused("numerics.order", "18446744073709551615", "must be between 1 and 3");
  RealisationSpec r;
  EXPECT_THROW(spec::set_number(r, "seeds.strength", 1.8446744073709552e19, "t"), InputError);  // 2^64
  EXPECT_THROW(spec::set_number(r, "numerics.threads", 1e19, "t"), InputError);
}

TEST(RealisationSpec, OverridesApplyAfterTheFile) {
  auto path = write_file("override.toml", "[loading]\nramp_time = \"10us\"\n");
  RealisationSpec s = spec::load_realisation_spec(path, {"loading.ramp_time=1ms"});
  EXPECT_DOUBLE_EQ(s.loading.ramp_time, 1e-3);
  EXPECT_EQ(expect_input_error([] { spec::load_realisation_spec({}, {"loading.ramp_time"}); }).source(), "--set");
}
