<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="LineSection" guid="{9a7c2e51-4b3d-4f6a-8e20-70e5a0b00020}" description="Line section of 1 to 6 iced cable spans between two dead-end towers, hung on suspension insulator strings on elastic tower tops, in a coherent wind field: one system, one solver" version="0.1.0" author="icedsection contributors" copyright="Copyright (c) icedsection contributors, MIT license" license="MIT" generationTool="icedsection 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="LineSection" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="LineSection" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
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
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m2">
      <BaseUnit kg="1" m="3" s="-2"/>
    </Unit>
    <Unit name="N.s">
      <BaseUnit kg="1" m="1" s="-1"/>
    </Unit>
    <Unit name="N.m.s">
      <BaseUnit kg="1" m="2" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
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
  <DefaultExperiment startTime="0.0" stopTime="60.0" tolerance="1e-6" stepSize="0.02"/>
  <ModelVariables>
    <ScalarVariable name="n_spans" valueReference="0" description="Number of spans (1..6): span1..span{n_spans} between the dead-end towers support0 and support{n_spans}, suspension strings at support1..support{n_spans - 1}" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="6"/>
    </ScalarVariable>
    <ScalarVariable name="start_at_rest" valueReference="1" description="Start from the still-air static equilibrium of the section (true) or from the spans&apos; reference configuration with the supports undeflected (false); the components&apos; initial values (q_in1_0, x0, phi_x0, ...) are added to it" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="rel_tol" valueReference="2" description="Relative tolerance of the Dormand-Prince 5(4) integrator, used unless the master gives one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="1e-14" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_steps" valueReference="3" description="Maximum internal integrator steps per communication step (Discard beyond)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="100000" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="max_step_time" valueReference="4" description="Wall-clock time one communication step may take (Discard beyond, naming this budget)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="30.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="E_total" valueReference="5" description="Total mechanical energy: the spans&apos; E_mech less their static end reactions&apos; work on the end displacements, plus the towers&apos; and strings&apos; energies (conserved without wind and damping, docs/line-section.md)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="wind.stations_per_span" valueReference="6" description="Wind field stations per span: 1 = one at each span&apos;s chord midpoint, its speed uniform over the span; 3 = at both ends and the midpoint of every span (2 n_spans + 1 stations, shared at the supports), each span&apos;s speed linear between its three (CableSpan&apos;s wind_stations = 3; docs/line-section.md, Wind)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="3"/>
    </ScalarVariable>
    <ScalarVariable name="wind.psi_offsets" valueReference="100" description="Per-station wind angle offsets [deg] added to psi_mean (e.g. where the line changes direction): empty = 0, one value for every station, or one per station" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="wind.U_mean" valueReference="101" description="Mean wind speed at the reference height z_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="10.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind.psi_mean" valueReference="102" description="In-plane wind angle psi at every station, counter-clockwise from +x (the section&apos;s convention), before psi_offsets" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="wind.z_ref" valueReference="103" description="Reference height of U_mean (the span&apos;s z_ref)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind.alpha_profile" valueReference="104" description="Power-law exponent of the mean profile U_mean (z/z_ref)^alpha (the span&apos;s alpha_profile; 0: uniform)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind.turbulence_intensity" valueReference="105" description="Along-wind turbulence intensity I_u = sigma_u / U_mean at z_ref; sigma_u is the same at every station" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.15" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind.length_scale" valueReference="106" description="Along-wind integral length scale L of every station (S(0) = 4 sigma_u^2 L / U_k)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="100.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind.spectrum" valueReference="107" description="One-point spectrum of every station, 0 = kaimal (IEC 61400-1 form), 1 = vonkarman (the wind source&apos;s)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="wind.coherence_decay" valueReference="108" description="Davenport decay constant c of the coherence exp(-c f Delta / U) between stations Delta apart" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="10.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind.seed" valueReference="109" description="Seed of the random phases (same seed and parameters = identical field)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="wind.f_max" valueReference="110" description="Highest synthesised frequency (f_max * period frequencies, in whole blocks of the number of stations)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="5.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind.period" valueReference="111" description="The field repeats with this period; frequency spacing 1/period" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="3600.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind.U_1" valueReference="150" description="Wind speed at span 1&apos;s station (its chord midpoint): the field&apos;s U_mean (z/z_ref)^alpha_profile + u_fluct, uniform over the span (0 when there is no span 1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind.U_2" valueReference="151" description="Wind speed at span 2&apos;s station (its chord midpoint): the field&apos;s U_mean (z/z_ref)^alpha_profile + u_fluct, uniform over the span (0 when there is no span 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind.U_3" valueReference="152" description="Wind speed at span 3&apos;s station (its chord midpoint): the field&apos;s U_mean (z/z_ref)^alpha_profile + u_fluct, uniform over the span (0 when there is no span 3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind.U_4" valueReference="153" description="Wind speed at span 4&apos;s station (its chord midpoint): the field&apos;s U_mean (z/z_ref)^alpha_profile + u_fluct, uniform over the span (0 when there is no span 4)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind.U_5" valueReference="154" description="Wind speed at span 5&apos;s station (its chord midpoint): the field&apos;s U_mean (z/z_ref)^alpha_profile + u_fluct, uniform over the span (0 when there is no span 5)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind.U_6" valueReference="155" description="Wind speed at span 6&apos;s station (its chord midpoint): the field&apos;s U_mean (z/z_ref)^alpha_profile + u_fluct, uniform over the span (0 when there is no span 6)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind.psi_1" valueReference="160" description="In-plane wind angle at span 1&apos;s station: psi_mean + its psi_offsets value" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wind.psi_2" valueReference="161" description="In-plane wind angle at span 2&apos;s station: psi_mean + its psi_offsets value" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wind.psi_3" valueReference="162" description="In-plane wind angle at span 3&apos;s station: psi_mean + its psi_offsets value" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wind.psi_4" valueReference="163" description="In-plane wind angle at span 4&apos;s station: psi_mean + its psi_offsets value" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wind.psi_5" valueReference="164" description="In-plane wind angle at span 5&apos;s station: psi_mean + its psi_offsets value" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="wind.psi_6" valueReference="165" description="In-plane wind angle at span 6&apos;s station: psi_mean + its psi_offsets value" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span1.phi" valueReference="1000" description="Cable-wind angle phi between the wind and the chord (90 deg: normal to the cable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966" min="0.0" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="span1.L" valueReference="1001" description="Chord length between the supports" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="200.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.chord_angle" valueReference="1002" description="Chord angle above the horizontal, end B higher when positive (|angle| &lt; 1.2 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.2" max="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="span1.T" valueReference="1003" description="Static chord tension at mid-span (used when sag = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="25000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.sag" valueReference="1004" description="Mid-span sag normal to the chord; &gt; 0 sets T = q L^2/(8 sag), q = m g cos(chord_angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.EA" valueReference="1005" description="Axial stiffness EA" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="29000000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.GJ" valueReference="1006" description="Torsional stiffness GJ" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" start="100.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.g" valueReference="1007" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.m" valueReference="1008" description="Mass per unit length, conductor and ice" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="1.8" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.J" valueReference="1009" description="Rotational inertia per unit length about the mass centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/m" start="0.0002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.D" valueReference="1010" description="Reference dimension D of the coefficients" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0286" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.rho" valueReference="1011" description="Air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.25" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.nu" valueReference="1012" description="Kinematic viscosity of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" start="1.5e-5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.L_e" valueReference="1013" description="Ice eccentricity: mass-centre offset from the elastic axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.gamma0" valueReference="1014" description="Angle of the mass centre in the reference configuration, counter-clockwise from +x (-90 deg: below the axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span1.R_delta" valueReference="1015" description="Distance of the aerodynamic reference point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0143" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.delta" valueReference="1016" description="Angle of the reference point from the upstream direction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span1.theta_ref" valueReference="1017" description="Rotation of the iced section in the reference configuration: still-air angle of attack psi - theta_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.6632251157578453" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span1.zeta_in" valueReference="1018" description="Structural damping ratio of every in-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.zeta_out" valueReference="1019" description="Structural damping ratio of every out-of-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.zeta_twist" valueReference="1020" description="Structural damping ratio of every twist mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.n_in" valueReference="1021" description="Number of in-plane sine modes (0..10); 5 give Irvine&apos;s first three in-plane frequencies within 0.5 % for any lambda^2, seed 002&apos;s 1 only its first below the crossover (docs/span.md, Modes and their error)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span1.n_out" valueReference="1022" description="Number of out-of-plane sine modes (0..10), each an exact mode of the taut cable" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span1.n_twist" valueReference="1023" description="Number of twist sine modes (0..10)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span1.n_gauss" valueReference="1024" description="Gauss-Legendre points for the wind loads along the span (0: 2 n_max + 12, which integrates every product of two shape functions exactly)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="400"/>
    </ScalarVariable>
    <ScalarVariable name="span1.twist_quasi_static" valueReference="1025" description="Quasi-static twist: no twist inertia, the twist follows the torque balance at every instant; false = dynamic twist modes" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="span1.load_formulation" valueReference="1026" description="Load magnitude: 0 = [S000] Eqs. 11-13 (1/2 rho U_R^2 D C; needs |sin phi| &gt;= 0.1 |cos phi| when U &gt; 0), 1 = [Macdonald2006]/[Macdonald2008a] (1/2 rho U_R U_NR D C, any phi)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="span1.z_A" valueReference="1027" description="Height of end A above ground (wind profile)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.s_1" valueReference="1028" description="Station 1 as a fraction of the chord from end A" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.25" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.s_2" valueReference="1029" description="Station 2 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.5" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.s_3" valueReference="1030" description="Station 3 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.75" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.q_in1_0" valueReference="1031" description="Initial amplitude of in-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.q_out1_0" valueReference="1032" description="Initial amplitude of out-of-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.q_tw1_0" valueReference="1033" description="Initial amplitude of twist mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span1.coefficient_table" valueReference="1034" description="Aerodynamic coefficient CSV (alpha_deg, CD, CL, CM[, Re][, phi_deg]): absolute path, file URI, or a path in the FMU&apos;s resources folder; empty = the bundled illustrative table" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="span2.phi" valueReference="1200" description="Cable-wind angle phi between the wind and the chord (90 deg: normal to the cable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966" min="0.0" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="span2.L" valueReference="1201" description="Chord length between the supports" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="200.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.chord_angle" valueReference="1202" description="Chord angle above the horizontal, end B higher when positive (|angle| &lt; 1.2 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.2" max="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="span2.T" valueReference="1203" description="Static chord tension at mid-span (used when sag = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="25000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.sag" valueReference="1204" description="Mid-span sag normal to the chord; &gt; 0 sets T = q L^2/(8 sag), q = m g cos(chord_angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.EA" valueReference="1205" description="Axial stiffness EA" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="29000000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.GJ" valueReference="1206" description="Torsional stiffness GJ" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" start="100.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.g" valueReference="1207" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.m" valueReference="1208" description="Mass per unit length, conductor and ice" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="1.8" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.J" valueReference="1209" description="Rotational inertia per unit length about the mass centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/m" start="0.0002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.D" valueReference="1210" description="Reference dimension D of the coefficients" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0286" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.rho" valueReference="1211" description="Air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.25" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.nu" valueReference="1212" description="Kinematic viscosity of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" start="1.5e-5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.L_e" valueReference="1213" description="Ice eccentricity: mass-centre offset from the elastic axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.gamma0" valueReference="1214" description="Angle of the mass centre in the reference configuration, counter-clockwise from +x (-90 deg: below the axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span2.R_delta" valueReference="1215" description="Distance of the aerodynamic reference point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0143" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.delta" valueReference="1216" description="Angle of the reference point from the upstream direction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span2.theta_ref" valueReference="1217" description="Rotation of the iced section in the reference configuration: still-air angle of attack psi - theta_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.6632251157578453" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span2.zeta_in" valueReference="1218" description="Structural damping ratio of every in-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.zeta_out" valueReference="1219" description="Structural damping ratio of every out-of-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.zeta_twist" valueReference="1220" description="Structural damping ratio of every twist mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.n_in" valueReference="1221" description="Number of in-plane sine modes (0..10); 5 give Irvine&apos;s first three in-plane frequencies within 0.5 % for any lambda^2, seed 002&apos;s 1 only its first below the crossover (docs/span.md, Modes and their error)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span2.n_out" valueReference="1222" description="Number of out-of-plane sine modes (0..10), each an exact mode of the taut cable" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span2.n_twist" valueReference="1223" description="Number of twist sine modes (0..10)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span2.n_gauss" valueReference="1224" description="Gauss-Legendre points for the wind loads along the span (0: 2 n_max + 12, which integrates every product of two shape functions exactly)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="400"/>
    </ScalarVariable>
    <ScalarVariable name="span2.twist_quasi_static" valueReference="1225" description="Quasi-static twist: no twist inertia, the twist follows the torque balance at every instant; false = dynamic twist modes" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="span2.load_formulation" valueReference="1226" description="Load magnitude: 0 = [S000] Eqs. 11-13 (1/2 rho U_R^2 D C; needs |sin phi| &gt;= 0.1 |cos phi| when U &gt; 0), 1 = [Macdonald2006]/[Macdonald2008a] (1/2 rho U_R U_NR D C, any phi)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="span2.z_A" valueReference="1227" description="Height of end A above ground (wind profile)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.s_1" valueReference="1228" description="Station 1 as a fraction of the chord from end A" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.25" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.s_2" valueReference="1229" description="Station 2 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.5" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.s_3" valueReference="1230" description="Station 3 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.75" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.q_in1_0" valueReference="1231" description="Initial amplitude of in-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.q_out1_0" valueReference="1232" description="Initial amplitude of out-of-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.q_tw1_0" valueReference="1233" description="Initial amplitude of twist mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span2.coefficient_table" valueReference="1234" description="Aerodynamic coefficient CSV (alpha_deg, CD, CL, CM[, Re][, phi_deg]): absolute path, file URI, or a path in the FMU&apos;s resources folder; empty = the bundled illustrative table" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="span3.phi" valueReference="1400" description="Cable-wind angle phi between the wind and the chord (90 deg: normal to the cable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966" min="0.0" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="span3.L" valueReference="1401" description="Chord length between the supports" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="200.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.chord_angle" valueReference="1402" description="Chord angle above the horizontal, end B higher when positive (|angle| &lt; 1.2 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.2" max="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="span3.T" valueReference="1403" description="Static chord tension at mid-span (used when sag = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="25000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.sag" valueReference="1404" description="Mid-span sag normal to the chord; &gt; 0 sets T = q L^2/(8 sag), q = m g cos(chord_angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.EA" valueReference="1405" description="Axial stiffness EA" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="29000000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.GJ" valueReference="1406" description="Torsional stiffness GJ" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" start="100.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.g" valueReference="1407" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.m" valueReference="1408" description="Mass per unit length, conductor and ice" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="1.8" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.J" valueReference="1409" description="Rotational inertia per unit length about the mass centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/m" start="0.0002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.D" valueReference="1410" description="Reference dimension D of the coefficients" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0286" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.rho" valueReference="1411" description="Air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.25" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.nu" valueReference="1412" description="Kinematic viscosity of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" start="1.5e-5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.L_e" valueReference="1413" description="Ice eccentricity: mass-centre offset from the elastic axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.gamma0" valueReference="1414" description="Angle of the mass centre in the reference configuration, counter-clockwise from +x (-90 deg: below the axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span3.R_delta" valueReference="1415" description="Distance of the aerodynamic reference point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0143" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.delta" valueReference="1416" description="Angle of the reference point from the upstream direction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span3.theta_ref" valueReference="1417" description="Rotation of the iced section in the reference configuration: still-air angle of attack psi - theta_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.6632251157578453" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span3.zeta_in" valueReference="1418" description="Structural damping ratio of every in-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.zeta_out" valueReference="1419" description="Structural damping ratio of every out-of-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.zeta_twist" valueReference="1420" description="Structural damping ratio of every twist mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.n_in" valueReference="1421" description="Number of in-plane sine modes (0..10); 5 give Irvine&apos;s first three in-plane frequencies within 0.5 % for any lambda^2, seed 002&apos;s 1 only its first below the crossover (docs/span.md, Modes and their error)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span3.n_out" valueReference="1422" description="Number of out-of-plane sine modes (0..10), each an exact mode of the taut cable" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span3.n_twist" valueReference="1423" description="Number of twist sine modes (0..10)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span3.n_gauss" valueReference="1424" description="Gauss-Legendre points for the wind loads along the span (0: 2 n_max + 12, which integrates every product of two shape functions exactly)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="400"/>
    </ScalarVariable>
    <ScalarVariable name="span3.twist_quasi_static" valueReference="1425" description="Quasi-static twist: no twist inertia, the twist follows the torque balance at every instant; false = dynamic twist modes" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="span3.load_formulation" valueReference="1426" description="Load magnitude: 0 = [S000] Eqs. 11-13 (1/2 rho U_R^2 D C; needs |sin phi| &gt;= 0.1 |cos phi| when U &gt; 0), 1 = [Macdonald2006]/[Macdonald2008a] (1/2 rho U_R U_NR D C, any phi)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="span3.z_A" valueReference="1427" description="Height of end A above ground (wind profile)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.s_1" valueReference="1428" description="Station 1 as a fraction of the chord from end A" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.25" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.s_2" valueReference="1429" description="Station 2 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.5" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.s_3" valueReference="1430" description="Station 3 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.75" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.q_in1_0" valueReference="1431" description="Initial amplitude of in-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.q_out1_0" valueReference="1432" description="Initial amplitude of out-of-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.q_tw1_0" valueReference="1433" description="Initial amplitude of twist mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span3.coefficient_table" valueReference="1434" description="Aerodynamic coefficient CSV (alpha_deg, CD, CL, CM[, Re][, phi_deg]): absolute path, file URI, or a path in the FMU&apos;s resources folder; empty = the bundled illustrative table" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="span4.phi" valueReference="1600" description="Cable-wind angle phi between the wind and the chord (90 deg: normal to the cable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966" min="0.0" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="span4.L" valueReference="1601" description="Chord length between the supports" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="200.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.chord_angle" valueReference="1602" description="Chord angle above the horizontal, end B higher when positive (|angle| &lt; 1.2 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.2" max="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="span4.T" valueReference="1603" description="Static chord tension at mid-span (used when sag = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="25000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.sag" valueReference="1604" description="Mid-span sag normal to the chord; &gt; 0 sets T = q L^2/(8 sag), q = m g cos(chord_angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.EA" valueReference="1605" description="Axial stiffness EA" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="29000000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.GJ" valueReference="1606" description="Torsional stiffness GJ" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" start="100.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.g" valueReference="1607" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.m" valueReference="1608" description="Mass per unit length, conductor and ice" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="1.8" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.J" valueReference="1609" description="Rotational inertia per unit length about the mass centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/m" start="0.0002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.D" valueReference="1610" description="Reference dimension D of the coefficients" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0286" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.rho" valueReference="1611" description="Air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.25" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.nu" valueReference="1612" description="Kinematic viscosity of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" start="1.5e-5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.L_e" valueReference="1613" description="Ice eccentricity: mass-centre offset from the elastic axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.gamma0" valueReference="1614" description="Angle of the mass centre in the reference configuration, counter-clockwise from +x (-90 deg: below the axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span4.R_delta" valueReference="1615" description="Distance of the aerodynamic reference point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0143" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.delta" valueReference="1616" description="Angle of the reference point from the upstream direction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span4.theta_ref" valueReference="1617" description="Rotation of the iced section in the reference configuration: still-air angle of attack psi - theta_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.6632251157578453" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span4.zeta_in" valueReference="1618" description="Structural damping ratio of every in-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.zeta_out" valueReference="1619" description="Structural damping ratio of every out-of-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.zeta_twist" valueReference="1620" description="Structural damping ratio of every twist mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.n_in" valueReference="1621" description="Number of in-plane sine modes (0..10); 5 give Irvine&apos;s first three in-plane frequencies within 0.5 % for any lambda^2, seed 002&apos;s 1 only its first below the crossover (docs/span.md, Modes and their error)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span4.n_out" valueReference="1622" description="Number of out-of-plane sine modes (0..10), each an exact mode of the taut cable" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span4.n_twist" valueReference="1623" description="Number of twist sine modes (0..10)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span4.n_gauss" valueReference="1624" description="Gauss-Legendre points for the wind loads along the span (0: 2 n_max + 12, which integrates every product of two shape functions exactly)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="400"/>
    </ScalarVariable>
    <ScalarVariable name="span4.twist_quasi_static" valueReference="1625" description="Quasi-static twist: no twist inertia, the twist follows the torque balance at every instant; false = dynamic twist modes" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="span4.load_formulation" valueReference="1626" description="Load magnitude: 0 = [S000] Eqs. 11-13 (1/2 rho U_R^2 D C; needs |sin phi| &gt;= 0.1 |cos phi| when U &gt; 0), 1 = [Macdonald2006]/[Macdonald2008a] (1/2 rho U_R U_NR D C, any phi)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="span4.z_A" valueReference="1627" description="Height of end A above ground (wind profile)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.s_1" valueReference="1628" description="Station 1 as a fraction of the chord from end A" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.25" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.s_2" valueReference="1629" description="Station 2 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.5" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.s_3" valueReference="1630" description="Station 3 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.75" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.q_in1_0" valueReference="1631" description="Initial amplitude of in-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.q_out1_0" valueReference="1632" description="Initial amplitude of out-of-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.q_tw1_0" valueReference="1633" description="Initial amplitude of twist mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span4.coefficient_table" valueReference="1634" description="Aerodynamic coefficient CSV (alpha_deg, CD, CL, CM[, Re][, phi_deg]): absolute path, file URI, or a path in the FMU&apos;s resources folder; empty = the bundled illustrative table" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="span5.phi" valueReference="1800" description="Cable-wind angle phi between the wind and the chord (90 deg: normal to the cable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966" min="0.0" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="span5.L" valueReference="1801" description="Chord length between the supports" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="200.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.chord_angle" valueReference="1802" description="Chord angle above the horizontal, end B higher when positive (|angle| &lt; 1.2 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.2" max="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="span5.T" valueReference="1803" description="Static chord tension at mid-span (used when sag = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="25000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.sag" valueReference="1804" description="Mid-span sag normal to the chord; &gt; 0 sets T = q L^2/(8 sag), q = m g cos(chord_angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.EA" valueReference="1805" description="Axial stiffness EA" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="29000000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.GJ" valueReference="1806" description="Torsional stiffness GJ" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" start="100.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.g" valueReference="1807" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.m" valueReference="1808" description="Mass per unit length, conductor and ice" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="1.8" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.J" valueReference="1809" description="Rotational inertia per unit length about the mass centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/m" start="0.0002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.D" valueReference="1810" description="Reference dimension D of the coefficients" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0286" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.rho" valueReference="1811" description="Air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.25" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.nu" valueReference="1812" description="Kinematic viscosity of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" start="1.5e-5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.L_e" valueReference="1813" description="Ice eccentricity: mass-centre offset from the elastic axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.gamma0" valueReference="1814" description="Angle of the mass centre in the reference configuration, counter-clockwise from +x (-90 deg: below the axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span5.R_delta" valueReference="1815" description="Distance of the aerodynamic reference point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0143" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.delta" valueReference="1816" description="Angle of the reference point from the upstream direction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span5.theta_ref" valueReference="1817" description="Rotation of the iced section in the reference configuration: still-air angle of attack psi - theta_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.6632251157578453" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span5.zeta_in" valueReference="1818" description="Structural damping ratio of every in-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.zeta_out" valueReference="1819" description="Structural damping ratio of every out-of-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.zeta_twist" valueReference="1820" description="Structural damping ratio of every twist mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.n_in" valueReference="1821" description="Number of in-plane sine modes (0..10); 5 give Irvine&apos;s first three in-plane frequencies within 0.5 % for any lambda^2, seed 002&apos;s 1 only its first below the crossover (docs/span.md, Modes and their error)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span5.n_out" valueReference="1822" description="Number of out-of-plane sine modes (0..10), each an exact mode of the taut cable" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span5.n_twist" valueReference="1823" description="Number of twist sine modes (0..10)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span5.n_gauss" valueReference="1824" description="Gauss-Legendre points for the wind loads along the span (0: 2 n_max + 12, which integrates every product of two shape functions exactly)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="400"/>
    </ScalarVariable>
    <ScalarVariable name="span5.twist_quasi_static" valueReference="1825" description="Quasi-static twist: no twist inertia, the twist follows the torque balance at every instant; false = dynamic twist modes" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="span5.load_formulation" valueReference="1826" description="Load magnitude: 0 = [S000] Eqs. 11-13 (1/2 rho U_R^2 D C; needs |sin phi| &gt;= 0.1 |cos phi| when U &gt; 0), 1 = [Macdonald2006]/[Macdonald2008a] (1/2 rho U_R U_NR D C, any phi)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="span5.z_A" valueReference="1827" description="Height of end A above ground (wind profile)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.s_1" valueReference="1828" description="Station 1 as a fraction of the chord from end A" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.25" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.s_2" valueReference="1829" description="Station 2 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.5" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.s_3" valueReference="1830" description="Station 3 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.75" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.q_in1_0" valueReference="1831" description="Initial amplitude of in-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.q_out1_0" valueReference="1832" description="Initial amplitude of out-of-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.q_tw1_0" valueReference="1833" description="Initial amplitude of twist mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span5.coefficient_table" valueReference="1834" description="Aerodynamic coefficient CSV (alpha_deg, CD, CL, CM[, Re][, phi_deg]): absolute path, file URI, or a path in the FMU&apos;s resources folder; empty = the bundled illustrative table" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="span6.phi" valueReference="2000" description="Cable-wind angle phi between the wind and the chord (90 deg: normal to the cable)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966" min="0.0" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="span6.L" valueReference="2001" description="Chord length between the supports" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="200.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.chord_angle" valueReference="2002" description="Chord angle above the horizontal, end B higher when positive (|angle| &lt; 1.2 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.2" max="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="span6.T" valueReference="2003" description="Static chord tension at mid-span (used when sag = 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="25000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.sag" valueReference="2004" description="Mid-span sag normal to the chord; &gt; 0 sets T = q L^2/(8 sag), q = m g cos(chord_angle)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.EA" valueReference="2005" description="Axial stiffness EA" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="29000000.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.GJ" valueReference="2006" description="Torsional stiffness GJ" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m2" start="100.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.g" valueReference="2007" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.m" valueReference="2008" description="Mass per unit length, conductor and ice" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="1.8" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.J" valueReference="2009" description="Rotational inertia per unit length about the mass centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/m" start="0.0002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.D" valueReference="2010" description="Reference dimension D of the coefficients" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0286" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.rho" valueReference="2011" description="Air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.25" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.nu" valueReference="2012" description="Kinematic viscosity of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" start="1.5e-5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.L_e" valueReference="2013" description="Ice eccentricity: mass-centre offset from the elastic axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.gamma0" valueReference="2014" description="Angle of the mass centre in the reference configuration, counter-clockwise from +x (-90 deg: below the axis)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-1.5707963267948966" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span6.R_delta" valueReference="2015" description="Distance of the aerodynamic reference point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0143" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.delta" valueReference="2016" description="Angle of the reference point from the upstream direction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span6.theta_ref" valueReference="2017" description="Rotation of the iced section in the reference configuration: still-air angle of attack psi - theta_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.6632251157578453" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="span6.zeta_in" valueReference="2018" description="Structural damping ratio of every in-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.zeta_out" valueReference="2019" description="Structural damping ratio of every out-of-plane mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.zeta_twist" valueReference="2020" description="Structural damping ratio of every twist mode" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.n_in" valueReference="2021" description="Number of in-plane sine modes (0..10); 5 give Irvine&apos;s first three in-plane frequencies within 0.5 % for any lambda^2, seed 002&apos;s 1 only its first below the crossover (docs/span.md, Modes and their error)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="5" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span6.n_out" valueReference="2022" description="Number of out-of-plane sine modes (0..10), each an exact mode of the taut cable" causality="parameter" variability="fixed" initial="exact">
      <Integer start="3" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span6.n_twist" valueReference="2023" description="Number of twist sine modes (0..10)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="span6.n_gauss" valueReference="2024" description="Gauss-Legendre points for the wind loads along the span (0: 2 n_max + 12, which integrates every product of two shape functions exactly)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="400"/>
    </ScalarVariable>
    <ScalarVariable name="span6.twist_quasi_static" valueReference="2025" description="Quasi-static twist: no twist inertia, the twist follows the torque balance at every instant; false = dynamic twist modes" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="span6.load_formulation" valueReference="2026" description="Load magnitude: 0 = [S000] Eqs. 11-13 (1/2 rho U_R^2 D C; needs |sin phi| &gt;= 0.1 |cos phi| when U &gt; 0), 1 = [Macdonald2006]/[Macdonald2008a] (1/2 rho U_R U_NR D C, any phi)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="span6.z_A" valueReference="2027" description="Height of end A above ground (wind profile)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="20.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.s_1" valueReference="2028" description="Station 1 as a fraction of the chord from end A" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.25" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.s_2" valueReference="2029" description="Station 2 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.5" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.s_3" valueReference="2030" description="Station 3 as a fraction of the chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.75" min="0.0" max="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.q_in1_0" valueReference="2031" description="Initial amplitude of in-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.q_out1_0" valueReference="2032" description="Initial amplitude of out-of-plane mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.q_tw1_0" valueReference="2033" description="Initial amplitude of twist mode 1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="span6.coefficient_table" valueReference="2034" description="Aerodynamic coefficient CSV (alpha_deg, CD, CL, CM[, Re][, phi_deg]): absolute path, file URI, or a path in the FMU&apos;s resources folder; empty = the bundled illustrative table" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="span1.out_of_plane_1" valueReference="3000" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 1 (span1.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.in_plane_1" valueReference="3001" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 1 (span1.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.twist_1" valueReference="3002" description="Twist from the reference configuration, at station 1 (span1.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span1.out_of_plane_2" valueReference="3003" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 2 (span1.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.in_plane_2" valueReference="3004" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 2 (span1.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.twist_2" valueReference="3005" description="Twist from the reference configuration, at station 2 (span1.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span1.out_of_plane_3" valueReference="3006" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 3 (span1.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.in_plane_3" valueReference="3007" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 3 (span1.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.twist_3" valueReference="3008" description="Twist from the reference configuration, at station 3 (span1.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span1.h" valueReference="3009" description="Dynamic tension increment h = (EA/L_e) (int Y0&apos; y&apos; + 1/2 int (x&apos;^2 + y&apos;^2) + chord stretch), held at h &gt;= -T: a slack cable carries no compression (docs/span.md, A cable cannot push)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span1.T_total" valueReference="3010" description="Chord tension at mid-span T + h, never below 0 (0: the span is slack)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span1.E_mech" valueReference="3011" description="Mechanical energy of the span (kinetic + elastic + gravity of the offset mass) from the reference configuration" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="span1.F_A_X" valueReference="3012" description="Force the span puts on the support at end A along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span1.F_A_Y" valueReference="3013" description="Force the span puts on the support at end A along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span1.F_A_Z" valueReference="3014" description="Force the span puts on the support at end A along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span1.F_B_X" valueReference="3015" description="Force the span puts on the support at end B along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span1.F_B_Y" valueReference="3016" description="Force the span puts on the support at end B along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span1.F_B_Z" valueReference="3017" description="Force the span puts on the support at end B along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span2.out_of_plane_1" valueReference="3018" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 1 (span2.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.in_plane_1" valueReference="3019" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 1 (span2.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.twist_1" valueReference="3020" description="Twist from the reference configuration, at station 1 (span2.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span2.out_of_plane_2" valueReference="3021" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 2 (span2.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.in_plane_2" valueReference="3022" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 2 (span2.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.twist_2" valueReference="3023" description="Twist from the reference configuration, at station 2 (span2.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span2.out_of_plane_3" valueReference="3024" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 3 (span2.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.in_plane_3" valueReference="3025" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 3 (span2.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.twist_3" valueReference="3026" description="Twist from the reference configuration, at station 3 (span2.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span2.h" valueReference="3027" description="Dynamic tension increment h = (EA/L_e) (int Y0&apos; y&apos; + 1/2 int (x&apos;^2 + y&apos;^2) + chord stretch), held at h &gt;= -T: a slack cable carries no compression (docs/span.md, A cable cannot push)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span2.T_total" valueReference="3028" description="Chord tension at mid-span T + h, never below 0 (0: the span is slack)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span2.E_mech" valueReference="3029" description="Mechanical energy of the span (kinetic + elastic + gravity of the offset mass) from the reference configuration" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="span2.F_A_X" valueReference="3030" description="Force the span puts on the support at end A along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span2.F_A_Y" valueReference="3031" description="Force the span puts on the support at end A along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span2.F_A_Z" valueReference="3032" description="Force the span puts on the support at end A along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span2.F_B_X" valueReference="3033" description="Force the span puts on the support at end B along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span2.F_B_Y" valueReference="3034" description="Force the span puts on the support at end B along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span2.F_B_Z" valueReference="3035" description="Force the span puts on the support at end B along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span3.out_of_plane_1" valueReference="3036" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 1 (span3.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.in_plane_1" valueReference="3037" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 1 (span3.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.twist_1" valueReference="3038" description="Twist from the reference configuration, at station 1 (span3.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span3.out_of_plane_2" valueReference="3039" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 2 (span3.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.in_plane_2" valueReference="3040" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 2 (span3.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.twist_2" valueReference="3041" description="Twist from the reference configuration, at station 2 (span3.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span3.out_of_plane_3" valueReference="3042" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 3 (span3.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.in_plane_3" valueReference="3043" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 3 (span3.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.twist_3" valueReference="3044" description="Twist from the reference configuration, at station 3 (span3.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span3.h" valueReference="3045" description="Dynamic tension increment h = (EA/L_e) (int Y0&apos; y&apos; + 1/2 int (x&apos;^2 + y&apos;^2) + chord stretch), held at h &gt;= -T: a slack cable carries no compression (docs/span.md, A cable cannot push)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span3.T_total" valueReference="3046" description="Chord tension at mid-span T + h, never below 0 (0: the span is slack)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span3.E_mech" valueReference="3047" description="Mechanical energy of the span (kinetic + elastic + gravity of the offset mass) from the reference configuration" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="span3.F_A_X" valueReference="3048" description="Force the span puts on the support at end A along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span3.F_A_Y" valueReference="3049" description="Force the span puts on the support at end A along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span3.F_A_Z" valueReference="3050" description="Force the span puts on the support at end A along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span3.F_B_X" valueReference="3051" description="Force the span puts on the support at end B along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span3.F_B_Y" valueReference="3052" description="Force the span puts on the support at end B along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span3.F_B_Z" valueReference="3053" description="Force the span puts on the support at end B along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span4.out_of_plane_1" valueReference="3054" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 1 (span4.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.in_plane_1" valueReference="3055" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 1 (span4.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.twist_1" valueReference="3056" description="Twist from the reference configuration, at station 1 (span4.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span4.out_of_plane_2" valueReference="3057" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 2 (span4.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.in_plane_2" valueReference="3058" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 2 (span4.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.twist_2" valueReference="3059" description="Twist from the reference configuration, at station 2 (span4.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span4.out_of_plane_3" valueReference="3060" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 3 (span4.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.in_plane_3" valueReference="3061" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 3 (span4.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.twist_3" valueReference="3062" description="Twist from the reference configuration, at station 3 (span4.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span4.h" valueReference="3063" description="Dynamic tension increment h = (EA/L_e) (int Y0&apos; y&apos; + 1/2 int (x&apos;^2 + y&apos;^2) + chord stretch), held at h &gt;= -T: a slack cable carries no compression (docs/span.md, A cable cannot push)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span4.T_total" valueReference="3064" description="Chord tension at mid-span T + h, never below 0 (0: the span is slack)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span4.E_mech" valueReference="3065" description="Mechanical energy of the span (kinetic + elastic + gravity of the offset mass) from the reference configuration" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="span4.F_A_X" valueReference="3066" description="Force the span puts on the support at end A along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span4.F_A_Y" valueReference="3067" description="Force the span puts on the support at end A along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span4.F_A_Z" valueReference="3068" description="Force the span puts on the support at end A along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span4.F_B_X" valueReference="3069" description="Force the span puts on the support at end B along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span4.F_B_Y" valueReference="3070" description="Force the span puts on the support at end B along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span4.F_B_Z" valueReference="3071" description="Force the span puts on the support at end B along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span5.out_of_plane_1" valueReference="3072" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 1 (span5.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.in_plane_1" valueReference="3073" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 1 (span5.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.twist_1" valueReference="3074" description="Twist from the reference configuration, at station 1 (span5.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span5.out_of_plane_2" valueReference="3075" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 2 (span5.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.in_plane_2" valueReference="3076" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 2 (span5.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.twist_2" valueReference="3077" description="Twist from the reference configuration, at station 2 (span5.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span5.out_of_plane_3" valueReference="3078" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 3 (span5.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.in_plane_3" valueReference="3079" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 3 (span5.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.twist_3" valueReference="3080" description="Twist from the reference configuration, at station 3 (span5.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span5.h" valueReference="3081" description="Dynamic tension increment h = (EA/L_e) (int Y0&apos; y&apos; + 1/2 int (x&apos;^2 + y&apos;^2) + chord stretch), held at h &gt;= -T: a slack cable carries no compression (docs/span.md, A cable cannot push)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span5.T_total" valueReference="3082" description="Chord tension at mid-span T + h, never below 0 (0: the span is slack)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span5.E_mech" valueReference="3083" description="Mechanical energy of the span (kinetic + elastic + gravity of the offset mass) from the reference configuration" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="span5.F_A_X" valueReference="3084" description="Force the span puts on the support at end A along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span5.F_A_Y" valueReference="3085" description="Force the span puts on the support at end A along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span5.F_A_Z" valueReference="3086" description="Force the span puts on the support at end A along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span5.F_B_X" valueReference="3087" description="Force the span puts on the support at end B along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span5.F_B_Y" valueReference="3088" description="Force the span puts on the support at end B along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span5.F_B_Z" valueReference="3089" description="Force the span puts on the support at end B along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span6.out_of_plane_1" valueReference="3090" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 1 (span6.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.in_plane_1" valueReference="3091" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 1 (span6.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.twist_1" valueReference="3092" description="Twist from the reference configuration, at station 1 (span6.s_1)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span6.out_of_plane_2" valueReference="3093" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 2 (span6.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.in_plane_2" valueReference="3094" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 2 (span6.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.twist_2" valueReference="3095" description="Twist from the reference configuration, at station 2 (span6.s_2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span6.out_of_plane_3" valueReference="3096" description="Out-of-plane displacement along global +Y (across the line) from the static profile, at station 3 (span6.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.in_plane_3" valueReference="3097" description="In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile, at station 3 (span6.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.twist_3" valueReference="3098" description="Twist from the reference configuration, at station 3 (span6.s_3)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="span6.h" valueReference="3099" description="Dynamic tension increment h = (EA/L_e) (int Y0&apos; y&apos; + 1/2 int (x&apos;^2 + y&apos;^2) + chord stretch), held at h &gt;= -T: a slack cable carries no compression (docs/span.md, A cable cannot push)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span6.T_total" valueReference="3100" description="Chord tension at mid-span T + h, never below 0 (0: the span is slack)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span6.E_mech" valueReference="3101" description="Mechanical energy of the span (kinetic + elastic + gravity of the offset mass) from the reference configuration" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <ScalarVariable name="span6.F_A_X" valueReference="3102" description="Force the span puts on the support at end A along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span6.F_A_Y" valueReference="3103" description="Force the span puts on the support at end A along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span6.F_A_Z" valueReference="3104" description="Force the span puts on the support at end A along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span6.F_B_X" valueReference="3105" description="Force the span puts on the support at end B along X, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span6.F_B_Y" valueReference="3106" description="Force the span puts on the support at end B along Y, from the equilibrium of the whole span" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span6.F_B_Z" valueReference="3107" description="Force the span puts on the support at end B along Z, from the equilibrium of the whole span (negative: the weight it carries)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support0.M" valueReference="4000" description="Modal mass of the support (tower top)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="500.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support0.f_x" valueReference="4001" description="Natural frequency of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support0.f_y" valueReference="4002" description="Natural frequency of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support0.zeta_x" valueReference="4003" description="Damping ratio of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support0.zeta_y" valueReference="4004" description="Damping ratio of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support0.f_z" valueReference="4005" description="Natural frequency of the support along z (vertical)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support0.zeta_z" valueReference="4006" description="Damping ratio of the support along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support0.x0" valueReference="4007" description="Initial x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support0.y0" valueReference="4008" description="Initial y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support0.vx0" valueReference="4009" description="Initial dx/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support0.vy0" valueReference="4010" description="Initial dy/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support0.z0" valueReference="4011" description="Initial z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support0.vz0" valueReference="4012" description="Initial dz/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.M" valueReference="4100" description="Modal mass of the support (tower top)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="500.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.f_x" valueReference="4101" description="Natural frequency of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.f_y" valueReference="4102" description="Natural frequency of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.zeta_x" valueReference="4103" description="Damping ratio of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.zeta_y" valueReference="4104" description="Damping ratio of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.f_z" valueReference="4105" description="Natural frequency of the support along z (vertical)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.zeta_z" valueReference="4106" description="Damping ratio of the support along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.x0" valueReference="4107" description="Initial x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.y0" valueReference="4108" description="Initial y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.vx0" valueReference="4109" description="Initial dx/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.vy0" valueReference="4110" description="Initial dy/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.z0" valueReference="4111" description="Initial z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.vz0" valueReference="4112" description="Initial dz/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.l" valueReference="4113" description="Length of the insulator string from the crossarm hinge to the clamp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="3.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.m_string" valueReference="4114" description="Mass of the string, uniform along its length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="60.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.m_tip" valueReference="4115" description="Point mass at the clamp: clamp, yoke, counterweights (m_string + m_tip &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="10.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.c_swing" valueReference="4116" description="Viscous rotational damping at the hinge: torque -c_swing e x de/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="50.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.g" valueReference="4117" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.phi_x0" valueReference="4118" description="Initial phi_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.4" max="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="support1.phi_y0" valueReference="4119" description="Initial phi_y (|phi_y0| &lt; 1.4 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.4" max="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="support1.omega_x0" valueReference="4120" description="Initial omega_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support1.omega_y0" valueReference="4121" description="Initial omega_y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.M" valueReference="4200" description="Modal mass of the support (tower top)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="500.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.f_x" valueReference="4201" description="Natural frequency of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.f_y" valueReference="4202" description="Natural frequency of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.zeta_x" valueReference="4203" description="Damping ratio of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.zeta_y" valueReference="4204" description="Damping ratio of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.f_z" valueReference="4205" description="Natural frequency of the support along z (vertical)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.zeta_z" valueReference="4206" description="Damping ratio of the support along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.x0" valueReference="4207" description="Initial x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.y0" valueReference="4208" description="Initial y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.vx0" valueReference="4209" description="Initial dx/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.vy0" valueReference="4210" description="Initial dy/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.z0" valueReference="4211" description="Initial z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.vz0" valueReference="4212" description="Initial dz/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.l" valueReference="4213" description="Length of the insulator string from the crossarm hinge to the clamp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="3.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.m_string" valueReference="4214" description="Mass of the string, uniform along its length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="60.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.m_tip" valueReference="4215" description="Point mass at the clamp: clamp, yoke, counterweights (m_string + m_tip &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="10.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.c_swing" valueReference="4216" description="Viscous rotational damping at the hinge: torque -c_swing e x de/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="50.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.g" valueReference="4217" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.phi_x0" valueReference="4218" description="Initial phi_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.4" max="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="support2.phi_y0" valueReference="4219" description="Initial phi_y (|phi_y0| &lt; 1.4 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.4" max="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="support2.omega_x0" valueReference="4220" description="Initial omega_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support2.omega_y0" valueReference="4221" description="Initial omega_y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.M" valueReference="4300" description="Modal mass of the support (tower top)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="500.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.f_x" valueReference="4301" description="Natural frequency of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.f_y" valueReference="4302" description="Natural frequency of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.zeta_x" valueReference="4303" description="Damping ratio of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.zeta_y" valueReference="4304" description="Damping ratio of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.f_z" valueReference="4305" description="Natural frequency of the support along z (vertical)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.zeta_z" valueReference="4306" description="Damping ratio of the support along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.x0" valueReference="4307" description="Initial x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.y0" valueReference="4308" description="Initial y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.vx0" valueReference="4309" description="Initial dx/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.vy0" valueReference="4310" description="Initial dy/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.z0" valueReference="4311" description="Initial z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.vz0" valueReference="4312" description="Initial dz/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.l" valueReference="4313" description="Length of the insulator string from the crossarm hinge to the clamp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="3.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.m_string" valueReference="4314" description="Mass of the string, uniform along its length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="60.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.m_tip" valueReference="4315" description="Point mass at the clamp: clamp, yoke, counterweights (m_string + m_tip &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="10.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.c_swing" valueReference="4316" description="Viscous rotational damping at the hinge: torque -c_swing e x de/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="50.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.g" valueReference="4317" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.phi_x0" valueReference="4318" description="Initial phi_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.4" max="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="support3.phi_y0" valueReference="4319" description="Initial phi_y (|phi_y0| &lt; 1.4 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.4" max="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="support3.omega_x0" valueReference="4320" description="Initial omega_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support3.omega_y0" valueReference="4321" description="Initial omega_y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.M" valueReference="4400" description="Modal mass of the support (tower top)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="500.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.f_x" valueReference="4401" description="Natural frequency of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.f_y" valueReference="4402" description="Natural frequency of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.zeta_x" valueReference="4403" description="Damping ratio of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.zeta_y" valueReference="4404" description="Damping ratio of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.f_z" valueReference="4405" description="Natural frequency of the support along z (vertical)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.zeta_z" valueReference="4406" description="Damping ratio of the support along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.x0" valueReference="4407" description="Initial x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.y0" valueReference="4408" description="Initial y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.vx0" valueReference="4409" description="Initial dx/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.vy0" valueReference="4410" description="Initial dy/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.z0" valueReference="4411" description="Initial z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.vz0" valueReference="4412" description="Initial dz/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.l" valueReference="4413" description="Length of the insulator string from the crossarm hinge to the clamp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="3.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.m_string" valueReference="4414" description="Mass of the string, uniform along its length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="60.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.m_tip" valueReference="4415" description="Point mass at the clamp: clamp, yoke, counterweights (m_string + m_tip &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="10.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.c_swing" valueReference="4416" description="Viscous rotational damping at the hinge: torque -c_swing e x de/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="50.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.g" valueReference="4417" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.phi_x0" valueReference="4418" description="Initial phi_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.4" max="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="support4.phi_y0" valueReference="4419" description="Initial phi_y (|phi_y0| &lt; 1.4 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.4" max="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="support4.omega_x0" valueReference="4420" description="Initial omega_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support4.omega_y0" valueReference="4421" description="Initial omega_y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.M" valueReference="4500" description="Modal mass of the support (tower top)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="500.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.f_x" valueReference="4501" description="Natural frequency of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.f_y" valueReference="4502" description="Natural frequency of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.zeta_x" valueReference="4503" description="Damping ratio of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.zeta_y" valueReference="4504" description="Damping ratio of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.f_z" valueReference="4505" description="Natural frequency of the support along z (vertical)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.zeta_z" valueReference="4506" description="Damping ratio of the support along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.x0" valueReference="4507" description="Initial x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.y0" valueReference="4508" description="Initial y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.vx0" valueReference="4509" description="Initial dx/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.vy0" valueReference="4510" description="Initial dy/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.z0" valueReference="4511" description="Initial z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.vz0" valueReference="4512" description="Initial dz/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.l" valueReference="4513" description="Length of the insulator string from the crossarm hinge to the clamp" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="3.0" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.m_string" valueReference="4514" description="Mass of the string, uniform along its length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="60.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.m_tip" valueReference="4515" description="Point mass at the clamp: clamp, yoke, counterweights (m_string + m_tip &gt; 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="10.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.c_swing" valueReference="4516" description="Viscous rotational damping at the hinge: torque -c_swing e x de/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s" start="50.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.g" valueReference="4517" description="Gravitational acceleration" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s2" start="9.81" min="0.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.phi_x0" valueReference="4518" description="Initial phi_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.4" max="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="support5.phi_y0" valueReference="4519" description="Initial phi_y (|phi_y0| &lt; 1.4 rad)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.4" max="1.4"/>
    </ScalarVariable>
    <ScalarVariable name="support5.omega_x0" valueReference="4520" description="Initial omega_x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support5.omega_y0" valueReference="4521" description="Initial omega_y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support6.M" valueReference="4600" description="Modal mass of the support (tower top)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="500.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support6.f_x" valueReference="4601" description="Natural frequency of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support6.f_y" valueReference="4602" description="Natural frequency of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support6.zeta_x" valueReference="4603" description="Damping ratio of the support along x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support6.zeta_y" valueReference="4604" description="Damping ratio of the support along y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support6.f_z" valueReference="4605" description="Natural frequency of the support along z (vertical)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="2.0" min="0.0" max="1000.0"/>
    </ScalarVariable>
    <ScalarVariable name="support6.zeta_z" valueReference="4606" description="Damping ratio of the support along z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.02" min="0.0" max="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="support6.x0" valueReference="4607" description="Initial x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support6.y0" valueReference="4608" description="Initial y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support6.vx0" valueReference="4609" description="Initial dx/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support6.vy0" valueReference="4610" description="Initial dy/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support6.z0" valueReference="4611" description="Initial z" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support6.vz0" valueReference="4612" description="Initial dz/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <ScalarVariable name="support0.F_x" valueReference="5000" description="Force on the tower top along X: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support0.F_y" valueReference="5001" description="Force on the tower top along Y: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support0.F_z" valueReference="5002" description="Force on the tower top along Z (up): a string&apos;s reaction on its crossarm, a dead end&apos;s span end force (negative: the weight carried)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support0.T_string" valueReference="5003" description="Axial force of the insulator string at the crossarm, R . e (&gt; 0: tension; 0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support1.F_x" valueReference="5004" description="Force on the tower top along X: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support1.F_y" valueReference="5005" description="Force on the tower top along Y: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support1.F_z" valueReference="5006" description="Force on the tower top along Z (up): a string&apos;s reaction on its crossarm, a dead end&apos;s span end force (negative: the weight carried)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support1.T_string" valueReference="5007" description="Axial force of the insulator string at the crossarm, R . e (&gt; 0: tension; 0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support2.F_x" valueReference="5008" description="Force on the tower top along X: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support2.F_y" valueReference="5009" description="Force on the tower top along Y: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support2.F_z" valueReference="5010" description="Force on the tower top along Z (up): a string&apos;s reaction on its crossarm, a dead end&apos;s span end force (negative: the weight carried)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support2.T_string" valueReference="5011" description="Axial force of the insulator string at the crossarm, R . e (&gt; 0: tension; 0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support3.F_x" valueReference="5012" description="Force on the tower top along X: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support3.F_y" valueReference="5013" description="Force on the tower top along Y: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support3.F_z" valueReference="5014" description="Force on the tower top along Z (up): a string&apos;s reaction on its crossarm, a dead end&apos;s span end force (negative: the weight carried)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support3.T_string" valueReference="5015" description="Axial force of the insulator string at the crossarm, R . e (&gt; 0: tension; 0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support4.F_x" valueReference="5016" description="Force on the tower top along X: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support4.F_y" valueReference="5017" description="Force on the tower top along Y: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support4.F_z" valueReference="5018" description="Force on the tower top along Z (up): a string&apos;s reaction on its crossarm, a dead end&apos;s span end force (negative: the weight carried)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support4.T_string" valueReference="5019" description="Axial force of the insulator string at the crossarm, R . e (&gt; 0: tension; 0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support5.F_x" valueReference="5020" description="Force on the tower top along X: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support5.F_y" valueReference="5021" description="Force on the tower top along Y: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support5.F_z" valueReference="5022" description="Force on the tower top along Z (up): a string&apos;s reaction on its crossarm, a dead end&apos;s span end force (negative: the weight carried)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support5.T_string" valueReference="5023" description="Axial force of the insulator string at the crossarm, R . e (&gt; 0: tension; 0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support6.F_x" valueReference="5024" description="Force on the tower top along X: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support6.F_y" valueReference="5025" description="Force on the tower top along Y: a string&apos;s reaction on its crossarm, a dead end&apos;s span end force" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support6.F_z" valueReference="5026" description="Force on the tower top along Z (up): a string&apos;s reaction on its crossarm, a dead end&apos;s span end force (negative: the weight carried)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="support6.T_string" valueReference="5027" description="Axial force of the insulator string at the crossarm, R . e (&gt; 0: tension; 0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_in_1" valueReference="10000" description="State: amplitude of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_in_2" valueReference="10001" description="State: amplitude of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_in_3" valueReference="10002" description="State: amplitude of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_in_4" valueReference="10003" description="State: amplitude of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_in_5" valueReference="10004" description="State: amplitude of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_in_6" valueReference="10005" description="State: amplitude of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_in_7" valueReference="10006" description="State: amplitude of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_in_8" valueReference="10007" description="State: amplitude of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_in_9" valueReference="10008" description="State: amplitude of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_in_10" valueReference="10009" description="State: amplitude of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_out_1" valueReference="10010" description="State: amplitude of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_out_2" valueReference="10011" description="State: amplitude of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_out_3" valueReference="10012" description="State: amplitude of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_out_4" valueReference="10013" description="State: amplitude of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_out_5" valueReference="10014" description="State: amplitude of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_out_6" valueReference="10015" description="State: amplitude of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_out_7" valueReference="10016" description="State: amplitude of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_out_8" valueReference="10017" description="State: amplitude of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_out_9" valueReference="10018" description="State: amplitude of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_out_10" valueReference="10019" description="State: amplitude of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_tw_1" valueReference="10020" description="State: amplitude of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_tw_2" valueReference="10021" description="State: amplitude of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_tw_3" valueReference="10022" description="State: amplitude of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_tw_4" valueReference="10023" description="State: amplitude of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_tw_5" valueReference="10024" description="State: amplitude of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_tw_6" valueReference="10025" description="State: amplitude of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_tw_7" valueReference="10026" description="State: amplitude of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_tw_8" valueReference="10027" description="State: amplitude of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_tw_9" valueReference="10028" description="State: amplitude of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span1.a_tw_10" valueReference="10029" description="State: amplitude of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_in_1" valueReference="10030" description="State: generalised momentum of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_in_2" valueReference="10031" description="State: generalised momentum of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_in_3" valueReference="10032" description="State: generalised momentum of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_in_4" valueReference="10033" description="State: generalised momentum of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_in_5" valueReference="10034" description="State: generalised momentum of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_in_6" valueReference="10035" description="State: generalised momentum of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_in_7" valueReference="10036" description="State: generalised momentum of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_in_8" valueReference="10037" description="State: generalised momentum of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_in_9" valueReference="10038" description="State: generalised momentum of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_in_10" valueReference="10039" description="State: generalised momentum of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_out_1" valueReference="10040" description="State: generalised momentum of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_out_2" valueReference="10041" description="State: generalised momentum of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_out_3" valueReference="10042" description="State: generalised momentum of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_out_4" valueReference="10043" description="State: generalised momentum of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_out_5" valueReference="10044" description="State: generalised momentum of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_out_6" valueReference="10045" description="State: generalised momentum of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_out_7" valueReference="10046" description="State: generalised momentum of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_out_8" valueReference="10047" description="State: generalised momentum of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_out_9" valueReference="10048" description="State: generalised momentum of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_out_10" valueReference="10049" description="State: generalised momentum of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_tw_1" valueReference="10050" description="State: generalised momentum of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_tw_2" valueReference="10051" description="State: generalised momentum of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_tw_3" valueReference="10052" description="State: generalised momentum of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_tw_4" valueReference="10053" description="State: generalised momentum of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_tw_5" valueReference="10054" description="State: generalised momentum of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_tw_6" valueReference="10055" description="State: generalised momentum of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_tw_7" valueReference="10056" description="State: generalised momentum of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_tw_8" valueReference="10057" description="State: generalised momentum of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_tw_9" valueReference="10058" description="State: generalised momentum of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span1.p_tw_10" valueReference="10059" description="State: generalised momentum of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_in_1" valueReference="10060" description="State: amplitude of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_in_2" valueReference="10061" description="State: amplitude of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_in_3" valueReference="10062" description="State: amplitude of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_in_4" valueReference="10063" description="State: amplitude of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_in_5" valueReference="10064" description="State: amplitude of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_in_6" valueReference="10065" description="State: amplitude of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_in_7" valueReference="10066" description="State: amplitude of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_in_8" valueReference="10067" description="State: amplitude of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_in_9" valueReference="10068" description="State: amplitude of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_in_10" valueReference="10069" description="State: amplitude of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_out_1" valueReference="10070" description="State: amplitude of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_out_2" valueReference="10071" description="State: amplitude of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_out_3" valueReference="10072" description="State: amplitude of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_out_4" valueReference="10073" description="State: amplitude of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_out_5" valueReference="10074" description="State: amplitude of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_out_6" valueReference="10075" description="State: amplitude of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_out_7" valueReference="10076" description="State: amplitude of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_out_8" valueReference="10077" description="State: amplitude of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_out_9" valueReference="10078" description="State: amplitude of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_out_10" valueReference="10079" description="State: amplitude of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_tw_1" valueReference="10080" description="State: amplitude of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_tw_2" valueReference="10081" description="State: amplitude of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_tw_3" valueReference="10082" description="State: amplitude of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_tw_4" valueReference="10083" description="State: amplitude of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_tw_5" valueReference="10084" description="State: amplitude of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_tw_6" valueReference="10085" description="State: amplitude of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_tw_7" valueReference="10086" description="State: amplitude of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_tw_8" valueReference="10087" description="State: amplitude of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_tw_9" valueReference="10088" description="State: amplitude of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span2.a_tw_10" valueReference="10089" description="State: amplitude of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_in_1" valueReference="10090" description="State: generalised momentum of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_in_2" valueReference="10091" description="State: generalised momentum of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_in_3" valueReference="10092" description="State: generalised momentum of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_in_4" valueReference="10093" description="State: generalised momentum of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_in_5" valueReference="10094" description="State: generalised momentum of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_in_6" valueReference="10095" description="State: generalised momentum of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_in_7" valueReference="10096" description="State: generalised momentum of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_in_8" valueReference="10097" description="State: generalised momentum of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_in_9" valueReference="10098" description="State: generalised momentum of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_in_10" valueReference="10099" description="State: generalised momentum of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_out_1" valueReference="10100" description="State: generalised momentum of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_out_2" valueReference="10101" description="State: generalised momentum of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_out_3" valueReference="10102" description="State: generalised momentum of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_out_4" valueReference="10103" description="State: generalised momentum of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_out_5" valueReference="10104" description="State: generalised momentum of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_out_6" valueReference="10105" description="State: generalised momentum of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_out_7" valueReference="10106" description="State: generalised momentum of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_out_8" valueReference="10107" description="State: generalised momentum of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_out_9" valueReference="10108" description="State: generalised momentum of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_out_10" valueReference="10109" description="State: generalised momentum of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_tw_1" valueReference="10110" description="State: generalised momentum of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_tw_2" valueReference="10111" description="State: generalised momentum of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_tw_3" valueReference="10112" description="State: generalised momentum of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_tw_4" valueReference="10113" description="State: generalised momentum of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_tw_5" valueReference="10114" description="State: generalised momentum of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_tw_6" valueReference="10115" description="State: generalised momentum of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_tw_7" valueReference="10116" description="State: generalised momentum of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_tw_8" valueReference="10117" description="State: generalised momentum of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_tw_9" valueReference="10118" description="State: generalised momentum of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span2.p_tw_10" valueReference="10119" description="State: generalised momentum of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_in_1" valueReference="10120" description="State: amplitude of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_in_2" valueReference="10121" description="State: amplitude of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_in_3" valueReference="10122" description="State: amplitude of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_in_4" valueReference="10123" description="State: amplitude of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_in_5" valueReference="10124" description="State: amplitude of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_in_6" valueReference="10125" description="State: amplitude of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_in_7" valueReference="10126" description="State: amplitude of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_in_8" valueReference="10127" description="State: amplitude of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_in_9" valueReference="10128" description="State: amplitude of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_in_10" valueReference="10129" description="State: amplitude of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_out_1" valueReference="10130" description="State: amplitude of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_out_2" valueReference="10131" description="State: amplitude of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_out_3" valueReference="10132" description="State: amplitude of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_out_4" valueReference="10133" description="State: amplitude of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_out_5" valueReference="10134" description="State: amplitude of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_out_6" valueReference="10135" description="State: amplitude of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_out_7" valueReference="10136" description="State: amplitude of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_out_8" valueReference="10137" description="State: amplitude of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_out_9" valueReference="10138" description="State: amplitude of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_out_10" valueReference="10139" description="State: amplitude of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_tw_1" valueReference="10140" description="State: amplitude of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_tw_2" valueReference="10141" description="State: amplitude of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_tw_3" valueReference="10142" description="State: amplitude of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_tw_4" valueReference="10143" description="State: amplitude of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_tw_5" valueReference="10144" description="State: amplitude of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_tw_6" valueReference="10145" description="State: amplitude of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_tw_7" valueReference="10146" description="State: amplitude of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_tw_8" valueReference="10147" description="State: amplitude of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_tw_9" valueReference="10148" description="State: amplitude of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span3.a_tw_10" valueReference="10149" description="State: amplitude of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_in_1" valueReference="10150" description="State: generalised momentum of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_in_2" valueReference="10151" description="State: generalised momentum of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_in_3" valueReference="10152" description="State: generalised momentum of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_in_4" valueReference="10153" description="State: generalised momentum of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_in_5" valueReference="10154" description="State: generalised momentum of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_in_6" valueReference="10155" description="State: generalised momentum of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_in_7" valueReference="10156" description="State: generalised momentum of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_in_8" valueReference="10157" description="State: generalised momentum of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_in_9" valueReference="10158" description="State: generalised momentum of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_in_10" valueReference="10159" description="State: generalised momentum of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_out_1" valueReference="10160" description="State: generalised momentum of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_out_2" valueReference="10161" description="State: generalised momentum of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_out_3" valueReference="10162" description="State: generalised momentum of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_out_4" valueReference="10163" description="State: generalised momentum of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_out_5" valueReference="10164" description="State: generalised momentum of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_out_6" valueReference="10165" description="State: generalised momentum of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_out_7" valueReference="10166" description="State: generalised momentum of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_out_8" valueReference="10167" description="State: generalised momentum of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_out_9" valueReference="10168" description="State: generalised momentum of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_out_10" valueReference="10169" description="State: generalised momentum of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_tw_1" valueReference="10170" description="State: generalised momentum of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_tw_2" valueReference="10171" description="State: generalised momentum of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_tw_3" valueReference="10172" description="State: generalised momentum of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_tw_4" valueReference="10173" description="State: generalised momentum of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_tw_5" valueReference="10174" description="State: generalised momentum of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_tw_6" valueReference="10175" description="State: generalised momentum of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_tw_7" valueReference="10176" description="State: generalised momentum of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_tw_8" valueReference="10177" description="State: generalised momentum of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_tw_9" valueReference="10178" description="State: generalised momentum of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span3.p_tw_10" valueReference="10179" description="State: generalised momentum of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_in_1" valueReference="10180" description="State: amplitude of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_in_2" valueReference="10181" description="State: amplitude of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_in_3" valueReference="10182" description="State: amplitude of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_in_4" valueReference="10183" description="State: amplitude of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_in_5" valueReference="10184" description="State: amplitude of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_in_6" valueReference="10185" description="State: amplitude of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_in_7" valueReference="10186" description="State: amplitude of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_in_8" valueReference="10187" description="State: amplitude of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_in_9" valueReference="10188" description="State: amplitude of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_in_10" valueReference="10189" description="State: amplitude of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_out_1" valueReference="10190" description="State: amplitude of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_out_2" valueReference="10191" description="State: amplitude of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_out_3" valueReference="10192" description="State: amplitude of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_out_4" valueReference="10193" description="State: amplitude of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_out_5" valueReference="10194" description="State: amplitude of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_out_6" valueReference="10195" description="State: amplitude of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_out_7" valueReference="10196" description="State: amplitude of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_out_8" valueReference="10197" description="State: amplitude of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_out_9" valueReference="10198" description="State: amplitude of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_out_10" valueReference="10199" description="State: amplitude of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_tw_1" valueReference="10200" description="State: amplitude of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_tw_2" valueReference="10201" description="State: amplitude of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_tw_3" valueReference="10202" description="State: amplitude of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_tw_4" valueReference="10203" description="State: amplitude of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_tw_5" valueReference="10204" description="State: amplitude of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_tw_6" valueReference="10205" description="State: amplitude of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_tw_7" valueReference="10206" description="State: amplitude of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_tw_8" valueReference="10207" description="State: amplitude of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_tw_9" valueReference="10208" description="State: amplitude of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span4.a_tw_10" valueReference="10209" description="State: amplitude of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_in_1" valueReference="10210" description="State: generalised momentum of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_in_2" valueReference="10211" description="State: generalised momentum of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_in_3" valueReference="10212" description="State: generalised momentum of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_in_4" valueReference="10213" description="State: generalised momentum of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_in_5" valueReference="10214" description="State: generalised momentum of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_in_6" valueReference="10215" description="State: generalised momentum of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_in_7" valueReference="10216" description="State: generalised momentum of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_in_8" valueReference="10217" description="State: generalised momentum of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_in_9" valueReference="10218" description="State: generalised momentum of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_in_10" valueReference="10219" description="State: generalised momentum of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_out_1" valueReference="10220" description="State: generalised momentum of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_out_2" valueReference="10221" description="State: generalised momentum of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_out_3" valueReference="10222" description="State: generalised momentum of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_out_4" valueReference="10223" description="State: generalised momentum of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_out_5" valueReference="10224" description="State: generalised momentum of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_out_6" valueReference="10225" description="State: generalised momentum of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_out_7" valueReference="10226" description="State: generalised momentum of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_out_8" valueReference="10227" description="State: generalised momentum of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_out_9" valueReference="10228" description="State: generalised momentum of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_out_10" valueReference="10229" description="State: generalised momentum of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_tw_1" valueReference="10230" description="State: generalised momentum of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_tw_2" valueReference="10231" description="State: generalised momentum of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_tw_3" valueReference="10232" description="State: generalised momentum of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_tw_4" valueReference="10233" description="State: generalised momentum of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_tw_5" valueReference="10234" description="State: generalised momentum of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_tw_6" valueReference="10235" description="State: generalised momentum of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_tw_7" valueReference="10236" description="State: generalised momentum of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_tw_8" valueReference="10237" description="State: generalised momentum of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_tw_9" valueReference="10238" description="State: generalised momentum of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span4.p_tw_10" valueReference="10239" description="State: generalised momentum of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_in_1" valueReference="10240" description="State: amplitude of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_in_2" valueReference="10241" description="State: amplitude of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_in_3" valueReference="10242" description="State: amplitude of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_in_4" valueReference="10243" description="State: amplitude of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_in_5" valueReference="10244" description="State: amplitude of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_in_6" valueReference="10245" description="State: amplitude of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_in_7" valueReference="10246" description="State: amplitude of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_in_8" valueReference="10247" description="State: amplitude of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_in_9" valueReference="10248" description="State: amplitude of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_in_10" valueReference="10249" description="State: amplitude of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_out_1" valueReference="10250" description="State: amplitude of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_out_2" valueReference="10251" description="State: amplitude of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_out_3" valueReference="10252" description="State: amplitude of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_out_4" valueReference="10253" description="State: amplitude of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_out_5" valueReference="10254" description="State: amplitude of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_out_6" valueReference="10255" description="State: amplitude of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_out_7" valueReference="10256" description="State: amplitude of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_out_8" valueReference="10257" description="State: amplitude of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_out_9" valueReference="10258" description="State: amplitude of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_out_10" valueReference="10259" description="State: amplitude of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_tw_1" valueReference="10260" description="State: amplitude of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_tw_2" valueReference="10261" description="State: amplitude of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_tw_3" valueReference="10262" description="State: amplitude of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_tw_4" valueReference="10263" description="State: amplitude of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_tw_5" valueReference="10264" description="State: amplitude of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_tw_6" valueReference="10265" description="State: amplitude of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_tw_7" valueReference="10266" description="State: amplitude of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_tw_8" valueReference="10267" description="State: amplitude of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_tw_9" valueReference="10268" description="State: amplitude of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span5.a_tw_10" valueReference="10269" description="State: amplitude of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_in_1" valueReference="10270" description="State: generalised momentum of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_in_2" valueReference="10271" description="State: generalised momentum of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_in_3" valueReference="10272" description="State: generalised momentum of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_in_4" valueReference="10273" description="State: generalised momentum of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_in_5" valueReference="10274" description="State: generalised momentum of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_in_6" valueReference="10275" description="State: generalised momentum of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_in_7" valueReference="10276" description="State: generalised momentum of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_in_8" valueReference="10277" description="State: generalised momentum of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_in_9" valueReference="10278" description="State: generalised momentum of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_in_10" valueReference="10279" description="State: generalised momentum of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_out_1" valueReference="10280" description="State: generalised momentum of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_out_2" valueReference="10281" description="State: generalised momentum of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_out_3" valueReference="10282" description="State: generalised momentum of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_out_4" valueReference="10283" description="State: generalised momentum of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_out_5" valueReference="10284" description="State: generalised momentum of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_out_6" valueReference="10285" description="State: generalised momentum of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_out_7" valueReference="10286" description="State: generalised momentum of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_out_8" valueReference="10287" description="State: generalised momentum of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_out_9" valueReference="10288" description="State: generalised momentum of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_out_10" valueReference="10289" description="State: generalised momentum of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_tw_1" valueReference="10290" description="State: generalised momentum of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_tw_2" valueReference="10291" description="State: generalised momentum of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_tw_3" valueReference="10292" description="State: generalised momentum of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_tw_4" valueReference="10293" description="State: generalised momentum of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_tw_5" valueReference="10294" description="State: generalised momentum of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_tw_6" valueReference="10295" description="State: generalised momentum of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_tw_7" valueReference="10296" description="State: generalised momentum of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_tw_8" valueReference="10297" description="State: generalised momentum of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_tw_9" valueReference="10298" description="State: generalised momentum of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span5.p_tw_10" valueReference="10299" description="State: generalised momentum of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_in_1" valueReference="10300" description="State: amplitude of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_in_2" valueReference="10301" description="State: amplitude of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_in_3" valueReference="10302" description="State: amplitude of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_in_4" valueReference="10303" description="State: amplitude of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_in_5" valueReference="10304" description="State: amplitude of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_in_6" valueReference="10305" description="State: amplitude of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_in_7" valueReference="10306" description="State: amplitude of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_in_8" valueReference="10307" description="State: amplitude of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_in_9" valueReference="10308" description="State: amplitude of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_in_10" valueReference="10309" description="State: amplitude of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_out_1" valueReference="10310" description="State: amplitude of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_out_2" valueReference="10311" description="State: amplitude of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_out_3" valueReference="10312" description="State: amplitude of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_out_4" valueReference="10313" description="State: amplitude of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_out_5" valueReference="10314" description="State: amplitude of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_out_6" valueReference="10315" description="State: amplitude of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_out_7" valueReference="10316" description="State: amplitude of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_out_8" valueReference="10317" description="State: amplitude of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_out_9" valueReference="10318" description="State: amplitude of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_out_10" valueReference="10319" description="State: amplitude of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_tw_1" valueReference="10320" description="State: amplitude of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_tw_2" valueReference="10321" description="State: amplitude of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_tw_3" valueReference="10322" description="State: amplitude of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_tw_4" valueReference="10323" description="State: amplitude of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_tw_5" valueReference="10324" description="State: amplitude of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_tw_6" valueReference="10325" description="State: amplitude of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_tw_7" valueReference="10326" description="State: amplitude of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_tw_8" valueReference="10327" description="State: amplitude of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_tw_9" valueReference="10328" description="State: amplitude of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span6.a_tw_10" valueReference="10329" description="State: amplitude of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_in_1" valueReference="10330" description="State: generalised momentum of in-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_in_2" valueReference="10331" description="State: generalised momentum of in-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_in_3" valueReference="10332" description="State: generalised momentum of in-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_in_4" valueReference="10333" description="State: generalised momentum of in-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_in_5" valueReference="10334" description="State: generalised momentum of in-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_in_6" valueReference="10335" description="State: generalised momentum of in-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_in_7" valueReference="10336" description="State: generalised momentum of in-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_in_8" valueReference="10337" description="State: generalised momentum of in-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_in_9" valueReference="10338" description="State: generalised momentum of in-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_in_10" valueReference="10339" description="State: generalised momentum of in-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_out_1" valueReference="10340" description="State: generalised momentum of out-of-plane mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_out_2" valueReference="10341" description="State: generalised momentum of out-of-plane mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_out_3" valueReference="10342" description="State: generalised momentum of out-of-plane mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_out_4" valueReference="10343" description="State: generalised momentum of out-of-plane mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_out_5" valueReference="10344" description="State: generalised momentum of out-of-plane mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_out_6" valueReference="10345" description="State: generalised momentum of out-of-plane mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_out_7" valueReference="10346" description="State: generalised momentum of out-of-plane mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_out_8" valueReference="10347" description="State: generalised momentum of out-of-plane mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_out_9" valueReference="10348" description="State: generalised momentum of out-of-plane mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_out_10" valueReference="10349" description="State: generalised momentum of out-of-plane mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_tw_1" valueReference="10350" description="State: generalised momentum of twist mode 1 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_tw_2" valueReference="10351" description="State: generalised momentum of twist mode 2 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_tw_3" valueReference="10352" description="State: generalised momentum of twist mode 3 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_tw_4" valueReference="10353" description="State: generalised momentum of twist mode 4 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_tw_5" valueReference="10354" description="State: generalised momentum of twist mode 5 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_tw_6" valueReference="10355" description="State: generalised momentum of twist mode 6 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_tw_7" valueReference="10356" description="State: generalised momentum of twist mode 7 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_tw_8" valueReference="10357" description="State: generalised momentum of twist mode 8 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_tw_9" valueReference="10358" description="State: generalised momentum of twist mode 9 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="span6.p_tw_10" valueReference="10359" description="State: generalised momentum of twist mode 10 (0 and constant when not modelled)" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m.s"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_in_1)" valueReference="11000" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="514"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_in_2)" valueReference="11001" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="515"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_in_3)" valueReference="11002" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="516"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_in_4)" valueReference="11003" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="517"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_in_5)" valueReference="11004" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="518"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_in_6)" valueReference="11005" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="519"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_in_7)" valueReference="11006" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="520"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_in_8)" valueReference="11007" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="521"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_in_9)" valueReference="11008" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="522"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_in_10)" valueReference="11009" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="523"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_out_1)" valueReference="11010" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="524"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_out_2)" valueReference="11011" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="525"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_out_3)" valueReference="11012" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="526"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_out_4)" valueReference="11013" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="527"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_out_5)" valueReference="11014" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="528"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_out_6)" valueReference="11015" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="529"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_out_7)" valueReference="11016" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="530"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_out_8)" valueReference="11017" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="531"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_out_9)" valueReference="11018" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="532"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_out_10)" valueReference="11019" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="533"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_tw_1)" valueReference="11020" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="534"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_tw_2)" valueReference="11021" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="535"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_tw_3)" valueReference="11022" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="536"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_tw_4)" valueReference="11023" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="537"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_tw_5)" valueReference="11024" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="538"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_tw_6)" valueReference="11025" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="539"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_tw_7)" valueReference="11026" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="540"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_tw_8)" valueReference="11027" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="541"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_tw_9)" valueReference="11028" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="542"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.a_tw_10)" valueReference="11029" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="543"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_in_1)" valueReference="11030" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="544"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_in_2)" valueReference="11031" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="545"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_in_3)" valueReference="11032" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="546"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_in_4)" valueReference="11033" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="547"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_in_5)" valueReference="11034" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="548"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_in_6)" valueReference="11035" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="549"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_in_7)" valueReference="11036" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="550"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_in_8)" valueReference="11037" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="551"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_in_9)" valueReference="11038" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="552"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_in_10)" valueReference="11039" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="553"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_out_1)" valueReference="11040" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="554"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_out_2)" valueReference="11041" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="555"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_out_3)" valueReference="11042" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="556"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_out_4)" valueReference="11043" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="557"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_out_5)" valueReference="11044" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="558"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_out_6)" valueReference="11045" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="559"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_out_7)" valueReference="11046" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="560"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_out_8)" valueReference="11047" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="561"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_out_9)" valueReference="11048" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="562"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_out_10)" valueReference="11049" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="563"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_tw_1)" valueReference="11050" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="564"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_tw_2)" valueReference="11051" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="565"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_tw_3)" valueReference="11052" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="566"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_tw_4)" valueReference="11053" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="567"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_tw_5)" valueReference="11054" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="568"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_tw_6)" valueReference="11055" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="569"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_tw_7)" valueReference="11056" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="570"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_tw_8)" valueReference="11057" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="571"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_tw_9)" valueReference="11058" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="572"/>
    </ScalarVariable>
    <ScalarVariable name="der(span1.p_tw_10)" valueReference="11059" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="573"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_in_1)" valueReference="11060" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="574"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_in_2)" valueReference="11061" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="575"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_in_3)" valueReference="11062" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="576"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_in_4)" valueReference="11063" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="577"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_in_5)" valueReference="11064" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="578"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_in_6)" valueReference="11065" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="579"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_in_7)" valueReference="11066" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="580"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_in_8)" valueReference="11067" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="581"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_in_9)" valueReference="11068" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="582"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_in_10)" valueReference="11069" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="583"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_out_1)" valueReference="11070" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="584"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_out_2)" valueReference="11071" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="585"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_out_3)" valueReference="11072" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="586"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_out_4)" valueReference="11073" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="587"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_out_5)" valueReference="11074" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="588"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_out_6)" valueReference="11075" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="589"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_out_7)" valueReference="11076" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="590"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_out_8)" valueReference="11077" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="591"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_out_9)" valueReference="11078" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="592"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_out_10)" valueReference="11079" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="593"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_tw_1)" valueReference="11080" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="594"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_tw_2)" valueReference="11081" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="595"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_tw_3)" valueReference="11082" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="596"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_tw_4)" valueReference="11083" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="597"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_tw_5)" valueReference="11084" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="598"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_tw_6)" valueReference="11085" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="599"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_tw_7)" valueReference="11086" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="600"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_tw_8)" valueReference="11087" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="601"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_tw_9)" valueReference="11088" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="602"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.a_tw_10)" valueReference="11089" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="603"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_in_1)" valueReference="11090" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="604"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_in_2)" valueReference="11091" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="605"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_in_3)" valueReference="11092" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="606"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_in_4)" valueReference="11093" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="607"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_in_5)" valueReference="11094" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="608"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_in_6)" valueReference="11095" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="609"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_in_7)" valueReference="11096" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="610"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_in_8)" valueReference="11097" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="611"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_in_9)" valueReference="11098" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="612"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_in_10)" valueReference="11099" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="613"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_out_1)" valueReference="11100" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="614"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_out_2)" valueReference="11101" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="615"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_out_3)" valueReference="11102" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="616"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_out_4)" valueReference="11103" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="617"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_out_5)" valueReference="11104" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="618"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_out_6)" valueReference="11105" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="619"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_out_7)" valueReference="11106" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="620"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_out_8)" valueReference="11107" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="621"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_out_9)" valueReference="11108" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="622"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_out_10)" valueReference="11109" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="623"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_tw_1)" valueReference="11110" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="624"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_tw_2)" valueReference="11111" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="625"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_tw_3)" valueReference="11112" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="626"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_tw_4)" valueReference="11113" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="627"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_tw_5)" valueReference="11114" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="628"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_tw_6)" valueReference="11115" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="629"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_tw_7)" valueReference="11116" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="630"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_tw_8)" valueReference="11117" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="631"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_tw_9)" valueReference="11118" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="632"/>
    </ScalarVariable>
    <ScalarVariable name="der(span2.p_tw_10)" valueReference="11119" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="633"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_in_1)" valueReference="11120" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="634"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_in_2)" valueReference="11121" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="635"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_in_3)" valueReference="11122" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="636"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_in_4)" valueReference="11123" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="637"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_in_5)" valueReference="11124" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="638"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_in_6)" valueReference="11125" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="639"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_in_7)" valueReference="11126" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="640"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_in_8)" valueReference="11127" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="641"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_in_9)" valueReference="11128" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="642"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_in_10)" valueReference="11129" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="643"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_out_1)" valueReference="11130" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="644"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_out_2)" valueReference="11131" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="645"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_out_3)" valueReference="11132" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="646"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_out_4)" valueReference="11133" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="647"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_out_5)" valueReference="11134" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="648"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_out_6)" valueReference="11135" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="649"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_out_7)" valueReference="11136" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="650"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_out_8)" valueReference="11137" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="651"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_out_9)" valueReference="11138" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="652"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_out_10)" valueReference="11139" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="653"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_tw_1)" valueReference="11140" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="654"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_tw_2)" valueReference="11141" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="655"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_tw_3)" valueReference="11142" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="656"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_tw_4)" valueReference="11143" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="657"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_tw_5)" valueReference="11144" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="658"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_tw_6)" valueReference="11145" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="659"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_tw_7)" valueReference="11146" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="660"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_tw_8)" valueReference="11147" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="661"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_tw_9)" valueReference="11148" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="662"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.a_tw_10)" valueReference="11149" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="663"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_in_1)" valueReference="11150" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="664"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_in_2)" valueReference="11151" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="665"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_in_3)" valueReference="11152" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="666"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_in_4)" valueReference="11153" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="667"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_in_5)" valueReference="11154" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="668"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_in_6)" valueReference="11155" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="669"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_in_7)" valueReference="11156" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="670"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_in_8)" valueReference="11157" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="671"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_in_9)" valueReference="11158" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="672"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_in_10)" valueReference="11159" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="673"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_out_1)" valueReference="11160" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="674"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_out_2)" valueReference="11161" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="675"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_out_3)" valueReference="11162" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="676"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_out_4)" valueReference="11163" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="677"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_out_5)" valueReference="11164" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="678"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_out_6)" valueReference="11165" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="679"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_out_7)" valueReference="11166" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="680"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_out_8)" valueReference="11167" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="681"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_out_9)" valueReference="11168" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="682"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_out_10)" valueReference="11169" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="683"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_tw_1)" valueReference="11170" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="684"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_tw_2)" valueReference="11171" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="685"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_tw_3)" valueReference="11172" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="686"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_tw_4)" valueReference="11173" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="687"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_tw_5)" valueReference="11174" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="688"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_tw_6)" valueReference="11175" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="689"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_tw_7)" valueReference="11176" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="690"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_tw_8)" valueReference="11177" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="691"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_tw_9)" valueReference="11178" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="692"/>
    </ScalarVariable>
    <ScalarVariable name="der(span3.p_tw_10)" valueReference="11179" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="693"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_in_1)" valueReference="11180" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="694"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_in_2)" valueReference="11181" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="695"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_in_3)" valueReference="11182" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="696"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_in_4)" valueReference="11183" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="697"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_in_5)" valueReference="11184" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="698"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_in_6)" valueReference="11185" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="699"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_in_7)" valueReference="11186" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="700"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_in_8)" valueReference="11187" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="701"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_in_9)" valueReference="11188" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="702"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_in_10)" valueReference="11189" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="703"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_out_1)" valueReference="11190" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="704"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_out_2)" valueReference="11191" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="705"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_out_3)" valueReference="11192" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="706"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_out_4)" valueReference="11193" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="707"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_out_5)" valueReference="11194" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="708"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_out_6)" valueReference="11195" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="709"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_out_7)" valueReference="11196" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="710"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_out_8)" valueReference="11197" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="711"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_out_9)" valueReference="11198" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="712"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_out_10)" valueReference="11199" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="713"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_tw_1)" valueReference="11200" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="714"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_tw_2)" valueReference="11201" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="715"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_tw_3)" valueReference="11202" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="716"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_tw_4)" valueReference="11203" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="717"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_tw_5)" valueReference="11204" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="718"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_tw_6)" valueReference="11205" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="719"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_tw_7)" valueReference="11206" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="720"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_tw_8)" valueReference="11207" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="721"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_tw_9)" valueReference="11208" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="722"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.a_tw_10)" valueReference="11209" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="723"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_in_1)" valueReference="11210" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="724"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_in_2)" valueReference="11211" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="725"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_in_3)" valueReference="11212" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="726"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_in_4)" valueReference="11213" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="727"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_in_5)" valueReference="11214" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="728"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_in_6)" valueReference="11215" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="729"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_in_7)" valueReference="11216" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="730"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_in_8)" valueReference="11217" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="731"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_in_9)" valueReference="11218" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="732"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_in_10)" valueReference="11219" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="733"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_out_1)" valueReference="11220" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="734"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_out_2)" valueReference="11221" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="735"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_out_3)" valueReference="11222" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="736"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_out_4)" valueReference="11223" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="737"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_out_5)" valueReference="11224" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="738"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_out_6)" valueReference="11225" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="739"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_out_7)" valueReference="11226" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="740"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_out_8)" valueReference="11227" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="741"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_out_9)" valueReference="11228" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="742"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_out_10)" valueReference="11229" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="743"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_tw_1)" valueReference="11230" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="744"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_tw_2)" valueReference="11231" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="745"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_tw_3)" valueReference="11232" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="746"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_tw_4)" valueReference="11233" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="747"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_tw_5)" valueReference="11234" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="748"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_tw_6)" valueReference="11235" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="749"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_tw_7)" valueReference="11236" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="750"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_tw_8)" valueReference="11237" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="751"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_tw_9)" valueReference="11238" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="752"/>
    </ScalarVariable>
    <ScalarVariable name="der(span4.p_tw_10)" valueReference="11239" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="753"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_in_1)" valueReference="11240" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="754"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_in_2)" valueReference="11241" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="755"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_in_3)" valueReference="11242" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="756"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_in_4)" valueReference="11243" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="757"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_in_5)" valueReference="11244" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="758"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_in_6)" valueReference="11245" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="759"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_in_7)" valueReference="11246" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="760"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_in_8)" valueReference="11247" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="761"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_in_9)" valueReference="11248" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="762"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_in_10)" valueReference="11249" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="763"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_out_1)" valueReference="11250" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="764"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_out_2)" valueReference="11251" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="765"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_out_3)" valueReference="11252" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="766"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_out_4)" valueReference="11253" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="767"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_out_5)" valueReference="11254" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="768"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_out_6)" valueReference="11255" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="769"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_out_7)" valueReference="11256" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="770"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_out_8)" valueReference="11257" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="771"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_out_9)" valueReference="11258" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="772"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_out_10)" valueReference="11259" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="773"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_tw_1)" valueReference="11260" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="774"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_tw_2)" valueReference="11261" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="775"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_tw_3)" valueReference="11262" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="776"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_tw_4)" valueReference="11263" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="777"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_tw_5)" valueReference="11264" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="778"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_tw_6)" valueReference="11265" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="779"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_tw_7)" valueReference="11266" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="780"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_tw_8)" valueReference="11267" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="781"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_tw_9)" valueReference="11268" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="782"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.a_tw_10)" valueReference="11269" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="783"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_in_1)" valueReference="11270" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="784"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_in_2)" valueReference="11271" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="785"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_in_3)" valueReference="11272" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="786"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_in_4)" valueReference="11273" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="787"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_in_5)" valueReference="11274" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="788"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_in_6)" valueReference="11275" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="789"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_in_7)" valueReference="11276" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="790"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_in_8)" valueReference="11277" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="791"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_in_9)" valueReference="11278" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="792"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_in_10)" valueReference="11279" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="793"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_out_1)" valueReference="11280" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="794"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_out_2)" valueReference="11281" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="795"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_out_3)" valueReference="11282" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="796"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_out_4)" valueReference="11283" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="797"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_out_5)" valueReference="11284" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="798"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_out_6)" valueReference="11285" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="799"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_out_7)" valueReference="11286" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="800"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_out_8)" valueReference="11287" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="801"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_out_9)" valueReference="11288" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="802"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_out_10)" valueReference="11289" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="803"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_tw_1)" valueReference="11290" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="804"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_tw_2)" valueReference="11291" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="805"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_tw_3)" valueReference="11292" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="806"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_tw_4)" valueReference="11293" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="807"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_tw_5)" valueReference="11294" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="808"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_tw_6)" valueReference="11295" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="809"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_tw_7)" valueReference="11296" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="810"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_tw_8)" valueReference="11297" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="811"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_tw_9)" valueReference="11298" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="812"/>
    </ScalarVariable>
    <ScalarVariable name="der(span5.p_tw_10)" valueReference="11299" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="813"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_in_1)" valueReference="11300" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="814"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_in_2)" valueReference="11301" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="815"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_in_3)" valueReference="11302" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="816"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_in_4)" valueReference="11303" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="817"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_in_5)" valueReference="11304" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="818"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_in_6)" valueReference="11305" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="819"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_in_7)" valueReference="11306" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="820"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_in_8)" valueReference="11307" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="821"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_in_9)" valueReference="11308" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="822"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_in_10)" valueReference="11309" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="823"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_out_1)" valueReference="11310" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="824"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_out_2)" valueReference="11311" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="825"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_out_3)" valueReference="11312" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="826"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_out_4)" valueReference="11313" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="827"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_out_5)" valueReference="11314" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="828"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_out_6)" valueReference="11315" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="829"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_out_7)" valueReference="11316" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="830"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_out_8)" valueReference="11317" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="831"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_out_9)" valueReference="11318" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="832"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_out_10)" valueReference="11319" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="833"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_tw_1)" valueReference="11320" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="834"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_tw_2)" valueReference="11321" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="835"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_tw_3)" valueReference="11322" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="836"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_tw_4)" valueReference="11323" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="837"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_tw_5)" valueReference="11324" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="838"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_tw_6)" valueReference="11325" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="839"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_tw_7)" valueReference="11326" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="840"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_tw_8)" valueReference="11327" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="841"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_tw_9)" valueReference="11328" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="842"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.a_tw_10)" valueReference="11329" description="d(a)/dt = (M^-1 (p - B v_qs))_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="843"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_in_1)" valueReference="11330" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="844"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_in_2)" valueReference="11331" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="845"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_in_3)" valueReference="11332" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="846"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_in_4)" valueReference="11333" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="847"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_in_5)" valueReference="11334" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="848"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_in_6)" valueReference="11335" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="849"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_in_7)" valueReference="11336" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="850"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_in_8)" valueReference="11337" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="851"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_in_9)" valueReference="11338" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="852"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_in_10)" valueReference="11339" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="853"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_out_1)" valueReference="11340" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="854"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_out_2)" valueReference="11341" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="855"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_out_3)" valueReference="11342" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="856"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_out_4)" valueReference="11343" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="857"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_out_5)" valueReference="11344" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="858"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_out_6)" valueReference="11345" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="859"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_out_7)" valueReference="11346" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="860"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_out_8)" valueReference="11347" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="861"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_out_9)" valueReference="11348" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="862"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_out_10)" valueReference="11349" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N" derivative="863"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_tw_1)" valueReference="11350" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="864"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_tw_2)" valueReference="11351" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="865"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_tw_3)" valueReference="11352" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="866"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_tw_4)" valueReference="11353" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="867"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_tw_5)" valueReference="11354" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="868"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_tw_6)" valueReference="11355" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="869"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_tw_7)" valueReference="11356" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="870"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_tw_8)" valueReference="11357" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="871"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_tw_9)" valueReference="11358" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="872"/>
    </ScalarVariable>
    <ScalarVariable name="der(span6.p_tw_10)" valueReference="11359" description="d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k" causality="local" variability="continuous" initial="calculated">
      <Real unit="N.m" derivative="873"/>
    </ScalarVariable>
    <ScalarVariable name="support0.phi_x" valueReference="6000" description="Swing of the insulator string along the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support0.phi_y" valueReference="6001" description="Swing of the insulator string across the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support0.omega_x" valueReference="6002" description="Rate of phi_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support0.omega_y" valueReference="6003" description="Rate of phi_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support0.x" valueReference="6004" description="Displacement of the tower top (a string&apos;s crossarm hinge) along X, along the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support0.y" valueReference="6005" description="Displacement of the tower top along Y, across the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support0.z" valueReference="6006" description="Displacement of the tower top along Z, up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support0.vx" valueReference="6007" description="Velocity of the tower top along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support0.vy" valueReference="6008" description="Velocity of the tower top along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support0.vz" valueReference="6009" description="Velocity of the tower top along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support1.phi_x" valueReference="6010" description="Swing of the insulator string along the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support1.phi_y" valueReference="6011" description="Swing of the insulator string across the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support1.omega_x" valueReference="6012" description="Rate of phi_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support1.omega_y" valueReference="6013" description="Rate of phi_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support1.x" valueReference="6014" description="Displacement of the tower top (a string&apos;s crossarm hinge) along X, along the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support1.y" valueReference="6015" description="Displacement of the tower top along Y, across the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support1.z" valueReference="6016" description="Displacement of the tower top along Z, up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support1.vx" valueReference="6017" description="Velocity of the tower top along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support1.vy" valueReference="6018" description="Velocity of the tower top along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support1.vz" valueReference="6019" description="Velocity of the tower top along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support2.phi_x" valueReference="6020" description="Swing of the insulator string along the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support2.phi_y" valueReference="6021" description="Swing of the insulator string across the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support2.omega_x" valueReference="6022" description="Rate of phi_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support2.omega_y" valueReference="6023" description="Rate of phi_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support2.x" valueReference="6024" description="Displacement of the tower top (a string&apos;s crossarm hinge) along X, along the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support2.y" valueReference="6025" description="Displacement of the tower top along Y, across the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support2.z" valueReference="6026" description="Displacement of the tower top along Z, up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support2.vx" valueReference="6027" description="Velocity of the tower top along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support2.vy" valueReference="6028" description="Velocity of the tower top along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support2.vz" valueReference="6029" description="Velocity of the tower top along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support3.phi_x" valueReference="6030" description="Swing of the insulator string along the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support3.phi_y" valueReference="6031" description="Swing of the insulator string across the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support3.omega_x" valueReference="6032" description="Rate of phi_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support3.omega_y" valueReference="6033" description="Rate of phi_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support3.x" valueReference="6034" description="Displacement of the tower top (a string&apos;s crossarm hinge) along X, along the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support3.y" valueReference="6035" description="Displacement of the tower top along Y, across the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support3.z" valueReference="6036" description="Displacement of the tower top along Z, up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support3.vx" valueReference="6037" description="Velocity of the tower top along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support3.vy" valueReference="6038" description="Velocity of the tower top along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support3.vz" valueReference="6039" description="Velocity of the tower top along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support4.phi_x" valueReference="6040" description="Swing of the insulator string along the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support4.phi_y" valueReference="6041" description="Swing of the insulator string across the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support4.omega_x" valueReference="6042" description="Rate of phi_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support4.omega_y" valueReference="6043" description="Rate of phi_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support4.x" valueReference="6044" description="Displacement of the tower top (a string&apos;s crossarm hinge) along X, along the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support4.y" valueReference="6045" description="Displacement of the tower top along Y, across the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support4.z" valueReference="6046" description="Displacement of the tower top along Z, up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support4.vx" valueReference="6047" description="Velocity of the tower top along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support4.vy" valueReference="6048" description="Velocity of the tower top along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support4.vz" valueReference="6049" description="Velocity of the tower top along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support5.phi_x" valueReference="6050" description="Swing of the insulator string along the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support5.phi_y" valueReference="6051" description="Swing of the insulator string across the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support5.omega_x" valueReference="6052" description="Rate of phi_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support5.omega_y" valueReference="6053" description="Rate of phi_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support5.x" valueReference="6054" description="Displacement of the tower top (a string&apos;s crossarm hinge) along X, along the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support5.y" valueReference="6055" description="Displacement of the tower top along Y, across the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support5.z" valueReference="6056" description="Displacement of the tower top along Z, up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support5.vx" valueReference="6057" description="Velocity of the tower top along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support5.vy" valueReference="6058" description="Velocity of the tower top along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support5.vz" valueReference="6059" description="Velocity of the tower top along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support6.phi_x" valueReference="6060" description="Swing of the insulator string along the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support6.phi_y" valueReference="6061" description="Swing of the insulator string across the line (0 at a dead end)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="support6.omega_x" valueReference="6062" description="Rate of phi_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support6.omega_y" valueReference="6063" description="Rate of phi_y" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="support6.x" valueReference="6064" description="Displacement of the tower top (a string&apos;s crossarm hinge) along X, along the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support6.y" valueReference="6065" description="Displacement of the tower top along Y, across the line" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support6.z" valueReference="6066" description="Displacement of the tower top along Z, up" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="support6.vx" valueReference="6067" description="Velocity of the tower top along X" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support6.vy" valueReference="6068" description="Velocity of the tower top along Y" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="support6.vz" valueReference="6069" description="Velocity of the tower top along Z" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="der(support0.phi_x)" valueReference="6100" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1234"/>
    </ScalarVariable>
    <ScalarVariable name="der(support0.phi_y)" valueReference="6101" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1235"/>
    </ScalarVariable>
    <ScalarVariable name="der(support0.omega_x)" valueReference="6102" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1236"/>
    </ScalarVariable>
    <ScalarVariable name="der(support0.omega_y)" valueReference="6103" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1237"/>
    </ScalarVariable>
    <ScalarVariable name="der(support0.x)" valueReference="6104" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1238"/>
    </ScalarVariable>
    <ScalarVariable name="der(support0.y)" valueReference="6105" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1239"/>
    </ScalarVariable>
    <ScalarVariable name="der(support0.z)" valueReference="6106" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1240"/>
    </ScalarVariable>
    <ScalarVariable name="der(support0.vx)" valueReference="6107" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1241"/>
    </ScalarVariable>
    <ScalarVariable name="der(support0.vy)" valueReference="6108" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1242"/>
    </ScalarVariable>
    <ScalarVariable name="der(support0.vz)" valueReference="6109" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1243"/>
    </ScalarVariable>
    <ScalarVariable name="der(support1.phi_x)" valueReference="6110" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1244"/>
    </ScalarVariable>
    <ScalarVariable name="der(support1.phi_y)" valueReference="6111" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1245"/>
    </ScalarVariable>
    <ScalarVariable name="der(support1.omega_x)" valueReference="6112" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1246"/>
    </ScalarVariable>
    <ScalarVariable name="der(support1.omega_y)" valueReference="6113" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1247"/>
    </ScalarVariable>
    <ScalarVariable name="der(support1.x)" valueReference="6114" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1248"/>
    </ScalarVariable>
    <ScalarVariable name="der(support1.y)" valueReference="6115" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1249"/>
    </ScalarVariable>
    <ScalarVariable name="der(support1.z)" valueReference="6116" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1250"/>
    </ScalarVariable>
    <ScalarVariable name="der(support1.vx)" valueReference="6117" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1251"/>
    </ScalarVariable>
    <ScalarVariable name="der(support1.vy)" valueReference="6118" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1252"/>
    </ScalarVariable>
    <ScalarVariable name="der(support1.vz)" valueReference="6119" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1253"/>
    </ScalarVariable>
    <ScalarVariable name="der(support2.phi_x)" valueReference="6120" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1254"/>
    </ScalarVariable>
    <ScalarVariable name="der(support2.phi_y)" valueReference="6121" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1255"/>
    </ScalarVariable>
    <ScalarVariable name="der(support2.omega_x)" valueReference="6122" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1256"/>
    </ScalarVariable>
    <ScalarVariable name="der(support2.omega_y)" valueReference="6123" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1257"/>
    </ScalarVariable>
    <ScalarVariable name="der(support2.x)" valueReference="6124" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1258"/>
    </ScalarVariable>
    <ScalarVariable name="der(support2.y)" valueReference="6125" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1259"/>
    </ScalarVariable>
    <ScalarVariable name="der(support2.z)" valueReference="6126" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1260"/>
    </ScalarVariable>
    <ScalarVariable name="der(support2.vx)" valueReference="6127" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1261"/>
    </ScalarVariable>
    <ScalarVariable name="der(support2.vy)" valueReference="6128" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1262"/>
    </ScalarVariable>
    <ScalarVariable name="der(support2.vz)" valueReference="6129" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1263"/>
    </ScalarVariable>
    <ScalarVariable name="der(support3.phi_x)" valueReference="6130" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1264"/>
    </ScalarVariable>
    <ScalarVariable name="der(support3.phi_y)" valueReference="6131" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1265"/>
    </ScalarVariable>
    <ScalarVariable name="der(support3.omega_x)" valueReference="6132" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1266"/>
    </ScalarVariable>
    <ScalarVariable name="der(support3.omega_y)" valueReference="6133" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1267"/>
    </ScalarVariable>
    <ScalarVariable name="der(support3.x)" valueReference="6134" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1268"/>
    </ScalarVariable>
    <ScalarVariable name="der(support3.y)" valueReference="6135" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1269"/>
    </ScalarVariable>
    <ScalarVariable name="der(support3.z)" valueReference="6136" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1270"/>
    </ScalarVariable>
    <ScalarVariable name="der(support3.vx)" valueReference="6137" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1271"/>
    </ScalarVariable>
    <ScalarVariable name="der(support3.vy)" valueReference="6138" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1272"/>
    </ScalarVariable>
    <ScalarVariable name="der(support3.vz)" valueReference="6139" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1273"/>
    </ScalarVariable>
    <ScalarVariable name="der(support4.phi_x)" valueReference="6140" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1274"/>
    </ScalarVariable>
    <ScalarVariable name="der(support4.phi_y)" valueReference="6141" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1275"/>
    </ScalarVariable>
    <ScalarVariable name="der(support4.omega_x)" valueReference="6142" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1276"/>
    </ScalarVariable>
    <ScalarVariable name="der(support4.omega_y)" valueReference="6143" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1277"/>
    </ScalarVariable>
    <ScalarVariable name="der(support4.x)" valueReference="6144" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1278"/>
    </ScalarVariable>
    <ScalarVariable name="der(support4.y)" valueReference="6145" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1279"/>
    </ScalarVariable>
    <ScalarVariable name="der(support4.z)" valueReference="6146" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1280"/>
    </ScalarVariable>
    <ScalarVariable name="der(support4.vx)" valueReference="6147" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1281"/>
    </ScalarVariable>
    <ScalarVariable name="der(support4.vy)" valueReference="6148" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1282"/>
    </ScalarVariable>
    <ScalarVariable name="der(support4.vz)" valueReference="6149" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1283"/>
    </ScalarVariable>
    <ScalarVariable name="der(support5.phi_x)" valueReference="6150" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1284"/>
    </ScalarVariable>
    <ScalarVariable name="der(support5.phi_y)" valueReference="6151" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1285"/>
    </ScalarVariable>
    <ScalarVariable name="der(support5.omega_x)" valueReference="6152" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1286"/>
    </ScalarVariable>
    <ScalarVariable name="der(support5.omega_y)" valueReference="6153" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1287"/>
    </ScalarVariable>
    <ScalarVariable name="der(support5.x)" valueReference="6154" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1288"/>
    </ScalarVariable>
    <ScalarVariable name="der(support5.y)" valueReference="6155" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1289"/>
    </ScalarVariable>
    <ScalarVariable name="der(support5.z)" valueReference="6156" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1290"/>
    </ScalarVariable>
    <ScalarVariable name="der(support5.vx)" valueReference="6157" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1291"/>
    </ScalarVariable>
    <ScalarVariable name="der(support5.vy)" valueReference="6158" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1292"/>
    </ScalarVariable>
    <ScalarVariable name="der(support5.vz)" valueReference="6159" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1293"/>
    </ScalarVariable>
    <ScalarVariable name="der(support6.phi_x)" valueReference="6160" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1294"/>
    </ScalarVariable>
    <ScalarVariable name="der(support6.phi_y)" valueReference="6161" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="1295"/>
    </ScalarVariable>
    <ScalarVariable name="der(support6.omega_x)" valueReference="6162" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1296"/>
    </ScalarVariable>
    <ScalarVariable name="der(support6.omega_y)" valueReference="6163" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="1297"/>
    </ScalarVariable>
    <ScalarVariable name="der(support6.x)" valueReference="6164" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1298"/>
    </ScalarVariable>
    <ScalarVariable name="der(support6.y)" valueReference="6165" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1299"/>
    </ScalarVariable>
    <ScalarVariable name="der(support6.z)" valueReference="6166" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="1300"/>
    </ScalarVariable>
    <ScalarVariable name="der(support6.vx)" valueReference="6167" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1301"/>
    </ScalarVariable>
    <ScalarVariable name="der(support6.vy)" valueReference="6168" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1302"/>
    </ScalarVariable>
    <ScalarVariable name="der(support6.vz)" valueReference="6169" description="Rate of the state (Model Exchange)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="1303"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="6" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="242" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="243" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="244" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="245" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="246" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="247" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="248" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="249" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="250" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="251" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="252" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="253" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="254" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="255" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="256" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="257" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="258" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="259" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="260" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="261" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="262" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="263" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="264" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="265" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="266" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="267" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="268" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="269" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="270" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="271" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="272" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="273" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="274" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="275" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="276" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="277" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="278" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="279" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="280" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="281" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="282" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="283" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="284" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="285" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="286" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="287" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="288" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="289" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="290" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="291" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="292" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="293" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="294" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="295" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="296" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="297" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="298" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="299" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="300" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="301" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="302" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="303" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="304" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="305" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="306" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="307" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="308" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="309" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="310" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="311" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="312" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="313" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="314" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="315" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="316" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="317" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="318" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="319" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="320" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="321" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="322" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="323" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="324" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="325" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="326" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="327" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="328" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="329" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="330" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="331" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="332" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="333" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="334" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="335" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="336" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="337" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="338" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="339" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="340" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="341" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="342" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="343" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="344" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="345" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="346" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="347" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="348" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="349" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="486" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="487" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="488" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="489" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="490" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="491" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="492" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="493" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="494" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="495" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="496" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="497" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="498" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="499" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="500" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="501" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="502" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="503" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="504" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="505" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="506" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="507" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="508" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="509" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="510" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="511" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="512" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="513" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1234" dependencies="1234"/>
      <Unknown index="1235" dependencies="1235"/>
      <Unknown index="1236" dependencies="1236"/>
      <Unknown index="1237" dependencies="1237"/>
      <Unknown index="1238" dependencies="1238"/>
      <Unknown index="1239" dependencies="1239"/>
      <Unknown index="1240" dependencies="1240"/>
      <Unknown index="1241" dependencies="1241"/>
      <Unknown index="1242" dependencies="1242"/>
      <Unknown index="1243" dependencies="1243"/>
      <Unknown index="1244" dependencies="1244"/>
      <Unknown index="1245" dependencies="1245"/>
      <Unknown index="1246" dependencies="1246"/>
      <Unknown index="1247" dependencies="1247"/>
      <Unknown index="1248" dependencies="1248"/>
      <Unknown index="1249" dependencies="1249"/>
      <Unknown index="1250" dependencies="1250"/>
      <Unknown index="1251" dependencies="1251"/>
      <Unknown index="1252" dependencies="1252"/>
      <Unknown index="1253" dependencies="1253"/>
      <Unknown index="1254" dependencies="1254"/>
      <Unknown index="1255" dependencies="1255"/>
      <Unknown index="1256" dependencies="1256"/>
      <Unknown index="1257" dependencies="1257"/>
      <Unknown index="1258" dependencies="1258"/>
      <Unknown index="1259" dependencies="1259"/>
      <Unknown index="1260" dependencies="1260"/>
      <Unknown index="1261" dependencies="1261"/>
      <Unknown index="1262" dependencies="1262"/>
      <Unknown index="1263" dependencies="1263"/>
      <Unknown index="1264" dependencies="1264"/>
      <Unknown index="1265" dependencies="1265"/>
      <Unknown index="1266" dependencies="1266"/>
      <Unknown index="1267" dependencies="1267"/>
      <Unknown index="1268" dependencies="1268"/>
      <Unknown index="1269" dependencies="1269"/>
      <Unknown index="1270" dependencies="1270"/>
      <Unknown index="1271" dependencies="1271"/>
      <Unknown index="1272" dependencies="1272"/>
      <Unknown index="1273" dependencies="1273"/>
      <Unknown index="1274" dependencies="1274"/>
      <Unknown index="1275" dependencies="1275"/>
      <Unknown index="1276" dependencies="1276"/>
      <Unknown index="1277" dependencies="1277"/>
      <Unknown index="1278" dependencies="1278"/>
      <Unknown index="1279" dependencies="1279"/>
      <Unknown index="1280" dependencies="1280"/>
      <Unknown index="1281" dependencies="1281"/>
      <Unknown index="1282" dependencies="1282"/>
      <Unknown index="1283" dependencies="1283"/>
      <Unknown index="1284" dependencies="1284"/>
      <Unknown index="1285" dependencies="1285"/>
      <Unknown index="1286" dependencies="1286"/>
      <Unknown index="1287" dependencies="1287"/>
      <Unknown index="1288" dependencies="1288"/>
      <Unknown index="1289" dependencies="1289"/>
      <Unknown index="1290" dependencies="1290"/>
      <Unknown index="1291" dependencies="1291"/>
      <Unknown index="1292" dependencies="1292"/>
      <Unknown index="1293" dependencies="1293"/>
      <Unknown index="1294" dependencies="1294"/>
      <Unknown index="1295" dependencies="1295"/>
      <Unknown index="1296" dependencies="1296"/>
      <Unknown index="1297" dependencies="1297"/>
      <Unknown index="1298" dependencies="1298"/>
      <Unknown index="1299" dependencies="1299"/>
      <Unknown index="1300" dependencies="1300"/>
      <Unknown index="1301" dependencies="1301"/>
      <Unknown index="1302" dependencies="1302"/>
      <Unknown index="1303" dependencies="1303"/>
    </Outputs>
    <Derivatives>
      <Unknown index="874" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="875" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="876" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="877" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="878" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="879" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="880" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="881" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="882" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="883" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="884" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="885" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="886" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="887" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="888" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="889" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="890" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="891" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="892" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="893" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="894" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="895" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="896" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="897" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="898" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="899" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="900" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="901" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="902" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="903" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="904" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="905" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="906" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="907" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="908" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="909" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="910" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="911" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="912" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="913" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="914" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="915" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="916" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="917" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="918" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="919" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="920" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="921" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="922" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="923" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="924" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="925" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="926" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="927" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="928" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="929" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="930" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="931" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="932" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="933" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253"/>
      <Unknown index="934" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="935" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="936" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="937" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="938" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="939" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="940" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="941" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="942" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="943" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="944" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="945" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="946" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="947" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="948" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="949" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="950" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="951" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="952" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="953" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="954" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="955" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="956" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="957" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="958" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="959" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="960" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="961" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="962" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="963" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="964" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="965" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="966" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="967" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="968" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="969" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="970" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="971" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="972" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="973" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="974" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="975" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="976" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="977" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="978" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="979" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="980" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="981" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="982" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="983" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="984" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="985" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="986" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="987" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="988" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="989" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="990" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="991" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="992" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="993" dependencies="574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263"/>
      <Unknown index="994" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="995" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="996" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="997" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="998" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="999" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1000" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1001" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1002" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1003" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1004" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1005" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1006" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1007" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1008" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1009" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1010" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1011" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1012" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1013" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1014" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1015" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1016" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1017" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1018" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1019" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1020" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1021" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1022" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1023" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1024" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1025" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1026" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1027" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1028" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1029" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1030" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1031" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1032" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1033" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1034" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1035" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1036" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1037" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1038" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1039" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1040" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1041" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1042" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1043" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1044" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1045" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1046" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1047" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1048" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1049" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1050" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1051" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1052" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1053" dependencies="634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273"/>
      <Unknown index="1054" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1055" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1056" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1057" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1058" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1059" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1060" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1061" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1062" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1063" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1064" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1065" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1066" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1067" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1068" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1069" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1070" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1071" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1072" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1073" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1074" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1075" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1076" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1077" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1078" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1079" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1080" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1081" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1082" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1083" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1084" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1085" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1086" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1087" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1088" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1089" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1090" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1091" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1092" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1093" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1094" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1095" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1096" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1097" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1098" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1099" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1100" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1101" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1102" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1103" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1104" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1105" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1106" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1107" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1108" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1109" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1110" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1111" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1112" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1113" dependencies="694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283"/>
      <Unknown index="1114" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1115" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1116" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1117" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1118" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1119" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1120" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1121" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1122" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1123" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1124" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1125" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1126" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1127" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1128" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1129" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1130" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1131" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1132" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1133" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1134" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1135" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1136" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1137" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1138" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1139" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1140" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1141" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1142" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1143" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1144" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1145" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1146" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1147" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1148" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1149" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1150" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1151" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1152" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1153" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1154" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1155" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1156" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1157" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1158" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1159" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1160" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1161" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1162" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1163" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1164" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1165" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1166" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1167" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1168" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1169" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1170" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1171" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1172" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1173" dependencies="754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293"/>
      <Unknown index="1174" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1175" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1176" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1177" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1178" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1179" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1180" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1181" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1182" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1183" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1184" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1185" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1186" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1187" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1188" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1189" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1190" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1191" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1192" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1193" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1194" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1195" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1196" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1197" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1198" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1199" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1200" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1201" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1202" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1203" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1204" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1205" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1206" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1207" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1208" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1209" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1210" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1211" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1212" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1213" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1214" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1215" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1216" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1217" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1218" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1219" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1220" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1221" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1222" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1223" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1224" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1225" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1226" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1227" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1228" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1229" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1230" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1231" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1232" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1233" dependencies="814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1304" dependencies="1236"/>
      <Unknown index="1305" dependencies="1237"/>
      <Unknown index="1306" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1307" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1308" dependencies="1241"/>
      <Unknown index="1309" dependencies="1242"/>
      <Unknown index="1310" dependencies="1243"/>
      <Unknown index="1311" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1312" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1313" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1314" dependencies="1246"/>
      <Unknown index="1315" dependencies="1247"/>
      <Unknown index="1316" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1317" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1318" dependencies="1251"/>
      <Unknown index="1319" dependencies="1252"/>
      <Unknown index="1320" dependencies="1253"/>
      <Unknown index="1321" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1322" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1323" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1324" dependencies="1256"/>
      <Unknown index="1325" dependencies="1257"/>
      <Unknown index="1326" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1327" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1328" dependencies="1261"/>
      <Unknown index="1329" dependencies="1262"/>
      <Unknown index="1330" dependencies="1263"/>
      <Unknown index="1331" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1332" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1333" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1334" dependencies="1266"/>
      <Unknown index="1335" dependencies="1267"/>
      <Unknown index="1336" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1337" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1338" dependencies="1271"/>
      <Unknown index="1339" dependencies="1272"/>
      <Unknown index="1340" dependencies="1273"/>
      <Unknown index="1341" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1342" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1343" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1344" dependencies="1276"/>
      <Unknown index="1345" dependencies="1277"/>
      <Unknown index="1346" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1347" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1348" dependencies="1281"/>
      <Unknown index="1349" dependencies="1282"/>
      <Unknown index="1350" dependencies="1283"/>
      <Unknown index="1351" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1352" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1353" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1354" dependencies="1286"/>
      <Unknown index="1355" dependencies="1287"/>
      <Unknown index="1356" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1357" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1358" dependencies="1291"/>
      <Unknown index="1359" dependencies="1292"/>
      <Unknown index="1360" dependencies="1293"/>
      <Unknown index="1361" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1362" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1363" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1364" dependencies="1296"/>
      <Unknown index="1365" dependencies="1297"/>
      <Unknown index="1366" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1367" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1368" dependencies="1301"/>
      <Unknown index="1369" dependencies="1302"/>
      <Unknown index="1370" dependencies="1303"/>
      <Unknown index="1371" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1372" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
      <Unknown index="1373" dependencies="514 515 516 517 518 519 520 521 522 523 524 525 526 527 528 529 530 531 532 533 534 535 536 537 538 539 540 541 542 543 544 545 546 547 548 549 550 551 552 553 554 555 556 557 558 559 560 561 562 563 564 565 566 567 568 569 570 571 572 573 574 575 576 577 578 579 580 581 582 583 584 585 586 587 588 589 590 591 592 593 594 595 596 597 598 599 600 601 602 603 604 605 606 607 608 609 610 611 612 613 614 615 616 617 618 619 620 621 622 623 624 625 626 627 628 629 630 631 632 633 634 635 636 637 638 639 640 641 642 643 644 645 646 647 648 649 650 651 652 653 654 655 656 657 658 659 660 661 662 663 664 665 666 667 668 669 670 671 672 673 674 675 676 677 678 679 680 681 682 683 684 685 686 687 688 689 690 691 692 693 694 695 696 697 698 699 700 701 702 703 704 705 706 707 708 709 710 711 712 713 714 715 716 717 718 719 720 721 722 723 724 725 726 727 728 729 730 731 732 733 734 735 736 737 738 739 740 741 742 743 744 745 746 747 748 749 750 751 752 753 754 755 756 757 758 759 760 761 762 763 764 765 766 767 768 769 770 771 772 773 774 775 776 777 778 779 780 781 782 783 784 785 786 787 788 789 790 791 792 793 794 795 796 797 798 799 800 801 802 803 804 805 806 807 808 809 810 811 812 813 814 815 816 817 818 819 820 821 822 823 824 825 826 827 828 829 830 831 832 833 834 835 836 837 838 839 840 841 842 843 844 845 846 847 848 849 850 851 852 853 854 855 856 857 858 859 860 861 862 863 864 865 866 867 868 869 870 871 872 873 1234 1235 1236 1237 1238 1239 1240 1241 1242 1243 1244 1245 1246 1247 1248 1249 1250 1251 1252 1253 1254 1255 1256 1257 1258 1259 1260 1261 1262 1263 1264 1265 1266 1267 1268 1269 1270 1271 1272 1273 1274 1275 1276 1277 1278 1279 1280 1281 1282 1283 1284 1285 1286 1287 1288 1289 1290 1291 1292 1293 1294 1295 1296 1297 1298 1299 1300 1301 1302 1303"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="6"/>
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
      <Unknown index="242"/>
      <Unknown index="243"/>
      <Unknown index="244"/>
      <Unknown index="245"/>
      <Unknown index="246"/>
      <Unknown index="247"/>
      <Unknown index="248"/>
      <Unknown index="249"/>
      <Unknown index="250"/>
      <Unknown index="251"/>
      <Unknown index="252"/>
      <Unknown index="253"/>
      <Unknown index="254"/>
      <Unknown index="255"/>
      <Unknown index="256"/>
      <Unknown index="257"/>
      <Unknown index="258"/>
      <Unknown index="259"/>
      <Unknown index="260"/>
      <Unknown index="261"/>
      <Unknown index="262"/>
      <Unknown index="263"/>
      <Unknown index="264"/>
      <Unknown index="265"/>
      <Unknown index="266"/>
      <Unknown index="267"/>
      <Unknown index="268"/>
      <Unknown index="269"/>
      <Unknown index="270"/>
      <Unknown index="271"/>
      <Unknown index="272"/>
      <Unknown index="273"/>
      <Unknown index="274"/>
      <Unknown index="275"/>
      <Unknown index="276"/>
      <Unknown index="277"/>
      <Unknown index="278"/>
      <Unknown index="279"/>
      <Unknown index="280"/>
      <Unknown index="281"/>
      <Unknown index="282"/>
      <Unknown index="283"/>
      <Unknown index="284"/>
      <Unknown index="285"/>
      <Unknown index="286"/>
      <Unknown index="287"/>
      <Unknown index="288"/>
      <Unknown index="289"/>
      <Unknown index="290"/>
      <Unknown index="291"/>
      <Unknown index="292"/>
      <Unknown index="293"/>
      <Unknown index="294"/>
      <Unknown index="295"/>
      <Unknown index="296"/>
      <Unknown index="297"/>
      <Unknown index="298"/>
      <Unknown index="299"/>
      <Unknown index="300"/>
      <Unknown index="301"/>
      <Unknown index="302"/>
      <Unknown index="303"/>
      <Unknown index="304"/>
      <Unknown index="305"/>
      <Unknown index="306"/>
      <Unknown index="307"/>
      <Unknown index="308"/>
      <Unknown index="309"/>
      <Unknown index="310"/>
      <Unknown index="311"/>
      <Unknown index="312"/>
      <Unknown index="313"/>
      <Unknown index="314"/>
      <Unknown index="315"/>
      <Unknown index="316"/>
      <Unknown index="317"/>
      <Unknown index="318"/>
      <Unknown index="319"/>
      <Unknown index="320"/>
      <Unknown index="321"/>
      <Unknown index="322"/>
      <Unknown index="323"/>
      <Unknown index="324"/>
      <Unknown index="325"/>
      <Unknown index="326"/>
      <Unknown index="327"/>
      <Unknown index="328"/>
      <Unknown index="329"/>
      <Unknown index="330"/>
      <Unknown index="331"/>
      <Unknown index="332"/>
      <Unknown index="333"/>
      <Unknown index="334"/>
      <Unknown index="335"/>
      <Unknown index="336"/>
      <Unknown index="337"/>
      <Unknown index="338"/>
      <Unknown index="339"/>
      <Unknown index="340"/>
      <Unknown index="341"/>
      <Unknown index="342"/>
      <Unknown index="343"/>
      <Unknown index="344"/>
      <Unknown index="345"/>
      <Unknown index="346"/>
      <Unknown index="347"/>
      <Unknown index="348"/>
      <Unknown index="349"/>
      <Unknown index="486"/>
      <Unknown index="487"/>
      <Unknown index="488"/>
      <Unknown index="489"/>
      <Unknown index="490"/>
      <Unknown index="491"/>
      <Unknown index="492"/>
      <Unknown index="493"/>
      <Unknown index="494"/>
      <Unknown index="495"/>
      <Unknown index="496"/>
      <Unknown index="497"/>
      <Unknown index="498"/>
      <Unknown index="499"/>
      <Unknown index="500"/>
      <Unknown index="501"/>
      <Unknown index="502"/>
      <Unknown index="503"/>
      <Unknown index="504"/>
      <Unknown index="505"/>
      <Unknown index="506"/>
      <Unknown index="507"/>
      <Unknown index="508"/>
      <Unknown index="509"/>
      <Unknown index="510"/>
      <Unknown index="511"/>
      <Unknown index="512"/>
      <Unknown index="513"/>
      <Unknown index="514"/>
      <Unknown index="515"/>
      <Unknown index="516"/>
      <Unknown index="517"/>
      <Unknown index="518"/>
      <Unknown index="519"/>
      <Unknown index="520"/>
      <Unknown index="521"/>
      <Unknown index="522"/>
      <Unknown index="523"/>
      <Unknown index="524"/>
      <Unknown index="525"/>
      <Unknown index="526"/>
      <Unknown index="527"/>
      <Unknown index="528"/>
      <Unknown index="529"/>
      <Unknown index="530"/>
      <Unknown index="531"/>
      <Unknown index="532"/>
      <Unknown index="533"/>
      <Unknown index="534"/>
      <Unknown index="535"/>
      <Unknown index="536"/>
      <Unknown index="537"/>
      <Unknown index="538"/>
      <Unknown index="539"/>
      <Unknown index="540"/>
      <Unknown index="541"/>
      <Unknown index="542"/>
      <Unknown index="543"/>
      <Unknown index="544"/>
      <Unknown index="545"/>
      <Unknown index="546"/>
      <Unknown index="547"/>
      <Unknown index="548"/>
      <Unknown index="549"/>
      <Unknown index="550"/>
      <Unknown index="551"/>
      <Unknown index="552"/>
      <Unknown index="553"/>
      <Unknown index="554"/>
      <Unknown index="555"/>
      <Unknown index="556"/>
      <Unknown index="557"/>
      <Unknown index="558"/>
      <Unknown index="559"/>
      <Unknown index="560"/>
      <Unknown index="561"/>
      <Unknown index="562"/>
      <Unknown index="563"/>
      <Unknown index="564"/>
      <Unknown index="565"/>
      <Unknown index="566"/>
      <Unknown index="567"/>
      <Unknown index="568"/>
      <Unknown index="569"/>
      <Unknown index="570"/>
      <Unknown index="571"/>
      <Unknown index="572"/>
      <Unknown index="573"/>
      <Unknown index="574"/>
      <Unknown index="575"/>
      <Unknown index="576"/>
      <Unknown index="577"/>
      <Unknown index="578"/>
      <Unknown index="579"/>
      <Unknown index="580"/>
      <Unknown index="581"/>
      <Unknown index="582"/>
      <Unknown index="583"/>
      <Unknown index="584"/>
      <Unknown index="585"/>
      <Unknown index="586"/>
      <Unknown index="587"/>
      <Unknown index="588"/>
      <Unknown index="589"/>
      <Unknown index="590"/>
      <Unknown index="591"/>
      <Unknown index="592"/>
      <Unknown index="593"/>
      <Unknown index="594"/>
      <Unknown index="595"/>
      <Unknown index="596"/>
      <Unknown index="597"/>
      <Unknown index="598"/>
      <Unknown index="599"/>
      <Unknown index="600"/>
      <Unknown index="601"/>
      <Unknown index="602"/>
      <Unknown index="603"/>
      <Unknown index="604"/>
      <Unknown index="605"/>
      <Unknown index="606"/>
      <Unknown index="607"/>
      <Unknown index="608"/>
      <Unknown index="609"/>
      <Unknown index="610"/>
      <Unknown index="611"/>
      <Unknown index="612"/>
      <Unknown index="613"/>
      <Unknown index="614"/>
      <Unknown index="615"/>
      <Unknown index="616"/>
      <Unknown index="617"/>
      <Unknown index="618"/>
      <Unknown index="619"/>
      <Unknown index="620"/>
      <Unknown index="621"/>
      <Unknown index="622"/>
      <Unknown index="623"/>
      <Unknown index="624"/>
      <Unknown index="625"/>
      <Unknown index="626"/>
      <Unknown index="627"/>
      <Unknown index="628"/>
      <Unknown index="629"/>
      <Unknown index="630"/>
      <Unknown index="631"/>
      <Unknown index="632"/>
      <Unknown index="633"/>
      <Unknown index="634"/>
      <Unknown index="635"/>
      <Unknown index="636"/>
      <Unknown index="637"/>
      <Unknown index="638"/>
      <Unknown index="639"/>
      <Unknown index="640"/>
      <Unknown index="641"/>
      <Unknown index="642"/>
      <Unknown index="643"/>
      <Unknown index="644"/>
      <Unknown index="645"/>
      <Unknown index="646"/>
      <Unknown index="647"/>
      <Unknown index="648"/>
      <Unknown index="649"/>
      <Unknown index="650"/>
      <Unknown index="651"/>
      <Unknown index="652"/>
      <Unknown index="653"/>
      <Unknown index="654"/>
      <Unknown index="655"/>
      <Unknown index="656"/>
      <Unknown index="657"/>
      <Unknown index="658"/>
      <Unknown index="659"/>
      <Unknown index="660"/>
      <Unknown index="661"/>
      <Unknown index="662"/>
      <Unknown index="663"/>
      <Unknown index="664"/>
      <Unknown index="665"/>
      <Unknown index="666"/>
      <Unknown index="667"/>
      <Unknown index="668"/>
      <Unknown index="669"/>
      <Unknown index="670"/>
      <Unknown index="671"/>
      <Unknown index="672"/>
      <Unknown index="673"/>
      <Unknown index="674"/>
      <Unknown index="675"/>
      <Unknown index="676"/>
      <Unknown index="677"/>
      <Unknown index="678"/>
      <Unknown index="679"/>
      <Unknown index="680"/>
      <Unknown index="681"/>
      <Unknown index="682"/>
      <Unknown index="683"/>
      <Unknown index="684"/>
      <Unknown index="685"/>
      <Unknown index="686"/>
      <Unknown index="687"/>
      <Unknown index="688"/>
      <Unknown index="689"/>
      <Unknown index="690"/>
      <Unknown index="691"/>
      <Unknown index="692"/>
      <Unknown index="693"/>
      <Unknown index="694"/>
      <Unknown index="695"/>
      <Unknown index="696"/>
      <Unknown index="697"/>
      <Unknown index="698"/>
      <Unknown index="699"/>
      <Unknown index="700"/>
      <Unknown index="701"/>
      <Unknown index="702"/>
      <Unknown index="703"/>
      <Unknown index="704"/>
      <Unknown index="705"/>
      <Unknown index="706"/>
      <Unknown index="707"/>
      <Unknown index="708"/>
      <Unknown index="709"/>
      <Unknown index="710"/>
      <Unknown index="711"/>
      <Unknown index="712"/>
      <Unknown index="713"/>
      <Unknown index="714"/>
      <Unknown index="715"/>
      <Unknown index="716"/>
      <Unknown index="717"/>
      <Unknown index="718"/>
      <Unknown index="719"/>
      <Unknown index="720"/>
      <Unknown index="721"/>
      <Unknown index="722"/>
      <Unknown index="723"/>
      <Unknown index="724"/>
      <Unknown index="725"/>
      <Unknown index="726"/>
      <Unknown index="727"/>
      <Unknown index="728"/>
      <Unknown index="729"/>
      <Unknown index="730"/>
      <Unknown index="731"/>
      <Unknown index="732"/>
      <Unknown index="733"/>
      <Unknown index="734"/>
      <Unknown index="735"/>
      <Unknown index="736"/>
      <Unknown index="737"/>
      <Unknown index="738"/>
      <Unknown index="739"/>
      <Unknown index="740"/>
      <Unknown index="741"/>
      <Unknown index="742"/>
      <Unknown index="743"/>
      <Unknown index="744"/>
      <Unknown index="745"/>
      <Unknown index="746"/>
      <Unknown index="747"/>
      <Unknown index="748"/>
      <Unknown index="749"/>
      <Unknown index="750"/>
      <Unknown index="751"/>
      <Unknown index="752"/>
      <Unknown index="753"/>
      <Unknown index="754"/>
      <Unknown index="755"/>
      <Unknown index="756"/>
      <Unknown index="757"/>
      <Unknown index="758"/>
      <Unknown index="759"/>
      <Unknown index="760"/>
      <Unknown index="761"/>
      <Unknown index="762"/>
      <Unknown index="763"/>
      <Unknown index="764"/>
      <Unknown index="765"/>
      <Unknown index="766"/>
      <Unknown index="767"/>
      <Unknown index="768"/>
      <Unknown index="769"/>
      <Unknown index="770"/>
      <Unknown index="771"/>
      <Unknown index="772"/>
      <Unknown index="773"/>
      <Unknown index="774"/>
      <Unknown index="775"/>
      <Unknown index="776"/>
      <Unknown index="777"/>
      <Unknown index="778"/>
      <Unknown index="779"/>
      <Unknown index="780"/>
      <Unknown index="781"/>
      <Unknown index="782"/>
      <Unknown index="783"/>
      <Unknown index="784"/>
      <Unknown index="785"/>
      <Unknown index="786"/>
      <Unknown index="787"/>
      <Unknown index="788"/>
      <Unknown index="789"/>
      <Unknown index="790"/>
      <Unknown index="791"/>
      <Unknown index="792"/>
      <Unknown index="793"/>
      <Unknown index="794"/>
      <Unknown index="795"/>
      <Unknown index="796"/>
      <Unknown index="797"/>
      <Unknown index="798"/>
      <Unknown index="799"/>
      <Unknown index="800"/>
      <Unknown index="801"/>
      <Unknown index="802"/>
      <Unknown index="803"/>
      <Unknown index="804"/>
      <Unknown index="805"/>
      <Unknown index="806"/>
      <Unknown index="807"/>
      <Unknown index="808"/>
      <Unknown index="809"/>
      <Unknown index="810"/>
      <Unknown index="811"/>
      <Unknown index="812"/>
      <Unknown index="813"/>
      <Unknown index="814"/>
      <Unknown index="815"/>
      <Unknown index="816"/>
      <Unknown index="817"/>
      <Unknown index="818"/>
      <Unknown index="819"/>
      <Unknown index="820"/>
      <Unknown index="821"/>
      <Unknown index="822"/>
      <Unknown index="823"/>
      <Unknown index="824"/>
      <Unknown index="825"/>
      <Unknown index="826"/>
      <Unknown index="827"/>
      <Unknown index="828"/>
      <Unknown index="829"/>
      <Unknown index="830"/>
      <Unknown index="831"/>
      <Unknown index="832"/>
      <Unknown index="833"/>
      <Unknown index="834"/>
      <Unknown index="835"/>
      <Unknown index="836"/>
      <Unknown index="837"/>
      <Unknown index="838"/>
      <Unknown index="839"/>
      <Unknown index="840"/>
      <Unknown index="841"/>
      <Unknown index="842"/>
      <Unknown index="843"/>
      <Unknown index="844"/>
      <Unknown index="845"/>
      <Unknown index="846"/>
      <Unknown index="847"/>
      <Unknown index="848"/>
      <Unknown index="849"/>
      <Unknown index="850"/>
      <Unknown index="851"/>
      <Unknown index="852"/>
      <Unknown index="853"/>
      <Unknown index="854"/>
      <Unknown index="855"/>
      <Unknown index="856"/>
      <Unknown index="857"/>
      <Unknown index="858"/>
      <Unknown index="859"/>
      <Unknown index="860"/>
      <Unknown index="861"/>
      <Unknown index="862"/>
      <Unknown index="863"/>
      <Unknown index="864"/>
      <Unknown index="865"/>
      <Unknown index="866"/>
      <Unknown index="867"/>
      <Unknown index="868"/>
      <Unknown index="869"/>
      <Unknown index="870"/>
      <Unknown index="871"/>
      <Unknown index="872"/>
      <Unknown index="873"/>
      <Unknown index="874"/>
      <Unknown index="875"/>
      <Unknown index="876"/>
      <Unknown index="877"/>
      <Unknown index="878"/>
      <Unknown index="879"/>
      <Unknown index="880"/>
      <Unknown index="881"/>
      <Unknown index="882"/>
      <Unknown index="883"/>
      <Unknown index="884"/>
      <Unknown index="885"/>
      <Unknown index="886"/>
      <Unknown index="887"/>
      <Unknown index="888"/>
      <Unknown index="889"/>
      <Unknown index="890"/>
      <Unknown index="891"/>
      <Unknown index="892"/>
      <Unknown index="893"/>
      <Unknown index="894"/>
      <Unknown index="895"/>
      <Unknown index="896"/>
      <Unknown index="897"/>
      <Unknown index="898"/>
      <Unknown index="899"/>
      <Unknown index="900"/>
      <Unknown index="901"/>
      <Unknown index="902"/>
      <Unknown index="903"/>
      <Unknown index="904"/>
      <Unknown index="905"/>
      <Unknown index="906"/>
      <Unknown index="907"/>
      <Unknown index="908"/>
      <Unknown index="909"/>
      <Unknown index="910"/>
      <Unknown index="911"/>
      <Unknown index="912"/>
      <Unknown index="913"/>
      <Unknown index="914"/>
      <Unknown index="915"/>
      <Unknown index="916"/>
      <Unknown index="917"/>
      <Unknown index="918"/>
      <Unknown index="919"/>
      <Unknown index="920"/>
      <Unknown index="921"/>
      <Unknown index="922"/>
      <Unknown index="923"/>
      <Unknown index="924"/>
      <Unknown index="925"/>
      <Unknown index="926"/>
      <Unknown index="927"/>
      <Unknown index="928"/>
      <Unknown index="929"/>
      <Unknown index="930"/>
      <Unknown index="931"/>
      <Unknown index="932"/>
      <Unknown index="933"/>
      <Unknown index="934"/>
      <Unknown index="935"/>
      <Unknown index="936"/>
      <Unknown index="937"/>
      <Unknown index="938"/>
      <Unknown index="939"/>
      <Unknown index="940"/>
      <Unknown index="941"/>
      <Unknown index="942"/>
      <Unknown index="943"/>
      <Unknown index="944"/>
      <Unknown index="945"/>
      <Unknown index="946"/>
      <Unknown index="947"/>
      <Unknown index="948"/>
      <Unknown index="949"/>
      <Unknown index="950"/>
      <Unknown index="951"/>
      <Unknown index="952"/>
      <Unknown index="953"/>
      <Unknown index="954"/>
      <Unknown index="955"/>
      <Unknown index="956"/>
      <Unknown index="957"/>
      <Unknown index="958"/>
      <Unknown index="959"/>
      <Unknown index="960"/>
      <Unknown index="961"/>
      <Unknown index="962"/>
      <Unknown index="963"/>
      <Unknown index="964"/>
      <Unknown index="965"/>
      <Unknown index="966"/>
      <Unknown index="967"/>
      <Unknown index="968"/>
      <Unknown index="969"/>
      <Unknown index="970"/>
      <Unknown index="971"/>
      <Unknown index="972"/>
      <Unknown index="973"/>
      <Unknown index="974"/>
      <Unknown index="975"/>
      <Unknown index="976"/>
      <Unknown index="977"/>
      <Unknown index="978"/>
      <Unknown index="979"/>
      <Unknown index="980"/>
      <Unknown index="981"/>
      <Unknown index="982"/>
      <Unknown index="983"/>
      <Unknown index="984"/>
      <Unknown index="985"/>
      <Unknown index="986"/>
      <Unknown index="987"/>
      <Unknown index="988"/>
      <Unknown index="989"/>
      <Unknown index="990"/>
      <Unknown index="991"/>
      <Unknown index="992"/>
      <Unknown index="993"/>
      <Unknown index="994"/>
      <Unknown index="995"/>
      <Unknown index="996"/>
      <Unknown index="997"/>
      <Unknown index="998"/>
      <Unknown index="999"/>
      <Unknown index="1000"/>
      <Unknown index="1001"/>
      <Unknown index="1002"/>
      <Unknown index="1003"/>
      <Unknown index="1004"/>
      <Unknown index="1005"/>
      <Unknown index="1006"/>
      <Unknown index="1007"/>
      <Unknown index="1008"/>
      <Unknown index="1009"/>
      <Unknown index="1010"/>
      <Unknown index="1011"/>
      <Unknown index="1012"/>
      <Unknown index="1013"/>
      <Unknown index="1014"/>
      <Unknown index="1015"/>
      <Unknown index="1016"/>
      <Unknown index="1017"/>
      <Unknown index="1018"/>
      <Unknown index="1019"/>
      <Unknown index="1020"/>
      <Unknown index="1021"/>
      <Unknown index="1022"/>
      <Unknown index="1023"/>
      <Unknown index="1024"/>
      <Unknown index="1025"/>
      <Unknown index="1026"/>
      <Unknown index="1027"/>
      <Unknown index="1028"/>
      <Unknown index="1029"/>
      <Unknown index="1030"/>
      <Unknown index="1031"/>
      <Unknown index="1032"/>
      <Unknown index="1033"/>
      <Unknown index="1034"/>
      <Unknown index="1035"/>
      <Unknown index="1036"/>
      <Unknown index="1037"/>
      <Unknown index="1038"/>
      <Unknown index="1039"/>
      <Unknown index="1040"/>
      <Unknown index="1041"/>
      <Unknown index="1042"/>
      <Unknown index="1043"/>
      <Unknown index="1044"/>
      <Unknown index="1045"/>
      <Unknown index="1046"/>
      <Unknown index="1047"/>
      <Unknown index="1048"/>
      <Unknown index="1049"/>
      <Unknown index="1050"/>
      <Unknown index="1051"/>
      <Unknown index="1052"/>
      <Unknown index="1053"/>
      <Unknown index="1054"/>
      <Unknown index="1055"/>
      <Unknown index="1056"/>
      <Unknown index="1057"/>
      <Unknown index="1058"/>
      <Unknown index="1059"/>
      <Unknown index="1060"/>
      <Unknown index="1061"/>
      <Unknown index="1062"/>
      <Unknown index="1063"/>
      <Unknown index="1064"/>
      <Unknown index="1065"/>
      <Unknown index="1066"/>
      <Unknown index="1067"/>
      <Unknown index="1068"/>
      <Unknown index="1069"/>
      <Unknown index="1070"/>
      <Unknown index="1071"/>
      <Unknown index="1072"/>
      <Unknown index="1073"/>
      <Unknown index="1074"/>
      <Unknown index="1075"/>
      <Unknown index="1076"/>
      <Unknown index="1077"/>
      <Unknown index="1078"/>
      <Unknown index="1079"/>
      <Unknown index="1080"/>
      <Unknown index="1081"/>
      <Unknown index="1082"/>
      <Unknown index="1083"/>
      <Unknown index="1084"/>
      <Unknown index="1085"/>
      <Unknown index="1086"/>
      <Unknown index="1087"/>
      <Unknown index="1088"/>
      <Unknown index="1089"/>
      <Unknown index="1090"/>
      <Unknown index="1091"/>
      <Unknown index="1092"/>
      <Unknown index="1093"/>
      <Unknown index="1094"/>
      <Unknown index="1095"/>
      <Unknown index="1096"/>
      <Unknown index="1097"/>
      <Unknown index="1098"/>
      <Unknown index="1099"/>
      <Unknown index="1100"/>
      <Unknown index="1101"/>
      <Unknown index="1102"/>
      <Unknown index="1103"/>
      <Unknown index="1104"/>
      <Unknown index="1105"/>
      <Unknown index="1106"/>
      <Unknown index="1107"/>
      <Unknown index="1108"/>
      <Unknown index="1109"/>
      <Unknown index="1110"/>
      <Unknown index="1111"/>
      <Unknown index="1112"/>
      <Unknown index="1113"/>
      <Unknown index="1114"/>
      <Unknown index="1115"/>
      <Unknown index="1116"/>
      <Unknown index="1117"/>
      <Unknown index="1118"/>
      <Unknown index="1119"/>
      <Unknown index="1120"/>
      <Unknown index="1121"/>
      <Unknown index="1122"/>
      <Unknown index="1123"/>
      <Unknown index="1124"/>
      <Unknown index="1125"/>
      <Unknown index="1126"/>
      <Unknown index="1127"/>
      <Unknown index="1128"/>
      <Unknown index="1129"/>
      <Unknown index="1130"/>
      <Unknown index="1131"/>
      <Unknown index="1132"/>
      <Unknown index="1133"/>
      <Unknown index="1134"/>
      <Unknown index="1135"/>
      <Unknown index="1136"/>
      <Unknown index="1137"/>
      <Unknown index="1138"/>
      <Unknown index="1139"/>
      <Unknown index="1140"/>
      <Unknown index="1141"/>
      <Unknown index="1142"/>
      <Unknown index="1143"/>
      <Unknown index="1144"/>
      <Unknown index="1145"/>
      <Unknown index="1146"/>
      <Unknown index="1147"/>
      <Unknown index="1148"/>
      <Unknown index="1149"/>
      <Unknown index="1150"/>
      <Unknown index="1151"/>
      <Unknown index="1152"/>
      <Unknown index="1153"/>
      <Unknown index="1154"/>
      <Unknown index="1155"/>
      <Unknown index="1156"/>
      <Unknown index="1157"/>
      <Unknown index="1158"/>
      <Unknown index="1159"/>
      <Unknown index="1160"/>
      <Unknown index="1161"/>
      <Unknown index="1162"/>
      <Unknown index="1163"/>
      <Unknown index="1164"/>
      <Unknown index="1165"/>
      <Unknown index="1166"/>
      <Unknown index="1167"/>
      <Unknown index="1168"/>
      <Unknown index="1169"/>
      <Unknown index="1170"/>
      <Unknown index="1171"/>
      <Unknown index="1172"/>
      <Unknown index="1173"/>
      <Unknown index="1174"/>
      <Unknown index="1175"/>
      <Unknown index="1176"/>
      <Unknown index="1177"/>
      <Unknown index="1178"/>
      <Unknown index="1179"/>
      <Unknown index="1180"/>
      <Unknown index="1181"/>
      <Unknown index="1182"/>
      <Unknown index="1183"/>
      <Unknown index="1184"/>
      <Unknown index="1185"/>
      <Unknown index="1186"/>
      <Unknown index="1187"/>
      <Unknown index="1188"/>
      <Unknown index="1189"/>
      <Unknown index="1190"/>
      <Unknown index="1191"/>
      <Unknown index="1192"/>
      <Unknown index="1193"/>
      <Unknown index="1194"/>
      <Unknown index="1195"/>
      <Unknown index="1196"/>
      <Unknown index="1197"/>
      <Unknown index="1198"/>
      <Unknown index="1199"/>
      <Unknown index="1200"/>
      <Unknown index="1201"/>
      <Unknown index="1202"/>
      <Unknown index="1203"/>
      <Unknown index="1204"/>
      <Unknown index="1205"/>
      <Unknown index="1206"/>
      <Unknown index="1207"/>
      <Unknown index="1208"/>
      <Unknown index="1209"/>
      <Unknown index="1210"/>
      <Unknown index="1211"/>
      <Unknown index="1212"/>
      <Unknown index="1213"/>
      <Unknown index="1214"/>
      <Unknown index="1215"/>
      <Unknown index="1216"/>
      <Unknown index="1217"/>
      <Unknown index="1218"/>
      <Unknown index="1219"/>
      <Unknown index="1220"/>
      <Unknown index="1221"/>
      <Unknown index="1222"/>
      <Unknown index="1223"/>
      <Unknown index="1224"/>
      <Unknown index="1225"/>
      <Unknown index="1226"/>
      <Unknown index="1227"/>
      <Unknown index="1228"/>
      <Unknown index="1229"/>
      <Unknown index="1230"/>
      <Unknown index="1231"/>
      <Unknown index="1232"/>
      <Unknown index="1233"/>
      <Unknown index="1234"/>
      <Unknown index="1235"/>
      <Unknown index="1236"/>
      <Unknown index="1237"/>
      <Unknown index="1238"/>
      <Unknown index="1239"/>
      <Unknown index="1240"/>
      <Unknown index="1241"/>
      <Unknown index="1242"/>
      <Unknown index="1243"/>
      <Unknown index="1244"/>
      <Unknown index="1245"/>
      <Unknown index="1246"/>
      <Unknown index="1247"/>
      <Unknown index="1248"/>
      <Unknown index="1249"/>
      <Unknown index="1250"/>
      <Unknown index="1251"/>
      <Unknown index="1252"/>
      <Unknown index="1253"/>
      <Unknown index="1254"/>
      <Unknown index="1255"/>
      <Unknown index="1256"/>
      <Unknown index="1257"/>
      <Unknown index="1258"/>
      <Unknown index="1259"/>
      <Unknown index="1260"/>
      <Unknown index="1261"/>
      <Unknown index="1262"/>
      <Unknown index="1263"/>
      <Unknown index="1264"/>
      <Unknown index="1265"/>
      <Unknown index="1266"/>
      <Unknown index="1267"/>
      <Unknown index="1268"/>
      <Unknown index="1269"/>
      <Unknown index="1270"/>
      <Unknown index="1271"/>
      <Unknown index="1272"/>
      <Unknown index="1273"/>
      <Unknown index="1274"/>
      <Unknown index="1275"/>
      <Unknown index="1276"/>
      <Unknown index="1277"/>
      <Unknown index="1278"/>
      <Unknown index="1279"/>
      <Unknown index="1280"/>
      <Unknown index="1281"/>
      <Unknown index="1282"/>
      <Unknown index="1283"/>
      <Unknown index="1284"/>
      <Unknown index="1285"/>
      <Unknown index="1286"/>
      <Unknown index="1287"/>
      <Unknown index="1288"/>
      <Unknown index="1289"/>
      <Unknown index="1290"/>
      <Unknown index="1291"/>
      <Unknown index="1292"/>
      <Unknown index="1293"/>
      <Unknown index="1294"/>
      <Unknown index="1295"/>
      <Unknown index="1296"/>
      <Unknown index="1297"/>
      <Unknown index="1298"/>
      <Unknown index="1299"/>
      <Unknown index="1300"/>
      <Unknown index="1301"/>
      <Unknown index="1302"/>
      <Unknown index="1303"/>
      <Unknown index="1304"/>
      <Unknown index="1305"/>
      <Unknown index="1306"/>
      <Unknown index="1307"/>
      <Unknown index="1308"/>
      <Unknown index="1309"/>
      <Unknown index="1310"/>
      <Unknown index="1311"/>
      <Unknown index="1312"/>
      <Unknown index="1313"/>
      <Unknown index="1314"/>
      <Unknown index="1315"/>
      <Unknown index="1316"/>
      <Unknown index="1317"/>
      <Unknown index="1318"/>
      <Unknown index="1319"/>
      <Unknown index="1320"/>
      <Unknown index="1321"/>
      <Unknown index="1322"/>
      <Unknown index="1323"/>
      <Unknown index="1324"/>
      <Unknown index="1325"/>
      <Unknown index="1326"/>
      <Unknown index="1327"/>
      <Unknown index="1328"/>
      <Unknown index="1329"/>
      <Unknown index="1330"/>
      <Unknown index="1331"/>
      <Unknown index="1332"/>
      <Unknown index="1333"/>
      <Unknown index="1334"/>
      <Unknown index="1335"/>
      <Unknown index="1336"/>
      <Unknown index="1337"/>
      <Unknown index="1338"/>
      <Unknown index="1339"/>
      <Unknown index="1340"/>
      <Unknown index="1341"/>
      <Unknown index="1342"/>
      <Unknown index="1343"/>
      <Unknown index="1344"/>
      <Unknown index="1345"/>
      <Unknown index="1346"/>
      <Unknown index="1347"/>
      <Unknown index="1348"/>
      <Unknown index="1349"/>
      <Unknown index="1350"/>
      <Unknown index="1351"/>
      <Unknown index="1352"/>
      <Unknown index="1353"/>
      <Unknown index="1354"/>
      <Unknown index="1355"/>
      <Unknown index="1356"/>
      <Unknown index="1357"/>
      <Unknown index="1358"/>
      <Unknown index="1359"/>
      <Unknown index="1360"/>
      <Unknown index="1361"/>
      <Unknown index="1362"/>
      <Unknown index="1363"/>
      <Unknown index="1364"/>
      <Unknown index="1365"/>
      <Unknown index="1366"/>
      <Unknown index="1367"/>
      <Unknown index="1368"/>
      <Unknown index="1369"/>
      <Unknown index="1370"/>
      <Unknown index="1371"/>
      <Unknown index="1372"/>
      <Unknown index="1373"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
