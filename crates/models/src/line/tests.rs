use super::variables::vr;
use super::*;
use crate::span::variables::vr as span_vr;
use crate::span::SpanModel;
use crate::tower::variables::vr as tower_vr;
use crate::tower::TowerModel;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fmu/resources")
}

/// The value reference of the line's variable `name`.
fn at(name: &str) -> u32 {
    Line::table()
        .by_name(name)
        .unwrap_or_else(|| panic!("no {name}"))
        .vr
}

fn line(n: i32, f: impl FnOnce(&mut LineModel)) -> LineModel {
    let mut m = LineModel::new(Some(resources()));
    m.set_integer(vr::N_SPANS, n).unwrap();
    f(&mut m);
    m.exit_initialization().unwrap();
    m
}

#[test]
fn the_names_are_the_components_with_their_start_values_and_checks() {
    let m = LineModel::new(Some(resources()));
    for (name, start) in [
        ("span1.L", 200.0),
        ("span6.EA", 2.9e7),
        ("span3.phi", std::f64::consts::FRAC_PI_2),
        ("support0.M", 500.0),
        ("support6.f_z", 2.0),
        ("support1.l", 3.0),
        ("support5.m_string", 60.0),
        ("wind.U_mean", 10.0),
    ] {
        assert_eq!(m.get_real(at(name)).unwrap(), start, "{name}");
    }
    assert_eq!(m.get_integer(at("span2.n_in")).unwrap(), 5);
    for absent in [
        "support0.l",
        "support6.phi_x0",
        "span1.z_ref",
        "span1.rel_tol",
        "wind.positions",
    ] {
        assert!(Line::table().by_name(absent).is_none(), "{absent}");
    }
    for output in [
        "span1.in_plane_2",
        "span4.out_of_plane_1",
        "span6.twist_3",
        "span2.F_B_Z",
        "support3.phi_x",
        "support3.T_string",
        "wind.U_6",
        "E_total",
    ] {
        assert!(Line::table().by_name(output).is_some(), "{output}");
    }
    let mut m = m;
    let e = m.set_real(at("span2.L"), -1.0).unwrap_err();
    assert!(e.0.starts_with("span2.L = -1"), "{e}");
    let e = m.set_integer(vr::N_SPANS, 7).unwrap_err();
    assert!(e.0.starts_with("n_spans = 7"), "{e}");
    m.set_real(at("span2.L"), 250.0).unwrap();
    assert_eq!(m.inner().spans[1].params().length, 250.0);
    assert_eq!(m.inner().spans[0].params().length, 200.0);
}

#[test]
fn still_air_starts_at_rest_and_stays_there() {
    let mut m = line(3, |m| {
        m.set_real(at("wind.U_mean"), 0.0).unwrap();
        m.set_real(at("span2.L"), 300.0).unwrap();
        m.set_real(at("span2.sag"), 6.0).unwrap();
    });
    let x0 = m.continuous_states();
    let d = m.derivatives().unwrap();
    assert!(
        d.iter().all(|v| v.abs() < 1e-7),
        "{:?}",
        d.iter().fold(0.0f64, |a, v| a.max(v.abs()))
    );
    // The longer, tauter middle span swings both strings towards it.
    let (p1, p2) = (
        m.get_real(at("support1.phi_x")).unwrap(),
        m.get_real(at("support2.phi_x")).unwrap(),
    );
    assert!(p1 > 1e-3 && p2 < -1e-3, "{p1} {p2}");
    for t in 0..10 {
        m.do_step(t as f64 * 0.1, 0.1).unwrap();
    }
    let x1 = m.continuous_states();
    let worst = x0
        .iter()
        .zip(&x1)
        .fold(0.0f64, |a, (p, q)| a.max((p - q).abs()));
    assert!(worst < 1e-6, "{worst}");
    // The weight: the spans' and strings' on the towers.
    let fz: f64 = (0..4)
        .map(|k| m.get_real(at(&format!("support{k}.F_z"))).unwrap())
        .sum();
    let weight = 1.8 * 9.81 * (200.0 + 300.0 + 200.0) + 2.0 * 70.0 * 9.81;
    assert!((fz + weight).abs() < 1e-6 * weight, "{fz} vs {weight}");
}

#[test]
fn a_turbulent_five_span_section_runs_and_its_stations_see_their_own_wind() {
    let mut m = line(5, |m| {
        m.set_real(at("wind.turbulence_intensity"), 0.2).unwrap();
        m.set_real(at("wind.length_scale"), 50.0).unwrap();
    });
    for t in 0..20 {
        m.do_step(t as f64 * 0.05, 0.05).unwrap();
    }
    let u: Vec<f64> = (1..=6)
        .map(|j| m.get_real(at(&format!("wind.U_{j}"))).unwrap())
        .collect();
    assert_eq!(u[5], 0.0, "no sixth span");
    assert!(u[..5].iter().all(|v| *v > 0.0));
    assert!(
        u[0] != u[4],
        "the stations 800 m apart are not fully coherent: {u:?}"
    );
    assert!(m.get_real(at("support2.T_string")).unwrap() > 0.0);
    assert!(m.get_real(at("E_total")).unwrap().is_finite());
    assert_eq!(m.get_real(at("span6.F_A_X")).unwrap(), 0.0);
    let bytes = m.serialize();
    let mut n = LineModel::new(Some(resources()));
    n.deserialize(&bytes).unwrap();
    m.do_step(1.0, 0.1).unwrap();
    n.do_step(1.0, 0.1).unwrap();
    assert_eq!(
        m.get_real(at("span3.in_plane_2")).unwrap(),
        n.get_real(at("span3.in_plane_2")).unwrap()
    );
}

/// Three stations per span (docs/line-section.md, "Wind along the line"): equal speeds (no
/// turbulence, equal heights) are the one-station run exactly; in turbulence the spans share the
/// station at their common support, and a span's three stations differ.
#[test]
fn three_stations_per_span_share_the_supports_and_equal_ones_are_the_uniform_wind() {
    let run = |per_span: i32, intensity: f64| {
        let mut m = line(2, |m| {
            m.set_integer(vr::STATIONS_PER_SPAN, per_span).unwrap();
            m.set_real(at("wind.turbulence_intensity"), intensity)
                .unwrap();
            m.set_real(at("wind.length_scale"), 50.0).unwrap();
            m.set_real(at("span1.q_in1_0"), 0.05).unwrap();
        });
        for t in 0..10 {
            m.do_step(t as f64 * 0.05, 0.05).unwrap();
        }
        m
    };
    let (one, three) = (run(1, 0.0), run(3, 0.0));
    for name in [
        "span1.in_plane_2",
        "span2.F_A_Y",
        "support1.T_string",
        "E_total",
    ] {
        assert_eq!(
            one.get_real(at(name)).unwrap(),
            three.get_real(at(name)).unwrap(),
            "{name}"
        );
    }
    let m = run(3, 0.2);
    let p = m.inner().prepared.clone().unwrap();
    assert_eq!(p.means.len(), 5, "2 n + 1 stations");
    let w = Line::winds(&p, m.inner().clock.time);
    assert_eq!(
        w.speeds[0][2], w.speeds[1][0],
        "the support's station is shared"
    );
    assert!(w.speeds[0][0] != w.speeds[0][2], "{:?}", w.speeds);
    assert_eq!(m.get_real(at("wind.U_2")).unwrap(), w.speeds[1][1]);
    let mut m = LineModel::new(Some(resources()));
    let e = m.set_integer(vr::STATIONS_PER_SPAN, 2).unwrap_err();
    assert!(e.0.starts_with("wind.stations_per_span = 2"), "{e}");
    assert!(Line::table().by_name("span1.wind_stations").is_none());
}

/// The six end-force outputs of `span` (A, then B).
fn end_forces(span: &mut SpanModel) -> [f64; 6] {
    span.update_outputs().unwrap();
    std::array::from_fn(|i| span.get_real(span_vr::F_A + i as u32).unwrap())
}

/// The accelerations (x, y, z) of tower `t` under the force `f`: its derivative's rate rows.
fn tower_acceleration(t: &mut TowerModel, f: [f64; 3]) -> [f64; 3] {
    for (c, r) in [tower_vr::FORCE_X, tower_vr::FORCE_Y, tower_vr::FORCE_Z]
        .iter()
        .enumerate()
    {
        t.set_real(*r, f[c]).unwrap();
    }
    let d = t.derivatives().unwrap();
    [d[2], d[3], d[5]]
}

/// One span between two dead-end towers is today's tower–line example: the same trajectory as
/// CableSpan + two SupportTowers co-simulated at a small step. The master is explicit in the
/// states and exact in the algebraic loop at each communication point, through the FMUs'
/// interfaces only: the span's end forces F = F⁰ + G a (G from unit end accelerations) and the
/// towers' accelerations a = c + D F (from their derivatives at zero and unit forces) give
/// (1 − D G) a = c + D F⁰; the forces are then held over the step. (A plain Jacobi master that
/// lags the accelerations diverges here: the chord-wise end acceleration drives the span's
/// stretch parabola, whose inertia in G exceeds the tower mass.) It converges at first order, and Richardson's
/// extrapolation of two steps lands on the monolithic trajectory.
#[test]
fn one_span_between_dead_ends_is_the_co_simulation_of_cablespan_and_two_towers() {
    let t_end = 0.3;
    let probe = |m: &LineModel| {
        [
            m.get_real(at("support0.x")).unwrap(),
            m.get_real(at("support0.z")).unwrap(),
            m.get_real(at("support1.y")).unwrap(),
            m.get_real(at("span1.F_A_Z")).unwrap(),
        ]
    };
    let mut mono = line(1, |m| {
        m.set_boolean(vr::START_AT_REST, false).unwrap();
        m.set_real(at("wind.turbulence_intensity"), 0.0).unwrap();
        m.set_real(vr::REL_TOL, 1e-9).unwrap();
    });
    let h_mono = 0.01;
    for i in 0..(t_end / h_mono) as usize {
        mono.do_step(i as f64 * h_mono, h_mono).unwrap();
    }
    let reference = probe(&mono);
    let cosim = |h: f64| {
        let mut span = SpanModel::new(Some(resources()));
        span.set_real(span_vr::REL_TOL, 1e-9).unwrap();
        span.exit_initialization().unwrap();
        let mut towers = [TowerModel::new(None), TowerModel::new(None)];
        for t in &mut towers {
            t.set_real(tower_vr::REL_TOL, 1e-9).unwrap();
            t.exit_initialization().unwrap();
        }
        let accelerations = [
            span_vr::AX_A,
            span_vr::AY_A,
            span_vr::AZ_A,
            span_vr::AX_B,
            span_vr::AY_B,
            span_vr::AZ_B,
        ];
        let steps = (t_end / h).round() as usize;
        for i in 0..steps {
            for (e, t) in towers.iter().enumerate() {
                let g = |r| t.get_real(r).unwrap();
                let base = [span_vr::X_A, span_vr::X_B][e];
                let values = [
                    g(tower_vr::X),
                    g(tower_vr::Y),
                    g(tower_vr::Z),
                    g(tower_vr::VX),
                    g(tower_vr::VY),
                    g(tower_vr::VZ),
                ];
                for (c, v) in values.iter().enumerate() {
                    span.set_real(base + c as u32, *v).unwrap();
                }
            }
            for r in accelerations {
                span.set_real(r, 0.0).unwrap();
            }
            let f0 = end_forces(&mut span);
            let mut matrix = nalgebra::DMatrix::<f64>::identity(6, 6);
            let mut rhs = nalgebra::DVector::<f64>::zeros(6);
            let mut g = nalgebra::DMatrix::<f64>::zeros(6, 6);
            for (c, r) in accelerations.iter().enumerate() {
                span.set_real(*r, 1.0).unwrap();
                let f = end_forces(&mut span);
                span.set_real(*r, 0.0).unwrap();
                for row in 0..6 {
                    g[(row, c)] = f[row] - f0[row];
                }
            }
            for (e, t) in towers.iter_mut().enumerate() {
                let c = tower_acceleration(t, [0.0; 3]);
                for i in 0..3 {
                    let mut unit = [0.0; 3];
                    unit[i] = 1.0;
                    let d = tower_acceleration(t, unit);
                    for r in 0..3 {
                        let d_ri = d[r] - c[r];
                        rhs[3 * e + r] += d_ri * f0[3 * e + i];
                        for col in 0..6 {
                            matrix[(3 * e + r, col)] -= d_ri * g[(3 * e + i, col)];
                        }
                    }
                    rhs[3 * e + i] += c[i];
                }
            }
            let a = matrix.lu().solve(&rhs).unwrap();
            for (c, r) in accelerations.iter().enumerate() {
                span.set_real(*r, a[c]).unwrap();
            }
            let f = end_forces(&mut span);
            for (e, t) in towers.iter_mut().enumerate() {
                tower_acceleration(t, [f[3 * e], f[3 * e + 1], f[3 * e + 2]]);
            }
            let t0 = i as f64 * h;
            span.do_step(t0, h).unwrap();
            for t in &mut towers {
                t.do_step(t0, h).unwrap();
            }
        }
        let [a, b] = &towers;
        [
            a.get_real(tower_vr::X).unwrap(),
            a.get_real(tower_vr::Z).unwrap(),
            b.get_real(tower_vr::Y).unwrap(),
            span.get_real(span_vr::F_A + 2).unwrap(),
        ]
    };
    let relative = |c: &[f64; 4]| {
        c.iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).abs() / b.abs())
            .fold(0.0f64, f64::max)
    };
    let (c1, c2) = (cosim(0.001), cosim(0.0005));
    let (e1, e2) = (relative(&c1), relative(&c2));
    // Richardson's extrapolation of a first-order method: 2 c(h/2) − c(h).
    let extrapolated: [f64; 4] = std::array::from_fn(|i| 2.0 * c2[i] - c1[i]);
    let e0 = relative(&extrapolated);
    println!("relative errors: h = 1 ms {e1:.3e}, 0.5 ms {e2:.3e}, extrapolated {e0:.3e}");
    assert!(reference[0] > 0.01 && reference[3] < 0.0, "{reference:?}");
    assert!(e2 > 0.4 * e1 && e2 < 0.6 * e1, "first order: {e1} -> {e2}");
    assert!(e0 < 2e-3 && e0 < 0.1 * e2, "extrapolated: {e0}");
}

/// The line study's section (examples/studies/line_wind.toml: 3 spans, the middle one 300 m,
/// θ_ref = −38°, 3 + 3 + 1 modes, ice eccentricity `le`, released from `q0` in every span's
/// first in-plane sine, station 2 at mid-span) in a steady wind `u` at ψ = 0, with `extra`
/// applied last.
fn study_section(le: f64, u: f64, q0: f64, extra: impl FnOnce(&mut LineModel)) -> LineModel {
    line(3, |m| {
        m.set_real(at("span2.L"), 300.0).unwrap();
        for j in 1..=3 {
            let set = |m: &mut LineModel, name: &str, v: f64| {
                m.set_real(at(&format!("span{j}.{name}")), v).unwrap()
            };
            set(m, "theta_ref", -38f64.to_radians());
            set(m, "q_in1_0", q0);
            set(m, "L_e", le);
            set(m, "s_2", 0.5);
            m.set_integer(at(&format!("span{j}.n_in")), 3).unwrap();
            m.set_integer(at(&format!("span{j}.n_out")), 3).unwrap();
        }
        m.set_real(at("wind.U_mean"), u).unwrap();
        m.set_real(at("wind.psi_mean"), 0.0).unwrap();
        m.set_real(at("wind.turbulence_intensity"), 0.0).unwrap();
        extra(m);
    })
}

/// [`study_section`]'s state matrix ∂ẋ/∂x at the static equilibrium under its wind, column by
/// column from the exact tangent, and the rows giving each span's mid-span in-plane
/// displacement from the state.
fn study_linearisation(
    le: f64,
    u: f64,
    extra: impl FnOnce(&mut LineModel),
) -> (nalgebra::DMatrix<f64>, nalgebra::DMatrix<f64>) {
    let m = study_section(le, u, 0.0, extra);
    let l = m.inner();
    let p = l.prepared.as_ref().unwrap();
    let sys = &p.system;
    let tables = l.tables().unwrap();
    let winds = Line::winds(p, 0.0);
    let aero: Vec<_> = (0..3).map(|j| winds.aero(tables[j], j)).collect();
    let x = sys.static_equilibrium(&winds.loads(&tables)).unwrap();
    let n = sys.state_len();
    let mut jac = nalgebra::DMatrix::zeros(n, n);
    let mut mid = nalgebra::DMatrix::zeros(3, n);
    for c in 0..n {
        let mut dx = vec![0.0; n];
        dx[c] = 1.0;
        let t = sys.tangent(&aero, &x, &dx).unwrap();
        jac.set_column(c, &nalgebra::DVector::from_vec(t.derivative));
        for j in 0..3 {
            let ends = EndMotion {
                displacement: [t.points[j][0], t.points[j + 1][0]],
                velocity: [t.points[j][1], t.points[j + 1][1]],
                acceleration: [t.points[j][2], t.points[j + 1][2]],
            };
            let ds = sys.span_state(&dx, j);
            mid[(j, c)] = sys.spans[j].displacement_at(&ends, ds, &t.twists[j], 0.5)[1];
        }
    }
    (jac, mid)
}

/// The eigenvalue of `a` with the largest real part.
fn least_damped(a: &nalgebra::DMatrix<f64>) -> nalgebra::Complex<f64> {
    icedsection_numerics::eigen::eigenvalues(a)
        .unwrap()
        .into_iter()
        .fold(nalgebra::Complex::new(f64::NEG_INFINITY, 0.0), |m, l| {
            if l.re > m.re {
                l
            } else {
                m
            }
        })
}

/// The line study's galloping onset (docs/studies.md, "Line section study") from the
/// eigenvalues of the exact linearisation: the least-damped mode in still air is the section's
/// coupled sag-exchange mode (0.217 Hz, below every single-span in-plane frequency: 0.393 Hz for
/// the 300 m span), whose motion is mostly the spans' quasi-static shapes, which carry no
/// structural damping (docs/span.md: C acts on the dynamic amplitudes), so its ζ is 0.00027,
/// not the spans' 0.005. The wind adds the Den Hartog rate σ_a = ρ D U |C_D + C_L'| / (4 m)
/// ([DenHartog1932]) to Re λ, and the onset where Re λ crosses zero equals Den Hartog's
/// U_c = 4 m ζ ω / (ρ D |C_D + C_L'|) with that mode's ζ and ω — about 0.06 m/s, 19 times below
/// the 1.17 m/s that ζ = 0.005 would give at the same frequency.
#[test]
fn the_line_study_gallops_from_the_undamped_sag_exchange_mode_den_hartog_with_its_damping() {
    // The illustrative table at α = 38° (fmu/resources/iced_conductor_illustrative.csv):
    // C_D(38°) and the central difference of C_L over 37°…39°.
    let slope = 1.047510 + (0.251166 - 0.329550) / 2f64.to_radians();
    assert!((slope + 1.198).abs() < 1e-3, "{slope}");
    let (rho, d, m) = (1.225, 0.0286, 1.8);
    let rate_per_speed = rho * d * slope.abs() / (4.0 * m);
    for le in [0.0, 0.008] {
        let still = least_damped(&study_linearisation(le, 0.0, |_| {}).0);
        let omega = still.norm();
        let zeta = -still.re / omega;
        let f = still.im.abs() / std::f64::consts::TAU;
        assert!((f - 0.2167).abs() < 5e-4, "L_e {le}: {f} Hz");
        assert!(zeta > 1e-4 && zeta < 5e-4, "L_e {le}: zeta {zeta}");
        // What moves: the mode by one step of inverse iteration at λ. The outer spans' mid-spans
        // move against the middle one's (sag exchange), the clamps swing along the line by
        // 7.2 cm per metre of it, and only 15 % of the middle span's mid-span motion is its
        // damped sine amplitudes (a_1 − a_3 at ξ = ½): the rest is the stretch parabola of its
        // shortened chord (for a parabola of sag 7.95 m on 300 m, δd = 3 L δL / (16 d) = 1.03 m
        // for the clamps' 2 × 7.2 cm, [Irvine1981]; 0.85 m here, the cable also stretching).
        if le == 0.0 {
            // Whose damping it is: the spans' ζ = 0.005 gives 0.00015 of it, the strings'
            // c_swing and the tower tops' ζ the other 0.00012 (each share with the other off).
            let share = |f: fn(&mut LineModel)| {
                // The eigenvalue nearest the coupled mode's (another may be less damped now).
                let l =
                    icedsection_numerics::eigen::eigenvalues(&study_linearisation(le, 0.0, f).0)
                        .unwrap()
                        .into_iter()
                        .filter(|l| l.im > 0.0)
                        .min_by(|a, b| (a.im - omega).abs().total_cmp(&(b.im - omega).abs()))
                        .unwrap();
                -l.re / l.norm()
            };
            let spans = share(|m| {
                for k in 0..=3 {
                    for c in ["x", "y", "z"] {
                        m.set_real(at(&format!("support{k}.zeta_{c}")), 0.0)
                            .unwrap();
                    }
                }
                m.set_real(at("support1.c_swing"), 0.0).unwrap();
                m.set_real(at("support2.c_swing"), 0.0).unwrap();
            });
            let supports = share(|m| {
                for j in 1..=3 {
                    for family in ["in", "out", "twist"] {
                        m.set_real(at(&format!("span{j}.zeta_{family}")), 0.0)
                            .unwrap();
                    }
                }
            });
            println!("zeta: spans' share {spans:.6}, supports' {supports:.6}");
            assert!((spans - 1.5e-4).abs() < 2e-5 && (supports - 1.2e-4).abs() < 2e-5);
            assert!((spans + supports - zeta).abs() < 0.05 * zeta);
            let (jac, mid) = study_linearisation(le, 0.0, |_| {});
            let n = jac.nrows();
            let shifted = jac.map(|v| nalgebra::Complex::new(v, 0.0))
                - nalgebra::DMatrix::identity(n, n) * (still * (1.0 + 1e-9));
            let v = shifted
                .lu()
                .solve(&nalgebra::DVector::from_element(
                    n,
                    nalgebra::Complex::new(1.0, 0.0),
                ))
                .unwrap();
            let y = mid.map(|v| nalgebra::Complex::new(v, 0.0)) * &v;
            let v = v / y[1];
            let (outer, other) = ((y[0] / y[1]).re, (y[2] / y[1]).re);
            // Span 2's amplitudes start at 14 (2 × 7 states per span), support 1's φ_x at
            // 3 × 14 + 6 (after the first dead end's 6 states); the string is 3 m long.
            let sines = (v[14] - v[16]).re;
            let clamp = 3.0 * v[48].re;
            println!("mid-spans {outer:.3} 1 {other:.3}, sines {sines:.3}, clamp {clamp:.4}");
            assert!((outer + 0.52).abs() < 0.02 && (other - outer).abs() < 1e-6);
            assert!(sines > 0.1 && sines < 0.2, "{sines}");
            assert!((clamp.abs() - 0.072).abs() < 0.003, "{clamp}");
        }
        // The wind's share of Re λ at 1 m/s is the Den Hartog rate to 5 %.
        let windy = least_damped(&study_linearisation(le, 1.0, |_| {}).0);
        let aero = windy.re - still.re;
        assert!(
            (aero / rate_per_speed - 1.0).abs() < 0.05,
            "L_e {le}: {aero} vs {rate_per_speed} per m/s"
        );
        // The onset: bisection of Re λ(U) = 0.
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..14 {
            let u = 0.5 * (lo + hi);
            if least_damped(&study_linearisation(le, u, |_| {}).0).re > 0.0 {
                hi = u;
            } else {
                lo = u;
            }
        }
        let onset = 0.5 * (lo + hi);
        let den_hartog = 4.0 * m * zeta * omega / (rho * d * slope.abs());
        let with_span_zeta = 4.0 * m * 0.005 * omega / (rho * d * slope.abs());
        println!(
            "L_e {le}: f {f:.4} Hz, zeta {zeta:.5}, Re at 1 m/s {:.5}/s (aero {aero:.5}, \
             Den Hartog {rate_per_speed:.5}), onset {onset:.4} m/s, Den Hartog with this zeta \
             {den_hartog:.4}, with 0.005 {with_span_zeta:.3}",
            windy.re
        );
        assert!(
            (onset / den_hartog - 1.0).abs() < 0.05,
            "L_e {le}: onset {onset} vs {den_hartog}"
        );
        assert!(onset < 0.1 * with_span_zeta, "{onset} {with_span_zeta}");
    }
}

/// The growth the line study measured at 1 m/s (docs/studies.md) is the linearisation's:
/// released from 5 mm in every span's first in-plane sine (the study's release, scaled down to
/// stay linear), the middle span's mid-span in-plane motion grows at Re λ of the least-damped
/// eigenvalue, measured on its component at that eigenvalue's frequency (a Hann-windowed
/// Fourier amplitude over 10 periods, at 150 s and 500 s: the other modes the release starts
/// are left out, unlike in an envelope fit).
#[test]
fn at_one_metre_per_second_the_simulated_growth_is_the_eigenvalue_real_part() {
    let lambda = least_damped(&study_linearisation(0.0, 1.0, |_| {}).0);
    let mut m = study_section(0.0, 1.0, 0.005, |_| {});
    let (h, omega) = (0.05, lambda.im.abs());
    let window = 10.0 * std::f64::consts::TAU / omega;
    let amplitude = |samples: &[(f64, f64)], start: f64| {
        let (mut re, mut im) = (0.0, 0.0);
        for &(t, y) in samples
            .iter()
            .filter(|(t, _)| *t >= start && *t < start + window)
        {
            let w = 1.0 - (std::f64::consts::TAU * (t - start) / window).cos();
            re += w * y * (omega * t).cos();
            im += w * y * (omega * t).sin();
        }
        re.hypot(im)
    };
    let mut samples = Vec::new();
    let mut t = 0.0;
    while t < 500.0 + window {
        m.do_step(t, h).unwrap();
        t += h;
        samples.push((t, m.get_real(at("span2.in_plane_2")).unwrap()));
    }
    let mean = samples.iter().map(|s| s.1).sum::<f64>() / samples.len() as f64;
    samples.iter_mut().for_each(|s| s.1 -= mean);
    let growth = (amplitude(&samples, 500.0) / amplitude(&samples, 150.0)).ln() / 350.0;
    println!(
        "Re lambda {:.5}/s, simulated growth {growth:.5}/s",
        lambda.re
    );
    assert!(lambda.re > 0.005 && lambda.re < 0.0065, "{}", lambda.re);
    assert!(
        (growth / lambda.re - 1.0).abs() < 0.03,
        "{growth} vs {}",
        lambda.re
    );
}
