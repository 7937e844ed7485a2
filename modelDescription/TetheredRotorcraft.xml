<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TetheredRotorcraft" guid="{5b1d7c3e-2f40-4e8a-9c61-7a0e3b1c0008}" description="Linear 2DOF (pitch theta, cable angle alpha_c) longitudinal model of a rotorcraft hovering on a straight, inextensible tether ([S001], Eq. 24)" version="0.1.0" author="icedsection contributors" copyright="Copyright (c) icedsection contributors, MIT license" license="MIT" generationTool="icedsection 0.1.0" variableNamingConvention="flat" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="TetheredRotorcraft" needsExecutionTool="false" completedIntegratorStepNotNeeded="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="TetheredRotorcraft" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Initialisation, table loading, reset and FMU-state events"/>
    <Category name="logStatusWarning" description="Messages with status Warning"/>
    <Category name="logStatusDiscard" description="Messages with status Discard (a step that could not be completed)"/>
    <Category name="logStatusError" description="Messages with status Error (bad input, illegal calls)"/>
    <Category name="logCalls" description="Every FMI function call with its arguments"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" tolerance="1e-10" stepSize="0.01"/>
  <ModelVariables>
    <ScalarVariable name="delta_theta0" valueReference="0" description="Collective pitch perturbation from its hover trim ([S001] control theta_0)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta_zeta" valueReference="1" description="Tailplane setting perturbation ([S001] control zeta; acts through x_zeta, z_zeta, m_zeta, zero in hover)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="theta" valueReference="10" description="Pitch attitude perturbation (clockwise in the x-z plane, z up)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_c" valueReference="11" description="Cable angle perturbation (from the vertical equilibrium)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="omega_theta" valueReference="12" description="Pitch rate d theta/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="omega_alpha" valueReference="13" description="Cable angular rate d alpha_c/dt" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="delta_F_c" valueReference="14" description="Cable tension perturbation ([S001] Eq. 23, from Eqs. 21-22; depends on the inputs directly)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="delta_x" valueReference="15" description="Horizontal displacement of the centre of gravity ([S001] Eq. 7)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="delta_z" valueReference="16" description="Vertical (upward) displacement of the centre of gravity ([S001] Eq. 8)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="growth_rate" valueReference="17" description="Largest real part of the eigenvalues of Eq. 24 (&gt; 0: the hover is unstable)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="theta_e" valueReference="30" description="Pitch attitude of the trim the model is linearised about (0 in hover)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_ce" valueReference="31" description="Cable angle of the trim above the horizontal, downwind side (90 deg in hover)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="theta0_e" valueReference="32" description="Collective of the trim (holds the thrust at Gamma m g)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="der(theta)" valueReference="20" description="d theta/dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="3"/>
    </ScalarVariable>
    <ScalarVariable name="der(alpha_c)" valueReference="21" description="d alpha_c/dt" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s" derivative="4"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega_theta)" valueReference="22" description="d omega_theta/dt ([S001] Eq. 24)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="5"/>
    </ScalarVariable>
    <ScalarVariable name="der(omega_alpha)" valueReference="23" description="d omega_alpha/dt ([S001] Eq. 24)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s2" derivative="6"/>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="100" description="Blade lift-curve slope" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/rad" start="5.2" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="B" valueReference="101" description="Blade flapping moment of inertia" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="2.853" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="b" valueReference="102" description="Blades per rotor" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="c" valueReference="103" description="Blade chord" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="0.124" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="k2" valueReference="104" description="Pitch radius of gyration squared k^2 = I/(m R^2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.473" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="l_r" valueReference="105" description="Rotor hub ahead of (upwind of) the centre of gravity, in rotor radii (!= 0)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.06"/>
    </ScalarVariable>
    <ScalarVariable name="h_r" valueReference="106" description="Rotor hub above the centre of gravity, in rotor radii" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="h_p" valueReference="107" description="Cable attachment above the centre of gravity, in rotor radii" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="l_c" valueReference="108" description="Cable length in rotor radii" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="109" description="Vehicle mass" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="30.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R" valueReference="110" description="Rotor radius" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" start="1.803" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="delta" valueReference="111" description="Blade profile drag coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.012" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Omega" valueReference="112" description="Rotor speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="62.83" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotors" valueReference="113" description="Number of identical rotors (gyromill: 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="2.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Gamma" valueReference="114" description="Thrust-to-weight ratio T/(m g); fixes the trim l_p = l_r Gamma/(Gamma - 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.2" min="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="rho" valueReference="115" description="Air density, used unless standard_atmosphere is true" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="1.225" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="U0" valueReference="116" description="Steady wind speed along +x of the trim ([S001] Eqs. 1-3; 0: hover in still air)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m/s" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x_zeta" valueReference="120" description="Tailplane control derivative x_zeta ([S001] Eq. 18; 0 in hover)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="z_zeta" valueReference="121" description="Tailplane control derivative z_zeta ([S001] Eq. 19; 0 in hover)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="m_zeta" valueReference="122" description="Tailplane control derivative m_zeta ([S001] Eq. 20; 0 in hover)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="A_t" valueReference="123" description="Tailplane area ([S001] Appendix 2)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" start="0.3" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="a_t" valueReference="124" description="Tailplane lift coefficient C_l = a_t sin(alpha_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="3.5"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon0" valueReference="125" description="Tailplane drag C_d = epsilon0 + epsilon1 sin(alpha_r) + epsilon2 cos(alpha_r)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon1" valueReference="126" description="Tailplane drag coefficient epsilon1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="epsilon2" valueReference="127" description="Tailplane drag coefficient epsilon2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-1.19"/>
    </ScalarVariable>
    <ScalarVariable name="l_t" valueReference="128" description="Tailplane downwind of the centre of gravity, in rotor radii" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.2"/>
    </ScalarVariable>
    <ScalarVariable name="h_t" valueReference="129" description="Tailplane above the centre of gravity, in rotor radii" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="k_downwash" valueReference="134" description="Rotor downwash at the tailplane, k times the induced velocity (0: outside the wake)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="zeta_e" valueReference="135" description="Tailplane setting angle of the trim" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-6.283185307179586" max="6.283185307179586"/>
    </ScalarVariable>
    <ScalarVariable name="theta_start" valueReference="130" description="Initial theta" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha_c_start" valueReference="131" description="Initial alpha_c" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_theta_start" valueReference="132" description="Initial d theta/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="omega_alpha_start" valueReference="133" description="Initial d alpha_c/dt" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rel_tol" valueReference="140" description="Relative tolerance of the Dormand-Prince 5(4) integrator, used unless the master gives one" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-10" min="1e-14" max="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="max_step_time" valueReference="141" description="Wall-clock time one communication step may take (Discard beyond, naming this budget)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="30.0" min="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="standard_atmosphere" valueReference="150" description="Density from the US Standard Atmosphere 1976 at altitude l_c R ([S001] Fig. 7) instead of rho" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="3"/>
      <Unknown index="4" dependencies="4"/>
      <Unknown index="5" dependencies="5"/>
      <Unknown index="6" dependencies="6"/>
      <Unknown index="7" dependencies="1 2 3 4 5 6"/>
      <Unknown index="8" dependencies="3 4"/>
      <Unknown index="9" dependencies="3 4"/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
    </Outputs>
    <Derivatives>
      <Unknown index="14" dependencies="5"/>
      <Unknown index="15" dependencies="6"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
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
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
