#include "model/two_link/parameters.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"

namespace flexarm::model::two_link {
namespace {

std::string errorOf(const TwoLinkParameters& p) {
  try {
    p.validate();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    return e.what();
  }
  return {};
}

TEST(TwoLinkParameters, DefaultsAreValid) { EXPECT_NO_THROW(TwoLinkParameters{}.validate()); }

TEST(TwoLinkParameters, ANegativePayloadIsRefusedNamingTheFieldAndItsRange) {
  TwoLinkParameters p;
  p.payloadMass = -1.0;
  const std::string message = errorOf(p);
  EXPECT_NE(message.find("TwoLinkParameters.payloadMass = -1"), std::string::npos) << message;
  EXPECT_NE(message.find("allowed 0 <= payloadMass <= 1000 kg"), std::string::npos) << message;
}

TEST(TwoLinkParameters, ALinkFieldIsNamedWithItsLink) {
  TwoLinkParameters p;
  p.link2.thickness = 0.0;
  EXPECT_NE(errorOf(p).find("TwoLinkParameters.link2.thickness = 0"), std::string::npos);
  p = {};
  p.link1.youngsModulus = std::nan("");
  EXPECT_NE(errorOf(p).find("link1.youngsModulus"), std::string::npos);
}

TEST(TwoLinkParameters, ModeCountOutsideOneToFourIsRefused) {
  TwoLinkParameters p;
  p.modeCount = 5;
  EXPECT_NE(errorOf(p).find("allowed 1 <= modeCount <= 4"), std::string::npos);
  p.modeCount = 0;
  EXPECT_FALSE(errorOf(p).empty());
}

TEST(TwoLinkParameters, DerivedMassesFollowFromTheGeometry) {
  const TwoLinkParameters p = aluminiumStripArm();
  // 0.5 m x 40 mm x 4 mm of aluminium at 2700 kg/m3.
  EXPECT_NEAR(p.link1.mass(), 0.5 * 0.04 * 0.004 * 2700.0, 1e-12);
  EXPECT_NEAR(p.link1.flexuralRigidity(), 70e9 * 0.04 * 0.004 * 0.004 * 0.004 / 12.0, 1e-9);
  EXPECT_NEAR(p.link1TipMass(), 0.4 + 0.216 + 0.1, 1e-12);
}

TEST(TwoLinkParameters, TheDefaultsAreTheAluminiumArmWithTheFittedStiffnessAndDamping) {
  // docs/two_link.md "The seed's arm": only E_j and c_j differ (seed_pole_fit.hpp).
  TwoLinkParameters fitted;
  const TwoLinkParameters strip = aluminiumStripArm();
  EXPECT_EQ(fitted.link1.youngsModulus, 38.663e9);
  EXPECT_EQ(fitted.link2.youngsModulus, 3.0592e9);
  EXPECT_EQ(fitted.link1.dampingCoefficient, 4.6530);
  EXPECT_EQ(fitted.link2.dampingCoefficient, 0.76466);
  EXPECT_EQ(strip.link1.youngsModulus, 70e9);
  EXPECT_EQ(strip.link2.dampingCoefficient, 0.5);
  fitted.link1.youngsModulus = fitted.link2.youngsModulus = 70e9;
  fitted.link1.dampingCoefficient = fitted.link2.dampingCoefficient = 0.5;
  EXPECT_EQ(fitted, strip);
  EXPECT_NO_THROW(strip.validate());
}

TEST(TwoLinkParameters, FormulationNamesRoundTrip) {
  EXPECT_EQ(formulationFromString(toString(Formulation::Decoupled)), Formulation::Decoupled);
  EXPECT_EQ(formulationFromString("coupled"), Formulation::Coupled);
  EXPECT_THROW(formulationFromString("rigid"), Error);
}

}  // namespace
}  // namespace flexarm::model::two_link
