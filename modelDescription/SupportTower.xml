<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SupportTower" guid="{9a7c2e51-4b3d-4f6a-8e20-70e5a0b00001}" description="Three-direction spring-mass-damper support (tower top) carrying an IcedSection&apos;s reaction or a CableSpan&apos;s end force" version="0.1.0" author="icedsection contributors" copyright="Copyright (c) icedsection contributors, MIT license" license="MIT" generationTool="icedsection 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="SupportTower" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="SupportTower" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialisation, table loading, reset and FMU-state events"/>
    <Category name="logStatusWarning" description="Messages with status Warning"/>
    <Category name="logStatusDiscard" description="Messages with status Discard (a step that could not be completed)"/>
    <Category name="logStatusError" description="Messages with status Error (bad input, illegal calls)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" tolerance="1e-8" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="R_x" valueReference="0" description="Reaction per unit cable length from the section along x (IcedSection.R_x)" causality="input" variability="continuous">
      <Real unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_y" valueReference="1" description="Reaction per unit cable length from the section along y (IcedSection.R_y)" causality="input" variability="continuous">
      <Real unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_x" valueReference="2" description="Force on the support along x, added to span_length * R_x (CableSpan.F_A_X or F_B_X)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_y" valueReference="3" description="Force on the support along y, added to span_length * R_y (CableSpan.F_A_Y or F_B_Y)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_z" valueReference="4" description="Force on the support along z, up (CableSpan.F_A_Z or F_B_Z; negative: the weight carried)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="10" description="Displacement of the support point along x (to IcedSection.x_s, CableSpan.X_A or X_B)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="11" description="Displacement of the support point along y (to IcedSection.y_s, CableSpan.Y_A or Y_B)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vx" valueReference="12" description="Velocity of the support point along x (to IcedSection.vx_s, CableSpan.vX_A or vX_B)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vy" valueReference="13" description="Velocity of the support point along y (to IcedSection.vy_s, CableSpan.vY_A or vY_B)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="14" description="Displacement of the support point along z, up (to CableSpan.Z_A or Z_B)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vz" valueReference="15" description="Velocity of the support point along z (to CableSpan.vZ_A or vZ_B)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="E_mech" valueReference="16" description="Mechanical energy of the support&apos;s oscillators: sum over x, y, z of M (v^2 + (2 pi f)^2 u^2) / 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="20" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="6"/>
    </ScalarVariable>
    <ScalarVariable name="der(y)" valueReference="21" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="7"/>
    </ScalarVariable>
    <ScalarVariable name="der(vx)" valueReference="22" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="8"/>
    </ScalarVariable>
    <ScalarVariable name="der(vy)" valueReference="23" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="9"/>
    </ScalarVariable>
    <ScalarVariable name="der(z)" valueReference="24" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="10"/>
    </ScalarVariable>
    <ScalarVariable name="der(vz)" valueReference="25" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="11"/>
    </ScalarVariable>
    <ScalarVariable name="M" valueReference="100" description="Modal mass of the support (tower top)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="500.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_x" valueReference="101" description="Natural frequency of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_y" valueReference="102" description="Natural frequency of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_x" valueReference="103" description="Damping ratio of the support along x" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_y" valueReference="104" description="Damping ratio of the support along y" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="span_length" valueReference="105" description="Cable length whose reaction the support carries: force = span_length * R + F" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="100.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_z" valueReference="106" description="Natural frequency of the support along z (vertical)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_z" valueReference="107" description="Damping ratio of the support along z" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="110" description="Initial x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="y0" valueReference="111" description="Initial y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="vx0" valueReference="112" description="Initial dx/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="vy0" valueReference="113" description="Initial dy/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="z0" valueReference="114" description="Initial z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="vz0" valueReference="115" description="Initial dz/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rel_tol" valueReference="120" description="Relative tolerance of the Dormand-Prince 5(4) integrator, used unless the master gives one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-8" min="1e-14" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_step_time" valueReference="121" description="Wall-clock time one communication step may take (Discard beyond, naming this budget)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="30.0" min="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies="6"/>
      <Unknown index="7" dependencies="7"/>
      <Unknown index="8" dependencies="8"/>
      <Unknown index="9" dependencies="9"/>
      <Unknown index="10" dependencies="10"/>
      <Unknown index="11" dependencies="11"/>
      <Unknown index="12" dependencies="6 7 8 9 10 11"/>
    </Outputs>
    <Derivatives>
      <Unknown index="13" dependencies="8"/>
      <Unknown index="14" dependencies="9"/>
      <Unknown index="15" dependencies="1 3 6 8"/>
      <Unknown index="16" dependencies="2 4 7 9"/>
      <Unknown index="17" dependencies="11"/>
      <Unknown index="18" dependencies="5 10 11"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
