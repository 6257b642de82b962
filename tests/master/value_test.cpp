// Values as the master moves them: strict parsing by variable type (--set), the CSV text forms,
// and typed reads and writes through a real FMU (TestGain).
#include "tools/master/value.hpp"

#include <gtest/gtest.h>

#include "master_test_support.hpp"
#include "common/error.hpp"
#include "tools/importer/fmu_package.hpp"

namespace flexarm::master {
namespace {

using md::VariableType;

TEST(Value, RealTextParsesToTheNearestDouble) {
  EXPECT_EQ(std::get<double>(parseValue(VariableType::Real, "1e-3")), 0.001);
  EXPECT_EQ(std::get<double>(parseValue(VariableType::Real, "-2.5")), -2.5);
  EXPECT_EQ(std::get<double>(parseValue(VariableType::Real, ".5")), 0.5);
}

TEST(Value, RealTextThatIsNotOneFiniteNumberIsRefused) {
  for (const char* bad : {"", " 1", "1 ", "1.5x", "abc", "nan", "inf", "-inf", "1e999"}) {
    EXPECT_THROW(parseValue(VariableType::Real, bad), Error) << "'" << bad << "'";
  }
}

TEST(Value, IntegerTextMustBeAWhole32BitNumber) {
  EXPECT_EQ(std::get<int>(parseValue(VariableType::Integer, "-7")), -7);
  EXPECT_EQ(std::get<int>(parseValue(VariableType::Integer, "+8")), 8);
  EXPECT_EQ(std::get<int>(parseValue(VariableType::Enumeration, "2")), 2);
  for (const char* bad : {"3.0", "2147483648", "", "x", "1e3"}) {
    EXPECT_THROW(parseValue(VariableType::Integer, bad), Error) << "'" << bad << "'";
  }
}

TEST(Value, BooleanTextIsTrueFalseOneOrZero) {
  EXPECT_TRUE(std::get<bool>(parseValue(VariableType::Boolean, "true")));
  EXPECT_TRUE(std::get<bool>(parseValue(VariableType::Boolean, "1")));
  EXPECT_FALSE(std::get<bool>(parseValue(VariableType::Boolean, "false")));
  EXPECT_FALSE(std::get<bool>(parseValue(VariableType::Boolean, "0")));
  EXPECT_THROW(parseValue(VariableType::Boolean, "yes"), Error);
}

TEST(Value, StringTextIsTakenAsItIs) {
  EXPECT_EQ(std::get<std::string>(parseValue(VariableType::String, " a,b ")), " a,b ");
}

TEST(Value, RefusalNamesTheTextAndWhatWasExpected) {
  try {
    parseValue(VariableType::Real, "fast");
    FAIL();
  } catch (const Error& error) {
    EXPECT_STREQ(error.what(), "'fast' is not a finite number");
  }
}

TEST(Value, CsvFormsRoundTripRealsAndSpellBooleansAsDigits) {
  // 0.1 is not representable: %.17g shows the double that was stored.
  EXPECT_EQ(formatValue(0.1), "0.1");  // the shortest text that reads back exactly
  EXPECT_EQ(std::stod(formatValue(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(formatValue(42), "42");
  EXPECT_EQ(formatValue(true), "1");
  EXPECT_EQ(formatValue(false), "0");
  EXPECT_EQ(describeValue(true), "true");
  EXPECT_EQ(describeValue(std::string("x")), "'x'");
}

TEST(Value, StartValueComesFromTheDescriptionOrIsZero) {
  md::ScalarVariable v;
  v.type = VariableType::Real;
  v.start = "2.5";
  EXPECT_EQ(std::get<double>(startValue(v)), 2.5);
  v.start.reset();
  EXPECT_EQ(std::get<double>(startValue(v)), 0.0);
  v.type = VariableType::Boolean;
  EXPECT_EQ(std::get<bool>(startValue(v)), false);
}

TEST(Value, WriteAndReadGoThroughTheFmusTypedCalls) {
  const importer::FmuPackage package(testing::masterTestFmu("TestGain"));
  const md::ModelDescription& d = package.description();
  importer::FmuInstance gain = package.open({"gain", {}, {}, false, false, testing::silentLog()});
  gain.setupExperiment(std::nullopt, 0.0, std::nullopt);
  gain.enterInitializationMode();
  writeValue(gain, *d.findVariable("k"), 3.0);
  writeValue(gain, *d.findVariable("u"), 2.0);
  EXPECT_EQ(std::get<double>(readValue(gain, *d.findVariable("y"))), 6.0);  // y = k u
  EXPECT_THROW(writeValue(gain, *d.findVariable("k"), 3), Error);  // an int for a Real
  gain.exitInitializationMode();
}

TEST(Value, AParameterSetsValueMustHaveTheVariablesType) {
  md::ScalarVariable real;
  real.name = "k";
  real.type = VariableType::Real;
  md::ScalarVariable enumeration = real;
  enumeration.type = VariableType::Enumeration;
  EXPECT_EQ(std::get<double>(parameterValue({"k", 0.5, "kg"}, real)), 0.5);
  EXPECT_EQ(std::get<int>(parameterValue({"k", 3, ""}, enumeration)), 3);  // Enumerations travel as Integers
  try {
    parameterValue({"k", true, ""}, real);
    ADD_FAILURE() << "accepted";
  } catch (const Error& error) {
    EXPECT_EQ(std::string(error.what()), "parameter value 'k' does not fit the FMU's variable type Real");
  }
}

}  // namespace
}  // namespace flexarm::master
