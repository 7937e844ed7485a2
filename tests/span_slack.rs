//! A cable cannot push (issue 19, item 2): the span's tension T + h is held at zero once the
//! elastic stretching would make it compressive (docs/span.md, "A cable cannot push"). Checked
//! against the closed-form slack onset of the quasi-static end shape, through doStep with the
//! issue's repro (end B driven along the chord at 2 f1, no damping), and the slack state's exact
//! directional derivatives against central differences.

mod common;

use std::f64::consts::TAU;

use icedsection::models::span::variables::vr;
use icedsection::models::span::SpanModel;
use icedsection::physics::span::{Direction, EndMotion, SpanParams, SpanSystem, MAX_WIND_STATIONS};
use icedsection::physics::{AeroTable, Wind};

/// A taut horizontal span (T = 60 kN on the default 200 m conductor, λ² ≈ 1.7), whose
/// quasi-static part can go slack (below).
fn taut_span() -> SpanSystem {
    SpanSystem::new(SpanParams {
        tension: 60_000.0,
        ..SpanParams::default()
    })
    .unwrap()
}

/// End B moved by `u` along the chord (X), everything else at rest.
fn chord_wise(u: f64) -> EndMotion {
    EndMotion {
        displacement: [[0.0; 3], [u, 0.0, 0.0]],
        ..EndMotion::default()
    }
}

#[test]
fn slack_onset_at_the_closed_form_chord_shortening() {
    // End B moved along the chord by Δu, the modes at rest: the span takes Irvine's quasi-static
    // shape y = c_P ξ(1−ξ), c_P = h_qs qL²/(2T²), h_qs (1 + λ²/12) = (EA/L_e) Δu [Irvine1981 §4.3],
    // and its stretching h = (EA/L_e)(Δu + ∫Y0'y' + ½∫y'²) = h_qs + (EA/L_e) c_P²/(6L) (the
    // integrals of the parabolas in closed form). T + h = 0 at κ h_qs² + h_qs + T = 0,
    // κ = (EA/L_e) q² L³/(24 T⁴) (real roots for λ² < 6): the slack onset
    // Δu_s = h_s (1 + λ²/12) L_e/EA with h_s the root nearest zero.
    let s = taut_span();
    let p = s.params;
    let q = p.section.mass * p.gravity;
    let (l, t, k) = (p.length, s.tension, s.stretch_stiffness);
    assert!(s.lambda2 < 6.0, "λ² = {}", s.lambda2);
    let kappa = k * q * q * l.powi(3) / (24.0 * t.powi(4));
    let h_s = (-1.0 + (1.0 - 4.0 * kappa * t).sqrt()) / (2.0 * kappa);
    let u_s = h_s * (1.0 + s.lambda2 / 12.0) / k;
    let closed_form = |u: f64| {
        let h_qs = k * u / (1.0 + s.lambda2 / 12.0);
        let c_p = h_qs * q * l * l / (2.0 * t * t);
        h_qs + k * c_p * c_p / (6.0 * l)
    };
    let state = vec![0.0; 2 * s.n];
    println!(
        "slack onset: chord shortening {:.4} m (λ² = {:.2}), T = {t} N",
        -u_s, s.lambda2
    );
    for ratio in [0.5, 0.9, 0.99] {
        let st = s.evaluate(None, &chord_wise(ratio * u_s), &state).unwrap();
        let expected = closed_form(ratio * u_s);
        assert!(
            (st.tension_increment - expected).abs() < 1e-9 * t,
            "{ratio}: h = {} vs {expected}",
            st.tension_increment
        );
        assert!(t + st.tension_increment > 0.0);
    }
    for ratio in [1.01, 1.5, 3.0] {
        let st = s.evaluate(None, &chord_wise(ratio * u_s), &state).unwrap();
        // The elastic law alone would give a compressive T + h here.
        assert!(t + closed_form(ratio * u_s) < 0.0);
        assert_eq!(t + st.tension_increment, 0.0, "{ratio}: the cable is slack");
        // No pull along the chord at either end, and no push: end A's force along +X (towards
        // B) and end B's along −X are the slack cable's, zero for a horizontal chord.
        let [a, b] = st.end_force;
        assert!(
            a[0] >= -1e-9 * t && b[0] <= 1e-9 * t,
            "{ratio}: {a:?} {b:?}"
        );
    }
}

#[test]
fn end_motion_along_the_chord_at_twice_f1_never_gives_a_compressive_tension() {
    // The repro: L = 200 m, sag 5 m, end B moving along the chord, A = 0.1 m at
    // f = 2 f1 = 0.4952 Hz, modes 10 + 10 + 1, ζ = 0, U = 0 (still air). Before the slack law
    // T_total reached −9336 N and F_A_X changed sign (the cable pushed its tower).
    let mut m = SpanModel::new(Some(common::resources()));
    for (r, v) in [
        (vr::SAG, 5.0),
        (vr::U, 0.0),
        (vr::ZETA_IN, 0.0),
        (vr::ZETA_OUT, 0.0),
        (vr::ZETA_TWIST, 0.0),
    ] {
        m.set_real(r, v).unwrap();
    }
    for (r, n) in [(vr::N_IN, 10), (vr::N_OUT, 10), (vr::N_TWIST, 1)] {
        m.set_integer(r, n).unwrap();
    }
    m.setup_experiment(None, 0.0);
    m.exit_initialization().unwrap();
    let (a, omega, h) = (0.1, TAU * 0.4952, 0.01);
    let (mut min_tension, mut min_fa_x, mut slack_steps) = (f64::INFINITY, f64::INFINITY, 0);
    for k in 0..6000 {
        let t = k as f64 * h;
        let (s, c) = (omega * t).sin_cos();
        m.set_real(vr::X_B, a * s).unwrap();
        m.set_real(vr::VX_B, a * omega * c).unwrap();
        m.do_step(t, h).unwrap();
        let tension = m.get_real(vr::TENSION).unwrap();
        min_tension = min_tension.min(tension);
        min_fa_x = min_fa_x.min(m.get_real(vr::F_A).unwrap());
        slack_steps += usize::from(tension == 0.0);
    }
    println!(
        "2 f1 chord-wise drive, 60 s: min T_total {min_tension:.1} N, min F_A_X {min_fa_x:.1} N, \
         slack at {slack_steps} of 6000 communication points"
    );
    assert!(min_tension >= 0.0, "T_total = {min_tension}");
    assert!(
        min_fa_x >= 0.0,
        "F_A_X = {min_fa_x}: the cable pushes tower A"
    );
    assert!(slack_steps > 0, "the repro must reach the slack state");
}

#[test]
fn slack_state_derivatives_equal_central_differences() {
    // A slack state (end B pushed 2 Δu_s towards A, modes displaced and moving): the tension no longer
    // changes (dh = 0), the end forces and the energy do (their derivative through the slack
    // branch of the stretching energy). Each state direction against central differences.
    let s = taut_span();
    let table =
        AeroTable::from_file(&common::resources().join("iced_conductor_illustrative.csv")).unwrap();
    let wind = Wind {
        speed: 5.0,
        psi: 0.0,
        phi: std::f64::consts::FRAC_PI_2,
    };
    let n = s.n;
    let ends = chord_wise(-1.0);
    let state: Vec<f64> = (0..2 * n).map(|i| if i < n { 1e-3 } else { 0.5 }).collect();
    let at = s
        .evaluate(Some((&table, &wind, &[])), &ends, &state)
        .unwrap();
    assert_eq!(s.tension + at.tension_increment, 0.0, "the state is slack");
    let value = |x: &[f64]| {
        let st = s.evaluate(Some((&table, &wind, &[])), &ends, x).unwrap();
        let mut v: Vec<f64> = st.end_force.iter().flatten().copied().collect();
        v.push(st.energy);
        v.push(st.tension_increment);
        v
    };
    let magnitude = value(&state).iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for i in 0..2 * n {
        let mut d = vec![0.0; 2 * n];
        d[i] = 1.0;
        let tangent = s
            .tangent(
                (&table, &wind, &[]),
                &ends,
                &state,
                &Direction {
                    wind: [0.0; 3],
                    stations: [0.0; MAX_WIND_STATIONS],
                    ends: EndMotion::default(),
                    state: &d,
                },
            )
            .unwrap();
        assert_eq!(tangent.tension_increment, 0.0);
        let mut exact: Vec<f64> = tangent.end_force.iter().flatten().copied().collect();
        exact.push(tangent.energy);
        exact.push(tangent.tension_increment);
        let step = 1e-6;
        let moved = |sign: f64| {
            let x: Vec<f64> = state
                .iter()
                .zip(&d)
                .map(|(x, e)| x + sign * step * e)
                .collect();
            value(&x)
        };
        let (plus, minus) = (moved(1.0), moved(-1.0));
        let fd: Vec<f64> = plus
            .iter()
            .zip(&minus)
            .map(|(p, m)| (p - m) / (2.0 * step))
            .collect();
        let scale = fd.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let rounding = 4.0 * f64::EPSILON * magnitude / step;
        for (e, f) in exact.iter().zip(&fd) {
            assert!(
                (e - f).abs() <= 1e-6 * scale + rounding,
                "state {i}: exact {e}, central difference {f} (scale {scale})"
            );
        }
    }
}
