<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SupportTower" guid="{9a7c2e51-4b3d-4f6a-8e20-70e5a0b00001}" description="Two-direction (x, y) spring-mass-damper support (tower top) carrying the reaction of a span of cable: the far end of the IcedSection coupling ports" version="0.1.0" generationTool="icedsection 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SupportTower" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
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
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialisation, table loading, reset and FMU-state events"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard (a step that could not be completed)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (bad input, illegal calls)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="60.0" tolerance="1e-8" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="R_x" valueReference="0" description="Reaction per unit cable length received from the section along x (connect IcedSection.R_x)" causality="input" variability="continuous">
      <Real unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R_y" valueReference="1" description="Reaction per unit cable length received from the section along y (connect IcedSection.R_y)" causality="input" variability="continuous">
      <Real unit="N/m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="10" description="Displacement of the support point along x (connect to IcedSection.x_s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="11" description="Displacement of the support point along y (connect to IcedSection.y_s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vx" valueReference="12" description="Velocity of the support point along x (connect to IcedSection.vx_s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vy" valueReference="13" description="Velocity of the support point along y (connect to IcedSection.vy_s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="M" valueReference="100" description="Modal mass of the support (tower top) (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="500.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_x" valueReference="101" description="Natural frequency of the support along x (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_y" valueReference="102" description="Natural frequency of the support along y (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_x" valueReference="103" description="Damping ratio of the support along x (&gt;= 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_y" valueReference="104" description="Damping ratio of the support along y (&gt;= 0)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="span_length" valueReference="105" description="Cable length whose reaction the support carries: force = span_length * R (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="110" description="Initial x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y0" valueReference="111" description="Initial y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vx0" valueReference="112" description="Initial dx/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vy0" valueReference="113" description="Initial dy/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rel_tol" valueReference="120" description="Relative tolerance of the Dormand-Prince 5(4) integrator, used unless fmi2SetupExperiment defines one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-8"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
