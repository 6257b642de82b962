<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="flexarm.TwoLinkLqr" guid="{5a3baa95-a178-3729-60ad-888992201f2f}" description="Per-link quadratic optimal control of the two-link arm's vibration with an observer (Morris &amp; Madani 1995)" author="flexarm maintainers" version="0.1.0" license="see the project's README" generationTool="flexarm md_gen" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="TwoLinkLqr" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000" offset="0"/>
    </Unit>
    <Unit name="1/m2">
      <BaseUnit m="-2"/>
    </Unit>
    <Unit name="1/(N.m)2">
      <BaseUnit kg="-2" m="-4" s="4"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000" offset="0"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: a value was adjusted or a request could only partly be met"/>
    <Category name="logStatusDiscard" description="A step was discarded: the solver could not reach the communication point"/>
    <Category name="logStatusError" description="Errors: a call was refused or failed, with the variable or state named"/>
    <Category name="logStatusFatal" description="Fatal errors (never expected)"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logModel" description="Model set-up: natural frequencies, controller gains, closed-loop poles"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="designPayloadMass" valueReference="1" description="Payload of the design arm (the TwoLinkArm start values otherwise)" causality="parameter" variability="fixed">
      <Real unit="kg" displayUnit="g" min="0" max="1000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="designModeCount" valueReference="1" description="Modes per link in each flexible subsystem (seed 002 eqs 52-57)" causality="parameter" variability="fixed">
      <Integer min="1" max="4" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="tipDeflectionWeight" valueReference="2" description="mu: weight on u_j(l)^2 (seed 002 eq 90; the seed's 2)" causality="parameter" variability="fixed">
      <Real unit="1/m2" min="1e-12" max="1e+14" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="torqueWeight" valueReference="3" description="eta: weight on tau_j^2 (seed 002 eq 91; the seed's sqrt 2)" causality="parameter" variability="fixed">
      <Real unit="1/(N.m)2" min="1e-12" max="1e+14" start="1.4142135623730951"/>
    </ScalarVariable>
    <ScalarVariable name="processNoise" valueReference="4" description="Observer: covariance of a torque-like disturbance, (N m)^2" causality="parameter" variability="fixed">
      <Real min="1e-12" max="1e+14" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="measurementNoise" valueReference="5" description="Observer: variance of the tip deflection measurement, m^2" causality="parameter" variability="fixed">
      <Real min="1e-20" max="1e+06" start="1e-08"/>
    </ScalarVariable>
    <ScalarVariable name="feedforwardTorque[1]" valueReference="20" description="Joint 1 torque of the rigid motion (the computed-torque FMU's)" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="feedforwardTorque[2]" valueReference="21" description="Joint 2 torque of the rigid motion" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="measuredTipDeflection[1]" valueReference="22" description="u_1(l_1), from the arm" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="measuredTipDeflection[2]" valueReference="23" description="u_2(l_2), from the arm" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-100" max="100" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="torque[1]" valueReference="30" description="feedforwardTorque[1] - K_1 qhat_1 (seed 002 eq 88)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[2]" valueReference="31" description="feedforwardTorque[2] - K_2 qhat_2 (seed 002 eq 88)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="estimatedTipDeflection[1]" valueReference="32" description="C_1 qhat_1: link 1's vibration about its sag at t0" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="estimatedTipDeflection[2]" valueReference="33" description="C_2 qhat_2: link 2's vibration about its sag at t0" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="11" dependencies="7" dependenciesKind="dependent"/>
      <Unknown index="12" dependencies="8" dependenciesKind="dependent"/>
      <Unknown index="13" dependencies="" dependenciesKind=""/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="11" dependencies="7" dependenciesKind="dependent"/>
      <Unknown index="12" dependencies="8" dependenciesKind="dependent"/>
      <Unknown index="13" dependencies="" dependenciesKind=""/>
      <Unknown index="14" dependencies="" dependenciesKind=""/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
