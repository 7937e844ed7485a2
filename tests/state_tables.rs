//! The state-table tests, generated from the tables the FMUs check their calls against (one
//! per interface: `icedsection_fmi2::state_tables::{CO_SIMULATION, MODEL_EXCHANGE}`, FMI 2.0.5
//! §4.2.4 and §3.2.3; `icedsection_fmi3::state_table::TABLE`, FMI 3.0.2 §2.3, §3.2.1, §4.2.1):
//! for every model, every interface, every state an instance can be brought to and every
//! function of the table, a fresh instance in that state makes the call with valid arguments,
//! and the outcome must be what the cell says:
//!
//! * allowed: fmiOK (fmi2Discard for a status kind the FMU does not have, FMI 2.0.5 §4.2.3);
//!   in the error state ("values usable for debugging only") at least not refused by the
//!   table;
//! * a setter's cell allows some variables: a variable of those kinds is set, one of another
//!   kind is refused;
//! * not allowed: Error, logged as an illegal call (or as a function of the other interface),
//!   the machine state unchanged;
//! * a capability the FMUs do not declare: Error with the reason, in every state.

mod common;

use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use common::glue::Glue;
use icedsection::fmi::instance::{Instance, Interface, MachineState, Snapshot, StateVector};
use icedsection::fmi::state_table::{Allowed, Row, Settable, StateTable};
use icedsection::fmi::{Causality, Continuous, Start, VarType};
use icedsection::models::line::Line;
use icedsection::models::rotorcraft::TetheredRotorcraft;
use icedsection::models::section::Section;
use icedsection::models::span::Span;
use icedsection::models::suspension::Suspension;
use icedsection::models::tower::Tower;
use icedsection::models::wind::WindSource;
use icedsection::models::windfield::WindField;
use icedsection_fmi2::sys::{
    fmi2FMUstate, fmi2String, fmi2Type_fmi2CoSimulation, fmi2Type_fmi2ModelExchange,
};
use icedsection_fmi2::{api as fmi2, state_tables as tables2};
use icedsection_fmi3::sys::{fmi3Instance, fmi3Status, fmi3String};
use icedsection_fmi3::{api as fmi3, state_table as table3, TIME_VR};

const OK: i32 = 0;
const WARNING: i32 = 1;
const DISCARD: i32 = 2;
const ERROR: i32 = 3;

/// The tolerance the master gives in the setup of the experiment on the way to every state: it
/// differs from every model's rel_tol, so a co-simulation instance of an integrating model leaves
/// Initialization Mode with the warning that rel_tol has no effect (fmi2Warning / fmi3Warning).
const MASTER_TOLERANCE: Option<f64> = Some(1e-5);
const OVERRIDE_WARNING: &str = "has no effect: the master's tolerance";

/// The states an instance of each interface can be brought to, in the order they are reached.
const CO_SIMULATION_STATES: [MachineState; 6] = [
    MachineState::Instantiated,
    MachineState::InitializationMode,
    MachineState::StepComplete,
    MachineState::StepFailed,
    MachineState::Terminated,
    MachineState::Error,
];
const MODEL_EXCHANGE_STATES: [MachineState; 6] = [
    MachineState::Instantiated,
    MachineState::InitializationMode,
    MachineState::EventMode,
    MachineState::ContinuousTimeMode,
    MachineState::Terminated,
    MachineState::Error,
];

/// The states an instance passes through to reach `target` (the last is `target`).
fn path(interface: Interface, target: MachineState) -> Vec<MachineState> {
    use MachineState::*;
    let running = match interface {
        Interface::CoSimulation => vec![InitializationMode, StepComplete],
        Interface::ModelExchange => vec![InitializationMode, EventMode, ContinuousTimeMode],
    };
    match target {
        Instantiated => vec![],
        StepFailed | Terminated | Error => running.into_iter().chain([target]).collect(),
        _ => running
            .into_iter()
            .take_while(|s| *s != target)
            .chain([target])
            .collect(),
    }
}

/// Status getters whose fmi2Discard is the answer "this status kind is not available".
const DISCARDS_A_KIND: [&str; 3] = [
    "fmi2GetStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetStringStatus",
];

/// The first variable of type `ty` (an input, output, parameter or state; no derivative) that
/// `wanted` says yes to.
fn variable<M: Continuous>(ty: VarType, wanted: impl Fn(u32) -> bool) -> Option<u32> {
    let table = M::table();
    table
        .variables()
        .iter()
        .filter(|v| v.ty == ty)
        // The Enumerations are Integers in FMI 2.0 but FMI 3.0's Int64 variables: the Integer
        // (Int32) calls take a plain Integer; the Int64 ones are checked with empty requests.
        .filter(|v| v.enumeration.is_none())
        .filter(|v| v.causality != Causality::Local || table.states().contains(&v.vr))
        .map(|v| v.vr)
        .find(|&vr| wanted(vr))
}

/// True when a setter's `kinds` include variable `vr`.
fn settable<M: Continuous>(kinds: &[Settable], vr: u32) -> bool {
    let table = M::table();
    let v = table.find(vr).expect("a variable");
    kinds
        .iter()
        .any(|k| k.includes(v, table.states().contains(&vr)))
}

/// For a setter in a state: (a variable it may set, one it may not), of type `ty`.
fn set_targets<M: Continuous>(ty: VarType, cell: Allowed) -> (Option<u32>, Option<u32>) {
    match cell {
        Allowed::Variables(kinds) => (
            variable::<M>(ty, |vr| settable::<M>(kinds, vr)),
            variable::<M>(ty, |vr| !settable::<M>(kinds, vr)),
        ),
        _ => (None, variable::<M>(ty, |_| true)),
    }
}

/// A Real parameter with a start value: readable in every state getters are allowed in.
fn real_parameter<M: Continuous>() -> u32 {
    variable::<M>(VarType::Real, |vr| {
        let v = M::table().find(vr).unwrap();
        v.causality == Causality::Parameter && v.start != Start::None
    })
    .expect("every model has a Real parameter")
}

/// A parameter of type `ty` (for the Integer, Boolean and String getters), if the model has one.
fn parameter<M: Continuous>(ty: VarType) -> Vec<u32> {
    variable::<M>(ty, |vr| {
        M::table().find(vr).unwrap().causality == Causality::Parameter
    })
    .into_iter()
    .collect()
}

/// An Enumeration parameter (FMI 3.0's Int64 variables), if the model has one.
fn enumeration_parameter<M: Continuous>() -> Vec<u32> {
    M::table()
        .variables()
        .iter()
        .find(|v| v.enumeration.is_some() && v.causality == Causality::Parameter)
        .map(|v| v.vr)
        .into_iter()
        .collect()
}

/// The knowns and unknowns of a directional derivative: a state (or an input), an output or a
/// derivative.
fn derivative_args<M: Continuous>() -> (Vec<u32>, Vec<u32>) {
    let table = M::table();
    let known = table.states().first().copied().or_else(|| {
        variable::<M>(VarType::Real, |vr| {
            table.find(vr).unwrap().causality == Causality::Input
        })
    });
    (table.unknowns()[..1].to_vec(), known.into_iter().collect())
}

/// Arguments of an input-derivative call: the first Real input (none for a model without
/// inputs), order 1, derivative 0 (so that later calls on the instance see the inputs as set).
fn input_derivative_args<M: Continuous>() -> (Vec<u32>, Vec<i32>, Vec<f64>) {
    let table = M::table();
    let input = variable::<M>(VarType::Real, |vr| {
        table.find(vr).unwrap().causality == Causality::Input
    });
    let n = usize::from(input.is_some());
    (input.into_iter().collect(), vec![1; n], vec![0.0; n])
}

/// Arguments of an output-derivative call: the first Real output, order 1 (none for a model
/// whose outputs are explicit functions of time: it declares maxOutputDerivativeOrder 0).
fn output_derivative_args<M: Continuous>() -> (Vec<u32>, Vec<i32>) {
    let table = M::table();
    let output = variable::<M>(VarType::Real, |vr| {
        table.find(vr).unwrap().causality == Causality::Output
    })
    .filter(|_| !M::EXPLICIT_TIME);
    let n = usize::from(output.is_some());
    (output.into_iter().collect(), vec![1; n])
}

/// The current value of Real variable `vr` as the instance holds it (a state's from the state
/// vector).
fn current_real<M: Continuous>(inst: &Instance<M>, vr: u32) -> f64 {
    let states = M::table().states();
    match states.iter().position(|&s| s == vr) {
        Some(i) => inst.model().continuous_states()[i],
        None => inst.model().get_real(vr).unwrap(),
    }
}

/// A snapshot of the instance as a C state object (for the FMU-state functions).
fn state_object<M: Continuous>(inst: &Instance<M>) -> *mut c_void {
    Box::into_raw(Box::new(inst.snapshot())) as *mut c_void
}

/// Frees a state object made by [`state_object`] or returned by the FMU.
fn drop_state_object<M: Continuous>(s: *mut c_void) {
    if !s.is_null() {
        drop(unsafe { Box::from_raw(s as *mut Snapshot<M>) });
    }
}

/// What one call did: its status, the messages it logged, and the state before and after.
struct Outcome {
    status: i32,
    log: String,
    before: MachineState,
    after: MachineState,
}

/// Checks `outcome` of calling row `f` of `table` in state `s` against the cell.
fn judge(
    table: &StateTable,
    undeclared: Option<&str>,
    f: &str,
    interface: Interface,
    states: usize,
    outcome: &Outcome,
) -> Result<(), String> {
    let Outcome {
        status,
        log,
        before,
        after,
    } = outcome;
    let refused_by_table =
        log.contains("illegal call sequence") || log.contains("not a function of");
    if let Some(why) = undeclared {
        return if *status == ERROR && log.contains(why) && before == after {
            Ok(())
        } else {
            Err(format!("undeclared: status {status}, now {after:?}: {log}"))
        };
    }
    let cell = table.row(f).map_or(Allowed::No, |r| r.cell(*before));
    if !cell.permits(interface, states) {
        return if *status == ERROR && refused_by_table && before == after {
            Ok(())
        } else {
            Err(format!(
                "not allowed: status {status}, now {after:?}: {log}"
            ))
        };
    }
    // Leaving Initialization Mode in co-simulation with a master's tolerance that replaces
    // rel_tol: a success with a warning, logged, for the models that integrate (rel_tol).
    let warned = *status == WARNING
        && f.ends_with("ExitInitializationMode")
        && interface == Interface::CoSimulation
        && log.contains(OVERRIDE_WARNING);
    let fine = match before {
        MachineState::Error => !refused_by_table,
        _ => *status == OK || warned || (*status == DISCARD && DISCARDS_A_KIND.contains(&f)),
    };
    if fine {
        Ok(())
    } else {
        Err(format!(
            "allowed ({cell:?}): status {status}, now {after:?}: {log}"
        ))
    }
}

// ---------------------------------------------------------------------------------------------
// FMI 2.0
// ---------------------------------------------------------------------------------------------

/// An FMI 2.0 instance of model `M` of interface `interface`, brought to state `s` (None when it
/// cannot be: a discarded step needs an integrating model).
fn fmi2_in<M: Continuous>(interface: Interface, s: MachineState) -> Option<Glue<M>> {
    let me = interface == Interface::ModelExchange;
    let ty = if me {
        fmi2Type_fmi2ModelExchange
    } else {
        fmi2Type_fmi2CoSimulation
    };
    let g = Glue::<M>::try_new(ty).expect("instantiated");
    let budget = M::table().by_name("max_step_time").map(|v| v.vr);
    if s == MachineState::StepFailed {
        assert_eq!(g.set_real(budget?, 1e-12), OK);
    }
    for next in path(interface, s) {
        let status = match next {
            MachineState::InitializationMode => g.setup(MASTER_TOLERANCE, 0.0).max(g.enter()),
            MachineState::StepComplete | MachineState::EventMode => g.exit(),
            MachineState::ContinuousTimeMode => {
                g.new_discrete_states().0.max(g.continuous_time_mode())
            }
            MachineState::StepFailed => g.step(0.0, 1.0),
            MachineState::Terminated => g.terminate(),
            MachineState::Error if me => g.set_time(f64::NAN),
            MachineState::Error => g.step(5.0, 0.01),
            MachineState::Instantiated => unreachable!("the start"),
        };
        assert!(status <= ERROR, "{next:?}: {status}");
    }
    g.take_log();
    assert_eq!(g.instance().state, s, "could not reach {s:?}");
    Some(g)
}

/// Calls FMI 2.0 function `f` on `g` with valid arguments; `None` for the functions without an
/// instance (fmi2GetTypesPlatform, fmi2GetVersion, fmi2Instantiate) and fmi2FreeInstance (which
/// [`table_holds_for`] checks on its own).
fn fmi2_call<M: Continuous>(g: &Glue<M>, f: &str, cell: Allowed) -> Option<Vec<(i32, String)>> {
    let c = g.c;
    let inst = g.instance();
    let nx = M::table().number_of_states();
    let real = real_parameter::<M>();
    let (unknowns, knowns) = derivative_args::<M>();
    let st = |s: u32| s as i32;
    let status = unsafe {
        match f {
            "fmi2GetTypesPlatform" | "fmi2GetVersion" | "fmi2Instantiate" | "fmi2FreeInstance" => {
                return None
            }
            "fmi2SetDebugLogging" => st(fmi2::set_debug_logging::<M>(c, 1, 0, null())),
            "fmi2SetupExperiment" => g.setup(MASTER_TOLERANCE, 0.0),
            "fmi2EnterInitializationMode" => g.enter(),
            "fmi2ExitInitializationMode" => g.exit(),
            "fmi2Terminate" => g.terminate(),
            "fmi2Reset" => g.reset(),
            "fmi2GetReal" => g.get_real(real).0,
            "fmi2GetInteger" | "fmi2GetBoolean" | "fmi2GetString" => {
                let ty = match f {
                    "fmi2GetInteger" => VarType::Integer,
                    "fmi2GetBoolean" => VarType::Boolean,
                    _ => VarType::String,
                };
                let vrs = parameter::<M>(ty);
                let n = vrs.len();
                match ty {
                    VarType::Integer => st(fmi2::get_integer::<M>(c, vrs.as_ptr(), n, &mut [0][0])),
                    VarType::Boolean => st(fmi2::get_boolean::<M>(c, vrs.as_ptr(), n, &mut [0][0])),
                    _ => st(fmi2::get_string::<M>(c, vrs.as_ptr(), n, &mut [null()][0])),
                }
            }
            "fmi2SetReal" | "fmi2SetInteger" | "fmi2SetBoolean" | "fmi2SetString" => {
                return Some(setter_calls::<M, _>(g, setter_type(f), cell));
            }
            "fmi2GetFMUstate" => {
                let (s, state) = g.get_state();
                drop_state_object::<M>(state);
                s
            }
            "fmi2SetFMUstate" => {
                let state = state_object(inst);
                let s = g.set_state(state);
                drop_state_object::<M>(state);
                s
            }
            "fmi2FreeFMUstate" => {
                let mut state: fmi2FMUstate = state_object(inst);
                let s = st(fmi2::free_fmu_state::<M>(c, &mut state));
                drop_state_object::<M>(state);
                s
            }
            "fmi2SerializedFMUstateSize" | "fmi2SerializeFMUstate" => {
                let state = state_object(inst);
                let mut size = 0;
                let mut s = st(fmi2::serialized_fmu_state_size::<M>(c, state, &mut size));
                if f == "fmi2SerializeFMUstate" {
                    let n = Instance::<M>::serialize(&inst.snapshot()).len();
                    let mut bytes = vec![0 as c_char; n];
                    s = st(fmi2::serialize_fmu_state::<M>(
                        c,
                        state,
                        bytes.as_mut_ptr(),
                        n,
                    ));
                }
                drop_state_object::<M>(state);
                s
            }
            "fmi2DeSerializeFMUstate" => {
                let bytes = Instance::<M>::serialize(&inst.snapshot());
                let (s, state) = g.deserialize(&bytes);
                drop_state_object::<M>(state);
                s
            }
            "fmi2GetDirectionalDerivative" => {
                g.directional(&unknowns, &knowns, &vec![1.0; knowns.len()])
                    .0
            }
            "fmi2SetRealInputDerivatives" => {
                let (vrs, orders, values) = input_derivative_args::<M>();
                let vrs = (vrs.as_ptr(), vrs.len());
                st(fmi2::set_real_input_derivatives::<M>(
                    c,
                    vrs,
                    orders.as_ptr(),
                    values.as_ptr(),
                ))
            }
            "fmi2GetRealOutputDerivatives" => {
                let (vrs, orders) = output_derivative_args::<M>();
                let mut out = vec![0.0; vrs.len()];
                let vrs = (vrs.as_ptr(), vrs.len());
                st(fmi2::get_real_output_derivatives::<M>(
                    c,
                    vrs,
                    orders.as_ptr(),
                    out.as_mut_ptr(),
                ))
            }
            "fmi2CancelStep" => st(fmi2::undeclared::<M>(c, f)),
            "fmi2DoStep" => g.step(inst.model().time(), 0.01),
            "fmi2GetStatus"
            | "fmi2GetRealStatus"
            | "fmi2GetIntegerStatus"
            | "fmi2GetBooleanStatus"
            | "fmi2GetStringStatus" => fmi2_status::<M>(c, f),
            "fmi2EnterEventMode" => g.event_mode(),
            "fmi2NewDiscreteStates" => g.new_discrete_states().0,
            "fmi2EnterContinuousTimeMode" => g.continuous_time_mode(),
            "fmi2CompletedIntegratorStep" => g.completed_integrator_step().0,
            "fmi2SetTime" => g.set_time(inst.model().time()),
            "fmi2SetContinuousStates" => g.set_states(&inst.model().continuous_states()),
            "fmi2GetEventIndicators" => g.event_indicators(0),
            "fmi2GetContinuousStates" => g.state_vector(StateVector::States, nx).0,
            "fmi2GetDerivatives" => g.state_vector(StateVector::Derivatives, nx).0,
            "fmi2GetNominalsOfContinuousStates" => g.state_vector(StateVector::Nominals, nx).0,
            other => panic!("no call for {other}: a row the test does not know"),
        }
    };
    Some(vec![(status, g.take_log())])
}

/// One status getter: fmi2LastSuccessfulTime for the Real one, fmi2Terminated for the Boolean
/// one, fmi2DoStepStatus / fmi2PendingStatus (not available: Discard) for the others.
fn fmi2_status<M: Continuous>(c: *mut c_void, f: &str) -> i32 {
    let (mut status, mut real, mut int, mut boolean) = (0, 0.0, 0, 0);
    let mut string: fmi2String = null();
    let s = unsafe {
        match f {
            "fmi2GetStatus" => fmi2::get_status::<M, _>(c, f, 0, &mut status, |_, _| None),
            "fmi2GetRealStatus" => {
                fmi2::get_status::<M, _>(c, f, 2, &mut real, |i, _| Some(i.last_successful_time()))
            }
            "fmi2GetIntegerStatus" => fmi2::get_status::<M, _>(c, f, 0, &mut int, |_, _| None),
            "fmi2GetBooleanStatus" => {
                fmi2::get_status::<M, _>(c, f, 3, &mut boolean, |i, _| Some(i.terminated() as i32))
            }
            _ => fmi2::get_status::<M, _>(c, f, 1, &mut string, |_, _| None),
        }
    };
    s as i32
}

// ---------------------------------------------------------------------------------------------
// FMI 3.0
// ---------------------------------------------------------------------------------------------

/// The FMI 3.0 logger: keeps the messages.
unsafe extern "C" fn keep3(
    env: *mut c_void,
    _status: fmi3Status,
    _category: fmi3String,
    message: fmi3String,
) {
    let log = unsafe { &*(env as *const Mutex<Vec<String>>) };
    let text = unsafe { CStr::from_ptr(message) }.to_string_lossy();
    log.lock().unwrap().push(text.into_owned());
}

/// An FMI 3.0 instance driven through the ABI layer's functions.
struct Fmi3<M: Continuous> {
    c: fmi3Instance,
    log: Box<Mutex<Vec<String>>>,
    _model: std::marker::PhantomData<M>,
}

impl<M: Continuous> Fmi3<M> {
    fn new(interface: Interface) -> Self {
        let log = Box::new(Mutex::new(Vec::new()));
        let name = CString::new("table").unwrap();
        let token = CString::new(M::table().info.guid).unwrap();
        let resources =
            CString::new(format!("{}/fmu/resources/", env!("CARGO_MANIFEST_DIR"))).unwrap();
        let env = &*log as *const Mutex<Vec<String>> as *mut c_void;
        let c = unsafe {
            fmi3::instantiate::<M>(
                (name.as_ptr(), token.as_ptr(), resources.as_ptr()),
                false,
                (env, Some(keep3)),
                interface,
                false,
            )
        };
        assert!(!c.is_null());
        Self {
            c,
            log,
            _model: std::marker::PhantomData,
        }
    }
    fn instance(&self) -> &Instance<M> {
        unsafe { &*(self.c as *const Instance<M>) }
    }
    fn take_log(&self) -> String {
        std::mem::take(&mut *self.log.lock().unwrap()).join("\n")
    }
    fn st(s: fmi3Status) -> i32 {
        s as i32
    }
    fn enter(&self) -> i32 {
        self.enter_with(None)
    }
    fn enter_with(&self, tolerance: Option<f64>) -> i32 {
        Self::st(unsafe { fmi3::enter_initialization_mode::<M>(self.c, tolerance, 0.0, None) })
    }
    fn exit(&self) -> i32 {
        Self::st(unsafe { fmi3::exit_initialization_mode::<M>(self.c) })
    }
    fn do_step(&self, t: f64, h: f64) -> i32 {
        let (mut a, mut b, mut e, mut last) = (false, false, false, 0.0);
        Self::st(unsafe { fmi3::do_step::<M>(self.c, t, h, [&mut a, &mut b, &mut e], &mut last) })
    }
    fn update_discrete_states(&self) -> i32 {
        let mut flags = [false; 5];
        let mut next = 0.0;
        let [a, b, c, d, e] = flags.each_mut().map(|p| p as *mut bool);
        Self::st(unsafe { fmi3::update_discrete_states::<M>(self.c, [a, b, c, d, e], &mut next) })
    }
    fn enter_mode(&self, f: &str, s: MachineState) -> i32 {
        Self::st(unsafe { fmi3::enter_mode::<M>(self.c, f, s) })
    }
    fn set_float64(&self, vrs: &[u32], v: &[f64]) -> i32 {
        Self::st(unsafe {
            fmi3::set_float64::<M>(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len())
        })
    }
    fn set_int32(&self, vrs: &[u32], v: &[i32]) -> i32 {
        Self::st(unsafe {
            fmi3::set_int32::<M>(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr(), v.len())
        })
    }
    fn get_float64(&self, vrs: &[u32]) -> (i32, Vec<f64>) {
        let mut v = vec![f64::NAN; vrs.len()];
        let s = unsafe {
            fmi3::get_float64::<M>(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
        };
        (Self::st(s), v)
    }
    fn set_time(&self, t: f64) -> i32 {
        Self::st(unsafe { fmi3::set_time::<M>(self.c, t) })
    }
}

impl<M: Continuous> Drop for Fmi3<M> {
    fn drop(&mut self) {
        unsafe { fmi3::free_instance::<M>(self.c) };
    }
}

fn fmi3_in<M: Continuous>(interface: Interface, s: MachineState) -> Option<Fmi3<M>> {
    let me = interface == Interface::ModelExchange;
    let i = Fmi3::<M>::new(interface);
    if s == MachineState::StepFailed {
        return None; // FMI 3.0 has no such state: a discarded step stays in Step Mode.
    }
    for next in path(interface, s) {
        match next {
            MachineState::InitializationMode => assert_eq!(i.enter_with(MASTER_TOLERANCE), OK),
            MachineState::StepComplete | MachineState::EventMode => {
                assert!(matches!(i.exit(), OK | WARNING), "{}", i.take_log())
            }
            MachineState::ContinuousTimeMode => {
                assert_eq!(i.update_discrete_states(), OK);
                assert_eq!(i.enter_mode("fmi3EnterContinuousTimeMode", next), OK);
            }
            MachineState::Terminated => {
                assert_eq!(Fmi3::<M>::st(unsafe { fmi3::terminate::<M>(i.c) }), OK)
            }
            MachineState::Error if me => assert_eq!(i.set_time(f64::NAN), ERROR),
            MachineState::Error => assert_eq!(i.do_step(5.0, 0.01), ERROR),
            MachineState::Instantiated | MachineState::StepFailed => unreachable!("not on a path"),
        }
    }
    i.take_log();
    assert_eq!(i.instance().state, s, "could not reach {s:?}");
    Some(i)
}

fn fmi3_call<M: Continuous>(i: &Fmi3<M>, f: &str, cell: Allowed) -> Option<Vec<(i32, String)>> {
    let c = i.c;
    let inst = i.instance();
    let nx = M::table().number_of_states();
    let real = real_parameter::<M>();
    let (unknowns, knowns) = derivative_args::<M>();
    let st = Fmi3::<M>::st;
    let status = unsafe {
        match f {
            "fmi3GetVersion"
            | "fmi3InstantiateModelExchange"
            | "fmi3InstantiateCoSimulation"
            | "fmi3InstantiateScheduledExecution"
            | "fmi3FreeInstance" => return None,
            "fmi3SetDebugLogging" => st(fmi3::set_debug_logging::<M>(c, true, 0, null())),
            "fmi3Reset" => st(fmi3::reset::<M>(c)),
            "fmi3GetFMUState" => {
                let mut state = null_mut();
                let s = st(fmi3::get_fmu_state::<M>(c, &mut state));
                drop_state_object::<M>(state);
                s
            }
            "fmi3SetFMUState" => {
                let state = state_object(inst);
                let s = st(fmi3::set_fmu_state::<M>(c, state));
                drop_state_object::<M>(state);
                s
            }
            "fmi3FreeFMUState" => {
                let mut state = state_object(inst);
                let s = st(fmi3::free_fmu_state::<M>(c, &mut state));
                drop_state_object::<M>(state);
                s
            }
            "fmi3SerializedFMUStateSize" | "fmi3SerializeFMUState" => {
                let state = state_object(inst);
                let mut size = 0;
                let mut s = st(fmi3::serialized_fmu_state_size::<M>(c, state, &mut size));
                if f == "fmi3SerializeFMUState" {
                    let n = Instance::<M>::serialize(&inst.snapshot()).len();
                    let mut bytes = vec![0u8; n];
                    s = st(fmi3::serialize_fmu_state::<M>(
                        c,
                        state,
                        bytes.as_mut_ptr(),
                        n,
                    ));
                }
                drop_state_object::<M>(state);
                s
            }
            "fmi3DeserializeFMUState" => {
                let bytes = Instance::<M>::serialize(&inst.snapshot());
                let mut state = null_mut();
                let s = st(fmi3::deserialize_fmu_state::<M>(
                    c,
                    bytes.as_ptr(),
                    bytes.len(),
                    &mut state,
                ));
                drop_state_object::<M>(state);
                s
            }
            "fmi3EnterInitializationMode" => i.enter_with(MASTER_TOLERANCE),
            "fmi3ExitInitializationMode" => i.exit(),
            "fmi3EnterEventMode" => i.enter_mode(f, MachineState::EventMode),
            "fmi3Terminate" => st(fmi3::terminate::<M>(c)),
            // The independent variable with a parameter: FMI 3.0.2 §2.4.7.4, in every state
            // getters are allowed in.
            "fmi3GetFloat64" => i.get_float64(&[real, TIME_VR]).0,
            "fmi3GetInt32" => {
                let vrs = parameter::<M>(VarType::Integer);
                st(fmi3::get_int32::<M>(
                    c,
                    vrs.as_ptr(),
                    vrs.len(),
                    &mut [0][0],
                    vrs.len(),
                ))
            }
            "fmi3GetInt64" => {
                let vrs = enumeration_parameter::<M>();
                st(fmi3::get_int64::<M>(
                    c,
                    vrs.as_ptr(),
                    vrs.len(),
                    &mut [0][0],
                    vrs.len(),
                ))
            }
            // The state rules of the Int64 setter with an empty request (its values' rules are
            // those of the Integer setter it shares, tested through fmi3SetInt32).
            "fmi3SetInt64" => st(fmi3::set_int64::<M>(c, null(), 0, null(), 0)),
            "fmi3GetBoolean" => {
                let vrs = parameter::<M>(VarType::Boolean);
                st(fmi3::get_boolean::<M>(
                    c,
                    vrs.as_ptr(),
                    vrs.len(),
                    &mut [false][0],
                    vrs.len(),
                ))
            }
            "fmi3GetString" => {
                let vrs = parameter::<M>(VarType::String);
                st(fmi3::get_string::<M>(
                    c,
                    vrs.as_ptr(),
                    vrs.len(),
                    &mut [null()][0],
                    vrs.len(),
                ))
            }
            "fmi3SetFloat64" | "fmi3SetInt32" | "fmi3SetBoolean" | "fmi3SetString" => {
                return Some(setter_calls::<M, _>(i, setter_type(f), cell));
            }
            // Types (and clocks) the FMUs have no variables of: an empty request.
            f if NO_VARIABLES.contains(&f) => st(fmi3::no_variables_of_type::<M>(c, f, null(), 0)),
            "fmi3GetDirectionalDerivative" | "fmi3GetAdjointDerivative" => {
                let adjoint = f == "fmi3GetAdjointDerivative";
                let seed = vec![
                    1.0;
                    if adjoint {
                        unknowns.len()
                    } else {
                        knowns.len()
                    }
                ];
                let mut out = vec![
                    0.0;
                    if adjoint {
                        knowns.len()
                    } else {
                        unknowns.len()
                    }
                ];
                st(fmi3::derivative::<M>(
                    c,
                    adjoint,
                    (unknowns.as_ptr(), unknowns.len()),
                    (knowns.as_ptr(), knowns.len()),
                    (seed.as_ptr(), seed.len()),
                    (out.as_mut_ptr(), out.len()),
                ))
            }
            f if table3::TABLE.undeclared(f).is_some() => st(fmi3::undeclared::<M>(c, f)),
            "fmi3GetOutputDerivatives" => {
                let (vrs, orders) = output_derivative_args::<M>();
                let mut out = vec![0.0; vrs.len()];
                st(fmi3::get_output_derivatives::<M>(
                    c,
                    (vrs.as_ptr(), vrs.len()),
                    orders.as_ptr(),
                    (out.as_mut_ptr(), out.len()),
                ))
            }
            "fmi3UpdateDiscreteStates" => i.update_discrete_states(),
            "fmi3EnterContinuousTimeMode" => i.enter_mode(f, MachineState::ContinuousTimeMode),
            "fmi3EnterStepMode" => st(fmi3::enter_step_mode::<M>(c)),
            "fmi3CompletedIntegratorStep" => {
                let (mut a, mut b) = (false, false);
                st(fmi3::completed_integrator_step::<M>(c, &mut a, &mut b))
            }
            "fmi3SetTime" => i.set_time(inst.model().time()),
            "fmi3SetContinuousStates" => {
                let x = inst.model().continuous_states();
                st(fmi3::set_continuous_states::<M>(c, x.as_ptr(), x.len()))
            }
            "fmi3GetContinuousStateDerivatives"
            | "fmi3GetContinuousStates"
            | "fmi3GetNominalsOfContinuousStates" => {
                let what = match f {
                    "fmi3GetContinuousStates" => StateVector::States,
                    "fmi3GetContinuousStateDerivatives" => StateVector::Derivatives,
                    _ => StateVector::Nominals,
                };
                let mut v = vec![0.0; nx];
                st(fmi3::state_vector::<M>(c, what, v.as_mut_ptr(), nx))
            }
            "fmi3GetEventIndicators" => st(fmi3::get_event_indicators::<M>(c, 0)),
            "fmi3GetNumberOfContinuousStates" | "fmi3GetNumberOfEventIndicators" => {
                let mut n = 0;
                st(fmi3::number_of::<M>(
                    c,
                    f == "fmi3GetNumberOfContinuousStates",
                    &mut n,
                ))
            }
            "fmi3DoStep" => i.do_step(inst.model().time(), 0.01),
            other => panic!("no call for {other}: a row the test does not know"),
        }
    };
    Some(vec![(status, i.take_log())])
}

/// The FMI 3.0 accessors of types the FMUs have no variables of (the exports route them to
/// `no_variables_of_type`); Int64 holds the Enumerations.
const NO_VARIABLES: &[&str] = &[
    "fmi3GetFloat32",
    "fmi3SetFloat32",
    "fmi3GetInt8",
    "fmi3SetInt8",
    "fmi3GetUInt8",
    "fmi3SetUInt8",
    "fmi3GetInt16",
    "fmi3SetInt16",
    "fmi3GetUInt16",
    "fmi3SetUInt16",
    "fmi3GetUInt32",
    "fmi3SetUInt32",
    "fmi3GetUInt64",
    "fmi3SetUInt64",
    "fmi3GetBinary",
    "fmi3SetBinary",
    "fmi3GetClock",
    "fmi3SetClock",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
];

// ---------------------------------------------------------------------------------------------
// One harness for both versions
// ---------------------------------------------------------------------------------------------

/// An instance of model `M` driven through one version's ABI layer.
trait Driver<M: Continuous>: Sized {
    /// A fresh instance of `interface` brought to state `s` (None when it cannot be).
    fn reach(interface: Interface, s: MachineState) -> Option<Self>;
    fn instance(&self) -> &Instance<M>;
    fn take_log(&self) -> String;
    /// Calls `f` with valid arguments: (status, log) per call made; None for the functions
    /// without an instance.
    fn call(&self, f: &str, cell: Allowed) -> Option<Vec<(i32, String)>>;
    /// The version's setter of type `ty` on `vrs`, each set to its current value.
    fn set(&self, ty: VarType, vrs: &[u32]) -> i32;
    /// The version's free instance.
    fn free(self);
}

/// The variable type of a setter's name.
fn setter_type(f: &str) -> VarType {
    if f.ends_with("Real") || f.ends_with("Float64") {
        VarType::Real
    } else if f.ends_with("Integer") || f.ends_with("Int32") {
        VarType::Integer
    } else if f.ends_with("Boolean") {
        VarType::Boolean
    } else {
        VarType::String
    }
}

/// A setter's calls in a state: a variable of the kinds the cell allows (an empty call when the
/// model has none), then, for a cell that allows some kinds, a variable of another kind.
fn setter_calls<M: Continuous, D: Driver<M>>(
    d: &D,
    ty: VarType,
    cell: Allowed,
) -> Vec<(i32, String)> {
    let (yes, no) = set_targets::<M>(ty, cell);
    let first: Vec<u32> = yes.into_iter().collect();
    let mut calls = vec![(d.set(ty, &first), d.take_log())];
    if let (Allowed::Variables(_), Some(vr)) = (cell, no) {
        calls.push((d.set(ty, &[vr]), d.take_log()));
    }
    calls
}

/// Every row of `table` (and `foreign` rows of the other interface) in every state of
/// `interface`, on fresh instances: the number of calls checked, or the first that is not as
/// the table says.
fn table_holds_for<M: Continuous, D: Driver<M>>(
    interface: Interface,
    table: &StateTable,
    foreign: &[&Row],
    version: &str,
) -> Result<usize, String> {
    let states: &[MachineState] = match interface {
        Interface::CoSimulation => &CO_SIMULATION_STATES,
        Interface::ModelExchange => &MODEL_EXCHANGE_STATES,
    };
    let rows: Vec<&Row> = table.rows().iter().chain(foreign.iter().copied()).collect();
    let model = M::table().info.model_identifier;
    let mut calls = 0;
    for &s in states {
        for row in &rows {
            let Some(d) = D::reach(interface, s) else {
                break;
            };
            let f = row.function;
            let cell = table.row(f).map_or(Allowed::No, |r| r.cell(s));
            if f.ends_with("FreeInstance") {
                assert_eq!(cell, Allowed::Yes, "{f} in {s:?}");
                d.free();
                continue;
            }
            let Some(statuses) = d.call(f, cell) else {
                continue;
            };
            for (k, (status, log)) in statuses.into_iter().enumerate() {
                calls += 1;
                let after = d.instance().state;
                let outcome = Outcome {
                    status,
                    log,
                    before: s,
                    after,
                };
                // A setter's second call sets a variable of another kind than the cell's.
                let result = if k == 1 {
                    let refused = status == ERROR
                        && outcome.log.contains("cannot be set in state")
                        && after == s;
                    refused.then_some(()).ok_or_else(|| {
                        format!(
                            "a variable the cell excludes: status {status}: {}",
                            outcome.log
                        )
                    })
                } else {
                    let states = M::table().number_of_states();
                    let undeclared = table.row(f).and(table.undeclared(f));
                    judge(table, undeclared, f, interface, states, &outcome)
                };
                result.map_err(|e| format!("{model} {version} {interface:?} {f} in {s:?}: {e}"))?;
            }
        }
    }
    Ok(calls)
}

impl<M: Continuous> Driver<M> for Glue<M> {
    fn reach(interface: Interface, s: MachineState) -> Option<Self> {
        fmi2_in(interface, s)
    }
    fn instance(&self) -> &Instance<M> {
        Glue::instance(self)
    }
    fn take_log(&self) -> String {
        Glue::take_log(self)
    }
    fn call(&self, f: &str, cell: Allowed) -> Option<Vec<(i32, String)>> {
        fmi2_call(self, f, cell)
    }
    fn set(&self, ty: VarType, vrs: &[u32]) -> i32 {
        let (c, inst, n) = (self.c, Glue::instance(self), vrs.len());
        let m = inst.model();
        let status = unsafe {
            match ty {
                VarType::Real => {
                    let v: Vec<f64> = vrs.iter().map(|&r| current_real(inst, r)).collect();
                    fmi2::set_real::<M>(c, vrs.as_ptr(), n, v.as_ptr())
                }
                VarType::Integer => {
                    let v: Vec<i32> = vrs.iter().map(|&r| m.get_integer(r).unwrap()).collect();
                    fmi2::set_integer::<M>(c, vrs.as_ptr(), n, v.as_ptr())
                }
                VarType::Boolean => {
                    let v: Vec<i32> = vrs
                        .iter()
                        .map(|&r| m.get_boolean(r).unwrap() as i32)
                        .collect();
                    fmi2::set_boolean::<M>(c, vrs.as_ptr(), n, v.as_ptr())
                }
                VarType::String => {
                    let v: Vec<CString> = vrs
                        .iter()
                        .map(|&r| c_string(m.get_string(r).unwrap()))
                        .collect();
                    let p: Vec<fmi2String> = v.iter().map(|s| s.as_ptr()).collect();
                    fmi2::set_string::<M>(c, vrs.as_ptr(), n, p.as_ptr())
                }
            }
        };
        status as i32
    }
    fn free(self) {
        unsafe { fmi2::free_instance::<M>(self.c) };
        std::mem::forget(self);
    }
}

impl<M: Continuous> Driver<M> for Fmi3<M> {
    fn reach(interface: Interface, s: MachineState) -> Option<Self> {
        fmi3_in(interface, s)
    }
    fn instance(&self) -> &Instance<M> {
        Fmi3::instance(self)
    }
    fn take_log(&self) -> String {
        Fmi3::take_log(self)
    }
    fn call(&self, f: &str, cell: Allowed) -> Option<Vec<(i32, String)>> {
        fmi3_call(self, f, cell)
    }
    fn set(&self, ty: VarType, vrs: &[u32]) -> i32 {
        let (c, inst, n) = (self.c, Fmi3::instance(self), vrs.len());
        let m = inst.model();
        let status = unsafe {
            match ty {
                VarType::Real => {
                    let v: Vec<f64> = vrs.iter().map(|&r| current_real(inst, r)).collect();
                    fmi3::set_float64::<M>(c, vrs.as_ptr(), n, v.as_ptr(), n)
                }
                VarType::Integer => {
                    let v: Vec<i32> = vrs.iter().map(|&r| m.get_integer(r).unwrap()).collect();
                    fmi3::set_int32::<M>(c, vrs.as_ptr(), n, v.as_ptr(), n)
                }
                VarType::Boolean => {
                    let v: Vec<bool> = vrs.iter().map(|&r| m.get_boolean(r).unwrap()).collect();
                    fmi3::set_boolean::<M>(c, vrs.as_ptr(), n, v.as_ptr(), n)
                }
                VarType::String => {
                    let v: Vec<CString> = vrs
                        .iter()
                        .map(|&r| c_string(m.get_string(r).unwrap()))
                        .collect();
                    let p: Vec<fmi3String> = v.iter().map(|s| s.as_ptr()).collect();
                    fmi3::set_string::<M>(c, vrs.as_ptr(), n, p.as_ptr(), n)
                }
            }
        };
        status as i32
    }
    fn free(self) {
        drop(self);
    }
}

fn c_string(s: String) -> CString {
    CString::new(s).expect("no NUL in a variable's value")
}

/// Every model through every interface's table.
fn every_table_holds_for<M: Continuous>() -> usize {
    let mut calls = 0;
    for interface in [Interface::CoSimulation, Interface::ModelExchange] {
        // FMI 2.0: the other interface's functions are refused as "not a function" of this one
        // (fmi2GetStatus in Model Exchange, fmi2GetDerivatives in co-simulation).
        let (table, other) = match interface {
            Interface::CoSimulation => (&tables2::CO_SIMULATION, &tables2::MODEL_EXCHANGE),
            Interface::ModelExchange => (&tables2::MODEL_EXCHANGE, &tables2::CO_SIMULATION),
        };
        let foreign: Vec<&Row> = other
            .rows()
            .iter()
            .filter(|r| table.row(r.function).is_none())
            .collect();
        let fmi2 = table_holds_for::<M, Glue<M>>(interface, table, &foreign, "FMI 2.0");
        calls += fmi2.unwrap_or_else(|e| panic!("{e}"));
        let fmi3 = table_holds_for::<M, Fmi3<M>>(interface, &table3::TABLE, &[], "FMI 3.0");
        calls += fmi3.unwrap_or_else(|e| panic!("{e}"));
    }
    eprintln!("{}: {calls} calls", M::table().info.model_identifier);
    calls
}

#[test]
fn every_registered_model_follows_every_state_table() {
    macro_rules! each {
        ($(($key:literal, $model:ty)),* $(,)?) => {
            $( assert!(every_table_holds_for::<$model>() > 500, "{}", $key); )*
        };
    }
    icedsection::models::registered_models!(each);
}

/// Runs `check` for each model of the registry (crates/models/src/registry.rs; a stable macro
/// cannot take its list, so `for_every_model_covers_the_registry` keeps the two equal).
macro_rules! for_every_model {
    ($check:ident) => {
        $check::<Section>();
        $check::<Span>();
        $check::<Tower>();
        $check::<WindSource>();
        $check::<TetheredRotorcraft>();
        $check::<WindField>();
        $check::<Suspension>();
        $check::<Line>();
    };
}

#[test]
fn for_every_model_covers_the_registry() {
    static LISTED: Mutex<Vec<&str>> = Mutex::new(Vec::new());
    fn record<M: Continuous>() {
        LISTED
            .lock()
            .unwrap()
            .push(M::table().info.model_identifier);
    }
    for_every_model!(record);
    let mut listed = LISTED.lock().unwrap().clone();
    let mut registered: Vec<&str> = icedsection::models::registry::models()
        .iter()
        .map(|m| m.info.model_identifier)
        .collect();
    listed.sort_unstable();
    registered.sort_unstable();
    assert_eq!(
        listed, registered,
        "for_every_model! lists other models than the registry"
    );
}

/// The paths to the states above give the master's tolerance: the tables' runs include the
/// warning of issue 21 (a master tolerance replacing rel_tol, co-simulation only), and here it is
/// what each interface says on leaving Initialization Mode, with the state it leaves for.
fn master_tolerance_warning<M: Continuous>() {
    let integrates = M::table().by_name("rel_tol").is_some();
    let expected = |interface| {
        if integrates && interface == Interface::CoSimulation {
            WARNING
        } else {
            OK
        }
    };
    for interface in [Interface::CoSimulation, Interface::ModelExchange] {
        let g = fmi2_in::<M>(interface, MachineState::InitializationMode).unwrap();
        assert_eq!(g.exit(), expected(interface), "{interface:?}");
        let log = g.take_log();
        assert_eq!(
            log.contains(OVERRIDE_WARNING),
            expected(interface) == WARNING,
            "{log}"
        );
        assert!(matches!(
            g.instance().state,
            MachineState::StepComplete | MachineState::EventMode
        ));
        let i = fmi3_in::<M>(interface, MachineState::InitializationMode).unwrap();
        assert_eq!(i.exit(), expected(interface), "{interface:?}");
        let log = i.take_log();
        assert_eq!(
            log.contains(OVERRIDE_WARNING),
            expected(interface) == WARNING,
            "{log}"
        );
    }
}

#[test]
fn leaving_initialization_with_a_master_tolerance_warns_in_co_simulation() {
    for_every_model!(master_tolerance_warning);
}

// ---------------------------------------------------------------------------------------------
// The review's findings (issue 23), one test each, over every model.
// ---------------------------------------------------------------------------------------------

/// Finding 1: FMI 3.0.2 §2.4.7.4: the independent variable is read with fmi3GetFloat64, and it is the
/// time the instance is at, in co-simulation and Model Exchange.
fn time_is_read_with_get_float64<M: Continuous>() {
    let cs = fmi3_in::<M>(Interface::CoSimulation, MachineState::StepComplete).unwrap();
    assert_eq!(cs.get_float64(&[TIME_VR]), (OK, vec![0.0]));
    assert_eq!(cs.do_step(0.0, 0.01), OK);
    assert_eq!(
        cs.get_float64(&[TIME_VR]),
        (OK, vec![0.01]),
        "{}",
        cs.take_log()
    );
    let me = fmi3_in::<M>(Interface::ModelExchange, MachineState::ContinuousTimeMode).unwrap();
    assert_eq!(me.set_time(0.25), OK);
    assert_eq!(me.get_float64(&[TIME_VR]), (OK, vec![0.25]));
    // Before initialisation only start values can be read: a calculated output is refused.
    let fresh = Fmi3::<M>::new(Interface::CoSimulation);
    let output = variable::<M>(VarType::Real, |vr| {
        M::table().find(vr).unwrap().causality == Causality::Output
    });
    let (s, _) = fresh.get_float64(&[output.unwrap()]);
    assert_eq!(s, ERROR);
    assert!(fresh.take_log().contains("no value before initialisation"));
}

#[test]
fn fmi3_time_is_read_with_get_float64() {
    for_every_model!(time_is_read_with_get_float64);
}

/// Finding 2: The review's sequence on CableSpan: a mode count set in Initialization Mode, a refused
/// call, then the amplitudes read: no internal error, the new modes read 0 until the state has
/// them. Through FMI 2.0 co-simulation and Model Exchange, and with a refused value that moves the
/// instance to the error state, where the getters still answer.
#[test]
fn span_mode_count_and_state_agree_after_a_refused_call() {
    use icedsection::models::span::variables::vr;
    for ty in [fmi2Type_fmi2CoSimulation, fmi2Type_fmi2ModelExchange] {
        for refused in [(vr::F_A, 1.0), (vr::LENGTH, -1.0)] {
            let g = Glue::<Span>::try_new(ty).unwrap();
            assert_eq!(g.setup(None, 0.0).max(g.enter()), OK);
            assert_eq!(g.get_real(vr::Q_OUT).0, OK);
            assert_eq!(g.set_integer(vr::N_OUT, 7), OK);
            assert_eq!(g.set_real(refused.0, refused.1), ERROR);
            for k in 0..10 {
                let (s, v) = g.get_real(vr::Q_OUT + k);
                assert_eq!(s, OK, "q_out_{}: {}", k + 1, g.take_log());
                assert!(v.is_finite());
            }
            assert!(!g.take_log().contains("internal error"));
        }
    }
    // FMI 3.0, both interfaces: the refused output leaves Initialization Mode as it was, and
    // the amplitudes read as before, the new modes 0.
    for interface in [Interface::CoSimulation, Interface::ModelExchange] {
        let i = Fmi3::<Span>::new(interface);
        assert_eq!(i.enter(), OK);
        let (s, before) = i.get_float64(&[vr::Q_OUT]);
        assert_eq!(s, OK);
        assert_eq!(i.set_int32(&[vr::N_OUT], &[7]), OK, "{}", i.take_log());
        assert_eq!(i.set_float64(&[vr::F_A], &[1.0]), ERROR);
        assert!(i.take_log().contains("F_A_X"));
        assert_eq!(i.instance().state, MachineState::InitializationMode);
        let vrs: Vec<u32> = (0..10).map(|k| vr::Q_OUT + k).collect();
        let (s, q) = i.get_float64(&vrs);
        assert_eq!(s, OK, "{interface:?}: {}", i.take_log());
        assert_eq!(q[0], before[0]);
        assert!(q[6..].iter().all(|&v| v == 0.0), "{q:?}");
        assert_eq!(i.exit(), OK, "{}", i.take_log());
        assert!(!i.take_log().contains("internal error"));
    }
}

/// Finding 3: FMI 2.0.5 §3.2.3, FMI 3.0.2 §2.3.3: the derivatives in Initialization Mode, from the initial
/// state the parameters give, equal to the der(·) variables read there.
fn derivatives_in_initialization_mode<M: Continuous>() {
    let table = M::table();
    let nx = table.number_of_states();
    let g = Glue::<M>::model_exchange();
    // A state away from rest where the model has an initial-value parameter.
    if let Some(v) = table.variables().iter().find(|v| {
        v.name.ends_with("0") && v.ty == VarType::Real && v.causality == Causality::Parameter
    }) {
        assert_eq!(g.set_real(v.vr, 0.01), OK, "{}", v.name);
    }
    assert_eq!(g.setup(None, 0.0).max(g.enter()), OK);
    let (s, dx) = g.state_vector(StateVector::Derivatives, nx);
    assert_eq!(s, OK, "{}", g.take_log());
    let (s, x) = g.state_vector(StateVector::States, nx);
    assert_eq!(s, OK);
    for (i, &state) in table.states().iter().enumerate() {
        let der = table
            .variables()
            .iter()
            .find(|v| v.derivative_of == Some(state))
            .unwrap();
        assert_eq!(g.get_real(der.vr), (OK, dx[i]), "{}", der.name);
        assert_eq!(g.get_real(state), (OK, x[i]), "{}", table.name(state));
    }
    // The initialised instance starts where Initialization Mode said.
    assert_eq!(g.exit(), OK);
    assert_eq!(g.state_vector(StateVector::States, nx), (OK, x));
    let i3 = fmi3_in::<M>(Interface::ModelExchange, MachineState::InitializationMode).unwrap();
    let mut d3 = vec![0.0; nx];
    let s = unsafe { fmi3::state_vector::<M>(i3.c, StateVector::Derivatives, d3.as_mut_ptr(), nx) };
    assert_eq!(s as i32, OK, "{}", i3.take_log());
}

#[test]
fn derivatives_are_given_in_initialization_mode() {
    for_every_model!(derivatives_in_initialization_mode);
}

/// Finding 4: A continuous state set with fmi2SetReal in Continuous-Time Mode (FMI 2.0.5 §3.2.3,
/// condition 5) and with fmi3SetFloat64 in Continuous-Time and Event Mode (FMI 3.0.2 §3.2.1 and
/// §2.3.5, fmi-standard issue 1952 / PR 1956): the state vector has it. FMI 2.0 Event Mode does
/// not allow it: refused, and the instance goes on.
fn states_set_by_value_reference<M: Continuous>() {
    let table = M::table();
    let Some(&state) = table.states().first() else {
        return;
    };
    let nx = table.number_of_states();
    let g = fmi2_in::<M>(Interface::ModelExchange, MachineState::EventMode).unwrap();
    assert_eq!(g.set_real(state, 0.003), ERROR);
    assert!(g.take_log().contains("cannot be set in state EventMode"));
    assert_eq!(g.new_discrete_states().0.max(g.continuous_time_mode()), OK);
    assert_eq!(g.set_real(state, 0.003), OK, "{}", g.take_log());
    let (s, x) = g.state_vector(StateVector::States, nx);
    assert_eq!((s, x[0]), (OK, 0.003));
    assert_eq!(g.state_vector(StateVector::Derivatives, nx).0, OK);
    for mode in [MachineState::EventMode, MachineState::ContinuousTimeMode] {
        let i = fmi3_in::<M>(Interface::ModelExchange, mode).unwrap();
        assert_eq!(i.set_float64(&[state], &[0.004]), OK, "{}", i.take_log());
        assert_eq!(i.get_float64(&[state]), (OK, vec![0.004]));
    }
    // Not in co-simulation, where states are no inputs.
    let cs = fmi3_in::<M>(Interface::CoSimulation, MachineState::StepComplete).unwrap();
    assert_eq!(cs.set_float64(&[state], &[0.004]), ERROR);
    assert_eq!(cs.instance().state, MachineState::StepComplete);
}

#[test]
fn continuous_states_are_set_by_value_reference_where_the_tables_allow() {
    for_every_model!(states_set_by_value_reference);
}

/// Finding 5: FMI 2.0.5 §3.2.3 and §4.2.4, condition 7: in the error state the state vectors, the
/// directional derivative and the FMU state are given (values for debugging).
fn error_state_getters<M: Continuous>() {
    let nx = M::table().number_of_states();
    let g = fmi2_in::<M>(Interface::ModelExchange, MachineState::Error).unwrap();
    for what in [
        StateVector::States,
        StateVector::Derivatives,
        StateVector::Nominals,
    ] {
        assert_eq!(g.state_vector(what, nx).0, OK, "{what:?}: {}", g.take_log());
    }
    assert_eq!(g.event_indicators(0), OK);
    let (unknowns, knowns) = derivative_args::<M>();
    let seed = vec![1.0; knowns.len()];
    assert_eq!(
        g.directional(&unknowns, &knowns, &seed).0,
        OK,
        "{}",
        g.take_log()
    );
    let (s, state) = g.get_state();
    assert_eq!(s, OK);
    g.free_state(state);
    // fmi2GetFMUstate in co-simulation's error state too (FMI 2.0.5 §4.2.4).
    let cs = fmi2_in::<M>(Interface::CoSimulation, MachineState::Error).unwrap();
    let (s, state) = cs.get_state();
    assert_eq!(s, OK, "{}", cs.take_log());
    assert!(!state.is_null());
    cs.free_state(state);
}

#[test]
fn getters_answer_in_the_error_state() {
    for_every_model!(error_state_getters);
}

/// Finding 6: fmi2GetStatus is a co-simulation function: Error on a Model Exchange instance, whatever
/// its state.
fn get_status_refused_in_model_exchange<M: Continuous>() {
    for s in MODEL_EXCHANGE_STATES {
        let g = fmi2_in::<M>(Interface::ModelExchange, s).unwrap();
        assert_eq!(fmi2_status::<M>(g.c, "fmi2GetStatus"), ERROR, "{s:?}");
        assert!(g
            .take_log()
            .contains("not a function of the ModelExchange interface"));
        assert_eq!(g.instance().state, s);
    }
}

#[test]
fn get_status_is_refused_in_model_exchange() {
    for_every_model!(get_status_refused_in_model_exchange);
}

/// Finding 7: A getter refused straight after instantiation leaves the caller's buffer alone.
fn refused_getter_leaves_the_buffer<M: Continuous>() {
    let g = Glue::<M>::new();
    let vr = real_parameter::<M>();
    let mut v = [1234.5];
    let s = unsafe { fmi2::get_real::<M>(g.c, &vr, 1, v.as_mut_ptr()) };
    assert_eq!((s as i32, v), (ERROR, [1234.5]));
}

#[test]
fn a_refused_getter_leaves_the_callers_buffer() {
    for_every_model!(refused_getter_leaves_the_buffer);
}

/// Finding 8: The wall-clock budget of one step: a step past max_step_time is discarded with a message
/// naming the budget (a tiny budget makes it fast). FMI 2.0: stepFailed, the last successful
/// time the step's start; FMI 3.0: still Step Mode (fmi3Discard: "the same state as before").
fn step_over_budget<M: Continuous>() {
    let Some(budget) = M::table().by_name("max_step_time").map(|v| v.vr) else {
        return;
    };
    let g = Glue::<M>::new();
    assert_eq!(g.set_real(budget, 1e-12), OK);
    assert_eq!(g.initialise(0.0), OK);
    assert_eq!(g.step(0.0, 1.0), DISCARD);
    let log = g.take_log();
    assert!(
        log.contains("wall-clock budget max_step_time = 0.000000000001 s"),
        "{log}"
    );
    assert_eq!(g.instance().state, MachineState::StepFailed);
    assert_eq!(g.instance().last_successful_time(), 0.0);
    let i = Fmi3::<M>::new(Interface::CoSimulation);
    assert_eq!(i.set_float64(&[budget], &[1e-12]), OK);
    assert_eq!(i.enter().max(i.exit()), OK);
    assert_eq!(i.do_step(0.0, 1.0), DISCARD);
    assert_eq!(i.instance().state, MachineState::StepComplete);
    assert_eq!(i.get_float64(&[TIME_VR]), (OK, vec![0.0]));
}

#[test]
fn a_step_over_its_wall_clock_budget_is_discarded() {
    for_every_model!(step_over_budget);
}

/// Finding 8, the review's case: CableSpan with an unbounded step count and a wind that makes the step
/// stiff (U = 1e8) is stopped by the budget, not by the step count.
#[test]
fn span_with_unbounded_steps_stops_at_its_budget() {
    use icedsection::models::span::variables::vr;
    let g = Glue::<Span>::new();
    assert_eq!(g.set_integer(vr::MAX_STEPS, i32::MAX), OK);
    assert_eq!(g.set_real(vr::MAX_STEP_TIME, 0.2), OK);
    assert_eq!(g.initialise(0.0), OK);
    assert_eq!(g.set_real(vr::U, 1e8), OK, "{}", g.take_log());
    assert_eq!(g.step(0.0, 0.02), DISCARD);
    assert!(g.take_log().contains("max_step_time = 0.2 s"));
}
