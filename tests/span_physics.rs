//! The cable span (physics::span) against closed forms: Irvine's linear frequencies and cable
//! equation, statics of the end reactions, Den Hartog onset per mode, the Mathieu tongue of
//! chord-wise support motion, energy conservation, and the one-mode span = section mapping.

mod common;

use std::f64::consts::{PI, TAU};

use common::{envelope_rate, peaks, write_table};
use icedsection::numerics::eigen::eigenvalues;
use icedsection::numerics::Dopri5;
use icedsection::physics::span::{
    irvine_symmetric, EndMotion, SpanParams, SpanSystem, IN_PLANE, OUT_OF_PLANE, TWIST,
};
use icedsection::physics::{state_derivative, AeroTable, SectionParams, Wind};
use nalgebra::DMatrix;

fn span(modes: [usize; 3], f: impl FnOnce(&mut SpanParams)) -> SpanSystem {
    let mut p = SpanParams {
        modes,
        ..SpanParams::default()
    };
    f(&mut p);
    SpanSystem::new(p).unwrap()
}

/// Non-dimensional frequencies ω̄ = ω L / √(T/m) of the span's in-plane modes, ascending.
fn in_plane_frequencies(s: &SpanSystem) -> Vec<f64> {
    let c = (s.tension / s.params.section.mass).sqrt();
    let mut w: Vec<f64> = s
        .frequencies
        .iter()
        .zip(&s.mode_families)
        .filter(|(_, &f)| f == IN_PLANE)
        .map(|(w, _)| w * s.params.length / c)
        .collect();
    w.sort_by(f64::total_cmp);
    w
}

#[test]
fn linear_frequencies_match_irvine_below_and_above_the_crossover() {
    // λ² = 4π² is the crossover where the first symmetric mode meets the first antisymmetric one.
    for tension in [25_000.0, 6_000.0] {
        let s = span([10, 10, 0], |p| p.tension = tension);
        let lambda2 = s.lambda2;
        let sym = irvine_symmetric(lambda2, 3);
        let w = in_plane_frequencies(&s);
        let mut expected: Vec<f64> = sym.clone();
        expected.extend((1..=3).map(|n| 2.0 * n as f64 * PI)); // antisymmetric: ω̄ = 2nπ
        expected.sort_by(f64::total_cmp);
        for (i, e) in expected.iter().take(5).enumerate() {
            let err = (w[i] - e).abs() / e;
            assert!(
                err < 5e-3,
                "λ² = {lambda2:.1}: mode {i}: {} vs Irvine {e} ({err:e})",
                w[i]
            );
        }
        // Out-of-plane: ω̄ = nπ exactly (the sines are its modes).
        let c = (s.tension / s.params.section.mass).sqrt();
        let mut out: Vec<f64> = s
            .frequencies
            .iter()
            .zip(&s.mode_families)
            .filter(|(_, &f)| f == OUT_OF_PLANE)
            .map(|(w, _)| w * s.params.length / c)
            .collect();
        out.sort_by(f64::total_cmp);
        for (n, w) in out.iter().enumerate() {
            let e = (n + 1) as f64 * PI;
            assert!((w - e).abs() < 1e-10 * e, "out-of-plane {n}: {w} vs {e}");
        }
        if tension == 25_000.0 {
            assert!(
                lambda2 < 4.0 * PI * PI && sym[0] < 2.0 * PI,
                "λ² = {lambda2}"
            );
        } else {
            assert!(
                lambda2 > 4.0 * PI * PI && sym[0] > 2.0 * PI,
                "λ² = {lambda2}"
            );
        }
    }
}

#[test]
fn end_reactions_balance_the_weight_and_share_the_horizontal_tension() {
    for chord_deg in [0.0f64, 15.0, -25.0] {
        let s = span([3, 2, 1], |p| p.chord_angle = chord_deg.to_radians());
        let state = vec![0.0; s.state_len()];
        let st = s.evaluate(None, &EndMotion::default(), &state).unwrap();
        let [a, b] = st.end_force;
        let weight = s.params.section.mass * s.params.gravity * s.params.length;
        // Forces on the towers add up to the cable's weight, straight down.
        assert!(
            (a[0] + b[0]).abs() < 1e-9 * weight,
            "{chord_deg}: X {} {}",
            a[0],
            b[0]
        );
        assert!((a[1] + b[1]).abs() < 1e-9 * weight);
        assert!(
            (a[2] + b[2] + weight).abs() < 1e-9 * weight,
            "{chord_deg}: Z"
        );
        // Horizontal tension H: equal and opposite at the two ends, ≈ T cos θ_c.
        let h = a[0];
        assert!((h - s.tension * chord_deg.to_radians().cos()).abs() < 0.01 * s.tension);
        assert_eq!(st.tension_increment, 0.0);
    }
}

#[test]
fn tension_increment_under_a_uniform_load_solves_irvines_cable_equation() {
    // h* = h/T, p* = p/q: h*³ + (2 + λ²/24) h*² + (1 + λ²/12) h* − (λ²/12) p* (1 + p*/2) = 0
    // (Irvine 1981, eq. 2.47 with H → T for the shallow chord).
    let s = span([10, 0, 0], |_| {});
    let (q, t, l2) = (s.normal_load, s.tension, s.lambda2);
    for p_star in [0.1, 0.5, 1.0, 2.0] {
        let qs = s.static_equilibrium([0.0, -p_star * q, 0.0]).unwrap();
        let h = s
            .evaluate(None, &EndMotion::default(), &s.static_state(&qs))
            .unwrap()
            .tension_increment
            / t;
        let residual = h.powi(3) + (2.0 + l2 / 24.0) * h * h + (1.0 + l2 / 12.0) * h
            - l2 / 12.0 * p_star * (1.0 + 0.5 * p_star);
        // Solve the cubic by Newton for the comparison.
        let mut hc = 0.0;
        for _ in 0..60 {
            let f = hc * hc * hc + (2.0 + l2 / 24.0) * hc * hc + (1.0 + l2 / 12.0) * hc
                - l2 / 12.0 * p_star * (1.0 + 0.5 * p_star);
            let d = 3.0 * hc * hc + 2.0 * (2.0 + l2 / 24.0) * hc + 1.0 + l2 / 12.0;
            hc -= f / d;
        }
        assert!(
            (h - hc).abs() < 2e-4 * hc,
            "p* = {p_star}: h/T = {h} vs Irvine {hc} (residual {residual:e})"
        );
    }
}

/// Dense Jacobian of the right-hand side by central differences (test-side linearisation).
fn jacobian(s: &SpanSystem, table: &AeroTable, wind: &Wind) -> DMatrix<f64> {
    let n = s.state_len();
    let ends = EndMotion::default();
    let x0 = vec![0.0; n];
    let f0 = s.derivative(table, wind, &ends, &x0).unwrap();
    let _ = f0;
    DMatrix::from_fn(n, n, |i, j| {
        let h = 1e-7;
        let (mut xp, mut xm) = (x0.clone(), x0.clone());
        xp[j] += h;
        xm[j] -= h;
        let fp = s.derivative(table, wind, &ends, &xp).unwrap();
        let fm = s.derivative(table, wind, &ends, &xm).unwrap();
        (fp[i] - fm[i]) / (2.0 * h)
    })
}

/// C_D constant, C_L = dcl·sin α, C_M = 0: at α = 0 the in-plane Den Hartog coefficient is
/// C_D + dcl, and C_L = C_D' = 0 decouple x from y.
fn den_hartog_table(cd: f64, dcl: f64) -> AeroTable {
    let path = write_table(&format!("span_dh_{cd}_{dcl}.csv"), |a| {
        [cd, dcl * a.sin(), 0.0]
    });
    AeroTable::from_file(&path).unwrap()
}

#[test]
fn galloping_onset_of_each_mode_is_den_hartogs_with_modal_mass_and_wind_integrals() {
    let (cd, dcl) = (1.0, -3.0);
    let table = den_hartog_table(cd, dcl);
    let s = span([5, 0, 0], |p| p.damping_ratio = [0.01; 3]);
    let sec = &s.params.section;
    let n = s.n;
    for mode in 0..3 {
        let w = s.frequencies[mode];
        // ½ρUD(−(C_D + C_L')) ∫φ² = 2ζω m ∫φ² for uniform wind.
        let closed = 4.0 * sec.mass * 0.01 * w / (sec.air_density * sec.diameter * -(cd + dcl));
        // Onset from the eigenvalues of the linearised span: the branch at ω_mode crosses zero.
        let growth = |u: f64| {
            let wind = Wind {
                speed: u,
                psi: 0.0,
                phi: PI / 2.0,
            };
            let ev = eigenvalues(&jacobian(&s, &table, &wind)).unwrap();
            ev.iter()
                .filter(|e| e.im > 0.0)
                .min_by(|a, b| (a.im - w).abs().total_cmp(&(b.im - w).abs()))
                .unwrap()
                .re
        };
        let (mut lo, mut hi) = (0.2 * closed, 3.0 * closed);
        assert!(growth(lo) < 0.0 && growth(hi) > 0.0);
        for _ in 0..40 {
            let mid = 0.5 * (lo + hi);
            if growth(mid) > 0.0 {
                hi = mid
            } else {
                lo = mid
            }
        }
        let onset = 0.5 * (lo + hi);
        assert!(
            (onset - closed).abs() < 0.01 * closed,
            "mode {mode}: {onset} vs {closed}"
        );
        assert_eq!(s.state_len(), 2 * n);
    }
}

#[test]
fn onset_with_a_wind_profile_weights_the_load_by_the_mode_shape() {
    let (cd, dcl) = (1.0, -3.0);
    let table = den_hartog_table(cd, dcl);
    // Inclined chord, power-law profile: U(s) = U (z(s)/z_ref)^0.16.
    let s = span([1, 0, 0], |p| {
        p.chord_angle = 0.2;
        p.profile.exponent = 0.16;
        p.profile.height_a = 15.0;
        p.profile.reference_height = 10.0;
    });
    let sec = &s.params.section;
    let (l, t, q) = (s.params.length, s.tension, s.normal_load);
    // ∫ φ² f(s) ds / ∫ φ² ds by an independent fine midpoint rule.
    let k = 20_000;
    let mut num = 0.0;
    for i in 0..k {
        let x = (i as f64 + 0.5) / k as f64 * l;
        let z = 15.0 + x * 0.2f64.sin() - q / (2.0 * t) * x * (l - x) * 0.2f64.cos();
        num += (PI * x / l).sin().powi(2) * (z / 10.0).powf(0.16) * l / k as f64;
    }
    let weight = num / (l / 2.0);
    let w = s.frequencies[0];
    let closed =
        4.0 * sec.mass * 0.005 * w / (sec.air_density * sec.diameter * -(cd + dcl) * weight);
    let growth = |u: f64| {
        let wind = Wind {
            speed: u,
            psi: 0.0,
            phi: PI / 2.0,
        };
        let ev = eigenvalues(&jacobian(&s, &table, &wind)).unwrap();
        ev.iter().map(|e| e.re).fold(f64::MIN, f64::max)
    };
    assert!(
        growth(0.99 * closed) < 0.0 && growth(1.01 * closed) > 0.0,
        "onset {closed}"
    );
    assert!(
        weight > 1.05,
        "the profile must matter here: weight {weight}"
    );
}

/// Integrates the span with analytic end motion to `t_end`, sampling `out` every `dt`.
fn simulate(
    s: &SpanSystem,
    aero: icedsection::physics::span::Loads,
    ends: impl Fn(f64) -> EndMotion,
    x0: Vec<f64>,
    (t_end, dt): (f64, f64),
    rtol: f64,
    out: impl Fn(&[f64], f64) -> f64,
) -> (Vec<f64>, Vec<f64>) {
    let mut solver = Dopri5::new(rtol, vec![1e-9 * rtol.sqrt(); x0.len()]);
    let mut x = x0;
    let (mut ts, mut ys) = (vec![0.0], vec![out(&x, 0.0)]);
    let steps = (t_end / dt).round() as usize;
    for k in 0..steps {
        let (t0, t1) = (k as f64 * dt, (k + 1) as f64 * dt);
        x = solver
            .integrate(
                |t, y: &Vec<f64>| s.derivative_with(aero, [0.0; 3], &ends(t), y),
                t0,
                x,
                t1,
            )
            .unwrap()
            .0;
        ts.push(t1);
        ys.push(out(&x, t1));
    }
    (ts, ys)
}

/// Initial energy and largest relative energy change over `periods` periods of the lowest mode,
/// without wind, ends at rest.
fn energy_drift(s: &SpanSystem, x0: Vec<f64>, periods: f64) -> (f64, f64) {
    let rest = EndMotion::default();
    let e0 = s.evaluate(None, &rest, &x0).unwrap().energy;
    let period = TAU / s.frequencies[0];
    let (_, e) = simulate(
        s,
        None,
        |_| rest,
        x0,
        (periods * period, period / 4.0),
        1e-10,
        |x, _| s.evaluate(None, &rest, x).unwrap().energy,
    );
    (
        e0,
        e.iter().map(|v| (v - e0).abs() / e0).fold(0.0, f64::max),
    )
}

#[test]
fn energy_is_conserved_without_wind_and_damping_over_100_periods() {
    let s = span([3, 3, 2], |p| {
        p.damping_ratio = [0.0; 3];
        p.section.eccentricity = 0.01;
        p.section.gamma0 = -1.2;
        p.chord_angle = 0.3;
    });
    let n = s.n;
    let mut q0 = vec![0.0; n];
    let o = s.offsets();
    q0[o[IN_PLANE]] = 0.5;
    q0[o[IN_PLANE] + 1] = -0.2;
    q0[o[OUT_OF_PLANE]] = 0.8;
    q0[o[TWIST]] = 0.3;
    let x0 = s.state_from(&EndMotion::default(), &q0, &vec![0.0; n]);
    let (e0, drift) = energy_drift(&s, x0, 100.0);
    assert!(drift < 1e-6, "energy drift {drift:e} of {e0}");
    assert!(e0 > 100.0, "the motion must be large: E = {e0}");
}

#[test]
fn chord_wise_support_motion_at_twice_the_frequency_opens_the_mathieu_tongue() {
    // ẍ + 2ζω ẋ + ω² (1 + ε cos Ωt) x = 0 at Ω = 2ω is unstable for ε > 4ζ, with
    // ε = h_0 / T and h_0 = A (EA/L_e)/(1 + λ²/12) the quasi-static tension of a chord-wise
    // end displacement A (Irvine). Growth rate ≈ ω (ε/4 − ζ).
    let zeta = 0.02;
    let s = span([0, 1, 0], |p| p.damping_ratio = [zeta; 3]);
    let w = s.frequencies[0];
    let kappa = s.stretch_stiffness / (1.0 + s.lambda2 / 12.0);
    let a_crit = 4.0 * zeta * s.tension / kappa;
    let e1 = s.chord_frame()[0];
    let rate = |a: f64| {
        let ends = move |t: f64| {
            let (u, v) = ((2.0 * w * t).sin() * a, 2.0 * w * (2.0 * w * t).cos() * a);
            EndMotion {
                displacement: [[0.0; 3], [u * e1[0], u * e1[1], u * e1[2]]],
                velocity: [[0.0; 3], [v * e1[0], v * e1[1], v * e1[2]]],
                ..EndMotion::default()
            }
        };
        // Small amplitude, so that after 40 periods of growth the stretching nonlinearity is still
        // negligible; the decaying Floquet solution has died out after the first 10 periods,
        // which the fit skips.
        let x0 = s.state_from(&ends(0.0), &[1e-6], &[0.0]);
        let period = TAU / w;
        let (t, x) = simulate(
            &s,
            None,
            ends,
            x0,
            (40.0 * period, period / 40.0),
            1e-9,
            |x, _| x[0],
        );
        let late: Vec<_> = peaks(&t, &x)
            .into_iter()
            .filter(|p| p.0 > 10.0 * period)
            .collect();
        envelope_rate(&late)
    };
    let below = rate(0.5 * a_crit);
    let above = rate(2.0 * a_crit);
    assert!(below < 0.0, "0.5 A_c: {below}");
    assert!(above > 0.0, "2 A_c: {above}");
    let eps = 2.0 * a_crit * kappa / s.tension;
    let expected = w * (eps / 4.0 - zeta);
    assert!(
        (above - expected).abs() < 0.1 * expected,
        "{above} vs {expected}"
    );
}

#[test]
fn the_mathieu_tongue_with_in_plane_inertia_opens_at_irvines_dynamic_tension() {
    // With in-plane modes the tension under a chord-wise end motion A sin Ωt is not the
    // quasi-static h_qs = A (EA/L_e)/(1 + λ²/12) but Irvine's dynamic one,
    // h_0 D(ω̄) = (EA/L_e) A with D(ω̄) = 1 − (λ²/ω̄²)(1 − tan(ω̄/2)/(ω̄/2)), ω̄ = ΩL/c
    // ([Irvine1981] ch. 4, the response checked in tests/span_end_forces.rs). At Ω = 2ω_out,1,
    // ω̄ = 2π and tan π = 0: D = 1 − λ²/(4π²), so ε = h_0/T > 4ζ opens the tongue at
    // A_c = 4ζT|1 − λ²/4π²| L_e/EA — 7.0 times below the quasi-static formula at λ² = 23.
    // Checked at 0.7 and 1.4 A_c (both far below the quasi-static threshold), growth ω(ε/4 − ζ).
    let zeta = 0.02;
    let s = span([5, 1, 0], |p| p.damping_ratio = [zeta; 3]);
    let o = s.offsets()[OUT_OF_PLANE];
    let w = s
        .frequencies
        .iter()
        .zip(&s.mode_families)
        .find(|(_, &f)| f == OUT_OF_PLANE)
        .map(|(w, _)| *w)
        .unwrap();
    let c = (s.tension / s.params.section.mass).sqrt();
    assert!((w - PI * c / s.params.length).abs() < 1e-9 * w);
    let wbar = 2.0 * w * s.params.length / c;
    let d = 1.0 - s.lambda2 / (wbar * wbar) * (1.0 - (wbar / 2.0).tan() / (wbar / 2.0));
    let a_crit = 4.0 * zeta * s.tension * d.abs() / s.stretch_stiffness;
    let a_quasi_static = 4.0 * zeta * s.tension * (1.0 + s.lambda2 / 12.0) / s.stretch_stiffness;
    println!(
        "λ² = {:.2}: D(2π) = {d:.4}, A_c = {:.3} mm with in-plane inertia, {:.3} mm quasi-static",
        s.lambda2,
        a_crit * 1e3,
        a_quasi_static * 1e3
    );
    let e1 = s.chord_frame()[0];
    let n = s.n;
    let rate = |a: f64| {
        let ends = move |t: f64| {
            let (u, v) = ((2.0 * w * t).sin() * a, 2.0 * w * (2.0 * w * t).cos() * a);
            EndMotion {
                displacement: [[0.0; 3], [u * e1[0], u * e1[1], u * e1[2]]],
                velocity: [[0.0; 3], [v * e1[0], v * e1[1], v * e1[2]]],
                ..EndMotion::default()
            }
        };
        let mut q0 = vec![0.0; n];
        q0[o] = 1e-6;
        let x0 = s.state_from(&ends(0.0), &q0, &vec![0.0; n]);
        let period = TAU / w;
        let (t, x) = simulate(
            &s,
            None,
            ends,
            x0,
            (40.0 * period, period / 40.0),
            1e-9,
            move |x, _| x[o],
        );
        let late: Vec<_> = peaks(&t, &x)
            .into_iter()
            .filter(|p| p.0 > 10.0 * period)
            .collect();
        envelope_rate(&late)
    };
    let (below, above) = (rate(0.7 * a_crit), rate(1.4 * a_crit));
    let expected = w * (1.4 * 4.0 * zeta / 4.0 - zeta);
    println!(
        "growth rate at 0.7 A_c {below:.5}, at 1.4 A_c {above:.5} (Mathieu {expected:.5}) 1/s"
    );
    assert!(below < 0.0, "0.7 A_c: {below}");
    assert!(above > 0.0, "1.4 A_c: {above}");
    assert!(
        (above - expected).abs() < 0.15 * expected,
        "{above} vs {expected}"
    );
}

#[test]
fn one_in_plane_mode_in_uniform_wind_is_the_section_with_the_modal_frequency() {
    // Mapping: span (1 in-plane mode, uniform wind) ↔ section with f_y = ω_1/2π, ζ_y = ζ_in,
    // the same m, D, table, x and θ locked; modal amplitude a ↔ section y. Linear motion is
    // identical (the modal mass and the modal aerodynamic damping both carry ∫φ²).
    let table = den_hartog_table(1.0, -3.0);
    let s = span([1, 0, 0], |p| p.damping_ratio = [0.003; 3]);
    let wind = Wind {
        speed: 8.0,
        psi: 0.0,
        phi: PI / 2.0,
    };
    let a0 = 1e-6;
    let period = TAU / s.frequencies[0];
    let x0 = s.state_from(&EndMotion::default(), &[a0], &[0.0]);
    let (_, span_y) = simulate(
        &s,
        Some((&table, &wind, &[])),
        |_| EndMotion::default(),
        x0,
        (20.0 * period, period / 8.0),
        1e-10,
        |x, _| x[0],
    );
    let section = SectionParams {
        frequency: [1.0, s.frequencies[0] / TAU, 1.0],
        damping_ratio: [0.0, 0.003, 0.0],
        locked: [true, false, true],
        ..s.params.section
    };
    let mut solver = Dopri5::new(1e-10, [1e-14; 6]);
    let mut y = [0.0, a0, 0.0, 0.0, 0.0, 0.0];
    let mut worst: f64 = 0.0;
    for (k, sy) in span_y.iter().enumerate().skip(1) {
        let (t0, t1) = ((k - 1) as f64 * period / 8.0, k as f64 * period / 8.0);
        y = solver
            .integrate(
                |_, st| state_derivative(&section, &table, &wind, st),
                t0,
                y,
                t1,
            )
            .unwrap()
            .0;
        worst = worst.max((sy - y[1]).abs());
    }
    let scale = span_y.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(
        worst < 1e-5 * scale,
        "span vs section: {worst:e} of {scale:e}"
    );
    assert!(scale > 1.5 * a0, "galloping must grow here: {scale:e}");
}

#[test]
fn quasi_static_twist_under_a_uniform_torque_is_the_parabola_of_statics() {
    // GJ θ'' = −M0 with θ(0) = θ(L) = 0: θ(L/2) = M0 L²/(8 GJ); and the dynamic twist settles
    // to the same static twist (damped, no wind).
    let m0 = 0.05;
    let qs = span([1, 0, 10], |p| p.quasi_static_twist = true);
    assert_eq!(qs.n, 1, "the twist is not a state");
    let state = qs.static_state(&[0.0]);
    let twist = qs
        .twist_amplitudes(None, [0.0, 0.0, m0], &EndMotion::default(), &state)
        .unwrap();
    let mid = qs.displacement_at(&EndMotion::default(), &state, &twist, 0.5)[TWIST];
    let exact = m0 * 200.0f64.powi(2) / (8.0 * 100.0);
    assert!((mid - exact).abs() < 2e-3 * exact, "{mid} vs {exact}");
    let dynamic = span([1, 0, 10], |_| {});
    let q = dynamic.static_equilibrium([0.0, 0.0, m0]).unwrap();
    let o = dynamic.offsets()[TWIST];
    for k in 0..10 {
        assert!(
            (q[o + k] - twist[k]).abs() < 1e-10 * exact,
            "twist mode {k}"
        );
    }
}

#[test]
fn quasi_static_twist_conserves_energy_and_follows_the_light_section_limit() {
    // Without wind and damping the massless twist is a slave coordinate minimising V: energy is
    // conserved. With wind, a section of negligible torsional inertia behaves as the
    // quasi-static one.
    let s = span([2, 2, 3], |p| {
        p.quasi_static_twist = true;
        p.damping_ratio = [0.0; 3];
        p.section.eccentricity = 0.01;
        p.section.gamma0 = -1.2;
    });
    let rest = EndMotion::default();
    let x0 = s.state_from(&rest, &[0.6, 0.1, 0.4, 0.0], &[0.0; 4]);
    let (_, drift) = energy_drift(&s, x0, 50.0);
    assert!(drift < 1e-6, "energy drift {drift:e}");

    let moment_table = write_table("span_cm.csv", |a| [1.0, -3.0 * a.sin(), 0.2 * a.sin()]);
    let table_m = AeroTable::from_file(&moment_table).unwrap();
    let wind = Wind {
        speed: 8.0,
        psi: 0.0,
        phi: PI / 2.0,
    };
    let run = |qs_twist: bool| {
        let s = span([1, 0, 2], |p| {
            p.quasi_static_twist = qs_twist;
            p.section.inertia = 1e-7;
            p.section.r_delta = 0.0;
        });
        let x0 = s.state_from(&rest, &vec![0.0; s.n], &vec![0.0; s.n]);
        let mut x0 = x0;
        x0[0] = 0.01;
        let period = TAU / s.frequencies[0];
        let (_, y) = simulate(
            &s,
            Some((&table_m, &wind, &[])),
            |_| rest,
            x0,
            (10.0 * period, period / 8.0),
            1e-9,
            |x, _| x[0],
        );
        y
    };
    let (dynamic, quasi) = (run(false), run(true));
    let scale = dynamic.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let worst = dynamic
        .iter()
        .zip(&quasi)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-3 * scale,
        "dynamic vs quasi-static twist: {worst:e} of {scale:e}"
    );
}

/// A span of the default conductor and tension with EA chosen for the given λ²
/// (λ² = (qL/T)² L EA / (T L_e), Irvine 1981 eq. 2.24).
fn span_with_lambda2(lambda2: f64, modes: [usize; 3]) -> SpanSystem {
    let p = SpanParams::default();
    let (l, t, q) = (p.length, p.tension, p.normal_load());
    let sag = q * l * l / (8.0 * t);
    let effective = l * (1.0 + 8.0 * (sag / l).powi(2));
    span(modes, |p| {
        p.axial_stiffness = lambda2 * t.powi(3) * effective / (q * q * l.powi(3));
    })
}

/// Largest relative error of the first three in-plane frequencies against Irvine's (the
/// symmetric roots and the antisymmetric 2nπ, in ascending order).
fn first_three_in_plane_error(s: &SpanSystem) -> f64 {
    let mut expected = irvine_symmetric(s.lambda2, 3);
    expected.extend((1..=3).map(|n| 2.0 * n as f64 * PI));
    expected.sort_by(f64::total_cmp);
    let w = in_plane_frequencies(s);
    (0..3)
        .map(|i| (w[i] - expected[i]).abs() / expected[i])
        .fold(0.0, f64::max)
}

#[test]
fn default_modes_give_irvines_first_three_frequencies_within_half_a_percent_for_any_span() {
    let modes = SpanParams::default().modes;
    for lambda2 in [1.0, 23.0, 4.0 * PI * PI, 200.0, 1600.0] {
        let s = span_with_lambda2(lambda2, modes);
        assert!((s.lambda2 - lambda2).abs() < 1e-9 * lambda2);
        let err = first_three_in_plane_error(&s);
        assert!(err < 5e-3, "λ² = {lambda2}: {:.3} %", 100.0 * err);
        // Out of plane the sines are the modes: π, 2π, 3π.
        let c = (s.tension / s.params.section.mass).sqrt();
        let out: Vec<f64> = s
            .frequencies
            .iter()
            .zip(&s.mode_families)
            .filter(|(_, &f)| f == OUT_OF_PLANE)
            .map(|(w, _)| w * s.params.length / c)
            .collect();
        assert_eq!(out.len(), 3);
        for (n, w) in out.iter().enumerate() {
            assert!((w - (n + 1) as f64 * PI).abs() < 1e-10 * w);
        }
    }
    // Any λ² from the taut string to the inextensible cable: 300 spans from 1e-2 to 1e6.
    let worst = (0..300)
        .map(|i| {
            let lambda2 = 10f64.powf(-2.0 + 8.0 * i as f64 / 299.0);
            (
                first_three_in_plane_error(&span_with_lambda2(lambda2, modes)),
                lambda2,
            )
        })
        .fold((0.0, 0.0), |a, b| if b.0 > a.0 { b } else { a });
    assert!(worst.0 < 5e-3, "λ² = {}: {:.3} %", worst.1, 100.0 * worst.0);
}

#[test]
fn the_error_of_each_in_plane_mode_count_over_the_range_of_lambda2() {
    // The table of docs/span.md, "Modes and their error": the largest error of the first three
    // in-plane frequencies (of the first symmetric one for a single sine, which has no
    // antisymmetric mode) for λ² up to 4π², up to 200 and over 1e-2 … 1e6. Printed with
    // --nocapture.
    let grid: Vec<f64> = (0..300)
        .map(|i| 10f64.powf(-2.0 + 8.0 * i as f64 / 299.0))
        .collect();
    println!("n_in  lambda^2 <= 4pi^2  <= 200     any     (first three in-plane, %)");
    for n_in in [1, 3, 4, 5, 7, 10] {
        let mut worst = [0.0f64; 3];
        for &lambda2 in &grid {
            let s = span_with_lambda2(lambda2, [n_in, 0, 0]);
            let err = if n_in == 1 {
                let w = in_plane_frequencies(&s)[0];
                let e = irvine_symmetric(lambda2, 1)[0];
                (w - e).abs() / e
            } else {
                first_three_in_plane_error(&s)
            };
            for (k, limit) in [4.0 * PI * PI, 200.0, f64::INFINITY].iter().enumerate() {
                if lambda2 <= *limit {
                    worst[k] = worst[k].max(err);
                }
            }
        }
        println!(
            "{n_in:4}  {:12.3}  {:8.3}  {:8.3}",
            100.0 * worst[0],
            100.0 * worst[1],
            100.0 * worst[2]
        );
        if n_in >= 5 {
            assert!(worst[2] < 5e-3, "{n_in} sines: {worst:?}");
        }
    }
}

#[test]
fn default_gauss_points_integrate_every_product_of_two_basis_functions_to_1e_13() {
    // Closed forms on ξ ∈ [0, 1]: ∫ sin kπξ sin jπξ = δ_kj / 2, ∫ (1 − ξ) sin kπξ = 1/(kπ),
    // ∫ ξ sin kπξ = (−1)^(k+1)/(kπ), ∫ ξ(1 − ξ) sin kπξ = 2 (1 − (−1)^k)/(kπ)³.
    use icedsection::numerics::quadrature::gauss_legendre;
    use icedsection::physics::span::{default_gauss_points, MAX_MODES};
    for n_max in 1..=MAX_MODES {
        let n_g = default_gauss_points([n_max, 0, 1]);
        assert_eq!(n_g, default_gauss_points([1, n_max, 0]));
        let (xs, ws) = gauss_legendre(n_g, 0.0, 1.0);
        let integral =
            |f: &dyn Fn(f64) -> f64| -> f64 { xs.iter().zip(&ws).map(|(&x, &w)| w * f(x)).sum() };
        let mut worst: f64 = 0.0;
        for k in 1..=n_max {
            let kp = k as f64 * PI;
            let sign = if k % 2 == 1 { 1.0 } else { -1.0 };
            let s = move |x: f64| (kp * x).sin();
            for (shape, exact) in [
                (&(|x: f64| 1.0 - x) as &dyn Fn(f64) -> f64, 1.0 / kp),
                (&|x: f64| x, sign / kp),
                (&|x: f64| x * (1.0 - x), 2.0 * (1.0 + sign) / kp.powi(3)),
            ] {
                worst = worst.max((integral(&|x| shape(x) * s(x)) - exact).abs());
            }
            for j in 1..=n_max {
                let exact = if j == k { 0.5 } else { 0.0 };
                let jp = j as f64 * PI;
                worst = worst.max((integral(&|x| s(x) * (jp * x).sin()) - exact).abs());
            }
        }
        assert!(
            worst < 1e-13,
            "n_max = {n_max}, {n_g} points: error {worst:e}"
        );
        // One point fewer is not enough for the largest family (the count is not generous).
        if n_max == MAX_MODES {
            let (xs, ws) = gauss_legendre(n_g - 2, 0.0, 1.0);
            let s = |x: f64| (n_max as f64 * PI * x).sin();
            let e: f64 = xs.iter().zip(&ws).map(|(&x, &w)| w * s(x) * s(x)).sum();
            assert!((e - 0.5).abs() > 1e-13, "{n_g} - 2 points suffice: {e}");
        }
    }
}

#[test]
fn aerodynamic_generalised_forces_converge_with_the_gauss_points() {
    // 10 + 10 + 10 modes galloping (the bundled table's nonlinear coefficients, amplitudes of a
    // few diameters in every mode, velocities of the order of the wind's): the aerodynamic
    // generalised forces with the default count against 400 points, and the error falling as
    // points are added.
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fmu/resources/iced_conductor_illustrative.csv");
    let table = AeroTable::from_file(&path).unwrap();
    let wind = Wind {
        speed: 15.0,
        psi: 0.0,
        phi: std::f64::consts::FRAC_PI_2,
    };
    let system = |gauss_points: usize| {
        span([10, 10, 10], |p| {
            p.gauss_points = gauss_points;
            p.reference_rotation = -38f64.to_radians();
        })
    };
    let reference = system(400);
    let n = reference.n;
    let q: Vec<f64> = (0..n)
        .map(|k| 0.05 * (1.0 + (k % 10) as f64).recip() * (1.7 * k as f64).cos())
        .collect();
    let v: Vec<f64> = (0..n)
        .map(|k| 0.6 * (1.0 + (k % 10) as f64).recip() * (0.9 * k as f64).sin())
        .collect();
    let ends = EndMotion::default();
    // The aerodynamic part of ṗ: with the loads minus without.
    let aero = |s: &SpanSystem| -> Vec<f64> {
        let x = s.state_from(&ends, &q, &v);
        let with = s.derivative(&table, &wind, &ends, &x).unwrap();
        let without = s.derivative_with(None, [0.0; 3], &ends, &x).unwrap();
        with[n..]
            .iter()
            .zip(&without[n..])
            .map(|(a, b)| a - b)
            .collect()
    };
    let exact = aero(&reference);
    let size = exact.iter().map(|f| f * f).sum::<f64>().sqrt();
    assert!(size > 1.0, "the loads do work: {size}");
    let error = |gauss_points: usize| -> f64 {
        let f = aero(&system(gauss_points));
        f.iter()
            .zip(&exact)
            .map(|(a, b)| (a - b).powi(2))
            .sum::<f64>()
            .sqrt()
            / size
    };
    let default = error(0);
    let errors: Vec<f64> = [16, 24, 0, 48, 64].map(error).into();
    println!(
        "relative error of the aerodynamic forces, 16/24/32(default)/48/64 points: {errors:?}"
    );
    assert!(default < 2e-6, "default count: relative error {default:e}");
    assert!(errors.windows(2).all(|w| w[1] <= w[0]), "{errors:?}");
}

#[test]
fn one_pass_of_the_loads_gives_the_rates_and_the_outputs_bit_for_bit() {
    // derivative_and_work + evaluate_from (the FMU's outputs at a step's last stage, the line
    // section's spans) against derivative_with and evaluate_with, which each make their own pass:
    // galloping states with moving ends, a stretched and a slack span, dynamic and quasi-static
    // twist, uniform wind and wind speeds given at stations.
    let table =
        AeroTable::from_file(&common::resources().join("iced_conductor_illustrative.csv")).unwrap();
    let wind = Wind {
        speed: 15.0,
        psi: 0.3,
        phi: 1.4,
    };
    let ends = EndMotion {
        displacement: [[0.02, -0.01, 0.03], [-0.04, 0.05, 0.01]],
        velocity: [[0.1, 0.2, -0.1], [0.05, -0.3, 0.2]],
        acceleration: [[0.5, -0.2, 1.0], [0.0, 0.3, -0.7]],
    };
    for (modes, quasi_static_twist, scale) in [
        ([1, 1, 1], false, 0.05),
        ([10, 10, 10], false, 0.05),
        ([5, 3, 2], true, 0.05),
        ([3, 3, 0], false, -4.0),
    ] {
        let s = span(modes, |p| {
            p.section.eccentricity = 0.004;
            p.quasi_static_twist = quasi_static_twist;
        });
        let state: Vec<f64> = (0..s.state_len())
            .map(|i| scale * ((i as f64 * 1.7).sin() + 0.3))
            .collect();
        // Three station speeds along one of the spans, the uniform wind along the others.
        let stations: &[f64] = if modes[0] == 10 {
            &[13.0, 15.5, 17.0]
        } else {
            &[]
        };
        let loads = Some((&table, &wind, stations));
        let (d, work) = s
            .derivative_and_work(loads, [0.0; 3], &ends, &state)
            .unwrap();
        assert_eq!(
            d,
            s.derivative_with(loads, [0.0; 3], &ends, &state).unwrap()
        );
        let once = s.evaluate_from(&ends, &state, &d, &work);
        let twice = s.evaluate_with(loads, [0.0; 3], &ends, &state).unwrap();
        assert_eq!(once, twice, "{modes:?}");
        // The end accelerations enter the end forces: the check is not vacuous.
        let at_rest = EndMotion {
            acceleration: [[0.0; 3]; 2],
            ..ends
        };
        assert_ne!(
            s.evaluate_from(&at_rest, &state, &d, &work).end_force,
            twice.end_force
        );
    }
}
