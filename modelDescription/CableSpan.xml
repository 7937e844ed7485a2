<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CableSpan" guid="{3e7a1c90-5d2b-4f8e-a6c4-0c1ab1e5a007}" description="Inclined shallow iced cable span between two supports: Galerkin in-plane, out-of-plane and twist modes, quasi-static stretching, ice eccentricity, quasi-steady wind loads and support motion at both ends (galloping)" version="0.1.0" author="icedsection contributors" copyright="Copyright (c) icedsection contributors, MIT license" license="MIT" generationTool="icedsection 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="CableSpan" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialisation, table loading, reset and FMU-state events"/>
    <Category name="logStatusWarning" description="Messages with status fmi2Warning"/>
    <Category name="logStatusDiscard" description="Messages with status fmi2Discard (a step that could not be completed)"/>
    <Category name="logStatusError" description="Messages with status fmi2Error (bad input, illegal calls)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="120.0" tolerance="1e-6" stepSize="0.02"/>
  <ModelVariables>
    <ScalarVariable name="U" valueReference="0" description="Wind speed U at the reference height z_ref; its component U sin(phi) normal to the chord blows along (cos psi, sin psi) in the section plane" causality="input" variability="continuous">
      <Real unit="m/s" start="10.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="1" description="In-plane wind angle psi, counter-clockwise from +x = horizontal across the line (0: wind normal to the line&apos;s vertical plane)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="2" description="Cable-wind angle phi between the wind and the chord (90 deg: normal to the cable)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="X_A" valueReference="10" description="Displacement of end A along X (horizontal, along the line towards B); within a step extrapolated with vX_A" causality="input" variability="continuous">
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
    <ScalarVariable name="X_B" valueReference="20" description="Displacement of end B along X; within a step extrapolated with vX_B" causality="input" variability="continuous">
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
    <ScalarVariable name="x_1" valueReference="100" description="Out-of-plane displacement x at station 1 (s_1 of the span) from the static profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_1" valueReference="101" description="In-plane displacement y (normal to the chord) at station 1 from the static profile" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_1" valueReference="102" description="Twist at station 1 from the reference configuration" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="x_2" valueReference="103" description="Out-of-plane displacement x at station 2 (s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_2" valueReference="104" description="In-plane displacement y at station 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_2" valueReference="105" description="Twist at station 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="x_3" valueReference="106" description="Out-of-plane displacement x at station 3 (s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y_3" valueReference="107" description="In-plane displacement y at station 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_3" valueReference="108" description="Twist at station 3" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="h" valueReference="110" description="Dynamic tension increment h = (EA/L_e) (int Y0&apos; y&apos; + 1/2 int (x&apos;^2 + y&apos;^2) + chord stretch)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="T_total" valueReference="111" description="Chord tension at mid-span T + h" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="E_mech" valueReference="112" description="Mechanical energy of the span (kinetic + elastic + gravity of the offset mass) relative to the reference configuration" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="F_A_X" valueReference="120" description="Force the span puts on the support at end A along X (static + dynamic)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_A_Y" valueReference="121" description="Force on the support at end A along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_A_Z" valueReference="122" description="Force on the support at end A along Z (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_B_X" valueReference="123" description="Force the span puts on the support at end B along X (static + dynamic)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_B_Y" valueReference="124" description="Force on the support at end B along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="F_B_Z" valueReference="125" description="Force on the support at end B along Z" causality="output" variability="continuous" initial="calculated">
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
    <ScalarVariable name="L" valueReference="200" description="Chord length between the supports (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="200.0"/>
    </ScalarVariable>
    <ScalarVariable name="chord_angle" valueReference="201" description="Chord angle above the horizontal, end B higher when positive (|angle| &lt; 1.2 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="T" valueReference="202" description="Static chord tension at mid-span (&gt; 0; used when sag = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="25000.0"/>
    </ScalarVariable>
    <ScalarVariable name="sag" valueReference="203" description="Mid-span sag normal to the chord; &gt; 0 sets T = q L^2/(8 sag), q = m g cos(chord_angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="EA" valueReference="204" description="Axial stiffness EA (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="29000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="GJ" valueReference="205" description="Torsional stiffness GJ (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" start="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="206" description="Gravitational acceleration (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="210" description="Mass per unit length, conductor and ice (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="1.8"/>
    </ScalarVariable>
    <ScalarVariable name="J" valueReference="211" description="Rotational inertia per unit length about the mass centre (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/m" start="0.0002"/>
    </ScalarVariable>
    <ScalarVariable name="D" valueReference="212" description="Reference dimension D of the coefficients (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0286"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="213" description="Air density (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.25"/>
    </ScalarVariable>
    <ScalarVariable name="nu" valueReference="214" description="Kinematic viscosity of air (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" start="1.5e-5"/>
    </ScalarVariable>
    <ScalarVariable name="L_e" valueReference="215" description="Ice eccentricity: mass-centre offset from the elastic axis (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma0" valueReference="216" description="Angle of the mass centre in the reference configuration, counter-clockwise from +x (-90 deg: below the axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966"/>
    </ScalarVariable>
    <ScalarVariable name="R_delta" valueReference="217" description="Distance of the aerodynamic reference point (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0143"/>
    </ScalarVariable>
    <ScalarVariable name="delta" valueReference="218" description="Angle of the reference point from the upstream direction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_ref" valueReference="219" description="Rotation of the iced section in the reference configuration: still-air angle of attack psi - theta_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_in" valueReference="220" description="Structural damping ratio of every in-plane mode (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_out" valueReference="221" description="Structural damping ratio of every out-of-plane mode (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_twist" valueReference="222" description="Structural damping ratio of every twist mode (&gt;= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005"/>
    </ScalarVariable>
    <ScalarVariable name="n_in" valueReference="230" description="Number of in-plane sine modes (0..10)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="n_out" valueReference="231" description="Number of out-of-plane sine modes (0..10)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="n_twist" valueReference="232" description="Number of twist sine modes (0..10)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="n_gauss" valueReference="233" description="Gauss-Legendre points for the wind loads along the span (0: 4 n_max + 8)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="400"/>
    </ScalarVariable>
    <ScalarVariable name="twist_quasi_static" valueReference="234" description="Quasi-static twist: no twist inertia, the twist follows the torque balance (GJ, gravity, aerodynamic moment) at every instant; false = dynamic twist modes" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="z_A" valueReference="240" description="Height of end A above ground (wind profile)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_ref" valueReference="241" description="Reference height of U (&gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_profile" valueReference="242" description="Power-law exponent of the wind profile U (z/z_ref)^alpha (0: uniform)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="s_1" valueReference="250" description="Station 1 as a fraction of the chord from end A (0..1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.25" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="s_2" valueReference="251" description="Station 2 as a fraction of the chord (0..1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.5" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="s_3" valueReference="252" description="Station 3 as a fraction of the chord (0..1)" causality="parameter" variability="fixed" initial="exact">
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
    <ScalarVariable name="coefficient_table" valueReference="270" description="Aerodynamic coefficient CSV (alpha_deg, CD, CL, CM[, Re][, phi_deg]): absolute path or file URI; a relative path is resolved in the FMU&apos;s resources folder; empty = bundled illustrative table" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="rel_tol" valueReference="271" description="Relative tolerance of the Dormand-Prince 5(4) integrator, used unless fmi2SetupExperiment defines one (same range)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="1e-14" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_steps" valueReference="272" description="Maximum internal integrator steps per communication step (fmi2Discard beyond)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="100000" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="load_formulation" valueReference="235" description="Load magnitude: 0 = seed Eqs. 11-13 (1/2 rho U_R^2 D C; needs |sin phi| &gt;= 0.1 |cos phi| when U &gt; 0), 1 = Macdonald &amp; Larose 2006/2008 (drag along the full relative velocity: 1/2 rho U_R U_NR D C, any phi)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="16" dependencies="4 5 6 10 11 12"/>
      <Unknown index="17" dependencies="4 5 6 10 11 12"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="19" dependencies="4 5 6 10 11 12"/>
      <Unknown index="20" dependencies="4 5 6 10 11 12"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="22" dependencies="4 5 6 10 11 12"/>
      <Unknown index="23" dependencies="4 5 6 10 11 12"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="25" dependencies="4 5 6 10 11 12"/>
      <Unknown index="26" dependencies="4 5 6 10 11 12"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="28" dependencies="4 5 6 10 11 12"/>
      <Unknown index="29" dependencies="4 5 6 10 11 12"/>
      <Unknown index="30" dependencies="4 5 6 10 11 12"/>
      <Unknown index="31" dependencies="4 5 6 10 11 12"/>
      <Unknown index="32" dependencies="4 5 6 10 11 12"/>
      <Unknown index="33" dependencies="4 5 6 10 11 12"/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
    </Outputs>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
