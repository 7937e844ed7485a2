<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="SuspensionPoint" guid="{9a7c2e51-4b3d-4f6a-8e20-70e5a0b00007}" description="Suspension insulator string of an intermediate tower: a rigid pendulum swinging along and across the line from a moving crossarm (prescribed, or an elastic tower top), carrying the end B of span k and the end A of span k+1" version="0.1.0" author="icedsection contributors" copyright="Copyright (c) icedsection contributors, MIT license" license="MIT" generationTool="icedsection 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="SuspensionPoint" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="SuspensionPoint" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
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
    <ScalarVariable name="F_B_X" valueReference="0" description="Force span k puts on the clamp at its end B along X (CableSpan.F_B_X of span k)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_B_Y" valueReference="1" description="Force span k puts on the clamp at its end B along Y (CableSpan.F_B_Y of span k)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_B_Z" valueReference="2" description="Force span k puts on the clamp at its end B along Z, up (CableSpan.F_B_Z of span k; negative: the weight it carries)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_A_X" valueReference="3" description="Force span k+1 puts on the clamp at its end A along X (CableSpan.F_A_X of span k+1)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_A_Y" valueReference="4" description="Force span k+1 puts on the clamp at its end A along Y (CableSpan.F_A_Y of span k+1)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="F_A_Z" valueReference="5" description="Force span k+1 puts on the clamp at its end A along Z, up (CableSpan.F_A_Z of span k+1)" causality="input" variability="continuous">
      <Real unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="10" description="Displacement of the crossarm hinge along X, along the line (SupportTower.x)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="11" description="Displacement of the crossarm hinge along Y, across the line (SupportTower.y)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z" valueReference="12" description="Displacement of the crossarm hinge along Z, up (SupportTower.z)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vx" valueReference="13" description="Velocity of the crossarm hinge along X (SupportTower.vx)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vy" valueReference="14" description="Velocity of the crossarm hinge along Y (SupportTower.vy)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vz" valueReference="15" description="Velocity of the crossarm hinge along Z (SupportTower.vz)" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ax" valueReference="16" description="Acceleration of the crossarm hinge along X (prescribed motion; 0: the string feels no crossarm inertia)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ay" valueReference="17" description="Acceleration of the crossarm hinge along Y" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="az" valueReference="18" description="Acceleration of the crossarm hinge along Z" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="X_B" valueReference="20" description="Displacement of the clamp along X, from hanging vertical at the crossarm&apos;s rest (to CableSpan.X_B of span k)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="Y_B" valueReference="21" description="Displacement of the clamp along Y (to CableSpan.Y_B of span k)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="Z_B" valueReference="22" description="Displacement of the clamp along Z, up (to CableSpan.Z_B of span k)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vX_B" valueReference="23" description="Velocity of the clamp along X (to CableSpan.vX_B of span k)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vY_B" valueReference="24" description="Velocity of the clamp along Y (to CableSpan.vY_B of span k)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vZ_B" valueReference="25" description="Velocity of the clamp along Z (to CableSpan.vZ_B of span k)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="X_A" valueReference="30" description="Displacement of the clamp along X (to CableSpan.X_A of span k+1; equal to X_B)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="Y_A" valueReference="31" description="Displacement of the clamp along Y (to CableSpan.Y_A of span k+1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="Z_A" valueReference="32" description="Displacement of the clamp along Z, up (to CableSpan.Z_A of span k+1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vX_A" valueReference="33" description="Velocity of the clamp along X (to CableSpan.vX_A of span k+1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vY_A" valueReference="34" description="Velocity of the clamp along Y (to CableSpan.vY_A of span k+1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vZ_A" valueReference="35" description="Velocity of the clamp along Z (to CableSpan.vZ_A of span k+1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="phi_x" valueReference="40" description="Swing of the insulator string along the line: the clamp moves towards +X for phi_x &gt; 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="phi_y" valueReference="41" description="Swing of the insulator string across the line: the clamp moves towards +Y for phi_y &gt; 0 (|phi_y| &lt; 1.4 rad)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="omega_x" valueReference="42" description="Rate of phi_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_y" valueReference="43" description="Rate of phi_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="T_string" valueReference="44" description="Axial force of the string at the crossarm, R . e (&gt; 0: tension)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_x" valueReference="45" description="Force the string puts on the crossarm along X (to SupportTower.F_x)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_y" valueReference="46" description="Force the string puts on the crossarm along Y (to SupportTower.F_y)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_z" valueReference="47" description="Force the string puts on the crossarm along Z, up (to SupportTower.F_z; negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="E_mech" valueReference="48" description="Mechanical energy: prescribed crossarm, the string&apos;s relative to the hinge (1/2 I |de/dt|^2 + g S e_z - l F.e); elastic, string and tower top together (conserved without damping under constant span forces)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="der(phi_x)" valueReference="50" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="28"/>
    </ScalarVariable>
    <ScalarVariable name="der(phi_y)" valueReference="51" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="29"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega_x)" valueReference="52" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="30"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega_y)" valueReference="53" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="31"/>
    </ScalarVariable>
    <ScalarVariable name="der(x_top)" valueReference="54" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="47"/>
    </ScalarVariable>
    <ScalarVariable name="der(y_top)" valueReference="55" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="48"/>
    </ScalarVariable>
    <ScalarVariable name="der(z_top)" valueReference="56" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="49"/>
    </ScalarVariable>
    <ScalarVariable name="der(vx_top)" valueReference="57" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="50"/>
    </ScalarVariable>
    <ScalarVariable name="der(vy_top)" valueReference="58" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="51"/>
    </ScalarVariable>
    <ScalarVariable name="der(vz_top)" valueReference="59" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="52"/>
    </ScalarVariable>
    <ScalarVariable name="x_top" valueReference="60" description="Elastic crossarm: displacement of the tower top (the hinge) along X (at its start value x0 when the crossarm is prescribed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_top" valueReference="61" description="Elastic crossarm: displacement of the tower top along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="z_top" valueReference="62" description="Elastic crossarm: displacement of the tower top along Z, up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vx_top" valueReference="63" description="Elastic crossarm: velocity of the tower top along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vy_top" valueReference="64" description="Elastic crossarm: velocity of the tower top along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vz_top" valueReference="65" description="Elastic crossarm: velocity of the tower top along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="l" valueReference="100" description="Length of the insulator string from the crossarm hinge to the clamp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="3.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_string" valueReference="101" description="Mass of the string, uniform along its length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="60.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_tip" valueReference="102" description="Point mass at the clamp: clamp, yoke, counterweights (m_string + m_tip &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="10.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="c_swing" valueReference="103" description="Viscous rotational damping at the hinge: torque -c_swing e x de/dt" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s" start="50.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="104" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="crossarm" valueReference="105" description="What the string hangs from: 0 = prescribed (the inputs x ... az), 1 = elastic (SupportTower&apos;s tower top M, f_x ... zeta_z; the inputs x ... az unused)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="phi_x0" valueReference="110" description="Initial phi_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.4" max="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="phi_y0" valueReference="111" description="Initial phi_y (|phi_y0| &lt; 1.4 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.4" max="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="omega_x0" valueReference="112" description="Initial omega_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_y0" valueReference="113" description="Initial omega_y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="rel_tol" valueReference="120" description="Relative tolerance of the Dormand-Prince 5(4) integrator, used unless the master gives one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-8" min="1e-14" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="M" valueReference="130" description="Modal mass of the support (tower top)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="500.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_x" valueReference="131" description="Natural frequency of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_y" valueReference="132" description="Natural frequency of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_z" valueReference="133" description="Natural frequency of the support along z (vertical)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_x" valueReference="134" description="Damping ratio of the support along x" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_y" valueReference="135" description="Damping ratio of the support along y" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_z" valueReference="136" description="Damping ratio of the support along z" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="140" description="Initial x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="y0" valueReference="141" description="Initial y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="vx0" valueReference="142" description="Initial dx/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="vy0" valueReference="143" description="Initial dy/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="z0" valueReference="144" description="Initial z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="vz0" valueReference="145" description="Initial dz/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies="7 28 29 47"/>
      <Unknown index="17" dependencies="8 28 29 48"/>
      <Unknown index="18" dependencies="9 28 29 49"/>
      <Unknown index="19" dependencies="10 28 29 30 31 50"/>
      <Unknown index="20" dependencies="11 28 29 30 31 51"/>
      <Unknown index="21" dependencies="12 28 29 30 31 52"/>
      <Unknown index="22" dependencies="7 28 29 47"/>
      <Unknown index="23" dependencies="8 28 29 48"/>
      <Unknown index="24" dependencies="9 28 29 49"/>
      <Unknown index="25" dependencies="10 28 29 30 31 50"/>
      <Unknown index="26" dependencies="11 28 29 30 31 51"/>
      <Unknown index="27" dependencies="12 28 29 30 31 52"/>
      <Unknown index="28" dependencies="28"/>
      <Unknown index="29" dependencies="29"/>
      <Unknown index="30" dependencies="30"/>
      <Unknown index="31" dependencies="31"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 13 14 15 28 29 30 31 47 48 49 50 51 52"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 13 14 15 28 29 30 31 47 48 49 50 51 52"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 13 14 15 28 29 30 31 47 48 49 50 51 52"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 13 14 15 28 29 30 31 47 48 49 50 51 52"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 28 29 30 31 47 48 49 50 51 52"/>
      <Unknown index="47" dependencies="47"/>
      <Unknown index="48" dependencies="48"/>
      <Unknown index="49" dependencies="49"/>
      <Unknown index="50" dependencies="50"/>
      <Unknown index="51" dependencies="51"/>
      <Unknown index="52" dependencies="52"/>
    </Outputs>
    <Derivatives>
      <Unknown index="37" dependencies="30"/>
      <Unknown index="38" dependencies="31"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 13 14 15 28 29 30 31 47 48 49 50 51 52"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 13 14 15 28 29 30 31 47 48 49 50 51 52"/>
      <Unknown index="41" dependencies="50"/>
      <Unknown index="42" dependencies="51"/>
      <Unknown index="43" dependencies="52"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 13 14 15 28 29 30 31 47 48 49 50 51 52"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 13 14 15 28 29 30 31 47 48 49 50 51 52"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 13 14 15 28 29 30 31 47 48 49 50 51 52"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
