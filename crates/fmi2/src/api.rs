//! The FMI 2.0 C API (co-simulation and Model Exchange), generic over the model: each function
//! converts its C arguments and calls the FMI core's [`Instance`] under its own FMI 2.0 name,
//! inside `catch_unwind` ([`abi::with_instance`]), so no panic ever crosses the C boundary.
//! [`crate::export_fmi2!`] instantiates these with their `#[no_mangle]` names.

#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, CString};

use icedsection_fmi::abi::{self, c_str, slice, slice_mut, with_instance};
use icedsection_fmi::instance::{Interface, LogSink, MachineState, StateVector, Status};
use icedsection_fmi::{Continuous, Instance, VarType};

use crate::state_tables;
use crate::sys::*;

pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// FMI message strings treat `#` as the start of a value-reference escape: double it.
fn escape_message(msg: &str) -> CString {
    let escaped = msg.replace('#', "##").replace('\0', " ");
    CString::new(escaped).expect("NUL bytes removed")
}

/// The logger of `fmi2Instantiate`'s callbacks (copied: the caller's struct need not outlive the
/// call). The message is passed as the format string itself ('%' doubled), so loggers that print
/// the format without expanding varargs (e.g. some Python masters) still show the right text.
fn sink(functions: *const fmi2CallbackFunctions) -> Option<LogSink> {
    if functions.is_null() {
        return None;
    }
    // SAFETY: checked non-null; the caller promises a valid struct.
    let f = unsafe { &*functions };
    let (logger, env) = (f.logger?, f.componentEnvironment);
    Some(Box::new(
        move |status: Status, name: &str, category: &str, msg: &str| {
            let (name, cat) = (escape_message(name), escape_message(category));
            let text = escape_message(&msg.replace('%', "%%"));
            // SAFETY: NUL-terminated strings that outlive the call; no conversion specifiers.
            unsafe {
                logger(
                    env,
                    name.as_ptr(),
                    status.raw(),
                    cat.as_ptr(),
                    text.as_ptr(),
                )
            };
        },
    ))
}

pub unsafe fn instantiate<M: Continuous>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    const F: &str = "fmi2Instantiate";
    abi::instantiate(|| {
        let name = unsafe { c_str(instance_name) }.unwrap_or("");
        let resources =
            unsafe { c_str(resource_location) }.and_then(icedsection_fmi::uri::file_uri_to_path);
        let (interface, table) = if fmu_type == fmi2Type_fmi2ModelExchange {
            (Interface::ModelExchange, &state_tables::MODEL_EXCHANGE)
        } else {
            (Interface::CoSimulation, &state_tables::CO_SIMULATION)
        };
        let info = M::table().info;
        let inst = Instance::<M>::new(
            name,
            resources,
            sink(functions),
            logging_on != 0,
            interface,
            table,
        );
        let refused = |msg: String| {
            inst.refuse(&msg);
            None
        };
        if name.is_empty() {
            return refused(format!("{F}: instanceName is empty"));
        }
        if fmu_type != fmi2Type_fmi2CoSimulation && fmu_type != fmi2Type_fmi2ModelExchange {
            return refused(format!(
                "{F}: {} does not support fmuType = {fmu_type} (it supports Model Exchange (0) \
                 and co-simulation (1))",
                info.model_identifier
            ));
        }
        let given = unsafe { c_str(guid) }.unwrap_or("");
        if given != info.guid {
            return refused(format!(
                "{F}: fmuGUID '{given}' does not match '{}'",
                info.guid
            ));
        }
        inst.log_call(&format!("{F}(instanceName = '{name}')"));
        Some(inst)
    })
}

pub unsafe fn free_instance<M: Continuous>(c: fmi2Component) {
    unsafe { abi::free_instance::<M>(c) }
}

/// Runs `body` on the instance and returns its status as an fmi2Status.
unsafe fn call<M: Continuous>(
    c: fmi2Component,
    f: &str,
    body: impl FnOnce(&mut Instance<M>) -> Status,
) -> fmi2Status {
    unsafe { with_instance::<M>(c, f, body) }.raw()
}

pub unsafe fn set_debug_logging<M: Continuous>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    unsafe {
        call::<M>(c, F, |inst| {
            abi::set_debug_logging(inst, F, logging_on != 0, (categories, n))
        })
    }
}

pub unsafe fn setup_experiment<M: Continuous>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetupExperiment";
    let tolerance = (tolerance_defined != 0).then_some(tolerance);
    let stop = (stop_defined != 0).then_some(stop);
    unsafe {
        call::<M>(c, F, |inst| {
            inst.setup_experiment(F, tolerance, start, stop)
        })
    }
}

pub unsafe fn enter_initialization_mode<M: Continuous>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2EnterInitializationMode";
    unsafe { call::<M>(c, F, |inst| inst.enter_initialization_mode(F)) }
}

pub unsafe fn exit_initialization_mode<M: Continuous>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2ExitInitializationMode";
    unsafe { call::<M>(c, F, |inst| inst.exit_initialization_mode(F)) }
}

pub unsafe fn terminate<M: Continuous>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2Terminate";
    unsafe { call::<M>(c, F, |inst| inst.terminate(F)) }
}

pub unsafe fn reset<M: Continuous>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2Reset";
    unsafe { call::<M>(c, F, |inst| inst.reset(F)) }
}

/// A getter: `get` reads the values into the master's array.
unsafe fn getter<M: Continuous, T>(
    c: fmi2Component,
    f: &str,
    args: (*const fmi2ValueReference, usize, *mut T),
    get: impl FnOnce(&mut Instance<M>, &[u32], &mut [T]) -> Status,
) -> fmi2Status {
    unsafe { call::<M>(c, f, |inst| abi::read_into(inst, f, args, get)) }
}

/// A setter: `set` writes the master's values.
unsafe fn setter<M: Continuous, T>(
    c: fmi2Component,
    f: &str,
    args: (*const fmi2ValueReference, usize, *const T),
    set: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> Status,
) -> fmi2Status {
    unsafe { call::<M>(c, f, |inst| abi::write_from(inst, f, args, set)) }
}

pub unsafe fn get_real<M: Continuous>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetReal";
    unsafe {
        getter::<M, _>(c, F, (vr, n, value), |inst, vrs, out| {
            inst.get_real(F, vrs, out, None)
        })
    }
}

pub unsafe fn get_integer<M: Continuous>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2GetInteger";
    unsafe {
        getter::<M, _>(c, F, (vr, n, value), |inst, vrs, out| {
            inst.get(F, vrs, out, |m, r| m.get_integer(r))
        })
    }
}

pub unsafe fn get_boolean<M: Continuous>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBoolean";
    unsafe {
        getter::<M, _>(c, F, (vr, n, value), |inst, vrs, out| {
            inst.get(F, vrs, out, |m, r| m.get_boolean(r).map(fmi2Boolean::from))
        })
    }
}

pub unsafe fn get_string<M: Continuous>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2GetString";
    unsafe {
        getter::<M, _>(c, F, (vr, n, value), |inst, vrs, out| {
            abi::get_strings(inst, F, vrs, out)
        })
    }
}

pub unsafe fn set_real<M: Continuous>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetReal";
    unsafe {
        setter::<M, _>(c, F, (vr, n, value), |inst, vrs, vals| {
            inst.set(F, VarType::Real, vrs, vals, |m, r, v| m.set_real(r, v))
        })
    }
}

pub unsafe fn set_integer<M: Continuous>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    const F: &str = "fmi2SetInteger";
    unsafe {
        setter::<M, _>(c, F, (vr, n, value), |inst, vrs, vals| {
            inst.set(F, VarType::Integer, vrs, vals, |m, r, v| {
                m.set_integer(r, v)
            })
        })
    }
}

pub unsafe fn set_boolean<M: Continuous>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2SetBoolean";
    unsafe {
        setter::<M, _>(c, F, (vr, n, value), |inst, vrs, vals| {
            inst.set(F, VarType::Boolean, vrs, vals, |m, r, v| {
                m.set_boolean(r, v != 0)
            })
        })
    }
}

pub unsafe fn set_string<M: Continuous>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetString";
    unsafe {
        setter::<M, _>(c, F, (vr, n, value), |inst, vrs, vals| {
            abi::set_strings(inst, F, vrs, vals)
        })
    }
}

pub unsafe fn do_step<M: Continuous>(c: fmi2Component, t: fmi2Real, h: fmi2Real) -> fmi2Status {
    const F: &str = "fmi2DoStep";
    unsafe { call::<M>(c, F, |inst| inst.do_step(F, t, h)) }
}

pub unsafe fn set_real_input_derivatives<M: Continuous>(
    c: fmi2Component,
    vrs: (*const fmi2ValueReference, usize),
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    unsafe {
        call::<M>(c, F, |inst| {
            abi::set_input_derivatives(inst, F, vrs, order, value)
        })
    }
}

pub unsafe fn get_real_output_derivatives<M: Continuous>(
    c: fmi2Component,
    vrs: (*const fmi2ValueReference, usize),
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    unsafe {
        call::<M>(c, F, |inst| {
            abi::output_derivatives(inst, F, vrs, order, (value, vrs.1))
        })
    }
}

/// A function for a capability the FMU does not declare ([`abi::undeclared`]).
pub unsafe fn undeclared<M: Continuous>(c: fmi2Component, f: &str) -> fmi2Status {
    unsafe { call::<M>(c, f, |inst| abi::undeclared(inst, f)) }
}

pub unsafe fn get_directional_derivative<M: Continuous>(
    c: fmi2Component,
    (unknowns, n_unknown): (*const fmi2ValueReference, usize),
    (knowns, n_known): (*const fmi2ValueReference, usize),
    seed: *const fmi2Real,
    out: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    unsafe {
        call::<M>(c, F, |inst| {
            let (Some(u), Some(k), Some(dk), Some(du)) = (
                slice(unknowns, n_unknown),
                slice(knowns, n_known),
                slice(seed, n_known),
                slice_mut(out, n_unknown),
            ) else {
                return inst.fail(&format!("{F}: an array argument is NULL"));
            };
            inst.directional_derivative(F, u, k, dk, du)
        })
    }
}

/// `fmi2GetStatus` and the typed status getters: `fmi2LastSuccessfulTime` (Real) and
/// `fmi2Terminated` (Boolean) exist, every other kind is Discard (no asynchronous doStep).
pub unsafe fn get_status<M: Continuous, T>(
    c: fmi2Component,
    f: &str,
    kind: fmi2StatusKind,
    value: *mut T,
    read: impl FnOnce(&Instance<M>, fmi2StatusKind) -> Option<T>,
) -> fmi2Status {
    unsafe {
        call::<M>(c, f, |inst| {
            if let Err(s) = inst.check(f) {
                return s;
            }
            if value.is_null() {
                return inst.fail(&format!("{f}: value is NULL"));
            }
            match read(inst, kind) {
                Some(v) => {
                    *value = v;
                    Status::Ok
                }
                None => inst.discard(&format!("{f}: status kind {kind} is not available")),
            }
        })
    }
}

pub unsafe fn get_fmu_state<M: Continuous>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    unsafe { call::<M>(c, F, |inst| abi::get_fmu_state(inst, F, s)) }
}

pub unsafe fn set_fmu_state<M: Continuous>(c: fmi2Component, s: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    unsafe { call::<M>(c, F, |inst| abi::set_fmu_state(inst, F, s)) }
}

pub unsafe fn free_fmu_state<M: Continuous>(c: fmi2Component, s: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    unsafe { call::<M>(c, F, |inst| abi::free_fmu_state(inst, F, s)) }
}

pub unsafe fn serialized_fmu_state_size<M: Continuous>(
    c: fmi2Component,
    s: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    unsafe { call::<M>(c, F, |inst| abi::serialized_size(inst, F, s, size)) }
}

pub unsafe fn serialize_fmu_state<M: Continuous>(
    c: fmi2Component,
    s: fmi2FMUstate,
    out: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    unsafe {
        call::<M>(c, F, |inst| {
            abi::serialize(inst, F, s, out as *mut u8, size)
        })
    }
}

pub unsafe fn deserialize_fmu_state<M: Continuous>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    s: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    unsafe {
        call::<M>(c, F, |inst| {
            abi::deserialize(inst, F, bytes as *const u8, size, s)
        })
    }
}

/// `fmi2EnterEventMode`, `fmi2EnterContinuousTimeMode`.
pub unsafe fn enter_mode<M: Continuous>(
    c: fmi2Component,
    f: &str,
    state: MachineState,
) -> fmi2Status {
    unsafe { call::<M>(c, f, |inst| inst.enter_mode(f, state)) }
}

/// `fmi2NewDiscreteStates`: no discrete states and no events.
pub unsafe fn new_discrete_states<M: Continuous>(
    c: fmi2Component,
    info: *mut fmi2EventInfo,
) -> fmi2Status {
    const F: &str = "fmi2NewDiscreteStates";
    unsafe {
        call::<M>(c, F, |inst| {
            if info.is_null() {
                return inst.fail(&format!("{F}: fmi2EventInfo is NULL"));
            }
            let status = inst.update_discrete_states(F);
            if status == Status::Ok {
                // SAFETY: non-null, the master's struct.
                *info = fmi2EventInfo {
                    newDiscreteStatesNeeded: 0,
                    terminateSimulation: 0,
                    nominalsOfContinuousStatesChanged: 0,
                    valuesOfContinuousStatesChanged: 0,
                    nextEventTimeDefined: 0,
                    nextEventTime: 0.0,
                };
            }
            status
        })
    }
}

pub unsafe fn completed_integrator_step<M: Continuous>(
    c: fmi2Component,
    enter_event_mode: *mut fmi2Boolean,
    terminate: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2CompletedIntegratorStep";
    unsafe {
        call::<M>(c, F, |inst| {
            abi::completed_integrator_step(inst, F, enter_event_mode, terminate)
        })
    }
}

pub unsafe fn set_time<M: Continuous>(c: fmi2Component, t: fmi2Real) -> fmi2Status {
    const F: &str = "fmi2SetTime";
    unsafe { call::<M>(c, F, |inst| inst.set_time(F, t)) }
}

pub unsafe fn set_continuous_states<M: Continuous>(
    c: fmi2Component,
    x: *const fmi2Real,
    n: usize,
) -> fmi2Status {
    const F: &str = "fmi2SetContinuousStates";
    unsafe { call::<M>(c, F, |inst| abi::set_continuous_states(inst, F, (x, n))) }
}

/// `fmi2GetContinuousStates`, `fmi2GetDerivatives`, `fmi2GetNominalsOfContinuousStates`.
pub unsafe fn get_state_vector<M: Continuous>(
    c: fmi2Component,
    what: StateVector,
    out: *mut fmi2Real,
    n: usize,
) -> fmi2Status {
    let f = match what {
        StateVector::States => "fmi2GetContinuousStates",
        StateVector::Derivatives => "fmi2GetDerivatives",
        StateVector::Nominals => "fmi2GetNominalsOfContinuousStates",
    };
    unsafe { call::<M>(c, f, |inst| abi::state_vector(inst, f, what, (out, n))) }
}

pub unsafe fn get_event_indicators<M: Continuous>(c: fmi2Component, ni: usize) -> fmi2Status {
    const F: &str = "fmi2GetEventIndicators";
    unsafe { call::<M>(c, F, |inst| inst.get_event_indicators(F, ni)) }
}
