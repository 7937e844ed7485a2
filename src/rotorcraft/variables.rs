//! Variable table of the TetheredRotorcraft FMU: the single source of truth for
//! `modelDescription.xml`, value-reference dispatch, the README/docs tables and start values
//! (taken from [`DEFAULT_MACHINE`], i.e. the seed's Appendix 3).

use crate::fmi2::model::{units, ModelInfo, UnitDef, Variable};
use crate::physics::rotorcraft::{Rotorcraft, DEFAULT_MACHINE};

pub mod vr {
    pub const D_THETA0: u32 = 0;
    pub const D_ZETA: u32 = 1;
    pub const THETA: u32 = 10;
    pub const ALPHA_C: u32 = 11;
    pub const OMEGA_THETA: u32 = 12;
    pub const OMEGA_ALPHA: u32 = 13;
    pub const D_F_C: u32 = 14;
    pub const D_X: u32 = 15;
    pub const D_Z: u32 = 16;
    pub const GROWTH_RATE: u32 = 17;
    pub const DER_THETA: u32 = 20;
    pub const DER_ALPHA_C: u32 = 21;
    pub const DER_OMEGA_THETA: u32 = 22;
    pub const DER_OMEGA_ALPHA: u32 = 23;
    pub const LIFT_SLOPE: u32 = 100;
    pub const BLADE_INERTIA: u32 = 101;
    pub const BLADES: u32 = 102;
    pub const CHORD: u32 = 103;
    pub const K2: u32 = 104;
    pub const L_R: u32 = 105;
    pub const H_R: u32 = 106;
    pub const H_P: u32 = 107;
    pub const L_C: u32 = 108;
    pub const MASS: u32 = 109;
    pub const RADIUS: u32 = 110;
    pub const PROFILE_DRAG: u32 = 111;
    pub const OMEGA: u32 = 112;
    pub const ROTORS: u32 = 113;
    pub const GAMMA: u32 = 114;
    pub const RHO: u32 = 115;
    pub const X_ZETA: u32 = 120;
    pub const Z_ZETA: u32 = 121;
    pub const M_ZETA: u32 = 122;
    pub const THETA_START: u32 = 130;
    pub const ALPHA_C_START: u32 = 131;
    pub const OMEGA_THETA_START: u32 = 132;
    pub const OMEGA_ALPHA_START: u32 = 133;
    pub const REL_TOL: u32 = 140;
    pub const STANDARD_ATMOSPHERE: u32 = 150;
}

const D: Rotorcraft = DEFAULT_MACHINE;

/// The direct dependencies of the accelerations and the cable force: every input and state.
const INPUTS_AND_STATES: [u32; 6] = [
    vr::D_THETA0,
    vr::D_ZETA,
    vr::THETA,
    vr::ALPHA_C,
    vr::OMEGA_THETA,
    vr::OMEGA_ALPHA,
];

const N: UnitDef = UnitDef::new("N", 1, 1, -2, 0);
const KG_M2: UnitDef = UnitDef::new("kg.m2", 1, 2, 0, 0);
const PER_RAD: UnitDef = UnitDef::new("1/rad", 0, 0, 0, -1);
const PER_S: UnitDef = UnitDef::new("1/s", 0, 0, -1, 0);

type V = Variable;

pub static VARIABLES: &[Variable] = &[
    V::input("delta_theta0", vr::D_THETA0, 0.0, "rad",
        "Collective pitch perturbation from its hover trim (seed control theta_0)").with_display("deg"),
    V::input("delta_zeta", vr::D_ZETA, 0.0, "rad",
        "Tailplane setting perturbation (seed control zeta; acts through x_zeta, z_zeta, m_zeta, zero in hover)")
        .with_display("deg"),
    V::output("theta", vr::THETA, "rad", "Pitch attitude perturbation (clockwise in the x-z plane, z up)")
        .with_display("deg").with_dependencies(&[vr::THETA]),
    V::output("alpha_c", vr::ALPHA_C, "rad", "Cable angle perturbation (from the vertical equilibrium)")
        .with_display("deg").with_dependencies(&[vr::ALPHA_C]),
    V::output("omega_theta", vr::OMEGA_THETA, "rad/s", "Pitch rate d theta/dt")
        .with_dependencies(&[vr::OMEGA_THETA]),
    V::output("omega_alpha", vr::OMEGA_ALPHA, "rad/s", "Cable angular rate d alpha_c/dt")
        .with_dependencies(&[vr::OMEGA_ALPHA]),
    V::output("delta_F_c", vr::D_F_C, "N",
        "Cable tension perturbation (seed Eq. 23, from Eqs. 21-22; depends on the inputs directly)")
        .with_dependencies(&INPUTS_AND_STATES),
    V::output("delta_x", vr::D_X, "m", "Horizontal displacement of the centre of gravity (seed Eq. 7)")
        .with_dependencies(&[vr::THETA, vr::ALPHA_C]),
    V::output("delta_z", vr::D_Z, "m", "Vertical (upward) displacement of the centre of gravity (seed Eq. 8)")
        .with_dependencies(&[vr::THETA, vr::ALPHA_C]),
    V::output("growth_rate", vr::GROWTH_RATE, "1/s",
        "Largest real part of the eigenvalues of Eq. 24 (> 0: the hover is unstable)"),
    V::parameter("a", vr::LIFT_SLOPE, D.lift_slope, "1/rad", "Blade lift-curve slope (> 0)"),
    V::parameter("B", vr::BLADE_INERTIA, D.blade_inertia, "kg.m2", "Blade flapping moment of inertia (> 0)"),
    V::parameter("b", vr::BLADES, D.blades, "1", "Blades per rotor (> 0)"),
    V::parameter("c", vr::CHORD, D.chord, "m", "Blade chord (> 0)"),
    V::parameter("k2", vr::K2, D.k2, "1", "Pitch radius of gyration squared k^2 = I/(m R^2) (> 0)"),
    V::parameter("l_r", vr::L_R, D.l_r, "1", "Rotor hub behind the centre of gravity, in rotor radii (!= 0)"),
    V::parameter("h_r", vr::H_R, D.h_r, "1", "Rotor hub above the centre of gravity, in rotor radii (our choice)"),
    V::parameter("h_p", vr::H_P, D.h_p, "1", "Cable attachment above the centre of gravity, in rotor radii"),
    V::parameter("l_c", vr::L_C, D.l_c, "1", "Cable length in rotor radii (> 0)"),
    V::parameter("m", vr::MASS, D.mass, "kg", "Vehicle mass (> 0)"),
    V::parameter("R", vr::RADIUS, D.radius, "m", "Rotor radius (> 0)"),
    V::parameter("delta", vr::PROFILE_DRAG, D.profile_drag, "1", "Blade profile drag coefficient (>= 0)"),
    V::parameter("Omega", vr::OMEGA, D.omega, "rad/s", "Rotor speed (> 0)"),
    V::parameter("rotors", vr::ROTORS, D.rotors, "1", "Number of identical rotors (gyromill: 2)"),
    V::parameter("Gamma", vr::GAMMA, D.thrust_to_weight, "1",
        "Thrust-to-weight ratio T/(m g) (> 1); fixes the trim l_p = l_r Gamma/(Gamma - 1)"),
    V::parameter("rho", vr::RHO, D.air_density, "kg/m3",
        "Air density (> 0), used unless standard_atmosphere is true"),
    V::parameter("x_zeta", vr::X_ZETA, 0.0, "1", "Tailplane control derivative x_zeta (seed Eq. 18; 0 in hover)"),
    V::parameter("z_zeta", vr::Z_ZETA, 0.0, "1", "Tailplane control derivative z_zeta (seed Eq. 19; 0 in hover)"),
    V::parameter("m_zeta", vr::M_ZETA, 0.0, "1", "Tailplane control derivative m_zeta (seed Eq. 20; 0 in hover)"),
    V::parameter("theta_start", vr::THETA_START, 0.0, "rad", "Initial theta").with_display("deg"),
    V::parameter("alpha_c_start", vr::ALPHA_C_START, 0.0, "rad", "Initial alpha_c").with_display("deg"),
    V::parameter("omega_theta_start", vr::OMEGA_THETA_START, 0.0, "rad/s", "Initial d theta/dt"),
    V::parameter("omega_alpha_start", vr::OMEGA_ALPHA_START, 0.0, "rad/s", "Initial d alpha_c/dt"),
    V::rel_tol(vr::REL_TOL, 1e-10),
    V::boolean_parameter("standard_atmosphere", vr::STANDARD_ATMOSPHERE, false,
        "Density from the US Standard Atmosphere 1976 at altitude l_c R (seed Fig. 7) instead of rho"),
    // Model Exchange: the state derivatives, with the states and inputs each depends on.
    V::derivative("der(theta)", vr::DER_THETA, vr::THETA, "rad/s", "d theta/dt")
        .with_dependencies(&[vr::OMEGA_THETA]),
    V::derivative("der(alpha_c)", vr::DER_ALPHA_C, vr::ALPHA_C, "rad/s", "d alpha_c/dt")
        .with_dependencies(&[vr::OMEGA_ALPHA]),
    V::derivative("der(omega_theta)", vr::DER_OMEGA_THETA, vr::OMEGA_THETA, "rad/s2",
        "d omega_theta/dt (seed Eq. 24)").with_dependencies(&INPUTS_AND_STATES),
    V::derivative("der(omega_alpha)", vr::DER_OMEGA_ALPHA, vr::OMEGA_ALPHA, "rad/s2",
        "d omega_alpha/dt (seed Eq. 24)").with_dependencies(&INPUTS_AND_STATES),
];

pub static UNITS: &[UnitDef] = &[
    units::ONE,
    units::M,
    units::KG,
    units::RAD,
    units::RAD_PER_S,
    units::KG_PER_M3,
    N,
    KG_M2,
    PER_RAD,
    PER_S,
    units::RAD_PER_S2,
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "TetheredRotorcraft",
    model_identifier: "TetheredRotorcraft",
    guid: "{5b1d7c3e-2f40-4e8a-9c61-7a0e3b1c0008}",
    description:
        "Linear 2DOF (pitch theta, cable angle alpha_c) longitudinal model of a rotorcraft \
                  hovering on a straight, inextensible tether (seed 001, Eq. 24 in seconds), \
                  rotor derivatives from blade-element/momentum theory",
    version: env!("CARGO_PKG_VERSION"),
    variables: VARIABLES,
    units: UNITS,
    default_experiment: (0.0, 20.0, 1e-10, 0.01),
    model_exchange: true,
    terminals: &[],
};
