//! The FMI 3.0 C API, Model Exchange and co-simulation, generic over the [`Model`], on the same
//! instance core (state machine, logging, FMU states) as FMI 2.0: each function converts its
//! FMI 3.0 arguments and calls the shared one, inside `catch_unwind` like the FMI 2.0 entry points.
//! [`crate::export_fmi3!`] instantiates them with their `#[no_mangle]` names. Features the models
//! do not have (clocks, Binary and the narrow numeric types, configuration mode, scheduled
//! execution, output derivatives) log and return fmi3Error, as FMI 3.0 §2.5 allows.

#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::PathBuf;

use super::sys::*;
use crate::fmi2::api::{self as fmi2, c_str, slice, slice_mut, with_instance, StateVector};
use crate::fmi2::instance::{Call, Instance, Interface, LogSink, MachineState, Status};
use crate::fmi2::model::{Model, VarType};

const ERROR: fmi3Status = fmi3Status_fmi3Error;

pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// The FMI 2.0 functions the shared instance core names in its messages, and the FMI 3.0
/// function an FMI 3.0 master called for the same work (the setup of fmi2SetupExperiment is
/// fmi3EnterInitializationMode's). Names that are prefixes of others come after them.
const FMI3_NAME_OF: &[(&str, &str)] = &[
    ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("fmi2EnterInitializationMode", "fmi3EnterInitializationMode"),
    ("fmi2ExitInitializationMode", "fmi3ExitInitializationMode"),
    ("fmi2GetRealOutputDerivatives", "fmi3GetOutputDerivatives"),
    ("fmi2GetReal", "fmi3GetFloat64"),
    ("fmi2SetReal", "fmi3SetFloat64"),
    ("fmi2GetInteger", "fmi3GetInt32"),
    ("fmi2SetInteger", "fmi3SetInt32"),
    ("fmi2GetBoolean", "fmi3GetBoolean"),
    ("fmi2SetBoolean", "fmi3SetBoolean"),
    ("fmi2GetString", "fmi3GetString"),
    ("fmi2SetString", "fmi3SetString"),
    ("fmi2DoStep", "fmi3DoStep"),
    ("fmi2NewDiscreteStates", "fmi3UpdateDiscreteStates"),
    ("fmi2EnterEventMode", "fmi3EnterEventMode"),
    ("fmi2EnterContinuousTimeMode", "fmi3EnterContinuousTimeMode"),
    ("fmi2CompletedIntegratorStep", "fmi3CompletedIntegratorStep"),
    ("fmi2SetTime", "fmi3SetTime"),
    ("fmi2SetContinuousStates", "fmi3SetContinuousStates"),
    ("fmi2GetContinuousStates", "fmi3GetContinuousStates"),
    ("fmi2GetDerivatives", "fmi3GetContinuousStateDerivatives"),
    (
        "fmi2GetNominalsOfContinuousStates",
        "fmi3GetNominalsOfContinuousStates",
    ),
    ("fmi2GetEventIndicators", "fmi3GetEventIndicators"),
    (
        "fmi2GetDirectionalDerivative",
        "fmi3GetDirectionalDerivative",
    ),
    ("fmi2GetFMUstate", "fmi3GetFMUState"),
    ("fmi2SetFMUstate", "fmi3SetFMUState"),
    ("fmi2FreeFMUstate", "fmi3FreeFMUState"),
    ("fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize"),
    ("fmi2SerializeFMUstate", "fmi3SerializeFMUState"),
    ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
    ("fmi2SetDebugLogging", "fmi3SetDebugLogging"),
    ("fmi2Terminate", "fmi3Terminate"),
    ("fmi2Reset", "fmi3Reset"),
];

/// A message of the shared instance core in FMI 3.0's function names.
fn in_fmi3_names(msg: &str) -> String {
    if !msg.contains("fmi2") {
        return msg.to_owned();
    }
    let mut out = String::with_capacity(msg.len());
    let mut rest = msg;
    while let Some(i) = rest.find("fmi2") {
        out.push_str(&rest[..i]);
        rest = &rest[i..];
        match FMI3_NAME_OF.iter().find(|(old, _)| rest.starts_with(old)) {
            Some((old, new)) => {
                out.push_str(new);
                rest = &rest[old.len()..];
            }
            None => {
                out.push_str("fmi2");
                rest = &rest[4..];
            }
        }
    }
    out.push_str(rest);
    out
}

/// The FMI 3.0 logger: no instance name, the message is plain text (no format string) in FMI
/// 3.0's function names.
fn fmi3_sink(logger: fmi3LogMessageCallback, env: fmi3InstanceEnvironment) -> Option<LogSink> {
    let logger = logger?;
    Some(Box::new(
        move |status: Status, _name: &str, category: &str, msg: &str| {
            let text = |s: &str| CString::new(s.replace('\0', " ")).expect("NUL bytes removed");
            let (cat, msg) = (text(category), text(&in_fmi3_names(msg)));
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
        return crate::fmi2::uri::file_uri_to_path(p);
    }
    Some(PathBuf::from(p))
}

/// `fmi3InstantiateModelExchange` / `fmi3InstantiateCoSimulation`.
/// `ids` = (instanceName, instantiationToken, resourcePath), `log` = (environment, callback).
pub unsafe fn instantiate<M: Model>(
    (name, token, resource_path): (fmi3String, fmi3String, fmi3String),
    logging_on: bool,
    (env, logger): (fmi3InstanceEnvironment, fmi3LogMessageCallback),
    interface: Interface,
    event_mode_used: bool,
) -> fmi3Instance {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let info = M::info();
        let instance_name = unsafe { c_str(name) }.unwrap_or("");
        let resources = resource_dir(unsafe { c_str(resource_path) });
        let sink = fmi3_sink(logger, env);
        let inst = Instance::<M>::with_sink(instance_name, resources, sink, logging_on, interface);
        let refuse = |msg: String| {
            inst.log(Status::Error, "logStatusError", &msg);
            std::ptr::null_mut()
        };
        if instance_name.is_empty() {
            return refuse("fmi3Instantiate: instanceName is empty".into());
        }
        if interface == Interface::ModelExchange && !info.model_exchange {
            return refuse(format!(
                "fmi3InstantiateModelExchange: {} supports co-simulation only",
                info.model_identifier
            ));
        }
        if event_mode_used {
            return refuse(
                "fmi3InstantiateCoSimulation: eventModeUsed = true, but the FMU has no event \
                 mode (hasEventMode = false)"
                    .into(),
            );
        }
        let given = unsafe { c_str(token) }.unwrap_or("");
        if given != info.guid {
            return refuse(format!(
                "fmi3Instantiate: instantiationToken '{given}' does not match '{}'",
                info.guid
            ));
        }
        inst.log_call(&format!(
            "fmi3Instantiate(instanceName = '{instance_name}')"
        ));
        Box::into_raw(Box::new(inst)) as fmi3Instance
    }));
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: bool,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, "fmi3SetDebugLogging", |inst| {
            let Some(cats) = slice(categories, n) else {
                return inst.fail("fmi3SetDebugLogging: categories is NULL");
            };
            let names: Vec<String> = cats
                .iter()
                .map(|&p| c_str(p).unwrap_or("").to_owned())
                .collect();
            inst.set_debug_logging(logging_on, &names)
        })
    }
}

/// `fmi3EnterInitializationMode`: FMI 2.0's setup experiment and enter initialization in one.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance: Option<f64>,
    start: f64,
    stop: Option<f64>,
) -> fmi3Status {
    const F: &str = "fmi3EnterInitializationMode";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            inst.log_call(&format!(
                "{F}(tolerance = {tolerance:?}, start = {start}, stop = {stop:?})"
            ));
            if let Err(s) = inst.check(Call::EnterInitializationMode, F) {
                return s;
            }
            match inst.setup_experiment(tolerance, start, stop) {
                Status::Ok => inst.enter_initialization(),
                s => s,
            }
        })
    }
}

/// Values of the FMI 3.0 size convention: one value per (scalar) variable.
fn same_count(inst: &Instance<impl Model>, fname: &str, n_vr: usize, n_values: usize) -> bool {
    if n_vr != n_values {
        inst.refuse(&format!(
            "{fname}: nValues = {n_values} but nValueReferences = {n_vr} (all variables are scalars)"
        ));
    }
    n_vr == n_values
}

pub unsafe fn get_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *mut fmi3Float64,
    nv: usize,
) -> fmi3Status {
    if !counts_match::<M>(c, "fmi3GetFloat64", n, nv) {
        return ERROR;
    }
    unsafe { fmi2::get_real::<M>(c, vr, n, v) }
}

pub unsafe fn set_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *const fmi3Float64,
    nv: usize,
) -> fmi3Status {
    if !counts_match::<M>(c, "fmi3SetFloat64", n, nv) {
        return ERROR;
    }
    unsafe { fmi2::set_real::<M>(c, vr, n, v) }
}

pub unsafe fn get_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *mut fmi3Int32,
    nv: usize,
) -> fmi3Status {
    if !counts_match::<M>(c, "fmi3GetInt32", n, nv) {
        return ERROR;
    }
    unsafe { fmi2::get_integer::<M>(c, vr, n, v) }
}

pub unsafe fn set_int32<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *const fmi3Int32,
    nv: usize,
) -> fmi3Status {
    if !counts_match::<M>(c, "fmi3SetInt32", n, nv) {
        return ERROR;
    }
    unsafe { fmi2::set_integer::<M>(c, vr, n, v) }
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *mut fmi3Boolean,
    nv: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetBoolean";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if !same_count(inst, F, n, nv) {
                return Status::Error;
            }
            let (Some(vrs), Some(out)) = (slice(vr, n), slice_mut(v, n)) else {
                return inst.fail(&format!("{F}: valueReferences or values is NULL"));
            };
            inst.get(F, VarType::Boolean, vrs, out, |m, r| m.get_boolean(r))
        })
    }
}

pub unsafe fn set_boolean<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *const fmi3Boolean,
    nv: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetBoolean";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if !same_count(inst, F, n, nv) {
                return Status::Error;
            }
            let (Some(vrs), Some(vals)) = (slice(vr, n), slice(v, n)) else {
                return inst.fail(&format!("{F}: valueReferences or values is NULL"));
            };
            inst.set(F, VarType::Boolean, vrs, vals, |m, r, b| {
                m.set_boolean(r, b)
            })
        })
    }
}

pub unsafe fn get_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *mut fmi3String,
    nv: usize,
) -> fmi3Status {
    if !counts_match::<M>(c, "fmi3GetString", n, nv) {
        return ERROR;
    }
    unsafe { fmi2::get_string::<M>(c, vr, n, v) }
}

pub unsafe fn set_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    v: *const fmi3String,
    nv: usize,
) -> fmi3Status {
    if !counts_match::<M>(c, "fmi3SetString", n, nv) {
        return ERROR;
    }
    unsafe { fmi2::set_string::<M>(c, vr, n, v) }
}

/// Checks nValues = nValueReferences, logging on the instance when they differ.
fn counts_match<M: Model>(c: fmi3Instance, fname: &str, n_vr: usize, n_values: usize) -> bool {
    if n_vr == n_values {
        return true;
    }
    let _ = unsafe {
        with_instance::<M>(c, fname, |inst| {
            same_count(inst, fname, n_vr, n_values);
            Status::Error
        })
    };
    false
}

/// Accessors of a type the models have no variables of: an empty request is fine, any value
/// reference is an error naming it.
pub unsafe fn no_variables_of_type<M: Model>(
    c: fmi3Instance,
    fname: &str,
    vr: *const fmi3ValueReference,
    n: usize,
) -> fmi3Status {
    unsafe {
        with_instance::<M>(c, fname, |inst| match slice(vr, n) {
            Some([]) => Status::Ok,
            Some(vrs) => inst.refuse(&format!(
                "{fname}: the FMU has no variables of this type (value reference {})",
                vrs[0]
            )),
            None => inst.fail(&format!("{fname}: valueReferences is NULL")),
        })
    }
}

/// A function for a capability the FMU does not declare: logged, fmi3Error, instance unchanged.
pub unsafe fn unsupported<M: Model>(c: fmi3Instance, fname: &str, why: &str) -> fmi3Status {
    unsafe { with_instance::<M>(c, fname, |inst| inst.refuse(&format!("{fname}: {why}"))) }
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
    unsafe { fmi2::get_fmu_state::<M>(c, s) }
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    s: fmi3FMUState,
    bytes: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    unsafe { fmi2::serialize_fmu_state::<M>(c, s, bytes as *mut _, size) }
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    bytes: *const fmi3Byte,
    size: usize,
    s: *mut fmi3FMUState,
) -> fmi3Status {
    unsafe { fmi2::deserialize_fmu_state::<M>(c, bytes as *const _, size, s) }
}

/// `fmi3GetDirectionalDerivative` (sensitivity = J · seed) and `fmi3GetAdjointDerivative`
/// (sensitivityᵀ = seedᵀ · J), J_ij = ∂unknown_i/∂known_j, both from the exact derivatives.
pub unsafe fn derivative<M: Model>(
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
        with_instance::<M>(c, f, |inst| {
            inst.log_call(&format!(
                "{f}(nUnknowns = {n_unknown}, nKnowns = {n_known})"
            ));
            if let Err(s) = inst.check(Call::GetDirectionalDerivative, f) {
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
                return inst.directional_derivative(u, k, s, o);
            }
            // Adjoint: one exact column per known, contracted with the seed.
            let mut column = vec![0.0; u.len()];
            for (slot, &known) in o.iter_mut().zip(k) {
                let status = inst.directional_derivative(u, &[known], &[1.0], &mut column);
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
pub unsafe fn update_discrete_states<M: Model>(
    c: fmi3Instance,
    flags: [*mut fmi3Boolean; 5],
    next_event_time: *mut fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3UpdateDiscreteStates";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            inst.log_call(&format!("{F}()"));
            if let Err(s) = inst.check(Call::NewDiscreteStates, F) {
                return s;
            }
            if flags.iter().any(|p| p.is_null()) || next_event_time.is_null() {
                return inst.fail(&format!("{F}: an output argument is NULL"));
            }
            for p in flags {
                // SAFETY: checked non-null, the master's variables.
                *p = false;
            }
            *next_event_time = 0.0;
            Status::Ok
        })
    }
}

pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi3Instance,
    enter_event_mode: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
) -> fmi3Status {
    let (mut event, mut stop) = (0, 0);
    let status = unsafe { fmi2::completed_integrator_step::<M>(c, &mut event, &mut stop) };
    if !enter_event_mode.is_null() && !terminate.is_null() {
        // SAFETY: checked non-null, the master's variables.
        unsafe {
            *enter_event_mode = event != 0;
            *terminate = stop != 0;
        }
    } else if status == fmi3Status_fmi3OK {
        return unsafe {
            unsupported::<M>(
                c,
                "fmi3CompletedIntegratorStep",
                "an output argument is NULL",
            )
        };
    }
    status
}

pub unsafe fn state_vector<M: Model>(
    c: fmi3Instance,
    what: StateVector,
    out: *mut fmi3Float64,
    n: usize,
) -> fmi3Status {
    unsafe { fmi2::get_state_vector::<M>(c, what, out, n) }
}

/// `fmi3GetNumberOfContinuousStates` / `fmi3GetNumberOfEventIndicators` (the latter always 0).
pub unsafe fn number_of<M: Model>(c: fmi3Instance, states: bool, n: *mut usize) -> fmi3Status {
    let f = if states {
        "fmi3GetNumberOfContinuousStates"
    } else {
        "fmi3GetNumberOfEventIndicators"
    };
    unsafe {
        with_instance::<M>(c, f, |inst| {
            if n.is_null() {
                return inst.fail(&format!("{f}: the output argument is NULL"));
            }
            // SAFETY: checked non-null.
            *n = if states {
                M::info().number_of_states()
            } else {
                0
            };
            Status::Ok
        })
    }
}

/// `fmi3DoStep`: the FMI 2.0 step with FMI 3.0's out arguments (no events, no early return).
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    t: f64,
    h: f64,
    flags: [*mut fmi3Boolean; 3],
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    let status = unsafe { fmi2::do_step::<M>(c, t, h, 1) };
    if c.is_null() {
        return status;
    }
    // SAFETY: a non-null instance of this library (checked by the call above too).
    let inst = unsafe { &*(c as *const Instance<M>) };
    for p in flags {
        if !p.is_null() {
            // SAFETY: checked non-null, the master's variable.
            unsafe { *p = false };
        }
    }
    if !last_successful_time.is_null() {
        // SAFETY: checked non-null.
        unsafe { *last_successful_time = inst.last_successful_time() };
    }
    status
}

/// `fmi3EnterEventMode` / `fmi3EnterContinuousTimeMode` (Model Exchange; co-simulation without
/// event mode has no use for them).
pub unsafe fn enter_mode<M: Model>(
    c: fmi3Instance,
    fname: &str,
    call: Call,
    state: MachineState,
) -> fmi3Status {
    unsafe { fmi2::enter_mode::<M>(c, fname, call, state) }
}

/// Exports the FMI 3.0 C API for a [`Model`] with `#[no_mangle]` names (next to
/// [`crate::export_fmi2!`] in the same library).
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        mod fmi3_exports {
            use super::*;
            use $crate::fmi2::api::StateVector;
            use $crate::fmi2::instance::{Call, Interface, MachineState};
            use $crate::fmi3::api;
            use $crate::fmi3::sys::*;
            type M = $model;
            type Vr = *const fmi3ValueReference;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
                api::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: fmi3Instance,
                on: fmi3Boolean,
                n: usize,
                cats: *const fmi3String,
            ) -> fmi3Status {
                unsafe { api::set_debug_logging::<M>(c, on, n, cats) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                logger: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                let me = Interface::ModelExchange;
                unsafe { api::instantiate::<M>((name, token, resources), logging_on, (env, logger), me, false) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                _early_return_allowed: fmi3Boolean,
                _required: Vr,
                _n_required: usize,
                env: fmi3InstanceEnvironment,
                logger: fmi3LogMessageCallback,
                _intermediate: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                let cs = Interface::CoSimulation;
                unsafe {
                    api::instantiate::<M>((name, token, resources), logging_on, (env, logger), cs, event_mode_used)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                _name: fmi3String,
                _token: fmi3String,
                _resources: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                _env: fmi3InstanceEnvironment,
                _logger: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock: fmi3LockPreemptionCallback,
                _unlock: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                // No <ScheduledExecution> interface.
                ::std::ptr::null_mut()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                unsafe { $crate::fmi2::api::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                tol_defined: fmi3Boolean,
                tol: fmi3Float64,
                start: fmi3Float64,
                stop_defined: fmi3Boolean,
                stop: fmi3Float64,
            ) -> fmi3Status {
                let (tol, stop) = (tol_defined.then_some(tol), stop_defined.then_some(stop));
                unsafe { api::enter_initialization_mode::<M>(c, tol, start, stop) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
                unsafe { $crate::fmi2::api::exit_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
                let (call, state) = (Call::EnterEventMode, MachineState::EventMode);
                unsafe { api::enter_mode::<M>(c, "fmi3EnterEventMode", call, state) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
                unsafe { $crate::fmi2::api::terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
                unsafe { $crate::fmi2::api::reset::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                c: fmi3Instance, vr: Vr, n: usize, v: *mut fmi3Float64, nv: usize,
            ) -> fmi3Status {
                unsafe { api::get_float64::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                c: fmi3Instance, vr: Vr, n: usize, v: *const fmi3Float64, nv: usize,
            ) -> fmi3Status {
                unsafe { api::set_float64::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                c: fmi3Instance, vr: Vr, n: usize, v: *mut fmi3Int32, nv: usize,
            ) -> fmi3Status {
                unsafe { api::get_int32::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                c: fmi3Instance, vr: Vr, n: usize, v: *const fmi3Int32, nv: usize,
            ) -> fmi3Status {
                unsafe { api::set_int32::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                c: fmi3Instance, vr: Vr, n: usize, v: *mut fmi3Boolean, nv: usize,
            ) -> fmi3Status {
                unsafe { api::get_boolean::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                c: fmi3Instance, vr: Vr, n: usize, v: *const fmi3Boolean, nv: usize,
            ) -> fmi3Status {
                unsafe { api::set_boolean::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                c: fmi3Instance, vr: Vr, n: usize, v: *mut fmi3String, nv: usize,
            ) -> fmi3Status {
                unsafe { api::get_string::<M>(c, vr, n, v, nv) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                c: fmi3Instance, vr: Vr, n: usize, v: *const fmi3String, nv: usize,
            ) -> fmi3Status {
                unsafe { api::set_string::<M>(c, vr, n, v, nv) }
            }
            $crate::fmi3_no_variables!(
                fmi3GetFloat32 *mut fmi3Float32, fmi3SetFloat32 *const fmi3Float32,
                fmi3GetInt8 *mut fmi3Int8, fmi3SetInt8 *const fmi3Int8,
                fmi3GetUInt8 *mut fmi3UInt8, fmi3SetUInt8 *const fmi3UInt8,
                fmi3GetInt16 *mut fmi3Int16, fmi3SetInt16 *const fmi3Int16,
                fmi3GetUInt16 *mut fmi3UInt16, fmi3SetUInt16 *const fmi3UInt16,
                fmi3GetUInt32 *mut fmi3UInt32, fmi3SetUInt32 *const fmi3UInt32,
                fmi3GetInt64 *mut fmi3Int64, fmi3SetInt64 *const fmi3Int64,
                fmi3GetUInt64 *mut fmi3UInt64, fmi3SetUInt64 *const fmi3UInt64
            );
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: fmi3Instance, vr: Vr, n: usize, _sizes: *mut usize, _v: *mut fmi3Binary, _nv: usize,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3GetBinary", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: fmi3Instance, vr: Vr, n: usize, _sizes: *const usize, _v: *const fmi3Binary, _nv: usize,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3SetBinary", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                c: fmi3Instance, vr: Vr, n: usize, _v: *mut fmi3Clock,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3GetClock", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                c: fmi3Instance, vr: Vr, n: usize, _v: *const fmi3Clock,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3SetClock", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: fmi3Instance, _vr: fmi3ValueReference, _n: *mut usize,
            ) -> fmi3Status {
                unsafe {
                    api::unsupported::<M>(c, "fmi3GetNumberOfVariableDependencies",
                        "the dependencies are in modelDescription.xml's ModelStructure")
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: fmi3Instance, _dependent: fmi3ValueReference, _ei: *mut usize,
                _independents: *mut fmi3ValueReference, _eii: *mut usize,
                _kinds: *mut fmi3DependencyKind, _n: usize,
            ) -> fmi3Status {
                unsafe {
                    api::unsupported::<M>(c, "fmi3GetVariableDependencies",
                        "the dependencies are in modelDescription.xml's ModelStructure")
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
                unsafe { api::get_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(c: fmi3Instance, s: fmi3FMUState) -> fmi3Status {
                unsafe { $crate::fmi2::api::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(c: fmi3Instance, s: *mut fmi3FMUState) -> fmi3Status {
                unsafe { $crate::fmi2::api::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: fmi3Instance, s: fmi3FMUState, size: *mut usize,
            ) -> fmi3Status {
                unsafe { $crate::fmi2::api::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: fmi3Instance, s: fmi3FMUState, bytes: *mut fmi3Byte, size: usize,
            ) -> fmi3Status {
                unsafe { api::serialize_fmu_state::<M>(c, s, bytes, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: fmi3Instance, bytes: *const fmi3Byte, size: usize, s: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { api::deserialize_fmu_state::<M>(c, bytes, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: fmi3Instance, u: Vr, nu: usize, k: Vr, nk: usize,
                seed: *const fmi3Float64, ns: usize, out: *mut fmi3Float64, no: usize,
            ) -> fmi3Status {
                unsafe { api::derivative::<M>(c, false, (u, nu), (k, nk), (seed, ns), (out, no)) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                c: fmi3Instance, u: Vr, nu: usize, k: Vr, nk: usize,
                seed: *const fmi3Float64, ns: usize, out: *mut fmi3Float64, no: usize,
            ) -> fmi3Status {
                unsafe { api::derivative::<M>(c, true, (u, nu), (k, nk), (seed, ns), (out, no)) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
                unsafe { api::unsupported::<M>(c, "fmi3EnterConfigurationMode", "the FMU has no structural parameters") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
                unsafe { api::unsupported::<M>(c, "fmi3ExitConfigurationMode", "the FMU has no structural parameters") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                c: fmi3Instance, vr: Vr, n: usize, _i: *mut fmi3Float64, _q: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3GetIntervalDecimal", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                c: fmi3Instance, vr: Vr, n: usize, _counters: *mut fmi3UInt64, _r: *mut fmi3UInt64,
                _q: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3GetIntervalFraction", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                c: fmi3Instance, vr: Vr, n: usize, _s: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3GetShiftDecimal", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                c: fmi3Instance, vr: Vr, n: usize, _counters: *mut fmi3UInt64, _r: *mut fmi3UInt64,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3GetShiftFraction", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                c: fmi3Instance, vr: Vr, n: usize, _i: *const fmi3Float64,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3SetIntervalDecimal", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                c: fmi3Instance, vr: Vr, n: usize, _counters: *const fmi3UInt64, _r: *const fmi3UInt64,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3SetIntervalFraction", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                c: fmi3Instance, vr: Vr, n: usize, _s: *const fmi3Float64,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3SetShiftDecimal", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                c: fmi3Instance, vr: Vr, n: usize, _counters: *const fmi3UInt64, _r: *const fmi3UInt64,
            ) -> fmi3Status {
                unsafe { api::no_variables_of_type::<M>(c, "fmi3SetShiftFraction", vr, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(c: fmi3Instance) -> fmi3Status {
                unsafe { api::unsupported::<M>(c, "fmi3EvaluateDiscreteStates", "the FMU has no clocks") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: fmi3Instance,
                need_update: *mut fmi3Boolean,
                terminate: *mut fmi3Boolean,
                nominals_changed: *mut fmi3Boolean,
                values_changed: *mut fmi3Boolean,
                next_defined: *mut fmi3Boolean,
                next_time: *mut fmi3Float64,
            ) -> fmi3Status {
                let flags = [need_update, terminate, nominals_changed, values_changed, next_defined];
                unsafe { api::update_discrete_states::<M>(c, flags, next_time) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(c: fmi3Instance) -> fmi3Status {
                let (call, state) = (Call::EnterContinuousTimeMode, MachineState::ContinuousTimeMode);
                unsafe { api::enter_mode::<M>(c, "fmi3EnterContinuousTimeMode", call, state) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                c: fmi3Instance, _no_set_prior: fmi3Boolean, enter: *mut fmi3Boolean,
                terminate: *mut fmi3Boolean,
            ) -> fmi3Status {
                unsafe { api::completed_integrator_step::<M>(c, enter, terminate) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, t: fmi3Float64) -> fmi3Status {
                unsafe { $crate::fmi2::api::set_time::<M>(c, t) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                c: fmi3Instance, x: *const fmi3Float64, n: usize,
            ) -> fmi3Status {
                unsafe { $crate::fmi2::api::set_continuous_states::<M>(c, x, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                c: fmi3Instance, dx: *mut fmi3Float64, n: usize,
            ) -> fmi3Status {
                unsafe { api::state_vector::<M>(c, StateVector::Derivatives, dx, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                c: fmi3Instance, _z: *mut fmi3Float64, n: usize,
            ) -> fmi3Status {
                unsafe { $crate::fmi2::api::get_event_indicators::<M>(c, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                c: fmi3Instance, x: *mut fmi3Float64, n: usize,
            ) -> fmi3Status {
                unsafe { api::state_vector::<M>(c, StateVector::States, x, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                c: fmi3Instance, x: *mut fmi3Float64, n: usize,
            ) -> fmi3Status {
                unsafe { api::state_vector::<M>(c, StateVector::Nominals, x, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(c: fmi3Instance, n: *mut usize) -> fmi3Status {
                unsafe { api::number_of::<M>(c, false, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(c: fmi3Instance, n: *mut usize) -> fmi3Status {
                unsafe { api::number_of::<M>(c, true, n) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
                unsafe {
                    api::unsupported::<M>(c, "fmi3EnterStepMode",
                        "the FMU has no event mode in co-simulation: it is in step mode after initialisation")
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: fmi3Instance, _vr: Vr, _n: usize, _orders: *const fmi3Int32,
                _v: *mut fmi3Float64, _nv: usize,
            ) -> fmi3Status {
                unsafe { api::unsupported::<M>(c, "fmi3GetOutputDerivatives", "maxOutputDerivativeOrder is 0") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: fmi3Instance, t: fmi3Float64, h: fmi3Float64, _no_set_prior: fmi3Boolean,
                event_handling: *mut fmi3Boolean, terminate: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean, last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                let flags = [event_handling, terminate, early_return];
                unsafe { api::do_step::<M>(c, t, h, flags, last_successful_time) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                c: fmi3Instance, _clock: fmi3ValueReference, _t: fmi3Float64,
            ) -> fmi3Status {
                unsafe { api::unsupported::<M>(c, "fmi3ActivateModelPartition", "no scheduled execution") }
            }
        }
    };
}

/// The get/set pairs of the numeric types the models have no variables of.
#[macro_export]
#[doc(hidden)]
macro_rules! fmi3_no_variables {
    ($($get:ident $gt:ty, $set:ident $st:ty),*) => {$(
        #[no_mangle]
        pub unsafe extern "C" fn $get(c: fmi3Instance, vr: Vr, n: usize, _v: $gt, _nv: usize) -> fmi3Status {
            unsafe { api::no_variables_of_type::<M>(c, stringify!($get), vr, n) }
        }
        #[no_mangle]
        pub unsafe extern "C" fn $set(c: fmi3Instance, vr: Vr, n: usize, _v: $st, _nv: usize) -> fmi3Status {
            unsafe { api::no_variables_of_type::<M>(c, stringify!($set), vr, n) }
        }
    )*};
}

#[cfg(test)]
mod tests {
    use super::in_fmi3_names;

    #[test]
    fn core_messages_name_the_fmi3_functions() {
        assert_eq!(
            in_fmi3_names(
                "fmi2DoStep: step to t = 2 goes past the stopTime set in fmi2SetupExperiment"
            ),
            "fmi3DoStep: step to t = 2 goes past the stopTime set in fmi3EnterInitializationMode"
        );
        assert_eq!(
            in_fmi3_names("fmi2GetRealOutputDerivatives and fmi2GetReal: x"),
            "fmi3GetOutputDerivatives and fmi3GetFloat64: x"
        );
        assert_eq!(in_fmi3_names("fmi2Foo, fmi2"), "fmi2Foo, fmi2");
        assert_eq!(in_fmi3_names("no names"), "no names");
    }
}
