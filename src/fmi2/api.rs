//! The FMI 2.0 co-simulation C API, generic over the [`Model`]. Each function converts its C
//! arguments, checks pointers, and runs inside `catch_unwind`, so no panic ever crosses the C
//! boundary: a panic is logged (when the instance is known) and reported as fmi2Error.
//! [`crate::export_fmi2!`] instantiates these with `#[no_mangle]` names in an FMU's cdylib.

#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::sys::{
    fmi2Boolean, fmi2Byte, fmi2CallbackFunctions, fmi2Component, fmi2EventInfo, fmi2FMUstate,
    fmi2Integer, fmi2Real, fmi2Status, fmi2StatusKind, fmi2StatusKind_fmi2LastSuccessfulTime,
    fmi2StatusKind_fmi2Terminated, fmi2Status_fmi2Error, fmi2String, fmi2Type,
    fmi2Type_fmi2CoSimulation, fmi2Type_fmi2ModelExchange, fmi2ValueReference,
};

use super::instance::{Call, Instance, Interface, MachineState, Snapshot, Status};
use super::model::{Model, VarType};
use super::uri::file_uri_to_path;

const ERROR: fmi2Status = fmi2Status_fmi2Error;

/// Runs `f` on the instance behind `c`, turning null pointers and panics into fmi2Error.
pub(crate) unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    fname: &str,
    f: impl FnOnce(&mut Instance<M>) -> Status,
) -> fmi2Status {
    if c.is_null() {
        return ERROR;
    }
    // SAFETY: a non-null component was created by fmi2Instantiate of this library.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(s) => s.raw(),
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "unknown panic".into());
            // The instance may be half-updated: forbid further stepping.
            let _ = catch_unwind(AssertUnwindSafe(|| {
                inst.fail(&format!(
                    "{fname}: internal error ({what}); instance stopped"
                ))
            }));
            ERROR
        }
    }
}

/// Borrows a C string; `None` for null or non-UTF-8.
pub(crate) unsafe fn c_str<'a>(s: fmi2String) -> Option<&'a str> {
    if s.is_null() {
        None
    } else {
        // SAFETY: non-null, NUL-terminated by the FMI contract.
        unsafe { CStr::from_ptr(s) }.to_str().ok()
    }
}

/// Builds a slice from a C array, accepting (null, 0).
pub(crate) unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the FMI contract gives n valid elements.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

pub(crate) unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: the FMI contract gives n writable elements.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(|| {
        let name = unsafe { c_str(instance_name) }.unwrap_or("");
        let resources = unsafe { c_str(resource_location) }.and_then(file_uri_to_path);
        // SAFETY: `functions` is null or valid per the FMI contract.
        let info = M::info();
        let interface = if fmu_type == fmi2Type_fmi2ModelExchange && info.model_exchange {
            Interface::ModelExchange
        } else {
            Interface::CoSimulation
        };
        let inst =
            unsafe { Instance::<M>::new(name, resources, functions, logging_on != 0, interface) };
        if instance_name.is_null() || name.is_empty() {
            inst.log(
                Status::Error,
                "logStatusError",
                "fmi2Instantiate: instanceName is empty",
            );
            return std::ptr::null_mut();
        }
        let supported = fmu_type == fmi2Type_fmi2CoSimulation
            || (fmu_type == fmi2Type_fmi2ModelExchange && info.model_exchange);
        if !supported {
            inst.log(
                Status::Error,
                "logStatusError",
                &format!(
                    "fmi2Instantiate: {} does not support fmuType = {fmu_type} ({})",
                    info.model_identifier,
                    if info.model_exchange {
                        "it supports Model Exchange (0) and co-simulation (1)"
                    } else {
                        "it supports co-simulation (1) only"
                    }
                ),
            );
            return std::ptr::null_mut();
        }
        let given = unsafe { c_str(guid) }.unwrap_or("");
        if given != info.guid {
            inst.log(
                Status::Error,
                "logStatusError",
                &format!(
                    "fmi2Instantiate: fmuGUID '{given}' does not match '{}'",
                    info.guid
                ),
            );
            return std::ptr::null_mut();
        }
        inst.log_call(&format!("fmi2Instantiate(instanceName = '{name}')"));
        Box::into_raw(Box::new(inst)) as fmi2Component
    }));
    result.unwrap_or(std::ptr::null_mut())
}

pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: created by Box::into_raw in instantiate; the master frees it once.
        drop(unsafe { Box::from_raw(c as *mut Instance<M>) });
    }));
}

pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetDebugLogging", |inst| {
            let Some(cats) = slice(categories, n) else {
                return inst.fail("fmi2SetDebugLogging: categories is NULL");
            };
            let names: Vec<String> = cats
                .iter()
                .map(|&p| c_str(p).unwrap_or("").to_owned())
                .collect();
            inst.set_debug_logging(logging_on != 0, &names)
        })
    }
}

pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetupExperiment", |inst| {
            inst.log_call(&format!(
                "fmi2SetupExperiment(tolerance = {tolerance} (defined: {}), start = {start}, \
                 stop = {stop} (defined: {}))",
                tolerance_defined != 0,
                stop_defined != 0
            ));
            if let Err(s) = inst.check(Call::SetupExperiment, "fmi2SetupExperiment") {
                return s;
            }
            inst.setup_experiment(
                (tolerance_defined != 0).then_some(tolerance),
                start,
                (stop_defined != 0).then_some(stop),
            )
        })
    }
}

/// Declares a state-transition entry point with no arguments besides the component.
macro_rules! simple_call {
    ($fn_name:ident, $c_name:literal, $call:expr, $method:ident) => {
        pub unsafe fn $fn_name<M: Model>(c: fmi2Component) -> fmi2Status {
            unsafe {
                with_instance::<M>(c, $c_name, |inst| {
                    inst.log_call(concat!($c_name, "()"));
                    if let Err(s) = inst.check($call, $c_name) {
                        return s;
                    }
                    inst.$method()
                })
            }
        }
    };
}

simple_call!(
    enter_initialization_mode,
    "fmi2EnterInitializationMode",
    Call::EnterInitializationMode,
    enter_initialization
);
simple_call!(
    exit_initialization_mode,
    "fmi2ExitInitializationMode",
    Call::ExitInitializationMode,
    exit_initialization
);
simple_call!(terminate, "fmi2Terminate", Call::Terminate, terminate);
simple_call!(reset, "fmi2Reset", Call::Reset, reset);

pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetReal", |inst| {
            let (Some(vrs), Some(out)) = (slice(vr, n), slice_mut(value, n)) else {
                return inst.fail("fmi2GetReal: vr or value is NULL");
            };
            inst.get_real(vrs, out)
        })
    }
}

pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetInteger", |inst| {
            let (Some(vrs), Some(out)) = (slice(vr, n), slice_mut(value, n)) else {
                return inst.fail("fmi2GetInteger: vr or value is NULL");
            };
            inst.get("fmi2GetInteger", VarType::Integer, vrs, out, |m, r| {
                m.get_integer(r)
            })
        })
    }
}

pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetBoolean", |inst| {
            let (Some(vrs), Some(out)) = (slice(vr, n), slice_mut(value, n)) else {
                return inst.fail("fmi2GetBoolean: vr or value is NULL");
            };
            inst.get("fmi2GetBoolean", VarType::Boolean, vrs, out, |m, r| {
                m.get_boolean(r).map(fmi2Boolean::from)
            })
        })
    }
}

pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetString", |inst| {
            let (Some(vrs), Some(out)) = (slice(vr, n), slice_mut(value, n)) else {
                return inst.fail("fmi2GetString: vr or value is NULL");
            };
            let mut strings = vec![String::new(); n];
            let status = inst.get(
                "fmi2GetString",
                VarType::String,
                vrs,
                &mut strings,
                |m, r| m.get_string(r),
            );
            if status == Status::Ok {
                // Valid until the next fmi2GetString call on this instance.
                inst.string_buffer = strings
                    .into_iter()
                    .map(|s| CString::new(s.replace('\0', "")).expect("NUL removed"))
                    .collect();
                for (o, s) in out.iter_mut().zip(&inst.string_buffer) {
                    *o = s.as_ptr();
                }
            }
            status
        })
    }
}

pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetReal", |inst| {
            let (Some(vrs), Some(vals)) = (slice(vr, n), slice(value, n)) else {
                return inst.fail("fmi2SetReal: vr or value is NULL");
            };
            inst.set("fmi2SetReal", VarType::Real, vrs, vals, |m, r, v| {
                m.set_real(r, v)
            })
        })
    }
}

pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetInteger", |inst| {
            let (Some(vrs), Some(vals)) = (slice(vr, n), slice(value, n)) else {
                return inst.fail("fmi2SetInteger: vr or value is NULL");
            };
            inst.set("fmi2SetInteger", VarType::Integer, vrs, vals, |m, r, v| {
                m.set_integer(r, v)
            })
        })
    }
}

pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetBoolean", |inst| {
            let (Some(vrs), Some(vals)) = (slice(vr, n), slice(value, n)) else {
                return inst.fail("fmi2SetBoolean: vr or value is NULL");
            };
            inst.set("fmi2SetBoolean", VarType::Boolean, vrs, vals, |m, r, v| {
                m.set_boolean(r, v != 0)
            })
        })
    }
}

pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetString", |inst| {
            let (Some(vrs), Some(vals)) = (slice(vr, n), slice(value, n)) else {
                return inst.fail("fmi2SetString: vr or value is NULL");
            };
            let mut strings = Vec::with_capacity(n);
            for (&r, &p) in vrs.iter().zip(vals) {
                match c_str(p) {
                    Some(s) => strings.push(s.to_owned()),
                    None => {
                        return inst.fail(&format!(
                            "fmi2SetString: value for value reference {r} is NULL or not UTF-8"
                        ))
                    }
                }
            }
            inst.set(
                "fmi2SetString",
                VarType::String,
                vrs,
                &strings,
                |m, r, v| m.set_string(r, &v),
            )
        })
    }
}

pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2DoStep", |inst| {
            inst.log_call(&format!("fmi2DoStep(t = {t}, h = {h})"));
            if let Err(s) = inst.check(Call::DoStep, "fmi2DoStep") {
                return s;
            }
            inst.do_step(t, h)
        })
    }
}

pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2CancelStep", |inst| {
            inst.log(
                Status::Error,
                "logStatusError",
                "fmi2CancelStep: doStep always completes synchronously; nothing to cancel",
            );
            Status::Error
        })
    }
}

/// Entry points for optional capabilities this FMU does not declare.
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi2Component,
    unknowns: *const fmi2ValueReference,
    n_unknown: usize,
    knowns: *const fmi2ValueReference,
    n_known: usize,
    seed: *const fmi2Real,
    out: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            inst.log_call(&format!("{F}(nUnknown = {n_unknown}, nKnown = {n_known})"));
            if let Err(s) = inst.check(Call::GetDirectionalDerivative, F) {
                return s;
            }
            let (Some(u), Some(k), Some(dk), Some(du)) = (
                slice(unknowns, n_unknown),
                slice(knowns, n_known),
                slice(seed, n_known),
                slice_mut(out, n_unknown),
            ) else {
                return inst.fail(&format!("{F}: an array argument is NULL"));
            };
            inst.directional_derivative(u, k, dk, du)
        })
    }
}

/// A Model Exchange mode change (`fmi2EnterEventMode`, `fmi2EnterContinuousTimeMode`).
pub unsafe fn enter_mode<M: Model>(
    c: fmi2Component,
    fname: &str,
    call: Call,
    state: MachineState,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, fname, |inst| {
            inst.log_call(&format!("{fname}()"));
            if let Err(s) = inst.check(call, fname) {
                return s;
            }
            inst.enter_mode(state)
        })
    }
}

/// `fmi2NewDiscreteStates`: the models have no discrete states and no events.
pub unsafe fn new_discrete_states<M: Model>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    const F: &str = "fmi2NewDiscreteStates";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            inst.log_call(&format!("{F}()"));
            if let Err(s) = inst.check(Call::NewDiscreteStates, F) {
                return s;
            }
            if info.is_null() {
                return inst.fail(&format!("{F}: fmi2EventInfo is NULL"));
            }
            // SAFETY: non-null, the master's struct.
            *info = fmi2EventInfo {
                newDiscreteStatesNeeded: 0,
                terminateSimulation: 0,
                nominalsOfContinuousStatesChanged: 0,
                valuesOfContinuousStatesChanged: 0,
                nextEventTimeDefined: 0,
                nextEventTime: 0.0,
            };
            Status::Ok
        })
    }
}

pub unsafe fn completed_integrator_step<M: Model>(
    c: fmi2Component,
    enter_event_mode: *mut fmi2Boolean,
    terminate: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2CompletedIntegratorStep";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(s) = inst.check(Call::CompletedIntegratorStep, F) {
                return s;
            }
            if enter_event_mode.is_null() || terminate.is_null() {
                return inst.fail(&format!("{F}: an output argument is NULL"));
            }
            let (event, stop) = inst.completed_integrator_step();
            // SAFETY: both checked non-null.
            *enter_event_mode = fmi2Boolean::from(event);
            *terminate = fmi2Boolean::from(stop);
            Status::Ok
        })
    }
}

pub unsafe fn set_time<M: Model>(c: fmi2Component, t: fmi2Real) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetTime", |inst| {
            inst.log_call(&format!("fmi2SetTime({t})"));
            if let Err(s) = inst.check(Call::SetTime, "fmi2SetTime") {
                return s;
            }
            inst.set_time(t)
        })
    }
}

pub unsafe fn set_continuous_states<M: Model>(
    c: fmi2Component,
    x: *const fmi2Real,
    n: usize,
) -> fmi2Status {
    const F: &str = "fmi2SetContinuousStates";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(s) = inst.check(Call::SetContinuousStates, F) {
                return s;
            }
            let Some(x) = slice(x, n) else {
                return inst.fail(&format!("{F}: x is NULL"));
            };
            inst.set_continuous_states(x)
        })
    }
}

/// What a state-sized getter reads.
#[derive(Clone, Copy)]
pub enum StateVector {
    States,
    Derivatives,
    Nominals,
}

/// `fmi2GetContinuousStates`, `fmi2GetDerivatives`, `fmi2GetNominalsOfContinuousStates`.
pub unsafe fn get_state_vector<M: Model>(
    c: fmi2Component,
    what: StateVector,
    out: *mut fmi2Real,
    n: usize,
) -> fmi2Status {
    let (fname, call) = match what {
        StateVector::States => ("fmi2GetContinuousStates", Call::GetContinuous),
        StateVector::Derivatives => ("fmi2GetDerivatives", Call::GetContinuous),
        StateVector::Nominals => ("fmi2GetNominalsOfContinuousStates", Call::GetNominals),
    };
    unsafe {
        with_instance::<M>(c, fname, |inst| {
            if let Err(s) = inst.check(call, fname) {
                return s;
            }
            let Some(out) = slice_mut(out, n) else {
                return inst.fail(&format!("{fname}: the array is NULL"));
            };
            inst.get_vector(fname, out, |m| match what {
                StateVector::States => m.continuous_states(),
                StateVector::Derivatives => m.derivatives(),
                StateVector::Nominals => m.nominals(),
            })
        })
    }
}

/// `fmi2GetEventIndicators`: the models have none, so only `ni = 0` is valid.
pub unsafe fn get_event_indicators<M: Model>(c: fmi2Component, ni: usize) -> fmi2Status {
    const F: &str = "fmi2GetEventIndicators";
    unsafe {
        with_instance::<M>(c, F, |inst| {
            if let Err(s) = inst.check(Call::GetContinuous, F) {
                return s;
            }
            if ni != 0 {
                return inst.refuse(&format!(
                    "{F}: ni = {ni}, but the model has no event indicators"
                ));
            }
            Status::Ok
        })
    }
}

pub unsafe fn unsupported<M: Model>(c: fmi2Component, fname: &str, why: &str) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, fname, |inst| {
            inst.log(Status::Error, "logStatusError", &format!("{fname}: {why}"));
            Status::Error
        })
    }
}

pub unsafe fn get_status<M: Model>(c: fmi2Component, kind: fmi2StatusKind) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetStatus", |inst| {
            if let Err(s) = inst.check(Call::GetStatus, "fmi2GetStatus") {
                return s;
            }
            inst.log(
                Status::Discard,
                "logStatusDiscard",
                &format!(
                    "fmi2GetStatus: status kind {kind} is not available (no asynchronous doStep)"
                ),
            );
            Status::Discard
        })
    }
}

pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetRealStatus", |inst| {
            if let Err(s) = inst.check(Call::GetStatus, "fmi2GetRealStatus") {
                return s;
            }
            if value.is_null() {
                return inst.fail("fmi2GetRealStatus: value is NULL");
            }
            if kind == fmi2StatusKind_fmi2LastSuccessfulTime {
                *value = inst.last_successful_time();
                Status::Ok
            } else {
                inst.log(
                    Status::Discard,
                    "logStatusDiscard",
                    &format!("fmi2GetRealStatus: status kind {kind} is not a real status"),
                );
                Status::Discard
            }
        })
    }
}

pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetBooleanStatus", |inst| {
            if let Err(s) = inst.check(Call::GetStatus, "fmi2GetBooleanStatus") {
                return s;
            }
            if value.is_null() {
                return inst.fail("fmi2GetBooleanStatus: value is NULL");
            }
            if kind == fmi2StatusKind_fmi2Terminated {
                *value = fmi2Boolean::from(inst.terminated());
                Status::Ok
            } else {
                inst.log(
                    Status::Discard,
                    "logStatusDiscard",
                    &format!("fmi2GetBooleanStatus: status kind {kind} is not a boolean status"),
                );
                Status::Discard
            }
        })
    }
}

/// fmi2GetIntegerStatus / fmi2GetStringStatus: no such statuses exist for this FMU.
pub unsafe fn no_status<M: Model>(c: fmi2Component, fname: &str) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, fname, |inst| {
            if let Err(s) = inst.check(Call::GetStatus, fname) {
                return s;
            }
            inst.log(
                Status::Discard,
                "logStatusDiscard",
                &format!("{fname}: no status of this type is defined"),
            );
            Status::Discard
        })
    }
}

pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2GetFMUstate", |inst| {
            if let Err(s) = inst.check(Call::GetFmuState, "fmi2GetFMUstate") {
                return s;
            }
            if state.is_null() {
                return inst.fail("fmi2GetFMUstate: FMUstate is NULL");
            }
            let snap = inst.snapshot();
            if (*state).is_null() {
                *state = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            } else {
                // Re-use the master's previous state object (FMI 2.0 §2.1.8).
                *(*state as *mut Snapshot<M>) = snap;
            }
            inst.log(Status::Ok, "logEvents", "fmi2GetFMUstate: state stored");
            Status::Ok
        })
    }
}

pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SetFMUstate", |inst| {
            if state.is_null() {
                return inst.fail("fmi2SetFMUstate: FMUstate is NULL");
            }
            let snap = &*(state as *const Snapshot<M>);
            inst.restore(snap);
            inst.log(Status::Ok, "logEvents", "fmi2SetFMUstate: state restored");
            Status::Ok
        })
    }
}

pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2FreeFMUstate", |_inst| {
            if !state.is_null() && !(*state).is_null() {
                drop(Box::from_raw(*state as *mut Snapshot<M>));
                *state = std::ptr::null_mut();
            }
            Status::Ok
        })
    }
}

pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SerializedFMUstateSize", |inst| {
            if state.is_null() || size.is_null() {
                return inst.fail("fmi2SerializedFMUstateSize: FMUstate or size is NULL");
            }
            *size = Instance::<M>::serialize(&*(state as *const Snapshot<M>)).len();
            Status::Ok
        })
    }
}

pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    out: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2SerializeFMUstate", |inst| {
            if state.is_null() || out.is_null() {
                return inst.fail("fmi2SerializeFMUstate: FMUstate or serializedState is NULL");
            }
            let bytes = Instance::<M>::serialize(&*(state as *const Snapshot<M>));
            if size < bytes.len() {
                return inst.fail(&format!(
                    "fmi2SerializeFMUstate: buffer of {size} bytes, {} needed",
                    bytes.len()
                ));
            }
            std::ptr::copy_nonoverlapping(bytes.as_ptr(), out as *mut u8, bytes.len());
            Status::Ok
        })
    }
}

pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    unsafe {
        with_instance::<M>(c, "fmi2DeSerializeFMUstate", |inst| {
            let (Some(data), false) = (slice(bytes as *const u8, size), state.is_null()) else {
                return inst.fail("fmi2DeSerializeFMUstate: serializedState or FMUstate is NULL");
            };
            match inst.deserialize(data) {
                Ok(snap) => {
                    if (*state).is_null() {
                        *state = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
                    } else {
                        *(*state as *mut Snapshot<M>) = snap;
                    }
                    Status::Ok
                }
                // A bad byte string is the caller's input: report it, keep the instance usable.
                Err(e) => {
                    inst.log(
                        Status::Error,
                        "logStatusError",
                        &format!("fmi2DeSerializeFMUstate: {e}"),
                    );
                    Status::Error
                }
            }
        })
    }
}

/// Exports the complete FMI 2.0 co-simulation API for model type `$model` from a cdylib.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        mod fmi2_exports {
            use super::*;
            use $crate::fmi2::api;
            use $crate::fmi2::sys::*;
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
                api::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
                api::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                unsafe { api::set_debug_logging::<M>(c, on, n, cats) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                res: fmi2String,
                f: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging: fmi2Boolean,
            ) -> fmi2Component {
                unsafe { api::instantiate::<M>(name, ty, guid, res, f, visible, logging) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { api::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tol_defined: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    api::setup_experiment::<M>(c, tol_defined, tol, start, stop_defined, stop)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { api::enter_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { api::exit_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { api::terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { api::reset::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { api::get_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { api::get_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { api::get_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { api::get_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { api::set_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                unsafe { api::set_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                unsafe { api::set_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> fmi2Status {
                unsafe { api::set_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { api::get_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { api::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { api::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                unsafe { api::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                out: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                unsafe { api::serialize_fmu_state::<M>(c, s, out, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { api::deserialize_fmu_state::<M>(c, bytes, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                u: *const fmi2ValueReference,
                nu: usize,
                k: *const fmi2ValueReference,
                nk: usize,
                dk: *const fmi2Real,
                du: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { api::get_directional_derivative::<M>(c, u, nu, k, nk, dk, du) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    api::unsupported::<M>(
                        c,
                        "fmi2SetRealInputDerivatives",
                        "canInterpolateInputs is false",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _order: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe {
                    api::unsupported::<M>(
                        c,
                        "fmi2GetRealOutputDerivatives",
                        "maxOutputDerivativeOrder is 0",
                    )
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_prior: fmi2Boolean,
            ) -> fmi2Status {
                unsafe { api::do_step::<M>(c, t, h, no_prior) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe { api::cancel_step::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                _v: *mut fmi2Status,
            ) -> fmi2Status {
                unsafe { api::get_status::<M>(c, kind) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { api::get_real_status::<M>(c, kind, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { api::no_status::<M>(c, "fmi2GetIntegerStatus") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { api::get_boolean_status::<M>(c, kind, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { api::no_status::<M>(c, "fmi2GetStringStatus") }
            }

            // Model Exchange.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                use $crate::fmi2::instance::{Call, MachineState};
                let (call, state) = (Call::EnterEventMode, MachineState::EventMode);
                unsafe { api::enter_mode::<M>(c, "fmi2EnterEventMode", call, state) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                info: *mut fmi2EventInfo,
            ) -> fmi2Status {
                unsafe { api::new_discrete_states::<M>(c, info) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                use $crate::fmi2::instance::{Call, MachineState};
                let (call, state) = (
                    Call::EnterContinuousTimeMode,
                    MachineState::ContinuousTimeMode,
                );
                unsafe { api::enter_mode::<M>(c, "fmi2EnterContinuousTimeMode", call, state) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                no_set_state_prior: fmi2Boolean,
                enter_event_mode: *mut fmi2Boolean,
                terminate: *mut fmi2Boolean,
            ) -> fmi2Status {
                let _ = no_set_state_prior;
                unsafe { api::completed_integrator_step::<M>(c, enter_event_mode, terminate) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, t: fmi2Real) -> fmi2Status {
                unsafe { api::set_time::<M>(c, t) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                x: *const fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                unsafe { api::set_continuous_states::<M>(c, x, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                dx: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                unsafe { api::get_state_vector::<M>(c, api::StateVector::Derivatives, dx, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                _z: *mut fmi2Real,
                ni: usize,
            ) -> fmi2Status {
                unsafe { api::get_event_indicators::<M>(c, ni) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                unsafe { api::get_state_vector::<M>(c, api::StateVector::States, x, nx) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                nx: usize,
            ) -> fmi2Status {
                unsafe { api::get_state_vector::<M>(c, api::StateVector::Nominals, x, nx) }
            }
        }
    };
}
