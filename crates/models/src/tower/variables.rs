//! The support tower's variable table.

use icedsection_fmi::{units, variables, ModelInfo, Terminal, UnitDef, Variable};
use icedsection_physics::tower::TowerParams;

use super::Tower;
use crate::initial_state::initial_state;
use crate::ports;

/// The inputs that drive each acceleration (the displacement and velocity are its states).
const DRIVE_X: &[u32] = &[vr::R_X, vr::FORCE_X, vr::X, vr::VX];
const DRIVE_Y: &[u32] = &[vr::R_Y, vr::FORCE_Y, vr::Y, vr::VY];
const DRIVE_Z: &[u32] = &[vr::FORCE_Z, vr::Z, vr::VZ];

#[rustfmt::skip]
variables! {
    Tower, &INFO, super::Direction, super::Tangent;
    R_X = 0 => V::input("R_x", "N/m", "Reaction per unit cable length from the section along x (IcedSection.R_x)")
        .start(0.0).unbounded().real(|m| m.reaction[0], |m, v| m.reaction[0] = v).seed(|d, s| d.reaction[0] += s),
    R_Y = 1 => V::input("R_y", "N/m", "Reaction per unit cable length from the section along y (IcedSection.R_y)")
        .start(0.0).unbounded().real(|m| m.reaction[1], |m, v| m.reaction[1] = v).seed(|d, s| d.reaction[1] += s),
    FORCE_X = 2 => V::input("F_x", "N", "Force on the support along x, added to span_length * R_x (CableSpan.F_A_X or F_B_X)")
        .start(0.0).unbounded().real(|m| m.force[0], |m, v| m.force[0] = v).seed(|d, s| d.force[0] += s),
    FORCE_Y = 3 => V::input("F_y", "N", "Force on the support along y, added to span_length * R_y (CableSpan.F_A_Y or F_B_Y)")
        .start(0.0).unbounded().real(|m| m.force[1], |m, v| m.force[1] = v).seed(|d, s| d.force[1] += s),
    FORCE_Z = 4 => V::input("F_z", "N", "Force on the support along z, up (CableSpan.F_A_Z or F_B_Z; negative: the weight carried)")
        .start(0.0).unbounded().real(|m| m.force[2], |m, v| m.force[2] = v).seed(|d, s| d.force[2] += s),
    X = 10 => state_output(0, "x", "m", "Displacement of the support point along x (to IcedSection.x_s, CableSpan.X_A or X_B)"),
    Y = 11 => state_output(1, "y", "m", "Displacement of the support point along y (to IcedSection.y_s, CableSpan.Y_A or Y_B)"),
    VX = 12 => state_output(2, "vx", "m/s", "Velocity of the support point along x (to IcedSection.vx_s, CableSpan.vX_A or vX_B)"),
    VY = 13 => state_output(3, "vy", "m/s", "Velocity of the support point along y (to IcedSection.vy_s, CableSpan.vY_A or vY_B)"),
    Z = 14 => state_output(4, "z", "m", "Displacement of the support point along z, up (to CableSpan.Z_A or Z_B)"),
    VZ = 15 => state_output(5, "vz", "m/s", "Velocity of the support point along z (to CableSpan.vZ_A or vZ_B)"),
    ENERGY = 16 => V::output("E_mech", "J", "Mechanical energy of the support's oscillators: sum over x, y, z of M (v^2 + (2 pi f)^2 u^2) / 2")
        .value(|m| m.energy(&m.state)).depends_on(&[vr::X, vr::Y, vr::VX, vr::VY, vr::Z, vr::VZ]).tangent(|t| t.energy),
    DER_X = 20 => derivative(0, X, "m/s", &[VX]),
    DER_Y = 21 => derivative(1, Y, "m/s", &[VY]),
    DER_VX = 22 => derivative(2, VX, "m/s2", DRIVE_X),
    DER_VY = 23 => derivative(3, VY, "m/s2", DRIVE_Y),
    DER_Z = 24 => derivative(4, Z, "m/s", &[VZ]),
    DER_VZ = 25 => derivative(5, VZ, "m/s2", DRIVE_Z),
    MASS = 100 => tower_parameter(0),
    F_X = 101 => tower_parameter(1),
    F_Y = 102 => tower_parameter(2),
    ZETA_X = 103 => tower_parameter(4),
    ZETA_Y = 104 => tower_parameter(5),
    SPAN = 105 => V::parameter("span_length", "m", "Cable length whose reaction the support carries: force = span_length * R + F")
        .start(100.0).above(0.0).real(|m| m.params.span_length, |m, v| m.params.span_length = v),
    F_Z = 106 => tower_parameter(3),
    ZETA_Z = 107 => tower_parameter(6),
    X0 = 110 => initial(0),
    Y0 = 111 => initial(1),
    VX0 = 112 => initial(2),
    VY0 = 113 => initial(3),
    Z0 = 114 => initial(4),
    VZ0 = 115 => initial(5),
    REL_TOL = 120 => V::rel_tol(1e-8),
    MAX_STEP_TIME = 121 => V::max_step_time(),
}

type V = icedsection_fmi::Variable<Tower>;

/// State `i` of (x, y, ẋ, ẏ, z, ż), an output.
fn state_output(i: usize, name: &str, unit: &'static str, description: &str) -> V {
    V::output(name, unit, description)
        .value(move |m| m.state[i])
        .depends_on(&[vr::X + i as u32])
        .seed(move |d, s| d.state[i] += s)
        .tangent(move |t| t.state[i])
}

/// The derivative of state `i`, with the knowns it depends on.
fn derivative(i: usize, state: u32, unit: &'static str, knowns: &[u32]) -> V {
    V::derivative(state, unit, "Rate of the state (Model Exchange)")
        .value(move |m| m.rhs(&m.state, m.reaction, m.force)[i])
        .depends_on(knowns)
        .tangent(move |t| t.derivative[i])
}

/// A model with a tower top's parameters: SupportTower, and SuspensionPoint's elastic crossarm.
/// The rows of those parameters are written once, here.
pub trait TowerTop: icedsection_fmi::Variables {
    fn tower(&self) -> &TowerParams;
    fn tower_mut(&mut self) -> &mut TowerParams;
}

impl TowerTop for Tower {
    fn tower(&self) -> &TowerParams {
        &self.params
    }
    fn tower_mut(&mut self) -> &mut TowerParams {
        &mut self.params
    }
}

/// The number of [`tower_parameter`] rows.
pub const TOWER_PARAMETERS: usize = 7;

/// Tower-top parameter `k` of (M, f_x, f_y, f_z, zeta_x, zeta_y, zeta_z).
pub fn tower_parameter<M: TowerTop>(k: usize) -> Variable<M> {
    const AXES: [&str; 3] = ["x", "y", "z"];
    match k {
        0 => Variable::parameter("M", "kg", "Modal mass of the support (tower top)")
            .start(500.0)
            .above(0.0)
            .max(1e9)
            .real(
                |m: &M| m.tower().mass,
                |m: &mut M, v| m.tower_mut().mass = v,
            ),
        1..=3 => {
            let i = k - 1;
            let along = if i == 2 { "z (vertical)" } else { AXES[i] };
            Variable::parameter(
                format!("f_{}", AXES[i]),
                "Hz",
                format!("Natural frequency of the support along {along}"),
            )
            .start(2.0)
            .above(0.0)
            .max(1000.0)
            .real(
                move |m: &M| m.tower().frequency[i],
                move |m: &mut M, v| m.tower_mut().frequency[i] = v,
            )
        }
        _ => {
            let i = k - 4;
            Variable::parameter(
                format!("zeta_{}", AXES[i]),
                "1",
                format!("Damping ratio of the support along {}", AXES[i]),
            )
            .start(0.02)
            .min(0.0)
            .max(10.0)
            .tunable()
            .real(
                move |m: &M| m.tower().damping_ratio[i],
                move |m: &mut M, v| m.tower_mut().damping_ratio[i] = v,
            )
        }
    }
}

/// The start-value parameters of the tower top's states in SupportTower's order
/// (x, y, ẋ, ẏ, z, ż): name, unit, description.
pub const INITIAL: [(&str, &str, &str); 6] = [
    ("x0", "m", "Initial x"),
    ("y0", "m", "Initial y"),
    ("vx0", "m/s", "Initial dx/dt"),
    ("vy0", "m/s", "Initial dy/dt"),
    ("z0", "m", "Initial z"),
    ("vz0", "m/s", "Initial dz/dt"),
];

/// The start value of tower-top state `i` (SupportTower's order, [`INITIAL`]) held at `slot` of
/// the model's start values and state vector; before initialisation it is the state too.
pub fn tower_initial<M: icedsection_fmi::Variables>(
    i: usize,
    slot: usize,
    start_values: fn(&M) -> &[f64],
    parts: crate::initial_state::StartParts<M>,
) -> Variable<M> {
    let (name, unit, description) = INITIAL[i];
    // A tower top's displacement of 100 m or speed of 100 m/s is no start value.
    initial_state::<M>(slot, name, unit, description, start_values, parts)
        .min(-100.0)
        .max(100.0)
}

/// SupportTower's start value of state `i`.
fn initial(i: usize) -> V {
    tower_initial::<Tower>(
        i,
        i,
        |m| &m.initial,
        |m| (&mut m.initial, &mut m.state, m.clock.initialized),
    )
}

pub static UNITS: &[UnitDef] = &[
    units::ONE,
    units::M,
    units::S,
    units::M_PER_S,
    units::KG,
    units::HZ,
    units::N_PER_M,
    units::N,
    units::M_PER_S2,
    units::JOULE,
];

/// The tower's ports: its top as a section's support, and as a span's end.
pub static TERMINALS: &[Terminal] = &[
    Terminal {
        name: "support",
        kind: ports::SUPPORT,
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
        kind: ports::SPAN_END,
        description: "Top as a CableSpan's end: motion out, end force in",
        members: &ports::SPAN_END_SUPPORT,
    },
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "SupportTower",
    model_identifier: "SupportTower",
    guid: "{9a7c2e51-4b3d-4f6a-8e20-70e5a0b00001}",
    description:
        "Three-direction spring-mass-damper support (tower top) carrying an IcedSection's \
                  reaction or a CableSpan's end force",
    version: env!("CARGO_PKG_VERSION"),
    units: UNITS,
    default_experiment: (0.0, 60.0, 1e-8, 0.01),
    terminals: TERMINALS,
    documentation: include_str!("doc.html"),
    resources: &[],
};
