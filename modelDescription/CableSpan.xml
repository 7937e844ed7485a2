<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CableSpan" guid="{3e7a1c90-5d2b-4f8e-a6c4-0c1ab1e5a007}" description="Inclined shallow iced cable span between two supports (Galerkin modes, eccentric ice, quasi-steady wind loads, support motion at both ends)" version="0.1.0" author="icedsection contributors" copyright="Copyright (c) icedsection contributors, MIT license" license="MIT" generationTool="icedsection 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="CableSpan" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="CableSpan" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg.m2/m">
      <BaseUnit kg="1" m="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m2/s">
      <BaseUnit m="2" s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N.m">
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
  <DefaultExperiment startTime="0.0" stopTime="120.0" tolerance="1e-6" stepSize="0.02"/>
  <ModelVariables>
    <ScalarVariable name="U" valueReference="0" description="Wind speed U at the reference height z_ref (default 10 m/s: still air needs U = 0 set explicitly); its component U sin(phi) normal to the chord blows along (cos psi, sin psi) in the section plane" causality="input" variability="continuous">
      <Real unit="m/s" start="10.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="1" description="In-plane wind angle psi, counter-clockwise from +x = horizontal across the line" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="2" description="Cable-wind angle phi between the wind and the chord (90 deg: normal to the cable)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966" min="0.0" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="U_w_1" valueReference="3" description="Wind speed at wind station 1 when wind_stations = m &gt;= 2: at xi = 0/(m-1) of the chord from end A, i.e. xi = 0 (m = 2), 0 (m = 3), 0 (m = 4), 0 (m = 5); linear in xi between stations; U is then not used for the speed (psi, phi still are)" causality="input" variability="continuous">
      <Real unit="m/s" start="10.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="U_w_2" valueReference="4" description="Wind speed at wind station 2 when wind_stations = m &gt;= 2: at xi = 1/(m-1) of the chord from end A, i.e. xi = 1 (m = 2), 1/2 (m = 3), 1/3 (m = 4), 1/4 (m = 5); linear in xi between stations; U is then not used for the speed (psi, phi still are)" causality="input" variability="continuous">
      <Real unit="m/s" start="10.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="U_w_3" valueReference="5" description="Wind speed at wind station 3 when wind_stations = m &gt;= 3: at xi = 2/(m-1) of the chord from end A, i.e. xi = 1 (m = 3), 2/3 (m = 4), 1/2 (m = 5); linear in xi between stations; U is then not used for the speed (psi, phi still are)" causality="input" variability="continuous">
      <Real unit="m/s" start="10.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="U_w_4" valueReference="6" description="Wind speed at wind station 4 when wind_stations = m &gt;= 4: at xi = 3/(m-1) of the chord from end A, i.e. xi = 1 (m = 4), 3/4 (m = 5); linear in xi between stations; U is then not used for the speed (psi, phi still are)" causality="input" variability="continuous">
      <Real unit="m/s" start="10.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="U_w_5" valueReference="7" description="Wind speed at wind station 5 when wind_stations = m &gt;= 5: at xi = 4/(m-1) of the chord from end A, i.e. xi = 1 (m = 5); linear in xi between stations; U is then not used for the speed (psi, phi still are)" causality="input" variability="continuous">
      <Real unit="m/s" start="10.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="X_A" valueReference="10" description="Displacement of end A along X (horizontal, along the line towards B); extrapolated with vX_A in a step" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Y_A" valueReference="11" description="Displacement of end A along Y (horizontal, across the line)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Z_A" valueReference="12" description="Displacement of end A along Z (up)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vX_A" valueReference="13" description="Velocity of end A along X" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vY_A" valueReference="14" description="Velocity of end A along Y" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vZ_A" valueReference="15" description="Velocity of end A along Z" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="X_B" valueReference="20" description="Displacement of end B along X; extrapolated with vX_B in a step" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Y_B" valueReference="21" description="Displacement of end B along Y" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Z_B" valueReference="22" description="Displacement of end B along Z" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vX_B" valueReference="23" description="Velocity of end B along X" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vY_B" valueReference="24" description="Velocity of end B along Y" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vZ_B" valueReference="25" description="Velocity of end B along Z" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="aX_A" valueReference="16" description="Acceleration of end A along X, for the end forces only (the inertia of the span&apos;s quasi-static part; 0 when unknown: docs/span.md, End forces)" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="aY_A" valueReference="17" description="Acceleration of end A along Y, for the end forces only" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="aZ_A" valueReference="18" description="Acceleration of end A along Z, for the end forces only" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="aX_B" valueReference="26" description="Acceleration of end B along X, for the end forces only" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="aY_B" valueReference="27" description="Acceleration of end B along Y, for the end forces only" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="aZ_B" valueReference="28" description="Acceleration of end B along Z, for the end forces only" causality="input" variability="continuous">
      <Real unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="out_of_plane_1" valueReference="100" description="Out-of-plane displacement along e_x = global +Y: horizontal, across the line (not along global X), positive towards +Y; from the static profile, at station 1 (s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="in_plane_1" valueReference="101" description="In-plane displacement along e_y = (-sin(chord_angle), 0, cos(chord_angle)) in global (X, Y, Z): normal to the chord in the line&apos;s vertical plane, positive upwards (global +Z for a horizontal chord); from the static profile, at station 1 (s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="twist_1" valueReference="102" description="Twist from the reference configuration about the chord e_1 = (cos(chord_angle), 0, sin(chord_angle)) from end A to end B, positive by the right-hand rule (turning e_x = +Y towards e_y, up), at station 1 (s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="out_of_plane_2" valueReference="103" description="Out-of-plane displacement along e_x = global +Y: horizontal, across the line (not along global X), positive towards +Y; from the static profile, at station 2 (s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="in_plane_2" valueReference="104" description="In-plane displacement along e_y = (-sin(chord_angle), 0, cos(chord_angle)) in global (X, Y, Z): normal to the chord in the line&apos;s vertical plane, positive upwards (global +Z for a horizontal chord); from the static profile, at station 2 (s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="twist_2" valueReference="105" description="Twist from the reference configuration about the chord e_1 = (cos(chord_angle), 0, sin(chord_angle)) from end A to end B, positive by the right-hand rule (turning e_x = +Y towards e_y, up), at station 2 (s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="out_of_plane_3" valueReference="106" description="Out-of-plane displacement along e_x = global +Y: horizontal, across the line (not along global X), positive towards +Y; from the static profile, at station 3 (s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="in_plane_3" valueReference="107" description="In-plane displacement along e_y = (-sin(chord_angle), 0, cos(chord_angle)) in global (X, Y, Z): normal to the chord in the line&apos;s vertical plane, positive upwards (global +Z for a horizontal chord); from the static profile, at station 3 (s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="twist_3" valueReference="108" description="Twist from the reference configuration about the chord e_1 = (cos(chord_angle), 0, sin(chord_angle)) from end A to end B, positive by the right-hand rule (turning e_x = +Y towards e_y, up), at station 3 (s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="110" description="Dynamic tension increment h = (EA/L_e) (int Y0&apos; y&apos; + 1/2 int (x&apos;^2 + y&apos;^2) + chord stretch), held at h &gt;= -T: a slack cable carries no compression (docs/span.md, A cable cannot push)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="T_total" valueReference="111" description="Chord tension at mid-span T + h, never below 0 (0: the span is slack)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="E_mech" valueReference="112" description="Mechanical energy of the span (kinetic + elastic + gravity of the offset mass) from the reference configuration" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="F_A_X" valueReference="120" description="Force the span puts on the support at end A along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_A_Y" valueReference="121" description="Force the span puts on the support at end A along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_A_Z" valueReference="122" description="Force the span puts on the support at end A along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_B_X" valueReference="123" description="Force the span puts on the support at end B along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_B_Y" valueReference="124" description="Force the span puts on the support at end B along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_B_Z" valueReference="125" description="Force the span puts on the support at end B along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="q_in_1" valueReference="130" description="Amplitude of in-plane sine mode 1 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_in_2" valueReference="131" description="Amplitude of in-plane sine mode 2 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_in_3" valueReference="132" description="Amplitude of in-plane sine mode 3 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_in_4" valueReference="133" description="Amplitude of in-plane sine mode 4 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_in_5" valueReference="134" description="Amplitude of in-plane sine mode 5 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_in_6" valueReference="135" description="Amplitude of in-plane sine mode 6 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_in_7" valueReference="136" description="Amplitude of in-plane sine mode 7 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_in_8" valueReference="137" description="Amplitude of in-plane sine mode 8 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_in_9" valueReference="138" description="Amplitude of in-plane sine mode 9 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_in_10" valueReference="139" description="Amplitude of in-plane sine mode 10 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_out_1" valueReference="140" description="Amplitude of out-of-plane sine mode 1 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_out_2" valueReference="141" description="Amplitude of out-of-plane sine mode 2 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_out_3" valueReference="142" description="Amplitude of out-of-plane sine mode 3 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_out_4" valueReference="143" description="Amplitude of out-of-plane sine mode 4 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_out_5" valueReference="144" description="Amplitude of out-of-plane sine mode 5 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_out_6" valueReference="145" description="Amplitude of out-of-plane sine mode 6 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_out_7" valueReference="146" description="Amplitude of out-of-plane sine mode 7 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_out_8" valueReference="147" description="Amplitude of out-of-plane sine mode 8 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_out_9" valueReference="148" description="Amplitude of out-of-plane sine mode 9 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_out_10" valueReference="149" description="Amplitude of out-of-plane sine mode 10 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="q_tw_1" valueReference="150" description="Amplitude of twist sine mode 1 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_tw_2" valueReference="151" description="Amplitude of twist sine mode 2 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_tw_3" valueReference="152" description="Amplitude of twist sine mode 3 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_tw_4" valueReference="153" description="Amplitude of twist sine mode 4 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_tw_5" valueReference="154" description="Amplitude of twist sine mode 5 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_tw_6" valueReference="155" description="Amplitude of twist sine mode 6 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_tw_7" valueReference="156" description="Amplitude of twist sine mode 7 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_tw_8" valueReference="157" description="Amplitude of twist sine mode 8 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_tw_9" valueReference="158" description="Amplitude of twist sine mode 9 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="q_tw_10" valueReference="159" description="Amplitude of twist sine mode 10 (0 when not modelled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="a_in_1" valueReference="300" description="State: amplitude of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_in_2" valueReference="301" description="State: amplitude of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_in_3" valueReference="302" description="State: amplitude of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_in_4" valueReference="303" description="State: amplitude of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_in_5" valueReference="304" description="State: amplitude of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_in_6" valueReference="305" description="State: amplitude of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_in_7" valueReference="306" description="State: amplitude of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_in_8" valueReference="307" description="State: amplitude of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_in_9" valueReference="308" description="State: amplitude of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_in_10" valueReference="309" description="State: amplitude of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_out_1" valueReference="310" description="State: amplitude of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_out_2" valueReference="311" description="State: amplitude of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_out_3" valueReference="312" description="State: amplitude of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_out_4" valueReference="313" description="State: amplitude of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_out_5" valueReference="314" description="State: amplitude of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_out_6" valueReference="315" description="State: amplitude of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_out_7" valueReference="316" description="State: amplitude of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_out_8" valueReference="317" description="State: amplitude of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_out_9" valueReference="318" description="State: amplitude of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_out_10" valueReference="319" description="State: amplitude of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="a_tw_1" valueReference="320" description="State: amplitude of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="a_tw_2" valueReference="321" description="State: amplitude of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="a_tw_3" valueReference="322" description="State: amplitude of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="a_tw_4" valueReference="323" description="State: amplitude of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="a_tw_5" valueReference="324" description="State: amplitude of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="a_tw_6" valueReference="325" description="State: amplitude of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="a_tw_7" valueReference="326" description="State: amplitude of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="a_tw_8" valueReference="327" description="State: amplitude of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="a_tw_9" valueReference="328" description="State: amplitude of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="a_tw_10" valueReference="329" description="State: amplitude of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="p_in_1" valueReference="330" description="State: generalised momentum of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_in_2" valueReference="331" description="State: generalised momentum of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_in_3" valueReference="332" description="State: generalised momentum of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_in_4" valueReference="333" description="State: generalised momentum of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_in_5" valueReference="334" description="State: generalised momentum of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_in_6" valueReference="335" description="State: generalised momentum of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_in_7" valueReference="336" description="State: generalised momentum of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_in_8" valueReference="337" description="State: generalised momentum of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_in_9" valueReference="338" description="State: generalised momentum of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_in_10" valueReference="339" description="State: generalised momentum of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_out_1" valueReference="340" description="State: generalised momentum of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_out_2" valueReference="341" description="State: generalised momentum of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_out_3" valueReference="342" description="State: generalised momentum of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_out_4" valueReference="343" description="State: generalised momentum of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_out_5" valueReference="344" description="State: generalised momentum of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_out_6" valueReference="345" description="State: generalised momentum of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_out_7" valueReference="346" description="State: generalised momentum of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_out_8" valueReference="347" description="State: generalised momentum of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_out_9" valueReference="348" description="State: generalised momentum of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_out_10" valueReference="349" description="State: generalised momentum of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_tw_1" valueReference="350" description="State: generalised momentum of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_tw_2" valueReference="351" description="State: generalised momentum of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_tw_3" valueReference="352" description="State: generalised momentum of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_tw_4" valueReference="353" description="State: generalised momentum of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_tw_5" valueReference="354" description="State: generalised momentum of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_tw_6" valueReference="355" description="State: generalised momentum of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_tw_7" valueReference="356" description="State: generalised momentum of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_tw_8" valueReference="357" description="State: generalised momentum of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_tw_9" valueReference="358" description="State: generalised momentum of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="p_tw_10" valueReference="359" description="State: generalised momentum of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_in_1)" valueReference="400" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="75"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_in_2)" valueReference="401" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="76"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_in_3)" valueReference="402" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="77"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_in_4)" valueReference="403" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="78"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_in_5)" valueReference="404" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="79"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_in_6)" valueReference="405" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="80"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_in_7)" valueReference="406" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="81"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_in_8)" valueReference="407" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="82"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_in_9)" valueReference="408" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="83"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_in_10)" valueReference="409" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="84"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_out_1)" valueReference="410" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="85"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_out_2)" valueReference="411" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="86"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_out_3)" valueReference="412" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="87"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_out_4)" valueReference="413" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="88"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_out_5)" valueReference="414" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="89"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_out_6)" valueReference="415" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="90"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_out_7)" valueReference="416" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="91"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_out_8)" valueReference="417" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="92"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_out_9)" valueReference="418" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="93"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_out_10)" valueReference="419" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="94"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_tw_1)" valueReference="420" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="95"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_tw_2)" valueReference="421" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="96"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_tw_3)" valueReference="422" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="97"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_tw_4)" valueReference="423" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="98"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_tw_5)" valueReference="424" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="99"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_tw_6)" valueReference="425" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="100"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_tw_7)" valueReference="426" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="101"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_tw_8)" valueReference="427" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="102"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_tw_9)" valueReference="428" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="103"/>
    </ScalarVariable>
    <ScalarVariable name="der(a_tw_10)" valueReference="429" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="104"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_in_1)" valueReference="430" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="105"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_in_2)" valueReference="431" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="106"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_in_3)" valueReference="432" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="107"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_in_4)" valueReference="433" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="108"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_in_5)" valueReference="434" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="109"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_in_6)" valueReference="435" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="110"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_in_7)" valueReference="436" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="111"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_in_8)" valueReference="437" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="112"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_in_9)" valueReference="438" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="113"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_in_10)" valueReference="439" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="114"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_out_1)" valueReference="440" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="115"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_out_2)" valueReference="441" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="116"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_out_3)" valueReference="442" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="117"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_out_4)" valueReference="443" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="118"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_out_5)" valueReference="444" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="119"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_out_6)" valueReference="445" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="120"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_out_7)" valueReference="446" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="121"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_out_8)" valueReference="447" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="122"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_out_9)" valueReference="448" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="123"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_out_10)" valueReference="449" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="124"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_tw_1)" valueReference="450" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="125"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_tw_2)" valueReference="451" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="126"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_tw_3)" valueReference="452" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="127"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_tw_4)" valueReference="453" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="128"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_tw_5)" valueReference="454" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="129"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_tw_6)" valueReference="455" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="130"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_tw_7)" valueReference="456" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="131"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_tw_8)" valueReference="457" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="132"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_tw_9)" valueReference="458" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="133"/>
    </ScalarVariable>
    <ScalarVariable name="der(p_tw_10)" valueReference="459" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="134"/>
    </ScalarVariable>
    <ScalarVariable name="L" valueReference="200" description="Chord length between the supports" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="200.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="chord_angle" valueReference="201" description="Chord angle above the horizontal, end B higher when positive (|angle| &lt; 1.2 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.2" max="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="T" valueReference="202" description="Static chord tension at mid-span (used when sag = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="25000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sag" valueReference="203" description="Mid-span sag normal to the chord; &gt; 0 sets T = q L^2/(8 sag), q = m g cos(chord_angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA" valueReference="204" description="Axial stiffness EA" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="29000000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="GJ" valueReference="205" description="Torsional stiffness GJ" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" start="100.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="206" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="210" description="Mass per unit length, conductor and ice" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="1.8" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J" valueReference="211" description="Rotational inertia per unit length about the mass centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/m" start="0.0002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D" valueReference="212" description="Reference dimension D of the coefficients" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0286" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="213" description="Air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.25" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu" valueReference="214" description="Kinematic viscosity of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" start="1.5e-5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="L_e" valueReference="215" description="Ice eccentricity: mass-centre offset from the elastic axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma0" valueReference="216" description="Angle of the mass centre in the reference configuration, counter-clockwise from +x (-90 deg: below the axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="R_delta" valueReference="217" description="Distance of the aerodynamic reference point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0143" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta" valueReference="218" description="Angle of the reference point from the upstream direction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref" valueReference="219" description="Rotation of the iced section in the reference configuration: still-air angle of attack psi - theta_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.6632251157578453" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_in" valueReference="220" description="Structural damping ratio of every in-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_out" valueReference="221" description="Structural damping ratio of every out-of-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_twist" valueReference="222" description="Structural damping ratio of every twist mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="n_in" valueReference="230" description="Number of in-plane sine modes (0..10); 5 give Irvine&apos;s first three in-plane frequencies within 0.5 % for any lambda^2, seed 002&apos;s 1 only its first below the crossover (docs/span.md, Modes and their error)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="n_out" valueReference="231" description="Number of out-of-plane sine modes (0..10), each an exact mode of the taut cable" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="n_twist" valueReference="232" description="Number of twist sine modes (0..10)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="n_gauss" valueReference="233" description="Gauss-Legendre points for the wind loads along the span (0: 2 n_max + 12, which integrates every product of two shape functions exactly)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="400"/>
    </ScalarVariable>
    <ScalarVariable name="twist_quasi_static" valueReference="234" description="Quasi-static twist: no twist inertia, the twist follows the torque balance at every instant; false = dynamic twist modes" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="load_formulation" valueReference="235" description="Load magnitude: 0 = [S000] Eqs. 11-13 (1/2 rho U_R^2 D C; needs |sin phi| &gt;= 0.1 |cos phi| when U &gt; 0), 1 = [Macdonald2006]/[Macdonald2008a] (1/2 rho U_R U_NR D C, any phi)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="z_A" valueReference="240" description="Height of end A above ground (wind profile)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_ref" valueReference="241" description="Reference height of U" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_profile" valueReference="242" description="Power-law exponent of the wind profile U (z/z_ref)^alpha (0: uniform)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_stations" valueReference="243" description="Wind speed stations along the chord: 0 = the speed is U (z/z_ref)^alpha_profile; m = 2..5 = the inputs U_w_1..U_w_m at xi_i = (i-1)/(m-1) from end A (both ends included), linear in xi between them, U not used for the speed (psi, phi still are) (docs/span.md, Wind along the span)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="5"/>
    </ScalarVariable>
    <ScalarVariable name="s_1" valueReference="250" description="Station 1 as a fraction of the chord from end A" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.25" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="s_2" valueReference="251" description="Station 2 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.5" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="s_3" valueReference="252" description="Station 3 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.75" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_in1_0" valueReference="260" description="Initial amplitude of in-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_out1_0" valueReference="261" description="Initial amplitude of out-of-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="q_tw1_0" valueReference="262" description="Initial amplitude of twist mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="coefficient_table" valueReference="270" description="Aerodynamic coefficient CSV (alpha_deg, CD, CL, CM[, Re][, phi_deg]): absolute path, file URI, or a path in the FMU&apos;s resources folder; empty = the bundled illustrative table" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="rel_tol" valueReference="271" description="Relative tolerance of the Dormand-Prince 5(4) integrator, used unless the master gives one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="1e-14" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_steps" valueReference="272" description="Maximum internal integrator steps per communication step (Discard beyond)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="100000" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="max_step_time" valueReference="273" description="Wall-clock time one communication step may take (Discard beyond, naming this budget)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="30.0" min="0.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="27" dependencies="9 10 11 15 16 17 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94"/>
      <Unknown index="28" dependencies="9 10 11 15 16 17 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="30" dependencies="9 10 11 15 16 17 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94"/>
      <Unknown index="31" dependencies="9 10 11 15 16 17 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="33" dependencies="9 10 11 15 16 17 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94"/>
      <Unknown index="34" dependencies="9 10 11 15 16 17 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="36" dependencies="9 10 11 15 16 17 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94"/>
      <Unknown index="37" dependencies="9 10 11 15 16 17 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="45" dependencies="75"/>
      <Unknown index="46" dependencies="76"/>
      <Unknown index="47" dependencies="77"/>
      <Unknown index="48" dependencies="78"/>
      <Unknown index="49" dependencies="79"/>
      <Unknown index="50" dependencies="80"/>
      <Unknown index="51" dependencies="81"/>
      <Unknown index="52" dependencies="82"/>
      <Unknown index="53" dependencies="83"/>
      <Unknown index="54" dependencies="84"/>
      <Unknown index="55" dependencies="85"/>
      <Unknown index="56" dependencies="86"/>
      <Unknown index="57" dependencies="87"/>
      <Unknown index="58" dependencies="88"/>
      <Unknown index="59" dependencies="89"/>
      <Unknown index="60" dependencies="90"/>
      <Unknown index="61" dependencies="91"/>
      <Unknown index="62" dependencies="92"/>
      <Unknown index="63" dependencies="93"/>
      <Unknown index="64" dependencies="94"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="67" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="68" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="69" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="70" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="71" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="72" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="73" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="74" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
    </Outputs>
    <Derivatives>
      <Unknown index="135" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="136" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="137" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="138" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="139" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="140" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="141" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="142" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="143" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="144" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="145" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="146" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="147" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="148" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="149" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="150" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="151" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="152" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="153" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="154" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="155" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="156" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="157" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="158" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="159" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="160" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="161" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="162" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="163" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="164" dependencies="12 13 14 18 19 20 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="165" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="166" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="167" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="168" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="169" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="170" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="171" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="183" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="185" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="186" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="187" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="188" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="189" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="190" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="191" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="192" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="193" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
      <Unknown index="194" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115 116 117 118 119 120 121 122 123 124 125 126 127 128 129 130 131 132 133 134"/>
    </Derivatives>
    <InitialUnknowns>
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
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
      <Unknown index="84"/>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
      <Unknown index="150"/>
      <Unknown index="151"/>
      <Unknown index="152"/>
      <Unknown index="153"/>
      <Unknown index="154"/>
      <Unknown index="155"/>
      <Unknown index="156"/>
      <Unknown index="157"/>
      <Unknown index="158"/>
      <Unknown index="159"/>
      <Unknown index="160"/>
      <Unknown index="161"/>
      <Unknown index="162"/>
      <Unknown index="163"/>
      <Unknown index="164"/>
      <Unknown index="165"/>
      <Unknown index="166"/>
      <Unknown index="167"/>
      <Unknown index="168"/>
      <Unknown index="169"/>
      <Unknown index="170"/>
      <Unknown index="171"/>
      <Unknown index="172"/>
      <Unknown index="173"/>
      <Unknown index="174"/>
      <Unknown index="175"/>
      <Unknown index="176"/>
      <Unknown index="177"/>
      <Unknown index="178"/>
      <Unknown index="179"/>
      <Unknown index="180"/>
      <Unknown index="181"/>
      <Unknown index="182"/>
      <Unknown index="183"/>
      <Unknown index="184"/>
      <Unknown index="185"/>
      <Unknown index="186"/>
      <Unknown index="187"/>
      <Unknown index="188"/>
      <Unknown index="189"/>
      <Unknown index="190"/>
      <Unknown index="191"/>
      <Unknown index="192"/>
      <Unknown index="193"/>
      <Unknown index="194"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
