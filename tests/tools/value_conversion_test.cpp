// The resolved conversion the master applies on a connection (tools/ssp/value_conversion.hpp).
#include "tools/ssp/value_conversion.hpp"

#include <gtest/gtest.h>

namespace flexarm::ssp {
namespace {

TEST(ValueConversion, AffineStepsApplyTheirFormulaInOrder) {
  // degC -> SI (+273.15), then SI -> degF ((x - 255.372...) / (5/9)).
  const double f = 5.0 / 9.0, o = 273.15 - 32.0 * 5.0 / 9.0;
  const ValueConversion conversion{{AffineStep{1.0, 273.15, false}, AffineStep{f, o, true}}};
  EXPECT_EQ(conversion.apply(100.0), ((100.0 + 273.15) - o) / f);
  EXPECT_NEAR(conversion.apply(100.0), 212.0, 1e-12);
  EXPECT_FALSE(conversion.isIdentity());
  EXPECT_TRUE(ValueConversion{}.isIdentity());
  EXPECT_EQ(ValueConversion{}.apply(0.1), 0.1);
}

TEST(ValueConversion, TablesChangeTheValuesTheyListAndPassTheOthers) {
  const ValueConversion integers{{IntegerTableStep{{{1, 2}, {2, 1}}}}};
  EXPECT_EQ(integers.apply(1), 2);
  EXPECT_EQ(integers.apply(2), 1);
  EXPECT_EQ(integers.apply(3), 3);
  const ValueConversion booleans{{BooleanTableStep{{{false, true}}}}};
  EXPECT_TRUE(booleans.apply(false));
  EXPECT_TRUE(booleans.apply(true));
}

}  // namespace
}  // namespace flexarm::ssp
