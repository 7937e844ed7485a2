//! The suspension point's variable table. Its span ports carry the span's own names: span k's
//! end B (X_B … vZ_B out, F_B_X … F_B_Z in) and span k+1's end A (X_A … vZ_A out, F_A_X …
//! F_A_Z in), so each connection joins two variables of the same name; its crossarm port
//! carries SupportTower's names (x … vz in, F_x … F_z out).

use icedsection_fmi::{units, variables, EnumItem, EnumType, ModelInfo, Terminal, UnitDef};
use icedsection_physics::tower::TowerParams;

use super::{Crossarm, Suspension};
use crate::initial_state::initial_state;
use crate::ports;
use crate::tower::variables::{tower_initial, tower_parameter, TowerTop};

impl TowerTop for Suspension {
    fn tower(&self) -> &TowerParams {
        &self.tower
    }
    fn tower_mut(&mut self) -> &mut TowerParams {
        &mut self.tower
    }
}

pub static CROSSARM_TYPE: EnumType = EnumType {
    name: "Crossarm",
    description: "What the string hangs from",
    items: &[
        EnumItem {
            name: "prescribed",
            value: Crossarm::Prescribed as i32,
            description: "A crossarm whose motion is given by the inputs x ... az (a SupportTower's outputs, or at rest)",
        },
        EnumItem {
            name: "elastic",
            value: Crossarm::Elastic as i32,
            description: "The elastic tower top of SupportTower (M, f_x ... zeta_z): its motion is a state, the string's force drives it",
        },
    ],
};

/// The knowns every acceleration, reaction and tension depends on.
const DRIVE: &[u32] = &[
    vr::F_B_X,
    vr::F_B_Y,
    vr::F_B_Z,
    vr::F_A_X,
    vr::F_A_Y,
    vr::F_A_Z,
    vr::AX,
    vr::AY,
    vr::AZ,
    vr::PHI_X,
    vr::PHI_Y,
    vr::OMEGA_X,
    vr::OMEGA_Y,
    vr::TOP_X,
    vr::TOP_Y,
    vr::TOP_Z,
    vr::TOP_VX,
    vr::TOP_VY,
    vr::TOP_VZ,
];

/// The states and span forces (what the energy depends on): [`DRIVE`] without the crossarm's
/// accelerations.
fn energy_knowns() -> Vec<u32> {
    let accelerations = [vr::AX, vr::AY, vr::AZ];
    DRIVE
        .iter()
        .copied()
        .filter(|k| !accelerations.contains(k))
        .collect()
}

#[rustfmt::skip]
variables! {
    Suspension, &INFO, super::Direction, super::Tangent;
    // Inputs: the two spans' end forces, then the crossarm's motion.
    F_B_X = 0 => span_force(0, 0, "F_B_X", "Force span k puts on the clamp at its end B along X (CableSpan.F_B_X of span k)"),
    F_B_Y = 1 => span_force(0, 1, "F_B_Y", "Force span k puts on the clamp at its end B along Y (CableSpan.F_B_Y of span k)"),
    F_B_Z = 2 => span_force(0, 2, "F_B_Z", "Force span k puts on the clamp at its end B along Z, up (CableSpan.F_B_Z of span k; negative: the weight it carries)"),
    F_A_X = 3 => span_force(1, 0, "F_A_X", "Force span k+1 puts on the clamp at its end A along X (CableSpan.F_A_X of span k+1)"),
    F_A_Y = 4 => span_force(1, 1, "F_A_Y", "Force span k+1 puts on the clamp at its end A along Y (CableSpan.F_A_Y of span k+1)"),
    F_A_Z = 5 => span_force(1, 2, "F_A_Z", "Force span k+1 puts on the clamp at its end A along Z, up (CableSpan.F_A_Z of span k+1)"),
    X = 10 => crossarm(0, "x", "m", "Displacement of the crossarm hinge along X, along the line (SupportTower.x)"),
    Y = 11 => crossarm(1, "y", "m", "Displacement of the crossarm hinge along Y, across the line (SupportTower.y)"),
    Z = 12 => crossarm(2, "z", "m", "Displacement of the crossarm hinge along Z, up (SupportTower.z)"),
    VX = 13 => crossarm(3, "vx", "m/s", "Velocity of the crossarm hinge along X (SupportTower.vx)"),
    VY = 14 => crossarm(4, "vy", "m/s", "Velocity of the crossarm hinge along Y (SupportTower.vy)"),
    VZ = 15 => crossarm(5, "vz", "m/s", "Velocity of the crossarm hinge along Z (SupportTower.vz)"),
    AX = 16 => crossarm(6, "ax", "m/s2", "Acceleration of the crossarm hinge along X (prescribed motion; 0: the string feels no crossarm inertia)"),
    AY = 17 => crossarm(7, "ay", "m/s2", "Acceleration of the crossarm hinge along Y"),
    AZ = 18 => crossarm(8, "az", "m/s2", "Acceleration of the crossarm hinge along Z"),
    // Outputs: the clamp as span k's end B and as span k+1's end A (the same point).
    X_B = 20 => clamp(0, "X_B", "m", "Displacement of the clamp along X, from hanging vertical at the crossarm's rest (to CableSpan.X_B of span k)"),
    Y_B = 21 => clamp(1, "Y_B", "m", "Displacement of the clamp along Y (to CableSpan.Y_B of span k)"),
    Z_B = 22 => clamp(2, "Z_B", "m", "Displacement of the clamp along Z, up (to CableSpan.Z_B of span k)"),
    VX_B = 23 => clamp(3, "vX_B", "m/s", "Velocity of the clamp along X (to CableSpan.vX_B of span k)"),
    VY_B = 24 => clamp(4, "vY_B", "m/s", "Velocity of the clamp along Y (to CableSpan.vY_B of span k)"),
    VZ_B = 25 => clamp(5, "vZ_B", "m/s", "Velocity of the clamp along Z (to CableSpan.vZ_B of span k)"),
    X_A = 30 => clamp(0, "X_A", "m", "Displacement of the clamp along X (to CableSpan.X_A of span k+1; equal to X_B)"),
    Y_A = 31 => clamp(1, "Y_A", "m", "Displacement of the clamp along Y (to CableSpan.Y_A of span k+1)"),
    Z_A = 32 => clamp(2, "Z_A", "m", "Displacement of the clamp along Z, up (to CableSpan.Z_A of span k+1)"),
    VX_A = 33 => clamp(3, "vX_A", "m/s", "Velocity of the clamp along X (to CableSpan.vX_A of span k+1)"),
    VY_A = 34 => clamp(4, "vY_A", "m/s", "Velocity of the clamp along Y (to CableSpan.vY_A of span k+1)"),
    VZ_A = 35 => clamp(5, "vZ_A", "m/s", "Velocity of the clamp along Z (to CableSpan.vZ_A of span k+1)"),
    PHI_X = 40 => state_output(0, "phi_x", "rad", "Swing of the insulator string along the line: the clamp moves towards +X for phi_x > 0"),
    PHI_Y = 41 => state_output(1, "phi_y", "rad", "Swing of the insulator string across the line: the clamp moves towards +Y for phi_y > 0 (|phi_y| < 1.4 rad)"),
    OMEGA_X = 42 => state_output(2, "omega_x", "rad/s", "Rate of phi_x"),
    OMEGA_Y = 43 => state_output(3, "omega_y", "rad/s", "Rate of phi_y"),
    TENSION = 44 => V::output("T_string", "N", "Axial force of the string at the crossarm, R . e (> 0: tension)")
        .value(|m| m.evaluation().tension).depends_on(DRIVE).tangent(|t| t.tension),
    F_X = 45 => reaction(0, "F_x", "Force the string puts on the crossarm along X (to SupportTower.F_x)"),
    F_Y = 46 => reaction(1, "F_y", "Force the string puts on the crossarm along Y (to SupportTower.F_y)"),
    F_Z = 47 => reaction(2, "F_z", "Force the string puts on the crossarm along Z, up (to SupportTower.F_z; negative: the weight it carries)"),
    ENERGY = 48 => V::output("E_mech", "J", "Mechanical energy: prescribed crossarm, the string's relative to the hinge (1/2 I |de/dt|^2 + g S e_z - l F.e); elastic, string and tower top together (conserved without damping under constant span forces)")
        .value(|m| m.energy()).depends_on(&energy_knowns()).tangent(|t| t.energy),
    DER_PHI_X = 50 => derivative(0, PHI_X, "rad/s", &[OMEGA_X]),
    DER_PHI_Y = 51 => derivative(1, PHI_Y, "rad/s", &[OMEGA_Y]),
    DER_OMEGA_X = 52 => derivative(2, OMEGA_X, "rad/s2", DRIVE),
    DER_OMEGA_Y = 53 => derivative(3, OMEGA_Y, "rad/s2", DRIVE),
    DER_TOP_X = 54 => derivative(4, TOP_X, "m/s", &[TOP_VX]),
    DER_TOP_Y = 55 => derivative(5, TOP_Y, "m/s", &[TOP_VY]),
    DER_TOP_Z = 56 => derivative(6, TOP_Z, "m/s", &[TOP_VZ]),
    DER_TOP_VX = 57 => derivative(7, TOP_VX, "m/s2", DRIVE),
    DER_TOP_VY = 58 => derivative(8, TOP_VY, "m/s2", DRIVE),
    DER_TOP_VZ = 59 => derivative(9, TOP_VZ, "m/s2", DRIVE),
    TOP_X = 60 => state_output(4, "x_top", "m", "Elastic crossarm: displacement of the tower top (the hinge) along X (at its start value x0 when the crossarm is prescribed)"),
    TOP_Y = 61 => state_output(5, "y_top", "m", "Elastic crossarm: displacement of the tower top along Y"),
    TOP_Z = 62 => state_output(6, "z_top", "m", "Elastic crossarm: displacement of the tower top along Z, up"),
    TOP_VX = 63 => state_output(7, "vx_top", "m/s", "Elastic crossarm: velocity of the tower top along X"),
    TOP_VY = 64 => state_output(8, "vy_top", "m/s", "Elastic crossarm: velocity of the tower top along Y"),
    TOP_VZ = 65 => state_output(9, "vz_top", "m/s", "Elastic crossarm: velocity of the tower top along Z"),
    // Parameters.
    LENGTH = 100 => param("l", "m", "Length of the insulator string from the crossarm hinge to the clamp", 3.0, |p| &mut p.length).above(0.0).max(100.0),
    STRING_MASS = 101 => param("m_string", "kg", "Mass of the string, uniform along its length", 60.0, |p| &mut p.string_mass).min(0.0).max(1e5),
    TIP_MASS = 102 => param("m_tip", "kg", "Point mass at the clamp: clamp, yoke, counterweights (m_string + m_tip > 0)", 10.0, |p| &mut p.tip_mass).min(0.0).max(1e5),
    DAMPING = 103 => param("c_swing", "N.m.s", "Viscous rotational damping at the hinge: torque -c_swing e x de/dt", 50.0, |p| &mut p.damping).min(0.0).max(1e9).tunable(),
    GRAVITY = 104 => param("g", "m/s2", "Gravitational acceleration", 9.81, |p| &mut p.gravity).above(0.0).max(100.0),
    CROSSARM = 105 => V::parameter("crossarm", "", "What the string hangs from: 0 = prescribed (the inputs x ... az), 1 = elastic (SupportTower's tower top M, f_x ... zeta_z; the inputs x ... az unused)")
        .start(Crossarm::Prescribed as i32)
        .enumeration(&CROSSARM_TYPE, |m| m.crossarm_kind as i32, |m, v| m.crossarm_kind = Crossarm::ALL[v as usize]),
    PHI_X0 = 110 => initial(0, "phi_x0", "rad", "Initial phi_x"),
    PHI_Y0 = 111 => initial(1, "phi_y0", "rad", "Initial phi_y (|phi_y0| < 1.4 rad)"),
    OMEGA_X0 = 112 => initial(2, "omega_x0", "rad/s", "Initial omega_x"),
    OMEGA_Y0 = 113 => initial(3, "omega_y0", "rad/s", "Initial omega_y"),
    REL_TOL = 120 => V::rel_tol(1e-8),
    // The elastic crossarm's tower top, by SupportTower's names and rows.
    TOWER_MASS = 130 => tower_parameter(0),
    TOWER_F_X = 131 => tower_parameter(1),
    TOWER_F_Y = 132 => tower_parameter(2),
    TOWER_F_Z = 133 => tower_parameter(3),
    TOWER_ZETA_X = 134 => tower_parameter(4),
    TOWER_ZETA_Y = 135 => tower_parameter(5),
    TOWER_ZETA_Z = 136 => tower_parameter(6),
    TOWER_X0 = 140 => top_initial(0),
    TOWER_Y0 = 141 => top_initial(1),
    TOWER_VX0 = 142 => top_initial(2),
    TOWER_VY0 = 143 => top_initial(3),
    TOWER_Z0 = 144 => top_initial(4),
    TOWER_VZ0 = 145 => top_initial(5),
}

type V = icedsection_fmi::Variable<Suspension>;

/// End force input `i` (X, Y, Z) of span port `port` (0: span k's end B, 1: span k+1's end A).
fn span_force(port: usize, i: usize, name: &str, description: &str) -> V {
    let j = 3 * port + i;
    V::input(name, "N", description)
        .start(0.0)
        .unbounded()
        .real(move |m| m.force[j], move |m, v| m.force[j] = v)
        .seed(move |d, s| d.force[j] += s)
}

/// Crossarm input `i` of (x, y, z, vx, vy, vz, ax, ay, az).
fn crossarm(i: usize, name: &str, unit: &'static str, description: &str) -> V {
    V::input(name, unit, description)
        .start(0.0)
        .unbounded()
        .real(move |m| m.crossarm[i], move |m, v| m.crossarm[i] = v)
        .seed(move |d, s| d.crossarm[i] += s)
}

/// Clamp output `i` of (x, y, z, vx, vy, vz): the crossarm's plus the string's.
fn clamp(i: usize, name: &str, unit: &'static str, description: &str) -> V {
    // The hinge: the crossarm input (prescribed) or the tower-top state (elastic).
    let hinge = [vr::X + i as u32, vr::TOP_X + i as u32];
    let knowns: Vec<u32> = if i < 3 {
        [&hinge[..], &[vr::PHI_X, vr::PHI_Y]].concat()
    } else {
        [
            &hinge[..],
            &[vr::PHI_X, vr::PHI_Y, vr::OMEGA_X, vr::OMEGA_Y],
        ]
        .concat()
    };
    V::output(name, unit, description)
        .value(move |m| m.clamp()[i])
        .depends_on(&knowns)
        .tangent(move |t| t.clamp[i])
}

fn reaction(i: usize, name: &str, description: &str) -> V {
    V::output(name, "N", description)
        .value(move |m| m.evaluation().reaction[i])
        .depends_on(DRIVE)
        .tangent(move |t| t.reaction[i])
}

/// State `i` of (φ_x, φ_y, ω_x, ω_y, x, y, z, ẋ, ẏ, ż), an output.
fn state_output(i: usize, name: &str, unit: &'static str, description: &str) -> V {
    let own = if i < 4 {
        vr::PHI_X + i as u32
    } else {
        vr::TOP_X + (i - 4) as u32
    };
    let row = V::output(name, unit, description)
        .value(move |m| m.state[i])
        .depends_on(&[own])
        .seed(move |d, s| d.state[i] += s)
        .tangent(move |t| t.state[i]);
    if i < 2 {
        row.display("deg")
    } else {
        row
    }
}

/// The derivative of state `i`, with the knowns it depends on.
fn derivative(i: usize, state: u32, unit: &'static str, knowns: &[u32]) -> V {
    V::derivative(state, unit, "Rate of the state (Model Exchange)")
        .value(move |m| m.instant_at(&m.state).derivative[i])
        .depends_on(knowns)
        .tangent(move |t| t.derivative[i])
}

fn param(
    name: &str,
    unit: &'static str,
    description: &str,
    start: f64,
    field: fn(&mut icedsection_physics::suspension::SuspensionParams) -> &mut f64,
) -> V {
    V::parameter(name, unit, description).start(start).real(
        move |m| *field(&mut m.params.clone()),
        move |m, v| *field(&mut m.params) = v,
    )
}

/// The start value of state `i`; before initialisation it is the state too.
fn initial(i: usize, name: &str, unit: &'static str, description: &str) -> V {
    let row = initial_state::<Suspension>(
        i,
        name,
        unit,
        description,
        |m| &m.initial,
        |m| (&mut m.initial, &mut m.state, m.clock.initialized),
    );
    if i < 2 {
        row.display("deg").min(-1.4).max(1.4)
    } else {
        row.min(-100.0).max(100.0)
    }
}

/// The start value of tower-top state `i` (SupportTower's order x, y, ẋ, ẏ, z, ż), held in the
/// physics' order (x, y, z, ẋ, ẏ, ż) after the string's four.
fn top_initial(i: usize) -> V {
    const SLOT: [usize; 6] = [4, 5, 7, 8, 6, 9];
    tower_initial::<Suspension>(
        i,
        SLOT[i],
        |m| &m.initial,
        |m| (&mut m.initial, &mut m.state, m.clock.initialized),
    )
}

pub static UNITS: &[UnitDef] = &[
    units::ONE,
    units::JOULE,
    units::HZ,
    units::M,
    units::M_PER_S,
    units::M_PER_S2,
    units::KG,
    units::N,
    units::N_M_S,
    units::RAD,
    units::RAD_PER_S,
    units::RAD_PER_S2,
];

/// The suspension point's ports: span k's end B, span k+1's end A, and its crossarm as a
/// SupportTower's span end.
pub static TERMINALS: &[Terminal] = &[
    Terminal {
        name: "end_B",
        kind: ports::SPAN_END,
        description: "The clamp as span k's end B: motion out, span k's end force in",
        members: &ports::SPAN_END_B,
    },
    Terminal {
        name: "end_A",
        kind: ports::SPAN_END,
        description: "The clamp as span k+1's end A: motion out, span k+1's end force in",
        members: &ports::SPAN_END_A,
    },
    Terminal {
        name: "crossarm",
        kind: ports::SPAN_END,
        description:
            "The hinge on a SupportTower's span end: crossarm motion in, the string's force out",
        members: &ports::SPAN_END_SUPPORT,
    },
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "SuspensionPoint",
    model_identifier: "SuspensionPoint",
    guid: "{9a7c2e51-4b3d-4f6a-8e20-70e5a0b00007}",
    description: "Suspension insulator string of an intermediate tower: a rigid pendulum swinging \
                  along and across the line from a moving crossarm (prescribed, or an elastic \
                  tower top), carrying the end B of span k and the end A of span k+1",
    version: env!("CARGO_PKG_VERSION"),
    units: UNITS,
    default_experiment: (0.0, 60.0, 1e-8, 0.01),
    terminals: TERMINALS,
    documentation: include_str!("doc.html"),
    resources: &[],
};
