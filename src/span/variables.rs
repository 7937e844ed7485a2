//! The cable-span FMU's variable table: the single source of truth for `modelDescription.xml`,
//! value-reference dispatch, start values and the docs' variable table.

use crate::fmi2::model::{
    terminal_kinds, units, ModelInfo, Terminal, UnitDef, Variable, WIND_INPUT_TERMINAL,
};
use crate::physics::span::MAX_MODES;
use crate::section::variables::{coefficient_table_parameter, load_formulation_parameter};

/// Value references.
pub mod vr {
    // Inputs: wind, then each end's displacement (X, Y, Z) and velocity (global frame)
    pub const U: u32 = 0;
    pub const PSI: u32 = 1;
    pub const PHI: u32 = 2;
    pub const X_A: u32 = 10;
    pub const Y_A: u32 = 11;
    pub const Z_A: u32 = 12;
    pub const VX_A: u32 = 13;
    pub const VY_A: u32 = 14;
    pub const VZ_A: u32 = 15;
    pub const X_B: u32 = 20;
    pub const Y_B: u32 = 21;
    pub const Z_B: u32 = 22;
    pub const VX_B: u32 = 23;
    pub const VY_B: u32 = 24;
    pub const VZ_B: u32 = 25;
    // Outputs: stations (x, y, theta) k at 100 + 3 (k - 1)
    pub const STATION: u32 = 100;
    pub const TENSION_INCREMENT: u32 = 110;
    pub const TENSION: u32 = 111;
    pub const ENERGY: u32 = 112;
    pub const F_A: u32 = 120;
    pub const F_B: u32 = 123;
    pub const Q_IN: u32 = 130;
    pub const Q_OUT: u32 = 140;
    pub const Q_TW: u32 = 150;
    // Model Exchange states: amplitudes a_in/out/tw_k at 300 + 10 family + k − 1, momenta
    // p_* at 330 + …, and their derivatives at 400 + … (amplitudes) and 430 + … (momenta)
    pub const A_IN: u32 = 300;
    pub const P_IN: u32 = 330;
    pub const DER_A_IN: u32 = 400;
    pub const DER_P_IN: u32 = 430;
    // Real parameters
    pub const LENGTH: u32 = 200;
    pub const CHORD_ANGLE: u32 = 201;
    pub const T0: u32 = 202;
    pub const SAG: u32 = 203;
    pub const EA: u32 = 204;
    pub const GJ: u32 = 205;
    pub const GRAVITY: u32 = 206;
    pub const MASS: u32 = 210;
    pub const INERTIA: u32 = 211;
    pub const DIAMETER: u32 = 212;
    pub const RHO: u32 = 213;
    pub const NU: u32 = 214;
    pub const L_E: u32 = 215;
    pub const GAMMA0: u32 = 216;
    pub const R_DELTA: u32 = 217;
    pub const DELTA: u32 = 218;
    pub const THETA_REF: u32 = 219;
    pub const ZETA_IN: u32 = 220;
    pub const ZETA_OUT: u32 = 221;
    pub const ZETA_TWIST: u32 = 222;
    pub const Z_A_GROUND: u32 = 240;
    pub const Z_REF: u32 = 241;
    pub const ALPHA_PROFILE: u32 = 242;
    pub const S_1: u32 = 250;
    pub const S_3: u32 = 252;
    pub const Q_IN1_0: u32 = 260;
    pub const Q_OUT1_0: u32 = 261;
    pub const Q_TW1_0: u32 = 262;
    pub const REL_TOL: u32 = 271;
    // Integer parameters
    pub const N_IN: u32 = 230;
    pub const N_OUT: u32 = 231;
    pub const N_TWIST: u32 = 232;
    pub const N_GAUSS: u32 = 233;
    // Boolean parameter
    pub const TWIST_QUASI_STATIC: u32 = 234;
    pub const MAX_STEPS: u32 = 272;
    pub const LOAD_FORMULATION: u32 = 235;
    // String parameter
    pub const TABLE: u32 = 270;
}

const _: () = assert!(MAX_MODES == 10, "one q_* output per mode: update the table");

const DISPLACEMENTS: &[u32] = &[vr::X_A, vr::Y_A, vr::Z_A, vr::X_B, vr::Y_B, vr::Z_B];
/// A quasi-static twist (twist_quasi_static = true) follows the aerodynamic moment at once, so
/// the twist outputs and the energy may depend on every input; with the default dynamic twist
/// they are states. ModelStructure is fixed for every parameter value, so it lists the superset.
#[rustfmt::skip]
const ALL_INPUTS: &[u32] = &[
    vr::U, vr::PSI, vr::PHI,
    vr::X_A, vr::Y_A, vr::Z_A, vr::VX_A, vr::VY_A, vr::VZ_A,
    vr::X_B, vr::Y_B, vr::Z_B, vr::VX_B, vr::VY_B, vr::VZ_B,
];

/// The value references of the 60 declared states: 30 amplitudes, then 30 momenta.
pub const STATES: [u32; 6 * MAX_MODES] = {
    let mut s = [0; 6 * MAX_MODES];
    let mut i = 0;
    while i < 6 * MAX_MODES {
        s[i] = vr::A_IN + i as u32;
        i += 1;
    }
    s
};
/// The direct dependencies of der(a_*) = M⁻¹ (p − B v_qs): the momenta and the end velocities
/// (the mass matrix couples the families through the eccentricity).
const DER_A_DEPENDENCIES: &[u32] = &{
    let mut d = [0; 3 * MAX_MODES + 6];
    let mut i = 0;
    while i < 3 * MAX_MODES {
        d[i] = vr::P_IN + i as u32;
        i += 1;
    }
    let v = [vr::VX_A, vr::VY_A, vr::VZ_A, vr::VX_B, vr::VY_B, vr::VZ_B];
    while i < 3 * MAX_MODES + 6 {
        d[i] = v[i - 3 * MAX_MODES];
        i += 1;
    }
    d
};
/// Every input and state: the direct dependencies of the momenta's rates and of the outputs
/// (through the rates and, for a quasi-static twist, the torque balance). ModelStructure is fixed
/// for every parameter value, so it lists the superset.
const INPUTS_AND_STATES: &[u32] = &{
    let mut d = [0; 15 + 6 * MAX_MODES];
    let mut i = 0;
    while i < 15 {
        d[i] = ALL_INPUTS[i];
        i += 1;
    }
    while i < 15 + 6 * MAX_MODES {
        d[i] = STATES[i - 15];
        i += 1;
    }
    d
};
/// Displacements and amplitudes: the direct dependencies of the translations, the tension
/// increment and the end forces.
const DISPLACEMENTS_AND_AMPLITUDES: &[u32] = &{
    let mut d = [0; 6 + 2 * MAX_MODES];
    let mut i = 0;
    while i < 6 {
        d[i] = DISPLACEMENTS[i];
        i += 1;
    }
    while i < 6 + 2 * MAX_MODES {
        d[i] = vr::A_IN + (i - 6) as u32;
        i += 1;
    }
    d
};

pub const DEFAULT_REL_TOL: f64 = 1e-6;
/// The mass centre below the axis in the reference configuration (ice hanging under the cable).
pub const DEFAULT_GAMMA0: f64 = -std::f64::consts::FRAC_PI_2;
pub const DEFAULT_MAX_STEPS: i32 = 100_000;
pub const DEFAULT_STATIONS: [f64; 3] = [0.25, 0.5, 0.75];

type V = Variable;

#[rustfmt::skip]
pub static VARIABLES: &[Variable] = &[
    // --- inputs ---
    V::input("U", vr::U, 10.0, "m/s",
        "Wind speed U at the reference height z_ref; its component U sin(phi) normal to the chord blows along (cos psi, sin psi) in the section plane")
        .with_min(0.0),
    V::input("psi", vr::PSI, 0.0, "rad",
        "In-plane wind angle psi, counter-clockwise from +x = horizontal across the line (0: wind normal to the line's vertical plane)")
        .with_display("deg"),
    V::input("phi", vr::PHI, std::f64::consts::FRAC_PI_2, "rad",
        "Cable-wind angle phi between the wind and the chord (90 deg: normal to the cable)")
        .with_display("deg"),
    V::input("X_A", vr::X_A, 0.0, "m", "Displacement of end A along X (horizontal, along the line towards B); within a step extrapolated with vX_A"),
    V::input("Y_A", vr::Y_A, 0.0, "m", "Displacement of end A along Y (horizontal, across the line)"),
    V::input("Z_A", vr::Z_A, 0.0, "m", "Displacement of end A along Z (up)"),
    V::input("vX_A", vr::VX_A, 0.0, "m/s", "Velocity of end A along X"),
    V::input("vY_A", vr::VY_A, 0.0, "m/s", "Velocity of end A along Y"),
    V::input("vZ_A", vr::VZ_A, 0.0, "m/s", "Velocity of end A along Z"),
    V::input("X_B", vr::X_B, 0.0, "m", "Displacement of end B along X; within a step extrapolated with vX_B"),
    V::input("Y_B", vr::Y_B, 0.0, "m", "Displacement of end B along Y"),
    V::input("Z_B", vr::Z_B, 0.0, "m", "Displacement of end B along Z"),
    V::input("vX_B", vr::VX_B, 0.0, "m/s", "Velocity of end B along X"),
    V::input("vY_B", vr::VY_B, 0.0, "m/s", "Velocity of end B along Y"),
    V::input("vZ_B", vr::VZ_B, 0.0, "m/s", "Velocity of end B along Z"),
    // --- outputs ---
    V::output("x_1", vr::STATION, "m", "Out-of-plane displacement x at station 1 (s_1 of the span) from the static profile")
        .with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("y_1", vr::STATION + 1, "m", "In-plane displacement y (normal to the chord) at station 1 from the static profile")
        .with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("theta_1", vr::STATION + 2, "rad", "Twist at station 1 from the reference configuration").with_display("deg")
        .with_dependencies(INPUTS_AND_STATES),
    V::output("x_2", vr::STATION + 3, "m", "Out-of-plane displacement x at station 2 (s_2)").with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("y_2", vr::STATION + 4, "m", "In-plane displacement y at station 2").with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("theta_2", vr::STATION + 5, "rad", "Twist at station 2").with_display("deg").with_dependencies(INPUTS_AND_STATES),
    V::output("x_3", vr::STATION + 6, "m", "Out-of-plane displacement x at station 3 (s_3)").with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("y_3", vr::STATION + 7, "m", "In-plane displacement y at station 3").with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("theta_3", vr::STATION + 8, "rad", "Twist at station 3").with_display("deg").with_dependencies(INPUTS_AND_STATES),
    V::output("h", vr::TENSION_INCREMENT, "N",
        "Dynamic tension increment h = (EA/L_e) (int Y0' y' + 1/2 int (x'^2 + y'^2) + chord stretch)")
        .with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("T_total", vr::TENSION, "N", "Chord tension at mid-span T + h").with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("E_mech", vr::ENERGY, "J",
        "Mechanical energy of the span (kinetic + elastic + gravity of the offset mass) relative to the reference configuration")
        .with_dependencies(INPUTS_AND_STATES),
    V::output("F_A_X", vr::F_A, "N", "Force the span puts on the support at end A along X (static + dynamic)")
        .with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("F_A_Y", vr::F_A + 1, "N", "Force on the support at end A along Y").with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("F_A_Z", vr::F_A + 2, "N", "Force on the support at end A along Z (negative: the weight it carries)")
        .with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("F_B_X", vr::F_B, "N", "Force the span puts on the support at end B along X (static + dynamic)")
        .with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("F_B_Y", vr::F_B + 1, "N", "Force on the support at end B along Y").with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("F_B_Z", vr::F_B + 2, "N", "Force on the support at end B along Z").with_dependencies(DISPLACEMENTS_AND_AMPLITUDES),
    V::output("q_in_1", vr::Q_IN, "m", "Amplitude of in-plane sine mode 1 (0 when not modelled)").with_dependencies(&[vr::A_IN]),
    V::output("q_in_2", vr::Q_IN + 1, "m", "Amplitude of in-plane sine mode 2 (0 when not modelled)").with_dependencies(&[vr::A_IN + 1]),
    V::output("q_in_3", vr::Q_IN + 2, "m", "Amplitude of in-plane sine mode 3 (0 when not modelled)").with_dependencies(&[vr::A_IN + 2]),
    V::output("q_in_4", vr::Q_IN + 3, "m", "Amplitude of in-plane sine mode 4 (0 when not modelled)").with_dependencies(&[vr::A_IN + 3]),
    V::output("q_in_5", vr::Q_IN + 4, "m", "Amplitude of in-plane sine mode 5 (0 when not modelled)").with_dependencies(&[vr::A_IN + 4]),
    V::output("q_in_6", vr::Q_IN + 5, "m", "Amplitude of in-plane sine mode 6 (0 when not modelled)").with_dependencies(&[vr::A_IN + 5]),
    V::output("q_in_7", vr::Q_IN + 6, "m", "Amplitude of in-plane sine mode 7 (0 when not modelled)").with_dependencies(&[vr::A_IN + 6]),
    V::output("q_in_8", vr::Q_IN + 7, "m", "Amplitude of in-plane sine mode 8 (0 when not modelled)").with_dependencies(&[vr::A_IN + 7]),
    V::output("q_in_9", vr::Q_IN + 8, "m", "Amplitude of in-plane sine mode 9 (0 when not modelled)").with_dependencies(&[vr::A_IN + 8]),
    V::output("q_in_10", vr::Q_IN + 9, "m", "Amplitude of in-plane sine mode 10 (0 when not modelled)").with_dependencies(&[vr::A_IN + 9]),
    V::output("q_out_1", vr::Q_OUT, "m", "Amplitude of out-of-plane sine mode 1 (0 when not modelled)").with_dependencies(&[vr::A_IN + 10]),
    V::output("q_out_2", vr::Q_OUT + 1, "m", "Amplitude of out-of-plane sine mode 2 (0 when not modelled)").with_dependencies(&[vr::A_IN + 11]),
    V::output("q_out_3", vr::Q_OUT + 2, "m", "Amplitude of out-of-plane sine mode 3 (0 when not modelled)").with_dependencies(&[vr::A_IN + 12]),
    V::output("q_out_4", vr::Q_OUT + 3, "m", "Amplitude of out-of-plane sine mode 4 (0 when not modelled)").with_dependencies(&[vr::A_IN + 13]),
    V::output("q_out_5", vr::Q_OUT + 4, "m", "Amplitude of out-of-plane sine mode 5 (0 when not modelled)").with_dependencies(&[vr::A_IN + 14]),
    V::output("q_out_6", vr::Q_OUT + 5, "m", "Amplitude of out-of-plane sine mode 6 (0 when not modelled)").with_dependencies(&[vr::A_IN + 15]),
    V::output("q_out_7", vr::Q_OUT + 6, "m", "Amplitude of out-of-plane sine mode 7 (0 when not modelled)").with_dependencies(&[vr::A_IN + 16]),
    V::output("q_out_8", vr::Q_OUT + 7, "m", "Amplitude of out-of-plane sine mode 8 (0 when not modelled)").with_dependencies(&[vr::A_IN + 17]),
    V::output("q_out_9", vr::Q_OUT + 8, "m", "Amplitude of out-of-plane sine mode 9 (0 when not modelled)").with_dependencies(&[vr::A_IN + 18]),
    V::output("q_out_10", vr::Q_OUT + 9, "m", "Amplitude of out-of-plane sine mode 10 (0 when not modelled)").with_dependencies(&[vr::A_IN + 19]),
    V::output("q_tw_1", vr::Q_TW, "rad", "Amplitude of twist sine mode 1 (0 when not modelled)").with_display("deg").with_dependencies(INPUTS_AND_STATES),
    V::output("q_tw_2", vr::Q_TW + 1, "rad", "Amplitude of twist sine mode 2 (0 when not modelled)").with_display("deg").with_dependencies(INPUTS_AND_STATES),
    V::output("q_tw_3", vr::Q_TW + 2, "rad", "Amplitude of twist sine mode 3 (0 when not modelled)").with_display("deg").with_dependencies(INPUTS_AND_STATES),
    V::output("q_tw_4", vr::Q_TW + 3, "rad", "Amplitude of twist sine mode 4 (0 when not modelled)").with_display("deg").with_dependencies(INPUTS_AND_STATES),
    V::output("q_tw_5", vr::Q_TW + 4, "rad", "Amplitude of twist sine mode 5 (0 when not modelled)").with_display("deg").with_dependencies(INPUTS_AND_STATES),
    V::output("q_tw_6", vr::Q_TW + 5, "rad", "Amplitude of twist sine mode 6 (0 when not modelled)").with_display("deg").with_dependencies(INPUTS_AND_STATES),
    V::output("q_tw_7", vr::Q_TW + 6, "rad", "Amplitude of twist sine mode 7 (0 when not modelled)").with_display("deg").with_dependencies(INPUTS_AND_STATES),
    V::output("q_tw_8", vr::Q_TW + 7, "rad", "Amplitude of twist sine mode 8 (0 when not modelled)").with_display("deg").with_dependencies(INPUTS_AND_STATES),
    V::output("q_tw_9", vr::Q_TW + 8, "rad", "Amplitude of twist sine mode 9 (0 when not modelled)").with_display("deg").with_dependencies(INPUTS_AND_STATES),
    V::output("q_tw_10", vr::Q_TW + 9, "rad", "Amplitude of twist sine mode 10 (0 when not modelled)").with_display("deg").with_dependencies(INPUTS_AND_STATES),
    // --- Model Exchange: 60 declared states (amplitudes, then momenta; each family 10 modes) ---
    V::state("a_in_1", vr::A_IN, "m", "State: amplitude of in-plane mode 1 (0 and constant when not modelled)"),
    V::state("a_in_2", vr::A_IN + 1, "m", "State: amplitude of in-plane mode 2 (0 and constant when not modelled)"),
    V::state("a_in_3", vr::A_IN + 2, "m", "State: amplitude of in-plane mode 3 (0 and constant when not modelled)"),
    V::state("a_in_4", vr::A_IN + 3, "m", "State: amplitude of in-plane mode 4 (0 and constant when not modelled)"),
    V::state("a_in_5", vr::A_IN + 4, "m", "State: amplitude of in-plane mode 5 (0 and constant when not modelled)"),
    V::state("a_in_6", vr::A_IN + 5, "m", "State: amplitude of in-plane mode 6 (0 and constant when not modelled)"),
    V::state("a_in_7", vr::A_IN + 6, "m", "State: amplitude of in-plane mode 7 (0 and constant when not modelled)"),
    V::state("a_in_8", vr::A_IN + 7, "m", "State: amplitude of in-plane mode 8 (0 and constant when not modelled)"),
    V::state("a_in_9", vr::A_IN + 8, "m", "State: amplitude of in-plane mode 9 (0 and constant when not modelled)"),
    V::state("a_in_10", vr::A_IN + 9, "m", "State: amplitude of in-plane mode 10 (0 and constant when not modelled)"),
    V::state("a_out_1", vr::A_IN + 10, "m", "State: amplitude of out-of-plane mode 1 (0 and constant when not modelled)"),
    V::state("a_out_2", vr::A_IN + 11, "m", "State: amplitude of out-of-plane mode 2 (0 and constant when not modelled)"),
    V::state("a_out_3", vr::A_IN + 12, "m", "State: amplitude of out-of-plane mode 3 (0 and constant when not modelled)"),
    V::state("a_out_4", vr::A_IN + 13, "m", "State: amplitude of out-of-plane mode 4 (0 and constant when not modelled)"),
    V::state("a_out_5", vr::A_IN + 14, "m", "State: amplitude of out-of-plane mode 5 (0 and constant when not modelled)"),
    V::state("a_out_6", vr::A_IN + 15, "m", "State: amplitude of out-of-plane mode 6 (0 and constant when not modelled)"),
    V::state("a_out_7", vr::A_IN + 16, "m", "State: amplitude of out-of-plane mode 7 (0 and constant when not modelled)"),
    V::state("a_out_8", vr::A_IN + 17, "m", "State: amplitude of out-of-plane mode 8 (0 and constant when not modelled)"),
    V::state("a_out_9", vr::A_IN + 18, "m", "State: amplitude of out-of-plane mode 9 (0 and constant when not modelled)"),
    V::state("a_out_10", vr::A_IN + 19, "m", "State: amplitude of out-of-plane mode 10 (0 and constant when not modelled)"),
    V::state("a_tw_1", vr::A_IN + 20, "rad", "State: amplitude of twist mode 1 (0 and constant when not modelled)"),
    V::state("a_tw_2", vr::A_IN + 21, "rad", "State: amplitude of twist mode 2 (0 and constant when not modelled)"),
    V::state("a_tw_3", vr::A_IN + 22, "rad", "State: amplitude of twist mode 3 (0 and constant when not modelled)"),
    V::state("a_tw_4", vr::A_IN + 23, "rad", "State: amplitude of twist mode 4 (0 and constant when not modelled)"),
    V::state("a_tw_5", vr::A_IN + 24, "rad", "State: amplitude of twist mode 5 (0 and constant when not modelled)"),
    V::state("a_tw_6", vr::A_IN + 25, "rad", "State: amplitude of twist mode 6 (0 and constant when not modelled)"),
    V::state("a_tw_7", vr::A_IN + 26, "rad", "State: amplitude of twist mode 7 (0 and constant when not modelled)"),
    V::state("a_tw_8", vr::A_IN + 27, "rad", "State: amplitude of twist mode 8 (0 and constant when not modelled)"),
    V::state("a_tw_9", vr::A_IN + 28, "rad", "State: amplitude of twist mode 9 (0 and constant when not modelled)"),
    V::state("a_tw_10", vr::A_IN + 29, "rad", "State: amplitude of twist mode 10 (0 and constant when not modelled)"),
    V::state("p_in_1", vr::P_IN, "N.s", "State: generalised momentum of in-plane mode 1 (0 and constant when not modelled)"),
    V::state("p_in_2", vr::P_IN + 1, "N.s", "State: generalised momentum of in-plane mode 2 (0 and constant when not modelled)"),
    V::state("p_in_3", vr::P_IN + 2, "N.s", "State: generalised momentum of in-plane mode 3 (0 and constant when not modelled)"),
    V::state("p_in_4", vr::P_IN + 3, "N.s", "State: generalised momentum of in-plane mode 4 (0 and constant when not modelled)"),
    V::state("p_in_5", vr::P_IN + 4, "N.s", "State: generalised momentum of in-plane mode 5 (0 and constant when not modelled)"),
    V::state("p_in_6", vr::P_IN + 5, "N.s", "State: generalised momentum of in-plane mode 6 (0 and constant when not modelled)"),
    V::state("p_in_7", vr::P_IN + 6, "N.s", "State: generalised momentum of in-plane mode 7 (0 and constant when not modelled)"),
    V::state("p_in_8", vr::P_IN + 7, "N.s", "State: generalised momentum of in-plane mode 8 (0 and constant when not modelled)"),
    V::state("p_in_9", vr::P_IN + 8, "N.s", "State: generalised momentum of in-plane mode 9 (0 and constant when not modelled)"),
    V::state("p_in_10", vr::P_IN + 9, "N.s", "State: generalised momentum of in-plane mode 10 (0 and constant when not modelled)"),
    V::state("p_out_1", vr::P_IN + 10, "N.s", "State: generalised momentum of out-of-plane mode 1 (0 and constant when not modelled)"),
    V::state("p_out_2", vr::P_IN + 11, "N.s", "State: generalised momentum of out-of-plane mode 2 (0 and constant when not modelled)"),
    V::state("p_out_3", vr::P_IN + 12, "N.s", "State: generalised momentum of out-of-plane mode 3 (0 and constant when not modelled)"),
    V::state("p_out_4", vr::P_IN + 13, "N.s", "State: generalised momentum of out-of-plane mode 4 (0 and constant when not modelled)"),
    V::state("p_out_5", vr::P_IN + 14, "N.s", "State: generalised momentum of out-of-plane mode 5 (0 and constant when not modelled)"),
    V::state("p_out_6", vr::P_IN + 15, "N.s", "State: generalised momentum of out-of-plane mode 6 (0 and constant when not modelled)"),
    V::state("p_out_7", vr::P_IN + 16, "N.s", "State: generalised momentum of out-of-plane mode 7 (0 and constant when not modelled)"),
    V::state("p_out_8", vr::P_IN + 17, "N.s", "State: generalised momentum of out-of-plane mode 8 (0 and constant when not modelled)"),
    V::state("p_out_9", vr::P_IN + 18, "N.s", "State: generalised momentum of out-of-plane mode 9 (0 and constant when not modelled)"),
    V::state("p_out_10", vr::P_IN + 19, "N.s", "State: generalised momentum of out-of-plane mode 10 (0 and constant when not modelled)"),
    V::state("p_tw_1", vr::P_IN + 20, "N.m.s", "State: generalised momentum of twist mode 1 (0 and constant when not modelled)"),
    V::state("p_tw_2", vr::P_IN + 21, "N.m.s", "State: generalised momentum of twist mode 2 (0 and constant when not modelled)"),
    V::state("p_tw_3", vr::P_IN + 22, "N.m.s", "State: generalised momentum of twist mode 3 (0 and constant when not modelled)"),
    V::state("p_tw_4", vr::P_IN + 23, "N.m.s", "State: generalised momentum of twist mode 4 (0 and constant when not modelled)"),
    V::state("p_tw_5", vr::P_IN + 24, "N.m.s", "State: generalised momentum of twist mode 5 (0 and constant when not modelled)"),
    V::state("p_tw_6", vr::P_IN + 25, "N.m.s", "State: generalised momentum of twist mode 6 (0 and constant when not modelled)"),
    V::state("p_tw_7", vr::P_IN + 26, "N.m.s", "State: generalised momentum of twist mode 7 (0 and constant when not modelled)"),
    V::state("p_tw_8", vr::P_IN + 27, "N.m.s", "State: generalised momentum of twist mode 8 (0 and constant when not modelled)"),
    V::state("p_tw_9", vr::P_IN + 28, "N.m.s", "State: generalised momentum of twist mode 9 (0 and constant when not modelled)"),
    V::state("p_tw_10", vr::P_IN + 29, "N.m.s", "State: generalised momentum of twist mode 10 (0 and constant when not modelled)"),
    V::derivative("der(a_in_1)", vr::DER_A_IN, vr::A_IN, "m/s", "d(a_in_1)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_in_2)", vr::DER_A_IN + 1, vr::A_IN + 1, "m/s", "d(a_in_2)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_in_3)", vr::DER_A_IN + 2, vr::A_IN + 2, "m/s", "d(a_in_3)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_in_4)", vr::DER_A_IN + 3, vr::A_IN + 3, "m/s", "d(a_in_4)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_in_5)", vr::DER_A_IN + 4, vr::A_IN + 4, "m/s", "d(a_in_5)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_in_6)", vr::DER_A_IN + 5, vr::A_IN + 5, "m/s", "d(a_in_6)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_in_7)", vr::DER_A_IN + 6, vr::A_IN + 6, "m/s", "d(a_in_7)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_in_8)", vr::DER_A_IN + 7, vr::A_IN + 7, "m/s", "d(a_in_8)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_in_9)", vr::DER_A_IN + 8, vr::A_IN + 8, "m/s", "d(a_in_9)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_in_10)", vr::DER_A_IN + 9, vr::A_IN + 9, "m/s", "d(a_in_10)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_out_1)", vr::DER_A_IN + 10, vr::A_IN + 10, "m/s", "d(a_out_1)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_out_2)", vr::DER_A_IN + 11, vr::A_IN + 11, "m/s", "d(a_out_2)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_out_3)", vr::DER_A_IN + 12, vr::A_IN + 12, "m/s", "d(a_out_3)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_out_4)", vr::DER_A_IN + 13, vr::A_IN + 13, "m/s", "d(a_out_4)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_out_5)", vr::DER_A_IN + 14, vr::A_IN + 14, "m/s", "d(a_out_5)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_out_6)", vr::DER_A_IN + 15, vr::A_IN + 15, "m/s", "d(a_out_6)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_out_7)", vr::DER_A_IN + 16, vr::A_IN + 16, "m/s", "d(a_out_7)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_out_8)", vr::DER_A_IN + 17, vr::A_IN + 17, "m/s", "d(a_out_8)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_out_9)", vr::DER_A_IN + 18, vr::A_IN + 18, "m/s", "d(a_out_9)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_out_10)", vr::DER_A_IN + 19, vr::A_IN + 19, "m/s", "d(a_out_10)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_tw_1)", vr::DER_A_IN + 20, vr::A_IN + 20, "rad/s", "d(a_tw_1)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_tw_2)", vr::DER_A_IN + 21, vr::A_IN + 21, "rad/s", "d(a_tw_2)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_tw_3)", vr::DER_A_IN + 22, vr::A_IN + 22, "rad/s", "d(a_tw_3)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_tw_4)", vr::DER_A_IN + 23, vr::A_IN + 23, "rad/s", "d(a_tw_4)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_tw_5)", vr::DER_A_IN + 24, vr::A_IN + 24, "rad/s", "d(a_tw_5)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_tw_6)", vr::DER_A_IN + 25, vr::A_IN + 25, "rad/s", "d(a_tw_6)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_tw_7)", vr::DER_A_IN + 26, vr::A_IN + 26, "rad/s", "d(a_tw_7)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_tw_8)", vr::DER_A_IN + 27, vr::A_IN + 27, "rad/s", "d(a_tw_8)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_tw_9)", vr::DER_A_IN + 28, vr::A_IN + 28, "rad/s", "d(a_tw_9)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(a_tw_10)", vr::DER_A_IN + 29, vr::A_IN + 29, "rad/s", "d(a_tw_10)/dt = (M^-1 (p - B v_qs))_k").with_dependencies(DER_A_DEPENDENCIES),
    V::derivative("der(p_in_1)", vr::DER_P_IN, vr::P_IN, "N", "d(p_in_1)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_in_2)", vr::DER_P_IN + 1, vr::P_IN + 1, "N", "d(p_in_2)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_in_3)", vr::DER_P_IN + 2, vr::P_IN + 2, "N", "d(p_in_3)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_in_4)", vr::DER_P_IN + 3, vr::P_IN + 3, "N", "d(p_in_4)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_in_5)", vr::DER_P_IN + 4, vr::P_IN + 4, "N", "d(p_in_5)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_in_6)", vr::DER_P_IN + 5, vr::P_IN + 5, "N", "d(p_in_6)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_in_7)", vr::DER_P_IN + 6, vr::P_IN + 6, "N", "d(p_in_7)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_in_8)", vr::DER_P_IN + 7, vr::P_IN + 7, "N", "d(p_in_8)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_in_9)", vr::DER_P_IN + 8, vr::P_IN + 8, "N", "d(p_in_9)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_in_10)", vr::DER_P_IN + 9, vr::P_IN + 9, "N", "d(p_in_10)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_out_1)", vr::DER_P_IN + 10, vr::P_IN + 10, "N", "d(p_out_1)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_out_2)", vr::DER_P_IN + 11, vr::P_IN + 11, "N", "d(p_out_2)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_out_3)", vr::DER_P_IN + 12, vr::P_IN + 12, "N", "d(p_out_3)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_out_4)", vr::DER_P_IN + 13, vr::P_IN + 13, "N", "d(p_out_4)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_out_5)", vr::DER_P_IN + 14, vr::P_IN + 14, "N", "d(p_out_5)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_out_6)", vr::DER_P_IN + 15, vr::P_IN + 15, "N", "d(p_out_6)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_out_7)", vr::DER_P_IN + 16, vr::P_IN + 16, "N", "d(p_out_7)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_out_8)", vr::DER_P_IN + 17, vr::P_IN + 17, "N", "d(p_out_8)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_out_9)", vr::DER_P_IN + 18, vr::P_IN + 18, "N", "d(p_out_9)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_out_10)", vr::DER_P_IN + 19, vr::P_IN + 19, "N", "d(p_out_10)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_tw_1)", vr::DER_P_IN + 20, vr::P_IN + 20, "N.m", "d(p_tw_1)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_tw_2)", vr::DER_P_IN + 21, vr::P_IN + 21, "N.m", "d(p_tw_2)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_tw_3)", vr::DER_P_IN + 22, vr::P_IN + 22, "N.m", "d(p_tw_3)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_tw_4)", vr::DER_P_IN + 23, vr::P_IN + 23, "N.m", "d(p_tw_4)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_tw_5)", vr::DER_P_IN + 24, vr::P_IN + 24, "N.m", "d(p_tw_5)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_tw_6)", vr::DER_P_IN + 25, vr::P_IN + 25, "N.m", "d(p_tw_6)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_tw_7)", vr::DER_P_IN + 26, vr::P_IN + 26, "N.m", "d(p_tw_7)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_tw_8)", vr::DER_P_IN + 27, vr::P_IN + 27, "N.m", "d(p_tw_8)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_tw_9)", vr::DER_P_IN + 28, vr::P_IN + 28, "N.m", "d(p_tw_9)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    V::derivative("der(p_tw_10)", vr::DER_P_IN + 29, vr::P_IN + 29, "N.m", "d(p_tw_10)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k").with_dependencies(INPUTS_AND_STATES),
    // --- cable ---
    V::parameter("L", vr::LENGTH, 200.0, "m", "Chord length between the supports (> 0)"),
    V::parameter("chord_angle", vr::CHORD_ANGLE, 0.0, "rad",
        "Chord angle above the horizontal, end B higher when positive (|angle| < 1.2 rad)")
        .with_display("deg"),
    V::parameter("T", vr::T0, 25_000.0, "N", "Static chord tension at mid-span (> 0; used when sag = 0)"),
    V::parameter("sag", vr::SAG, 0.0, "m", "Mid-span sag normal to the chord; > 0 sets T = q L^2/(8 sag), q = m g cos(chord_angle)"),
    V::parameter("EA", vr::EA, 2.9e7, "N", "Axial stiffness EA (> 0)"),
    V::parameter("GJ", vr::GJ, 100.0, "N.m2", "Torsional stiffness GJ (> 0)"),
    V::parameter("g", vr::GRAVITY, 9.81, "m/s2", "Gravitational acceleration (> 0)"),
    // --- cross-section (as the section model) ---
    V::parameter("m", vr::MASS, 1.8, "kg/m", "Mass per unit length, conductor and ice (> 0)"),
    V::parameter("J", vr::INERTIA, 2.0e-4, "kg.m2/m", "Rotational inertia per unit length about the mass centre (> 0)"),
    V::parameter("D", vr::DIAMETER, 0.0286, "m", "Reference dimension D of the coefficients (> 0)"),
    V::parameter("rho", vr::RHO, 1.25, "kg/m3", "Air density (> 0)"),
    V::parameter("nu", vr::NU, 1.5e-5, "m2/s", "Kinematic viscosity of air (> 0)"),
    V::parameter("L_e", vr::L_E, 0.0, "m", "Ice eccentricity: mass-centre offset from the elastic axis (>= 0)"),
    V::parameter("gamma0", vr::GAMMA0, DEFAULT_GAMMA0, "rad",
        "Angle of the mass centre in the reference configuration, counter-clockwise from +x (-90 deg: below the axis)")
        .with_display("deg"),
    V::parameter("R_delta", vr::R_DELTA, 0.0143, "m", "Distance of the aerodynamic reference point (>= 0)"),
    V::parameter("delta", vr::DELTA, 0.0, "rad", "Angle of the reference point from the upstream direction").with_display("deg"),
    V::parameter("theta_ref", vr::THETA_REF, 0.0, "rad",
        "Rotation of the iced section in the reference configuration: still-air angle of attack psi - theta_ref")
        .with_display("deg"),
    V::parameter("zeta_in", vr::ZETA_IN, 0.005, "1", "Structural damping ratio of every in-plane mode (>= 0)"),
    V::parameter("zeta_out", vr::ZETA_OUT, 0.005, "1", "Structural damping ratio of every out-of-plane mode (>= 0)"),
    V::parameter("zeta_twist", vr::ZETA_TWIST, 0.005, "1", "Structural damping ratio of every twist mode (>= 0)"),
    // --- discretisation ---
    V::integer_parameter("n_in", vr::N_IN, 1, "Number of in-plane sine modes (0..10)").with_min(0.0).with_max(10.0),
    V::integer_parameter("n_out", vr::N_OUT, 1, "Number of out-of-plane sine modes (0..10)").with_min(0.0).with_max(10.0),
    V::integer_parameter("n_twist", vr::N_TWIST, 1, "Number of twist sine modes (0..10)").with_min(0.0).with_max(10.0),
    V::integer_parameter("n_gauss", vr::N_GAUSS, 0,
        "Gauss-Legendre points for the wind loads along the span (0: 4 n_max + 8)")
        .with_min(0.0).with_max(400.0),
    V::boolean_parameter("twist_quasi_static", vr::TWIST_QUASI_STATIC, false,
        "Quasi-static twist: no twist inertia, the twist follows the torque balance (GJ, gravity, aerodynamic moment) at every instant; false = dynamic twist modes"),
    // --- wind profile ---
    V::parameter("z_A", vr::Z_A_GROUND, 20.0, "m", "Height of end A above ground (wind profile)"),
    V::parameter("z_ref", vr::Z_REF, 20.0, "m", "Reference height of U (> 0)"),
    V::parameter("alpha_profile", vr::ALPHA_PROFILE, 0.0, "1",
        "Power-law exponent of the wind profile U (z/z_ref)^alpha (0: uniform)"),
    // --- stations and initial state ---
    V::parameter("s_1", vr::S_1, DEFAULT_STATIONS[0], "1", "Station 1 as a fraction of the chord from end A (0..1)")
        .with_min(0.0).with_max(1.0),
    V::parameter("s_2", vr::S_1 + 1, DEFAULT_STATIONS[1], "1", "Station 2 as a fraction of the chord (0..1)")
        .with_min(0.0).with_max(1.0),
    V::parameter("s_3", vr::S_3, DEFAULT_STATIONS[2], "1", "Station 3 as a fraction of the chord (0..1)")
        .with_min(0.0).with_max(1.0),
    V::parameter("q_in1_0", vr::Q_IN1_0, 0.0, "m", "Initial amplitude of in-plane mode 1"),
    V::parameter("q_out1_0", vr::Q_OUT1_0, 0.0, "m", "Initial amplitude of out-of-plane mode 1"),
    V::parameter("q_tw1_0", vr::Q_TW1_0, 0.0, "rad", "Initial amplitude of twist mode 1").with_display("deg"),
    // --- data and numerics ---
    coefficient_table_parameter(vr::TABLE),
    V::rel_tol(vr::REL_TOL, DEFAULT_REL_TOL),
    V::max_steps(vr::MAX_STEPS, DEFAULT_MAX_STEPS),
    load_formulation_parameter(vr::LOAD_FORMULATION),
];

pub static UNITS: &[UnitDef] = &[
    units::ONE,
    units::M,
    units::M_PER_S,
    units::M_PER_S2,
    units::RAD,
    units::KG_PER_M,
    units::KG_M2_PER_M,
    units::KG_PER_M3,
    units::M2_PER_S,
    units::N,
    units::N_M2,
    units::JOULE,
    units::RAD_PER_S,
    N_S,
    N_M_S,
    N_M,
];

const N_S: UnitDef = UnitDef::new("N.s", 1, 1, -1, 0);
const N_M_S: UnitDef = UnitDef::new("N.m.s", 1, 2, -1, 0);
const N_M: UnitDef = UnitDef::new("N.m", 1, 2, -2, 0);

/// The span's ports: its two ends (to SupportTowers) and its wind.
pub static TERMINALS: &[Terminal] = &[
    Terminal {
        name: "end_A",
        kind: terminal_kinds::SPAN_END,
        description: "End A: support motion in, end force out",
        members: &[
            ("X_A", "x"),
            ("Y_A", "y"),
            ("Z_A", "z"),
            ("vX_A", "vx"),
            ("vY_A", "vy"),
            ("vZ_A", "vz"),
            ("F_A_X", "F_x"),
            ("F_A_Y", "F_y"),
            ("F_A_Z", "F_z"),
        ],
    },
    Terminal {
        name: "end_B",
        kind: terminal_kinds::SPAN_END,
        description: "End B: support motion in, end force out",
        members: &[
            ("X_B", "x"),
            ("Y_B", "y"),
            ("Z_B", "z"),
            ("vX_B", "vx"),
            ("vY_B", "vy"),
            ("vZ_B", "vz"),
            ("F_B_X", "F_x"),
            ("F_B_Y", "F_y"),
            ("F_B_Z", "F_z"),
        ],
    },
    WIND_INPUT_TERMINAL,
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "CableSpan",
    model_identifier: "CableSpan",
    guid: "{3e7a1c90-5d2b-4f8e-a6c4-0c1ab1e5a007}",
    description: "Inclined shallow iced cable span between two supports: Galerkin in-plane, \
                  out-of-plane and twist modes, quasi-static stretching, ice eccentricity, \
                  quasi-steady wind loads and support motion at both ends (galloping)",
    version: env!("CARGO_PKG_VERSION"),
    variables: VARIABLES,
    units: UNITS,
    default_experiment: (0.0, 120.0, 1e-6, 0.02),
    model_exchange: true,
    terminals: TERMINALS,
};
