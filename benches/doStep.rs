//! Cost of the section and span models' doStep and right-hand side (release build), reported as
//! microseconds per call, as a real-time factor and (span) as a ratio to the section's doStep in
//! the same run (the two timed in turn). Run: `cargo bench --bench doStep`.
//! Uses `std::time::Instant` with repeated runs and reports the median.

mod common;

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

use icedsection::fmi::{CoSim, Continuous};
use icedsection::models::section::variables::vr;
use icedsection::models::section::SectionModel;
use icedsection::models::span::variables::vr as span_vr;
use icedsection::models::span::SpanModel;
use icedsection::models::wind::variables::vr as wind_vr;
use icedsection::models::wind::WindModel;
use icedsection::physics::section::state_derivative;
use icedsection::physics::span::{EndMotion, SpanSystem};
use icedsection::physics::Wind;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn galloping_model(rel_tol: f64) -> SectionModel {
    let mut m = SectionModel::new(Some(common::resources()));
    m.set_real(vr::U, 15.0).unwrap();
    m.set_real(vr::PSI, 42f64.to_radians()).unwrap();
    m.set_real(vr::Y0, 0.01).unwrap();
    m.set_real(vr::L_E, 0.004).unwrap();
    m.set_real(vr::REL_TOL, rel_tol).unwrap();
    m.exit_initialization().unwrap();
    m
}

/// Wall time of stepping a fresh model to `sim_time` with communication step `h`.
fn run_steps<M: Continuous>(make: &impl Fn() -> CoSim<M>, h: f64, sim_time: f64) -> f64 {
    let steps = (sim_time / h) as usize;
    let mut m = make();
    let t0 = Instant::now();
    for k in 0..steps {
        let t = m.time();
        m.do_step(t, (k + 1) as f64 * h - t).unwrap();
    }
    black_box(m.time());
    t0.elapsed().as_secs_f64()
}

/// Median wall time of [`run_steps`] over 5 runs.
fn time_steps<M: Continuous>(make: impl Fn() -> CoSim<M>, h: f64, sim_time: f64) -> f64 {
    median((0..5).map(|_| run_steps(&make, h, sim_time)).collect())
}

/// Median wall times of two models' runs taken in turn, 9 of each: a ratio of the two is then
/// measured under the same load (the shared machine's load moves within seconds).
fn time_steps_in_turn<A: Continuous, B: Continuous>(
    make_a: impl Fn() -> CoSim<A>,
    make_b: impl Fn() -> CoSim<B>,
    h: f64,
    sim_time: f64,
) -> (f64, f64) {
    let (mut a, mut b) = (Vec::new(), Vec::new());
    for _ in 0..9 {
        a.push(run_steps(&make_a, h, sim_time));
        b.push(run_steps(&make_b, h, sim_time));
    }
    (median(a), median(b))
}

/// The span galloping in its first in-plane mode (illustrative table at alpha = 38 deg).
fn galloping_span(modes: [i32; 3]) -> SpanModel {
    let mut m = SpanModel::new(Some(common::resources()));
    m.set_real(span_vr::U, 15.0).unwrap();
    m.set_real(span_vr::THETA_REF, -38f64.to_radians()).unwrap();
    m.set_real(span_vr::L_E, 0.004).unwrap();
    m.set_real(span_vr::Q_IN1_0, 0.05).unwrap();
    for (r, n) in [span_vr::N_IN, span_vr::N_OUT, span_vr::N_TWIST]
        .into_iter()
        .zip(modes)
    {
        m.set_integer(r, n).unwrap();
    }
    m.exit_initialization().unwrap();
    m
}

fn main() {
    let (table, p, wind) = common::galloping_physics();
    let s = [0.01, 0.02, 0.05, 0.1, -0.05, 0.3];
    let rhs = common::median_ns(1_000_000, || {
        black_box(state_derivative(&p, &table, &wind, black_box(&s)));
    });
    println!("right-hand side (loads + 3x3 mass-matrix solve): {rhs:.1} ns/evaluation");

    let sim_time = 60.0;
    for (rel_tol, h) in [(1e-6, 0.01), (1e-6, 0.1), (1e-8, 0.01)] {
        let wall = time_steps(|| galloping_model(rel_tol), h, sim_time);
        let per_step = wall / (sim_time / h);
        println!(
            "doStep (3DOF galloping, rtol {rel_tol:e}, h = {h} s): {:.2} us/doStep, \
             {sim_time} s simulated in {:.2} ms, real-time factor {:.0}x",
            per_step * 1e6,
            wall * 1e3,
            sim_time / wall
        );
    }

    // The span, rtol 1e-6 and h = 10 ms like the first section case; its bare right-hand side
    // at the state reached after 1 s, and the doStep's cost in right-hand sides.
    for modes in [[1, 1, 0], [1, 1, 1], [5, 3, 1], [10, 10, 0], [10, 10, 10]] {
        let h = 0.01;
        // The section's doStep (rtol 1e-6, 10 ms) timed in turn with the span's.
        let (section_wall, wall) = time_steps_in_turn(
            || galloping_model(1e-6),
            || galloping_span(modes),
            h,
            sim_time,
        );
        let section_cost = section_wall / (sim_time / h);
        let per_step = wall / (sim_time / h);
        let mut m = galloping_span(modes);
        for k in 0..100 {
            m.do_step(k as f64 * h, h).unwrap();
        }
        let system = SpanSystem::new(*m.inner().params()).unwrap();
        let x = m.inner().states();
        let active: Vec<f64> = m.inner().active_states().iter().map(|&i| x[i]).collect();
        let span_wind = Wind { psi: 0.0, ..wind };
        let rhs = common::median_ns(2000, || {
            black_box(system.derivative(&table, &span_wind, &EndMotion::default(), &active));
        });
        println!(
            "span doStep ({}+{}+{} in-plane+out-of-plane+twist modes, rtol 1e-6, h = {h} s): \
             {:.1} us/doStep = {:.1}x the section's, real-time factor {:.0}x; right-hand side \
             {:.2} us (the doStep costs {:.1} of them)",
            modes[0],
            modes[1],
            modes[2],
            per_step * 1e6,
            per_step / section_cost,
            sim_time / wall,
            rhs * 1e-3,
            per_step * 1e9 / rhs
        );
    }

    // Wind source in turbulence mode with its defaults (18 000 spectral components).
    let steps = 20_000;
    let runs: Vec<f64> = (0..5)
        .map(|_| {
            let mut w = WindModel::new(Some(
                PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu/resources"),
            ));
            w.set_integer(
                wind_vr::MODE,
                icedsection::models::wind::Mode::Turbulence as i32,
            )
            .unwrap();
            w.exit_initialization().unwrap();
            let t0 = Instant::now();
            for k in 0..steps {
                w.do_step(k as f64 * 0.01, 0.01).unwrap();
                black_box(w.get_real(wind_vr::U).unwrap());
            }
            t0.elapsed().as_secs_f64()
        })
        .collect();
    println!(
        "WindSource doStep (Kaimal turbulence, 18 000 components): {:.2} us/doStep",
        median(runs) / steps as f64 * 1e6
    );
}
