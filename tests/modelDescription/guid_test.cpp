#include "modelDescription/guid.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <utility>
#include <vector>

#include "modelDescription/sha1.hpp"
#include "sample_descriptions.hpp"

using namespace flexarm::md;
using flexarm::md::test::richDescription;

TEST(Guid, HasTheBracedEightFourFourFourTwelveHexForm) {
  // (std::regex is avoided: GCC 12 warns inside it under the sanitizers.)
  const std::string guid = computeGuid(richDescription());
  ASSERT_EQ(guid.size(), 38u) << guid;
  EXPECT_EQ(guid.front(), '{');
  EXPECT_EQ(guid.back(), '}');
  for (std::size_t i = 1; i + 1 < guid.size(); ++i) {
    const bool dash = i == 9 || i == 14 || i == 19 || i == 24;
    const char c = guid[i];
    if (dash)
      EXPECT_EQ(c, '-') << guid;
    else
      EXPECT_TRUE((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f')) << guid;
  }
}

TEST(Guid, IsTheFirst128BitsOfTheSha1OfTheCanonicalText) {
  const ModelDescription d = richDescription();
  const std::string hex = toHex(sha1(canonicalInterfaceText(d)));
  std::string expected = "{" + hex.substr(0, 8) + "-" + hex.substr(8, 4) + "-" + hex.substr(12, 4) + "-" +
                         hex.substr(16, 4) + "-" + hex.substr(20, 12) + "}";
  EXPECT_EQ(computeGuid(d), expected);
}

TEST(Guid, IsStableAcrossTwoIdenticalDescriptions) {
  EXPECT_EQ(computeGuid(richDescription()), computeGuid(richDescription()));
}

TEST(Guid, IgnoresTheGuidItselfTheGenerationToolAndTheGenerationDateAndTime) {
  ModelDescription a = richDescription();
  ModelDescription b = richDescription();
  b.guid = "{something else}";
  b.generationTool = "flexarm 9.9.9 (commit 0123456789ab, with uncommitted changes)";
  b.generationDateAndTime = "2031-12-31T23:59:59Z";
  EXPECT_EQ(computeGuid(a), computeGuid(b));
}

TEST(Guid, ChangesWhenAnyAttributeOfAVariableChanges) {
  // Each mutation touches one attribute of variable 2 (torque) or 11 (x); all GUIDs must differ
  // from the original and from each other.
  using Mutation = std::pair<const char*, std::function<void(ScalarVariable&)>>;
  const std::vector<Mutation> mutations = {
      {"name", [](ScalarVariable& v) { v.name = "torque2"; }},
      {"valueReference", [](ScalarVariable& v) { v.valueReference = 99; }},
      {"description", [](ScalarVariable& v) { v.description = "other"; }},
      {"type", [](ScalarVariable& v) { v.type = VariableType::Integer; }},
      {"causality", [](ScalarVariable& v) { v.causality = Causality::Parameter; }},
      {"variability", [](ScalarVariable& v) { v.variability = Variability::Discrete; }},
      {"initial", [](ScalarVariable& v) { v.initial = Initial::Approx; }},
      {"canHandleMultipleSetPerTimeInstant", [](ScalarVariable& v) { v.canHandleMultipleSetPerTimeInstant = true; }},
      {"declaredType", [](ScalarVariable& v) { v.declaredType = "Angle"; }},
      {"quantity", [](ScalarVariable& v) { v.quantity = "Torque"; }},
      {"unit", [](ScalarVariable& v) { v.unit = "rad"; }},
      {"displayUnit", [](ScalarVariable& v) { v.displayUnit = "deg"; }},
      {"relativeQuantity", [](ScalarVariable& v) { v.relativeQuantity = true; }},
      {"min", [](ScalarVariable& v) { v.min = -4.0; }},
      {"min absent", [](ScalarVariable& v) { v.min.reset(); }},
      {"max", [](ScalarVariable& v) { v.max = 4.0; }},
      {"nominal", [](ScalarVariable& v) { v.nominal = 2.0000000000000004; }},  // one ulp away from 2
      {"unbounded", [](ScalarVariable& v) { v.unbounded = true; }},
      {"integerMin", [](ScalarVariable& v) { v.integerMin = 0; }},
      {"integerMax", [](ScalarVariable& v) { v.integerMax = 0; }},
      {"start", [](ScalarVariable& v) { v.start = "0.0"; }},
      {"start absent", [](ScalarVariable& v) { v.start.reset(); }},
      {"derivative", [](ScalarVariable& v) { v.derivative = 3; }},
      {"reinit", [](ScalarVariable& v) { v.reinit = true; }},
  };
  const std::string original = computeGuid(richDescription());
  std::set<std::string> seen{original};
  for (const auto& [what, mutate] : mutations) {
    ModelDescription d = richDescription();
    mutate(d.modelVariables[1]);
    const std::string guid = computeGuid(d);
    EXPECT_NE(guid, original) << what;
    EXPECT_TRUE(seen.insert(guid).second) << what << " gives the GUID of another mutation";
  }
}

TEST(Guid, ChangesWithTheInterfaceOutsideTheVariables) {
  const std::string original = computeGuid(richDescription());
  std::vector<std::function<void(ModelDescription&)>> mutations = {
      [](ModelDescription& d) { d.modelName = "Other"; },
      [](ModelDescription& d) { d.coSimulation->modelIdentifier = "Other"; },
      [](ModelDescription& d) { d.coSimulation->canGetAndSetFMUstate = false; },
      [](ModelDescription& d) { d.coSimulation->maxOutputDerivativeOrder = 2; },
      [](ModelDescription& d) { d.modelExchange.reset(); },
      [](ModelDescription& d) { d.units[0].displayUnits[0].factor = 57.3; },
      [](ModelDescription& d) { d.units[2].baseUnit->offset = 273.0; },
      [](ModelDescription& d) { d.typeDefinitions[2].items[1].value = 2; },
      [](ModelDescription& d) { d.defaultExperiment.stopTime = 11.0; },
      [](ModelDescription& d) { d.defaultExperiment.tolerance.reset(); },
      [](ModelDescription& d) { d.modelStructure.outputs[0].dependencies->clear(); },
      [](ModelDescription& d) { d.modelStructure.outputs[1].dependencies.reset(); },
      [](ModelDescription& d) { d.modelStructure.initialUnknowns.pop_back(); },
      [](ModelDescription& d) { d.logCategories.pop_back(); },
      [](ModelDescription& d) { d.variableNamingConvention = NamingConvention::Flat; },
  };
  for (std::size_t i = 0; i < mutations.size(); ++i) {
    ModelDescription d = richDescription();
    mutations[i](d);
    EXPECT_NE(computeGuid(d), original) << "mutation " << i;
  }
}

TEST(Guid, DoesNotConfuseAFieldBoundaryWithItsContent) {
  // Without length prefixes "ab" + "c" and "a" + "bc" would give the same text.
  ModelDescription a = richDescription();
  ModelDescription b = richDescription();
  a.author = "ab";
  a.version = "c";
  b.author = "a";
  b.version = "bc";
  EXPECT_NE(computeGuid(a), computeGuid(b));
}
