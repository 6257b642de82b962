<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="flexarm.TwoLinkArm" guid="{fc67d035-2cef-039f-a69c-2087ba6e103c}" description="Two-flexible-link arm in the vertical plane: rigid Lagrange-Euler motion and tip-load-corrected assumed modes per link, seed or coupled formulation (Morris &amp; Madani 1995)" author="flexarm maintainers" version="0.1.0" license="see the project's README" generationTool="flexarm md_gen" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="TwoLinkArm" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000" offset="0"/>
    </Unit>
    <Unit name="N/m2">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="kg/s">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000" offset="0"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232" offset="0"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="flexarm.Formulation">
      <Enumeration>
        <Item name="decoupled" value="1" description="seed 002 eqs 33 and 52-59"/>
        <Item name="coupled" value="2" description="one Lagrangian over joint angles and modal coordinates"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="Warnings: a value was adjusted or a request could only partly be met"/>
    <Category name="logStatusDiscard" description="A step was discarded: the solver could not reach the communication point"/>
    <Category name="logStatusError" description="Errors: a call was refused or failed, with the variable or state named"/>
    <Category name="logStatusFatal" description="Fatal errors (never expected)"/>
    <Category name="logCalls" description="Every FMI call with its arguments"/>
    <Category name="logModel" description="Model set-up: natural frequencies, controller gains, closed-loop poles"/>
    <Category name="logAll" description="All of the above"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="3" tolerance="1e-08" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="link1Length" valueReference="1" description="Length l of link 1 (shoulder to elbow)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="link1Width" valueReference="2" description="Horizontal extent of the section of link 1 (shoulder to elbow) (stiff direction)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="1e-06" max="0.5" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="link1Thickness" valueReference="3" description="Vertical extent of the section of link 1 (shoulder to elbow); I = width thickness^3 / 12" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="1e-06" max="0.5" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="link1YoungsModulus" valueReference="4" description="Young's modulus E of link 1 (shoulder to elbow)" causality="parameter" variability="fixed">
      <Real unit="N/m2" min="1e+06" max="1e+13" start="7e+10"/>
    </ScalarVariable>
    <ScalarVariable name="link1Density" valueReference="5" description="Mass density of link 1 (shoulder to elbow)" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="1" max="1e+05" start="2700"/>
    </ScalarVariable>
    <ScalarVariable name="link1ShearModulus" valueReference="6" description="Shear modulus G of link 1 (shoulder to elbow) (seed 002 eq 29, with shearCorrection)" causality="parameter" variability="fixed">
      <Real unit="N/m2" min="1e+05" max="1e+13" start="2.6e+10"/>
    </ScalarVariable>
    <ScalarVariable name="link1Damping" valueReference="7" description="Damping coefficient c_j on every mode of link 1 (shoulder to elbow) (seed 002 eq 39)" causality="parameter" variability="fixed">
      <Real unit="kg/s" min="0" max="10000" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="link2Length" valueReference="11" description="Length l of link 2 (elbow to payload)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="10" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="link2Width" valueReference="12" description="Horizontal extent of the section of link 2 (elbow to payload) (stiff direction)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="1e-06" max="0.5" start="0.04"/>
    </ScalarVariable>
    <ScalarVariable name="link2Thickness" valueReference="13" description="Vertical extent of the section of link 2 (elbow to payload); I = width thickness^3 / 12" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="1e-06" max="0.5" start="0.004"/>
    </ScalarVariable>
    <ScalarVariable name="link2YoungsModulus" valueReference="14" description="Young's modulus E of link 2 (elbow to payload)" causality="parameter" variability="fixed">
      <Real unit="N/m2" min="1e+06" max="1e+13" start="7e+10"/>
    </ScalarVariable>
    <ScalarVariable name="link2Density" valueReference="15" description="Mass density of link 2 (elbow to payload)" causality="parameter" variability="fixed">
      <Real unit="kg/m3" min="1" max="1e+05" start="2700"/>
    </ScalarVariable>
    <ScalarVariable name="link2ShearModulus" valueReference="16" description="Shear modulus G of link 2 (elbow to payload) (seed 002 eq 29, with shearCorrection)" causality="parameter" variability="fixed">
      <Real unit="N/m2" min="1e+05" max="1e+13" start="2.6e+10"/>
    </ScalarVariable>
    <ScalarVariable name="link2Damping" valueReference="17" description="Damping coefficient c_j on every mode of link 2 (elbow to payload) (seed 002 eq 39)" causality="parameter" variability="fixed">
      <Real unit="kg/s" min="0" max="10000" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="hub1Inertia" valueReference="20" description="Motor 1 rotor and gearbox inertia at joint 1" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="1000" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="actuatorMass" valueReference="21" description="Mass m_m of motor 2 at the elbow (seed 002 eq 35)" causality="parameter" variability="fixed">
      <Real unit="kg" min="0" max="1000" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="actuatorInertia" valueReference="22" description="Inertia of motor 2's housing, turning with the tip of link 1" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="1000" start="0.00025"/>
    </ScalarVariable>
    <ScalarVariable name="hub2Inertia" valueReference="23" description="Motor 2 rotor and gearbox inertia at joint 2, turning with link 2" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="1000" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="payloadMass" valueReference="24" description="Payload m_t at the tip of link 2" causality="parameter" variability="fixed">
      <Real unit="kg" displayUnit="g" min="0" max="1000" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="payloadInertia" valueReference="25" description="Payload inertia about the tip (ignored by the seed)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="0" max="1000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="gravity" valueReference="26" description="Gravitational acceleration, along -y" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0" max="100" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="modeCount" valueReference="1" description="Assumed modes per link (seed 002: three)" causality="parameter" variability="fixed">
      <Integer min="1" max="4" start="3"/>
    </ScalarVariable>
    <ScalarVariable name="formulation" valueReference="2" description="decoupled: seed 002 eqs 33, 52-59; coupled: one Lagrangian over angles and modes" causality="parameter" variability="fixed">
      <Enumeration declaredType="flexarm.Formulation" start="2"/>
    </ScalarVariable>
    <ScalarVariable name="shearCorrection" valueReference="1" description="Lower the modal frequencies by shear deformation (seed 002 eqs 23-30)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="relativeTolerance" valueReference="27" description="CVODE relative tolerance (fmi2SetupExperiment's tolerance overrides it)" causality="parameter" variability="fixed">
      <Real min="1e-14" max="0.1" start="1e-08"/>
    </ScalarVariable>
    <ScalarVariable name="absoluteTolerance" valueReference="28" description="CVODE absolute tolerance" causality="parameter" variability="fixed">
      <Real min="1e-20" max="1" start="1e-10"/>
    </ScalarVariable>
    <ScalarVariable name="maxSolverSteps" valueReference="3" description="CVODE internal steps allowed per communication step; beyond it the step is discarded" causality="parameter" variability="fixed">
      <Integer min="1" max="100000000" start="500000"/>
    </ScalarVariable>
    <ScalarVariable name="initialJointAngle[1]" valueReference="29" description="theta1 at the start (at rest, statically deflected)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="initialJointAngle[2]" valueReference="30" description="theta2 at the start" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" min="-10" max="10" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="torque[1]" valueReference="40" description="Joint 1 torque tau1, held over each step" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="torque[2]" valueReference="41" description="Joint 2 torque tau2, held over each step" causality="input" variability="continuous">
      <Real unit="N.m" min="-10000" max="10000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="jointAngle[1]" valueReference="50" description="theta1: link 1 from the horizontal" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="jointAngle[2]" valueReference="51" description="theta2: link 2 relative to the tangent at the tip of link 1" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="jointVelocity[1]" valueReference="52" description="dtheta1/dt" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="jointVelocity[2]" valueReference="53" description="dtheta2/dt" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="tipDeflection[1]" valueReference="54" description="u1(l1): deflection of link 1's tip across the link, upward positive" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tipDeflection[2]" valueReference="55" description="u2(l2): deflection of link 2's tip across the link" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="tipSlope[1]" valueReference="56" description="du1/dx(l1), added to theta2 for link 2's direction (seed 002 section 3.2.2)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="tipSlope[2]" valueReference="57" description="du2/dx(l2)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="endEffectorX" valueReference="58" description="x of the tip of link 2 from joint 1" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="endEffectorY" valueReference="59" description="y of the tip of link 2 from joint 1 (up)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="kineticEnergy" valueReference="60" description="Kinetic energy" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="gravityEnergy" valueReference="61" description="Gravitational potential energy, zero on the horizontal through joint 1" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="elasticEnergy" valueReference="62" description="Strain energy 1/2 q' K q" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="link1Frequency[1]" valueReference="70" description="Natural frequency of mode 1 of link 1 with its tip load (seed 002 eqs 16, 42, 43; 0 beyond modeCount)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link1Frequency[2]" valueReference="71" description="Natural frequency of mode 2 of link 1 with its tip load (seed 002 eqs 16, 42, 43; 0 beyond modeCount)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link1Frequency[3]" valueReference="72" description="Natural frequency of mode 3 of link 1 with its tip load (seed 002 eqs 16, 42, 43; 0 beyond modeCount)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link2Frequency[1]" valueReference="73" description="Natural frequency of mode 1 of link 2 with its tip load (seed 002 eqs 16, 42, 43; 0 beyond modeCount)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link2Frequency[2]" valueReference="74" description="Natural frequency of mode 2 of link 2 with its tip load (seed 002 eqs 16, 42, 43; 0 beyond modeCount)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link2Frequency[3]" valueReference="75" description="Natural frequency of mode 3 of link 2 with its tip load (seed 002 eqs 16, 42, 43; 0 beyond modeCount)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="link1StaticTipDeflection" valueReference="76" description="Static tip deflection of horizontal link 1, seed 002 eq 35" causality="calculatedParameter" variability="fixed">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="link2StaticTipDeflection" valueReference="77" description="Static tip deflection of horizontal link 2, seed 002 eq 34" causality="calculatedParameter" variability="fixed">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <ScalarVariable name="holdingTorque[1]" valueReference="78" description="tau1 that holds the arm at its initial angles" causality="calculatedParameter" variability="fixed">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="holdingTorque[2]" valueReference="79" description="tau2 that holds the arm at its initial angles" causality="calculatedParameter" variability="fixed">
      <Real unit="N.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="32" dependencies="" dependenciesKind=""/>
      <Unknown index="33" dependencies="" dependenciesKind=""/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="" dependenciesKind=""/>
      <Unknown index="36" dependencies="" dependenciesKind=""/>
      <Unknown index="37" dependencies="" dependenciesKind=""/>
      <Unknown index="38" dependencies="" dependenciesKind=""/>
      <Unknown index="39" dependencies="" dependenciesKind=""/>
      <Unknown index="40" dependencies="" dependenciesKind=""/>
      <Unknown index="41" dependencies="" dependenciesKind=""/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="" dependenciesKind=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="32" dependencies="28" dependenciesKind="dependent"/>
      <Unknown index="33" dependencies="29" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="" dependenciesKind=""/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="" dependenciesKind=""/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 16 19 21 22 23 24" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 8 9 10 11 12 13 15 16 17 18 19 20 21 22 23 24 28 29" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
