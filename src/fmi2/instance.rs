//! An FMU instance: the FMI 2.0 co-simulation state machine, status handling and logging around a
//! [`Model`]. Physics-free; the C entry points in [`super::api`] only convert arguments.

use std::ffi::CString;

use super::sys::{
    fmi2CallbackFunctions, fmi2ComponentEnvironment, fmi2Status, fmi2Status_fmi2Discard,
    fmi2Status_fmi2Error, fmi2Status_fmi2OK, fmi2Status_fmi2Warning,
};

use super::bytes::{seal, unseal, ByteReader, ByteWriter};
use super::model::{
    check_through_setters, find_variable, non_finite_outputs, Causality, Model, ModelError, Phase,
    Start, StepError, VarType, LOG_CATEGORIES,
};
use crate::solver::check_tolerance;

/// The smallest communication step accepted at time `t`: 1024 ε max(|t|, 1), well above the
/// integrator's own floor of 4 ε max(|t|, 1) (so that t + h is a distinct time and the step has room
/// for rejected internal steps). Shorter steps are refused with fmi2Error, the instance usable.
pub fn min_step(t: f64) -> f64 {
    1024.0 * f64::EPSILON * t.abs().max(1.0)
}

/// Status codes, mirroring fmi2Status.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
}

impl Status {
    pub fn raw(self) -> fmi2Status {
        match self {
            Status::Ok => fmi2Status_fmi2OK,
            Status::Warning => fmi2Status_fmi2Warning,
            Status::Discard => fmi2Status_fmi2Discard,
            Status::Error => fmi2Status_fmi2Error,
        }
    }
}

/// States of FMI 2.0: co-simulation §4.2.4 (Fig. 10) and Model Exchange §3.2.3 (Fig. 6).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MachineState {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
    Error,
    EventMode,
    ContinuousTimeMode,
}

impl MachineState {
    /// True for the states an instance of `interface` can be in.
    fn belongs_to(self, interface: Interface) -> bool {
        use MachineState::*;
        match self {
            StepComplete | StepFailed => interface == Interface::CoSimulation,
            EventMode | ContinuousTimeMode => interface == Interface::ModelExchange,
            Instantiated | InitializationMode | Terminated | Error => true,
        }
    }
}

/// The interface an instance was created for (`fmi2Instantiate`'s fmuType).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

impl MachineState {
    fn code(self) -> u32 {
        self as u32
    }
    fn from_code(c: u32) -> Option<Self> {
        use MachineState::*;
        [
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
            Error,
            EventMode,
            ContinuousTimeMode,
        ]
        .into_iter()
        .find(|s| s.code() == c)
    }
}

/// Which calls are legal in which state (after the Reference-FMUs' masks).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    DoStep,
    GetFmuState,
    SetFmuState,
    GetStatus,
    GetDirectionalDerivative,
    // Model Exchange only.
    EnterEventMode,
    NewDiscreteStates,
    EnterContinuousTimeMode,
    CompletedIntegratorStep,
    SetTime,
    SetContinuousStates,
    /// fmi2GetContinuousStates, fmi2GetDerivatives, fmi2GetEventIndicators.
    GetContinuous,
    GetNominals,
}

impl Call {
    fn allowed(self, s: MachineState) -> bool {
        use MachineState::*;
        match self {
            Call::SetupExperiment | Call::EnterInitializationMode => s == Instantiated,
            Call::ExitInitializationMode => s == InitializationMode,
            Call::Terminate => {
                matches!(
                    s,
                    StepComplete | StepFailed | EventMode | ContinuousTimeMode
                )
            }
            Call::Reset => true,
            Call::Get => !matches!(s, Instantiated),
            Call::Set => matches!(
                s,
                Instantiated | InitializationMode | StepComplete | EventMode | ContinuousTimeMode
            ),
            Call::DoStep => s == StepComplete,
            // FMI 2.0 §2.1.3 (fmi2Error): a simulation may be restarted with fmi2SetFMUstate "if
            // fmi2GetFMUstate was called before in non-erroneous state": a state taken in the
            // Error state is not one to restart from, so it is refused there. (The Reference-FMUs
            // seem to allow it only because they move to Terminated, not Error, on an error.)
            Call::GetFmuState => !matches!(s, Error),
            Call::SetFmuState => true,
            Call::GetStatus => matches!(s, StepComplete | StepFailed | Terminated),
            // FMI 2.0 Table 3.2.3 and §4.2.4: at communication points, and in every ME mode.
            Call::GetDirectionalDerivative => !matches!(s, Instantiated | Error),
            Call::EnterEventMode | Call::SetTime => matches!(s, EventMode | ContinuousTimeMode),
            Call::NewDiscreteStates | Call::EnterContinuousTimeMode => s == EventMode,
            Call::CompletedIntegratorStep | Call::SetContinuousStates => s == ContinuousTimeMode,
            Call::GetContinuous => {
                matches!(
                    s,
                    InitializationMode | EventMode | ContinuousTimeMode | Terminated
                )
            }
            Call::GetNominals => !matches!(s, Error),
        }
    }

    /// Calls of the Model Exchange interface only.
    fn model_exchange_only(self) -> bool {
        matches!(
            self,
            Call::EnterEventMode
                | Call::NewDiscreteStates
                | Call::EnterContinuousTimeMode
                | Call::CompletedIntegratorStep
                | Call::SetTime
                | Call::SetContinuousStates
                | Call::GetContinuous
                | Call::GetNominals
        )
    }
}

/// The master's logger as the interface calls it: (status, instance name, category, message).
pub type LogSink = Box<dyn Fn(Status, &str, &str, &str)>;

/// The FMI 2.0 logger of `fmi2Instantiate`'s callbacks (copied: the caller's struct need not
/// outlive the call). FMI 2.0 messages are format strings with `#` escapes: both are escaped.
fn fmi2_sink(logger: super::sys::fmi2CallbackLogger, env: fmi2ComponentEnvironment) -> LogSink {
    Box::new(move |status, name, category, msg| {
        let Some(logger) = logger else { return };
        let name = escape_message(name);
        let cat = escape_message(category);
        // The message is the format string itself ('%' doubled), so loggers that print the format
        // without expanding varargs (e.g. some Python masters) still show the right text.
        let text = escape_message(&msg.replace('%', "%%"));
        // SAFETY: all strings are NUL-terminated and outlive the call; no conversion specifiers.
        unsafe {
            logger(
                env,
                name.as_ptr(),
                status.raw(),
                cat.as_ptr(),
                text.as_ptr(),
            )
        };
    })
}

/// A snapshot made by `fmi2GetFMUstate`.
#[derive(Clone)]
pub struct Snapshot<M: Model> {
    model: M,
    state: MachineState,
    last_successful_time: f64,
}

/// One FMU instance. Owns everything it uses: instances never share mutable state.
pub struct Instance<M: Model> {
    pub name: String,
    pub interface: Interface,
    model: M,
    resources: Option<std::path::PathBuf>,
    pub state: MachineState,
    sink: Option<LogSink>,
    /// Enabled log categories, indexed like [`LOG_CATEGORIES`].
    log_enabled: [bool; LOG_CATEGORIES.len()],
    /// Outputs must be recomputed before the next read.
    outputs_stale: bool,
    last_successful_time: f64,
    /// Stop time from fmi2SetupExperiment: stepping past it is an error (FMI 2.0 §2.1.6).
    stop_time: Option<f64>,
    /// Keeps strings returned by fmi2GetString alive until the next call.
    pub string_buffer: Vec<CString>,
}

/// Names the Real parameters and inputs of a model (before initialisation) whose value alone makes
/// the outputs non-finite: those that, put back to their start value, give finite outputs. Only
/// called when initialisation ended with non-finite outputs.
fn out_of_range_values<M: Model>(before: &M) -> String {
    let culprits: Vec<String> = M::info()
        .variables
        .iter()
        .filter(|v| v.causality != Causality::Output && v.ty == VarType::Real)
        .filter_map(|v| {
            let (Start::Real(start), Ok(value)) = (v.start, before.get_real(v.vr)) else {
                return None;
            };
            let mut trial = before.clone();
            let finite_without = value != start
                && trial.set_real(v.vr, start).is_ok()
                && trial.exit_initialization().is_ok()
                && non_finite_outputs(&trial).is_none();
            finite_without.then(|| format!("{} = {value:e}", v.name))
        })
        .collect();
    if culprits.is_empty() {
        "a parameter or input is out of range".into()
    } else {
        format!("{} out of range", culprits.join(", "))
    }
}

/// Index of a log category by name.
fn category_index(name: &str) -> Option<usize> {
    LOG_CATEGORIES.iter().position(|(n, _)| *n == name)
}

/// FMI message strings treat `#` as the start of a value-reference escape: double it.
fn escape_message(msg: &str) -> CString {
    let escaped = msg.replace('#', "##").replace('\0', " ");
    CString::new(escaped).expect("NUL bytes removed")
}

impl<M: Model> Instance<M> {
    /// # Safety
    /// `functions` is null or points to a valid fmi2CallbackFunctions.
    pub unsafe fn new(
        name: &str,
        resources: Option<std::path::PathBuf>,
        functions: *const fmi2CallbackFunctions,
        logging_on: bool,
        interface: Interface,
    ) -> Self {
        let sink = if functions.is_null() {
            None
        } else {
            // SAFETY: checked non-null; the caller promises a valid struct.
            let f = unsafe { &*functions };
            Some(fmi2_sink(f.logger, f.componentEnvironment))
        };
        Self::with_sink(name, resources, sink, logging_on, interface)
    }

    /// An instance logging through `sink` (FMI 3.0 builds its own).
    pub fn with_sink(
        name: &str,
        resources: Option<std::path::PathBuf>,
        sink: Option<LogSink>,
        logging_on: bool,
        interface: Interface,
    ) -> Self {
        let mut log_enabled = [false; LOG_CATEGORIES.len()];
        Self::apply_default_logging(&mut log_enabled, logging_on);
        Self {
            name: name.to_owned(),
            interface,
            model: M::new(resources.clone()),
            resources,
            state: MachineState::Instantiated,
            sink,
            log_enabled,
            outputs_stale: true,
            last_successful_time: 0.0,
            stop_time: None,
            string_buffer: Vec::new(),
        }
    }

    /// Status messages (warning, discard, error) are always logged; events and calls only when
    /// debug logging is on.
    fn apply_default_logging(enabled: &mut [bool; LOG_CATEGORIES.len()], logging_on: bool) {
        for (i, (name, _)) in LOG_CATEGORIES.iter().enumerate() {
            enabled[i] = logging_on || name.starts_with("logStatus");
        }
    }

    /// Sends a message to the master's logger if its category is enabled.
    pub fn log(&self, status: Status, category: &str, msg: &str) {
        let enabled = category_index(category).is_none_or(|i| self.log_enabled[i]);
        if !enabled {
            return;
        }
        if let Some(sink) = &self.sink {
            sink(status, &self.name, category, msg);
        }
    }

    pub fn log_call(&self, msg: &str) {
        self.log(Status::Ok, "logCalls", msg);
    }

    /// Logs an error and returns Error; `fatal_to_state` moves the instance to the Error state.
    pub fn fail(&mut self, msg: &str) -> Status {
        self.log(Status::Error, "logStatusError", msg);
        self.state = MachineState::Error;
        Status::Error
    }

    /// Logs an error and returns Error, the instance unchanged and usable: for a call whose
    /// arguments are wrong (the master's mistake) but that changed nothing.
    pub fn refuse(&self, msg: &str) -> Status {
        self.log(Status::Error, "logStatusError", msg);
        Status::Error
    }

    /// Checks that `call` is legal now; logs and returns Error otherwise (state unchanged, since
    /// an illegal call sequence is the master's mistake, not a corrupted instance).
    pub fn check(&mut self, call: Call, fname: &str) -> Result<(), Status> {
        if call.model_exchange_only() && self.interface != Interface::ModelExchange {
            self.log(
                Status::Error,
                "logStatusError",
                &format!("{fname}: a Model Exchange function, but the instance is co-simulation"),
            );
            return Err(Status::Error);
        }
        if call.allowed(self.state) {
            Ok(())
        } else {
            self.log(
                Status::Error,
                "logStatusError",
                &format!("{fname}: illegal call sequence in state {:?}", self.state),
            );
            Err(Status::Error)
        }
    }

    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[String]) -> Status {
        if categories.is_empty() {
            self.log_enabled = [logging_on; LOG_CATEGORIES.len()];
            return Status::Ok;
        }
        for c in categories {
            match category_index(c) {
                Some(i) => self.log_enabled[i] = logging_on,
                None => {
                    let known: Vec<_> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    self.log(
                        Status::Error,
                        "logStatusError",
                        &format!(
                            "fmi2SetDebugLogging: unknown log category '{c}' (known: {})",
                            known.join(", ")
                        ),
                    );
                    return Status::Error;
                }
            }
        }
        Status::Ok
    }

    fn phase(&self) -> Phase {
        match self.state {
            MachineState::Instantiated => Phase::Instantiated,
            MachineState::InitializationMode => Phase::Initialization,
            _ => Phase::Stepping,
        }
    }

    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        if let Some(tol) = tolerance {
            // The same rule as the parameter rel_tol.
            if let Err(e) = check_tolerance("tolerance", tol) {
                return self.fail(&format!("fmi2SetupExperiment: {e}"));
            }
        }
        if !start.is_finite() {
            return self.fail(&format!(
                "fmi2SetupExperiment: startTime = {start} is not finite"
            ));
        }
        if let Some(stop) = stop {
            if stop.is_nan() || stop < start {
                return self.fail(&format!(
                    "fmi2SetupExperiment: stopTime = {stop} is before startTime = {start}"
                ));
            }
        }
        self.model.setup_experiment(tolerance, start);
        self.last_successful_time = start;
        self.stop_time = stop;
        Status::Ok
    }

    pub fn enter_initialization(&mut self) -> Status {
        self.state = MachineState::InitializationMode;
        self.outputs_stale = true;
        Status::Ok
    }

    pub fn exit_initialization(&mut self) -> Status {
        let before = self.model.clone();
        match self.model.exit_initialization() {
            Ok(_) if non_finite_outputs(&self.model).is_some() => {
                let bad = non_finite_outputs(&self.model).unwrap_or_default();
                self.fail(&format!(
                    "fmi2ExitInitializationMode: outputs {bad} are not finite: {}",
                    out_of_range_values(&before)
                ))
            }
            Ok(events) => {
                for e in events {
                    self.log(Status::Ok, "logEvents", &e);
                }
                self.state = match self.interface {
                    Interface::CoSimulation => MachineState::StepComplete,
                    Interface::ModelExchange => MachineState::EventMode,
                };
                self.outputs_stale = false;
                self.last_successful_time = self.model.time();
                Status::Ok
            }
            Err(e) => self.fail(&format!("fmi2ExitInitializationMode: {e}")),
        }
    }

    pub fn terminate(&mut self) -> Status {
        self.state = MachineState::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self) -> Status {
        self.model = M::new(self.resources.clone());
        self.state = MachineState::Instantiated;
        self.outputs_stale = true;
        self.last_successful_time = 0.0;
        self.stop_time = None;
        self.log(
            Status::Ok,
            "logEvents",
            "fmi2Reset: all variables back to their start values",
        );
        Status::Ok
    }

    /// Outputs are recomputed lazily, so that several setters cost one evaluation. Outputs that
    /// are not finite are never returned with fmi2OK.
    fn refresh(&mut self) -> Result<(), Status> {
        if self.outputs_stale && self.state != MachineState::Error {
            if let Err(e) = self.model.update_outputs() {
                self.log(Status::Error, "logStatusError", &e.0);
                return Err(Status::Error);
            }
            if let Some(bad) = non_finite_outputs(&self.model) {
                self.log(
                    Status::Error,
                    "logStatusError",
                    &format!("outputs {bad} are not finite: a parameter or input is out of range"),
                );
                return Err(Status::Error);
            }
            self.outputs_stale = false;
        }
        Ok(())
    }

    fn unknown(&mut self, fname: &str, vr: u32, ty: VarType) -> Status {
        self.fail(&format!(
            "{fname}: unknown value reference {vr} for type {ty:?}"
        ))
    }

    /// Generic getter over one value type.
    pub fn get<T>(
        &mut self,
        fname: &str,
        ty: VarType,
        vrs: &[u32],
        out: &mut [T],
        read: impl Fn(&M, u32) -> Result<T, ModelError>,
    ) -> Status {
        if let Err(s) = self.check(Call::Get, fname) {
            return s;
        }
        if let Err(s) = self.refresh() {
            return s;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            if find_variable(M::info(), vr, ty).is_none() {
                return self.unknown(fname, vr, ty);
            }
            match read(&self.model, vr) {
                Ok(v) => out[i] = v,
                Err(e) => return self.fail(&format!("{fname}: {e}")),
            }
        }
        Status::Ok
    }

    /// fmi2GetReal: [`Instance::get`], and fmi2Error rather than fmi2OK when a value is not
    /// finite (stale outputs read in the Error state, for instance).
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        let status = self.get("fmi2GetReal", VarType::Real, vrs, out, |m, r| m.get_real(r));
        let bad = vrs.iter().zip(out.iter()).find(|(_, v)| !v.is_finite());
        match bad {
            Some((&vr, v)) if status == Status::Ok => {
                let name = super::model::variable_name(M::info().variables, vr);
                self.log(
                    Status::Error,
                    "logStatusError",
                    &format!("fmi2GetReal: {name} = {v} is not finite"),
                );
                Status::Error
            }
            _ => status,
        }
    }

    /// Generic setter: every value is checked before anything is applied, so a rejected call
    /// leaves the instance exactly as it was.
    pub fn set<T: Clone + std::fmt::Debug>(
        &mut self,
        fname: &str,
        ty: VarType,
        vrs: &[u32],
        values: &[T],
        write: impl Fn(&mut M, u32, T) -> Result<(), ModelError>,
    ) -> Status {
        if let Err(s) = self.check(Call::Set, fname) {
            return s;
        }
        let phase = self.phase();
        let mut trial = self.model.clone();
        for (&vr, v) in vrs.iter().zip(values) {
            let Some(var) = find_variable(M::info(), vr, ty) else {
                return self.unknown(fname, vr, ty);
            };
            if !var.settable(phase) {
                return self.fail(&format!(
                    "{fname}: variable '{}' ({:?}, {:?}) cannot be set in {:?}",
                    var.name, var.causality, var.variability, self.state
                ));
            }
            if let Err(e) = write(&mut trial, vr, v.clone()) {
                return self.fail(&format!("{fname}: {e}"));
            }
        }
        // While stepping the outputs follow from the state: a value that makes them non-finite
        // (e.g. a huge wind speed) is refused here, naming it, rather than returned later.
        let fresh = phase == Phase::Stepping;
        if fresh {
            let set: Vec<String> = vrs
                .iter()
                .zip(values)
                .map(|(&vr, v)| {
                    format!(
                        "{} = {v:?}",
                        super::model::variable_name(M::info().variables, vr)
                    )
                })
                .collect();
            if let Err(e) = trial.update_outputs() {
                return self.fail(&format!("{fname}: {}: {e}", set.join(", ")));
            }
            if let Some(bad) = non_finite_outputs(&trial) {
                return self.fail(&format!(
                    "{fname}: {} refused: it makes the outputs {bad} non-finite (out of range)",
                    set.join(", ")
                ));
            }
        }
        self.model = trial;
        self.outputs_stale = !fresh;
        Status::Ok
    }

    pub fn do_step(&mut self, t: f64, h: f64) -> Status {
        if !(t.is_finite() && h.is_finite()) || h <= 0.0 {
            return self.fail(&format!(
                "fmi2DoStep: communicationStepSize = {h} must be finite and > 0 (at t = {t})"
            ));
        }
        if h < min_step(t) {
            // The master's mistake, not a corrupted instance: state unchanged, still usable.
            self.log(
                Status::Error,
                "logStatusError",
                &format!(
                    "fmi2DoStep: communicationStepSize = {h:e} is below the time resolution at \
                     t = {t} (the smallest step there is {:e}); the instance is unchanged",
                    min_step(t)
                ),
            );
            return Status::Error;
        }
        let now = self.model.time();
        if (t - now).abs() > 1e-9 * now.abs().max(1.0) {
            return self.fail(&format!(
                "fmi2DoStep: currentCommunicationPoint = {t} does not match the FMU time {now}"
            ));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return self.fail(&format!(
                    "fmi2DoStep: step to t = {} goes past the stopTime {stop} set in \
                     fmi2SetupExperiment",
                    t + h
                ));
            }
        }
        if let Err(s) = self.refresh() {
            return s;
        }
        let before = self.model.clone();
        match self.model.do_step(t, h) {
            Ok(()) if non_finite_outputs(&self.model).is_some() => {
                let bad = non_finite_outputs(&self.model).unwrap_or_default();
                self.model = before;
                self.log(
                    Status::Discard,
                    "logStatusDiscard",
                    &format!(
                        "fmi2DoStep: outputs {bad} would not be finite at t = {}; state kept at \
                         t = {t}",
                        t + h
                    ),
                );
                self.state = MachineState::StepFailed;
                Status::Discard
            }
            Ok(()) => {
                self.last_successful_time = self.model.time();
                Status::Ok
            }
            Err(StepError::Discard(msg)) => {
                self.log(
                    Status::Discard,
                    "logStatusDiscard",
                    &format!("fmi2DoStep: {msg}"),
                );
                self.state = MachineState::StepFailed;
                Status::Discard
            }
            Err(StepError::Error(msg)) => self.fail(&format!("fmi2DoStep: {msg}")),
        }
    }

    /// `fmi2EnterEventMode` / `fmi2EnterContinuousTimeMode`.
    pub fn enter_mode(&mut self, state: MachineState) -> Status {
        self.state = state;
        Status::Ok
    }

    /// `fmi2CompletedIntegratorStep`: the model has no events, so (enterEventMode,
    /// terminateSimulation) = (false, false); the accepted point is the last successful time.
    pub fn completed_integrator_step(&mut self) -> (bool, bool) {
        self.last_successful_time = self.model.time();
        (false, false)
    }

    /// `fmi2SetTime`.
    pub fn set_time(&mut self, t: f64) -> Status {
        match self.model.set_time(t) {
            Ok(()) => {
                self.outputs_stale = true;
                Status::Ok
            }
            Err(e) => self.fail(&format!("fmi2SetTime: {e}")),
        }
    }

    /// `fmi2SetContinuousStates`: refused as a whole (instance unchanged) if any value is invalid.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        match self.model.set_continuous_states(x) {
            Ok(()) => {
                self.outputs_stale = true;
                Status::Ok
            }
            Err(e) => self.fail(&format!("fmi2SetContinuousStates: {e}")),
        }
    }

    /// Copies one of the model's state-sized vectors (states, derivatives, nominals) into `out`,
    /// whose length must be the number of states.
    pub fn get_vector(
        &mut self,
        fname: &str,
        out: &mut [f64],
        read: impl Fn(&M) -> Result<Vec<f64>, super::model::ModelError>,
    ) -> Status {
        let n = M::info().number_of_states();
        if out.len() != n {
            return self.refuse(&format!(
                "{fname}: nx = {} but the model has {n} states",
                out.len()
            ));
        }
        match read(&self.model) {
            Ok(v) if v.iter().all(|x| x.is_finite()) => {
                out.copy_from_slice(&v);
                Status::Ok
            }
            Ok(_) => self.fail(&format!("{fname}: the values are not finite")),
            Err(e) => self.fail(&format!("{fname}: {e}")),
        }
    }

    /// `fmi2GetDirectionalDerivative`: the exact derivative of the `unknowns` (outputs, state
    /// derivatives) along `seed` on the `knowns` (states, Real inputs), any subset in any order.
    pub fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        const F: &str = "fmi2GetDirectionalDerivative";
        if let Some(bad) = seed.iter().find(|v| !v.is_finite()) {
            return self.fail(&format!("{F}: seed value {bad} is not finite"));
        }
        if let Err(s) = self.refresh() {
            return s;
        }
        let seeds: Vec<(u32, f64)> = knowns.iter().copied().zip(seed.iter().copied()).collect();
        let derivative = match self.model.directional_derivative(&seeds) {
            Ok(d) => d,
            Err(e) => return self.fail(&format!("{F}: {e}")),
        };
        for (slot, &u) in out.iter_mut().zip(unknowns) {
            match derivative.iter().find(|(vr, _)| *vr == u) {
                Some(&(_, v)) if v.is_finite() => *slot = v,
                Some(_) => return self.fail(&format!("{F}: the derivative of {u} is not finite")),
                None => {
                    return self.fail(&format!(
                        "{F}: value reference {u} ({}) is not an output or a state derivative",
                        super::model::variable_name(M::info().variables, u)
                    ))
                }
            }
        }
        Status::Ok
    }

    /// The model (for tests and diagnostics).
    pub fn model(&self) -> &M {
        &self.model
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    /// fmi2Terminated: true once the instance can no longer step (after a discarded step).
    pub fn terminated(&self) -> bool {
        matches!(
            self.state,
            MachineState::StepFailed | MachineState::Terminated
        )
    }

    pub fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            model: self.model.clone(),
            state: self.state,
            last_successful_time: self.last_successful_time,
        }
    }

    pub fn restore(&mut self, s: &Snapshot<M>) {
        self.model = s.model.clone();
        self.state = s.state;
        self.last_successful_time = s.last_successful_time;
        self.outputs_stale = true;
    }

    /// Header magic and format version of serialized states.
    const MAGIC: &'static [u8; 8] = b"FMI2SNAP";
    const FORMAT_VERSION: u32 = 2;

    pub fn serialize(snapshot: &Snapshot<M>) -> Vec<u8> {
        let info = M::info();
        let mut w = ByteWriter::default();
        w.bytes.extend_from_slice(Self::MAGIC);
        w.u32(Self::FORMAT_VERSION)
            .str(info.guid)
            .u32(snapshot.state.code())
            .f64(snapshot.last_successful_time)
            .blob(&snapshot.model.serialize());
        seal(w.bytes)
    }

    /// Inverse of [`Instance::serialize`]: checksum, header, then a model that passes every
    /// setter's rule ([`check_through_setters`]) with finite outputs.
    pub fn deserialize(&self, bytes: &[u8]) -> Result<Snapshot<M>, String> {
        let bytes = unseal(bytes)?;
        let magic = bytes
            .get(..8)
            .ok_or("serialized state shorter than its header")?;
        if magic != Self::MAGIC {
            return Err("not a serialized FMU state of this FMU (bad header)".into());
        }
        let mut r = ByteReader::new(&bytes[8..]);
        r.expect_version("state format version", Self::FORMAT_VERSION)?;
        let guid = r.str("guid")?;
        if guid != M::info().guid {
            return Err(format!(
                "serialized state belongs to FMU {guid}, not {}",
                M::info().guid
            ));
        }
        let code = r.u32("machine state")?;
        let state = MachineState::from_code(code)
            .filter(|s| s.belongs_to(self.interface))
            .ok_or_else(|| {
                format!(
                    "serialized state: machine state {code} is not one of a {:?} instance",
                    self.interface
                )
            })?;
        let last_successful_time = r.f64("last successful time")?;
        if !last_successful_time.is_finite() {
            return Err(format!(
                "serialized state: last successful time = {last_successful_time} is not finite"
            ));
        }
        let payload = r.blob("model state")?;
        r.finish()?;
        let mut model = self.model.clone();
        model.deserialize(payload).map_err(|e| e.0)?;
        check_through_setters(&model).map_err(|e| e.0)?;
        // Once initialised, outputs are finite (before, exit initialisation checks them).
        let initialised = !matches!(
            state,
            MachineState::Instantiated | MachineState::InitializationMode
        );
        if let Some(bad) = non_finite_outputs(&model).filter(|_| initialised) {
            return Err(format!("serialized state: outputs {bad} are not finite"));
        }
        Ok(Snapshot {
            model,
            state,
            last_successful_time,
        })
    }
}
