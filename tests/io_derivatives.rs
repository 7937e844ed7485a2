//! FMI 2.0 input and output derivatives (§4.2.1 `fmi2SetRealInputDerivatives`,
//! `fmi2GetRealOutputDerivatives`), written once in the core (icedsection_fmi::cosim), on the
//! models: a tower under a force ramp against its closed form, output derivatives against the
//! tower's equations and against finite differences in time of the span's outputs, and an input
//! derivative on a displacement the span holds with its velocity (replaces the hold's rate,
//! never adds to it).

mod common;

use std::f64::consts::TAU;

use common::resources;

use icedsection::fmi::testing::assert_round_trip_continues_identically;
use icedsection::fmi::{CoSim, Continuous, StepError, Variables};
use icedsection::models::span::variables::vr as span_vr;
use icedsection::models::span::Span;
use icedsection::models::tower::variables::vr;
use icedsection::models::tower::Tower;
use icedsection::models::wind::WindSource;

fn set<M: Continuous>(m: &mut CoSim<M>, values: &[(u32, f64)]) {
    for &(r, v) in values {
        m.set_real(r, v).unwrap();
    }
}

fn run<M: Continuous>(m: &mut CoSim<M>, t: &mut f64, steps: usize, h: f64) {
    for _ in 0..steps {
        m.do_step(*t, h).unwrap();
        *t += h;
    }
}

/// An undamped vertical oscillator from rest under F(t) = F0 + Ḟ t given by an input derivative
/// set once: z(t) = F0/k (1 − cos ωt) + Ḟ/k (t − sin(ωt)/ω), k = M ω² (the ramp response of
/// M z̈ + k z = F). The input reads F0 + Ḟ t after each step; setting it again clears the
/// derivative.
#[test]
fn a_force_ramp_by_input_derivative_gives_the_closed_form_response() {
    let (mass, f, f0, rate) = (2000.0, 3.0, -1000.0, 4000.0);
    let mut m = CoSim::<Tower>::new(None);
    set(&mut m, &[(vr::MASS, mass), (vr::F_Z, f), (vr::ZETA_Z, 0.0)]);
    set(&mut m, &[(vr::REL_TOL, 1e-10), (vr::FORCE_Z, f0)]);
    m.exit_initialization().unwrap();
    m.set_input_derivative(vr::FORCE_Z, 1, rate).unwrap();
    let w = TAU * f;
    let k = mass * w * w;
    let exact = |t: f64| f0 / k * (1.0 - (w * t).cos()) + rate / k * (t - (w * t).sin() / w);
    let (mut t, h) = (0.0, 0.01);
    let mut worst = 0.0f64;
    for _ in 0..100 {
        run(&mut m, &mut t, 1, h);
        worst = worst.max((m.get_real(vr::Z).unwrap() - exact(t)).abs());
        let force = m.get_real(vr::FORCE_Z).unwrap();
        assert!(
            (force - (f0 + rate * t)).abs() < 1e-9 * rate,
            "t = {t}: {force}"
        );
    }
    let scale = exact(t).abs().max(f0.abs() / k);
    assert!(worst < 1e-7 * scale, "{worst} of {scale}");
    // The zero-order hold would be far off: the ramp moved the oscillator by Ḟ t / k.
    assert!((rate * t / k) > 1e3 * worst);
    // A value set again clears the derivative: the input stays as set over the next step.
    m.set_real(vr::FORCE_Z, 500.0).unwrap();
    assert_eq!(m.input_derivative(vr::FORCE_Z), 0.0);
    run(&mut m, &mut t, 1, h);
    assert_eq!(m.get_real(vr::FORCE_Z).unwrap(), 500.0);
}

/// Refusals name the variable and the order; the state round-trips with its derivatives.
#[test]
fn bad_derivative_calls_are_refused_naming_variable_and_order() {
    let mut m = CoSim::<Tower>::new(None);
    m.exit_initialization().unwrap();
    let e = m.set_input_derivative(vr::FORCE_X, 2, 1.0).unwrap_err().0;
    assert!(e.contains("order 2") && e.contains("F_x"), "{e}");
    let e = m.set_input_derivative(vr::X, 1, 1.0).unwrap_err().0;
    assert!(
        e.contains("x (Output") && e.contains("not a continuous Real input"),
        "{e}"
    );
    let e = m
        .set_input_derivative(vr::FORCE_X, 1, f64::NAN)
        .unwrap_err()
        .0;
    assert!(e.contains("F_x") && e.contains("finite"), "{e}");
    let e = m.output_derivatives(&[vr::Z], &[2]).unwrap_err().0;
    assert!(e.contains("order 2") && e.contains("z"), "{e}");
    let e = m.output_derivatives(&[vr::FORCE_Z], &[1]).unwrap_err().0;
    assert!(e.contains("F_z is not a Real output"), "{e}");
    // Outputs that are explicit functions of time have none (maxOutputDerivativeOrder 0).
    let mut wind = CoSim::<WindSource>::new(None);
    wind.exit_initialization().unwrap();
    let u = WindSource::table().by_name("U").unwrap().vr;
    let e = wind.output_derivatives(&[u], &[1]).unwrap_err().0;
    assert!(e.contains("explicit functions of time"), "{e}");
    // A serialized state carries the derivatives.
    m.set_input_derivative(vr::FORCE_X, 1, 250.0).unwrap();
    let mut n = CoSim::<Tower>::new(None);
    n.deserialize(&m.serialize()).unwrap();
    assert_eq!(n.input_derivative(vr::FORCE_X), 250.0);
    assert_round_trip_continues_identically(m, 0.0, 0.05);
}

/// The tower's output derivatives are its equations: ẋ = v, v̇ = F/M − 2ζω v − ω² x, and
/// Ė = Σ F v − 2ζ M ω v² (the loads' power less the damping's).
#[test]
fn tower_output_derivatives_are_its_equations_of_motion() {
    let mut m = CoSim::<Tower>::new(None);
    let (mass, span) = (1500.0, 100.0);
    set(&mut m, &[(vr::MASS, mass), (vr::F_X, 2.0), (vr::F_Z, 3.0)]);
    set(
        &mut m,
        &[(vr::ZETA_X, 0.05), (vr::ZETA_Z, 0.1), (vr::X0, 0.01)],
    );
    set(
        &mut m,
        &[(vr::R_X, 3.0), (vr::FORCE_X, -200.0), (vr::FORCE_Z, 900.0)],
    );
    m.exit_initialization().unwrap();
    let mut t = 0.0;
    run(&mut m, &mut t, 17, 0.01);
    // Input derivatives change the inputs, not these outputs' first derivatives.
    m.set_input_derivative(vr::FORCE_Z, 1, 1e4).unwrap();
    let g = |r| m.get_real(r).unwrap();
    let d = m
        .output_derivatives(&[vr::X, vr::VX, vr::Z, vr::VZ, vr::ENERGY], &[1; 5])
        .unwrap();
    let (wx, wz) = (TAU * 2.0, TAU * 3.0);
    let fx = span * 3.0 - 200.0;
    let ax = fx / mass - 2.0 * 0.05 * wx * g(vr::VX) - wx * wx * g(vr::X);
    let az = 900.0 / mass - 2.0 * 0.1 * wz * g(vr::VZ) - wz * wz * g(vr::Z);
    let power = fx * g(vr::VX) + 900.0 * g(vr::VZ)
        - 2.0 * mass * (0.05 * wx * g(vr::VX).powi(2) + 0.1 * wz * g(vr::VZ).powi(2));
    let expected = [g(vr::VX), ax, g(vr::VZ), az, power];
    let energy = 0.5
        * mass
        * (g(vr::VX).powi(2)
            + g(vr::VY).powi(2)
            + g(vr::VZ).powi(2)
            + (wx * g(vr::X)).powi(2)
            + (TAU * 2.0 * g(vr::Y)).powi(2)
            + (wz * g(vr::Z)).powi(2));
    assert!((g(vr::ENERGY) - energy).abs() <= 1e-12 * energy, "{energy}");
    for (i, (a, b)) in d.iter().zip(expected).enumerate() {
        assert!(
            (a - b).abs() <= 1e-12 * b.abs().max(1e-9),
            "{i}: {a} vs {b}"
        );
    }
    assert!(power.abs() > 1.0 && ax.abs() > 1e-3);
}

/// A span with its ends moving: wind and Z_A by input derivatives, Z_B held with vZ_B (no
/// input derivative: its rate comes from the declaration `held_by`).
fn moving_span() -> CoSim<Span> {
    let mut m = CoSim::<Span>::new(Some(resources()));
    m.set_integer(span_vr::N_IN, 3).unwrap();
    set(&mut m, &[(span_vr::Q_IN1_0, 0.2)]);
    set(&mut m, &[(span_vr::REL_TOL, 1e-12), (span_vr::U, 12.0)]);
    set(&mut m, &[(span_vr::Z_B, 0.01), (span_vr::VZ_B, -0.03)]);
    m.exit_initialization().unwrap();
    let mut t = 0.0;
    run(&mut m, &mut t, 10, 0.01);
    m.set_input_derivative(span_vr::U, 1, 1.5).unwrap();
    m.set_input_derivative(span_vr::Z_A, 1, 0.04).unwrap();
    m.set_input_derivative(span_vr::X_A, 1, -0.02).unwrap();
    m
}

/// The exact output derivatives at t agree with central differences in time over tiny steps,
/// (y(t + δ) − y(t − δ)) / 2δ, for every output kind (stations, the tension increment, the
/// energy, end forces), the inputs moving along their derivatives and Z_B with its hold.
#[test]
fn span_output_derivatives_match_central_differences_in_time() {
    let mut m = moving_span();
    let names = [
        "out_of_plane_2",
        "in_plane_2",
        "twist_2",
        "h",
        "E_mech",
        "F_A_Z",
        "F_B_Z",
        "F_A_X",
    ];
    let vrs: Vec<u32> = names
        .iter()
        .map(|n| Span::table().by_name(n).unwrap().vr)
        .collect();
    let outputs =
        |m: &CoSim<Span>| -> Vec<f64> { vrs.iter().map(|&r| m.get_real(r).unwrap()).collect() };
    let delta = 2e-4;
    let before = outputs(&m);
    let t = m.time();
    m.do_step(t, delta).unwrap();
    let exact = m.output_derivatives(&vrs, &vec![1; vrs.len()]).unwrap();
    m.do_step(t + delta, delta).unwrap();
    let after = outputs(&m);
    for (i, name) in names.iter().enumerate() {
        let fd = (after[i] - before[i]) / (2.0 * delta);
        let tol = 1e-5 * exact[i].abs() + 1e-10 * before[i].abs() / delta;
        assert!(
            (fd - exact[i]).abs() <= tol,
            "{name}: exact {} vs difference {fd}",
            exact[i]
        );
        assert!(exact[i] != 0.0, "{name}");
    }
}

/// An input derivative on a held displacement replaces the hold's rate: vZ_A = 0.05 with the
/// derivative of Z_A 0.05 moves the end exactly like the hold alone (an added rate would move it
/// at 0.1 m/s), and a derivative of 0.1 moves Z_A at 0.1 m/s, not 0.15, while vZ_A stays the
/// velocity the span sees.
#[test]
fn an_input_derivative_on_a_held_displacement_replaces_the_hold_rate() {
    let build = |derivative: Option<f64>| {
        let mut m = CoSim::<Span>::new(Some(resources()));
        m.set_integer(span_vr::N_IN, 3).unwrap();
        set(&mut m, &[(span_vr::U, 0.0), (span_vr::Q_IN1_0, 0.1)]);
        set(&mut m, &[(span_vr::REL_TOL, 1e-10), (span_vr::VZ_A, 0.05)]);
        m.exit_initialization().unwrap();
        if let Some(d) = derivative {
            m.set_input_derivative(span_vr::Z_A, 1, d).unwrap();
        }
        let mut t = 0.0;
        run(&mut m, &mut t, 40, 0.01);
        m
    };
    let y2 = Span::table().by_name("in_plane_2").unwrap().vr;
    let fz = Span::table().by_name("F_A_Z").unwrap().vr;
    let (hold, same, faster) = (build(None), build(Some(0.05)), build(Some(0.1)));
    for r in [y2, fz] {
        let (a, b, c) = (
            hold.get_real(r).unwrap(),
            same.get_real(r).unwrap(),
            faster.get_real(r).unwrap(),
        );
        let scale = (a - c).abs();
        assert!(scale > 0.0);
        assert!((a - b).abs() < 1e-6 * scale, "{r}: {a} vs {b} (vs {c})");
    }
    // The end reached 0.1 m/s × 0.4 s (folded into the input at each step end).
    let z = faster.get_real(span_vr::Z_A).unwrap();
    assert!((z - 0.04).abs() < 1e-12, "{z}");
    assert_eq!(faster.get_real(span_vr::VZ_A).unwrap(), 0.05);
    // Its output derivative moves Z_A's dependants with 0.1, the hold's alone with 0.05.
    let d_fast = faster.output_derivatives(&[fz], &[1]).unwrap()[0];
    let d_hold = hold.output_derivatives(&[fz], &[1]).unwrap()[0];
    assert!((d_fast - d_hold).abs() > 1e-6 * d_hold.abs().max(1.0));
}

/// A bounded input extrapolated out of its range within the step (U ≥ 0 falling at 100 m/s² from
/// 12 m/s over 0.2 s) discards the step, naming the input, the state kept; a shorter step that
/// stays in range goes through.
#[test]
fn an_input_extrapolated_out_of_its_bounds_discards_the_step() {
    let mut m = moving_span();
    m.set_input_derivative(span_vr::U, 1, -100.0).unwrap();
    let (t, before) = (m.time(), m.serialize());
    match m.do_step(t, 0.2) {
        Err(StepError::Discard(e)) => assert!(e.contains("input U") && e.contains(">= 0"), "{e}"),
        other => panic!("{other:?}"),
    }
    assert_eq!(m.serialize(), before);
    m.do_step(t, 0.1).unwrap();
    assert!((m.get_real(span_vr::U).unwrap() - 2.0).abs() < 1e-12);
}
