//! Variable table of the support-tower FMU.

use crate::fmi2::model::{
    Causality::*, ModelInfo, Start, UnitDef, VarType, Variability::*, Variable,
};

pub mod vr {
    pub const R_X: u32 = 0;
    pub const R_Y: u32 = 1;
    pub const X: u32 = 10;
    pub const Y: u32 = 11;
    pub const VX: u32 = 12;
    pub const VY: u32 = 13;
    pub const MASS: u32 = 100;
    pub const F_X: u32 = 101;
    pub const F_Y: u32 = 102;
    pub const ZETA_X: u32 = 103;
    pub const ZETA_Y: u32 = 104;
    pub const SPAN: u32 = 105;
    pub const X0: u32 = 110;
    pub const Y0: u32 = 111;
    pub const VX0: u32 = 112;
    pub const VY0: u32 = 113;
    pub const REL_TOL: u32 = 120;
}

const fn real(
    name: &'static str,
    vr: u32,
    causality: crate::fmi2::Causality,
    variability: crate::fmi2::Variability,
    start: Start,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    Variable {
        name,
        vr,
        ty: VarType::Real,
        causality,
        variability,
        start,
        unit: Some(unit),
        display_unit: None,
        min: None,
        max: None,
        description,
        depends_on: &[],
    }
}

const fn param(
    name: &'static str,
    vr: u32,
    start: f64,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    real(
        name,
        vr,
        Parameter,
        Fixed,
        Start::Real(start),
        unit,
        description,
    )
}

const fn output(
    name: &'static str,
    vr: u32,
    unit: &'static str,
    description: &'static str,
) -> Variable {
    real(name, vr, Output, Continuous, Start::None, unit, description)
}

pub static VARIABLES: &[Variable] = &[
    real("R_x", vr::R_X, Input, Continuous, Start::Real(0.0), "N/m",
         "Reaction per unit cable length received from the section along x (connect IcedSection.R_x)"),
    real("R_y", vr::R_Y, Input, Continuous, Start::Real(0.0), "N/m",
         "Reaction per unit cable length received from the section along y (connect IcedSection.R_y)"),
    output("x", vr::X, "m", "Displacement of the support point along x (connect to IcedSection.x_s)"),
    output("y", vr::Y, "m", "Displacement of the support point along y (connect to IcedSection.y_s)"),
    output("vx", vr::VX, "m/s", "Velocity of the support point along x (connect to IcedSection.vx_s)"),
    output("vy", vr::VY, "m/s", "Velocity of the support point along y (connect to IcedSection.vy_s)"),
    param("M", vr::MASS, 500.0, "kg", "Modal mass of the support (tower top) (> 0)"),
    param("f_x", vr::F_X, 2.0, "Hz", "Natural frequency of the support along x (> 0)"),
    param("f_y", vr::F_Y, 2.0, "Hz", "Natural frequency of the support along y (> 0)"),
    real("zeta_x", vr::ZETA_X, Parameter, Tunable, Start::Real(0.02), "1", "Damping ratio of the support along x (>= 0)"),
    real("zeta_y", vr::ZETA_Y, Parameter, Tunable, Start::Real(0.02), "1", "Damping ratio of the support along y (>= 0)"),
    param("span_length", vr::SPAN, 100.0, "m", "Cable length whose reaction the support carries: force = span_length * R (> 0)"),
    param("x0", vr::X0, 0.0, "m", "Initial x"),
    param("y0", vr::Y0, 0.0, "m", "Initial y"),
    param("vx0", vr::VX0, 0.0, "m/s", "Initial dx/dt"),
    param("vy0", vr::VY0, 0.0, "m/s", "Initial dy/dt"),
    param("rel_tol", vr::REL_TOL, 1e-8, "1", "Relative tolerance of the Dormand-Prince 5(4) integrator, used unless fmi2SetupExperiment defines one"),
];

pub static UNITS: &[UnitDef] = &[
    UnitDef {
        name: "1",
        kg: 0,
        m: 0,
        s: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "m",
        kg: 0,
        m: 1,
        s: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "m/s",
        kg: 0,
        m: 1,
        s: -1,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "kg",
        kg: 1,
        m: 0,
        s: 0,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "Hz",
        kg: 0,
        m: 0,
        s: -1,
        rad: 0,
        display: &[],
    },
    UnitDef {
        name: "N/m",
        kg: 1,
        m: 0,
        s: -2,
        rad: 0,
        display: &[],
    },
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "SupportTower",
    model_identifier: "SupportTower",
    guid: "{9a7c2e51-4b3d-4f6a-8e20-70e5a0b00001}",
    description:
        "Two-direction (x, y) spring-mass-damper support (tower top) carrying the reaction \
                  of a span of cable: the far end of the IcedSection coupling ports",
    version: env!("CARGO_PKG_VERSION"),
    variables: VARIABLES,
    units: UNITS,
    default_experiment: (0.0, 60.0, 1e-8, 0.01),
};
