//! The FMI 3.0 C API (Model Exchange and co-simulation), generic over the model: each function
//! converts its FMI 3.0 arguments and calls the FMI core's [`Instance`] under its own FMI 3.0
//! name, inside `catch_unwind` like every entry point. Features the models do not have (clocks,
//! Binary and the narrow numeric types, configuration mode, scheduled execution, output
//! derivatives) log and return fmi3Error, as FMI 3.0 §2.5 allows. [`crate::export_fmi3!`]
//! instantiates these with their `#[no_mangle]` names.

#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, CString};
use std::path::PathBuf;

use icedsection_fmi::abi::{self, c_str, slice, slice_mut, with_instance};
use icedsection_fmi::instance::{Interface, LogSink, MachineState, StateVector, Status};
use icedsection_fmi::{Continuous, Instance, ModelError, VarType};

use crate::state_table;
use crate::sys::*;

/// Value reference of the independent variable `time` (FMI 3.0 requires one; read with
/// fmi3GetFloat64, FMI 3.0 §2.4.7.4).
pub const TIME_VR: u32 = 1_000_000;

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// The FMI 3.0 logger: no instance name, the message is plain text (no format string).
fn sink(logger: fmi3LogMessageCallback, env: fmi3InstanceEnvironment) -> Option<LogSink> {
    let logger = logger?;
    Some(Box::new(
        move |status: Status, _name: &str, category: &str, msg: &str| {
            let text = |s: &str| CString::new(s.replace('\0', " ")).expect("NUL bytes removed");
            let (cat, msg) = (text(category), text(msg));
            // SAFETY: NUL-terminated strings that outlive the call, the master's callback.
            unsafe { logger(env, status.raw(), cat.as_ptr(), msg.as_ptr()) };
        },
    ))
}

/// The resource path of FMI 3.0 (an absolute directory path, with or without the trailing
/// separator the standard asks for; a `file:` URI is accepted too).
fn resource_dir(path: Option<&str>) -> Option<PathBuf> {
    let p = path.filter(|p| !p.is_empty())?;
    if p.starts_with("file:") {
        return icedsection_fmi::uri::file_uri_to_path(p);
    }
    Some(PathBuf::from(p))
}

/// `fmi3InstantiateModelExchange` / `fmi3InstantiateCoSimulation`.
/// `ids` = (instanceName, instantiationToken, resourcePath), `log` = (environment, callback).
pub unsafe fn instantiate<M: Continuous>(
    (name, token, resource_path): (fmi3String, fmi3String, fmi3String),
    logging_on: bool,
    (env, logger): (fmi3InstanceEnvironment, fmi3LogMessageCallback),
    interface: Interface,
    event_mode_used: bool,
) -> fmi3Instance {
    const F: &str = "fmi3Instantiate";
    abi::instantiate(|| {
        let info = M::table().info;
        let instance_name = unsafe { c_str(name) }.unwrap_or("");
        let resources = resource_dir(unsafe { c_str(resource_path) });
        let inst = Instance::<M>::new(
            instance_name,
            resources,
            sink(logger, env),
            logging_on,
            interface,
            &state_table::TABLE,
        );
        let refused = |msg: String| {
            inst.refuse(&msg);
            None
        };
        if instance_name.is_empty() {
            return refused(format!("{F}: instanceName is empty"));
        }
        if event_mode_used {
            return refused(
                "fmi3InstantiateCoSimulation: eventModeUsed = true, but the FMU has no event \
                 mode (hasEventMode = false)"
                    .into(),
            );
        }
        let given = unsafe { c_str(token) }.unwrap_or("");
        if given != info.guid {
            return refused(format!(
                "{F}: instantiationToken '{given}' does not match '{}'",
                info.guid
            ));
        }
        inst.log_call(&format!("{F}(instanceName = '{instance_name}')"));
        Some(inst)
    })
}

pub unsafe fn free_instance<M: Continuous>(c: fmi3Instance) {
    unsafe { abi::free_instance::<M>(c) }
}

/// Runs `body` on the instance and returns its status as an fmi3Status.
pub unsafe fn call<M: Continuous>(
    c: fmi3Instance,
    f: &str,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> fmi3Status {
    unsafe { with_instance::<M>(c, f, body) }.raw()
}

pub unsafe fn set_debug_logging<M: Continuous>(
    c: fmi3Instance,
    logging_on: bool,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    const F: &str = "fmi3SetDebugLogging";
    unsafe {
        call::<M>(c, F, |inst| {
            abi::set_debug_logging(inst, F, logging_on, (categories, n))
        })
    }
}

/// `fmi3EnterInitializationMode`: the experiment's setup and the entry into initialisation.
pub unsafe fn enter_initialization_mode<M: Continuous>(
    c: fmi3Instance,
    tolerance: Option<f64>,
    start: f64,
    stop: Option<f64>,
) -> fmi3Status {
    const F: &str = "fmi3EnterInitializationMode";
    unsafe {
        call::<M>(c, F, |inst| {
            if let Err(s) = inst.check(F) {
                return s;
            }
            match inst.setup_experiment(F, tolerance, start, stop) {
                Status::Ok => inst.enter_initialization_mode(F),
                s => s,
            }
        })
    }
}

pub unsafe fn exit_initialization_mode<M: Continuous>(c: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3ExitInitializationMode";
    unsafe { call::<M>(c, F, |inst| inst.exit_initialization_mode(F)) }
}

pub unsafe fn terminate<M: Continuous>(c: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3Terminate";
    unsafe { call::<M>(c, F, |inst| inst.terminate(F)) }
}

pub unsafe fn reset<M: Continuous>(c: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3Reset";
    unsafe { call::<M>(c, F, |inst| inst.reset(F)) }
}

/// A getter: `get` reads the values into the master's array. FMI 3.0 passes both counts; all
/// variables are scalars, so they must agree.
pub unsafe fn getter<M: Continuous, T>(
    c: fmi3Instance,
    f: &str,
    (vr, n, value, nv): (*const fmi3ValueReference, usize, *mut T, usize),
    get: impl FnOnce(&mut Instance<M>, &[u32], &mut [T]) -> Status,
) -> fmi3Status {
    unsafe {
        call::<M>(c, f, |inst| match n == nv {
            true => abi::read_into(inst, f, (vr, n, value), get),
            false => counts_differ(inst, f, n, nv),
        })
    }
}

/// A setter: `set` writes the master's values.
pub unsafe fn setter<M: Continuous, T>(
    c: fmi3Instance,
    f: &str,
    (vr, n, value, nv): (*const fmi3ValueReference, usize, *const T, usize),
    set: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> Status,
) -> fmi3Status {
    unsafe {
        call::<M>(c, f, |inst| match n == nv {
            true => abi::write_from(inst, f, (vr, n, value), set),
            false => counts_differ(inst, f, n, nv),
        })
    }
}

fn counts_differ<M: Continuous>(inst: &Instance<M>, f: &str, n: usize, nv: usize) -> Status {
    inst.refuse(&format!(
        "{f}: nValues = {nv} but nValueReferences = {n} (all variables are scalars)"
    ))
}

pub unsafe fn get_float64<M: Continuous>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *mut fmi3Float64,
    nv: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetFloat64";
    unsafe {
        getter::<M, _>(c, F, (vr, n, v, nv), |inst, vrs, out| {
            inst.get_real(F, vrs, out, Some(TIME_VR))
        })
    }
}

pub unsafe fn set_float64<M: Continuous>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *const fmi3Float64,
    nv: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetFloat64";
    unsafe {
        setter::<M, _>(c, F, (vr, n, v, nv), |inst, vrs, vals| {
            inst.set(F, VarType::Real, vrs, vals, |m, r, v| m.set_real(r, v))
        })
    }
}

pub unsafe fn get_int32<M: Continuous>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *mut fmi3Int32,
    nv: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetInt32";
    unsafe {
        getter::<M, _>(c, F, (vr, n, v, nv), |inst, vrs, out| {
            inst.get(F, vrs, out, |m, r| {
                check_enumeration::<M>(r, false)?;
                m.get_integer(r)
            })
        })
    }
}

pub unsafe fn set_int32<M: Continuous>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *const fmi3Int32,
    nv: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetInt32";
    unsafe {
        setter::<M, _>(c, F, (vr, n, v, nv), |inst, vrs, vals| {
            inst.set(F, VarType::Integer, vrs, vals, |m, r, v| {
                check_enumeration::<M>(r, false)?;
                m.set_integer(r, v)
            })
        })
    }
}

/// Ok when `vr` is an Enumeration exactly when `enumeration`: FMI 3.0 reads and writes the
/// Enumerations with the Int64 functions and the Integer variables with the Int32 ones.
fn check_enumeration<M: Continuous>(vr: u32, enumeration: bool) -> Result<(), ModelError> {
    let table = M::table();
    let is = table.find(vr).is_some_and(|v| v.enumeration.is_some());
    match (is, enumeration) {
        (true, false) => Err(ModelError(format!(
            "{} (value reference {vr}) is an Enumeration: use fmi3GetInt64 / fmi3SetInt64",
            table.name(vr)
        ))),
        (false, true) => Err(ModelError(format!(
            "no Enumeration variable with value reference {vr} (the Int64 variables are the \
             Enumerations)"
        ))),
        _ => Ok(()),
    }
}

pub unsafe fn get_int64<M: Continuous>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *mut fmi3Int64,
    nv: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetInt64";
    unsafe {
        getter::<M, _>(c, F, (vr, n, v, nv), |inst, vrs, out| {
            inst.get(F, vrs, out, |m, r| {
                check_enumeration::<M>(r, true)?;
                m.get_integer(r).map(i64::from)
            })
        })
    }
}

pub unsafe fn set_int64<M: Continuous>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *const fmi3Int64,
    nv: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetInt64";
    unsafe {
        setter::<M, _>(c, F, (vr, n, v, nv), |inst, vrs, vals| {
            inst.set(F, VarType::Integer, vrs, vals, |m, r, v| {
                check_enumeration::<M>(r, true)?;
                match i32::try_from(v) {
                    Ok(v) => m.set_integer(r, v),
                    // Beyond i32 is no item either.
                    Err(_) => Err(M::table().find(r).map_or_else(
                        || ModelError(format!("no variable {r}")),
                        |spec| {
                            let items = spec.enumeration.map(|e| e.choices()).unwrap_or_default();
                            ModelError(format!(
                                "{} = {v} is invalid: must be one of {items}",
                                spec.name
                            ))
                        },
                    )),
                }
            })
        })
    }
}

pub unsafe fn get_boolean<M: Continuous>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *mut fmi3Boolean,
    nv: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetBoolean";
    unsafe {
        getter::<M, _>(c, F, (vr, n, v, nv), |inst, vrs, out| {
            inst.get(F, vrs, out, |m, r| m.get_boolean(r))
        })
    }
}

pub unsafe fn set_boolean<M: Continuous>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *const fmi3Boolean,
    nv: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetBoolean";
    unsafe {
        setter::<M, _>(c, F, (vr, n, v, nv), |inst, vrs, vals| {
            inst.set(F, VarType::Boolean, vrs, vals, |m, r, b| {
                m.set_boolean(r, b)
            })
        })
    }
}

pub unsafe fn get_string<M: Continuous>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *mut fmi3String,
    nv: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetString";
    unsafe {
        getter::<M, _>(c, F, (vr, n, v, nv), |inst, vrs, out| {
            abi::get_strings(inst, F, vrs, out)
        })
    }
}

pub unsafe fn set_string<M: Continuous>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *const fmi3String,
    nv: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetString";
    unsafe {
        setter::<M, _>(c, F, (vr, n, v, nv), |inst, vrs, vals| {
            abi::set_strings(inst, F, vrs, vals)
        })
    }
}

/// Accessors of a type the models have no variables of: an empty request is fine, any value
/// reference is an error naming it.
pub unsafe fn no_variables_of_type<M: Continuous>(
    c: fmi3Instance,
    f: &str,
    vr: *const fmi3ValueReference,
    n: usize,
) -> fmi3Status {
    unsafe {
        call::<M>(c, f, |inst| match slice(vr, n) {
            _ if inst.check(f).is_err() => Status::Error,
            Some([]) => Status::Ok,
            Some(vrs) => inst.refuse(&format!(
                "{f}: the FMU has no variables of this type (value reference {})",
                vrs[0]
            )),
            None => inst.fail(&format!("{f}: valueReferences is NULL")),
        })
    }
}

pub unsafe fn get_output_derivatives<M: Continuous>(
    c: fmi3Instance,
    vrs: (*const fmi3ValueReference, usize),
    orders: *const fmi3Int32,
    values: (*mut fmi3Float64, usize),
) -> fmi3Status {
    const F: &str = "fmi3GetOutputDerivatives";
    unsafe {
        call::<M>(c, F, |inst| {
            abi::output_derivatives(inst, F, vrs, orders, values)
        })
    }
}

/// A function for a capability the FMU does not declare ([`abi::undeclared`]).
pub unsafe fn undeclared<M: Continuous>(c: fmi3Instance, f: &str) -> fmi3Status {
    unsafe { call::<M>(c, f, |inst| abi::undeclared(inst, f)) }
}

/// `fmi3EnterStepMode`: co-simulation's way out of its Event Mode, which these FMUs do not have
/// (hasEventMode is false), so the table refuses it in every state they can be in.
pub unsafe fn enter_step_mode<M: Continuous>(c: fmi3Instance) -> fmi3Status {
    const F: &str = "fmi3EnterStepMode";
    unsafe {
        call::<M>(c, F, |inst| match inst.check(F) {
            Ok(_) => inst.refuse(&format!("{F}: the FMU has no event mode in co-simulation")),
            Err(s) => s,
        })
    }
}

pub unsafe fn get_fmu_state<M: Continuous>(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
    const F: &str = "fmi3GetFMUState";
    unsafe { call::<M>(c, F, |inst| abi::get_fmu_state(inst, F, s)) }
}

pub unsafe fn set_fmu_state<M: Continuous>(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status {
    const F: &str = "fmi3SetFMUState";
    unsafe { call::<M>(c, F, |inst| abi::set_fmu_state(inst, F, s)) }
}

pub unsafe fn free_fmu_state<M: Continuous>(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
    const F: &str = "fmi3FreeFMUState";
    unsafe { call::<M>(c, F, |inst| abi::free_fmu_state(inst, F, s)) }
}

pub unsafe fn serialized_fmu_state_size<M: Continuous>(
    c: fmi3Instance,
    s: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializedFMUStateSize";
    unsafe { call::<M>(c, F, |inst| abi::serialized_size(inst, F, s, size)) }
}

pub unsafe fn serialize_fmu_state<M: Continuous>(
    c: fmi3Instance,
    s: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    const F: &str = "fmi3SerializeFMUState";
    unsafe { call::<M>(c, F, |inst| abi::serialize(inst, F, s, bytes, size)) }
}

pub unsafe fn deserialize_fmu_state<M: Continuous>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    s: *mut fmi3FMUState,
) -> fmi3Status {
    const F: &str = "fmi3DeserializeFMUState";
    unsafe { call::<M>(c, F, |inst| abi::deserialize(inst, F, bytes, size, s)) }
}

/// `fmi3GetDirectionalDerivative` (sensitivity = J · seed) and `fmi3GetAdjointDerivative`
/// (sensitivityᵀ = seedᵀ · J), J_ij = ∂unknown_i/∂known_j, both from the exact derivatives.
pub unsafe fn derivative<M: Continuous>(
    c: fmi3Instance,
    adjoint: bool,
    (unknowns, n_unknown): (*const fmi3ValueReference, usize),
    (knowns, n_known): (*const fmi3ValueReference, usize),
    (seed, n_seed): (*const fmi3Float64, usize),
    (out, n_out): (*mut fmi3Float64, usize),
) -> fmi3Status {
    let f = if adjoint {
        "fmi3GetAdjointDerivative"
    } else {
        "fmi3GetDirectionalDerivative"
    };
    unsafe {
        call::<M>(c, f, |inst| {
            if let Err(s) = inst.check(f) {
                return s;
            }
            let (n_seed_expected, n_out_expected) = if adjoint {
                (n_unknown, n_known)
            } else {
                (n_known, n_unknown)
            };
            if (n_seed, n_out) != (n_seed_expected, n_out_expected) {
                return inst.refuse(&format!(
                    "{f}: nSeed = {n_seed}, nSensitivity = {n_out}, expected {n_seed_expected} \
                     and {n_out_expected} (all variables are scalars)"
                ));
            }
            let (Some(u), Some(k), Some(s), Some(o)) = (
                slice(unknowns, n_unknown),
                slice(knowns, n_known),
                slice(seed, n_seed),
                slice_mut(out, n_out),
            ) else {
                return inst.fail(&format!("{f}: an array argument is NULL"));
            };
            if !adjoint {
                return inst.directional_derivative(f, u, k, s, o);
            }
            // Adjoint: one exact column per known, contracted with the seed.
            let mut column = vec![0.0; u.len()];
            for (slot, &known) in o.iter_mut().zip(k) {
                let status = inst.directional_derivative(f, u, &[known], &[1.0], &mut column);
                if status != Status::Ok {
                    return status;
                }
                *slot = column.iter().zip(s).map(|(j, w)| j * w).sum();
            }
            Status::Ok
        })
    }
}

/// `fmi3UpdateDiscreteStates`: no discrete states, no events, no time events.
pub unsafe fn update_discrete_states<M: Continuous>(
    c: fmi3Instance,
    flags: [*mut fmi3Boolean; 5],
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3UpdateDiscreteStates";
    unsafe {
        call::<M>(c, F, |inst| {
            if flags.iter().any(|p| p.is_null()) || next_event_time.is_null() {
                return inst.fail(&format!("{F}: an output argument is NULL"));
            }
            let status = inst.update_discrete_states(F);
            if status == Status::Ok {
                for p in flags {
                    // SAFETY: checked non-null, the master's variables.
                    *p = false;
                }
                *next_event_time = 0.0;
            }
            status
        })
    }
}

pub unsafe fn completed_integrator_step<M: Continuous>(
    c: fmi3Instance,
    enter_event_mode: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
) -> fmi3Status {
    const F: &str = "fmi3CompletedIntegratorStep";
    unsafe {
        call::<M>(c, F, |inst| {
            abi::completed_integrator_step(inst, F, enter_event_mode, terminate)
        })
    }
}

pub unsafe fn set_time<M: Continuous>(c: fmi3Instance, t: fmi3Float64) -> fmi3Status {
    const F: &str = "fmi3SetTime";
    unsafe { call::<M>(c, F, |inst| inst.set_time(F, t)) }
}

pub unsafe fn set_continuous_states<M: Continuous>(
    c: fmi3Instance,
    x: *const fmi3Float64,
    n: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetContinuousStates";
    unsafe { call::<M>(c, F, |inst| abi::set_continuous_states(inst, F, (x, n))) }
}

/// `fmi3GetContinuousStates`, `fmi3GetContinuousStateDerivatives`,
/// `fmi3GetNominalsOfContinuousStates`.
pub unsafe fn state_vector<M: Continuous>(
    c: fmi3Instance,
    what: StateVector,
    out: *mut fmi3Float64,
    n: usize,
) -> fmi3Status {
    let f = match what {
        StateVector::States => "fmi3GetContinuousStates",
        StateVector::Derivatives => "fmi3GetContinuousStateDerivatives",
        StateVector::Nominals => "fmi3GetNominalsOfContinuousStates",
    };
    unsafe { call::<M>(c, f, |inst| abi::state_vector(inst, f, what, (out, n))) }
}

pub unsafe fn get_event_indicators<M: Continuous>(c: fmi3Instance, ni: usize) -> fmi3Status {
    const F: &str = "fmi3GetEventIndicators";
    unsafe { call::<M>(c, F, |inst| inst.get_event_indicators(F, ni)) }
}

/// `fmi3GetNumberOfContinuousStates` / `fmi3GetNumberOfEventIndicators` (the latter always 0).
pub unsafe fn number_of<M: Continuous>(c: fmi3Instance, states: bool, n: *mut usize) -> fmi3Status {
    let f = if states {
        "fmi3GetNumberOfContinuousStates"
    } else {
        "fmi3GetNumberOfEventIndicators"
    };
    unsafe {
        call::<M>(c, f, |inst| {
            if let Err(s) = inst.check(f) {
                return s;
            }
            if n.is_null() {
                return inst.fail(&format!("{f}: the output argument is NULL"));
            }
            // SAFETY: checked non-null.
            *n = if states {
                M::table().number_of_states()
            } else {
                0
            };
            Status::Ok
        })
    }
}

/// `fmi3DoStep`: no events, no early return; the last successful time is the reached time.
pub unsafe fn do_step<M: Continuous>(
    c: fmi3Instance,
    t: f64,
    h: f64,
    flags: [*mut fmi3Boolean; 3],
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3DoStep";
    unsafe {
        call::<M>(c, F, |inst| {
            let status = inst.do_step(F, t, h);
            for p in flags {
                if !p.is_null() {
                    // SAFETY: checked non-null, the master's variable.
                    *p = false;
                }
            }
            if !last_successful_time.is_null() {
                // SAFETY: checked non-null.
                *last_successful_time = inst.last_successful_time();
            }
            status
        })
    }
}

/// `fmi3EnterEventMode` / `fmi3EnterContinuousTimeMode` (Model Exchange; co-simulation without
/// event mode has no use for them).
pub unsafe fn enter_mode<M: Continuous>(
    c: fmi3Instance,
    f: &str,
    state: MachineState,
) -> fmi3Status {
    unsafe { call::<M>(c, f, |inst| inst.enter_mode(f, state)) }
}
