//! The forces the span puts on its supports (physics::span, `SpanSystem::evaluate`) against closed
//! forms: the static reactions of uniform loads and of the inclined span's weight (moment
//! equilibrium in the global frame), and the linear dynamic end forces under harmonic end motion
//! (the taut string out of plane, Irvine's sagged cable in plane, end motion across the chord and
//! along it).

use std::f64::consts::{PI, TAU};

use icedsection::numerics::Dopri5;
use icedsection::physics::span::{EndMotion, SpanParams, SpanSystem};

fn span(modes: [usize; 3], f: impl FnOnce(&mut SpanParams)) -> SpanSystem {
    let mut p = SpanParams {
        modes,
        ..SpanParams::default()
    };
    f(&mut p);
    SpanSystem::new(p).unwrap()
}

/// End forces (A, B; global X, Y, Z) of the static equilibrium under a uniform extra load
/// (F_x, F_y) per unit length, ends at rest, still air.
fn static_end_forces(s: &SpanSystem, load: [f64; 3]) -> [[f64; 3]; 2] {
    let q = s.static_equilibrium(load).unwrap();
    s.evaluate_with(None, load, &EndMotion::default(), &s.static_state(&q))
        .unwrap()
        .end_force
}

#[test]
fn uniform_loads_give_half_the_load_at_each_end_for_any_number_of_modes() {
    // A uniform load p per unit length on a span between fixed ends: each support carries pL/2,
    // whatever the deflection (moment equilibrium about the other end). Out of plane the load is
    // along global Y; in plane it adds to the weight normal to the level chord (global Z).
    for modes in [1, 3, 10] {
        let s = span([modes, modes, 0], |_| {});
        let (l, q) = (s.params.length, s.normal_load);
        for (p_x, p_y) in [(2.0, 0.0), (0.0, 3.0), (0.0, -8.0), (1.5, -2.0)] {
            let [a, b] = static_end_forces(&s, [p_x, p_y, 0.0]);
            let scale = q * l;
            for (end, f) in [("A", a), ("B", b)] {
                let (across, normal) = (f[1], f[2]);
                assert!(
                    (across - 0.5 * p_x * l).abs() < 1e-6 * scale,
                    "{modes} modes, end {end}: F_Y = {across} vs pL/2 = {}",
                    0.5 * p_x * l
                );
                assert!(
                    (normal - 0.5 * (p_y - q) * l).abs() < 1e-6 * scale,
                    "{modes} modes, end {end}: F_Z = {normal} vs (p - q) L/2 = {}",
                    0.5 * (p_y - q) * l
                );
            }
            // The supports together carry the applied load; the horizontal tensions cancel.
            assert!((a[0] + b[0]).abs() < 1e-9 * scale);
            assert!((a[1] + b[1] - p_x * l).abs() < 1e-9 * scale);
            assert!((a[2] + b[2] - (p_y - q) * l).abs() < 1e-9 * scale);
        }
    }
}

#[test]
fn the_inclined_span_at_rest_is_in_moment_equilibrium_about_either_end() {
    // Global frame, independent of the chord-frame formulas: the weight m g per unit chord length
    // hangs on the static profile r(s) = s e_1 + Y0(s) e_y; the moment about B of the force the
    // cable feels at A (−F_A) and of the weight vanishes, and likewise about A.
    for chord_deg in [0.0f64, 15.0, -25.0, 40.0] {
        let s = span([3, 2, 1], |p| p.chord_angle = chord_deg.to_radians());
        let [f_a, f_b] = s
            .evaluate(None, &EndMotion::default(), &vec![0.0; s.state_len()])
            .unwrap()
            .end_force;
        let (l, t, q) = (s.params.length, s.tension, s.normal_load);
        let [e1, ey, _] = s.chord_frame();
        let w = s.params.section.mass * s.params.gravity;
        let position = |xi: f64| {
            let y0 = -q / (2.0 * t) * xi * l * (l - xi * l);
            [0, 2].map(|i| xi * l * e1[i] + y0 * ey[i])
        };
        // Moment about the Y axis of a force (F_X, F_Z) at (X, Z): Z F_X − X F_Z.
        let moment = |at: [f64; 2], f: [f64; 2]| at[1] * f[0] - at[0] * f[1];
        let k = 20_000;
        for (pivot, other, f_other) in [(1.0, 0.0, f_a), (0.0, 1.0, f_b)] {
            let o = position(pivot);
            let rel = |r: [f64; 2]| [r[0] - o[0], r[1] - o[1]];
            let mut total = moment(rel(position(other)), [-f_other[0], -f_other[2]]);
            for i in 0..k {
                let xi = (i as f64 + 0.5) / k as f64;
                total += moment(rel(position(xi)), [0.0, -w * l / k as f64]);
            }
            let scale = w * l * l;
            assert!(
                total.abs() < 1e-7 * scale,
                "chord {chord_deg} deg, pivot {pivot}: moment {total} of {scale}"
            );
        }
    }
}

/// Linear response of the sagged shallow cable to harmonic end motion at Ω: end displacements
/// across the chord y_A, y_B (in plane) and the chord-wise stretch Δu_1, unit-amplitude
/// components. Solves m ÿ = T y'' + h q/T with y(0) = y_A, y(L) = y_B and
/// h = (EA/L_e)(Δu_1 + ∫Y0' y' ds), ∫Y0' y' ds = (qL/2T)(y_A + y_B) − (q/T) ∫y ds (Irvine 1981
/// §4.3; Irvine & Caughey 1974): with k = Ω/c, ω̄ = kL,
///   y = y_A sin k(L−s)/sin kL + y_B sin ks/sin kL + C (1 − cos k(s − L/2)/cos(kL/2)),
///   C = −h q/(T² k²),  h D = (EA/L_e)(Δu_1 + (q/T)(y_A + y_B)(L/2 − tan(ω̄/2)/k)),
///   D = 1 − (λ²/ω̄²)(1 − tan(ω̄/2)/(ω̄/2)).
/// Returns h and the forces on the supports along (e_1, e_y): A: (h, T y'(0) + h Y0'(0)),
/// B: (−h, −T y'(L) − h Y0'(L)), Y0'(0) = −qL/(2T) = −Y0'(L).
fn irvine_in_plane(s: &SpanSystem, omega: f64, y_a: f64, y_b: f64, stretch: f64) -> [f64; 5] {
    let (l, t, q, ks) = (
        s.params.length,
        s.tension,
        s.normal_load,
        s.stretch_stiffness,
    );
    let k = omega / (t / s.params.section.mass).sqrt();
    let wb = k * l;
    let tan_half = (0.5 * wb).tan();
    let d = 1.0 - s.lambda2 / (wb * wb) * (1.0 - tan_half / (0.5 * wb));
    let h = ks * (stretch + q / t * (y_a + y_b) * (0.5 * l - tan_half / k)) / d;
    let c = -h * q / (t * t * k * k);
    let slope_a = k * (-y_a / wb.tan() + y_b / wb.sin()) - c * k * tan_half;
    let slope_b = k * (-y_a / wb.sin() + y_b / wb.tan()) + c * k * tan_half;
    let y0_slope = q * l / (2.0 * t);
    [
        h,
        h,
        t * slope_a - h * y0_slope,
        -h,
        -(t * slope_b + h * y0_slope),
    ]
}

/// The end motion `amplitude` · sin Ωt along `direction` (global) at end `end`, with its
/// velocity and acceleration.
fn harmonic(
    end: usize,
    direction: [f64; 3],
    amplitude: f64,
    omega: f64,
) -> impl Fn(f64) -> EndMotion {
    move |t: f64| {
        let (sin, cos) = (omega * t).sin_cos();
        let mut e = EndMotion::default();
        e.displacement[end] = direction.map(|d| amplitude * sin * d);
        e.velocity[end] = direction.map(|d| amplitude * omega * cos * d);
        e.acceleration[end] = direction.map(|d| -amplitude * omega * omega * sin * d);
        e
    }
}

/// Steady-state end forces under the end motion `ends` at Ω from rest, after `settle` seconds:
/// the least-squares amplitudes (a, b) of a sin Ωt + b cos Ωt + c of each of the six end-force
/// components and of h, over 4 periods.
fn steady_state(
    s: &SpanSystem,
    ends: impl Fn(f64) -> EndMotion,
    omega: f64,
    settle: f64,
) -> Vec<[f64; 2]> {
    let mut x = s.state_from(&ends(0.0), &vec![0.0; s.n], &vec![0.0; s.n]);
    let mut solver = Dopri5::new(1e-9, vec![1e-12; x.len()]);
    let rhs = |t: f64, y: &Vec<f64>| s.derivative_with(None, [0.0; 3], &ends(t), y);
    x = solver.integrate(rhs, 0.0, x, settle).unwrap().0;
    let period = TAU / omega;
    let samples = 160;
    let dt = 4.0 * period / samples as f64;
    let mut rows = Vec::new();
    let mut t = settle;
    for _ in 0..samples {
        x = solver.integrate(rhs, t, x, t + dt).unwrap().0;
        t += dt;
        let st = s.evaluate(None, &ends(t), &x).unwrap();
        let mut v: Vec<f64> = st.end_force.iter().flatten().copied().collect();
        v.push(st.tension_increment);
        rows.push((t, v));
    }
    (0..7)
        .map(|j| {
            // Normal equations of the 3-parameter fit (sin, cos, 1) over whole periods.
            let (mut ss, mut sc, mut s1, mut cc, mut c1, mut n) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
            let (mut ys, mut yc, mut y1) = (0.0, 0.0, 0.0);
            for (t, v) in &rows {
                let (sn, cs) = (omega * t).sin_cos();
                ss += sn * sn;
                sc += sn * cs;
                s1 += sn;
                cc += cs * cs;
                c1 += cs;
                n += 1.0;
                ys += v[j] * sn;
                yc += v[j] * cs;
                y1 += v[j];
            }
            let m = nalgebra::Matrix3::new(ss, sc, s1, sc, cc, c1, s1, c1, n);
            let sol = m.lu().solve(&nalgebra::Vector3::new(ys, yc, y1)).unwrap();
            [sol[0], sol[1]]
        })
        .collect()
}

/// The modes a span starts with, twist off (it does not move under end motion in still air).
fn default_modes() -> [usize; 3] {
    let [n_in, n_out, _] = SpanParams::default().modes;
    [n_in, n_out, 0]
}

/// Largest error of the fitted in-phase end forces `got` against `expected` ([A components],
/// [B components]), each end's error vector relative to its closed-form amplitude.
fn worst_error(got: [&[f64]; 2], expected: [&[f64]; 2]) -> f64 {
    (0..2)
        .map(|end| {
            let norm = |v: &mut dyn Iterator<Item = f64>| v.map(|x| x * x).sum::<f64>().sqrt();
            let e = expected[end];
            let diff = norm(&mut got[end].iter().zip(e).map(|(g, e)| g - e));
            diff / norm(&mut e.iter().copied())
        })
        .fold(0.0, f64::max)
}

/// Small damping (its bias on the in-phase amplitude away from resonance is ≤ 0.1 %), settled for
/// ten time constants of the first mode, 2 mm of end motion (the stretching nonlinearity ≤ 0.1 %).
const ZETA: f64 = 0.01;
const AMPLITUDE: f64 = 0.002;

#[test]
fn end_motion_across_the_line_gives_the_taut_string_end_forces() {
    // x_B = A sin Ωt, x_A = 0 out of plane: x = A sin ks / sin kL, so the supports feel
    // F_A = T A k / sin kL and F_B = −T A k cos kL / sin kL along global Y.
    let s = span(default_modes(), |p| p.damping_ratio = [ZETA; 3]);
    let (l, t) = (s.params.length, s.tension);
    let c = (t / s.params.section.mass).sqrt();
    // Below the first mode and between the first two (ω̄ = nπ).
    for wl in [0.7 * PI, 1.25 * PI] {
        let omega = wl * c / l;
        let fit = steady_state(
            &s,
            harmonic(1, [0.0, 1.0, 0.0], AMPLITUDE, omega),
            omega,
            10.0 / (ZETA * PI * c / l),
        );
        let k = omega / c;
        let expected = [t * AMPLITUDE * k / wl.sin(), -t * AMPLITUDE * k / wl.tan()];
        let got = [fit[1][0], fit[4][0]];
        let err = worst_error([&got[..1], &got[1..]], [&expected[..1], &expected[1..]]);
        println!(
            "{:?} w L/c = {wl:.3}: F_Y {got:.4?} vs {expected:.4?}: {:.3} %",
            s.params.modes,
            100.0 * err
        );
        assert!(err < 0.02, "ω̄ = {wl}: F_A_Y, F_B_Y {got:?} vs {expected:?}");
    }
}

#[test]
fn end_motion_in_plane_gives_irvines_end_forces_and_tension() {
    // The level chord: e_1 = X, e_y = Z. End B moving vertically (across the chord) and along the
    // chord, below the first in-plane mode and between the first antisymmetric and the second
    // symmetric one (λ² = 23: ω̄ = 5.28, 2π, 9.57).
    let s = span(default_modes(), |p| p.damping_ratio = [ZETA; 3]);
    let (l, t) = (s.params.length, s.tension);
    let c = (t / s.params.section.mass).sqrt();
    for (what, direction) in [
        ("across the chord", [0.0, 0.0, 1.0]),
        ("along the chord", [1.0, 0.0, 0.0]),
    ] {
        for wl in [3.0, 8.0] {
            let omega = wl * c / l;
            let fit = steady_state(
                &s,
                harmonic(1, direction, AMPLITUDE, omega),
                omega,
                10.0 / (ZETA * 5.28 * c / l),
            );
            let [h, a1, ay, b1, by] = irvine_in_plane(
                &s,
                omega,
                0.0,
                AMPLITUDE * direction[2],
                AMPLITUDE * direction[0],
            );
            let got = [fit[0][0], fit[2][0], fit[3][0], fit[5][0]];
            let expected = [a1, ay, b1, by];
            let err = worst_error([&got[..2], &got[2..]], [&expected[..2], &expected[2..]]);
            let err_h = (fit[6][0] - h).abs() / h.abs();
            println!("{:?} {what}, w L/c = {wl}: (F_A_X, F_A_Z, F_B_X, F_B_Z) {got:.4?} vs {expected:.4?}: {:.3} %; h {:.4} vs {h:.4}: {:.3} %", s.params.modes, 100.0 * err, fit[6][0], 100.0 * err_h);
            assert!(err < 0.02 && err_h < 0.02, "{what}, ω̄ = {wl}");
        }
    }
}

/// The knowns of the end forces: wind (U, ψ, ϕ), the ends' motion and the state.
#[derive(Clone)]
struct Knowns {
    wind: [f64; 3],
    ends: EndMotion,
    state: Vec<f64>,
}

impl Knowns {
    /// self + a · d, componentwise.
    fn moved(&self, a: f64, d: &Knowns) -> Knowns {
        let add = |x: [[f64; 3]; 2], y: [[f64; 3]; 2]| {
            std::array::from_fn(|e| std::array::from_fn(|i| x[e][i] + a * y[e][i]))
        };
        Knowns {
            wind: std::array::from_fn(|i| self.wind[i] + a * d.wind[i]),
            ends: EndMotion {
                displacement: add(self.ends.displacement, d.ends.displacement),
                velocity: add(self.ends.velocity, d.ends.velocity),
                acceleration: add(self.ends.acceleration, d.ends.acceleration),
            },
            state: self
                .state
                .iter()
                .zip(&d.state)
                .map(|(x, y)| x + a * y)
                .collect(),
        }
    }
}

#[test]
fn end_force_directional_derivatives_equal_central_differences() {
    // A galloping inclined span with eccentric ice, a wind profile and moving, accelerating ends:
    // every term of the end forces is live. Each direction of the knowns (state, wind, end
    // displacement, velocity, acceleration) against central differences of `evaluate`, to 1e-6
    // of the direction's largest entry beyond the differences' rounding 4 ε |F| / step (the end
    // forces carry the 25 kN tension, their sensitivity to a twist momentum is 2e-3 N/(N m s)).
    use icedsection::physics::span::{Direction, MAX_WIND_STATIONS};
    use icedsection::physics::{AeroTable, Wind};
    let table = AeroTable::from_file(
        &std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("fmu/resources/iced_conductor_illustrative.csv"),
    )
    .unwrap();
    let ends = EndMotion {
        displacement: [[0.01, 0.0, 0.0], [0.0, 0.0, -0.02]],
        velocity: [[0.0, 0.0, -0.02], [0.01, 0.03, 0.0]],
        acceleration: [[0.1, -0.2, 0.05], [0.0, 0.3, -0.1]],
    };
    let mut worst = 0.0f64;
    for quasi_static_twist in [false, true] {
        let s = span([2, 2, 2], |p| {
            p.reference_rotation = -0.66;
            p.section.eccentricity = 0.004;
            p.chord_angle = 0.1;
            p.profile.exponent = 0.16;
            p.quasi_static_twist = quasi_static_twist;
        });
        let n = s.n;
        // Decimetres and centiradians, momenta of the modal masses times 0.1 m/s and 0.2 rad/s.
        let state = (0..2 * n)
            .map(|i| match (i < n, i % n >= s.offsets()[2]) {
                (true, false) => 0.35 - 0.1 * i as f64,
                (true, true) => 0.02,
                (false, false) => 18.0 - 5.0 * (i - n) as f64,
                (false, true) => 0.004,
            })
            .collect();
        let at = Knowns {
            wind: [12.0, 0.3, 1.3],
            ends,
            state,
        };
        let forces = |k: &Knowns| -> Vec<f64> {
            let [speed, psi, phi] = k.wind;
            let wind = Wind { speed, psi, phi };
            let f = s
                .evaluate(Some((&table, &wind, &[])), &k.ends, &k.state)
                .unwrap();
            f.end_force.iter().flatten().copied().collect()
        };
        let magnitude = forces(&at).iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let zero = Knowns {
            wind: [0.0; 3],
            ends: EndMotion::default(),
            state: vec![0.0; 2 * n],
        };
        // Unit directions and their steps: each state, each wind quantity, each end's motion.
        let mut directions: Vec<(Knowns, f64)> = Vec::new();
        for i in 0..2 * n {
            let mut d = zero.clone();
            d.state[i] = 1.0;
            directions.push((d, 1e-5 * at.state[i].abs().max(0.01)));
        }
        for (i, step) in [(0, 1e-4), (1, 1e-5), (2, 1e-5)] {
            let mut d = zero.clone();
            d.wind[i] = 1.0;
            directions.push((d, step));
        }
        for kind in 0..3 {
            for end in 0..2 {
                for axis in 0..3 {
                    let mut d = zero.clone();
                    let e = &mut d.ends;
                    [&mut e.displacement, &mut e.velocity, &mut e.acceleration][kind][end][axis] =
                        1.0;
                    directions.push((d, 1e-5));
                }
            }
        }
        for (d, step) in &directions {
            let [speed, psi, phi] = at.wind;
            let direction = Direction {
                wind: d.wind,
                stations: [0.0; MAX_WIND_STATIONS],
                ends: d.ends,
                state: &d.state,
            };
            let exact = s
                .tangent(
                    (&table, &Wind { speed, psi, phi }, &[]),
                    &at.ends,
                    &at.state,
                    &direction,
                )
                .unwrap()
                .end_force;
            let (plus, minus) = (forces(&at.moved(*step, d)), forces(&at.moved(-step, d)));
            let fd: Vec<f64> = plus
                .iter()
                .zip(&minus)
                .map(|(p, m)| (p - m) / (2.0 * step))
                .collect();
            let scale = fd.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            assert!(scale > 0.0, "the end forces must depend on every known");
            let rounding = 4.0 * f64::EPSILON * magnitude / step;
            for (e, f) in exact.iter().flatten().zip(&fd) {
                assert!(
                    (e - f).abs() <= 1e-6 * scale + rounding,
                    "exact {e}, central difference {f} (scale {scale})"
                );
                worst = worst.max((e - f).abs() / scale);
            }
        }
    }
    println!("end forces: largest |exact − central difference| = {worst:.1e} of the direction's largest entry");
}

#[test]
fn the_end_forces_power_is_the_rate_of_the_span_energy_under_end_motion_in_every_direction() {
    // Lagrange's equations with prescribed end coordinates: without loads and damping the power
    // the supports put into the span, −Σ F_end · v_end (F_end the force ON each support), is the
    // rate of its mechanical energy E_mech = T + V along the motion. The static reactions are
    // constant forces whose potential, linear in the end displacements (T Δu_1 and the weight's
    // qL/2 (y_A + y_B), [Irvine1981] eq. 4.3), E_mech leaves out, so their power is taken off:
    // dE/dt = −Σ (F_end − F_static) · v_end. Every mode excited, both ends moving and accelerating
    // along, across and out of the chord; dE/dt by Richardson-extrapolated central differences
    // of `evaluate`'s energy along the right-hand side and the end motion.
    let mut worst = 0.0f64;
    for modes in [[1, 1, 1], [5, 3, 1], [10, 10, 10]] {
        for chord_angle in [0.0, 0.3] {
            let s = span(modes, |p| {
                p.damping_ratio = [0.0; 3];
                p.chord_angle = chord_angle;
                p.section.eccentricity = 0.004;
            });
            let n = s.n;
            let ends = EndMotion {
                displacement: [[0.02, -0.01, 0.015], [-0.01, 0.03, -0.02]],
                velocity: [[0.03, 0.02, -0.04], [-0.05, 0.01, 0.03]],
                acceleration: [[0.2, -0.1, 0.15], [-0.3, 0.25, 0.1]],
            };
            // Centimetres and centiradians, decreasing with the mode number; rates likewise.
            let q: Vec<f64> = (0..n)
                .map(|i| 0.02 * (1.3 * i as f64 + 0.4).sin() / (1.0 + 0.3 * i as f64))
                .collect();
            let q_rate: Vec<f64> = (0..n)
                .map(|i| 0.05 * (0.7 * i as f64 + 1.1).cos() / (1.0 + 0.2 * i as f64))
                .collect();
            let state = s.state_from(&ends, &q, &q_rate);
            let rhs = s.derivative_with(None, [0.0; 3], &ends, &state).unwrap();
            let energy = |eps: f64| {
                let mut e = ends;
                for end in 0..2 {
                    for i in 0..3 {
                        e.displacement[end][i] += eps * ends.velocity[end][i];
                        e.velocity[end][i] += eps * ends.acceleration[end][i];
                    }
                }
                let x: Vec<f64> = state.iter().zip(&rhs).map(|(x, d)| x + eps * d).collect();
                s.evaluate(None, &e, &x).unwrap().energy
            };
            let difference = |eps: f64| (energy(eps) - energy(-eps)) / (2.0 * eps);
            let eps = 1e-5;
            let rate = (4.0 * difference(eps) - difference(2.0 * eps)) / 3.0;
            let st = s.evaluate(None, &ends, &state).unwrap();
            let f = st.end_force;
            let f_static = s
                .evaluate(None, &EndMotion::default(), &vec![0.0; 2 * n])
                .unwrap()
                .end_force;
            let terms: Vec<f64> = (0..2)
                .flat_map(|e| (0..3).map(move |i| (e, i)))
                .map(|(e, i)| -(f[e][i] - f_static[e][i]) * ends.velocity[e][i])
                .collect();
            let power: f64 = terms.iter().sum();
            let largest = terms.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            let residual = (rate - power).abs() / largest;
            // Without the stretch parabola's share (the end forces before it was added).
            let e1 = s.chord_frame()[0];
            let share = stretch_shape_share(&s, f, st.tension_increment);
            let without: f64 = power
                + (0..2)
                    .map(|e| share[e] * (0..3).map(|i| e1[i] * ends.velocity[e][i]).sum::<f64>())
                    .sum::<f64>();
            println!(
                "{modes:?}, chord {chord_angle}: dE/dt = {rate:.6e} W, -sum F v = {power:.6e} W, \
                 residual {residual:.1e} of the largest term {largest:.3e} W (without the \
                 stretch shape's share {:.1e})",
                (rate - without).abs() / largest
            );
            assert!(largest > 1.0, "{largest}");
            worst = worst.max(residual);
        }
    }
    assert!(worst < 1e-7, "largest residual {worst:.1e}");
}

/// The stretch parabola's share of the chord-wise end forces (`SpanSystem::end_forces_chord_frame`):
/// what F · e_1 holds beyond the static reaction and ±h, at A and at B.
fn stretch_shape_share(s: &SpanSystem, f: [[f64; 3]; 2], h: f64) -> [f64; 2] {
    let f_static = s
        .evaluate(None, &EndMotion::default(), &vec![0.0; s.state_len()])
        .unwrap()
        .end_force;
    let e1 = s.chord_frame()[0];
    let along = |e: usize| {
        (0..3)
            .map(|i| (f[e][i] - f_static[e][i]) * e1[i])
            .sum::<f64>()
    };
    [along(0) - h, along(1) + h]
}

/// The static equilibrium amplitudes under displaced ends at rest, still air: Newton on the
/// momentum rate with central-difference columns.
fn static_equilibrium_with_ends(s: &SpanSystem, ends: &EndMotion) -> Vec<f64> {
    let n = s.n;
    let rate = |q: &[f64]| -> Vec<f64> {
        let x = s.static_state(q);
        s.derivative_with(None, [0.0; 3], ends, &x).unwrap()[n..].to_vec()
    };
    let mut q = vec![0.0; n];
    for _ in 0..30 {
        let r = rate(&q);
        let mut jac = nalgebra::DMatrix::zeros(n, n);
        for j in 0..n {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[j] += 1e-7;
            qm[j] -= 1e-7;
            let (rp, rm) = (rate(&qp), rate(&qm));
            for i in 0..n {
                jac[(i, j)] = (rp[i] - rm[i]) / 2e-7;
            }
        }
        let dq = jac.lu().solve(&(-nalgebra::DVector::from_vec(r))).unwrap();
        q.iter_mut().zip(dq.iter()).for_each(|(a, d)| *a += d);
        if dq.amax() < 1e-14 {
            break;
        }
    }
    q
}

#[test]
fn the_stretch_shapes_end_force_vanishes_at_rest_and_converges_in_statics() {
    // At the reference Q_P = 0 exactly. Under a chord-wise end displacement Δu_1 the parabola is
    // the exact linear static response ([Irvine1981] §4.3: T y'' = −h q/T, y = c_P ξ(1−ξ)), so
    // ∂V/∂c_P = (T + h) c_P ∫φ_P'² + h ∫Y0' φ_P' cancels to first order (measured: 9e-5 N, 4e-9 T,
    // at the tower_line example's span, n_in = 3, with its towers' static offsets,
    // examples/tower_line/tower_*.ssv: x0 = ±4.86 mm, z0 = −2.49 mm, and twice those); under a
    // uniform load it is the truncated series' residual on ξ(1−ξ), which shrinks with the modes.
    let s = span([3, 3, 1], |_| {});
    let t = s.tension;
    let at_rest = s
        .evaluate(None, &EndMotion::default(), &vec![0.0; s.state_len()])
        .unwrap();
    let share = stretch_shape_share(&s, at_rest.end_force, at_rest.tension_increment);
    assert!(share.iter().all(|v| v.abs() < 1e-12 * t), "{share:?}");
    for scale in [1.0, 2.0] {
        let (x0, z0) = (scale * 0.004_863_1, scale * -0.002_485);
        let ends = EndMotion {
            displacement: [[x0, 0.0, z0], [-x0, 0.0, z0]],
            ..EndMotion::default()
        };
        let q = static_equilibrium_with_ends(&s, &ends);
        let st = s.evaluate(None, &ends, &s.static_state(&q)).unwrap();
        let share = stretch_shape_share(&s, st.end_force, st.tension_increment);
        println!(
            "tower_line's static ends x {scale}: h = {:.3} N, F_A_X = {:.3} N, F_B_X = {:.3} N; \
             the stretch shape's share ({:.3e}, {:.3e}) N",
            st.tension_increment, st.end_force[0][0], st.end_force[1][0], share[0], share[1]
        );
        assert!((share[0] + share[1]).abs() < 1e-9 * t, "{share:?}");
        assert!(share[1].abs() < 1e-7 * t, "{share:?}");
    }
    // In motion (a measure, not a closed form): the example's galloping perturbation
    // q_in1 = 0.05 m, the towers swinging along the line at their f_x = 8 Hz by ±2.8 mm (the
    // 14 kN swing of F_A_X over 40-60 s of the example, docs/span.md "In a co-simulation", on
    // k_x = M (2π f_x)² = 5.05 MN/m), at the phase of largest velocity and of largest acceleration.
    let w = 2.0 * PI * 8.0;
    for (what, v, a) in [
        ("velocity", 0.0028 * w, 0.0),
        ("acceleration", 0.0, 0.0028 * w * w),
    ] {
        let ends = EndMotion {
            velocity: [[v, 0.0, 0.0], [-v, 0.0, 0.0]],
            acceleration: [[a, 0.0, 0.0], [-a, 0.0, 0.0]],
            ..EndMotion::default()
        };
        let mut q = vec![0.0; s.n];
        q[0] = 0.05;
        let x = s.state_from(&ends, &q, &vec![0.0; s.n]);
        let st = s.evaluate(None, &ends, &x).unwrap();
        let share = stretch_shape_share(&s, st.end_force, st.tension_increment);
        println!(
            "tower_line's span, largest end {what}: h = {:.1} N, F_A_X = {:.1} N, the stretch \
             shape's share {share:.2?} N",
            st.tension_increment, st.end_force[0][0]
        );
        assert!((share[0] + share[1]).abs() < 1e-9 * t, "{share:?}");
    }
    // Uniform in-plane loads: the residual's share against the number of modes.
    let mut previous = f64::INFINITY;
    for modes in [1, 3, 10] {
        let s = span([modes, 1, 0], |_| {});
        let load = [0.0, -8.0, 0.0];
        let q = s.static_equilibrium(load).unwrap();
        let st = s
            .evaluate_with(None, load, &EndMotion::default(), &s.static_state(&q))
            .unwrap();
        let share = stretch_shape_share(&s, st.end_force, st.tension_increment);
        println!(
            "{modes} in-plane modes, uniform load 8 N/m: h = {:.3} N, the stretch shape's share \
             ({:.3e}, {:.3e}) N of F_A_X = {:.1} N",
            st.tension_increment, share[0], share[1], st.end_force[0][0]
        );
        assert!(share[0].abs() <= previous, "{modes}: {share:?}");
        previous = share[0].abs();
    }
}
