<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="IcedSection" guid="{5b0d6f4e-2c1a-4d8e-9f31-3d0f1cedc002}" description="Quasi-steady 3DOF (x, y, theta) aeroelastic section of an iced cable with inertia coupling through the mass-centre offset (galloping)" version="0.1.0" author="icedsection contributors" copyright="Copyright (c) icedsection contributors, MIT license" license="MIT" generationTool="icedsection 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="IcedSection" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="IcedSection" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.m/m">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="J/m">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
  <DefaultExperiment startTime="0.0" stopTime="60.0" tolerance="1e-6" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="U" valueReference="0" description="Wind speed U ([S000] Eq. 1); its normal component U sin(phi) blows along (cos psi, sin psi)" causality="input" variability="continuous">
      <Real unit="m/s" start="10.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="psi" valueReference="1" description="In-plane wind angle psi, counter-clockwise from +x (mean angle of attack psi - theta)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="phi" valueReference="2" description="Cable-wind angle phi (90 deg: wind normal to the cable; axial component U cos phi)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="1.5707963267948966" min="0.0" max="3.141592653589793"/>
    </ScalarVariable>
    <ScalarVariable name="x_s" valueReference="3" description="Support displacement x_s (the springs attach to the support; extrapolated with vx_s in a step)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y_s" valueReference="4" description="Support displacement y_s (extrapolated with vy_s in a step)" causality="input" variability="continuous">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta_s" valueReference="5" description="Support rotation theta_s (extrapolated with omega_s in a step)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vx_s" valueReference="6" description="Support velocity dx_s/dt" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vy_s" valueReference="7" description="Support velocity dy_s/dt" causality="input" variability="continuous">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_s" valueReference="8" description="Support angular velocity dtheta_s/dt" causality="input" variability="continuous">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="10" description="Displacement x of the rotation centre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="y" valueReference="11" description="Displacement y of the rotation centre" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="12" description="Rotation theta, counter-clockwise" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="vx" valueReference="13" description="Velocity dx/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vy" valueReference="14" description="Velocity dy/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega" valueReference="15" description="Angular velocity dtheta/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="F_x" valueReference="16" description="Aerodynamic force per unit length along x ([S000] Eq. 11)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="F_y" valueReference="17" description="Aerodynamic force per unit length along y ([S000] Eq. 12)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="M_theta" valueReference="18" description="Aerodynamic moment per unit length about the rotation centre, counter-clockwise ([S000] Eq. 13)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="19" description="Instantaneous angle of attack psi + beta - theta, wrapped to [-180, 180) deg" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="U_rel" valueReference="20" description="Relative wind speed U_R at the reference point ([S000] Eq. 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="Re" valueReference="21" description="Reynolds number U_R D / nu" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="E_mech" valueReference="22" description="Mechanical energy T + V per unit length, spring energy from the support ([S000] Eqs. 6-7)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J/m"/>
    </ScalarVariable>
    <ScalarVariable name="R_x" valueReference="23" description="Reaction on the support along x: k_x (x - x_s) + c_x (vx - vx_s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="R_y" valueReference="24" description="Reaction on the support along y: k_y (y - y_s) + c_y (vy - vy_s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="R_theta" valueReference="25" description="Reaction moment on the support: k_theta (theta - theta_s) + c_theta (omega - omega_s)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m/m"/>
    </ScalarVariable>
    <ScalarVariable name="R_delta_now" valueReference="150" description="Reference-point distance R_delta in use (the geometry&apos;s leading edge at psi - theta, or R_delta)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="delta_now" valueReference="151" description="Reference-point angle delta in use (the geometry&apos;s leading edge at psi - theta, or delta)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="der(x)" valueReference="30" description="dx/dt (0 when x is locked)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="10"/>
    </ScalarVariable>
    <ScalarVariable name="der(y)" valueReference="31" description="dy/dt (0 when y is locked)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s" derivative="11"/>
    </ScalarVariable>
    <ScalarVariable name="der(theta)" valueReference="32" description="dtheta/dt (0 when theta is locked)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="12"/>
    </ScalarVariable>
    <ScalarVariable name="der(vx)" valueReference="33" description="d(vx)/dt ([S000] Eqs. 8-10)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="13"/>
    </ScalarVariable>
    <ScalarVariable name="der(vy)" valueReference="34" description="d(vy)/dt ([S000] Eqs. 8-10)" causality="local" variability="continuous" initial="calculated">
      <Real unit="m/s2" derivative="14"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega)" valueReference="35" description="d(omega)/dt ([S000] Eqs. 8-10)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="15"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="100" description="Mass per unit length m_tot" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m" start="1.8" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J" valueReference="101" description="Rotational inertia per unit length about the mass centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2/m" start="0.0002" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="D" valueReference="102" description="Reference dimension D of the coefficients (bare cable diameter)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0286" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="103" description="Air density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.25" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="nu" valueReference="104" description="Kinematic viscosity of air" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2/s" start="1.5e-5" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="L_e" valueReference="105" description="Mass-centre offset L_e from the rotation centre ([S000] Eqs. 4-5)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="gamma0" valueReference="106" description="Angle of the mass centre at theta = 0, counter-clockwise from +x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="R_delta" valueReference="107" description="Distance R_delta of the aerodynamic reference point ([S000] Eq. 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0143" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta" valueReference="108" description="Angle delta of the reference point, counter-clockwise from the upstream direction" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="f_x" valueReference="109" description="Natural frequency in x (k_x = m omega_x^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_y" valueReference="110" description="Natural frequency in y (k_y = m omega_y^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="f_theta" valueReference="111" description="Natural frequency in theta (k_theta = J omega_theta^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="1.3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_x" valueReference="112" description="Structural damping ratio in x (c_x = 2 zeta_x m omega_x)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_y" valueReference="113" description="Structural damping ratio in y (c_y = 2 zeta_y m omega_y)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_theta" valueReference="114" description="Structural damping ratio in theta (c_theta = 2 zeta_theta J omega_theta)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.005" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="lock_x" valueReference="120" description="Lock x at x0 (1DOF/2DOF variants)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="lock_y" valueReference="121" description="Lock y at y0 (1DOF/2DOF variants)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="lock_theta" valueReference="122" description="Lock theta at theta0 (2DOF Macdonald-Larose variant)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="x0" valueReference="130" description="Initial x" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="y0" valueReference="131" description="Initial y" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta0" valueReference="132" description="Initial theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vx0" valueReference="133" description="Initial dx/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vy0" valueReference="134" description="Initial dy/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega0" valueReference="135" description="Initial dtheta/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="coefficient_table" valueReference="140" description="Aerodynamic coefficient CSV (alpha_deg, CD, CL, CM[, Re][, phi_deg]): absolute path, file URI, or a path in the FMU&apos;s resources folder; empty = the bundled illustrative table" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="rel_tol" valueReference="141" description="Relative tolerance of the Dormand-Prince 5(4) integrator, used unless the master gives one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="1e-14" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_steps" valueReference="142" description="Maximum internal integrator steps per communication step (Discard beyond)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="100000" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="max_step_time" valueReference="145" description="Wall-clock time one communication step may take (Discard beyond, naming this budget)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="30.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="geometry_file" valueReference="143" description="Section geometry TOML (docs/geometry.md): gives m, J, L_e, gamma0, D and the leading edge R_delta(psi - theta), delta(psi - theta); path, file URI or resources path; empty = none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="load_formulation" valueReference="144" description="Load magnitude: 0 = [S000] Eqs. 11-13 (1/2 rho U_R^2 D C; needs |sin phi| &gt;= 0.1 |cos phi| when U &gt; 0), 1 = [Macdonald2006]/[Macdonald2008a] (1/2 rho U_R U_NR D C, any phi)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0" min="0" max="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies="10"/>
      <Unknown index="11" dependencies="11"/>
      <Unknown index="12" dependencies="12"/>
      <Unknown index="13" dependencies="13"/>
      <Unknown index="14" dependencies="14"/>
      <Unknown index="15" dependencies="15"/>
      <Unknown index="16" dependencies="1 2 3 12 13 14 15"/>
      <Unknown index="17" dependencies="1 2 3 12 13 14 15"/>
      <Unknown index="18" dependencies="1 2 3 12 13 14 15"/>
      <Unknown index="19" dependencies="1 2 3 12 13 14 15"/>
      <Unknown index="20" dependencies="1 2 3 12 13 14 15"/>
      <Unknown index="21" dependencies="1 2 3 12 13 14 15"/>
      <Unknown index="22" dependencies="4 5 6 10 11 12 13 14 15"/>
      <Unknown index="23" dependencies="4 7 10 13"/>
      <Unknown index="24" dependencies="5 8 11 14"/>
      <Unknown index="25" dependencies="6 9 12 15"/>
      <Unknown index="26" dependencies="2 12"/>
      <Unknown index="27" dependencies="2 12"/>
    </Outputs>
    <Derivatives>
      <Unknown index="28" dependencies="13"/>
      <Unknown index="29" dependencies="14"/>
      <Unknown index="30" dependencies="15"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
