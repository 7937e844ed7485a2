//! The cable span's variable table.

use icedsection_fmi::{units, variables, ModelInfo, Terminal, UnitDef};
use icedsection_physics::span::{
    check_wind_stations, DEFAULT_MODES, MAX_CHORD_ANGLE, MAX_MODES, MAX_WIND_STATIONS, TWIST,
};

use super::{Span, DECLARED_STATES};
use crate::ports;
use crate::quasi_steady::{
    cable_wind_angle, coefficient_table, load_formulation, section_parameter, wind_angle,
    wind_speed, TAU,
};

/// The mass centre below the axis in the reference configuration (ice hanging under the cable).
pub const DEFAULT_GAMMA0: f64 = -std::f64::consts::FRAC_PI_2;
pub const DEFAULT_STATIONS: [f64; 3] = [0.25, 0.5, 0.75];
/// The section's rotation in the reference configuration, −38°: the still-air angle of attack
/// ψ − θ_ref = 38° lies in the bundled table's Den Hartog range (the `cable-span wind` default).
pub const DEFAULT_THETA_REF_DEG: f64 = -38.0;
pub const DEFAULT_THETA_REF: f64 = DEFAULT_THETA_REF_DEG.to_radians();

const FAMILIES: [&str; 3] = ["in", "out", "tw"];
const FAMILY_TITLES: [&str; 3] = ["in-plane", "out-of-plane", "twist"];

#[rustfmt::skip]
variables! {
    Span, &INFO, super::SpanDirection, super::SpanTangent;
    // Inputs: the wind, then each end's displacement (X, Y, Z) and velocity (global frame).
    U = 0 => wind_speed("Wind speed U at the reference height z_ref (default 10 m/s: still air needs U = 0 set explicitly); its component U sin(phi) normal to the chord blows along (cos psi, sin psi) in the section plane"),
    PSI = 1 => wind_angle("In-plane wind angle psi, counter-clockwise from +x = horizontal across the line"),
    PHI = 2 => cable_wind_angle("Cable-wind angle phi between the wind and the chord (90 deg: normal to the cable)"),
    // Wind speeds at stations along the chord (wind_stations = m >= 2).
    U_W[MAX_WIND_STATIONS] = 3 => station_speed,
    X_A = 10 => end_displacement(0, "X_A", "Displacement of end A along X (horizontal, along the line towards B); extrapolated with vX_A in a step"),
    Y_A = 11 => end_displacement(1, "Y_A", "Displacement of end A along Y (horizontal, across the line)"),
    Z_A = 12 => end_displacement(2, "Z_A", "Displacement of end A along Z (up)"),
    VX_A = 13 => end_velocity(0, "vX_A", "Velocity of end A along X"),
    VY_A = 14 => end_velocity(1, "vY_A", "Velocity of end A along Y"),
    VZ_A = 15 => end_velocity(2, "vZ_A", "Velocity of end A along Z"),
    X_B = 20 => end_displacement(3, "X_B", "Displacement of end B along X; extrapolated with vX_B in a step"),
    Y_B = 21 => end_displacement(4, "Y_B", "Displacement of end B along Y"),
    Z_B = 22 => end_displacement(5, "Z_B", "Displacement of end B along Z"),
    VX_B = 23 => end_velocity(3, "vX_B", "Velocity of end B along X"),
    VY_B = 24 => end_velocity(4, "vY_B", "Velocity of end B along Y"),
    VZ_B = 25 => end_velocity(5, "vZ_B", "Velocity of end B along Z"),
    // End accelerations: the end forces' inertia of the quasi-static part (the motion needs none).
    AX_A = 16 => end_acceleration(0, "aX_A", "Acceleration of end A along X, for the end forces only (the inertia of the span's quasi-static part; 0 when unknown: docs/span.md, End forces)"),
    AY_A = 17 => end_acceleration(1, "aY_A", "Acceleration of end A along Y, for the end forces only"),
    AZ_A = 18 => end_acceleration(2, "aZ_A", "Acceleration of end A along Z, for the end forces only"),
    AX_B = 26 => end_acceleration(3, "aX_B", "Acceleration of end B along X, for the end forces only"),
    AY_B = 27 => end_acceleration(4, "aY_B", "Acceleration of end B along Y, for the end forces only"),
    AZ_B = 28 => end_acceleration(5, "aZ_B", "Acceleration of end B along Z, for the end forces only"),
    // Outputs: stations k = 1..3 as (out_of_plane_k, in_plane_k, twist_k) at 100 + 3 (k - 1).
    STATION[9] = 100 => station,
    TENSION_INCREMENT = 110 => V::output("h", "N", "Dynamic tension increment h = (EA/L_e) (int Y0' y' + 1/2 int (x'^2 + y'^2) + chord stretch), held at h >= -T: a slack cable carries no compression (docs/span.md, A cable cannot push)")
        .value(|m| m.outputs.tension_increment).depends_on(&displacements_and_amplitudes()).tangent(|t| t.tension_increment),
    TENSION = 111 => V::output("T_total", "N", "Chord tension at mid-span T + h, never below 0 (0: the span is slack)")
        .value(|m| m.params.static_tension() + m.outputs.tension_increment)
        .depends_on(&displacements_and_amplitudes()).tangent(|t| t.tension_increment),
    ENERGY = 112 => V::output("E_mech", "J", "Mechanical energy of the span (kinetic + elastic + gravity of the offset mass) from the reference configuration")
        .value(|m| m.outputs.energy).depends_on(&inputs_and_states()).tangent(|t| t.energy),
    F_A[3] = 120 => |i| end_force(0, i),
    F_B[3] = 123 => |i| end_force(1, i),
    Q_IN[MAX_MODES] = 130 => |k| amplitude(0, k),
    Q_OUT[MAX_MODES] = 140 => |k| amplitude(1, k),
    Q_TW[MAX_MODES] = 150 => |k| amplitude(2, k),
    // Model Exchange: 60 declared states, amplitudes then momenta, 10 modes per family.
    A_IN[3 * MAX_MODES] = 300 => |i| state_row(i, true),
    P_IN[3 * MAX_MODES] = 330 => |i| state_row(i, false),
    DER_A_IN[3 * MAX_MODES] = 400 => |i| derivative_row(i, true),
    DER_P_IN[3 * MAX_MODES] = 430 => |i| derivative_row(i, false),
    // Cable.
    LENGTH = 200 => V::parameter("L", "m", "Chord length between the supports").start(200.0).above(0.0)
        .real(|m| m.params.length, |m, v| m.params.length = v),
    CHORD_ANGLE = 201 => V::parameter("chord_angle", "rad", "Chord angle above the horizontal, end B higher when positive (|angle| < 1.2 rad)")
        .start(0.0).above(-MAX_CHORD_ANGLE).below(MAX_CHORD_ANGLE).display("deg").real(|m| m.params.chord_angle, |m, v| m.params.chord_angle = v),
    T0 = 202 => V::parameter("T", "N", "Static chord tension at mid-span (used when sag = 0)").start(25_000.0).above(0.0)
        .real(|m| m.params.tension, |m, v| m.params.tension = v),
    SAG = 203 => V::parameter("sag", "m", "Mid-span sag normal to the chord; > 0 sets T = q L^2/(8 sag), q = m g cos(chord_angle)")
        .start(0.0).min(0.0).real(|m| m.params.sag, |m, v| m.params.sag = v),
    EA = 204 => V::parameter("EA", "N", "Axial stiffness EA").start(2.9e7).above(0.0)
        .real(|m| m.params.axial_stiffness, |m, v| m.params.axial_stiffness = v),
    GJ = 205 => V::parameter("GJ", "N.m2", "Torsional stiffness GJ").start(100.0).above(0.0)
        .real(|m| m.params.torsional_stiffness, |m, v| m.params.torsional_stiffness = v),
    GRAVITY = 206 => V::parameter("g", "m/s2", "Gravitational acceleration").start(9.81).above(0.0)
        .real(|m| m.params.gravity, |m, v| m.params.gravity = v),
    // Cross-section (as the section model's).
    MASS = 210 => section_parameter("m", "kg/m", "Mass per unit length, conductor and ice", |p| &mut p.mass).above(0.0),
    INERTIA = 211 => section_parameter("J", "kg.m2/m", "Rotational inertia per unit length about the mass centre", |p| &mut p.inertia).above(0.0),
    DIAMETER = 212 => section_parameter("D", "m", "Reference dimension D of the coefficients", |p| &mut p.diameter).above(0.0),
    RHO = 213 => section_parameter("rho", "kg/m3", "Air density", |p| &mut p.air_density).above(0.0),
    NU = 214 => section_parameter("nu", "m2/s", "Kinematic viscosity of air", |p| &mut p.kinematic_viscosity).above(0.0),
    L_E = 215 => section_parameter("L_e", "m", "Ice eccentricity: mass-centre offset from the elastic axis", |p| &mut p.eccentricity).min(0.0),
    GAMMA0 = 216 => section_parameter("gamma0", "rad", "Angle of the mass centre in the reference configuration, counter-clockwise from +x (-90 deg: below the axis)", |p| &mut p.gamma0)
        .start(DEFAULT_GAMMA0).min(-TAU).max(TAU).display("deg"),
    R_DELTA = 217 => section_parameter("R_delta", "m", "Distance of the aerodynamic reference point", |p| &mut p.r_delta).min(0.0),
    DELTA = 218 => section_parameter("delta", "rad", "Angle of the reference point from the upstream direction", |p| &mut p.delta).min(-TAU).max(TAU).display("deg"),
    THETA_REF = 219 => V::parameter("theta_ref", "rad", "Rotation of the iced section in the reference configuration: still-air angle of attack psi - theta_ref")
        .start(DEFAULT_THETA_REF).min(-TAU).max(TAU).display("deg").real(|m| m.params.reference_rotation, |m, v| m.params.reference_rotation = v),
    ZETA_IN = 220 => damping(0, "zeta_in", "Structural damping ratio of every in-plane mode"),
    ZETA_OUT = 221 => damping(1, "zeta_out", "Structural damping ratio of every out-of-plane mode"),
    ZETA_TWIST = 222 => damping(2, "zeta_twist", "Structural damping ratio of every twist mode"),
    // Discretisation.
    N_IN = 230 => modes(0, "n_in", "Number of in-plane sine modes (0..10); 5 give Irvine's first three in-plane frequencies within 0.5 % for any lambda^2, seed 002's 1 only its first below the crossover (docs/span.md, Modes and their error)"),
    N_OUT = 231 => modes(1, "n_out", "Number of out-of-plane sine modes (0..10), each an exact mode of the taut cable"),
    N_TWIST = 232 => modes(2, "n_twist", "Number of twist sine modes (0..10)"),
    N_GAUSS = 233 => V::parameter("n_gauss", "", "Gauss-Legendre points for the wind loads along the span (0: 2 n_max + 12, which integrates every product of two shape functions exactly)")
        .start(0).min(0.0).max(400.0)
        .integer(|m| m.params.gauss_points as i32, |m, v| { m.params.gauss_points = v as usize; Ok(()) }),
    TWIST_QUASI_STATIC = 234 => V::parameter("twist_quasi_static", "",
        "Quasi-static twist: no twist inertia, the twist follows the torque balance at every instant; false = dynamic twist modes")
        .start(false).boolean(|m| m.params.quasi_static_twist, |m, v| m.params.quasi_static_twist = v),
    LOAD_FORMULATION = 235 => load_formulation(),
    // Wind profile.
    Z_A_GROUND = 240 => V::parameter("z_A", "m", "Height of end A above ground (wind profile)").start(20.0).above(0.0)
        .real(|m| m.params.profile.height_a, |m, v| m.params.profile.height_a = v),
    Z_REF = 241 => V::parameter("z_ref", "m", "Reference height of U").start(20.0).above(0.0)
        .real(|m| m.params.profile.reference_height, |m, v| m.params.profile.reference_height = v),
    ALPHA_PROFILE = 242 => V::parameter("alpha_profile", "1", "Power-law exponent of the wind profile U (z/z_ref)^alpha (0: uniform)")
        .start(0.0).min(0.0).max(1.0).real(|m| m.params.profile.exponent, |m, v| m.params.profile.exponent = v),
    WIND_STATIONS = 243 => V::parameter("wind_stations", "", "Wind speed stations along the chord: 0 = the speed is U (z/z_ref)^alpha_profile; m = 2..5 = the inputs U_w_1..U_w_m at xi_i = (i-1)/(m-1) from end A (both ends included), linear in xi between them, U not used for the speed (psi, phi still are) (docs/span.md, Wind along the span)")
        .start(0).min(0.0).max(MAX_WIND_STATIONS as f64)
        .integer(|m| m.wind_stations as i32, |m, v| {
            check_wind_stations(v as usize).map_err(|e| e.0)?;
            m.wind_stations = v as usize;
            Ok(())
        }),
    // Stations and initial state.
    S_1 = 250 => station_position(0, "s_1", "Station 1 as a fraction of the chord from end A"),
    S_2 = 251 => station_position(1, "s_2", "Station 2 as a fraction of the chord"),
    S_3 = 252 => station_position(2, "s_3", "Station 3 as a fraction of the chord"),
    Q_IN1_0 = 260 => initial(0, "q_in1_0", "m", "Initial amplitude of in-plane mode 1"),
    Q_OUT1_0 = 261 => initial(1, "q_out1_0", "m", "Initial amplitude of out-of-plane mode 1"),
    Q_TW1_0 = 262 => initial(2, "q_tw1_0", "rad", "Initial amplitude of twist mode 1").display("deg"),
    // Data and numerics.
    TABLE = 270 => coefficient_table(),
    REL_TOL = 271 => V::rel_tol(1e-6),
    MAX_STEPS = 272 => V::max_steps(100_000),
    MAX_STEP_TIME = 273 => V::max_step_time(),
}

type V = icedsection_fmi::Variable<Span>;

const INPUTS: [u32; 15 + MAX_WIND_STATIONS] = [
    vr::U,
    vr::PSI,
    vr::PHI,
    vr::U_W,
    vr::U_W + 1,
    vr::U_W + 2,
    vr::U_W + 3,
    vr::U_W + 4,
    vr::X_A,
    vr::Y_A,
    vr::Z_A,
    vr::VX_A,
    vr::VY_A,
    vr::VZ_A,
    vr::X_B,
    vr::Y_B,
    vr::Z_B,
    vr::VX_B,
    vr::VY_B,
    vr::VZ_B,
];
const DISPLACEMENTS: [u32; 6] = [vr::X_A, vr::Y_A, vr::Z_A, vr::X_B, vr::Y_B, vr::Z_B];
const ACCELERATIONS: [u32; 6] = [vr::AX_A, vr::AY_A, vr::AZ_A, vr::AX_B, vr::AY_B, vr::AZ_B];
const VELOCITIES: [u32; 6] = [vr::VX_A, vr::VY_A, vr::VZ_A, vr::VX_B, vr::VY_B, vr::VZ_B];

/// The value references of the 60 declared states: 30 amplitudes, then 30 momenta.
fn states() -> impl Iterator<Item = u32> {
    (0..DECLARED_STATES as u32).map(|i| vr::A_IN + i)
}

/// Every input and state: the direct dependencies of the momenta's rates and of the outputs
/// (through the rates and, for a quasi-static twist, the torque balance). ModelStructure is fixed
/// for every parameter value, so it lists the superset.
fn inputs_and_states() -> Vec<u32> {
    INPUTS.into_iter().chain(states()).collect()
}

/// The end forces' direct dependencies: every input and state, the end accelerations included.
fn end_force_knowns() -> Vec<u32> {
    ACCELERATIONS
        .into_iter()
        .chain(inputs_and_states())
        .collect()
}

/// The end displacements and the translation amplitudes: the direct dependencies of the
/// translations, the tension increment and the end forces.
fn displacements_and_amplitudes() -> Vec<u32> {
    let amplitudes = (0..2 * MAX_MODES as u32).map(|i| vr::A_IN + i);
    DISPLACEMENTS.into_iter().chain(amplitudes).collect()
}

/// Wind speed input U_w_{i+1} at station i of m (`wind_stations`): ξ = i/(m−1).
fn station_speed(i: usize) -> V {
    let fraction = |m: usize| {
        let (a, b) = (i, m - 1);
        let g = (1..=b)
            .rev()
            .find(|g| a % g == 0 && b % g == 0)
            .unwrap_or(1);
        match (a / g, b / g) {
            (0, _) => "0".to_string(),
            (a, 1) => a.to_string(),
            (a, b) => format!("{a}/{b}"),
        }
    };
    let at: Vec<String> = ((i + 1).max(2)..=MAX_WIND_STATIONS)
        .map(|m| format!("{} (m = {m})", fraction(m)))
        .collect();
    V::input(
        format!("U_w_{}", i + 1),
        "m/s",
        format!(
            "Wind speed at wind station {} when wind_stations = m >= {}: at xi = {}/(m-1) of the chord from end A, i.e. xi = {}; linear in xi between stations; U is then not used for the speed (psi, phi still are)",
            i + 1,
            (i + 1).max(2),
            i,
            at.join(", ")
        ),
    )
    .start(10.0)
    .min(0.0)
    .max(100.0)
    .real(move |m| m.station_speeds[i], move |m, v| m.station_speeds[i] = v)
    .seed(move |d, s| d.stations[i] += s)
}

fn end_displacement(i: usize, name: &str, description: &str) -> V {
    V::input(name, "m", description)
        .start(0.0)
        .unbounded()
        .real(move |m| m.ends.value[i], move |m, v| m.ends.set_value(i, v))
        .held_by(VELOCITIES[i])
        .seed(move |d, s| d.ends.displacement[i / 3][i % 3] += s)
}

fn end_velocity(i: usize, name: &str, description: &str) -> V {
    V::input(name, "m/s", description)
        .start(0.0)
        .unbounded()
        .real(move |m| m.ends.rate[i], move |m, v| m.ends.set_rate(i, v))
        .seed(move |d, s| d.ends.velocity[i / 3][i % 3] += s)
}

fn end_acceleration(i: usize, name: &str, description: &str) -> V {
    V::input(name, "m/s2", description)
        .start(0.0)
        .unbounded()
        .real(
            move |m| m.end_accelerations[i],
            move |m, v| m.end_accelerations[i] = v,
        )
        .seed(move |d, s| d.ends.acceleration[i / 3][i % 3] += s)
}

/// Output `i` of the stations: (out_of_plane_k, in_plane_k, twist_k) of station k = i / 3 + 1,
/// the physics' (x, y, θ) there (named by their direction, issue 19 item 7: x is global Y).
fn station(i: usize) -> V {
    let (k, c) = (i / 3, i % 3);
    let (name, unit, what) = [
        (
            "out_of_plane",
            "m",
            "Out-of-plane displacement along e_x = global +Y: horizontal, across the line (not along global X), positive towards +Y; from the static profile",
        ),
        (
            "in_plane",
            "m",
            "In-plane displacement along e_y = (-sin(chord_angle), 0, cos(chord_angle)) in global (X, Y, Z): normal to the chord in the line's vertical plane, positive upwards (global +Z for a horizontal chord); from the static profile",
        ),
        (
            "twist",
            "rad",
            "Twist from the reference configuration about the chord e_1 = (cos(chord_angle), 0, sin(chord_angle)) from end A to end B, positive by the right-hand rule (turning e_x = +Y towards e_y, up)",
        ),
    ][c];
    let row = V::output(
        format!("{name}_{}", k + 1),
        unit,
        format!("{what}, at station {} (s_{})", k + 1, k + 1),
    )
    .value(move |m| m.outputs.stations[k][c])
    .tangent(move |t| t.stations[k][c]);
    match c {
        2 => row.display("deg").depends_on(&inputs_and_states()),
        _ => row.depends_on(&displacements_and_amplitudes()),
    }
}

/// End force component `i` (X, Y, Z) at end `e` (A, B).
fn end_force(e: usize, i: usize) -> V {
    let end = ["A", "B"][e];
    let axis = ["X", "Y", "Z"][i];
    let mut description = format!(
        "Force the span puts on the support at end {end} along {axis}, from the equilibrium of the whole span"
    );
    if i == 2 {
        description.push_str(" (negative: the weight it carries)");
    }
    V::output(format!("F_{end}_{axis}"), "N", description)
        .value(move |m| m.outputs.end_force[e][i])
        .depends_on(&end_force_knowns())
        .tangent(move |t| t.end_force[e][i])
}

/// The amplitude output q_<family>_<k+1> (0 when that mode is not modelled).
fn amplitude(family: usize, k: usize) -> V {
    let row = V::output(
        format!("q_{}_{}", FAMILIES[family], k + 1),
        if family == TWIST { "rad" } else { "m" },
        format!(
            "Amplitude of {} sine mode {} (0 when not modelled)",
            FAMILY_TITLES[family],
            k + 1
        ),
    )
    .value(move |m| m.amplitude(family, k))
    .tangent(move |t| t.amplitudes[family * MAX_MODES + k]);
    match family {
        TWIST => row.display("deg").depends_on(&inputs_and_states()),
        _ => row.depends_on(&[vr::A_IN + (family * MAX_MODES + k) as u32]),
    }
}

/// Declared state `i` of the amplitudes (`amplitude`) or the momenta.
fn state_row(i: usize, amplitude: bool) -> V {
    let (family, k) = (i / MAX_MODES, i % MAX_MODES);
    let twist = family == TWIST;
    let (prefix, unit, what) = match (amplitude, twist) {
        (true, false) => ("a", "m", "amplitude"),
        (true, true) => ("a", "rad", "amplitude"),
        (false, false) => ("p", "N.s", "generalised momentum"),
        (false, true) => ("p", "N.m.s", "generalised momentum"),
    };
    let declared = if amplitude { i } else { 3 * MAX_MODES + i };
    V::state(
        format!("{prefix}_{}_{}", FAMILIES[family], k + 1),
        unit,
        format!(
            "State: {what} of {} mode {} (0 and constant when not modelled)",
            FAMILY_TITLES[family],
            k + 1
        ),
    )
    .value(move |m| m.states_declared()[declared])
    .seed(move |d, s| d.state[declared] += s)
}

/// The derivative of declared state `i` of the amplitudes or the momenta.
fn derivative_row(i: usize, amplitude: bool) -> V {
    let twist = i / MAX_MODES == TWIST;
    let declared = if amplitude { i } else { 3 * MAX_MODES + i };
    let state = vr::A_IN + declared as u32;
    let row = if amplitude {
        // der(a) = M^-1 (p - B v_qs): the momenta and the end velocities (the mass matrix
        // couples the families through the eccentricity).
        let momenta = (0..3 * MAX_MODES as u32).map(|j| vr::P_IN + j);
        let knowns: Vec<u32> = momenta.chain(VELOCITIES).collect();
        V::derivative(
            state,
            if twist { "rad/s" } else { "m/s" },
            "d(a)/dt = (M^-1 (p - B v_qs))_k",
        )
        .depends_on(&knowns)
    } else {
        V::derivative(
            state,
            if twist { "N.m" } else { "N" },
            "d(p)/dt = (-dV/dq - C q_dot + int Phi^T F ds)_k",
        )
        .depends_on(&inputs_and_states())
    };
    row.value(move |m| m.derivative_declared(declared))
        .tangent(move |t| t.derivatives[declared])
}

fn damping(family: usize, name: &str, description: &str) -> V {
    V::parameter(name, "1", description)
        .start(0.005)
        .min(0.0)
        .real(
            move |m| m.params.damping_ratio[family],
            move |m, v| m.params.damping_ratio[family] = v,
        )
}

fn modes(family: usize, name: &str, description: &str) -> V {
    V::parameter(name, "", description)
        .start(DEFAULT_MODES[family] as i32)
        .min(0.0)
        .max(MAX_MODES as f64)
        .integer(
            move |m| m.params.modes[family] as i32,
            move |m, v| {
                m.params.modes[family] = v as usize;
                Ok(())
            },
        )
}

fn station_position(i: usize, name: &str, description: &str) -> V {
    V::parameter(name, "1", description)
        .start(DEFAULT_STATIONS[i])
        .min(0.0)
        .max(1.0)
        .real(move |m| m.stations[i], move |m, v| m.stations[i] = v)
}

fn initial(family: usize, name: &str, unit: &'static str, description: &str) -> V {
    V::parameter(name, unit, description)
        .start(0.0)
        .unbounded()
        .real(
            move |m| m.initial[family],
            move |m, v| m.initial[family] = v,
        )
}

pub static UNITS: &[UnitDef] = &[
    units::ONE,
    units::M,
    units::S,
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
    units::N_S,
    units::N_M_S,
    units::N_M,
];

/// The span's ports: its two ends (to SupportTowers) and its wind.
pub static TERMINALS: &[Terminal] = &[
    Terminal {
        name: "end_A",
        kind: ports::SPAN_END,
        description: "End A: support motion in, end force out",
        members: &ports::SPAN_END_A,
    },
    Terminal {
        name: "end_B",
        kind: ports::SPAN_END,
        description: "End B: support motion in, end force out",
        members: &ports::SPAN_END_B,
    },
    ports::WIND_INPUT,
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "CableSpan",
    model_identifier: "CableSpan",
    guid: "{3e7a1c90-5d2b-4f8e-a6c4-0c1ab1e5a007}",
    description: "Inclined shallow iced cable span between two supports (Galerkin modes, \
                  eccentric ice, quasi-steady wind loads, support motion at both ends)",
    version: env!("CARGO_PKG_VERSION"),
    units: UNITS,
    default_experiment: (0.0, 120.0, 1e-6, 0.02),
    terminals: TERMINALS,
    documentation: include_str!("doc.html"),
    resources: &["fmu/resources/iced_conductor_illustrative.csv"],
};
