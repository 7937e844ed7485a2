//! FMI 2.0 Model Exchange and exact directional derivatives through the C API, driven in-process
//! as a master calls them: the call sequence and its state machine, states and derivatives
//! against the closed form, and fmi2GetDirectionalDerivative against central differences of the
//! same instance for any subset of unknowns and knowns in any order.

mod common;

use std::f64::consts::TAU;

use common::glue::{Glue, ERROR, OK};
use icedsection::fmi2::api::StateVector;
use icedsection::fmi2::model::Start;
use icedsection::fmi2::Model;
use icedsection::physics::{
    state_derivative_with_support, AeroTable, LoadFormulation, SectionParams, Support, Wind,
};
use icedsection::rotorcraft::variables::vr as rc;
use icedsection::rotorcraft::RotorcraftModel;
use icedsection::section::variables::vr as sec;
use icedsection::section::SectionModel;
use icedsection::stability::{Criterion, LinearModel, OperatingPoint};
use icedsection::tower::variables::vr;
use icedsection::tower::TowerModel;
use icedsection::wind::variables::vr as wind_vr;
use icedsection::wind::WindModel;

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
fn tower_in_continuous_time_mode() -> Glue<TowerModel> {
    let g = Glue::<TowerModel>::model_exchange();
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
/// known `k` (a state in `states`, else a Real input).
fn central_difference<M: Model>(
    g: &Glue<M>,
    (states, unknowns): (&[u32], &[u32]),
    x: &[f64],
    k: u32,
    eps: f64,
) -> Vec<f64> {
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
        .map(|(p, m)| (p - m) / (2.0 * eps))
        .collect()
}

/// Every column ∂(unknowns)/∂k for the knowns (states, then inputs) by fmi2GetDirectionalDerivative,
/// checked against central differences to 1e-6 of the column's largest entry.
fn checked_columns<M: Model>(
    g: &Glue<M>,
    (states, inputs, unknowns): (&[u32], &[u32], &[u32]),
    x: &[f64],
    eps: f64,
) -> Vec<(u32, Vec<f64>)> {
    let mut columns = Vec::new();
    for &k in states.iter().chain(inputs) {
        let (s, exact) = g.directional(unknowns, &[k], &[1.0]);
        assert_eq!(s, OK);
        let fd = central_difference(g, (states, unknowns), x, k, eps);
        let scale = fd.iter().fold(f64::MIN_POSITIVE, |m, v| m.max(v.abs()));
        for (i, (e, f)) in exact.iter().zip(&fd).enumerate() {
            assert!(
                (e - f).abs() <= 1e-6 * scale,
                "∂{}/∂{k}: exact {e}, central difference {f}",
                unknowns[i]
            );
        }
        columns.push((k, exact));
    }
    columns
}

/// Every nonzero ∂unknown/∂known of `columns` is declared: the known is in the unknown's
/// ModelStructure dependencies (design §5.5, test 3: a missing dependency is a wrong sparsity
/// pattern a master would trust).
fn assert_dependencies_cover<M: Model>(columns: &[(u32, Vec<f64>)], unknowns: &[u32]) {
    let info = M::info();
    for (known, column) in columns {
        for (u, value) in unknowns.iter().zip(column) {
            assert!(value.is_finite(), "∂{u}/∂{known} = {value}");
            let v = info.variables.iter().find(|v| v.vr == *u).unwrap();
            let k = icedsection::fmi2::model::variable_name(info.variables, *known);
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
    let columns = checked_columns(&g, (&STATES, &INPUTS, &unknowns), &x, 1e-4);
    assert_dependencies_cover::<TowerModel>(&columns, &unknowns);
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
    let g = Glue::<TowerModel>::new();
    assert_eq!(g.set_real(vr::X0, 0.02), OK);
    assert_eq!(g.initialise(0.0), OK);
    assert_eq!(g.step(0.0, 0.1), OK);
    let w = TAU * 2.0;
    let (s, d) = g.directional(&[vr::DER_VX, vr::X], &[vr::X], &[1.0]);
    assert_eq!(s, OK);
    assert!((d[0] + w * w).abs() < 1e-12 && d[1] == 1.0, "{d:?}");
    // Model Exchange functions are refused in a co-simulation instance.
    assert_eq!(g.event_mode(), ERROR);
    assert!(g.take_log().contains("a Model Exchange function"));
}

#[test]
fn wind_model_exchange_has_no_states_and_follows_the_time() {
    let me = Glue::<WindModel>::model_exchange();
    let cs = Glue::<WindModel>::new();
    for g in [&me, &cs] {
        assert_eq!(g.set_string(wind_vr::MODE, "ramp"), OK);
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
fn rotorcraft_jacobian_is_the_stability_state_matrix() {
    let g = Glue::<RotorcraftModel>::model_exchange();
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
    let columns = checked_columns(&g, (&states, &inputs, &unknowns), &x, 1e-5);
    assert_dependencies_cover::<RotorcraftModel>(&columns, &unknowns);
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
    let info = SectionModel::info();
    info.variables
        .iter()
        .filter(|v| {
            v.derivative_of.is_some()
                || (v.causality == icedsection::fmi2::model::Causality::Output
                    && v.ty == icedsection::fmi2::model::VarType::Real)
        })
        .map(|v| v.vr)
        .collect()
}

/// A Model Exchange section (eccentric, reference point off the centre) in continuous-time mode,
/// with `setup` applied before initialisation, then at state `x` and a moving support.
fn section_in_continuous_time_mode(
    setup: impl Fn(&Glue<SectionModel>),
    x: &[f64; 6],
) -> Glue<SectionModel> {
    let g = Glue::<SectionModel>::model_exchange();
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
    type Setup = Box<dyn Fn(&Glue<SectionModel>)>;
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
                    let v = SectionModel::info().variables.iter().find(|v| v.vr == r);
                    let Some(Start::Real(start)) = v.map(|v| v.start) else {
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
        let columns = checked_columns(
            &g,
            (&SECTION_STATES, &SECTION_INPUTS, &unknowns),
            &SECTION_X,
            1e-6,
        );
        assert_dependencies_cover::<SectionModel>(&columns, &unknowns);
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
