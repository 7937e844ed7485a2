use super::*;
use crate::section::Wind;
use icedsection_numerics::ode::Dopri5;

const ILLUSTRATIVE: &str =
    include_str!("../../../../fmu/resources/iced_conductor_illustrative.csv");

/// A tower top with the SupportTower defaults but stiffer (f = 3 Hz) and no damping.
fn tower(zeta: f64) -> TowerParams {
    TowerParams {
        mass: 500.0,
        frequency: [3.0, 3.0, 3.0],
        damping_ratio: [zeta; 3],
        span_length: 1.0,
    }
}

fn string(damping: f64) -> SuspensionParams {
    SuspensionParams {
        length: 3.0,
        string_mass: 60.0,
        tip_mass: 10.0,
        damping,
        gravity: 9.81,
    }
}

fn span(length: f64, f: impl FnOnce(&mut SpanParams)) -> SpanParams {
    let mut p = SpanParams {
        length,
        modes: [3, 3, 1],
        ..SpanParams::default()
    };
    f(&mut p);
    p
}

fn line(spans: Vec<SpanParams>, zeta: f64, c_swing: f64) -> LineSystem {
    let n = spans.len();
    let supports = (0..=n)
        .map(|k| {
            if k == 0 || k == n {
                Support::DeadEnd(tower(zeta))
            } else {
                Support::Suspension(string(c_swing), tower(zeta))
            }
        })
        .collect();
    LineSystem::new(&LineParams { spans, supports }).unwrap()
}

fn still(n: usize) -> Vec<Loads<'static>> {
    vec![None; n]
}

/// The composition and the algebraic loop are exact: with the span ends at rest along the
/// chord, d/dt of the total energy along the motion is 0 to the central difference's error.
#[test]
fn the_energy_rate_is_zero_without_wind_and_damping_when_the_ends_do_not_move_along_the_chord() {
    energy_rate(true);
}

/// Known defect, not of this module: CableSpan's chord-wise end force (span.rs,
/// `end_forces_chord_frame`) leaves out the generalised force of the quasi-static stretch shape
/// ξ(1 − ξ) (its inertia, load work and stiffness, zero in statics), so with chord-wise end
/// motion the span's end-force power and its E_mech do not balance (dE/dt ≈ 1 % of the end-force
/// power at this state). Run with --ignored to see it.
#[test]
fn the_energy_rate_is_zero_with_chordwise_end_motion() {
    energy_rate(false);
}

fn energy_rate(no_chordwise: bool) {
    let sys = line(
        vec![
            span(150.0, |p| p.damping_ratio = [0.0; 3]),
            span(200.0, |p| {
                p.damping_ratio = [0.0; 3];
                p.section.eccentricity = 0.01;
                p.section.gamma0 = -1.2;
            }),
        ],
        0.0,
        0.0,
    );
    let loads = still(2);
    let mut x: Vec<f64> = (0..sys.state_len())
        .map(|i| 0.01 * ((i as f64 * 1.7).sin()))
        .collect();
    let o = sys.support_offset(1);
    x[o] = 0.05;
    x[o + 1] = -0.03;
    if no_chordwise {
        // Ends at rest along the chord (X): tower tops' vx, the string's ω_x and φ_y.
        x[sys.support_offset(0) + 3] = 0.0;
        x[sys.support_offset(2) + 3] = 0.0;
        x[o + 1] = 0.0;
        x[o + 2] = 0.0;
        x[o + 7] = 0.0;
    }
    let d = sys.derivative(&loads, &x).unwrap();
    let energy = |eps: f64| {
        let y: Vec<f64> = x.iter().zip(&d).map(|(a, b)| a + eps * b).collect();
        sys.evaluate(&loads, &y).unwrap().energy
    };
    let eps = 1e-5;
    let rate = (energy(eps) - energy(-eps)) / (2.0 * eps);
    // The scale: the power of the largest single term, the spans' tension on the moving ends.
    let ev = sys.evaluate(&loads, &x).unwrap();
    let scale: f64 = (0..2)
        .map(|j| {
            (0..2)
                .map(|e| {
                    (0..3)
                        .map(|i| (ev.end_forces[j][e][i] * ev.points[j + e][1][i]).abs())
                        .sum::<f64>()
                })
                .sum::<f64>()
        })
        .sum();
    assert!(scale > 1.0, "{scale}");
    println!("chordwise at rest {no_chordwise}: dE/dt = {rate}, scale {scale}");
    assert!(rate.abs() < 1e-7 * scale, "dE/dt = {rate}, scale {scale}");
}

/// Integrates `sys` from `x0` over `t_end` with Dormand–Prince at `rtol`, calling `probe` at every
/// multiple of `dt`.
fn integrate(
    sys: &LineSystem,
    loads: &[Loads],
    x0: Vec<f64>,
    rtol: f64,
    dt: f64,
    steps: usize,
    mut probe: impl FnMut(f64, &[f64]),
) -> Vec<f64> {
    let atol: Vec<f64> = vec![1e-12; x0.len()];
    let mut solver = Dopri5::new(rtol, atol);
    let mut x = x0;
    for i in 0..steps {
        let t = i as f64 * dt;
        x = solver
            .integrate(|_, y: &Vec<f64>| sys.derivative(loads, y), t, x, t + dt)
            .unwrap()
            .0;
        probe(t + dt, &x);
    }
    x
}

#[test]
fn without_wind_and_damping_the_section_conserves_its_energy_over_100_periods() {
    let sys = line(
        vec![
            span(150.0, |p| p.damping_ratio = [0.0; 3]),
            span(200.0, |p| p.damping_ratio = [0.0; 3]),
            span(120.0, |p| p.damping_ratio = [0.0; 3]),
        ],
        0.0,
        0.0,
    );
    let loads = still(3);
    let mut x = sys.static_equilibrium(&loads).unwrap();
    let e_static = sys.evaluate(&loads, &x).unwrap().energy;
    // Perturb: the first in-plane and out-of-plane amplitudes of span 2, a string swing.
    let o = sys.span_offset(1);
    let n_in = sys.spans[1].params.modes[0];
    x[o] = 0.3;
    x[o + n_in] = 0.2;
    x[sys.support_offset(1)] += 0.02;
    let e0 = sys.evaluate(&loads, &x).unwrap().energy;
    let oscillation = e0 - e_static;
    assert!(oscillation > 10.0, "{oscillation}");
    let f1 = sys
        .spans
        .iter()
        .flat_map(|s| s.frequencies.iter())
        .fold(f64::INFINITY, |m, w| m.min(*w))
        / std::f64::consts::TAU;
    let periods = 100.0;
    let steps = 400;
    let mut worst: f64 = 0.0;
    integrate(
        &sys,
        &loads,
        x,
        1e-11,
        periods / f1 / steps as f64,
        steps,
        |_, y| {
            let e = sys.evaluate(&loads, y).unwrap().energy;
            worst = worst.max((e - e0).abs());
        },
    );
    println!("worst drift {worst} J of {oscillation} J");
    assert!(
        worst < 1e-6 * oscillation,
        "drift {worst} J of {oscillation} J"
    );
}

/// Support k's horizontal and vertical loads from the spans at the equilibrium, and the
/// string's swing closed form tan φ_x = ΔH / (W_s/2 + W_t + V).
fn swing_check(sys: &LineSystem, x: &[f64], k: usize) -> (f64, f64) {
    let ev = sys.evaluate(&still(sys.n_spans()), x).unwrap();
    let f: [f64; 3] = std::array::from_fn(|i| ev.end_forces[k - 1][1][i] + ev.end_forces[k][0][i]);
    let Support::Suspension(p, _) = sys.supports[k] else {
        panic!("support {k} is a dead end")
    };
    let phi = x[sys.support_offset(k)];
    (phi, p.static_swing(f[0], -f[2]))
}

#[test]
fn still_air_equal_spans_hang_the_strings_vertical() {
    // Two equal spans: symmetric about the string, which hangs vertical to rounding although
    // the dead-end tops lean inwards by T / (M ω²).
    let sys = line(vec![span(200.0, |_| ()); 2], 0.02, 50.0);
    let x = sys.static_equilibrium(&still(2)).unwrap();
    let o = sys.support_offset(1);
    assert!(x[o].abs() < 1e-12, "phi_x = {}", x[o]);
    assert_eq!(x[o + 1], 0.0, "phi_y");
    assert!(x[sys.support_offset(0)] > 0.01, "the dead end leans in");
    // Three equal spans: the leaning dead ends slacken the end spans and the strings swing
    // inwards, towards the tauter middle span, by the pendulum balance; with (nearly) rigid dead
    // ends they hang vertical.
    for (f_dead_end, bound) in [(3.0, 1.0), (1e3, 1e-5)] {
        let mut sys = line(vec![span(200.0, |_| ()); 3], 0.02, 50.0);
        for k in [0, 3] {
            let mut t = *sys.supports[k].tower();
            t.frequency = [f_dead_end; 3];
            sys.supports[k] = Support::DeadEnd(t);
        }
        let x = sys.static_equilibrium(&still(3)).unwrap();
        let (phi1, closed1) = swing_check(&sys, &x, 1);
        let (phi2, closed2) = swing_check(&sys, &x, 2);
        assert!((phi1 + phi2).abs() < 1e-12, "symmetric: {phi1} {phi2}");
        assert!(phi1.abs() < bound, "{phi1}");
        assert!(
            f_dead_end > 10.0 || phi1 > 1e-3,
            "inwards, towards B: {phi1}"
        );
        assert!(
            (phi1 - closed1).abs() < 1e-9 * phi1.abs() + 1e-13,
            "{phi1} vs {closed1}"
        );
        assert!(
            (phi2 - closed2).abs() < 1e-9 * phi2.abs() + 1e-13,
            "{phi2} vs {closed2}"
        );
    }
}

#[test]
fn unequal_spans_swing_the_string_towards_the_higher_tension_by_the_static_closed_form() {
    // Same sag: T = q L² / (8 d) is higher in the longer span; and an iced span at the same
    // tension as its neighbour (equal H: only V changes).
    let sag = |p: &mut SpanParams| p.sag = 4.0;
    let sys = line(vec![span(200.0, sag), span(300.0, sag)], 0.02, 50.0);
    let x = sys.static_equilibrium(&still(2)).unwrap();
    let (phi, closed) = swing_check(&sys, &x, 1);
    assert!(phi > 0.01, "towards span 2 (+X): {phi}");
    assert!((phi - closed).abs() < 1e-9 * phi, "{phi} vs {closed}");
    // The rigid-support estimate from the spans' reference reactions swings further: the swing
    // itself relieves the tension difference.
    let [fa, fb] = [sys.static_forces(1)[0], sys.static_forces(0)[1]];
    let p = string(50.0);
    let rigid = p.static_swing(fa[0] + fb[0], -(fa[2] + fb[2]));
    assert!(phi < rigid, "{phi} vs rigid {rigid}");

    let iced = line(
        vec![span(200.0, |_| ()), span(200.0, |p| p.section.mass = 3.0)],
        0.02,
        50.0,
    );
    let x = iced.static_equilibrium(&still(2)).unwrap();
    let (phi, closed) = swing_check(&iced, &x, 1);
    assert!(
        (phi - closed).abs() < 1e-9 * phi.abs().max(1e-6),
        "{phi} vs {closed}"
    );
}

#[test]
fn the_support_reactions_carry_the_weight_of_conductors_and_strings() {
    let spans = vec![
        span(200.0, |_| ()),
        span(260.0, |p| p.section.mass = 2.4),
        span(150.0, |p| p.sag = 3.0),
    ];
    let weight: f64 = spans
        .iter()
        .map(|p| p.section.mass * p.gravity * p.length)
        .sum::<f64>()
        + 2.0 * (60.0 + 10.0) * 9.81;
    let sys = line(spans, 0.02, 50.0);
    let x = sys.static_equilibrium(&still(3)).unwrap();
    // At rest each tower top's spring carries the force on it: K u = M ω² u.
    let mut total = [0.0; 3];
    for k in 0..4 {
        let t = sys.supports[k].tower();
        let o = sys.support_offset(k) + if k == 0 || k == 3 { 0 } else { 4 };
        for (i, v) in total.iter_mut().enumerate() {
            let w = std::f64::consts::TAU * t.frequency[i];
            *v += t.mass * w * w * x[o + i];
        }
    }
    assert!(
        (total[2] + weight).abs() < 1e-9 * weight,
        "{total:?} vs {weight}"
    );
    assert!(
        total[0].abs() < 1e-9 * weight && total[1].abs() < 1e-9 * weight,
        "{total:?}"
    );
}

#[test]
fn the_string_energy_is_the_suspension_modules_without_the_tip_force() {
    let (p, t) = (string(0.0), tower(0.0));
    let s = [0.1, -0.05, 0.3, 0.2, 0.01, -0.02, 0.005, 0.1, 0.2, -0.3];
    let ours = string_energy(&p, &t, &s);
    let theirs = p.energy_on_tower(&t, &s, [0.0; 3]);
    assert!(
        (ours - theirs).abs() < 1e-12 * theirs.abs(),
        "{ours} vs {theirs}"
    );
}

/// The composed tangent against central differences of the evaluation, in wind.
#[test]
fn the_directional_derivatives_equal_central_differences() {
    let table = crate::section::aero_table::AeroTable::parse(
        ILLUSTRATIVE,
        std::path::Path::new("illustrative.csv"),
    )
    .unwrap();
    let sys = line(
        vec![
            span(150.0, |_| ()),
            span(200.0, |p| p.section.eccentricity = 0.01),
        ],
        0.02,
        50.0,
    );
    let winds = [
        Wind {
            speed: 9.0,
            psi: 0.3,
            phi: std::f64::consts::FRAC_PI_2,
        },
        Wind {
            speed: 11.0,
            psi: 0.2,
            phi: std::f64::consts::FRAC_PI_2,
        },
    ];
    let aero: Vec<SpanAero> = winds.iter().map(|w| (&table, w, &[][..])).collect();
    let loads: Vec<Loads> = aero.iter().copied().map(Some).collect();
    let mut x = sys.static_equilibrium(&still(2)).unwrap();
    for (i, v) in x.iter_mut().enumerate() {
        *v += 0.003 * (i as f64 * 0.7).cos();
    }
    let dx: Vec<f64> = (0..x.len()).map(|i| (i as f64 * 1.3).sin()).collect();
    let t = sys.tangent(&aero, &x, &dx).unwrap();
    let eps = 1e-6;
    let at = |e: f64| {
        let y: Vec<f64> = x.iter().zip(&dx).map(|(a, b)| a + e * b).collect();
        sys.evaluate(&loads, &y).unwrap()
    };
    let (p, m) = (at(eps), at(-eps));
    let fd = |a: f64, b: f64| (a - b) / (2.0 * eps);
    let check = |name: &str, exact: f64, numeric: f64, scale: f64| {
        assert!(
            (exact - numeric).abs() < 1e-5 * scale,
            "{name}: exact {exact}, central {numeric}"
        );
    };
    let dmax = t.derivative.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    for i in 0..x.len() {
        check(
            &format!("derivative {i}"),
            t.derivative[i],
            fd(p.derivative[i], m.derivative[i]),
            dmax,
        );
    }
    let fmax = t
        .end_forces
        .iter()
        .flatten()
        .flatten()
        .fold(0.0f64, |a, v| a.max(v.abs()));
    for j in 0..2 {
        for e in 0..2 {
            for i in 0..3 {
                check(
                    "end force",
                    t.end_forces[j][e][i],
                    fd(p.end_forces[j][e][i], m.end_forces[j][e][i]),
                    fmax,
                );
            }
        }
        check(
            "h",
            t.tension_increments[j],
            fd(p.tension_increments[j], m.tension_increments[j]),
            fmax,
        );
    }
    for k in 0..3 {
        for c in 0..3 {
            for i in 0..3 {
                check(
                    "point",
                    t.points[k][c][i],
                    fd(p.points[k][c][i], m.points[k][c][i]),
                    1.0 + dmax,
                );
            }
            check(
                "tower force",
                t.tower_forces[k][c],
                fd(p.tower_forces[k][c], m.tower_forces[k][c]),
                fmax,
            );
        }
        check(
            "string tension",
            t.string_tensions[k],
            fd(p.string_tensions[k], m.string_tensions[k]),
            fmax,
        );
    }
    check(
        "energy",
        t.energy,
        fd(p.energy, m.energy),
        t.energy.abs().max(1.0),
    );
}
