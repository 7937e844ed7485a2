//! Variable table of the support-tower FMU.

use crate::fmi2::model::{terminal_kinds, units, ModelInfo, Terminal, UnitDef, Variable};

pub mod vr {
    pub const R_X: u32 = 0;
    pub const R_Y: u32 = 1;
    pub const FORCE_X: u32 = 2;
    pub const FORCE_Y: u32 = 3;
    pub const FORCE_Z: u32 = 4;
    pub const X: u32 = 10;
    pub const Y: u32 = 11;
    pub const VX: u32 = 12;
    pub const VY: u32 = 13;
    pub const Z: u32 = 14;
    pub const VZ: u32 = 15;
    pub const DER_X: u32 = 20;
    pub const DER_Y: u32 = 21;
    pub const DER_VX: u32 = 22;
    pub const DER_VY: u32 = 23;
    pub const DER_Z: u32 = 24;
    pub const DER_VZ: u32 = 25;
    pub const MASS: u32 = 100;
    pub const F_X: u32 = 101;
    pub const F_Y: u32 = 102;
    pub const ZETA_X: u32 = 103;
    pub const ZETA_Y: u32 = 104;
    pub const SPAN: u32 = 105;
    pub const F_Z: u32 = 106;
    pub const ZETA_Z: u32 = 107;
    pub const X0: u32 = 110;
    pub const Y0: u32 = 111;
    pub const VX0: u32 = 112;
    pub const VY0: u32 = 113;
    pub const Z0: u32 = 114;
    pub const VZ0: u32 = 115;
    pub const REL_TOL: u32 = 120;
}

type V = Variable;

pub static VARIABLES: &[Variable] = &[
    V::input("R_x", vr::R_X, 0.0, "N/m",
        "Reaction per unit cable length received from the section along x (connect IcedSection.R_x)"),
    V::input("R_y", vr::R_Y, 0.0, "N/m",
        "Reaction per unit cable length received from the section along y (connect IcedSection.R_y)"),
    V::input("F_x", vr::FORCE_X, 0.0, "N",
        "Force applied directly to the support along x, added to span_length * R_x (connect CableSpan.F_A_X or F_B_X)"),
    V::input("F_y", vr::FORCE_Y, 0.0, "N",
        "Force applied directly to the support along y, added to span_length * R_y (connect CableSpan.F_A_Y or F_B_Y)"),
    V::input("F_z", vr::FORCE_Z, 0.0, "N",
        "Force applied directly to the support along z (up; connect CableSpan.F_A_Z or F_B_Z, negative: the weight carried)"),
    V::output("x", vr::X, "m", "Displacement of the support point along x (connect to IcedSection.x_s, or CableSpan.X_A or X_B)").with_dependencies(&[vr::X]),
    V::output("y", vr::Y, "m", "Displacement of the support point along y (connect to IcedSection.y_s, or CableSpan.Y_A or Y_B)").with_dependencies(&[vr::Y]),
    V::output("vx", vr::VX, "m/s", "Velocity of the support point along x (connect to IcedSection.vx_s, or CableSpan.vX_A or vX_B)").with_dependencies(&[vr::VX]),
    V::output("vy", vr::VY, "m/s", "Velocity of the support point along y (connect to IcedSection.vy_s, or CableSpan.vY_A or vY_B)").with_dependencies(&[vr::VY]),
    V::output("z", vr::Z, "m", "Displacement of the support point along z (up; connect to CableSpan.Z_A or Z_B)").with_dependencies(&[vr::Z]),
    V::output("vz", vr::VZ, "m/s", "Velocity of the support point along z (connect to CableSpan.vZ_A or vZ_B)").with_dependencies(&[vr::VZ]),
    V::parameter("M", vr::MASS, 500.0, "kg", "Modal mass of the support (tower top) (> 0)"),
    V::parameter("f_x", vr::F_X, 2.0, "Hz", "Natural frequency of the support along x (> 0)"),
    V::parameter("f_y", vr::F_Y, 2.0, "Hz", "Natural frequency of the support along y (> 0)"),
    V::parameter("f_z", vr::F_Z, 2.0, "Hz", "Natural frequency of the support along z (vertical, > 0)"),
    V::parameter("zeta_x", vr::ZETA_X, 0.02, "1", "Damping ratio of the support along x (>= 0)").tunable(),
    V::parameter("zeta_y", vr::ZETA_Y, 0.02, "1", "Damping ratio of the support along y (>= 0)").tunable(),
    V::parameter("zeta_z", vr::ZETA_Z, 0.02, "1", "Damping ratio of the support along z (>= 0)").tunable(),
    V::parameter("span_length", vr::SPAN, 100.0, "m",
        "Cable length whose reaction the support carries: force = span_length * R + F (> 0)"),
    V::parameter("x0", vr::X0, 0.0, "m", "Initial x"),
    V::parameter("y0", vr::Y0, 0.0, "m", "Initial y"),
    V::parameter("vx0", vr::VX0, 0.0, "m/s", "Initial dx/dt"),
    V::parameter("vy0", vr::VY0, 0.0, "m/s", "Initial dy/dt"),
    V::parameter("z0", vr::Z0, 0.0, "m", "Initial z"),
    V::parameter("vz0", vr::VZ0, 0.0, "m/s", "Initial dz/dt"),
    V::rel_tol(vr::REL_TOL, 1e-8),
    // Model Exchange: the state derivatives, with the states and inputs each depends on.
    V::derivative("der(x)", vr::DER_X, vr::X, "m/s", "dx/dt").with_dependencies(&[vr::VX]),
    V::derivative("der(y)", vr::DER_Y, vr::Y, "m/s", "dy/dt").with_dependencies(&[vr::VY]),
    V::derivative("der(vx)", vr::DER_VX, vr::VX, "m/s2", "d(vx)/dt")
        .with_dependencies(&[vr::R_X, vr::FORCE_X, vr::X, vr::VX]),
    V::derivative("der(vy)", vr::DER_VY, vr::VY, "m/s2", "d(vy)/dt")
        .with_dependencies(&[vr::R_Y, vr::FORCE_Y, vr::Y, vr::VY]),
    V::derivative("der(z)", vr::DER_Z, vr::Z, "m/s", "dz/dt").with_dependencies(&[vr::VZ]),
    V::derivative("der(vz)", vr::DER_VZ, vr::VZ, "m/s2", "d(vz)/dt")
        .with_dependencies(&[vr::FORCE_Z, vr::Z, vr::VZ]),
];

pub static UNITS: &[UnitDef] = &[
    units::ONE,
    units::M,
    units::M_PER_S,
    units::KG,
    units::HZ,
    units::N_PER_M,
    units::N,
    units::M_PER_S2,
];

/// The tower's ports: its top as a section's support, and as a span's end.
pub static TERMINALS: &[Terminal] = &[
    Terminal {
        name: "support",
        kind: terminal_kinds::SUPPORT,
        description: "Top as an IcedSection's support: motion out, reaction in",
        members: &[
            ("x", "x"),
            ("y", "y"),
            ("vx", "vx"),
            ("vy", "vy"),
            ("R_x", "R_x"),
            ("R_y", "R_y"),
        ],
    },
    Terminal {
        name: "span_end",
        kind: terminal_kinds::SPAN_END,
        description: "Top as a CableSpan's end: motion out, end force in",
        members: &[
            ("x", "x"),
            ("y", "y"),
            ("z", "z"),
            ("vx", "vx"),
            ("vy", "vy"),
            ("vz", "vz"),
            ("F_x", "F_x"),
            ("F_y", "F_y"),
            ("F_z", "F_z"),
        ],
    },
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "SupportTower",
    model_identifier: "SupportTower",
    guid: "{9a7c2e51-4b3d-4f6a-8e20-70e5a0b00001}",
    description: "Three-direction (x, y, z) spring-mass-damper support (tower top) carrying the \
                  reaction of a span of cable (IcedSection coupling ports) or the end force of a \
                  CableSpan",
    version: env!("CARGO_PKG_VERSION"),
    variables: VARIABLES,
    units: UNITS,
    default_experiment: (0.0, 60.0, 1e-8, 0.01),
    model_exchange: true,
    terminals: TERMINALS,
};
