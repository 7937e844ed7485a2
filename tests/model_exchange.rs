//! FMI 2.0 Model Exchange and exact directional derivatives through the C API, driven in-process
//! as a master calls them: the call sequence and its state machine, states and derivatives
//! against the closed form, and fmi2GetDirectionalDerivative against central differences of the
//! same instance for any subset of unknowns and knowns in any order.

mod common;

use std::f64::consts::TAU;

use common::glue::{Glue, ERROR, OK};
use icedsection::analysis::section_stability::{Criterion, LinearModel, OperatingPoint};
use icedsection::fmi::instance::StateVector;
use icedsection::fmi::{Causality, Continuous, Start, Variables};
use icedsection::models::rotorcraft::variables::vr as rc;
use icedsection::models::rotorcraft::TetheredRotorcraft;
use icedsection::models::section::variables::vr as sec;
use icedsection::models::section::Section;
use icedsection::models::span::variables::vr as span_vr;
use icedsection::models::span::Span;
use icedsection::models::suspension::variables::vr as sus;
use icedsection::models::suspension::Suspension;
use icedsection::models::tower::variables::vr;
use icedsection::models::tower::Tower;
use icedsection::models::wind::variables::vr as wind_vr;
use icedsection::models::wind::{Mode as WindMode, WindSource};
use icedsection::models::windfield::variables::vr as field_vr;
use icedsection::models::windfield::WindField;
use icedsection::physics::section::{state_derivative_with_support, Support};
use icedsection::physics::span::{SpanParams, SpanSystem};
use icedsection::physics::{AeroTable, LoadFormulation, SectionParams, Wind};

/// The span's 60 declared states, in the order of their derivatives.
fn span_states() -> &'static [u32] {
    Span::table().states()
}

const STATES: [u32; 6] = [vr::X, vr::Y, vr::VX, vr::VY, vr::Z, vr::VZ];
const DERIVATIVES: [u32; 6] = [
    vr::DER_X,
    vr::DER_Y,
    vr::DER_VX,
    vr::DER_VY,
    vr::DER_Z,
    vr::DER_VZ,
];
const INPUTS: [u32; 5] = [vr::R_X, vr::R_Y, vr::FORCE_X, vr::FORCE_Y, vr::FORCE_Z];

/// A Model Exchange tower in continuous-time mode at a non-trivial state and input.
fn tower_in_continuous_time_mode() -> Glue<Tower> {
    let g = Glue::<Tower>::model_exchange();
    for (r, v) in [
        (vr::X0, 0.01),
        (vr::VZ0, -0.03),
        (vr::R_X, 3.0),
        (vr::FORCE_Z, -900.0),
    ] {
        assert_eq!(g.set_real(r, v), OK);
    }
    assert_eq!(g.initialise(0.0), OK);
    assert_eq!(g.new_discrete_states(), (OK, [0, 0, 0]), "no events");
    assert_eq!(g.continuous_time_mode(), OK);
    let x = [0.012, -0.004, 0.05, 0.02, -0.003, 0.01];
    assert_eq!(g.set_states(&x), OK);
    g
}

#[test]
fn tower_model_exchange_call_sequence_states_and_derivatives() {
    let g = tower_in_continuous_time_mode();
    let (s, x) = g.state_vector(StateVector::States, 6);
    assert_eq!((s, x), (OK, vec![0.012, -0.004, 0.05, 0.02, -0.003, 0.01]));
    // Closed form with the default parameters (M = 500 kg, f = 2 Hz, ζ = 0.02, L = 100 m):
    // ẍ = (L R_x + F_x)/M − 2ζω ẋ − ω² x, z̈ = F_z/M − 2ζω ż − ω² z.
    let w = TAU * 2.0;
    let expected = [
        0.05,
        0.02,
        100.0 * 3.0 / 500.0 - 2.0 * 0.02 * w * 0.05 - w * w * 0.012,
        -2.0 * 0.02 * w * 0.02 + w * w * 0.004,
        0.01,
        -900.0 / 500.0 - 2.0 * 0.02 * w * 0.01 + w * w * 0.003,
    ];
    let (s, dx) = g.state_vector(StateVector::Derivatives, 6);
    assert_eq!(s, OK);
    for (a, b) in dx.iter().zip(expected) {
        assert!(
            (a - b).abs() <= 1e-14 * b.abs().max(1.0),
            "{dx:?} vs {expected:?}"
        );
    }
    // The der(·) variables read the same values.
    for (r, d) in DERIVATIVES.iter().zip(&dx) {
        assert_eq!(g.get_real(*r), (OK, *d));
    }
    let (s, nominals) = g.state_vector(StateVector::Nominals, 6);
    assert!(s == OK && nominals.iter().all(|n| *n > 0.0));
    assert_eq!(g.event_indicators(0), OK);
    assert_eq!(g.completed_integrator_step(), (OK, [0, 0]));
    assert_eq!(g.set_time(0.25), OK);
    assert_eq!(g.get_real(vr::X), (OK, 0.012));
    // Co-simulation calls are illegal in Model Exchange, and wrong sizes are errors.
    assert_eq!(g.step(0.25, 0.01), ERROR);
    assert_eq!(g.state_vector(StateVector::States, 5).0, ERROR);
    assert!(g.take_log().contains("nx = 5 but the model has 6 states"));
    assert_eq!(g.event_indicators(1), ERROR);
    // Back to event mode and out: the full sequence a master runs.
    assert_eq!(g.event_mode(), OK);
    assert_eq!(g.new_discrete_states().0, OK);
    assert_eq!(g.continuous_time_mode(), OK);
    assert_eq!(g.terminate(), OK);
}

#[test]
fn a_non_finite_state_is_refused_naming_the_state() {
    let g = tower_in_continuous_time_mode();
    assert_eq!(g.set_states(&[0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0]), ERROR);
    let log = g.take_log();
    assert!(log.contains("vx = NaN"), "{log}");
}

/// The derivative of every unknown from central differences of the instance in state `x` along
/// known `k` (a state in `states`, else a Real input), with the difference's rounding bound
/// 10 ε |u| / eps (a large output such as a 25 kN end force loses digits in a small step).
fn central_difference<M: Continuous>(
    g: &Glue<M>,
    (states, unknowns): (&[u32], &[u32]),
    x: &[f64],
    k: u32,
    eps: f64,
) -> Vec<(f64, f64)> {
    let read = |g: &Glue<M>| -> Vec<f64> { unknowns.iter().map(|&u| g.get_real(u).1).collect() };
    let at = |d: f64| {
        if let Some(i) = states.iter().position(|&s| s == k) {
            let mut y = x.to_vec();
            y[i] += d;
            assert_eq!(g.set_states(&y), OK);
            let r = read(g);
            assert_eq!(g.set_states(x), OK);
            r
        } else {
            let v = g.get_real(k).1;
            assert_eq!(g.set_real(k, v + d), OK);
            let r = read(g);
            assert_eq!(g.set_real(k, v), OK);
            r
        }
    };
    let (plus, minus) = (at(eps), at(-eps));
    plus.iter()
        .zip(&minus)
        .map(|(p, m)| {
            (
                (p - m) / (2.0 * eps),
                10.0 * f64::EPSILON * p.abs().max(m.abs()) / eps,
            )
        })
        .collect()
}

/// Every column ∂(unknowns)/∂k for the knowns (states among the model's `states`, and inputs) by
/// fmi2GetDirectionalDerivative, checked against central differences to 1e-6 of the column's
/// largest entry.
fn checked_columns<M: Continuous>(
    g: &Glue<M>,
    (states, knowns, unknowns): (&[u32], &[u32], &[u32]),
    x: &[f64],
    eps: impl Fn(u32) -> f64,
) -> Vec<(u32, Vec<f64>)> {
    let mut columns = Vec::new();
    let mut worst = 0.0f64;
    for &k in knowns {
        let (s, exact) = g.directional(unknowns, &[k], &[1.0]);
        assert_eq!(s, OK);
        let fd = central_difference(g, (states, unknowns), x, k, eps(k));
        let scale = fd.iter().fold(f64::MIN_POSITIVE, |m, v| m.max(v.0.abs()));
        for (i, (e, &(f, rounding))) in exact.iter().zip(&fd).enumerate() {
            assert!(
                (e - f).abs() <= 1e-6 * scale + rounding,
                "∂{}/∂{k}: exact {e}, central difference {f}",
                unknowns[i]
            );
            worst = worst.max((e - f).abs() / scale);
        }
        columns.push((k, exact));
    }
    println!(
        "{}: {} columns, largest |exact - central difference| = {worst:.1e} of the column's largest entry",
        M::table().info.model_name,
        knowns.len()
    );
    columns
}

/// Every nonzero ∂unknown/∂known of `columns` is declared: the known is in the unknown's
/// ModelStructure dependencies (design §5.5, test 3: a missing dependency is a wrong sparsity
/// pattern a master would trust).
fn assert_dependencies_cover<M: Continuous>(columns: &[(u32, Vec<f64>)], unknowns: &[u32]) {
    let table = M::table();
    for (known, column) in columns {
        for (u, value) in unknowns.iter().zip(column) {
            assert!(value.is_finite(), "∂{u}/∂{known} = {value}");
            let v = table.find(*u).unwrap();
            let k = table.name(*known);
            assert!(
                *value == 0.0 || v.depends_on.contains(known),
                "∂{}/∂{k} = {value} but {k} is not among its dependencies",
                v.name
            );
        }
    }
}

#[test]
fn directional_derivatives_equal_central_differences_for_any_subset_and_order() {
    let g = tower_in_continuous_time_mode();
    let x = [0.012, -0.004, 0.05, 0.02, -0.003, 0.01];
    let unknowns: Vec<u32> = STATES.iter().chain(&DERIVATIVES).copied().collect();
    let columns = checked_columns(
        &g,
        (&STATES, &[&STATES[..], &INPUTS[..]].concat(), &unknowns),
        &x,
        |_| 1e-4,
    );
    assert_dependencies_cover::<Tower>(&columns, &unknowns);
    let column = |k: u32| &columns.iter().find(|(c, _)| *c == k).unwrap().1;
    let at = |u: u32| unknowns.iter().position(|&v| v == u).unwrap();
    // A subset of unknowns in reverse order, two knowns with a combined seed, as a master passes
    // them: the result is the same linear combination of the single columns.
    let some = [vr::DER_VX, vr::X, vr::DER_X];
    let (s, d) = g.directional(&some, &[vr::FORCE_X, vr::X], &[0.5, -2.0]);
    assert_eq!(s, OK);
    for (u, v) in some.iter().zip(&d) {
        let expected = 0.5 * column(vr::FORCE_X)[at(*u)] - 2.0 * column(vr::X)[at(*u)];
        assert!(
            (v - expected).abs() <= 1e-15 * expected.abs().max(1.0),
            "{u}: {v}"
        );
    }
    // Parameters are not knowns and cannot be unknowns.
    assert_eq!(g.directional(&[vr::DER_VX], &[vr::MASS], &[1.0]).0, ERROR);
    assert!(g.take_log().contains("(M) is not a state or a Real input"));
}

#[test]
fn co_simulation_instances_give_directional_derivatives_at_communication_points() {
    let g = Glue::<Tower>::new();
    assert_eq!(g.set_real(vr::X0, 0.02), OK);
    assert_eq!(g.initialise(0.0), OK);
    assert_eq!(g.step(0.0, 0.1), OK);
    let w = TAU * 2.0;
    let (s, d) = g.directional(&[vr::DER_VX, vr::X], &[vr::X], &[1.0]);
    assert_eq!(s, OK);
    assert!((d[0] + w * w).abs() < 1e-12 && d[1] == 1.0, "{d:?}");
    // Model Exchange functions are refused in a co-simulation instance.
    assert_eq!(g.event_mode(), ERROR);
    assert!(g
        .take_log()
        .contains("not a function of the CoSimulation interface"));
}

/// A Model Exchange suspension point swinging in both directions under unequal span forces,
/// on an accelerating crossarm and on the elastic tower top: its exact directional derivatives
/// (dual numbers) against central differences of the instance, every state and Real input, and
/// the declared dependencies.
#[test]
fn suspension_directional_derivatives_equal_central_differences() {
    for crossarm in [0, 1] {
        let g = Glue::<Suspension>::model_exchange();
        assert_eq!(g.set_integer(sus::CROSSARM, crossarm), OK);
        for (r, v) in [
            (sus::F_B_X, -20_000.0),
            (sus::F_B_Y, 300.0),
            (sus::F_B_Z, -2_000.0),
            (sus::F_A_X, 21_000.0),
            (sus::F_A_Y, 500.0),
            (sus::F_A_Z, -2_200.0),
            (sus::X, 0.01),
            (sus::VY, -0.02),
            (sus::AX, 0.4),
            (sus::AY, -0.3),
            (sus::AZ, 0.2),
        ] {
            assert_eq!(g.set_real(r, v), OK);
        }
        assert_eq!(g.initialise(0.0), OK);
        assert_eq!(g.new_discrete_states(), (OK, [0, 0, 0]));
        assert_eq!(g.continuous_time_mode(), OK);
        let states = Suspension::table().states().to_vec();
        let x = [0.3, -0.25, 0.8, -1.1, 0.01, -0.02, 0.005, 0.1, -0.05, 0.03];
        assert_eq!(g.set_states(&x), OK);
        let inputs: Vec<u32> = Suspension::table()
            .variables()
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.vr)
            .collect();
        let unknowns: Vec<u32> = Suspension::table()
            .variables()
            .iter()
            .filter(|v| v.causality == Causality::Output || v.derivative_of.is_some())
            .map(|v| v.vr)
            .collect();
        assert_eq!((inputs.len(), unknowns.len()), (15, 37));
        let knowns = [&states[..], &inputs[..]].concat();
        let columns = checked_columns(&g, (&states, &knowns, &unknowns), &x, |k| {
            if k <= sus::F_A_Z {
                1.0
            } else {
                1e-5
            }
        });
        assert_dependencies_cover::<Suspension>(&columns, &unknowns);
    }
}

#[test]
fn wind_model_exchange_has_no_states_and_follows_the_time() {
    let me = Glue::<WindSource>::model_exchange();
    let cs = Glue::<WindSource>::new();
    for g in [&me, &cs] {
        assert_eq!(g.set_integer(wind_vr::MODE, WindMode::Ramp as i32), OK);
        assert_eq!(g.initialise(0.0), OK);
    }
    assert_eq!(me.new_discrete_states(), (OK, [0, 0, 0]));
    assert_eq!(me.continuous_time_mode(), OK);
    assert_eq!(me.state_vector(StateVector::States, 0).0, OK);
    assert_eq!(me.state_vector(StateVector::Derivatives, 0).0, OK);
    let mut t = 0.0;
    for _ in 0..8 {
        assert_eq!(cs.step(t, 2.5), OK);
        t += 2.5;
        assert_eq!(me.set_time(t), OK);
        assert_eq!(me.get_real(wind_vr::U), cs.get_real(wind_vr::U), "t = {t}");
    }
    // No knowns: the derivative of every output is zero.
    assert_eq!(me.directional(&[wind_vr::U], &[], &[]), (OK, vec![0.0]));
}

#[test]
fn wind_field_model_exchange_has_no_states_and_follows_the_time() {
    let me = Glue::<WindField>::model_exchange();
    let cs = Glue::<WindField>::new();
    for g in [&me, &cs] {
        assert_eq!(g.set_string(field_vr::POSITIONS, "0, 30, 90"), OK);
        assert_eq!(g.set_real(field_vr::PERIOD, 300.0), OK);
        assert_eq!(g.initialise(0.0), OK);
    }
    assert_eq!(me.new_discrete_states(), (OK, [0, 0, 0]));
    assert_eq!(me.continuous_time_mode(), OK);
    assert_eq!(me.state_vector(StateVector::States, 0).0, OK);
    let mut t = 0.0;
    for _ in 0..8 {
        assert_eq!(cs.step(t, 0.25), OK);
        t += 0.25;
        assert_eq!(me.set_time(t), OK);
        for k in 0..3 {
            let (a, b) = (
                me.get_real(field_vr::U_FLUCT + k),
                cs.get_real(field_vr::U_FLUCT + k),
            );
            assert_eq!(a, b, "t = {t}, station {}", k + 1);
            assert_ne!(a.1, 0.0);
        }
    }
    // No knowns: the derivative of every output is zero.
    assert_eq!(
        me.directional(&[field_vr::U, field_vr::U_FLUCT + 2], &[], &[]),
        (OK, vec![0.0, 0.0])
    );
}

#[test]
fn rotorcraft_jacobian_is_the_stability_state_matrix() {
    let g = Glue::<TetheredRotorcraft>::model_exchange();
    assert_eq!(g.set_real(rc::D_THETA0, 0.01), OK);
    assert_eq!(g.initialise(0.0), OK);
    assert_eq!(g.new_discrete_states().0, OK);
    assert_eq!(g.continuous_time_mode(), OK);
    let x = [0.002, -0.001, 0.004, 0.003];
    assert_eq!(g.set_states(&x), OK);
    let states = [rc::THETA, rc::ALPHA_C, rc::OMEGA_THETA, rc::OMEGA_ALPHA];
    let inputs = [rc::D_THETA0, rc::D_ZETA];
    let ders = [
        rc::DER_THETA,
        rc::DER_ALPHA_C,
        rc::DER_OMEGA_THETA,
        rc::DER_OMEGA_ALPHA,
    ];
    let unknowns: Vec<u32> = ders
        .iter()
        .chain(&[rc::D_F_C, rc::D_X, rc::D_Z])
        .copied()
        .collect();
    let columns = checked_columns(
        &g,
        (&states, &[&states[..], &inputs[..]].concat(), &unknowns),
        &x,
        |_| 1e-5,
    );
    assert_dependencies_cover::<TetheredRotorcraft>(&columns, &unknowns);
    // ∂ẋ/∂x and ∂ẋ/∂u are the A and B of the linear model the stability analysis uses, exactly.
    let lin = g.instance_model().inner().linear().unwrap().clone();
    for (j, (_, col)) in columns.iter().enumerate() {
        for (i, value) in col.iter().take(4).enumerate() {
            let expected = if j < 4 {
                lin.a[(i, j)]
            } else {
                lin.b[(i, j - 4)]
            };
            assert_eq!(*value, expected, "({i}, {j})");
        }
    }
}

/// The span's declared state index of amplitude (`momentum` false) or momentum k of a family.
fn span_state(family: usize, k: usize, momentum: bool) -> usize {
    30 * usize::from(momentum) + 10 * family + k
}

/// A Model Exchange span in continuous-time mode: 2 in-plane, 2 out-of-plane and 2 twist modes
/// (quasi-static twist or not), eccentric ice, wind `u` with a profile on an inclined chord, both
/// ends displaced and moving; the state `x` (active states only) is set.
fn span_in_continuous_time_mode(quasi_static_twist: bool, u: f64) -> (Glue<Span>, Vec<f64>) {
    let g = Glue::<Span>::model_exchange();
    for (r, v) in [
        (span_vr::U, u),
        (span_vr::PSI, 0.3),
        (span_vr::PHI, 1.3),
        (span_vr::THETA_REF, -0.66),
        (span_vr::L_E, 0.004),
        (span_vr::CHORD_ANGLE, 0.1),
        (span_vr::ALPHA_PROFILE, 0.16),
        (span_vr::X_A, 0.01),
        (span_vr::Z_B, -0.02),
        (span_vr::VY_B, 0.03),
        (span_vr::VZ_A, -0.02),
        (span_vr::VX_B, 0.01),
    ] {
        assert_eq!(g.set_real(r, v), OK);
    }
    for r in [span_vr::N_IN, span_vr::N_OUT, span_vr::N_TWIST] {
        assert_eq!(g.set_integer(r, 2), OK);
    }
    assert_eq!(
        g.set_boolean(span_vr::TWIST_QUASI_STATIC, quasi_static_twist),
        OK
    );
    assert_eq!(g.initialise(0.0), OK);
    assert_eq!(g.new_discrete_states(), (OK, [0, 0, 0]));
    assert_eq!(g.continuous_time_mode(), OK);
    let mut x = vec![0.0; 60];
    // Amplitudes of decimetres and centiradians; momenta of modal masses ~ m L / 2 = 180 kg
    // (translations) and J L / 2 = 0.02 kg m² (twist) times rates of 0.1 m/s, 0.2 rad/s.
    for (family, amplitude, momentum) in [(0, 0.3, 18.0), (1, -0.1, -9.0), (2, 0.02, 0.004)] {
        for k in 0..2 {
            let f = 1.0 - 0.6 * k as f64;
            if family < 2 || !quasi_static_twist {
                x[span_state(family, k, false)] = f * amplitude;
                x[span_state(family, k, true)] = f * momentum;
            }
        }
    }
    assert_eq!(g.set_states(&x), OK);
    (g, x)
}

/// Every Real output and every der(·) of the span.
fn span_unknowns() -> Vec<u32> {
    let variables = Span::table().variables();
    let outputs = variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.vr);
    let derivatives = variables.iter().filter(|v| v.derivative_of.is_some());
    outputs.chain(derivatives.map(|d| d.vr)).collect()
}

const SPAN_INPUTS: [u32; 15] = [
    span_vr::U,
    span_vr::PSI,
    span_vr::PHI,
    span_vr::X_A,
    span_vr::Y_A,
    span_vr::Z_A,
    span_vr::VX_A,
    span_vr::VY_A,
    span_vr::VZ_A,
    span_vr::X_B,
    span_vr::Y_B,
    span_vr::Z_B,
    span_vr::VX_B,
    span_vr::VY_B,
    span_vr::VZ_B,
];

/// Central-difference steps, about 10⁻⁵ of each known's scale (10⁻⁶ m for the end motion).
fn span_eps(k: u32) -> f64 {
    let (a, p) = (span_vr::A_IN, span_vr::P_IN);
    match k {
        span_vr::U => 1e-4,
        span_vr::PSI | span_vr::PHI => 1e-6,
        _ if (p..p + 20).contains(&k) => 1e-4,
        _ if (p + 20..p + 30).contains(&k) => 1e-8,
        _ if (a + 20..a + 30).contains(&k) => 1e-7,
        _ => 1e-6,
    }
}

#[test]
fn span_directional_derivatives_equal_central_differences_in_both_twist_modes() {
    for quasi_static_twist in [false, true] {
        let (g, x) = span_in_continuous_time_mode(quasi_static_twist, 12.0);
        // The model's active states: those the fixture moved, 2 x (2 + 2 + 2) or, with a
        // quasi-static twist, 2 x (2 + 2).
        let active: Vec<u32> = g
            .instance_model()
            .inner()
            .active_states()
            .iter()
            .map(|&i| span_states()[i])
            .collect();
        assert_eq!(active.len(), if quasi_static_twist { 8 } else { 12 });
        let moved: Vec<u32> = span_states()
            .iter()
            .zip(&x)
            .filter(|(_, v)| **v != 0.0)
            .map(|(r, _)| *r)
            .collect();
        assert_eq!(moved, active);
        let unknowns = span_unknowns();
        let knowns = [&active[..], &SPAN_INPUTS[..]].concat();
        let columns = checked_columns(&g, (span_states(), &knowns, &unknowns), &x, span_eps);
        assert_dependencies_cover::<Span>(&columns, &unknowns);
        let column = |k: u32| &columns.iter().find(|(c, _)| *c == k).unwrap().1;
        let at = |u: u32| unknowns.iter().position(|&v| v == u).unwrap();
        // The wind and the end motion move the span: non-trivial columns, as are the couplings.
        for k in [
            span_vr::U,
            span_vr::PSI,
            span_vr::PHI,
            span_vr::VY_B,
            span_vr::X_A,
        ] {
            assert!(
                column(k).iter().any(|v| v.abs() > 1e-6),
                "column {k} is zero"
            );
        }
        // A subset of unknowns in any order and several knowns with a combined seed, as a master
        // passes them: the same linear combination of the single columns.
        let some = [
            span_vr::DER_P_IN + 11,
            span_vr::F_B + 2,
            span_vr::DER_A_IN,
            span_vr::Q_TW + 1,
            span_vr::STATION + 5,
        ];
        let knowns = [span_vr::VY_B, active[3], span_vr::U, active[0]];
        let seeds = [0.5, -2.0, 1.5, 0.25];
        let (s, d) = g.directional(&some, &knowns, &seeds);
        assert_eq!(s, OK);
        for (u, v) in some.iter().zip(&d) {
            let expected: f64 = knowns
                .iter()
                .zip(&seeds)
                .map(|(k, s)| s * column(*k)[at(*u)])
                .sum();
            assert!(
                (v - expected).abs() <= 1e-12 * expected.abs().max(1e-9),
                "{u}: {v} vs {expected}"
            );
        }
        // Inactive states: zero columns, and zero rows of their der(·) in the active columns.
        for (i, r) in span_states().iter().enumerate() {
            if active.contains(r) {
                continue;
            }
            let (s, col) = g.directional(&unknowns, &[*r], &[1.0]);
            assert_eq!(s, OK);
            assert!(col.iter().all(|v| *v == 0.0), "inactive state {r}");
            for k in &active {
                assert_eq!(column(*k)[at(span_vr::DER_A_IN + i as u32)], 0.0);
            }
        }
    }
}

#[test]
fn span_jacobian_at_rest_in_still_air_is_minus_k_and_the_inverse_mass() {
    let g = Glue::<Span>::model_exchange();
    assert_eq!(g.set_real(span_vr::U, 0.0), OK);
    // Eccentric ice off the vertical: the gravity torque stiffens the twist.
    assert_eq!(g.set_real(span_vr::L_E, 0.004), OK);
    assert_eq!(g.set_real(span_vr::GAMMA0, -1.2), OK);
    for (r, n) in [
        (span_vr::N_IN, 3),
        (span_vr::N_OUT, 2),
        (span_vr::N_TWIST, 2),
    ] {
        assert_eq!(g.set_integer(r, n), OK);
    }
    assert_eq!(g.initialise(0.0), OK);
    assert_eq!(g.new_discrete_states().0, OK);
    assert_eq!(g.continuous_time_mode(), OK);
    // K and M built afresh from the instance's parameters.
    let params: SpanParams = *g.instance_model().inner().params();
    assert_eq!(
        (params.modes, params.section.eccentricity),
        ([3, 2, 2], 0.004)
    );
    let system = SpanSystem::new(params).unwrap();
    let (k, m) = (system.stiffness(), system.mass());
    let m_inv = m.clone().try_inverse().unwrap();
    let n = system.n;
    let active: Vec<usize> = (0..3).chain(10..12).chain(20..22).collect();
    assert_eq!(active.len(), n);
    let (scale_k, scale_m) = (k.amax(), m_inv.amax());
    for (j, &sj) in active.iter().enumerate() {
        let ders: Vec<u32> = active
            .iter()
            .map(|&i| span_vr::DER_P_IN + i as u32)
            .chain(active.iter().map(|&i| span_vr::DER_A_IN + i as u32))
            .collect();
        let (s, d_q) = g.directional(&ders, &[span_vr::A_IN + sj as u32], &[1.0]);
        assert_eq!(s, OK);
        let (_, d_p) = g.directional(&ders, &[span_vr::P_IN + sj as u32], &[1.0]);
        for i in 0..n {
            // ∂ṗ/∂q = −K, ∂q̇/∂q = 0, ∂q̇/∂p = M⁻¹.
            assert!(
                (d_q[i] + k[(i, j)]).abs() <= 1e-12 * scale_k,
                "K ({i}, {j})"
            );
            assert_eq!(d_q[n + i], 0.0);
            assert!(
                (d_p[n + i] - m_inv[(i, j)]).abs() <= 1e-12 * scale_m,
                "M^-1 ({i}, {j})"
            );
        }
    }
}

#[test]
fn span_model_exchange_call_sequence_and_inactive_states() {
    let (g, x) = span_in_continuous_time_mode(false, 12.0);
    let (s, states) = g.state_vector(StateVector::States, 60);
    assert_eq!((s, &states), (OK, &x));
    let (s, dx) = g.state_vector(StateVector::Derivatives, 60);
    assert_eq!(s, OK);
    for (i, (d, v)) in dx.iter().zip(&x).enumerate() {
        // The der(·) variables read the same values; inactive states do not move.
        assert_eq!(g.get_real(span_vr::DER_A_IN + i as u32), (OK, *d));
        if *v == 0.0 {
            assert_eq!(*d, 0.0, "der of inactive state {i}");
        }
    }
    // q̇ = M⁻¹ (p − B v_qs) moves the amplitudes; the momenta feel the restoring forces.
    assert!(dx[0] != 0.0 && dx[30] != 0.0);
    let (s, nominals) = g.state_vector(StateVector::Nominals, 60);
    assert!(s == OK && nominals.iter().all(|n| *n > 0.0));
    assert_eq!(g.completed_integrator_step(), (OK, [0, 0]));
    // In Model Exchange the inputs are used as set: a new time changes nothing.
    assert_eq!(g.set_time(0.5), OK);
    assert_eq!(g.state_vector(StateVector::Derivatives, 60).1, dx);
    // A value set on an inactive state (as a master's difference-quotient Jacobian does) is
    // ignored: it reads back 0 and changes no derivative.
    let mut y = x.clone();
    y[span_state(0, 4, false)] = 1e-7;
    y[span_state(2, 9, true)] = -3e-8;
    assert_eq!(g.set_states(&y), OK);
    assert_eq!(g.state_vector(StateVector::States, 60).1, x);
    assert_eq!(g.state_vector(StateVector::Derivatives, 60).1, dx);
}

/// A co-simulation span between steps, its ends moving (their hold extrapolated over the step):
/// the directional derivatives with respect to the wind and the end velocities still equal
/// central differences of the instance (a velocity set there keeps the end where it has reached).
/// (The displacements are left out: fmi2GetReal returns the value last set, not the extrapolated
/// position the derivative is taken at, so a difference around the former is taken elsewhere.)
#[test]
fn span_co_simulation_directional_derivatives_at_a_communication_point() {
    let g = Glue::<Span>::new();
    for (r, v) in [
        (span_vr::U, 12.0),
        (span_vr::PHI, 1.3),
        (span_vr::THETA_REF, -0.66),
        (span_vr::L_E, 0.004),
        (span_vr::Q_IN1_0, 0.2),
        (span_vr::VY_B, 0.03),
        (span_vr::VX_A, -0.02),
    ] {
        assert_eq!(g.set_real(r, v), OK);
    }
    assert_eq!(g.set_integer(span_vr::N_IN, 2), OK);
    assert_eq!(g.initialise(0.0), OK);
    assert_eq!(g.step(0.0, 0.3), OK);
    let unknowns = span_unknowns();
    let knowns = [
        span_vr::U,
        span_vr::PSI,
        span_vr::PHI,
        span_vr::VX_A,
        span_vr::VY_A,
        span_vr::VZ_A,
        span_vr::VX_B,
        span_vr::VY_B,
        span_vr::VZ_B,
    ];
    let columns = checked_columns(&g, (&[], &knowns, &unknowns), &[], span_eps);
    assert_dependencies_cover::<Span>(&columns, &unknowns);
    let column = |k: u32| &columns.iter().find(|(c, _)| *c == k).unwrap().1;
    assert!(column(span_vr::VY_B).iter().any(|v| v.abs() > 1e-6));
}

const SECTION_STATES: [u32; 6] = [sec::X, sec::Y, sec::THETA, sec::VX, sec::VY, sec::OMEGA];
const SECTION_INPUTS: [u32; 9] = [
    sec::U,
    sec::PSI,
    sec::PHI,
    sec::X_S,
    sec::Y_S,
    sec::THETA_S,
    sec::VX_S,
    sec::VY_S,
    sec::OMEGA_S,
];

/// Every Real output and der(·) of the section.
fn section_unknowns() -> Vec<u32> {
    Section::table()
        .variables()
        .iter()
        .filter(|v| {
            v.derivative_of.is_some()
                || (v.causality == icedsection::fmi::Causality::Output
                    && v.ty == icedsection::fmi::VarType::Real)
        })
        .map(|v| v.vr)
        .collect()
}

/// A Model Exchange section (eccentric, reference point off the centre) in continuous-time mode,
/// with `setup` applied before initialisation, then at state `x` and a moving support.
fn section_in_continuous_time_mode(setup: impl Fn(&Glue<Section>), x: &[f64; 6]) -> Glue<Section> {
    let g = Glue::<Section>::model_exchange();
    for (r, v) in [
        (sec::U, 14.0),
        (sec::PSI, 0.6),
        (sec::PHI, 1.35),
        (sec::L_E, 0.006),
        (sec::GAMMA0, 0.4),
        (sec::R_DELTA, 0.02),
        (sec::DELTA, 0.3),
    ] {
        assert_eq!(g.set_real(r, v), OK);
    }
    setup(&g);
    assert_eq!(g.initialise(0.0), OK);
    assert_eq!(g.new_discrete_states(), (OK, [0, 0, 0]), "no events");
    assert_eq!(g.continuous_time_mode(), OK);
    for (r, v) in [
        (sec::X_S, 0.002),
        (sec::THETA_S, -0.01),
        (sec::VY_S, 0.05),
        (sec::OMEGA_S, 0.2),
    ] {
        assert_eq!(g.set_real(r, v), OK);
    }
    assert_eq!(g.set_states(x), OK);
    g
}

const SECTION_X: [f64; 6] = [0.004, -0.012, 0.15, 0.08, -0.3, 1.2];

#[test]
fn section_model_exchange_derivatives_are_the_equations_of_motion() {
    let g = section_in_continuous_time_mode(|_| {}, &SECTION_X);
    let (s, dx) = g.state_vector(StateVector::Derivatives, 6);
    assert_eq!(s, OK);
    let table = AeroTable::from_file(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("fmu/resources/iced_conductor_illustrative.csv"),
    )
    .unwrap();
    let p = SectionParams {
        eccentricity: 0.006,
        gamma0: 0.4,
        r_delta: 0.02,
        delta: 0.3,
        ..Default::default()
    };
    let wind = Wind {
        speed: 14.0,
        psi: 0.6,
        phi: 1.35,
    };
    // In Model Exchange the support motion is used as set (no hold).
    let support = Support {
        displacement: [0.002, 0.0, -0.01],
        velocity: [0.0, 0.05, 0.2],
    };
    let expected = state_derivative_with_support(&p, &table, &wind, &support, &SECTION_X).unwrap();
    assert_eq!(dx, expected.to_vec());
    for (i, d) in expected.iter().enumerate() {
        assert_eq!(g.get_real(sec::DER_X + i as u32), (OK, *d));
    }
    let (s, nominals) = g.state_vector(StateVector::Nominals, 6);
    assert_eq!(s, OK);
    assert!(nominals.iter().all(|&n| n > 0.0), "{nominals:?}");
}

/// All 15 knowns (6 states, 9 inputs) against central differences of the instance, for every
/// output and der(·): the seed formulation with a locked y, Macdonald & Larose, and a section
/// geometry's leading edge R_δ(ψ − θ), δ(ψ − θ).
#[test]
fn section_directional_derivatives_equal_central_differences() {
    let unknowns = section_unknowns();
    assert_eq!(unknowns.len(), 6 + 6 + 3 + 4 + 3 + 2);
    type Setup = Box<dyn Fn(&Glue<Section>)>;
    let cases: [(&str, Setup); 3] = [
        (
            "seed, y locked",
            Box::new(|g| assert_eq!(g.set_boolean(sec::LOCK_Y, true), OK)),
        ),
        (
            "Macdonald & Larose",
            Box::new(|g| assert_eq!(g.set_integer(sec::LOAD_FORMULATION, 1), OK)),
        ),
        (
            "crescent geometry",
            Box::new(|g| {
                for r in [sec::L_E, sec::GAMMA0, sec::R_DELTA, sec::DELTA] {
                    let v = Section::table().find(r);
                    let Some(Start::Real(start)) = v.map(|v| v.start.clone()) else {
                        panic!("{r} has no Real start value")
                    };
                    assert_eq!(g.set_real(r, start), OK);
                }
                assert_eq!(
                    g.set_string(sec::GEOMETRY, "crescent_illustrative.toml"),
                    OK
                )
            }),
        ),
    ];
    for (name, setup) in cases {
        let g = section_in_continuous_time_mode(setup, &SECTION_X);
        let knowns = [&SECTION_STATES[..], &SECTION_INPUTS[..]].concat();
        let columns = checked_columns(
            &g,
            (&SECTION_STATES, &knowns, &unknowns),
            &SECTION_X,
            |_| 1e-6,
        );
        assert_dependencies_cover::<Section>(&columns, &unknowns);
        // A subset in reverse order with a combined seed is the same combination of columns.
        let column = |k: u32| &columns.iter().find(|(c, _)| *c == k).unwrap().1;
        let at = |u: u32| unknowns.iter().position(|&v| v == u).unwrap();
        let some = [sec::DER_OMEGA, sec::FY, sec::R_Y, sec::DER_X + 4];
        let (s, d) = g.directional(&some, &[sec::PSI, sec::THETA], &[0.5, -2.0]);
        assert_eq!(s, OK);
        for (u, v) in some.iter().zip(&d) {
            let expected = 0.5 * column(sec::PSI)[at(*u)] - 2.0 * column(sec::THETA)[at(*u)];
            assert!(
                (v - expected).abs() <= 1e-12 * expected.abs().max(1.0),
                "{name} {u}: {v} vs {expected}"
            );
        }
    }
}

/// At the static equilibrium under the mean wind (velocities zero) ∂ẋ/∂x is the extended
/// criterion's state matrix of the stability analysis, to round-off; free and with a locked DOF.
#[test]
fn section_jacobian_is_the_stability_state_matrix() {
    let table = AeroTable::from_file(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("fmu/resources/iced_conductor_illustrative.csv"),
    )
    .unwrap();
    for (locked, load_formulation) in [
        ([false; 3], LoadFormulation::Seed),
        ([false, false, true], LoadFormulation::MacdonaldLarose),
    ] {
        let p = SectionParams {
            eccentricity: 0.006,
            gamma0: 0.4,
            r_delta: 0.02,
            delta: 0.3,
            locked,
            load_formulation,
            ..Default::default()
        };
        let op = OperatingPoint {
            wind: Wind {
                speed: 14.0,
                psi: 0.6,
                phi: 1.35,
            },
            theta0: 0.0,
        };
        let lin = LinearModel::new(&p, &table, &op, Criterion::Extended).unwrap();
        let a = lin.state_matrix().unwrap();
        let q = lin.position;
        let x = [q[0], q[1], q[2], 0.0, 0.0, 0.0];
        let g = section_in_continuous_time_mode(
            |g| {
                for (i, &l) in locked.iter().enumerate() {
                    assert_eq!(g.set_boolean(sec::LOCK_X + i as u32, l), OK);
                }
                assert_eq!(
                    g.set_integer(sec::LOAD_FORMULATION, load_formulation.code()),
                    OK
                );
            },
            &[0.0; 6],
        );
        for r in [sec::X_S, sec::THETA_S, sec::VY_S, sec::OMEGA_S] {
            assert_eq!(g.set_real(r, 0.0), OK);
        }
        assert_eq!(g.set_states(&x), OK);
        let der: Vec<u32> = (0..6).map(|i| sec::DER_X + i).collect();
        // Rows and columns of the free DOFs' displacements, then their velocities.
        let free: Vec<usize> = lin
            .free
            .iter()
            .copied()
            .chain(lin.free.iter().map(|i| 3 + i))
            .collect();
        let scale = a.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (j, &sj) in free.iter().enumerate() {
            let (s, col) = g.directional(&der, &[SECTION_STATES[sj]], &[1.0]);
            assert_eq!(s, OK);
            for (i, &si) in free.iter().enumerate() {
                assert!(
                    (col[si] - a[(i, j)]).abs() <= 1e-13 * scale,
                    "A[{i}][{j}]: FMU {} stability {}",
                    col[si],
                    a[(i, j)]
                );
            }
        }
    }
}
