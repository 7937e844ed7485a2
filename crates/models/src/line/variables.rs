//! The line section's variable table. Its parameters are the components' own, forwarded under
//! the co-simulation's `component.variable` names: every CableSpan parameter P as `span{j}.P`
//! (j = 1..6; CableSpan's wind input `phi` too, as a parameter; not `z_ref`, `alpha_profile`,
//! whose part the wind field takes, nor `wind_stations`, `wind.stations_per_span`'s, nor the
//! numerics), every SupportTower parameter as
//! `support{k}.P` (k = 0..6; not `span_length`, nor the numerics), SuspensionPoint's string
//! parameters as `support{k}.P` for the intermediate supports k = 1..5, and the wind field's as
//! `wind.P` (not `positions`, `heights`: the stations are the spans' chord midpoints). Each
//! forwarded row takes the component's declaration (unit, start, limits, description) and reads
//! and writes through the component's table.

use icedsection_fmi::{
    units, variables, Causality, ModelInfo, UnitDef, VarType, Variability, VariableSpec, Variables,
};
use icedsection_physics::line::MAX_SPANS;

use super::{
    Line, SpanOutput, SupportOutput, DECLARED_STATES, SPAN_STATES, STATIONS, SUPPORT_STATES,
};
use crate::span::Span;
use crate::suspension::Suspension;
use crate::tower::Tower;
use crate::windfield::WindField;

/// Outputs per span: 3 stations × (out_of_plane, in_plane, twist), h, T_total, E_mech, 6 forces.
pub const SPAN_OUTPUTS: usize = 3 * STATIONS + 9;
/// Outputs per support that are not states: F_x, F_y, F_z, T_string.
pub const SUPPORT_OUTPUTS: usize = 4;

#[rustfmt::skip]
variables! {
    Line, &INFO, super::LineDirection, super::LineTangent;
    N_SPANS = 0 => V::parameter("n_spans", "", "Number of spans (1..6): span1..span{n_spans} between the dead-end towers support0 and support{n_spans}, suspension strings at support1..support{n_spans - 1}")
        .start(1).min(1.0).max(MAX_SPANS as f64)
        .integer(|m| m.n_spans as i32, |m, v| { m.n_spans = v as usize; Ok(()) }),
    START_AT_REST = 1 => V::parameter("start_at_rest", "", "Start from the still-air static equilibrium of the section (true) or from the spans' reference configuration with the supports undeflected (false); the components' initial values (q_in1_0, x0, phi_x0, ...) are added to it")
        .start(true).boolean(|m| m.start_at_rest, |m, v| m.start_at_rest = v),
    REL_TOL = 2 => V::rel_tol(1e-6),
    MAX_STEPS = 3 => V::max_steps(100_000),
    MAX_STEP_TIME = 4 => V::max_step_time(),
    E_TOTAL = 5 => V::output("E_total", "J", "Total mechanical energy: the spans' E_mech less their static end reactions' work on the end displacements, plus the towers' and strings' energies (conserved without wind and damping, docs/line-section.md)")
        .value(|m| m.total_energy()).depends_on(&all_states()).tangent(|t| t.energy),
    STATIONS_PER_SPAN = 6 => V::parameter("wind.stations_per_span", "", "Wind field stations per span: 1 = one at each span's chord midpoint, its speed uniform over the span; 3 = at both ends and the midpoint of every span (2 n_spans + 1 stations, shared at the supports), each span's speed linear between its three (CableSpan's wind_stations = 3; docs/line-section.md, Wind)")
        .start(1).min(1.0).max(3.0)
        .integer(|m| m.stations_per_span as i32, |m, v| {
            if v == 2 {
                return Err("wind.stations_per_span = 2 is invalid: 1 or 3".into());
            }
            m.stations_per_span = v as usize;
            Ok(())
        }),
    WIND_P[wind_parameters().len()] = 100 => forward_wind,
    WIND_U[MAX_SPANS] = 150 => |j| wind_output(j, 0),
    WIND_PSI[MAX_SPANS] = 160 => |j| wind_output(j, 1),
    SPAN1[span_parameters().len()] = 1000 => |i| forward_span(0, i),
    SPAN2[span_parameters().len()] = 1200 => |i| forward_span(1, i),
    SPAN3[span_parameters().len()] = 1400 => |i| forward_span(2, i),
    SPAN4[span_parameters().len()] = 1600 => |i| forward_span(3, i),
    SPAN5[span_parameters().len()] = 1800 => |i| forward_span(4, i),
    SPAN6[span_parameters().len()] = 2000 => |i| forward_span(5, i),
    SPAN_OUT[MAX_SPANS * SPAN_OUTPUTS] = 3000 => |i| span_output(i / SPAN_OUTPUTS, i % SPAN_OUTPUTS),
    SUPPORT0[support_parameters(0).len()] = 4000 => |i| forward_support(0, i),
    SUPPORT1[support_parameters(1).len()] = 4100 => |i| forward_support(1, i),
    SUPPORT2[support_parameters(2).len()] = 4200 => |i| forward_support(2, i),
    SUPPORT3[support_parameters(3).len()] = 4300 => |i| forward_support(3, i),
    SUPPORT4[support_parameters(4).len()] = 4400 => |i| forward_support(4, i),
    SUPPORT5[support_parameters(5).len()] = 4500 => |i| forward_support(5, i),
    SUPPORT6[support_parameters(6).len()] = 4600 => |i| forward_support(6, i),
    SUPPORT_OUT[(MAX_SPANS + 1) * SUPPORT_OUTPUTS] = 5000 => |i| support_output(i / SUPPORT_OUTPUTS, i % SUPPORT_OUTPUTS),
    // The states in the order of the declared vector: the spans', then the supports'.
    SPAN_STATE[MAX_SPANS * SPAN_STATES] = 10000 => span_state,
    DER_SPAN_STATE[MAX_SPANS * SPAN_STATES] = 11000 => span_derivative,
    SUPPORT_STATE[(MAX_SPANS + 1) * SUPPORT_STATES] = 6000 => support_state,
    DER_SUPPORT_STATE[(MAX_SPANS + 1) * SUPPORT_STATES] = 6100 => support_derivative,
}

type V = icedsection_fmi::Variable<Line>;

/// CableSpan's parameters the line does not take: the wind profile (the field's) and the
/// numerics (the line's own), and its wind stations (`wind.stations_per_span`).
const SPAN_EXCLUDED: [&str; 6] = [
    "z_ref",
    "alpha_profile",
    "wind_stations",
    "rel_tol",
    "max_steps",
    "max_step_time",
];
/// CableSpan's inputs the line takes as parameters (U and ψ come from the wind field).
const SPAN_INPUTS: [&str; 1] = ["phi"];
const TOWER_EXCLUDED: [&str; 3] = ["span_length", "rel_tol", "max_step_time"];
/// SuspensionPoint's string parameters.
const STRING_PARAMETERS: [&str; 9] = [
    "l", "m_string", "m_tip", "c_swing", "g", "phi_x0", "phi_y0", "omega_x0", "omega_y0",
];
const WIND_EXCLUDED: [&str; 2] = ["positions", "heights"];

fn parameters_of<P: Variables>(keep: impl Fn(&VariableSpec) -> bool) -> Vec<&'static VariableSpec> {
    P::table().variables().iter().filter(|v| keep(v)).collect()
}

fn span_parameters() -> Vec<&'static VariableSpec> {
    parameters_of::<Span>(|v| {
        (v.causality == Causality::Parameter && !SPAN_EXCLUDED.contains(&v.name.as_str()))
            || SPAN_INPUTS.contains(&v.name.as_str())
    })
}

/// Support k's parameters: the tower top's, then (k = 1..5) the string's.
fn support_parameters(k: usize) -> Vec<(&'static VariableSpec, bool)> {
    let tower = parameters_of::<Tower>(|v| {
        v.causality == Causality::Parameter && !TOWER_EXCLUDED.contains(&v.name.as_str())
    });
    let mut out: Vec<_> = tower.into_iter().map(|v| (v, false)).collect();
    if (1..MAX_SPANS).contains(&k) {
        out.extend(
            parameters_of::<Suspension>(|v| STRING_PARAMETERS.contains(&v.name.as_str()))
                .into_iter()
                .map(|v| (v, true)),
        );
    }
    out
}

fn wind_parameters() -> Vec<&'static VariableSpec> {
    parameters_of::<WindField>(|v| {
        v.causality == Causality::Parameter && !WIND_EXCLUDED.contains(&v.name.as_str())
    })
}

/// Component `P`'s parameter `spec` as the line's `prefix.name`, read and written through `P`'s
/// table on the component `part(m, k)`: the same checks, the same start value.
fn forward<P: Variables>(
    spec: &'static VariableSpec,
    prefix: String,
    k: usize,
    part: fn(&Line, usize) -> &P,
    part_mut: fn(&mut Line, usize) -> &mut P,
) -> V {
    let vr = spec.vr;
    let t = P::table;
    let row = V::parameter("", "", "");
    let mut row = match spec.ty {
        VarType::Real => row.real_checked(
            move |m| t().get_real(part(m, k), vr).unwrap_or(f64::NAN),
            move |m, v| t().set_real(part_mut(m, k), vr, v),
        ),
        VarType::Integer => row.integer(
            move |m| t().get_integer(part(m, k), vr).unwrap_or(0),
            move |m, v| t().set_integer(part_mut(m, k), vr, v),
        ),
        VarType::Boolean => row.boolean(
            move |m| t().get_boolean(part(m, k), vr).unwrap_or(false),
            // A Boolean has no rule to break.
            move |m, v| drop(t().set_boolean(part_mut(m, k), vr, v)),
        ),
        VarType::String => row.string(
            move |m| t().get_string(part(m, k), vr).unwrap_or_default(),
            move |m, v| t().set_string(part_mut(m, k), vr, &v),
        ),
    };
    row.spec = VariableSpec {
        name: format!("{prefix}.{}", spec.name),
        vr: 0,
        causality: Causality::Parameter,
        // Fixed: the equations are built at initialisation.
        variability: Variability::Fixed,
        depends_on: Vec::new(),
        derivative_of: None,
        ..spec.clone()
    };
    row
}

fn forward_span(j: usize, i: usize) -> V {
    forward::<Span>(
        span_parameters()[i],
        format!("span{}", j + 1),
        j,
        |m, j| &m.spans[j],
        |m, j| &mut m.spans[j],
    )
}

fn forward_support(k: usize, i: usize) -> V {
    let (spec, string) = support_parameters(k)[i];
    let prefix = format!("support{k}");
    if string {
        forward::<Suspension>(
            spec,
            prefix,
            k,
            |m, k| &m.strings[k],
            |m, k| &mut m.strings[k],
        )
    } else {
        forward::<Tower>(
            spec,
            prefix,
            k,
            |m, k| &m.towers[k],
            |m, k| &mut m.towers[k],
        )
    }
}

fn forward_wind(i: usize) -> V {
    forward::<WindField>(
        wind_parameters()[i],
        "wind".into(),
        0,
        |m, _| &m.wind,
        |m, _| &mut m.wind,
    )
}

fn all_states() -> Vec<u32> {
    (0..(MAX_SPANS * SPAN_STATES) as u32)
        .map(|i| vr::SPAN_STATE + i)
        .chain((0..((MAX_SPANS + 1) * SUPPORT_STATES) as u32).map(|i| vr::SUPPORT_STATE + i))
        .collect()
}

/// Span j's states and those of its two supports: what its motion depends on directly.
fn span_knowns(j: usize) -> Vec<u32> {
    let own = (0..SPAN_STATES as u32).map(move |i| vr::SPAN_STATE + (j * SPAN_STATES) as u32 + i);
    let supports = (0..(2 * SUPPORT_STATES) as u32)
        .map(move |i| vr::SUPPORT_STATE + (j * SUPPORT_STATES) as u32 + i);
    own.chain(supports).collect()
}

fn wind_output(j: usize, c: usize) -> V {
    let n = j + 1;
    let row = if c == 0 {
        V::output(
            format!("wind.U_{n}"),
            "m/s",
            format!("Wind speed at span {n}'s station (its chord midpoint): the field's U_mean (z/z_ref)^alpha_profile + u_fluct, uniform over the span (0 when there is no span {n})"),
        )
    } else {
        V::output(
            format!("wind.psi_{n}"),
            "rad",
            format!("In-plane wind angle at span {n}'s station: psi_mean + its psi_offsets value"),
        )
        .display("deg")
    };
    row.value(move |m| m.wind_output(j, c))
        .depends_on(&[])
        .tangent(|_| 0.0)
}

/// CableSpan's declaration of output `name` (unit and description).
fn span_spec(name: &str) -> &'static VariableSpec {
    <Span as Variables>::table()
        .by_name(name)
        .unwrap_or_else(|| panic!("CableSpan has no {name}"))
}

fn span_output(j: usize, o: usize) -> V {
    let n = j + 1;
    let (name, unit, description, what, knowns) = if o < 3 * STATIONS {
        let (k, c) = (o / 3, o % 3);
        let (what, unit, text) = [
            ("out_of_plane", "m", "Out-of-plane displacement along global +Y (across the line) from the static profile"),
            ("in_plane", "m", "In-plane displacement normal to the chord (global +Z, up, for a horizontal chord) from the static profile"),
            ("twist", "rad", "Twist from the reference configuration"),
        ][c];
        (
            format!("{what}_{}", k + 1),
            unit,
            format!("{text}, at station {} (span{n}.s_{})", k + 1, k + 1),
            SpanOutput::Station(k, c),
            span_knowns(j),
        )
    } else {
        let i = o - 3 * STATIONS;
        let names = [
            "h", "T_total", "E_mech", "F_A_X", "F_A_Y", "F_A_Z", "F_B_X", "F_B_Y", "F_B_Z",
        ];
        let spec = span_spec(names[i]);
        let what = match i {
            0 => SpanOutput::TensionIncrement,
            1 => SpanOutput::Tension,
            2 => SpanOutput::Energy,
            f => SpanOutput::Force((f - 3) / 3, (f - 3) % 3),
        };
        // The end forces carry the end accelerations: every state, through the loop.
        let knowns = if i < 3 { span_knowns(j) } else { all_states() };
        (
            names[i].to_string(),
            spec.unit.unwrap_or(""),
            spec.description.clone(),
            what,
            knowns,
        )
    };
    let row = V::output(format!("span{n}.{name}"), unit, description)
        .value(move |m| m.span_output(j, what))
        .depends_on(&knowns)
        .tangent(move |t| t.span[j][o]);
    if unit == "rad" {
        row.display("deg")
    } else {
        row
    }
}

fn support_output(k: usize, o: usize) -> V {
    let (name, unit, description, what) = match o {
        3 => (
            "T_string".to_string(),
            "N",
            "Axial force of the insulator string at the crossarm, R . e (> 0: tension; 0 at a dead end)".to_string(),
            SupportOutput::StringTension,
        ),
        i => (
            format!("F_{}", ["x", "y", "z"][i]),
            "N",
            format!(
                "Force on the tower top along {}: a string's reaction on its crossarm, a dead end's span end force{}",
                ["X", "Y", "Z (up)"][i],
                if i == 2 { " (negative: the weight carried)" } else { "" }
            ),
            SupportOutput::Force(i),
        ),
    };
    V::output(format!("support{k}.{name}"), unit, description)
        .value(move |m| m.support_output(k, what))
        .depends_on(&all_states())
        .tangent(move |t| t.support[k][o])
}

const SUPPORT_STATE_NAMES: [(&str, &str, &str); SUPPORT_STATES] = [
    (
        "phi_x",
        "rad",
        "Swing of the insulator string along the line (0 at a dead end)",
    ),
    (
        "phi_y",
        "rad",
        "Swing of the insulator string across the line (0 at a dead end)",
    ),
    ("omega_x", "rad/s", "Rate of phi_x"),
    ("omega_y", "rad/s", "Rate of phi_y"),
    (
        "x",
        "m",
        "Displacement of the tower top (a string's crossarm hinge) along X, along the line",
    ),
    (
        "y",
        "m",
        "Displacement of the tower top along Y, across the line",
    ),
    ("z", "m", "Displacement of the tower top along Z, up"),
    ("vx", "m/s", "Velocity of the tower top along X"),
    ("vy", "m/s", "Velocity of the tower top along Y"),
    ("vz", "m/s", "Velocity of the tower top along Z"),
];

fn support_state(i: usize) -> V {
    let (k, c) = (i / SUPPORT_STATES, i % SUPPORT_STATES);
    let (name, unit, description) = SUPPORT_STATE_NAMES[c];
    let declared = MAX_SPANS * SPAN_STATES + i;
    let row = V::output(format!("support{k}.{name}"), unit, description)
        .value(move |m| m.declared_state(declared))
        .depends_on(&[vr::SUPPORT_STATE + i as u32])
        .seed(move |d, s| d.state[declared] += s)
        .tangent(move |t| t.states[declared]);
    if unit == "rad" {
        row.display("deg")
    } else {
        row
    }
}

fn support_derivative(i: usize) -> V {
    let c = i % SUPPORT_STATES;
    let unit = [
        "rad/s", "rad/s", "rad/s2", "rad/s2", "m/s", "m/s", "m/s", "m/s2", "m/s2", "m/s2",
    ][c];
    let declared = MAX_SPANS * SPAN_STATES + i;
    // The angles' and displacements' rates are the rates' states; the accelerations depend on
    // every state through the loop.
    let knowns = match c {
        0 | 1 => vec![vr::SUPPORT_STATE + i as u32 + 2],
        4..=6 => vec![vr::SUPPORT_STATE + i as u32 + 3],
        _ => all_states(),
    };
    V::derivative(
        vr::SUPPORT_STATE + i as u32,
        unit,
        "Rate of the state (Model Exchange)",
    )
    .value(move |m| m.declared_derivative(declared))
    .depends_on(&knowns)
    .tangent(|_| 0.0)
}

/// CableSpan's declaration of its declared state c.
fn span_state_spec(c: usize) -> &'static VariableSpec {
    let t = <Span as Variables>::table();
    t.find(t.states()[c]).expect("a declared state")
}

fn span_state(i: usize) -> V {
    let (j, c) = (i / SPAN_STATES, i % SPAN_STATES);
    let spec = span_state_spec(c);
    V::state(
        format!("span{}.{}", j + 1, spec.name),
        spec.unit.unwrap_or(""),
        spec.description.clone(),
    )
    .value(move |m| m.declared_state(i))
    .seed(move |d, s| d.state[i] += s)
}

fn span_derivative(i: usize) -> V {
    let (j, c) = (i / SPAN_STATES, i % SPAN_STATES);
    let t = <Span as Variables>::table();
    let der = t
        .variables()
        .iter()
        .find(|v| v.derivative_of == Some(t.states()[c]))
        .expect("a derivative");
    V::derivative(
        vr::SPAN_STATE + i as u32,
        der.unit.unwrap_or(""),
        der.description.clone(),
    )
    .value(move |m| m.declared_derivative(i))
    .depends_on(&span_knowns(j))
    .tangent(move |t| t.derivatives[i])
}

const _: () =
    assert!(DECLARED_STATES == MAX_SPANS * SPAN_STATES + (MAX_SPANS + 1) * SUPPORT_STATES);

pub static UNITS: &[UnitDef] = &[
    units::ONE,
    units::M,
    units::S,
    units::M_PER_S,
    units::M_PER_S2,
    units::RAD,
    units::RAD_PER_S,
    units::RAD_PER_S2,
    units::KG,
    units::KG_PER_M,
    units::KG_M2_PER_M,
    units::KG_PER_M3,
    units::M2_PER_S,
    units::HZ,
    units::N,
    units::N_M,
    units::N_M2,
    units::N_S,
    units::N_M_S,
    units::N_PER_M,
    units::JOULE,
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "LineSection",
    model_identifier: "LineSection",
    guid: "{9a7c2e51-4b3d-4f6a-8e20-70e5a0b00020}",
    description: "Line section of 1 to 6 iced cable spans between two dead-end towers, hung on \
                  suspension insulator strings on elastic tower tops, in a coherent wind field: \
                  one system, one solver",
    version: env!("CARGO_PKG_VERSION"),
    units: UNITS,
    default_experiment: (0.0, 60.0, 1e-6, 0.02),
    terminals: &[],
    documentation: include_str!("doc.html"),
    resources: &["fmu/resources/iced_conductor_illustrative.csv"],
};
