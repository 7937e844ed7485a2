//! Wind speeds at stations along the span (docs/span.md, "Wind along the span"): the speed at
//! every Gauss point linear in ξ between m stations at ξ_i = i/(m−1), against independent
//! closed forms: equal stations are the uniform wind, a speed linear from A to B gives the
//! end reactions of the distributed drag ½ ρ D C_D U(ξ)², and the exact tangent along each
//! station speed equals central differences.

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use icedsection::physics::span::{
    Direction, EndMotion, Loads, SpanParams, SpanSystem, MAX_WIND_STATIONS,
};
use icedsection::physics::{AeroTable, Wind};

fn illustrative() -> AeroTable {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("fmu/resources/iced_conductor_illustrative.csv");
    AeroTable::from_file(&path).unwrap()
}

/// C_D constant, C_L = C_M = 0 over the full turn.
fn drag_only(cd: f64) -> AeroTable {
    let rows: String = (0..72)
        .map(|k| format!("{}.0,{cd},0.0,0.0\n", 5 * k))
        .collect();
    AeroTable::parse(
        &format!("alpha_deg,CD,CL,CM\n{rows}"),
        Path::new("drag.csv"),
    )
    .unwrap()
}

/// An eccentric span galloping at a generic state with moving ends.
fn galloping(quasi_static_twist: bool) -> (SpanSystem, EndMotion, Vec<f64>, Wind) {
    let mut p = SpanParams {
        modes: [3, 2, 2],
        quasi_static_twist,
        chord_angle: 0.1,
        reference_rotation: -0.66,
        ..SpanParams::default()
    };
    p.section.eccentricity = 0.004;
    let s = SpanSystem::new(p).unwrap();
    let state: Vec<f64> = (0..s.state_len())
        .map(|i| 0.01 * (1.0 + i as f64).sin())
        .collect();
    let ends = EndMotion {
        displacement: [[0.001, 0.002, -0.003], [0.0, -0.001, 0.002]],
        velocity: [[0.01, -0.02, 0.005], [0.0, 0.01, -0.01]],
        acceleration: [[0.0; 3]; 2],
    };
    let wind = Wind {
        speed: 12.0,
        psi: 0.3,
        phi: 1.3,
    };
    (s, ends, state, wind)
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!(
        (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs())),
        "{what}: {a} vs {b}"
    );
}

#[test]
fn equal_station_speeds_are_the_uniform_wind() {
    let table = illustrative();
    for quasi_static_twist in [false, true] {
        let (s, ends, state, wind) = galloping(quasi_static_twist);
        let uniform: Loads = Some((&table, &wind, &[]));
        let d0 = s.derivative_with(uniform, [0.0; 3], &ends, &state).unwrap();
        let e0 = s.evaluate(uniform, &ends, &state).unwrap();
        for m in 2..=MAX_WIND_STATIONS {
            // U of the wind is not used with stations.
            let other = Wind { speed: 3.0, ..wind };
            let speeds = vec![wind.speed; m];
            let loads: Loads = Some((&table, &other, &speeds));
            let d = s.derivative_with(loads, [0.0; 3], &ends, &state).unwrap();
            let scale = d0.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            for (a, b) in d.iter().zip(&d0) {
                assert!((a - b).abs() <= 1e-12 * scale, "m = {m}: {a} vs {b}");
            }
            let e = s.evaluate(loads, &ends, &state).unwrap();
            for (fa, fb) in e
                .end_force
                .iter()
                .flatten()
                .zip(e0.end_force.iter().flatten())
            {
                close(*fa, *fb, 1e-12, "end force");
            }
            close(e.energy, e0.energy, 1e-12, "energy");
            close(e.tension_increment, e0.tension_increment, 1e-12, "h");
        }
    }
}

/// The static equilibrium under the loads `loads`, ends at rest: the amplitudes q with ṗ = 0 at
/// p = 0 (Newton, central-difference Jacobian).
fn static_state(s: &SpanSystem, loads: Loads) -> Vec<f64> {
    let n = s.n;
    let ends = EndMotion::default();
    let force = |q: &[f64]| {
        let d = s
            .derivative_with(loads, [0.0; 3], &ends, &s.static_state(q))
            .unwrap();
        nalgebra::DVector::from_column_slice(&d[n..])
    };
    let mut q = vec![0.0; n];
    for _ in 0..30 {
        let f = force(&q);
        let jac = nalgebra::DMatrix::from_fn(n, n, |_, _| 0.0);
        let mut jac = jac;
        for j in 0..n {
            let h = 1e-7;
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[j] += h;
            qm[j] -= h;
            jac.set_column(j, &((force(&qp) - force(&qm)) / (2.0 * h)));
        }
        let dq = jac.lu().solve(&(-f)).unwrap();
        for (qi, d) in q.iter_mut().zip(dq.iter()) {
            *qi += d;
        }
        if dq.amax() < 1e-14 {
            break;
        }
    }
    s.static_state(&q)
}

/// A speed linear from U_A at A to U_B at B (m = 2, and m = 3, 5 with the stations on the same
/// line), drag only (C_D constant, C_L = C_M = 0, R_δ = 0, L_e = 0), ψ = 0, ϕ = 90°: at rest in
/// the static equilibrium the horizontal reactions across the line are the closed-form
/// integrals of q(ξ) = ½ ρ D C_D (U_A + (U_B − U_A) ξ)² against 1 − ξ and ξ, times L
/// ([Irvine1981] §2.2: the out-of-plane reactions of a taut string are the lever rule of the
/// load). The end forces come from the equilibrium of the whole span ([`SpanSystem::evaluate`]):
/// exact for any number of modes once ṗ = 0, the Gauss rule integrating the cubic exactly; what
/// is left is the Newton residual.
#[test]
fn a_linear_speed_gives_the_closed_form_reactions_of_its_drag() {
    let cd = 1.2;
    let table = drag_only(cd);
    let mut p = SpanParams::default();
    p.section.eccentricity = 0.0;
    p.section.r_delta = 0.0;
    p.reference_rotation = 0.0;
    let s = SpanSystem::new(p).unwrap();
    let sec = &s.params.section;
    let wind = Wind {
        speed: 0.0,
        psi: 0.0,
        phi: PI / 2.0,
    };
    let (ua, ub) = (8.0, 16.0);
    let (a, b) = (ua, ub - ua);
    let q0 = 0.5 * sec.air_density * sec.diameter * cd;
    let l = p.length;
    // ∫₀¹ (1−ξ)(a + bξ)² dξ and ∫₀¹ ξ (a + bξ)² dξ.
    let at_a = q0 * l * (a * a / 2.0 + a * b / 3.0 + b * b / 12.0);
    let at_b = q0 * l * (a * a / 2.0 + 2.0 * a * b / 3.0 + b * b / 4.0);
    let still = s
        .evaluate(
            None,
            &EndMotion::default(),
            &s.static_state(&vec![0.0; s.n]),
        )
        .unwrap();
    for m in [2, 3, 5] {
        let speeds: Vec<f64> = (0..m)
            .map(|i| ua + (ub - ua) * i as f64 / (m - 1) as f64)
            .collect();
        let loads: Loads = Some((&table, &wind, &speeds));
        let state = static_state(&s, loads);
        let e = s.evaluate(loads, &EndMotion::default(), &state).unwrap();
        // Global Y (across the line) is the section's x, along which ψ = 0 blows.
        let (fa, fb) = (e.end_force[0][1], e.end_force[1][1]);
        assert!(
            (fa - at_a).abs() < 1e-9 * at_a && (fb - at_b).abs() < 1e-9 * at_b,
            "m = {m}: F_A_Y = {fa} (closed form {at_a}), F_B_Y = {fb} ({at_b})"
        );
        // The drag is across the line only: the vertical reactions stay the weight's to the
        // span's second order (the out-of-plane sag stretches the cable).
        assert!(
            (e.end_force[0][2] - still.end_force[0][2]).abs() < 1e-3 * still.end_force[0][2].abs()
        );
    }
}

#[test]
fn the_tangent_along_each_station_speed_equals_central_differences() {
    let table = illustrative();
    for quasi_static_twist in [false, true] {
        let (s, ends, state, wind) = galloping(quasi_static_twist);
        for m in [2, 3, 5] {
            let speeds: Vec<f64> = (0..m)
                .map(|i| 10.0 + 1.5 * i as f64 - 0.4 * (i * i) as f64)
                .collect();
            let zero = vec![0.0; s.state_len()];
            for k in 0..m {
                let mut stations = [0.0; MAX_WIND_STATIONS];
                stations[k] = 1.0;
                let d = Direction {
                    wind: [0.0; 3],
                    stations,
                    ends: EndMotion::default(),
                    state: &zero,
                };
                let t = s
                    .tangent((&table, &wind, &speeds), &ends, &state, &d)
                    .unwrap();
                let eps = 1e-5;
                let at = |e: f64| {
                    let mut v = speeds.clone();
                    v[k] += e;
                    let loads: Loads = Some((&table, &wind, &v));
                    (
                        s.derivative_with(loads, [0.0; 3], &ends, &state).unwrap(),
                        s.evaluate(loads, &ends, &state).unwrap(),
                    )
                };
                let ((dp, ep), (dm, em)) = (at(eps), at(-eps));
                let fd = |p: f64, m: f64| (p - m) / (2.0 * eps);
                let scale = t.derivative.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                assert!(scale > 0.0, "the station speed moves the span");
                for i in 0..dp.len() {
                    let c = fd(dp[i], dm[i]);
                    assert!(
                        (t.derivative[i] - c).abs() <= 1e-6 * scale,
                        "m = {m}, station {k}, rate {i}: {} vs {c}",
                        t.derivative[i]
                    );
                }
                for e in 0..2 {
                    for i in 0..3 {
                        let c = fd(ep.end_force[e][i], em.end_force[e][i]);
                        close(t.end_force[e][i], c, 1e-6, "end force");
                    }
                }
                close(t.energy, fd(ep.energy, em.energy), 1e-6, "energy");
                for (a, (p, q)) in t.twist.iter().zip(ep.twist.iter().zip(em.twist.iter())) {
                    close(*a, fd(*p, *q), 1e-6, "twist");
                }
            }
        }
    }
}

#[test]
fn one_station_or_more_than_five_are_refused() {
    let table = illustrative();
    let (s, ends, state, wind) = galloping(false);
    for m in [1, MAX_WIND_STATIONS + 1] {
        let speeds = vec![10.0; m];
        assert!(s
            .derivative_with(Some((&table, &wind, &speeds)), [0.0; 3], &ends, &state)
            .is_none());
        let zero = vec![0.0; s.state_len()];
        let d = Direction {
            wind: [0.0; 3],
            stations: [0.0; MAX_WIND_STATIONS],
            ends: EndMotion::default(),
            state: &zero,
        };
        let e = s
            .tangent((&table, &wind, &speeds), &ends, &state, &d)
            .unwrap_err();
        assert!(e.0.starts_with(&format!("wind_stations = {m}")), "{e}");
    }
}
