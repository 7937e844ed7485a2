//! The iced section's variable table.

use icedsection_fmi::{units, variables, ModelInfo, Terminal, UnitDef};

use super::Section;
use crate::initial_state::initial_state;
use crate::ports;
use crate::quasi_steady::{
    cable_wind_angle, coefficient_table, load_formulation, section_parameter, wind_angle,
    wind_speed, TAU,
};

/// The loads and the relative flow depend on the wind and on (θ, ẋ, ẏ, θ̇).
const FLOW: &[u32] = &[
    vr::U,
    vr::PSI,
    vr::PHI,
    vr::THETA,
    vr::VX,
    vr::VY,
    vr::OMEGA,
];
/// The leading edge R_δ(ψ − θ), δ(ψ − θ).
const REFERENCE: &[u32] = &[vr::PSI, vr::THETA];
const ENERGY_KNOWNS: &[u32] = &[
    vr::X_S,
    vr::Y_S,
    vr::THETA_S,
    vr::X,
    vr::Y,
    vr::THETA,
    vr::VX,
    vr::VY,
    vr::OMEGA,
];
/// The accelerations: every input and state (the mass matrix couples the three DOFs).
const ALL: &[u32] = &[
    vr::U,
    vr::PSI,
    vr::PHI,
    vr::X_S,
    vr::Y_S,
    vr::THETA_S,
    vr::VX_S,
    vr::VY_S,
    vr::OMEGA_S,
    vr::X,
    vr::Y,
    vr::THETA,
    vr::VX,
    vr::VY,
    vr::OMEGA,
];

#[rustfmt::skip]
variables! {
    Section, &INFO, icedsection_physics::section::Tangent, super::SectionTangent;
    // Inputs: the wind (held over a communication step) and the support motion.
    U = 0 => wind_speed("Wind speed U ([S000] Eq. 1); its normal component U sin(phi) blows along (cos psi, sin psi)"),
    PSI = 1 => wind_angle("In-plane wind angle psi, counter-clockwise from +x (mean angle of attack psi - theta)"),
    PHI = 2 => cable_wind_angle("Cable-wind angle phi (90 deg: wind normal to the cable; axial component U cos phi)"),
    X_S = 3 => support_displacement(0, "x_s", "m", "Support displacement x_s (the springs attach to the support; extrapolated with vx_s in a step)"),
    Y_S = 4 => support_displacement(1, "y_s", "m", "Support displacement y_s (extrapolated with vy_s in a step)"),
    THETA_S = 5 => support_displacement(2, "theta_s", "rad", "Support rotation theta_s (extrapolated with omega_s in a step)").display("deg"),
    VX_S = 6 => support_velocity(0, "vx_s", "m/s", "Support velocity dx_s/dt"),
    VY_S = 7 => support_velocity(1, "vy_s", "m/s", "Support velocity dy_s/dt"),
    OMEGA_S = 8 => support_velocity(2, "omega_s", "rad/s", "Support angular velocity dtheta_s/dt"),
    // Outputs: the states, the loads and the flow, the energy, the support reactions.
    X = 10 => state(0, "x", "m", "Displacement x of the rotation centre"),
    Y = 11 => state(1, "y", "m", "Displacement y of the rotation centre"),
    THETA = 12 => state(2, "theta", "rad", "Rotation theta, counter-clockwise").display("deg"),
    VX = 13 => state(3, "vx", "m/s", "Velocity dx/dt"),
    VY = 14 => state(4, "vy", "m/s", "Velocity dy/dt"),
    OMEGA = 15 => state(5, "omega", "rad/s", "Angular velocity dtheta/dt"),
    FX = 16 => load(0, "F_x", "N/m", "Aerodynamic force per unit length along x ([S000] Eq. 11)"),
    FY = 17 => load(1, "F_y", "N/m", "Aerodynamic force per unit length along y ([S000] Eq. 12)"),
    MZ = 18 => load(2, "M_theta", "N.m/m", "Aerodynamic moment per unit length about the rotation centre, counter-clockwise ([S000] Eq. 13)"),
    ALPHA = 19 => V::output("alpha", "rad", "Instantaneous angle of attack psi + beta - theta, wrapped to [-180, 180) deg")
        .display("deg").value(|m| m.outputs.alpha).depends_on(FLOW).tangent(|t| t.alpha),
    U_REL = 20 => V::output("U_rel", "m/s", "Relative wind speed U_R at the reference point ([S000] Eq. 2)")
        .value(|m| m.outputs.u_rel).depends_on(FLOW).tangent(|t| t.flow.u_rel),
    RE = 21 => V::output("Re", "1", "Reynolds number U_R D / nu")
        .value(|m| m.outputs.reynolds).depends_on(FLOW).tangent(|t| t.reynolds),
    ENERGY = 22 => V::output("E_mech", "J/m", "Mechanical energy T + V per unit length, spring energy from the support ([S000] Eqs. 6-7)")
        .value(|m| m.outputs.energy).depends_on(ENERGY_KNOWNS).tangent(|t| t.energy),
    R_X = 23 => reaction(0, "R_x", "N/m", "Reaction on the support along x: k_x (x - x_s) + c_x (vx - vx_s)"),
    R_Y = 24 => reaction(1, "R_y", "N/m", "Reaction on the support along y: k_y (y - y_s) + c_y (vy - vy_s)"),
    R_THETA = 25 => reaction(2, "R_theta", "N.m/m", "Reaction moment on the support: k_theta (theta - theta_s) + c_theta (omega - omega_s)"),
    R_DELTA_NOW = 150 => V::output("R_delta_now", "m", "Reference-point distance R_delta in use (the geometry's leading edge at psi - theta, or R_delta)")
        .value(|m| m.outputs.reference[0]).depends_on(REFERENCE).tangent(|t| t.flow.reference[0]),
    DELTA_NOW = 151 => V::output("delta_now", "rad", "Reference-point angle delta in use (the geometry's leading edge at psi - theta, or delta)")
        .display("deg").value(|m| m.outputs.reference[1]).depends_on(REFERENCE).tangent(|t| t.flow.reference[1]),
    // State derivatives (Model Exchange).
    DER_X = 30 => derivative(0, X, "m/s", "dx/dt (0 when x is locked)", &[VX]),
    DER_Y = 31 => derivative(1, Y, "m/s", "dy/dt (0 when y is locked)", &[VY]),
    DER_THETA = 32 => derivative(2, THETA, "rad/s", "dtheta/dt (0 when theta is locked)", &[OMEGA]),
    DER_VX = 33 => derivative(3, VX, "m/s2", "d(vx)/dt ([S000] Eqs. 8-10)", ALL),
    DER_VY = 34 => derivative(4, VY, "m/s2", "d(vy)/dt ([S000] Eqs. 8-10)", ALL),
    DER_OMEGA = 35 => derivative(5, OMEGA, "rad/s2", "d(omega)/dt ([S000] Eqs. 8-10)", ALL),
    // Structural and aerodynamic parameters.
    MASS = 100 => section_parameter("m", "kg/m", "Mass per unit length m_tot", |p| &mut p.mass).above(0.0),
    INERTIA = 101 => section_parameter("J", "kg.m2/m", "Rotational inertia per unit length about the mass centre", |p| &mut p.inertia).above(0.0),
    DIAMETER = 102 => section_parameter("D", "m", "Reference dimension D of the coefficients (bare cable diameter)", |p| &mut p.diameter).above(0.0),
    RHO = 103 => section_parameter("rho", "kg/m3", "Air density", |p| &mut p.air_density).above(0.0),
    NU = 104 => section_parameter("nu", "m2/s", "Kinematic viscosity of air", |p| &mut p.kinematic_viscosity).above(0.0),
    L_E = 105 => section_parameter("L_e", "m", "Mass-centre offset L_e from the rotation centre ([S000] Eqs. 4-5)", |p| &mut p.eccentricity).min(0.0),
    GAMMA0 = 106 => section_parameter("gamma0", "rad", "Angle of the mass centre at theta = 0, counter-clockwise from +x", |p| &mut p.gamma0).min(-TAU).max(TAU).display("deg"),
    R_DELTA = 107 => section_parameter("R_delta", "m", "Distance R_delta of the aerodynamic reference point ([S000] Eq. 2)", |p| &mut p.r_delta).min(0.0),
    DELTA = 108 => section_parameter("delta", "rad", "Angle delta of the reference point, counter-clockwise from the upstream direction", |p| &mut p.delta).min(-TAU).max(TAU).display("deg"),
    F_X = 109 => section_parameter("f_x", "Hz", "Natural frequency in x (k_x = m omega_x^2)", |p| &mut p.frequency[0]).above(0.0),
    F_Y = 110 => section_parameter("f_y", "Hz", "Natural frequency in y (k_y = m omega_y^2)", |p| &mut p.frequency[1]).above(0.0),
    F_THETA = 111 => section_parameter("f_theta", "Hz", "Natural frequency in theta (k_theta = J omega_theta^2)", |p| &mut p.frequency[2]).above(0.0),
    ZETA_X = 112 => section_parameter("zeta_x", "1", "Structural damping ratio in x (c_x = 2 zeta_x m omega_x)", |p| &mut p.damping_ratio[0]).min(0.0).tunable(),
    ZETA_Y = 113 => section_parameter("zeta_y", "1", "Structural damping ratio in y (c_y = 2 zeta_y m omega_y)", |p| &mut p.damping_ratio[1]).min(0.0).tunable(),
    ZETA_THETA = 114 => section_parameter("zeta_theta", "1", "Structural damping ratio in theta (c_theta = 2 zeta_theta J omega_theta)", |p| &mut p.damping_ratio[2]).min(0.0).tunable(),
    LOCK_X = 120 => lock(0, "lock_x", "Lock x at x0 (1DOF/2DOF variants)"),
    LOCK_Y = 121 => lock(1, "lock_y", "Lock y at y0 (1DOF/2DOF variants)"),
    LOCK_THETA = 122 => lock(2, "lock_theta", "Lock theta at theta0 (2DOF Macdonald-Larose variant)"),
    // Initial state.
    X0 = 130 => initial(0, "x0", "m", "Initial x"),
    Y0 = 131 => initial(1, "y0", "m", "Initial y"),
    THETA0 = 132 => initial(2, "theta0", "rad", "Initial theta").display("deg"),
    VX0 = 133 => initial(3, "vx0", "m/s", "Initial dx/dt"),
    VY0 = 134 => initial(4, "vy0", "m/s", "Initial dy/dt"),
    OMEGA0 = 135 => initial(5, "omega0", "rad/s", "Initial dtheta/dt"),
    // Data and numerics.
    TABLE = 140 => coefficient_table(),
    REL_TOL = 141 => V::rel_tol(1e-6),
    MAX_STEPS = 142 => V::max_steps(100_000),
    MAX_STEP_TIME = 145 => V::max_step_time(),
    GEOMETRY = 143 => V::parameter("geometry_file", "",
        "Section geometry TOML (docs/geometry.md): gives m, J, L_e, gamma0, D and the leading edge R_delta(psi - theta), delta(psi - theta); path, file URI or resources path; empty = none")
        .start("").string(|m| m.geometry.param.clone(), |m, v| { m.geometry.param = v; Ok(()) }),
    LOAD_FORMULATION = 144 => load_formulation(),
}

type V = icedsection_fmi::Variable<Section>;

fn support_displacement(i: usize, name: &str, unit: &'static str, description: &str) -> V {
    V::input(name, unit, description)
        .start(0.0)
        .unbounded()
        .real(
            move |m| m.support.value[i],
            move |m, v| m.support.set_value(i, v),
        )
        .held_by([vr::VX_S, vr::VY_S, vr::OMEGA_S][i])
        .seed(move |d, s| d.support.displacement[i] += s)
}

fn support_velocity(i: usize, name: &str, unit: &'static str, description: &str) -> V {
    V::input(name, unit, description)
        .start(0.0)
        .unbounded()
        .real(
            move |m| m.support.rate[i],
            move |m, v| m.support.set_rate(i, v),
        )
        .seed(move |d, s| d.support.velocity[i] += s)
}

/// State `i` of (x, y, θ, ẋ, ẏ, θ̇), an output.
fn state(i: usize, name: &str, unit: &'static str, description: &str) -> V {
    V::output(name, unit, description)
        .value(move |m| m.state[i])
        .depends_on(&[vr::X + i as u32])
        .seed(move |d, s| d.state[i] += s)
        .tangent(move |t| t.direction.state[i])
}

fn load(i: usize, name: &str, unit: &'static str, description: &str) -> V {
    V::output(name, unit, description)
        .value(move |m| m.outputs.load[i])
        .depends_on(FLOW)
        .tangent(move |t| t.flow.load[i])
}

fn reaction(i: usize, name: &str, unit: &'static str, description: &str) -> V {
    let [q, v] = [vr::X + i as u32, vr::VX + i as u32];
    let [q_s, v_s] = [vr::X_S + i as u32, vr::VX_S + i as u32];
    V::output(name, unit, description)
        .value(move |m| m.outputs.reaction[i])
        .depends_on(&[q_s, v_s, q, v])
        .tangent(move |t| t.reaction[i])
}

fn derivative(i: usize, state: u32, unit: &'static str, description: &str, knowns: &[u32]) -> V {
    V::derivative(state, unit, description)
        .value(move |m| m.outputs.derivative[i])
        .depends_on(knowns)
        .tangent(move |t| t.flow.state_derivative[i])
}

fn lock(i: usize, name: &str, description: &str) -> V {
    V::parameter(name, "", description).start(false).boolean(
        move |m| m.params.locked[i],
        move |m, v| m.params.locked[i] = v,
    )
}

/// The start value of state `i`; before initialisation it is the state too.
fn initial(i: usize, name: &str, unit: &'static str, description: &str) -> V {
    initial_state::<Section>(
        i,
        name,
        unit,
        description,
        |m| &m.initial,
        |m| (&mut m.initial, &mut m.state, m.clock.initialized),
    )
    .unbounded()
}

pub static UNITS: &[UnitDef] = &[
    units::ONE,
    units::M,
    units::S,
    units::M_PER_S,
    units::RAD,
    units::RAD_PER_S,
    units::HZ,
    units::KG_PER_M,
    units::KG_M2_PER_M,
    units::KG_PER_M3,
    units::M2_PER_S,
    units::N_PER_M,
    units::N_M_PER_M,
    units::J_PER_M,
    units::M_PER_S2,
    units::RAD_PER_S2,
];

/// The section's ports: its support (to a SupportTower's top) and its wind.
pub static TERMINALS: &[Terminal] = &[
    Terminal {
        name: "support",
        kind: ports::SUPPORT,
        description: "Attachment point: support motion in, reaction out",
        members: &[
            ("x_s", "x"),
            ("y_s", "y"),
            ("theta_s", "theta"),
            ("vx_s", "vx"),
            ("vy_s", "vy"),
            ("omega_s", "omega"),
            ("R_x", "R_x"),
            ("R_y", "R_y"),
            ("R_theta", "R_theta"),
        ],
    },
    ports::WIND_INPUT,
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "IcedSection",
    model_identifier: "IcedSection",
    guid: "{5b0d6f4e-2c1a-4d8e-9f31-3d0f1cedc002}",
    description: "Quasi-steady 3DOF (x, y, theta) aeroelastic section of an iced cable with \
                  inertia coupling through the mass-centre offset (galloping)",
    version: env!("CARGO_PKG_VERSION"),
    units: UNITS,
    default_experiment: (0.0, 60.0, 1e-6, 0.01),
    terminals: TERMINALS,
    documentation: include_str!("doc.html"),
    resources: &[
        "fmu/resources/iced_conductor_illustrative.csv",
        "fmu/resources/crescent_illustrative.toml",
        "fmu/resources/ring_illustrative.toml",
        "fmu/resources/d_shape_illustrative.toml",
        "fmu/resources/wing_illustrative.toml",
        "fmu/resources/square_prism.toml",
    ],
};
