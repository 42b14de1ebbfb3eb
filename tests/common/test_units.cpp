// Quantities with units at the spec boundary, converted exactly where the
// decimal value allows it.
#include <gtest/gtest.h>

#include <numbers>

#include "sdgfrac/common/errors.hpp"
#include "sdgfrac/common/units.hpp"

using sdgfrac::Dimension;
using sdgfrac::parse_quantity;

TEST(Units, SubUnitsConvertToTheNearestDouble) {
  EXPECT_EQ(*parse_quantity("10us", Dimension::time), 1e-5);
  EXPECT_EQ(*parse_quantity("-20us", Dimension::time), -2e-5);
  EXPECT_EQ(*parse_quantity("1.7ms", Dimension::time), 1.7e-3);
  EXPECT_EQ(*parse_quantity("50um", Dimension::length), 50e-6);
  EXPECT_EQ(*parse_quantity("5 mm", Dimension::length), 5e-3);
  EXPECT_EQ(*parse_quantity("2.425MPa", Dimension::stress), 2.425e6);
  EXPECT_EQ(*parse_quantity("500kPa", Dimension::stress), 5e5);
  EXPECT_EQ(*parse_quantity("48h", Dimension::time), 172800.0);
  EXPECT_DOUBLE_EQ(*parse_quantity("90deg", Dimension::angle), std::numbers::pi / 2);
}

TEST(Units, BareNumbersAreSI) {
  EXPECT_EQ(*parse_quantity("0.1", Dimension::length), 0.1);
  EXPECT_EQ(*parse_quantity("+3", Dimension::stress), 3.0);
}

TEST(Units, RejectsOtherDimensionsUnknownUnitsAndNonNumbers) {
  EXPECT_FALSE(parse_quantity("10MPa", Dimension::time));
  EXPECT_FALSE(parse_quantity("10 parsecs", Dimension::length));
  EXPECT_FALSE(parse_quantity("ten", Dimension::length));
  EXPECT_FALSE(parse_quantity("", Dimension::length));
  EXPECT_FALSE(parse_quantity("nan", Dimension::length));
  EXPECT_FALSE(parse_quantity("+-1", Dimension::length));
}

TEST(Units, RejectsResultsThatOverflowOrAreSubnormalInSI) {
  EXPECT_FALSE(parse_quantity("1e308h", Dimension::time));    // 3.6e311 s
  EXPECT_FALSE(parse_quantity("1e-310s", Dimension::time));   // subnormal
  EXPECT_FALSE(parse_quantity("1e-300ns", Dimension::time));  // 1e-309 s, subnormal after the unit
  EXPECT_FALSE(parse_quantity("1e400", Dimension::length));
  EXPECT_EQ(*parse_quantity("0s", Dimension::time), 0.0);
  EXPECT_EQ(*parse_quantity("1e-300", Dimension::time), 1e-300);
  EXPECT_NE(sdgfrac::quantity_problem("1e308h", Dimension::time).find("infinity"), std::string::npos);
  EXPECT_NE(sdgfrac::quantity_problem("1e-310s", Dimension::time).find("normal"), std::string::npos);
  EXPECT_EQ(sdgfrac::quantity_problem("10us", Dimension::time), "");
}

TEST(Errors, MessagesAreOneLineWithControlCharactersEscaped) {
  EXPECT_EQ(sdgfrac::one_line(std::string("a\nb\tc\0d\x7f", 8)), "a\\nb\\tc\\x00d\\x7f");
  const sdgfrac::InputError e("f.toml:3", "loading.ramp_time", "10\nus", "bad\r\n");
  EXPECT_EQ(std::string(e.what()), "f.toml:3: loading.ramp_time = '10\\nus': bad\\r\\n");
}
