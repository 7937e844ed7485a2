//! The FMI 2.0 glue driven through its C entry points, in-process, for the defects of issue 13
//! (status functions, master tolerance, time resolution, huge values, serialized states that
//! bypass the setters' rules). Each test failed on the code before that issue.

mod common;

use common::glue::{settable_reals, Glue, DISCARD, ERROR, OK, WARNING};
use icedsection::fmi::bytes::{seal, unseal};
use icedsection::fmi::{Causality, CoSim, Continuous, Start, VarType, Variables};
use icedsection::models::line::Line;
use icedsection::models::rotorcraft::TetheredRotorcraft;
use icedsection::models::section::variables::vr;
use icedsection::models::span::Span;
use icedsection::models::suspension::Suspension;
use icedsection::models::tower::Tower;
use icedsection::models::wind::WindSource;
use icedsection::models::windfield::WindField;
use icedsection_fmi2::sys::{fmi2StatusKind_fmi2LastSuccessfulTime, fmi2StatusKind_fmi2Terminated};

type SectionModel = icedsection::models::section::Section;
type Section = Glue<SectionModel>;

/// Defect 6: every fmi2Get*Status function is refused (fmi2Error) before initialisation, as the
/// Real and Boolean variants were; after it, the defined ones answer.
#[test]
fn status_functions_go_through_the_state_machine() {
    let g = Section::new();
    let kind = fmi2StatusKind_fmi2LastSuccessfulTime as i32;
    assert_eq!(g.statuses(kind), [ERROR; 5], "instantiated");
    g.setup(None, 0.0);
    g.enter();
    assert_eq!(g.statuses(kind), [ERROR; 5], "initialization mode");
    assert_eq!(g.exit(), OK);
    assert_eq!(g.statuses(kind), [DISCARD, OK, DISCARD, DISCARD, DISCARD]);
    let terminated = fmi2StatusKind_fmi2Terminated as i32;
    assert_eq!(g.statuses(terminated)[3], OK);
}

/// FMI 2.0.5 §4.2.4: fmi2GetFMUstate is allowed in the error state (condition 7, "values usable
/// for debugging only"): a state taken there restores the error state; one taken before it (FMI
/// 2.0.5 §2.1.3: "called before in non-erroneous state") restarts the simulation.
#[test]
fn fmu_state_is_taken_in_the_error_state_and_a_good_one_restarts() {
    let g = Section::new();
    assert_eq!(g.initialise(0.0), OK);
    let (s, good) = g.get_state();
    assert_eq!(s, OK);
    assert_eq!(g.step(5.0, 0.01), ERROR, "wrong communication point");
    let (s, erroneous) = g.get_state();
    assert_eq!(s, OK, "{}", g.take_log());
    assert_eq!(g.set_state(good), OK);
    assert_eq!(g.step(0.0, 0.01), OK);
    assert_eq!(g.set_state(erroneous), OK);
    assert_eq!(g.step(0.01, 0.01), ERROR, "back in the error state");
    assert!(g
        .take_log()
        .contains("illegal call sequence in state Error"));
    g.free_state(good);
    g.free_state(erroneous);
}

/// Defect 9: the master's tolerance obeys the rule of the parameter rel_tol.
#[test]
fn master_tolerance_has_the_range_of_rel_tol() {
    for tol in [1e300, 1e-300, 0.5, f64::NAN] {
        let g = Section::new();
        assert_eq!(g.setup(Some(tol), 0.0), ERROR, "{tol}");
        assert!(g.take_log().contains("must be in [1e-14, 0.1]"));
    }
    let g = Section::new();
    assert_eq!(g.setup(Some(1e-6), 0.0), OK);
    assert_eq!(g.set_real(vr::REL_TOL, 1e300), ERROR);
}

/// Issue 21: a master's tolerance that replaces a different rel_tol is a warning naming both
/// values (fmi2Warning from fmi2ExitInitializationMode); the integration uses the master's. The
/// same tolerance, no tolerance or Model Exchange (rel_tol unused) are no warning.
#[test]
fn a_master_tolerance_overriding_rel_tol_is_a_warning_naming_both() {
    let g = Section::new();
    assert_eq!(g.set_real(vr::REL_TOL, 1e-9), OK);
    assert_eq!(g.setup(Some(1e-4), 0.0), OK);
    assert_eq!(g.enter(), OK);
    assert_eq!(g.exit(), WARNING);
    let log = g.take_log();
    assert!(
        log.contains("rel_tol = 1e-9") && log.contains("tolerance 1e-4"),
        "{log}"
    );
    assert_eq!(g.instance_model().clock().rtol(), 1e-4);
    assert_eq!(
        g.step(0.0, 0.01),
        OK,
        "a warning leaves the instance usable"
    );

    for (rel_tol, tolerance) in [(1e-6, Some(1e-6)), (1e-9, None)] {
        let g = Section::new();
        assert_eq!(g.set_real(vr::REL_TOL, rel_tol), OK);
        assert_eq!(g.setup(tolerance, 0.0).max(g.enter()).max(g.exit()), OK);
        assert!(!g.take_log().contains("rel_tol"));
    }
    let g = Section::model_exchange();
    assert_eq!(g.set_real(vr::REL_TOL, 1e-9), OK);
    assert_eq!(g.setup(Some(1e-4), 0.0).max(g.enter()).max(g.exit()), OK);
}

/// Defect 8: a step below the time resolution (t + h == t at t = 1e15; h = 4.9e-324) is refused
/// with fmi2Error and a message; the instance stays usable.
#[test]
fn steps_below_the_time_resolution_are_refused_and_the_instance_stays_usable() {
    let g = Section::new();
    assert_eq!(g.initialise(0.0), OK);
    assert_eq!(g.step(0.0, 4.9e-324), ERROR);
    assert!(g.take_log().contains("below the time resolution"));
    assert_eq!(g.step(0.0, 0.01), OK);
    let g = Section::new();
    g.set_real(vr::U, 0.0);
    assert_eq!(g.initialise(1e15), OK);
    assert_eq!(g.step(1e15, 0.01), ERROR);
    assert!(g.take_log().contains("below the time resolution"));
    // Still usable: not in the Error state.
    assert_eq!(g.get_real(vr::X).0, OK);
    assert_eq!(g.set_real(vr::PSI, 0.1), OK);
}

/// Defect 5: huge finite values never end in fmi2OK with outputs that are not finite. While
/// stepping the setter refuses them naming the variable; before, initialisation fails naming
/// the outputs.
#[test]
fn huge_values_never_come_with_ok_and_non_finite_outputs() {
    let g = Section::new();
    assert_eq!(g.initialise(0.0), OK);
    assert_eq!(g.set_real(vr::U, 1e300), ERROR);
    assert!(g.take_log().contains("U = 1e300"), "names the variable");
    for (r, v) in [
        (vr::DIAMETER, 1e300),
        (vr::U, 1e300),
        (vr::VX0, 1e300),
        (vr::F_X, 1e300),
    ] {
        let g = Section::new();
        g.set_real(r, v);
        g.setup(None, 0.0);
        g.enter();
        let status = g.exit();
        let log = g.take_log();
        // Refused, naming the value that alone makes the outputs non-finite.
        let name = SectionModel::table().name(r);
        assert_eq!(status, ERROR, "vr {r}");
        assert!(
            log.contains(&format!("{name} = 1e300 out of range")),
            "{log}"
        );
        let outputs_finite = (vr::X..=vr::R_THETA).all(|o| g.get_real(o).1.is_finite());
        assert!(
            status != OK || outputs_finite,
            "vr {r} = {v}: OK with non-finite outputs"
        );
        if status == OK {
            // Whatever it is, the first step does not come back OK with non-finite outputs.
            let s = g.step(0.0, 0.01);
            let finite = (vr::X..=vr::R_THETA).all(|o| g.get_real(o).1.is_finite());
            assert!(s != OK || finite, "vr {r}: step OK with non-finite outputs");
        }
    }
}

/// The serialized state of `g` with the unique 8 bytes of `old` replaced by `new`, resealed.
fn patched(g: &Section, state: *mut std::ffi::c_void, old: &[u8], new: &[u8]) -> Vec<u8> {
    let bytes = g.serialize(state);
    let mut body = unseal(&bytes).unwrap().to_vec();
    let at: Vec<usize> = (0..=body.len() - old.len())
        .filter(|&i| &body[i..i + old.len()] == old)
        .collect();
    assert_eq!(at.len(), 1, "pattern {old:?} not unique");
    body[at[0]..at[0] + old.len()].copy_from_slice(new);
    seal(body)
}

/// Defect 3: fmi2DeSerializeFMUstate refuses every field value its setter (or
/// fmi2SetupExperiment) refuses, naming the field; the instance stays usable. The old decoder
/// accepted all of these and fmi2SetFMUstate then ran with them.
#[test]
fn serialized_section_states_pass_the_setters_rules() {
    let g = Section::new();
    let marks = [
        (vr::U, 7.25),
        (vr::PSI, 0.3125),
        (vr::PHI, 1.4375),
        (vr::VY_S, 0.0390625),
        (vr::REL_TOL, 3.5e-7),
    ];
    for (r, v) in marks {
        assert_eq!(g.set_real(r, v), OK);
    }
    assert_eq!(g.set_integer(vr::MAX_STEPS, 54_321), OK);
    assert_eq!(g.setup(Some(2.5e-7), 0.171875), OK);
    g.enter();
    assert_eq!(g.exit(), WARNING, "the master's tolerance replaces rel_tol");
    assert_eq!(g.step(0.171875, 0.046875), OK);
    let (_, state) = g.get_state();
    let f = |v: f64| v.to_le_bytes().to_vec();
    let mut cases: Vec<(Vec<u8>, Vec<u8>, &str)> = vec![
        (f(7.25), f(-1.0), "U = -1"),
        (f(7.25), f(f64::NAN), "U = NaN"),
        (f(0.3125), f(f64::INFINITY), "psi = inf"),
        (f(1.4375), f(f64::NAN), "phi = NaN"),
        (f(0.0390625), f(f64::NAN), "vy_s = NaN"),
        (f(3.5e-7), f(-1.0), "rel_tol = -1"),
        (f(3.5e-7), f(1e300), "rel_tol = 1e300"),
        (f(3.5e-7), f(f64::NEG_INFINITY), "rel_tol = -inf"),
        (
            54_321u32.to_le_bytes().to_vec(),
            0u32.to_le_bytes().to_vec(),
            "max_steps = 0",
        ),
        (f(2.5e-7), f(f64::NAN), "tolerance = NaN"),
        (f(0.171875), f(f64::NAN), "start time = NaN"),
        (f(0.21875), f(f64::INFINITY), "time = inf"),
    ];
    // Last successful time and time both hold 0.21875: patch the one in the glue's header.
    let bytes = g.serialize(state);
    let body = unseal(&bytes).unwrap();
    let last = body.windows(8).position(|w| w == f(0.21875)).unwrap();
    let mut header_case = body.to_vec();
    header_case[last..last + 8].copy_from_slice(&f(f64::NAN));
    let header_case = seal(header_case);
    cases.retain(|c| c.2 != "time = inf");
    for (old, new, what) in &cases {
        let bad = patched(&g, state, old, new);
        let (s, _) = g.deserialize(&bad);
        let log = g.take_log();
        assert_eq!(s, ERROR, "{what} accepted");
        let name = what.split(" = ").next().unwrap();
        assert!(log.contains(name), "{what}: {log}");
    }
    assert_eq!(g.deserialize(&header_case).0, ERROR);
    assert!(g.take_log().contains("last successful time = NaN"));
    // A bit flip anywhere is refused (checksum); the instance is still usable.
    for bit in (0..bytes.len() * 8).step_by(97) {
        let mut b = bytes.clone();
        b[bit / 8] ^= 1 << (bit % 8);
        assert_eq!(g.deserialize(&b).0, ERROR, "flip of bit {bit} accepted");
    }
    let (s, good) = g.deserialize(&bytes);
    assert_eq!((s, g.set_state(good)), (OK, OK));
    assert_eq!(g.step(0.21875, 0.01), OK);
    g.free_state(good);
    g.free_state(state);
}

/// Defect 3 for every model: each Real parameter or input, given a distinctive valid value,
/// then set to NaN inside the serialized state, is refused by fmi2DeSerializeFMUstate.
fn every_real_field_is_checked<M: Continuous>() -> usize {
    let mut checked = 0;
    for v in settable_reals::<M>() {
        let g = Glue::<M>::new();
        let Start::Real(start) = v.start else {
            continue;
        };
        let mark = start + 0.000_123_456_789 * (1.0 + start.abs());
        if g.set_real(v.vr, mark) != OK || g.initialise(0.0) != OK {
            continue;
        }
        let (_, state) = g.get_state();
        let bytes = g.serialize(state);
        let mut body = unseal(&bytes).unwrap().to_vec();
        let pat = mark.to_le_bytes();
        let hits: Vec<usize> = (0..=body.len() - 8)
            .filter(|&i| body[i..i + 8] == pat)
            .collect();
        if hits.is_empty() {
            g.free_state(state);
            continue;
        }
        // (The wind source stores its parameters twice: as set and as prepared.)
        for i in hits {
            body[i..i + 8].copy_from_slice(&f64::NAN.to_le_bytes());
        }
        assert_eq!(
            g.deserialize(&seal(body)).0,
            ERROR,
            "{}: NaN accepted",
            v.name
        );
        checked += 1;
        g.free_state(state);
    }
    checked
}

#[test]
fn serialized_states_of_every_model_pass_the_setters_rules() {
    let counts = [
        ("section", every_real_field_is_checked::<SectionModel>()),
        ("span", every_real_field_is_checked::<Span>()),
        ("tower", every_real_field_is_checked::<Tower>()),
        ("suspension", every_real_field_is_checked::<Suspension>()),
        ("wind", every_real_field_is_checked::<WindSource>()),
        ("windfield", every_real_field_is_checked::<WindField>()),
        ("line", every_real_field_is_checked::<Line>()),
        (
            "rotorcraft",
            every_real_field_is_checked::<TetheredRotorcraft>(),
        ),
    ];
    for (model, n) in counts {
        eprintln!("{model}: {n} Real fields checked");
        assert!(n >= 3, "{model}: only {n} fields checked");
    }
}

/// Defect 5 for every model: each Real parameter and input at ±1e300 either is refused, or
/// initialisation fails naming it, or initialises with finite outputs and the first step does
/// not come back OK with non-finite ones. Returns how many values initialisation refused.
fn huge_values_are_never_ok_with_non_finite_outputs<M: Continuous>() -> usize {
    let mut refused = 0;
    for v in settable_reals::<M>() {
        for x in [1e300, -1e300] {
            let g = Glue::<M>::new();
            if g.set_real(v.vr, x) != OK {
                continue;
            }
            let status = g.initialise(0.0);
            let log = g.take_log();
            if status != OK {
                refused += 1;
                if log.contains("not finite") {
                    assert!(log.contains(&format!("{} = {x:e}", v.name)), "{log}");
                }
                continue;
            }
            let finite = |g: &Glue<M>| {
                M::table()
                    .variables()
                    .iter()
                    .filter(|o| o.causality == Causality::Output && o.ty == VarType::Real)
                    .all(|o| g.get_real(o.vr).1.is_finite())
            };
            assert!(finite(&g), "{} = {x}: OK with non-finite outputs", v.name);
            let s = g.step(0.0, 0.01);
            assert!(
                s != OK || finite(&g),
                "{} = {x}: step OK, non-finite",
                v.name
            );
        }
    }
    refused
}

#[test]
fn huge_values_in_every_model() {
    let refused = [
        huge_values_are_never_ok_with_non_finite_outputs::<SectionModel>(),
        huge_values_are_never_ok_with_non_finite_outputs::<Span>(),
        huge_values_are_never_ok_with_non_finite_outputs::<Tower>(),
        huge_values_are_never_ok_with_non_finite_outputs::<Suspension>(),
        huge_values_are_never_ok_with_non_finite_outputs::<WindSource>(),
        huge_values_are_never_ok_with_non_finite_outputs::<WindField>(),
        huge_values_are_never_ok_with_non_finite_outputs::<TetheredRotorcraft>(),
        huge_values_are_never_ok_with_non_finite_outputs::<Line>(),
    ];
    eprintln!("refused at initialisation: {refused:?}");
}

/// Every declared start value is the value a fresh instance has (FMI 2.0 §2.2.7: the start is
/// the initial value), for every model and every variable with a start.
fn starts_are_the_initial_values<M: Continuous>() -> usize {
    let m = CoSim::<M>::new(Some(
        std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu/resources"),
    ));
    let mut checked = 0;
    for v in M::table().variables() {
        let same = match &v.start {
            Start::Real(s) => m
                .get_real(v.vr)
                .map(|x| x == *s || (x.is_nan() && s.is_nan())),
            Start::Integer(s) => m.get_integer(v.vr).map(|x| x == *s),
            Start::Boolean(s) => m.get_boolean(v.vr).map(|x| x == *s),
            Start::String(s) => m.get_string(v.vr).map(|x| x == *s),
            Start::None => continue,
        };
        assert_eq!(
            same,
            Ok(true),
            "{}: {} declares start {:?}, a fresh instance differs",
            M::table().info.model_name,
            v.name,
            v.start
        );
        checked += 1;
    }
    checked
}

#[test]
fn declared_start_values_are_the_initial_values_of_every_model() {
    for (model, n) in [
        ("section", starts_are_the_initial_values::<SectionModel>()),
        ("span", starts_are_the_initial_values::<Span>()),
        ("tower", starts_are_the_initial_values::<Tower>()),
        ("suspension", starts_are_the_initial_values::<Suspension>()),
        ("wind", starts_are_the_initial_values::<WindSource>()),
        ("windfield", starts_are_the_initial_values::<WindField>()),
        (
            "rotorcraft",
            starts_are_the_initial_values::<TetheredRotorcraft>(),
        ),
    ] {
        assert!(n >= 5, "{model}: only {n} start values");
    }
}

/// Issue 20: fmi2SetRealInputDerivatives and fmi2GetRealOutputDerivatives through the C entry
/// points: a refused order is logged naming the variable and the order and leaves the instance
/// usable; an accepted derivative moves the input over the step; output derivatives of the
/// tower's states are their rates; order 2 and NULL arrays are refused.
#[test]
fn input_and_output_derivatives_through_the_c_api() {
    use icedsection::models::tower::variables::vr as tower;
    use icedsection_fmi2::api;
    let g = Glue::<Tower>::new();
    assert_eq!(g.initialise(0.0), OK);
    g.take_log();
    let set = |vr: u32, order: i32, v: f64| unsafe {
        api::set_real_input_derivatives::<Tower>(g.c, (&vr, 1), &order, &v) as i32
    };
    let get = |vr: u32, order: i32| {
        let mut v = f64::NAN;
        let s = unsafe { api::get_real_output_derivatives::<Tower>(g.c, (&vr, 1), &order, &mut v) };
        (s as i32, v)
    };
    assert_eq!(set(tower::FORCE_Z, 2, 1.0), ERROR);
    let log = g.take_log();
    assert!(log.contains("F_z") && log.contains("order 2"), "{log}");
    assert_eq!(
        set(tower::FORCE_Z, 1, 300.0),
        OK,
        "usable after the refusal"
    );
    assert_eq!(g.step(0.0, 0.1), OK);
    let (s, force) = g.get_real(tower::FORCE_Z);
    assert!(
        s == OK && (force - 30.0).abs() < 1e-12,
        "F_z = 0 + 300 N/s * 0.1 s: {force}"
    );
    let (s, dz) = get(tower::Z, 1);
    assert_eq!((s, dz), (OK, g.get_real(tower::VZ).1));
    assert!(dz > 0.0);
    assert_eq!(get(tower::Z, 2).0, ERROR);
    assert!(g.take_log().contains("order 2 of z"));
    let null = unsafe {
        api::get_real_output_derivatives::<Tower>(g.c, (&tower::Z, 1), &1, std::ptr::null_mut())
    };
    assert_eq!(null as i32, ERROR);
}
