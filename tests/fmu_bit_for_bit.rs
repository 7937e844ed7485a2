//! Every packaged FMU computes what it computed before the layout change of issue 18: the five
//! FMI 2.0 archives in out/, driven through their C API by the rust-fmi importer as a third-party
//! master would (by variable name, so the probe does not depend on the library's Rust API), in
//! co-simulation (every Real variable after initialisation and every output after each step) and
//! in Model Exchange (states, derivatives at a moved point, and the directional derivative of
//! every output and derivative along every state and Real input). Compared bit for bit, model by
//! model, with `tests/data/fmu_bits/<Model>.txt`, which this same probe wrote on the FMUs of main
//! at 66078f7 (a change that means to change a model's results rewrites that model's file and
//! says why):
//!
//! ```text
//! git worktree add /tmp/ref 66078f7 && cp tests/fmu_bit_for_bit.rs /tmp/ref/tests/ &&
//!   cp tests/common/bits.rs /tmp/ref/tests/common/
//! cd /tmp/ref && make fmu PLATFORMS=linux64 &&
//!   WRITE_BITS=$PWD cargo test --release --test fmu_bit_for_bit
//! ```
//!
//! CableSpan.txt was rewritten by issue 19's speed work (the Gauss-point count held at the old
//! 4 n_max + 8 by `n_gauss`): its co-simulation numbers are within 1e-12 relative of the record
//! before; in the Model Exchange directional derivatives, entries that are rounding noise of the
//! Galerkin matrices' quadrature (e.g. 3.5e-13 beside 1605, 1e-32 beside 0.3) changed or became
//! exact zeros, which shifts the sparse record after them.
//! Rewritten again for the stretch parabola's generalised force in CableSpan's chord-wise end
//! forces (docs/span.md, "End forces": F_X changed by at most 6.8e-4 relative and depends on more
//! knowns, so its directional derivatives have more entries), and SupportTower.txt for its new
//! `E_mech` output (issue 20's coupling study): its co-simulation numbers before the new output are
//! unchanged, and the sparse Model Exchange record's indices shift past it.

#[path = "common/bits.rs"]
mod bits;

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common, ModelExchange};
use fmi::schema::fmi2::{Causality, ScalarVariableElement};
use fmi::traits::FmiImport;
use fmi::EventFlags;

/// A value given to a variable by name before initialisation.
#[derive(Clone, Copy)]
enum Value {
    Real(f64),
    Int(i32),
    Bool(bool),
    Text(&'static str),
}
use Value::{Bool, Int, Real, Text};

/// One run: the values set, the communication step and the number of steps.
struct Case {
    values: Vec<(&'static str, Value)>,
    step: f64,
    steps: usize,
}

fn case(values: Vec<(&'static str, Value)>, step: f64, steps: usize) -> Case {
    Case {
        values,
        step,
        steps,
    }
}

fn archive(id: &str) -> Fmi2Import {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("out")
        .join(format!("{id}.fmu"));
    assert!(
        path.exists(),
        "{} not found: build it with `make fmu`",
        path.display()
    );
    fmi::import::from_path::<Fmi2Import>(&path).expect("import FMU")
}

/// Variables added after the record whose values are no result: max_step_time, the wall-clock
/// budget of a step (issue 23); CableSpan's station wind speeds U_w_i, unused at the default
/// wind_stations = 0 (issue 20).
const NOT_RECORDED: [&str; 6] = ["max_step_time", "U_w_1", "U_w_2", "U_w_3", "U_w_4", "U_w_5"];

/// (name, value reference, causality) of every Real variable, in value-reference order.
fn reals(imp: &Fmi2Import) -> Vec<(String, u32, Causality)> {
    let mut v: Vec<_> = imp
        .model_description()
        .model_variables
        .variables
        .iter()
        .filter(|v| matches!(v.elem, ScalarVariableElement::Real(_)))
        .filter(|v| !NOT_RECORDED.contains(&v.name.as_str()))
        .map(|v| (v.name.clone(), v.value_reference, v.causality.clone()))
        .collect();
    v.sort_by_key(|(_, vr, _)| *vr);
    v
}

fn vr_of(imp: &Fmi2Import, name: &str) -> u32 {
    imp.model_description()
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name}"))
        .value_reference
}

fn set_values(imp: &Fmi2Import, inst: &mut impl Common, values: &[(&str, Value)]) {
    for &(name, value) in values {
        let r = [vr_of(imp, name)];
        match value {
            Real(x) => inst.set_real(&r, &[x]).map(|_| ()),
            Int(i) => inst.set_integer(&r, &[i]).map(|_| ()),
            Bool(b) => inst.set_boolean(&r, &[b as i32]).map(|_| ()),
            Text(s) => {
                let s = std::ffi::CString::new(s).unwrap();
                inst.set_string(&r, &[s])
            }
        }
        .unwrap_or_else(|e| panic!("set {name}: {e:?}"));
    }
}

fn get_all(inst: &mut impl Common, vrs: &[u32]) -> Vec<f64> {
    let mut v = vec![0.0; vrs.len()];
    inst.get_real(vrs, &mut v).expect("get_real");
    v
}

/// Co-simulation: every Real after initialisation, every Real output after each step.
fn co_simulation(imp: &Fmi2Import, c: &Case, out: &mut Vec<f64>) {
    let vars = reals(imp);
    let all: Vec<u32> = vars.iter().map(|v| v.1).collect();
    let outputs: Vec<u32> = vars
        .iter()
        .filter(|v| v.2 == Causality::Output)
        .map(|v| v.1)
        .collect();
    let mut inst = imp
        .instantiate_cs("probe", false, true)
        .expect("instantiate");
    Common::setup_experiment(&mut inst, None, 0.0, None).unwrap();
    set_values(imp, &mut inst, &c.values);
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    out.extend(get_all(&mut inst, &all));
    for k in 0..c.steps {
        inst.do_step(k as f64 * c.step, c.step, true).unwrap();
        out.extend(get_all(&mut inst, &outputs));
    }
}

/// Model Exchange at the initial point and at a moved point: states, derivatives, outputs and
/// the directional derivatives along each state and Real input.
fn model_exchange(imp: &Fmi2Import, c: &Case, out: &mut Vec<f64>) {
    let vars = reals(imp);
    let n = imp.model_description().num_states();
    let unknowns: Vec<u32> = vars
        .iter()
        .filter(|v| v.2 == Causality::Output || v.0.starts_with("der("))
        .map(|v| v.1)
        .collect();
    let inputs: Vec<u32> = vars
        .iter()
        .filter(|v| v.2 == Causality::Input)
        .map(|v| v.1)
        .collect();
    // The states in the order of their der(·) variables (the order of ModelStructure/Derivatives);
    // a derivative's `derivative` attribute is the 1-based index of its state in ModelVariables.
    let variables = &imp.model_description().model_variables.variables;
    let states: Vec<u32> = variables
        .iter()
        .filter_map(|v| match &v.elem {
            ScalarVariableElement::Real(r) => r.derivative,
            _ => None,
        })
        .map(|index| variables[index as usize - 1].value_reference)
        .collect();
    assert_eq!(states.len(), n);
    let mut inst = imp
        .instantiate_me("probe", false, true)
        .expect("instantiate_me");
    Common::setup_experiment(&mut inst, None, 0.0, None).unwrap();
    set_values(imp, &mut inst, &c.values);
    Common::enter_initialization_mode(&mut inst).unwrap();
    Common::exit_initialization_mode(&mut inst).unwrap();
    let mut flags = EventFlags::default();
    inst.new_discrete_states(&mut flags).unwrap();
    inst.enter_continuous_time_mode().unwrap();
    let mut x = vec![0.0; n];
    let mut nominal = vec![0.0; n];
    inst.get_continuous_states(&mut x).unwrap();
    inst.get_nominals_of_continuous_states(&mut nominal)
        .unwrap();
    out.extend(&x);
    out.extend(&nominal);
    for moved in [false, true] {
        if moved {
            let x1: Vec<f64> = (0..n)
                .map(|i| x[i] + 1e-2 * (i as f64 + 1.0) * nominal[i])
                .collect();
            inst.set_time(0.5).unwrap();
            inst.set_continuous_states(&x1).unwrap();
        }
        let mut dx = vec![0.0; n];
        inst.get_derivatives(&mut dx).unwrap();
        out.extend(&dx);
        out.extend(get_all(&mut inst, &unknowns));
        for &known in states.iter().chain(&inputs) {
            // rust-fmi 0.8 asserts as many knowns as unknowns: the known repeated, seeded once
            // (repeated knowns add up, FMI 2.0 §3.2.1 sums the seeds' contributions).
            let m = unknowns.len();
            let (knowns, mut seed) = (vec![known; m], vec![0.0; m]);
            seed[0] = 1.0;
            let mut d = vec![0.0; m];
            inst.get_directional_derivative(&unknowns, &knowns, &seed, &mut d)
                .unwrap_or_else(|e| panic!("directional derivative along {known}: {e:?}"));
            // Sparse: the number of non-zero entries, then each one's index and value.
            let nonzero: Vec<(usize, f64)> = d
                .into_iter()
                .enumerate()
                .filter(|(_, v)| *v != 0.0)
                .collect();
            out.push(nonzero.len() as f64);
            for (i, v) in nonzero {
                out.extend([i as f64, v]);
            }
        }
    }
    Common::terminate(&mut inst).unwrap();
}

/// The probe's numbers, model by model.
fn probe() -> Vec<(&'static str, Vec<f64>)> {
    let deg = f64::to_radians;
    #[rustfmt::skip]
    let models: Vec<(&str, Vec<Case>)> = vec![
        ("IcedSection", vec![
            case(vec![("y0", Real(0.01))], 0.05, 20),
            case(vec![("U", Real(15.0)), ("psi", Real(0.733)), ("y0", Real(0.01)), ("L_e", Real(0.004)),
                      ("gamma0", Real(0.7)), ("R_delta", Real(0.02)), ("delta", Real(0.3)),
                      ("vy_s", Real(0.01)), ("x_s", Real(0.002))], 0.02, 50),
            case(vec![("U", Real(12.0)), ("psi", Real(0.6)), ("lock_theta", Bool(true)), ("y0", Real(0.02))], 0.05, 20),
            case(vec![("U", Real(12.0)), ("psi", Real(0.6)), ("omega0", Real(2.0)),
                      ("geometry_file", Text("crescent_illustrative.toml"))], 0.05, 20),
            case(vec![("U", Real(11.0)), ("phi", Real(deg(60.0))), ("load_formulation", Int(1)), ("y0", Real(0.01))], 0.05, 20),
        ]),
        // Mode counts as the record's FMUs had them by default (1 per family, before issue 19),
        // and their Gauss-point count 4 n_max + 8 (n_gauss = 0 is 2 n_max + 12 since).
        ("CableSpan", vec![
            case(vec![("theta_ref", Real(0.0)), ("q_in1_0", Real(0.2)), ("psi", Real(0.6)), ("vZ_B", Real(0.01)), ("X_A", Real(0.002)),
                      ("vX_A", Real(-0.003)), ("n_in", Int(2)), ("n_out", Int(1)), ("n_twist", Int(1)), ("n_gauss", Int(16))], 0.04, 25),
            case(vec![("U", Real(12.0)), ("theta_ref", Real(-0.66)), ("L_e", Real(0.004)), ("q_in1_0", Real(0.05)),
                      ("chord_angle", Real(0.1)), ("alpha_profile", Real(0.16)), ("vY_B", Real(0.02)),
                      ("n_in", Int(3)), ("n_out", Int(2)), ("n_twist", Int(2)), ("n_gauss", Int(20))], 0.02, 30),
            case(vec![("U", Real(12.0)), ("theta_ref", Real(-0.66)), ("q_out1_0", Real(0.03)), ("Z_B", Real(0.01)),
                      ("vY_A", Real(0.01)), ("n_in", Int(2)), ("n_out", Int(1)), ("n_twist", Int(3)),
                      ("twist_quasi_static", Bool(true)), ("n_gauss", Int(20))], 0.05, 20),
            case(vec![("theta_ref", Real(0.0)), ("sag", Real(5.0)), ("U", Real(8.0)), ("zeta_in", Real(0.3)), ("n_in", Int(3)), ("n_out", Int(1)),
                      ("n_twist", Int(1)), ("n_gauss", Int(20))], 0.05, 20),
        ]),
        ("SupportTower", vec![
            case(vec![("R_x", Real(10.0)), ("R_y", Real(-4.0)), ("F_z", Real(-800.0)), ("x0", Real(0.01)),
                      ("zeta_z", Real(0.07)), ("vz0", Real(0.02))], 0.01, 50),
            case(vec![("F_x", Real(500.0)), ("F_y", Real(-200.0)), ("M", Real(2000.0)), ("f_z", Real(3.0))], 0.05, 20),
        ]),
        ("WindSource", vec![
            case(vec![], 0.5, 10),
            case(vec![("mode", Int(1)), ("U_start", Real(2.0)), ("U_end", Real(18.0)),
                      ("t_ramp_start", Real(1.0)), ("t_ramp_end", Real(4.0)), ("psi_mean", Real(0.3))], 0.25, 24),
            case(vec![("mode", Int(2)), ("steps", Text("0:5, 1:8, 2.5:12"))], 0.25, 16),
            case(vec![("mode", Int(3))], 0.5, 20),
            case(vec![("mode", Int(4)), ("U_mean", Real(12.0)), ("seed", Int(7)), ("period", Real(600.0))], 0.1, 50),
            case(vec![("mode", Int(4)), ("spectrum", Int(1)), ("f_max", Real(2.0))], 0.1, 50),
        ]),
        ("TetheredRotorcraft", vec![
            case(vec![("delta_theta0", Real(0.01)), ("theta_start", Real(0.02))], 0.05, 40),
            case(vec![("standard_atmosphere", Bool(true)), ("l_c", Real(300.0)), ("delta_zeta", Real(0.02)),
                      ("x_zeta", Real(0.01)), ("m_zeta", Real(-0.02)), ("omega_alpha_start", Real(0.01))], 0.05, 40),
            case(vec![("h_p", Real(0.06)), ("Gamma", Real(1.5)), ("alpha_c_start", Real(0.01))], 0.1, 20),
        ]),
    ];
    models
        .into_iter()
        .map(|(id, cases)| {
            let imp = archive(id);
            let mut out = Vec::new();
            for c in &cases {
                co_simulation(&imp, c, &mut out);
                model_exchange(&imp, c, &mut out);
            }
            (id, out)
        })
        .collect()
}

#[test]
fn every_fmu_computes_as_recorded() {
    for (id, numbers) in probe() {
        bits::assert_as_recorded(
            &numbers,
            &format!("fmu_bits/{id}.txt"),
            "the layout change (issue 18)",
        );
    }
}
