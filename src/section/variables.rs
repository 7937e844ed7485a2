//! The section FMU's variable table: the single source of truth for `modelDescription.xml`,
//! value-reference dispatch and start values.

use crate::fmi2::model::{
    terminal_kinds, units, ModelInfo, Terminal, UnitDef, Variable, WIND_INPUT_TERMINAL,
};

/// Value references.
pub mod vr {
    // Inputs
    pub const U: u32 = 0;
    pub const PSI: u32 = 1;
    pub const PHI: u32 = 2;
    // Support (attachment point) motion: displacements 3..=5, velocities 6..=8
    pub const X_S: u32 = 3;
    pub const Y_S: u32 = 4;
    pub const THETA_S: u32 = 5;
    pub const VX_S: u32 = 6;
    pub const VY_S: u32 = 7;
    pub const OMEGA_S: u32 = 8;
    // Outputs
    pub const X: u32 = 10;
    pub const Y: u32 = 11;
    pub const THETA: u32 = 12;
    pub const VX: u32 = 13;
    pub const VY: u32 = 14;
    pub const OMEGA: u32 = 15;
    pub const FX: u32 = 16;
    pub const FY: u32 = 17;
    pub const MZ: u32 = 18;
    pub const ALPHA: u32 = 19;
    pub const U_REL: u32 = 20;
    pub const RE: u32 = 21;
    pub const ENERGY: u32 = 22;
    pub const R_X: u32 = 23;
    pub const R_Y: u32 = 24;
    pub const R_THETA: u32 = 25;
    pub const R_DELTA_NOW: u32 = 150;
    // State derivatives der(x) … der(omega) (Model Exchange)
    pub const DER_X: u32 = 30;
    pub const DER_OMEGA: u32 = 35;
    pub const DELTA_NOW: u32 = 151;
    // Real parameters
    pub const MASS: u32 = 100;
    pub const INERTIA: u32 = 101;
    pub const DIAMETER: u32 = 102;
    pub const RHO: u32 = 103;
    pub const NU: u32 = 104;
    pub const L_E: u32 = 105;
    pub const GAMMA0: u32 = 106;
    pub const R_DELTA: u32 = 107;
    pub const DELTA: u32 = 108;
    pub const F_X: u32 = 109;
    pub const F_Y: u32 = 110;
    pub const F_THETA: u32 = 111;
    pub const ZETA_X: u32 = 112;
    pub const ZETA_Y: u32 = 113;
    pub const ZETA_THETA: u32 = 114;
    pub const X0: u32 = 130;
    pub const Y0: u32 = 131;
    pub const THETA0: u32 = 132;
    pub const VX0: u32 = 133;
    pub const VY0: u32 = 134;
    pub const OMEGA0: u32 = 135;
    pub const REL_TOL: u32 = 141;
    // Boolean parameters
    pub const LOCK_X: u32 = 120;
    pub const LOCK_Y: u32 = 121;
    pub const LOCK_THETA: u32 = 122;
    // String parameter
    pub const TABLE: u32 = 140;
    pub const GEOMETRY: u32 = 143;
    // Integer parameters
    pub const MAX_STEPS: u32 = 142;
    pub const LOAD_FORMULATION: u32 = 144;
}

/// The loads and the relative flow depend on the wind and on (θ, ẋ, ẏ, θ̇).
const FLOW_KNOWNS: &[u32] = &[
    vr::U,
    vr::PSI,
    vr::PHI,
    vr::THETA,
    vr::VX,
    vr::VY,
    vr::OMEGA,
];
/// The leading edge R_δ(ψ − θ), δ(ψ − θ).
const REFERENCE_KNOWNS: &[u32] = &[vr::PSI, vr::THETA];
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
const ALL_KNOWNS: &[u32] = &[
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

/// Default start values (also used by [`super::Section`]).
pub const DEFAULT_U: f64 = 10.0;
pub const DEFAULT_PSI: f64 = 0.0;
pub const DEFAULT_PHI: f64 = std::f64::consts::FRAC_PI_2;
pub const DEFAULT_REL_TOL: f64 = 1e-6;
pub const DEFAULT_MAX_STEPS: i32 = 100_000;
/// File name of the bundled coefficient table inside `resources/`.
pub const DEFAULT_TABLE_FILE: &str = "iced_conductor_illustrative.csv";

type V = Variable;

/// The `load_formulation` parameter of every model with quasi-steady loads (section, span).
pub const fn load_formulation_parameter(vr: u32) -> Variable {
    V::integer_parameter("load_formulation", vr, 0,
        "Load magnitude: 0 = seed Eqs. 11-13 (1/2 rho U_R^2 D C; needs |sin phi| >= 0.1 |cos phi| when U > 0), 1 = Macdonald & Larose 2006/2008 (drag along the full relative velocity: 1/2 rho U_R U_NR D C, any phi)")
        .with_min(0.0)
        .with_max(1.0)
}

/// The `coefficient_table` parameter of every model with quasi-steady loads (section, span).
pub const fn coefficient_table_parameter(vr: u32) -> Variable {
    V::string_parameter("coefficient_table", vr, "",
        "Aerodynamic coefficient CSV (alpha_deg, CD, CL, CM[, Re][, phi_deg]): absolute path or file URI; a relative path is resolved in the FMU's resources folder; empty = bundled illustrative table")
}

pub static VARIABLES: &[Variable] = &[
    // --- inputs (held constant over a communication step) ---
    V::input("U", vr::U, DEFAULT_U, "m/s",
        "Wind speed U (seed Eq. 1); its normal component U sin(phi) blows along (cos psi, sin psi)")
        .with_min(0.0),
    V::input("psi", vr::PSI, DEFAULT_PSI, "rad",
        "In-plane wind angle psi, counter-clockwise from +x (mean angle of attack = psi - theta)")
        .with_display("deg"),
    V::input("phi", vr::PHI, DEFAULT_PHI, "rad",
        "Cable-wind angle phi (90 deg: wind normal to the cable; axial component U cos(phi))")
        .with_display("deg"),
    // --- support motion (coupling port; zero = springs attached to ground, the seed's case) ---
    V::input("x_s", vr::X_S, 0.0, "m",
        "Support displacement x_s: the springs and dampers attach to the support (within a step extrapolated with vx_s)"),
    V::input("y_s", vr::Y_S, 0.0, "m", "Support displacement y_s (within a step extrapolated with vy_s)"),
    V::input("theta_s", vr::THETA_S, 0.0, "rad",
        "Support rotation theta_s (within a step extrapolated with omega_s)")
        .with_display("deg"),
    V::input("vx_s", vr::VX_S, 0.0, "m/s", "Support velocity dx_s/dt"),
    V::input("vy_s", vr::VY_S, 0.0, "m/s", "Support velocity dy_s/dt"),
    V::input("omega_s", vr::OMEGA_S, 0.0, "rad/s", "Support angular velocity dtheta_s/dt"),
    // --- outputs ---
    V::output("x", vr::X, "m", "Displacement x of the rotation centre").with_dependencies(&[vr::X]),
    V::output("y", vr::Y, "m", "Displacement y of the rotation centre").with_dependencies(&[vr::Y]),
    V::output("theta", vr::THETA, "rad", "Rotation theta, counter-clockwise").with_display("deg")
        .with_dependencies(&[vr::THETA]),
    V::output("vx", vr::VX, "m/s", "Velocity dx/dt").with_dependencies(&[vr::VX]),
    V::output("vy", vr::VY, "m/s", "Velocity dy/dt").with_dependencies(&[vr::VY]),
    V::output("omega", vr::OMEGA, "rad/s", "Angular velocity dtheta/dt").with_dependencies(&[vr::OMEGA]),
    V::output("F_x", vr::FX, "N/m", "Aerodynamic force per unit length along x (seed Eq. 11)")
        .with_dependencies(FLOW_KNOWNS),
    V::output("F_y", vr::FY, "N/m", "Aerodynamic force per unit length along y (seed Eq. 12)")
        .with_dependencies(FLOW_KNOWNS),
    V::output("M_theta", vr::MZ, "N.m/m",
        "Aerodynamic moment per unit length about the rotation centre, counter-clockwise (seed Eq. 13)")
        .with_dependencies(FLOW_KNOWNS),
    V::output("alpha", vr::ALPHA, "rad",
        "Instantaneous angle of attack alpha = psi + beta - theta, wrapped to [-180, 180) deg")
        .with_display("deg")
        .with_dependencies(FLOW_KNOWNS),
    V::output("U_rel", vr::U_REL, "m/s", "Relative wind speed U_R at the reference point (seed Eq. 2)")
        .with_dependencies(FLOW_KNOWNS),
    V::output("Re", vr::RE, "1", "Reynolds number Re_R = U_R D / nu").with_dependencies(FLOW_KNOWNS),
    V::output("E_mech", vr::ENERGY, "J/m",
        "Mechanical energy T + V per unit length, spring energy measured from the support (seed Eqs. 6-7)")
        .with_dependencies(ENERGY_KNOWNS),
    V::output("R_x", vr::R_X, "N/m", "Reaction on the support along x: k_x (x - x_s) + c_x (vx - vx_s)")
        .with_dependencies(&[vr::X_S, vr::VX_S, vr::X, vr::VX]),
    V::output("R_y", vr::R_Y, "N/m", "Reaction on the support along y: k_y (y - y_s) + c_y (vy - vy_s)")
        .with_dependencies(&[vr::Y_S, vr::VY_S, vr::Y, vr::VY]),
    V::output("R_theta", vr::R_THETA, "N.m/m",
        "Reaction moment on the support: k_theta (theta - theta_s) + c_theta (omega - omega_s)")
        .with_dependencies(&[vr::THETA_S, vr::OMEGA_S, vr::THETA, vr::OMEGA]),
    V::output("R_delta_now", vr::R_DELTA_NOW, "m",
        "Reference-point distance R_delta in use: the geometry's leading edge at the angle of attack psi - theta, or the constant R_delta")
        .with_dependencies(REFERENCE_KNOWNS),
    V::output("delta_now", vr::DELTA_NOW, "rad",
        "Reference-point angle delta in use, counter-clockwise from upstream: the geometry's leading edge at psi - theta, or the constant delta")
        .with_display("deg")
        .with_dependencies(REFERENCE_KNOWNS),
    // --- state derivatives (Model Exchange) ---
    V::derivative("der(x)", vr::DER_X, vr::X, "m/s", "dx/dt (0 when x is locked)")
        .with_dependencies(&[vr::VX]),
    V::derivative("der(y)", vr::DER_X + 1, vr::Y, "m/s", "dy/dt (0 when y is locked)")
        .with_dependencies(&[vr::VY]),
    V::derivative("der(theta)", vr::DER_X + 2, vr::THETA, "rad/s", "dtheta/dt (0 when theta is locked)")
        .with_dependencies(&[vr::OMEGA]),
    V::derivative("der(vx)", vr::DER_X + 3, vr::VX, "m/s2", "d(vx)/dt (seed Eqs. 8-10)")
        .with_dependencies(ALL_KNOWNS),
    V::derivative("der(vy)", vr::DER_X + 4, vr::VY, "m/s2", "d(vy)/dt (seed Eqs. 8-10)")
        .with_dependencies(ALL_KNOWNS),
    V::derivative("der(omega)", vr::DER_OMEGA, vr::OMEGA, "rad/s2", "d(omega)/dt (seed Eqs. 8-10)")
        .with_dependencies(ALL_KNOWNS),
    // --- structural and aerodynamic parameters ---
    V::parameter("m", vr::MASS, 1.8, "kg/m", "Mass per unit length m_tot (> 0)"),
    V::parameter("J", vr::INERTIA, 2.0e-4, "kg.m2/m",
        "Rotational inertia per unit length about the mass centre (> 0)"),
    V::parameter("D", vr::DIAMETER, 0.0286, "m",
        "Reference dimension D of the coefficients (bare cable diameter, > 0)"),
    V::parameter("rho", vr::RHO, 1.25, "kg/m3", "Air density (> 0)"),
    V::parameter("nu", vr::NU, 1.5e-5, "m2/s", "Kinematic viscosity of air (> 0)"),
    V::parameter("L_e", vr::L_E, 0.0, "m",
        "Mass-centre offset L_e from the rotation centre (seed Eqs. 4-5, >= 0)"),
    V::parameter("gamma0", vr::GAMMA0, 0.0, "rad",
        "Angle of the mass centre at theta = 0, counter-clockwise from +x")
        .with_display("deg"),
    V::parameter("R_delta", vr::R_DELTA, 0.0143, "m",
        "Distance R_delta of the aerodynamic reference point (seed Eq. 2, >= 0)"),
    V::parameter("delta", vr::DELTA, 0.0, "rad",
        "Angle delta of the reference point, counter-clockwise from the upstream direction")
        .with_display("deg"),
    V::parameter("f_x", vr::F_X, 1.0, "Hz", "Natural frequency in x (k_x = m omega_x^2)"),
    V::parameter("f_y", vr::F_Y, 1.0, "Hz", "Natural frequency in y (k_y = m omega_y^2)"),
    V::parameter("f_theta", vr::F_THETA, 1.3, "Hz", "Natural frequency in theta (k_theta = J omega_theta^2)"),
    V::parameter("zeta_x", vr::ZETA_X, 0.005, "1",
        "Structural damping ratio in x (c_x = 2 zeta_x m omega_x)")
        .tunable(),
    V::parameter("zeta_y", vr::ZETA_Y, 0.005, "1",
        "Structural damping ratio in y (c_y = 2 zeta_y m omega_y)")
        .tunable(),
    V::parameter("zeta_theta", vr::ZETA_THETA, 0.005, "1",
        "Structural damping ratio in theta (c_theta = 2 zeta_theta J omega_theta)")
        .tunable(),
    V::boolean_parameter("lock_x", vr::LOCK_X, false, "Lock x at x0 (1DOF/2DOF variants)"),
    V::boolean_parameter("lock_y", vr::LOCK_Y, false, "Lock y at y0 (1DOF/2DOF variants)"),
    V::boolean_parameter("lock_theta", vr::LOCK_THETA, false,
        "Lock theta at theta0 (2DOF Macdonald-Larose variant)"),
    // --- initial state ---
    V::parameter("x0", vr::X0, 0.0, "m", "Initial x"),
    V::parameter("y0", vr::Y0, 0.0, "m", "Initial y"),
    V::parameter("theta0", vr::THETA0, 0.0, "rad", "Initial theta").with_display("deg"),
    V::parameter("vx0", vr::VX0, 0.0, "m/s", "Initial dx/dt"),
    V::parameter("vy0", vr::VY0, 0.0, "m/s", "Initial dy/dt"),
    V::parameter("omega0", vr::OMEGA0, 0.0, "rad/s", "Initial dtheta/dt"),
    // --- data and numerics ---
    coefficient_table_parameter(vr::TABLE),
    V::string_parameter("geometry_file", vr::GEOMETRY, "",
        "Section geometry TOML (conductor and ice shape, docs/geometry.md); when given, m, J, L_e, gamma0 and D come from it (an explicit value that differs is an error naming both) and R_delta, delta become the leading edge as functions of the angle of attack psi - theta; absolute path or file URI, a relative path is resolved in the FMU's resources folder; empty = none"),
    V::rel_tol(vr::REL_TOL, DEFAULT_REL_TOL),
    V::max_steps(vr::MAX_STEPS, DEFAULT_MAX_STEPS),
    load_formulation_parameter(vr::LOAD_FORMULATION),
];

pub static UNITS: &[UnitDef] = &[
    units::ONE,
    units::M,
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
        kind: terminal_kinds::SUPPORT,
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
    WIND_INPUT_TERMINAL,
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "IcedSection",
    model_identifier: "IcedSection",
    guid: "{5b0d6f4e-2c1a-4d8e-9f31-3d0f1cedc002}",
    description: "Quasi-steady 3DOF (x, y, theta) aeroelastic section model of an iced cable \
                  with inertia coupling through the mass-centre offset (galloping)",
    version: env!("CARGO_PKG_VERSION"),
    variables: VARIABLES,
    units: UNITS,
    default_experiment: (0.0, 60.0, 1e-6, 0.01),
    model_exchange: true,
    terminals: TERMINALS,
};
