#include "modelDescription/rules.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>

#include "sample_descriptions.hpp"

using namespace flexarm::md;
using flexarm::md::test::minimalValidDescription;
using flexarm::md::test::realVariable;
using flexarm::md::test::unknown;
using K = DependencyKind;

namespace {

// Findings of the minimal valid description after one hand-made change.
std::vector<Finding> findingsAfter(const std::function<void(ModelDescription&)>& change, RuleOptions options = {}) {
  ModelDescription d = minimalValidDescription();
  change(d);
  return checkRules(d, options);
}

::testing::AssertionResult reports(const std::vector<Finding>& findings, const std::string& rule, Severity severity,
                                   const std::string& section) {
  for (const Finding& f : findings)
    if (f.rule == rule && f.severity == severity && f.section == section) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "no " << toString(severity) << " " << rule << " (section " << section
                                       << ") among:\n"
                                       << formatFindings(findings);
}

ScalarVariable& var(ModelDescription& d, std::uint32_t index) { return d.modelVariables[index - 1]; }

}  // namespace

TEST(Rules, FindNothingInACorrectDescription) {
  const std::vector<Finding> findings = checkRules(minimalValidDescription(), RuleOptions{true});
  EXPECT_TRUE(findings.empty()) << formatFindings(findings);
  EXPECT_TRUE(passes(findings));
}

TEST(Rules, FindNoErrorInTheRichDescription) {
  const std::vector<Finding> findings = checkRules(flexarm::md::test::richDescription(), RuleOptions{true});
  EXPECT_TRUE(findings.empty()) << formatFindings(findings);
}

// --- fmiModelDescription and interfaces (2.2.1, 4.3.1) ----------------------------------------

TEST(Rules, RequireFmiVersionTwoPointZero) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.fmiVersion = "2.0.4"; }), "fmi-version", Severity::Error, "2.2.1"));
}

TEST(Rules, WarnOfAnEmptyModelNameButPassIt) {
  // The schema requires the attribute; the standard asks nothing of its text (2.2.1).
  const auto findings = findingsAfter([](auto& d) { d.modelName.clear(); });
  EXPECT_TRUE(reports(findings, "model-name", Severity::Warning, "2.2.1"));
  EXPECT_TRUE(passes(findings));
}

TEST(Rules, WarnOfAnEmptyGuidButPassIt) {
  // 2.2.1 calls the guid the description's "fingerprint" and has no "must" for its text.
  const auto findings = findingsAfter([](auto& d) { d.guid.clear(); });
  EXPECT_TRUE(reports(findings, "guid", Severity::Warning, "2.2.1"));
  EXPECT_TRUE(passes(findings));
}

TEST(Rules, RequireAnInterfaceElementButNotCoSimulationInParticular) {
  // fmi2ModelDescription.xsd: of ModelExchange and CoSimulation "At least one of the elements must
  // be present"; a Model Exchange FMU alone is valid.
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.coSimulation.reset(); }), "interface-present",
                      Severity::Error, "2.2.1"));
  EXPECT_TRUE(passes(findingsAfter([](auto& d) {
    d.modelExchange = ModelExchangeInterface{d.coSimulation->modelIdentifier};
    d.coSimulation.reset();
  })));
}

TEST(Rules, RequireTheModelIdentifierToBeACIdentifier) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.coSimulation->modelIdentifier = "flexible-arm"; }),
                      "model-identifier", Severity::Error, "4.3.1"));
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.modelExchange = ModelExchangeInterface{"9lives"}; }),
                      "model-identifier", Severity::Error, "3.3.1"));
}

// --- units, types, log categories, default experiment (2.2.2 - 2.2.5) --------------------------

TEST(Rules, RejectAUnitDefinedTwice) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.units.push_back(Unit{"rad", std::nullopt, {}}); }),
                      "unique-unit-names", Severity::Error, "2.2.2"));
}

TEST(Rules, RejectADisplayUnitDefinedTwiceForOneUnit) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.units[1].displayUnits.push_back(DisplayUnit{"deg", 1, 0}); }),
                      "unique-display-unit-names", Severity::Error, "2.2.2"));
}

TEST(Rules, RequireTheUnitOfAVariableToBeDefined) {
  EXPECT_TRUE(
      reports(findingsAfter([](auto& d) { var(d, 1).unit = "kN.m"; }), "unit-declared", Severity::Error, "2.2.2"));
}

TEST(Rules, RejectADisplayUnitWithoutAUnit) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 2).unit.clear(); }), "display-unit-declared",
                      Severity::Error, "2.2.7"));
}

TEST(Rules, WarnAboutADisplayUnitThatIsNotADisplayUnitOfTheVariablesUnit) {
  // 2.2.7 says such a displayUnit is ignored, so it is legal but suspicious.
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 2).displayUnit = "rpm"; }), "display-unit-declared",
                      Severity::Warning, "2.2.7"));
}

TEST(Rules, RequireTheDeclaredTypeToExist) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 2).declaredType = "Angle"; }), "declared-type",
                      Severity::Error, "2.2.3"));
}

TEST(Rules, RequireTheDeclaredTypeToBeOfTheVariablesType) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        SimpleType t;
                        t.name = "Count";
                        t.type = VariableType::Integer;
                        d.typeDefinitions.push_back(t);
                        var(d, 2).declaredType = "Count";
                      }),
                      "declared-type", Severity::Error, "2.2.7"));
}

TEST(Rules, RequireADeclaredTypeForAnEnumerationVariable) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        ScalarVariable e;
                        e.name = "mode";
                        e.type = VariableType::Enumeration;
                        e.variability = Variability::Discrete;
                        d.modelVariables.push_back(e);
                      }),
                      "declared-type", Severity::Error, "2.2.7"));
}

TEST(Rules, UseTheUnitOfTheDeclaredTypeWhenTheVariableGivesNone) {
  const auto findings = findingsAfter([](auto& d) {
    SimpleType t;
    t.name = "Angle";
    t.type = VariableType::Real;
    t.unit = "rad";
    d.typeDefinitions.push_back(t);
    var(d, 2).unit.clear();  // displayUnit deg now needs the type's unit rad
    var(d, 2).declaredType = "Angle";
  });
  EXPECT_TRUE(passes(findings)) << formatFindings(findings);
}

TEST(Rules, RejectATypeDefinedTwice) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        SimpleType t;
                        t.name = "T";
                        d.typeDefinitions = {t, t};
                      }),
                      "unique-type-names", Severity::Error, "2.2.3"));
}

TEST(Rules, RejectATypeNamedLikeAVariable) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        SimpleType t;
                        t.name = "torque";
                        d.typeDefinitions = {t};
                      }),
                      "type-name-clash", Severity::Error, "2.2.3"));
}

TEST(Rules, RejectAnEnumerationWithoutItemsOrWithARepeatedValue) {
  SimpleType t;
  t.name = "Mode";
  t.type = VariableType::Enumeration;
  EXPECT_TRUE(reports(findingsAfter([&](auto& d) { d.typeDefinitions = {t}; }), "enumeration-items", Severity::Error,
                      "2.2.3"));
  t.items = {{"off", 0, ""}, {"on", 0, ""}};
  EXPECT_TRUE(reports(findingsAfter([&](auto& d) { d.typeDefinitions = {t}; }), "enumeration-items", Severity::Error,
                      "2.2.3"));
}

TEST(Rules, RejectALogCategoryDefinedTwice) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.logCategories = {{"logAll", ""}, {"logAll", "again"}}; }),
                      "unique-log-categories", Severity::Error, "2.2.4"));
}

TEST(Rules, WarnAboutADefaultExperimentThatEndsBeforeItStarts) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.defaultExperiment = DefaultExperiment{1.0, 0.5, {}, {}}; }),
                      "default-experiment", Severity::Warning, "2.2.5"));
}

// --- ModelVariables (2.2.7, 2.2.9) ---------------------------------------------------------------

TEST(Rules, RequireStructuredNamesWhenTheConventionIsStructured) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 3).name = "gain factor"; }), "variable-name",
                      Severity::Error, "2.2.9"));
}

TEST(Rules, AllowSpacesButNoLineBreaksInFlatNames) {
  const auto withSpace = findingsAfter([](auto& d) {
    d.variableNamingConvention = NamingConvention::Flat;
    var(d, 3).name = "gain factor";
  });
  EXPECT_TRUE(withSpace.empty()) << formatFindings(withSpace);
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        d.variableNamingConvention = NamingConvention::Flat;
                        var(d, 3).name = "gain\nfactor";
                      }),
                      "variable-name", Severity::Error, "2.2.9"));
}

TEST(Rules, RejectTwoVariablesWithTheSameName) {
  EXPECT_TRUE(
      reports(findingsAfter([](auto& d) { var(d, 3).name = "torque"; }), "unique-names", Severity::Error, "2.2.7"));
}

TEST(Rules, WarnAboutASharedValueReferenceBecauseAliasesAreLegal) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 3).valueReference = 1; }), "unique-value-references",
                      Severity::Warning, "2.2.7"));
}

TEST(Rules, RejectASharedValueReferenceWhenStrict) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 3).valueReference = 1; }, RuleOptions{true}),
                      "unique-value-references", Severity::Error, "2.2.7"));
}

TEST(Rules, AllowTheSameValueReferenceInAnotherBaseType) {
  const auto findings = findingsAfter(
      [](auto& d) {
        ScalarVariable b;
        b.name = "flag";
        b.valueReference = 1;  // like torque, but Boolean
        b.type = VariableType::Boolean;
        b.variability = Variability::Discrete;
        b.initial = Initial::Exact;
        b.start = "false";
        d.modelVariables.push_back(b);
      },
      RuleOptions{true});
  EXPECT_TRUE(findings.empty()) << formatFindings(findings);
}

TEST(Rules, RejectEachIllegalCausalityVariabilityPairOfTheTable) {
  // One per lower-case letter of the table in 2.2.7.
  const std::pair<Causality, Variability> illegal[] = {
      {Causality::Input, Variability::Constant},              // (a)
      {Causality::Parameter, Variability::Continuous},        // (b)
      {Causality::Independent, Variability::Discrete},        // (c)
      {Causality::Input, Variability::Tunable},               // (d)
      {Causality::Output, Variability::Fixed},                // (e)
  };
  for (const auto& pair : illegal)
    EXPECT_TRUE(reports(findingsAfter([&](auto& d) {
                          var(d, 3).causality = pair.first;
                          var(d, 3).variability = pair.second;
                        }),
                        "causality-variability", Severity::Error, "2.2.7"))
        << toString(pair.first) << " x " << toString(pair.second);
}

TEST(Rules, RejectInitialOnAnInput) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 1).initial = Initial::Exact; }), "initial-allowed",
                      Severity::Error, "2.2.7"));
}

TEST(Rules, RejectInitialApproxOnAParameter) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 3).initial = Initial::Approx; }), "initial-allowed",
                      Severity::Error, "2.2.7"));
}

TEST(Rules, RequireAStartValueForAnInput) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 1).start.reset(); }), "start-required", Severity::Error,
                      "2.2.7"));
}

TEST(Rules, RequireAStartValueForAParameter) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 3).start.reset(); }), "start-required", Severity::Error,
                      "2.2.7"));
}

TEST(Rules, RequireAStartValueForAnOutputWithInitialExact) {
  const auto findings = findingsAfter([](auto& d) { var(d, 2).initial = Initial::Exact; });
  EXPECT_TRUE(reports(findings, "start-required", Severity::Error, "2.2.7"));
}

TEST(Rules, RejectAStartValueOnACalculatedOutput) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 2).start = "0"; }), "start-forbidden", Severity::Error,
                      "2.2.7"));
}

TEST(Rules, RejectAStartValueOnTheIndependentVariable) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        ScalarVariable t = realVariable("time", 9, Causality::Independent, Variability::Continuous);
                        t.start = "0";
                        d.modelVariables.push_back(t);
                      }),
                      "start-forbidden", Severity::Error, "2.2.7"));
}

TEST(Rules, RejectAStartValueThatIsNotOfTheVariablesType) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 3).start = "one"; }), "start-lexical", Severity::Error,
                      "2.2.7"));
}

TEST(Rules, RejectAContinuousVariableThatIsNotReal) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        ScalarVariable i;
                        i.name = "count";
                        i.type = VariableType::Integer;
                        i.variability = Variability::Continuous;
                        d.modelVariables.push_back(i);
                      }),
                      "continuous-non-real", Severity::Error, "2.2.7"));
}

TEST(Rules, AllowAtMostOneIndependentVariable) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        d.modelVariables.push_back(realVariable("t1", 8, Causality::Independent, Variability::Continuous));
                        d.modelVariables.push_back(realVariable("t2", 9, Causality::Independent, Variability::Continuous));
                      }),
                      "independent", Severity::Error, "2.2.7"));
}

TEST(Rules, RejectAStartValueBelowMin) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 3).min = 2.0; }), "bounds", Severity::Error, "2.2.7"));
}

TEST(Rules, RejectMinAboveMax) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        var(d, 2).min = 1.0;
                        var(d, 2).max = 0.0;
                      }),
                      "bounds", Severity::Error, "2.2.7"));
}

TEST(Rules, RejectAnIntegerStartAboveTheMaxOfItsDeclaredType) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        SimpleType t;
                        t.name = "Count";
                        t.type = VariableType::Integer;
                        t.integerMax = 10;
                        d.typeDefinitions.push_back(t);
                        ScalarVariable i;
                        i.name = "count";
                        i.type = VariableType::Integer;
                        i.causality = Causality::Parameter;
                        i.variability = Variability::Fixed;
                        i.declaredType = "Count";
                        i.start = "11";
                        d.modelVariables.push_back(i);
                      }),
                      "bounds", Severity::Error, "2.2.7"));
}

TEST(Rules, RejectADerivativeIndexOutsideTheVariables) {
  EXPECT_TRUE(
      reports(findingsAfter([](auto& d) { var(d, 2).derivative = 7; }), "derivative", Severity::Error, "2.2.7"));
}

TEST(Rules, RejectReinitInACoSimulationOnlyFmu) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 2).reinit = true; }), "reinit", Severity::Error, "2.2.7"));
}

TEST(Rules, RejectCanHandleMultipleSetPerTimeInstantInACoSimulationOnlyFmu) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { var(d, 1).canHandleMultipleSetPerTimeInstant = true; }),
                      "multiple-set", Severity::Error, "2.2.7"));
}

// --- ModelStructure (2.2.8) ------------------------------------------------------------------

TEST(Rules, RequireEveryOutputInOutputs) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.modelStructure.outputs.clear(); }), "outputs-complete",
                      Severity::Error, "2.2.8"));
}

TEST(Rules, RejectAnOutputListedTwice) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.modelStructure.outputs.push_back(d.modelStructure.outputs[0]); }),
                      "outputs-complete", Severity::Error, "2.2.8"));
}

TEST(Rules, RejectANonOutputInOutputs) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.modelStructure.outputs.push_back(unknown(3, {}, {})); }),
                      "outputs-only-outputs", Severity::Error, "2.2.8"));
}

TEST(Rules, OnlyNoteOutputsOutOfIndexOrderBecauseTheExporterDefinesTheOrder) {
  const auto findings = findingsAfter([](auto& d) {
    ScalarVariable y = realVariable("y", 4, Causality::Output, Variability::Continuous);
    d.modelVariables.push_back(y);
    d.modelStructure.outputs.insert(d.modelStructure.outputs.begin(), unknown(4, {}, {}));
    d.modelStructure.initialUnknowns.push_back(unknown(4, {}, {}));
  });
  EXPECT_TRUE(reports(findings, "outputs-order", Severity::Info, "2.2.8"));
  EXPECT_TRUE(passes(findings)) << formatFindings(findings);
}

TEST(Rules, RejectAnUnknownIndexOutsideTheVariables) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.modelStructure.outputs.push_back(unknown(4, {}, {})); }),
                      "unknown-index", Severity::Error, "2.2.8"));
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.modelStructure.initialUnknowns.push_back(unknown(0, {}, {})); }),
                      "unknown-index", Severity::Error, "2.2.8"));
}

TEST(Rules, RejectADerivativesEntryThatIsNotAStateDerivative) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.modelStructure.derivatives.push_back(unknown(2, {}, {})); }),
                      "derivatives", Severity::Error, "2.2.8"));
}

TEST(Rules, RequireEveryCalculatedOutputInInitialUnknowns) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.modelStructure.initialUnknowns.clear(); }), "initial-unknowns",
                      Severity::Error, "2.2.8"));
}

TEST(Rules, RequireEveryCalculatedParameterInInitialUnknowns) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        d.modelVariables.push_back(
                            realVariable("c", 4, Causality::CalculatedParameter, Variability::Fixed));
                      }),
                      "initial-unknowns", Severity::Error, "2.2.8"));
}

TEST(Rules, RejectAnInputInInitialUnknowns) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        d.modelStructure.initialUnknowns.insert(d.modelStructure.initialUnknowns.begin(),
                                                                unknown(1, {}, {}));
                      }),
                      "initial-unknowns", Severity::Error, "2.2.8"));
}

TEST(Rules, RequireInitialUnknownsInIndexOrder) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        d.modelVariables.push_back(
                            realVariable("c", 4, Causality::CalculatedParameter, Variability::Fixed));
                        d.modelStructure.initialUnknowns.insert(d.modelStructure.initialUnknowns.begin(),
                                                                unknown(4, {3}, {K::Dependent}));
                      }),
                      "initial-unknowns", Severity::Error, "2.2.8"));
}

TEST(Rules, RejectADependencyThatIsNotAVariableIndex) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.modelStructure.outputs[0] = unknown(2, {99}, {K::Dependent}); }),
                      "dependencies-index", Severity::Error, "2.2.8"));
}

TEST(Rules, RequireDependenciesInAscendingOrder) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        d.modelStructure.initialUnknowns[0] = unknown(2, {3, 1}, {K::Dependent, K::Dependent});
                      }),
                      "dependencies-order", Severity::Error, "2.2.8"));
}

TEST(Rules, WarnOfAParameterAsADependencyOfAnOutputButPassIt) {
  // 2.2.8: the Knowns of Outputs are inputs, continuous states and the independent variable; it
  // defines them but does not forbid listing another variable (the Reference FMUs list parameters).
  const auto findings = findingsAfter([](auto& d) { d.modelStructure.outputs[0] = unknown(2, {3}, {K::Dependent}); });
  EXPECT_TRUE(reports(findings, "dependencies-causality", Severity::Warning, "2.2.8"));
  EXPECT_TRUE(passes(findings)) << formatFindings(findings);
}

TEST(Rules, WarnOfACalculatedVariableAsADependencyOfAnInitialUnknown) {
  // 2.2.8: the Knowns of InitialUnknowns are inputs, variables with initial exact and the
  // independent variable; hubAngle (calculated) is itself unknown. No "must" forbids the entry.
  const auto findings = findingsAfter([](auto& d) {
    d.modelVariables.push_back(realVariable("y", 4, Causality::Output, Variability::Continuous));
    d.modelStructure.outputs.push_back(unknown(4, {}, {}));
    d.modelStructure.initialUnknowns.push_back(unknown(4, {2}, {K::Dependent}));
  });
  EXPECT_TRUE(reports(findings, "dependencies-causality", Severity::Warning, "2.2.8"));
  EXPECT_TRUE(passes(findings)) << formatFindings(findings);
}

TEST(Rules, RequireDependenciesKindToMatchDependenciesInLength) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        d.modelStructure.outputs[0].dependenciesKind = std::vector<K>{K::Dependent, K::Dependent};
                      }),
                      "dependencies-kind", Severity::Error, "2.2.8"));
}

TEST(Rules, RejectDependenciesKindWithoutDependencies) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) { d.modelStructure.outputs[0].dependencies.reset(); }),
                      "dependencies-kind", Severity::Error, "2.2.8"));
}

TEST(Rules, RejectFixedTunableOrDiscreteKindsInInitialUnknowns) {
  EXPECT_TRUE(reports(findingsAfter([](auto& d) {
                        d.modelStructure.initialUnknowns[0].dependenciesKind = std::vector<K>{K::Dependent, K::Tunable};
                      }),
                      "dependencies-kind", Severity::Error, "2.2.8"));
}

TEST(Rules, AllowATunableKindInOutputsOfARealUnknown) {
  const auto findings =
      findingsAfter([](auto& d) { d.modelStructure.outputs[0].dependenciesKind = std::vector<K>{K::Tunable}; });
  EXPECT_TRUE(findings.empty()) << formatFindings(findings);
}

TEST(Rules, WarnOfAConstantKindForAnUnknownThatIsNotRealButPassIt) {
  // 2.2.8 gives "constant" "only for Real variables": a factor means nothing for an Integer, and
  // the Reference FMU Feedthrough declares it on its Integer and Boolean outputs.
  const auto findings = findingsAfter([](auto& d) {
    ScalarVariable n;
    n.name = "n";
    n.valueReference = 1;
    n.type = VariableType::Integer;
    n.causality = Causality::Output;
    n.variability = Variability::Discrete;
    d.modelVariables.push_back(n);
    d.modelStructure.outputs.push_back(unknown(4, {1}, {K::Constant}));
    d.modelStructure.initialUnknowns.push_back(unknown(4, {1}, {K::Dependent}));
  });
  EXPECT_TRUE(reports(findings, "dependencies-kind", Severity::Warning, "2.2.8"));
  EXPECT_TRUE(passes(findings)) << formatFindings(findings);
}

TEST(Rules, FormatEachFindingWithSeverityRuleSectionAndLocation) {
  const std::vector<Finding> findings = {
      Finding{"unique-names", "2.2.7", Severity::Error, "ModelVariables/ScalarVariable[3] 'x'", "taken"}};
  EXPECT_EQ(formatFindings(findings),
            "error [unique-names, FMI 2.0 section 2.2.7] ModelVariables/ScalarVariable[3] 'x': taken\n");
  EXPECT_FALSE(passes(findings));
}
