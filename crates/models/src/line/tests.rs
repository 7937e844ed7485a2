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
