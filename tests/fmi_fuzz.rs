//! Bounded fuzz run of every model's FMI 2.0 C API, in-process (issue 13): random call sequences
//! with random, often invalid, arguments and corrupted serialized states. Asserts no panic (even
//! a caught one), every status as the FMI 2.0.5 co-simulation state table (§4.2.4) requires —
//! an illegal call is fmi2Error and changes nothing — and finite outputs whenever fmi2OK.
//! `FUZZ_CALLS` (default 30000) sets the calls per model and seed, `FUZZ_SEED` the first of the
//! three seeds (default 1).

mod common;

use std::sync::atomic::{AtomicUsize, Ordering};

use common::glue::{Glue, DISCARD, ERROR, OK};
use icedsection::fmi::bytes::{seal, unseal};
use icedsection::fmi::instance::MachineState::{self, *};
use icedsection::fmi::state_table::Allowed;
use icedsection::fmi::{Causality, Continuous, Start, VarType, VariableSpec as Variable};
use icedsection::models::line::Line;
use icedsection::models::rotorcraft::TetheredRotorcraft;
use icedsection::models::section::Section;
use icedsection::models::span::Span;
use icedsection::models::suspension::Suspension;
use icedsection::models::tower::Tower;
use icedsection::models::wind::WindSource;
use icedsection::models::windfield::WindField;
use icedsection_fmi2::state_tables::CO_SIMULATION;
use icedsection_fmi2::sys::fmi2StatusKind_fmi2LastSuccessfulTime;

static PANICS: AtomicUsize = AtomicUsize::new(0);

/// xorshift64* (Vigna 2016): a small reproducible generator.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len())]
    }
}

/// Whether the FMI 2.0.5 co-simulation table (the one encoding the FMU checks its calls
/// against, `icedsection_fmi2::state_tables`) allows the fuzzer's `call` in state `s` at all (a
/// setter's cell may still refuse a variable: that is an illegal call too, Error and unchanged).
fn allowed(call: &str, s: MachineState) -> bool {
    let f = match call {
        "setup" => "fmi2SetupExperiment",
        "enter" => "fmi2EnterInitializationMode",
        "exit" => "fmi2ExitInitializationMode",
        "terminate" => "fmi2Terminate",
        "get" => "fmi2GetReal",
        "set" => "fmi2SetReal",
        "step" => "fmi2DoStep",
        "status" => "fmi2GetRealStatus",
        "get_state" => "fmi2GetFMUstate",
        "reset" => "fmi2Reset",
        "deserialize" => "fmi2DeSerializeFMUstate",
        other => panic!("no FMI function for the fuzzer's call {other}"),
    };
    let row = CO_SIMULATION.row(f).expect("a co-simulation function");
    row.cell(s) != Allowed::No
}

fn real_value(rng: &mut Rng, v: &Variable) -> f64 {
    let start = if let Start::Real(x) = v.start { x } else { 0.0 };
    let pool = [
        start,
        start,
        0.0,
        1.0,
        -1.0,
        0.5,
        12.0,
        1e300,
        -1e300,
        f64::NAN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        1e-300,
        4.9e-324,
        start * 1.01 + 1e-3,
    ];
    rng.pick(&pool)
}

fn outputs_finite<M: Continuous>(g: &Glue<M>) -> Result<(), String> {
    for v in M::table()
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
    {
        if v.ty != VarType::Real {
            continue;
        }
        let (s, x) = g.get_real(v.vr);
        if s == OK && !x.is_finite() {
            return Err(format!("{} = {x} returned with fmi2OK", v.name));
        }
    }
    Ok(())
}

/// One random call on `g`; checks its status against the state table.
fn random_call<M: Continuous>(
    g: &Glue<M>,
    rng: &mut Rng,
    saved: &mut Vec<Vec<u8>>,
) -> Result<(), String> {
    let before = g.instance().state;
    let vars = M::table().variables();
    let t = g.instance().last_successful_time();
    let (call, status) = match rng.below(16) {
        0 => {
            let tol = rng.pick(&[None, Some(1e-6), Some(1e300), Some(1e-300), Some(f64::NAN)]);
            (
                "setup",
                g.setup(tol, rng.pick(&[0.0, 0.0, 1.5, -3.0, 1e15, f64::NAN])),
            )
        }
        1 => ("enter", g.enter()),
        2 | 3 => ("exit", g.exit()),
        4..=7 => {
            let h = rng.pick(&[0.01, 0.01, 0.02, 0.001, 0.1, 1e-300, 0.0, -0.01, f64::NAN]);
            let t = if rng.below(8) == 0 { t + 1.0 } else { t };
            ("step", g.step(t, h))
        }
        8 => ("terminate", g.terminate()),
        9 if rng.below(4) == 0 => ("reset", g.reset()),
        9..=11 => {
            let v = &vars[rng.below(vars.len())];
            if v.causality == Causality::Output {
                return outputs_finite(g).map_err(|e| format!("get in {before:?}: {e}"));
            }
            let s = match v.ty {
                VarType::Real => g.set_real(v.vr, real_value(rng, v)),
                VarType::Integer => {
                    g.set_integer(v.vr, rng.pick(&[0, 1, 2, -1, 3, 7, 10, 40, i32::MAX]))
                }
                VarType::Boolean => g.set_boolean(v.vr, rng.below(2) == 1),
                VarType::String => {
                    g.set_string(v.vr, rng.pick(&["", "/dev/zero", "/nonexistent.csv", "x"]))
                }
            };
            ("set", s)
        }
        12 => {
            let kind = fmi2StatusKind_fmi2LastSuccessfulTime as i32;
            let s = g.statuses(kind);
            if s.iter()
                .any(|&x| x != s[1] && allowed("status", before) == (x == ERROR))
            {
                return Err(format!("statuses {s:?} in {before:?}"));
            }
            ("status", s[1])
        }
        13 => {
            let (s, state) = g.get_state();
            if s == OK {
                saved.push(g.serialize(state));
                g.free_state(state);
            }
            ("get_state", s)
        }
        _ => {
            // A saved state, intact, with one byte changed, or resealed after the change.
            let Some(bytes) = saved.get(rng.below(saved.len().max(1))).cloned() else {
                return Ok(());
            };
            let mut b = bytes.clone();
            let mode = rng.below(3);
            if mode > 0 {
                let body_len = unseal(&bytes).unwrap().len();
                let i = rng.below(body_len);
                b[i] ^= 1 + rng.below(255) as u8;
                if mode == 2 {
                    b = seal(b[..body_len].to_vec());
                }
            }
            let (s, state) = g.deserialize(&b);
            if mode == 1 && s != ERROR {
                return Err("a state with a changed byte passed the checksum".into());
            }
            if mode == 0 && s != OK {
                return Err(format!("an intact state was refused: {}", g.take_log()));
            }
            if s == OK {
                let r = g.set_state(state);
                g.free_state(state);
                if r != OK {
                    return Err("fmi2SetFMUstate of a decoded state failed".into());
                }
                return outputs_finite(g).map_err(|e| format!("after a restored state: {e}"));
            }
            ("deserialize", s)
        }
    };
    let after = g.instance().state;
    if !(OK..=ERROR).contains(&status) {
        return Err(format!("{call}: status {status}"));
    }
    if !allowed(call, before) {
        if status != ERROR || after != before {
            return Err(format!(
                "{call} in {before:?}: status {status}, now {after:?}"
            ));
        }
        return Ok(());
    }
    let expected = match (call, status) {
        ("enter", OK) => Some(InitializationMode),
        ("exit", OK) | ("step", OK) => Some(StepComplete),
        ("step", DISCARD) => Some(StepFailed),
        ("terminate", OK) => Some(Terminated),
        ("reset", OK) => Some(Instantiated),
        _ => None,
    };
    if let Some(e) = expected {
        if after != e {
            return Err(format!(
                "{call} {status} in {before:?} led to {after:?}, not {e:?}"
            ));
        }
    }
    if status == OK && matches!(call, "exit" | "step") {
        outputs_finite(g).map_err(|e| format!("after {call}: {e}"))?;
    }
    Ok(())
}

fn fuzz<M: Continuous>(seed: u64) -> usize {
    let calls: usize = std::env::var("FUZZ_CALLS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(30_000);
    let mut rng = Rng(seed);
    let mut saved = Vec::new();
    let mut g = Glue::<M>::new();
    for k in 0..calls {
        if rng.below(200) == 0 {
            g = Glue::<M>::new();
        }
        if let Err(e) = random_call(&g, &mut rng, &mut saved) {
            panic!(
                "{} call {k} (seed {seed}): {e}",
                M::table().info.model_identifier
            );
        }
        g.take_log();
        if saved.len() > 8 {
            saved.remove(0);
        }
    }
    calls
}

#[test]
fn random_call_sequences_keep_the_state_machine_and_finite_outputs() {
    std::panic::set_hook(Box::new(|info| {
        PANICS.fetch_add(1, Ordering::SeqCst);
        eprintln!("panic: {info}");
    }));
    let start = std::time::Instant::now();
    let mut n = 0;
    let first: u64 = std::env::var("FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    for seed in first..first + 3 {
        n += fuzz::<Section>(seed);
        n += fuzz::<Span>(seed);
        n += fuzz::<Tower>(seed);
        n += fuzz::<Suspension>(seed);
        n += fuzz::<WindSource>(seed);
        n += fuzz::<WindField>(seed);
        n += fuzz::<TetheredRotorcraft>(seed);
        n += fuzz::<Line>(seed);
    }
    eprintln!(
        "{n} random FMI calls in {:.1} s",
        start.elapsed().as_secs_f64()
    );
    let _ = std::panic::take_hook();
    assert_eq!(PANICS.load(Ordering::SeqCst), 0, "panics, caught or not");
}
