<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="flexarm.TwoLinkComputedTorque" guid="{926270a7-fa25-ba63-052b-85218f545c0f}" description="Computed-torque move of the two-link arm with a bounded braking per joint (Morris &amp; Madani 1995)" author="flexarm maintainers" version="0.1.0" license="see the project's README" generationTool="flexarm md_gen" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="TwoLinkComputedTorque" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000" offset="0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000" offset="0"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000" offset="0"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232" offset="0"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232" offset="0"/>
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
    <ScalarVariable name="designModeCount" valueReference="1" description="Modes per link in the residual-vibration prediction" causality="parameter" variability="fixed">
      <Integer min="1" max="4" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="moveAngle[1]" valueReference="2" description="Move of joint 1 from the angle measured at initialisation" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-10" max="10" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="moveAngle[2]" valueReference="3" description="Move of joint 2 from the angle measured at initialisation" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-10" max="10" start="-0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="moveStart" valueReference="4" description="Start of both moves" causality="parameter" variability="fixed">
      <Real unit="s" min="0" max="999" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="uncontrolledDuration" valueReference="5" description="Duration T of the symmetric move, a = 4 |angle| / T^2 (the seed's 1.18 s)" causality="parameter" variability="fixed">
      <Real unit="s" min="0.001" max="999" start="1.18"/>
    </ScalarVariable>
    <ScalarVariable name="vibrationBound[1]" valueReference="6" description="u_1max(l): bound on link 1's residual tip amplitude (seed 002 eq 62)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="1e-12" max="10" start="0.024"/>
    </ScalarVariable>
    <ScalarVariable name="vibrationBound[2]" valueReference="7" description="u_2max(l): bound on link 2's residual tip amplitude (seed 002 eq 62)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="1e-12" max="10" start="0.008"/>
    </ScalarVariable>
    <ScalarVariable name="boundBraking" valueReference="1" description="Bound the braking (false: the uncontrolled symmetric move)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="proportionalGain[1]" valueReference="8" description="Optional PD feedback on joint 1 (0: open loop)" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0" max="1e+06" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="proportionalGain[2]" valueReference="9" description="Optional PD feedback on joint 2 (0: open loop)" causality="parameter" variability="tunable">
      <Real unit="N.m/rad" min="0" max="1e+06" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="derivativeGain[1]" valueReference="10" description="Optional PD feedback on joint 1's velocity" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0" max="1e+06" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="derivativeGain[2]" valueReference="11" description="Optional PD feedback on joint 2's velocity" causality="parameter" variability="tunable">
      <Real unit="N.m.s/rad" min="0" max="1e+06" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="measuredJointAngle[1]" valueReference="20" description="theta1, from the arm" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1e+06" max="1e+06" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="measuredJointAngle[2]" valueReference="21" description="theta2, from the arm" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" min="-1e+06" max="1e+06" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="measuredJointVelocity[1]" valueReference="22" description="dtheta1/dt, from the arm" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-1e+06" max="1e+06" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="measuredJointVelocity[2]" valueReference="23" description="dtheta2/dt, from the arm" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s" min="-1e+06" max="1e+06" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="torque[1]" valueReference="30" description="tau1 = [D thetaDDot_d + h + c]_1 (seed 002 eq 60) + kp1 e1 + kd1 e1'" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="torque[2]" valueReference="31" description="tau2 = [D thetaDDot_d + h + c]_2 (seed 002 eq 60) + kp2 e2 + kd2 e2'" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="desiredJointAngle[1]" valueReference="32" description="theta1_d of the planned move" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="desiredJointAngle[2]" valueReference="33" description="theta2_d of the planned move" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rotationDuration[1]" valueReference="40" description="T_a + T_b of joint 1" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="rotationDuration[2]" valueReference="41" description="T_a + T_b of joint 2" causality="calculatedParameter" variability="fixed">
      <Real unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="brakingAcceleration[1]" valueReference="42" description="b of joint 1: the largest braking that meets vibrationBound[1]" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="brakingAcceleration[2]" valueReference="43" description="b of joint 2: the largest braking that meets vibrationBound[2]" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="predictedResidualAmplitude[1]" valueReference="44" description="Predicted residual tip amplitude of link 1 (undamped design model)" causality="calculatedParameter" variability="fixed">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="predictedResidualAmplitude[2]" valueReference="45" description="Predicted residual tip amplitude of link 2 (undamped design model)" causality="calculatedParameter" variability="fixed">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies="14 15 16 17" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="14 15 16 17" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="15" dependenciesKind="dependent"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18" dependencies="14 15 16 17" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="19" dependencies="14 15 16 17" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="20" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="15" dependenciesKind="dependent"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
