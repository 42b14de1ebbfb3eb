// Quantities with units at the spec boundary, converted exactly where the
// decimal value allows it.
#include <gtest/gtest.h>

#include <numbers>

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
