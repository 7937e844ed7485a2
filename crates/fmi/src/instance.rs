//! An FMU instance, the same for FMI 2.0 and FMI 3.0: the state machine and its masks, status
//! handling and logging, FMU states, around a [`CoSim`] model. Physics-free and free of C
//! types: the ABI layers convert their arguments and name their own functions, which every
//! method here takes as `f` and puts in its messages.

use std::ffi::CString;

use icedsection_numerics::check_tolerance;

use crate::bytes::{seal, unseal, ByteReader, ByteWriter};
use crate::cosim::CoSim;
use crate::error::{ModelError, StepError};
use crate::model::Continuous;
use crate::state_table::{Allowed, StateTable};
pub use crate::state_table::{Interface, MachineState};
use crate::variables::{Causality, Phase, Start, VarType, LOG_CATEGORIES};

/// The smallest communication step accepted at time `t`: 1024 ε max(|t|, 1), well above the
/// integrator's own floor of 4 ε max(|t|, 1) (so that t + h is a distinct time and the step has room
/// for rejected internal steps). Shorter steps are refused with Error, the instance usable.
pub fn min_step(t: f64) -> f64 {
    1024.0 * f64::EPSILON * t.abs().max(1.0)
}

/// Status codes, with the values fmi2Status and fmi3Status share.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
}

impl Status {
    /// The C value (fmi2Status and fmi3Status alike).
    pub fn raw(self) -> std::ffi::c_uint {
        self as std::ffi::c_uint
    }
}

/// The master's logger as the ABI layer wraps it: (status, instance name, category, message).
pub type LogSink = Box<dyn Fn(Status, &str, &str, &str)>;

/// A snapshot of an instance (an FMU state).
#[derive(Clone)]
pub struct Snapshot<M> {
    model: CoSim<M>,
    state: MachineState,
    last_successful_time: f64,
}

/// What a state-sized getter reads.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StateVector {
    States,
    Derivatives,
    Nominals,
}

/// One FMU instance. Owns everything it uses: instances never share mutable state.
pub struct Instance<M> {
    pub name: String,
    pub interface: Interface,
    /// The interface's table of allowed calls.
    table: &'static StateTable,
    model: CoSim<M>,
    resources: Option<std::path::PathBuf>,
    pub state: MachineState,
    sink: Option<LogSink>,
    /// Enabled log categories, indexed like [`LOG_CATEGORIES`].
    log_enabled: [bool; LOG_CATEGORIES.len()],
    /// Outputs must be recomputed before the next read.
    outputs_stale: bool,
    last_successful_time: f64,
    /// The master's stop time: stepping past it is an error (FMI 2.0 §2.1.6, FMI 3.0 §2.3.2).
    stop_time: Option<f64>,
    /// Keeps the strings returned by the String getter alive until its next call.
    pub string_buffer: Vec<CString>,
}

/// Index of a log category by name.
fn category_index(name: &str) -> Option<usize> {
    LOG_CATEGORIES.iter().position(|(n, _)| *n == name)
}

impl<M: Continuous> Instance<M> {
    /// An instance logging through `sink` (None: no logger).
    pub fn new(
        name: &str,
        resources: Option<std::path::PathBuf>,
        sink: Option<LogSink>,
        logging_on: bool,
        interface: Interface,
        table: &'static StateTable,
    ) -> Self {
        let mut log_enabled = [false; LOG_CATEGORIES.len()];
        Self::apply_default_logging(&mut log_enabled, logging_on);
        Self {
            name: name.to_owned(),
            interface,
            table,
            model: CoSim::new(resources.clone()),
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

    /// Logs an error and returns Error, moving the instance to the Error state.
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

    /// Logs a Discard.
    pub fn discard(&self, msg: &str) -> Status {
        self.log(Status::Discard, "logStatusDiscard", msg);
        Status::Discard
    }

    /// Checks that function `f` may be called now, by the interface's table: what the cell
    /// allows, or Error (logged, state unchanged: an illegal call sequence is the master's
    /// mistake, not a corrupted instance).
    pub fn check(&self, f: &str) -> Result<Allowed, Status> {
        let Some(row) = self.table.row(f) else {
            return Err(self.refuse(&format!(
                "{f}: not a function of the {:?} interface ({})",
                self.interface, self.table.source
            )));
        };
        let cell = row.cell(self.state);
        if cell.permits(self.interface, M::table().number_of_states()) {
            Ok(cell)
        } else {
            Err(self.refuse(&format!(
                "{f}: illegal call sequence in state {:?} ({})",
                self.state, self.table.source
            )))
        }
    }

    /// The interface's table.
    pub fn table(&self) -> &'static StateTable {
        self.table
    }

    pub fn set_debug_logging(
        &mut self,
        f: &str,
        logging_on: bool,
        categories: &[String],
    ) -> Status {
        if let Err(s) = self.check(f) {
            return s;
        }
        if categories.is_empty() {
            self.log_enabled = [logging_on; LOG_CATEGORIES.len()];
            return Status::Ok;
        }
        for c in categories {
            match category_index(c) {
                Some(i) => self.log_enabled[i] = logging_on,
                None => {
                    let known: Vec<_> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return self.refuse(&format!(
                        "{f}: unknown log category '{c}' (known: {})",
                        known.join(", ")
                    ));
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

    /// The master's tolerance, start and stop time (FMI 2.0 fmi2SetupExperiment; the first part
    /// of FMI 3.0 fmi3EnterInitializationMode).
    pub fn setup_experiment(
        &mut self,
        f: &str,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Status {
        self.log_call(&format!(
            "{f}(tolerance = {tolerance:?}, start = {start}, stop = {stop:?})"
        ));
        if let Err(s) = self.check(f) {
            return s;
        }
        if let Some(tol) = tolerance {
            // The same rule as the parameter rel_tol.
            if let Err(e) = check_tolerance("tolerance", tol) {
                return self.fail(&format!("{f}: {e}"));
            }
        }
        if !start.is_finite() {
            return self.fail(&format!("{f}: startTime = {start} is not finite"));
        }
        if let Some(stop) = stop {
            if stop.is_nan() || stop < start {
                return self.fail(&format!(
                    "{f}: stopTime = {stop} is before startTime = {start}"
                ));
            }
        }
        self.model.setup_experiment(tolerance, start);
        self.last_successful_time = start;
        self.stop_time = stop;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self, f: &str) -> Status {
        self.log_call(&format!("{f}()"));
        if let Err(s) = self.check(f) {
            return s;
        }
        self.state = MachineState::InitializationMode;
        self.outputs_stale = true;
        Status::Ok
    }

    /// Names the Real parameters and inputs of `before` (a model before initialisation) whose
    /// value alone makes the outputs non-finite: those that, put back to their start value, give
    /// finite outputs.
    fn out_of_range_values(before: &CoSim<M>) -> String {
        let culprits: Vec<String> = M::table()
            .variables()
            .iter()
            .filter(|v| v.causality != Causality::Output && v.ty == VarType::Real)
            .filter_map(|v| {
                let (Start::Real(start), Ok(value)) = (&v.start, before.get_real(v.vr)) else {
                    return None;
                };
                let mut trial = before.clone();
                let finite_without = value != *start
                    && trial.set_real(v.vr, *start).is_ok()
                    && trial.exit_initialization().is_ok()
                    && trial.non_finite_outputs().is_none();
                finite_without.then(|| format!("{} = {value:e}", v.name))
            })
            .collect();
        if culprits.is_empty() {
            "a parameter or input is out of range".into()
        } else {
            format!("{} out of range", culprits.join(", "))
        }
    }

    pub fn exit_initialization_mode(&mut self, f: &str) -> Status {
        self.log_call(&format!("{f}()"));
        if let Err(s) = self.check(f) {
            return s;
        }
        // On failure the model goes back to its values before the call (the last valid state:
        // what the Error state's getters and FMU states then show).
        let before = self.model.clone();
        match self.model.exit_initialization() {
            Ok(_) if self.model.non_finite_outputs().is_some() => {
                let bad = self.model.non_finite_outputs().unwrap_or_default();
                self.model = before.clone();
                self.fail(&format!(
                    "{f}: outputs {bad} are not finite: {}",
                    Self::out_of_range_values(&before)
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
                // In Model Exchange the master integrates: rel_tol is not used at all; a model
                // without an integrator (WindSource) has no rel_tol to override.
                let integrates = M::table().by_name("rel_tol").is_some();
                let overridden = (self.interface == Interface::CoSimulation && integrates)
                    .then(|| self.model.clock().overridden_rel_tol())
                    .flatten();
                match overridden {
                    Some(warning) => {
                        self.log(
                            Status::Warning,
                            "logStatusWarning",
                            &format!("{f}: {warning}"),
                        );
                        Status::Warning
                    }
                    None => Status::Ok,
                }
            }
            Err(e) => {
                self.model = before;
                self.fail(&format!("{f}: {e}"))
            }
        }
    }

    pub fn terminate(&mut self, f: &str) -> Status {
        self.log_call(&format!("{f}()"));
        if let Err(s) = self.check(f) {
            return s;
        }
        self.state = MachineState::Terminated;
        Status::Ok
    }

    pub fn reset(&mut self, f: &str) -> Status {
        self.log_call(&format!("{f}()"));
        if let Err(s) = self.check(f) {
            return s;
        }
        self.model = CoSim::new(self.resources.clone());
        self.state = MachineState::Instantiated;
        self.outputs_stale = true;
        self.last_successful_time = 0.0;
        self.stop_time = None;
        self.log(
            Status::Ok,
            "logEvents",
            &format!("{f}: all variables back to their start values"),
        );
        Status::Ok
    }

    /// Outputs are recomputed lazily, so that several setters cost one evaluation. Outputs that
    /// are not finite are never returned with OK.
    fn refresh(&mut self) -> Result<(), Status> {
        if self.outputs_stale && self.state != MachineState::Error {
            if let Err(e) = self.model.update_outputs() {
                return Err(self.refuse(&e.0));
            }
            if let Some(bad) = self.model.non_finite_outputs() {
                return Err(self.refuse(&format!(
                    "outputs {bad} are not finite: a parameter or input is out of range"
                )));
            }
            self.outputs_stale = false;
        }
        Ok(())
    }

    /// The values of `vrs` read by `read`, after the table's check: before initialisation
    /// (FMI 3.0 Instantiated) only variables with a start value; in the Error state the values
    /// as they are (for debugging, FMI 2.0.5 condition 7); otherwise outputs recomputed first.
    fn read_values<T>(
        &mut self,
        f: &str,
        vrs: &[u32],
        read: impl Fn(&CoSim<M>, u32) -> Result<T, ModelError>,
    ) -> Result<Vec<T>, Status> {
        let allowed = self.check(f)?;
        if allowed == Allowed::StartValues {
            let table = M::table();
            let calculated = vrs
                .iter()
                .filter_map(|&vr| table.find(vr))
                .find(|v| v.start == Start::None);
            if let Some(v) = calculated {
                return Err(self.refuse(&format!(
                    "{f}: {} is calculated: it has no value before initialisation (only start \
                     values can be read in state {:?})",
                    v.name, self.state
                )));
            }
        } else if self.state != MachineState::Error {
            self.refresh()?;
        }
        let mut values = Vec::with_capacity(vrs.len());
        for &vr in vrs {
            match read(&self.model, vr) {
                Ok(v) => values.push(v),
                // A value reference of no variable of this type: the master's mistake.
                Err(e) => return Err(self.refuse(&format!("{f}: {e}"))),
            }
        }
        Ok(values)
    }

    /// A getter over one value type: `read` takes the value reference. `out` is only written
    /// (on success), never read.
    pub fn get<T>(
        &mut self,
        f: &str,
        vrs: &[u32],
        out: &mut [T],
        read: impl Fn(&CoSim<M>, u32) -> Result<T, ModelError>,
    ) -> Status {
        match self.read_values(f, vrs, read) {
            Ok(values) => {
                for (slot, v) in out.iter_mut().zip(values) {
                    *slot = v;
                }
                Status::Ok
            }
            Err(s) => s,
        }
    }

    /// Real values, and Error rather than OK when one is not finite (stale outputs read in the
    /// Error state, a derivative that cannot be evaluated). `time`: the value reference of the
    /// independent variable, where the interface declares one (FMI 3.0 §2.4.7.4: "may be
    /// inquired with fmi3Get{VariableType}").
    pub fn get_real(&mut self, f: &str, vrs: &[u32], out: &mut [f64], time: Option<u32>) -> Status {
        let values = match self.read_values(f, vrs, |m, r| match time {
            Some(t) if t == r => Ok(m.time()),
            _ => m.get_real(r),
        }) {
            Ok(values) => values,
            Err(s) => return s,
        };
        if let Some((&vr, v)) = vrs.iter().zip(&values).find(|(_, v)| !v.is_finite()) {
            return self.refuse(&format!("{f}: {} = {v} is not finite", M::table().name(vr)));
        }
        out.copy_from_slice(&values);
        Status::Ok
    }

    /// Strings, kept alive in the instance until the next call.
    pub fn get_string(&mut self, f: &str, vrs: &[u32]) -> Result<&[CString], Status> {
        let mut strings = vec![String::new(); vrs.len()];
        match self.get(f, vrs, &mut strings, |m, r| m.get_string(r)) {
            Status::Ok => {
                self.string_buffer = strings
                    .into_iter()
                    .map(|s| CString::new(s.replace('\0', "")).expect("NUL removed"))
                    .collect();
                Ok(&self.string_buffer)
            }
            s => Err(s),
        }
    }

    /// A setter over one value type: every value is checked before anything is applied, so a
    /// rejected call leaves the instance exactly as it was.
    pub fn set<T: Clone + std::fmt::Debug + 'static>(
        &mut self,
        f: &str,
        ty: VarType,
        vrs: &[u32],
        values: &[T],
        write: impl Fn(&mut CoSim<M>, u32, T) -> Result<(), ModelError>,
    ) -> Status {
        let kinds = match self.check(f) {
            Ok(Allowed::Variables(kinds)) => kinds,
            Ok(other) => {
                unreachable!("{f}: a setter's cell is a list of variable kinds, not {other:?}")
            }
            Err(s) => return s,
        };
        let phase = self.phase();
        let table = M::table();
        let mut trial = self.model.clone();
        for (&vr, v) in vrs.iter().zip(values) {
            let Some(var) = table.find(vr).filter(|v| v.ty == ty) else {
                return self.refuse(&format!(
                    "{f}: unknown value reference {vr} for type {ty:?}"
                ));
            };
            let state = table.states().iter().position(|&s| s == vr);
            if !kinds.iter().any(|k| k.includes(var, state.is_some())) {
                return self.refuse(&format!(
                    "{f}: variable '{}' ({:?}, {:?}{}) cannot be set in state {:?} ({}: only {kinds:?})",
                    var.name,
                    var.causality,
                    var.variability,
                    if state.is_some() { ", a continuous state" } else { "" },
                    self.state,
                    self.table.source
                ));
            }
            let written = match state {
                // A continuous state (Real: the only type of state), as one element of the
                // state vector fmi2SetContinuousStates / fmi3SetContinuousStates set.
                Some(i) => match (v as &dyn std::any::Any).downcast_ref::<f64>() {
                    Some(&x) => trial.set_state(i, x),
                    None => Err(ModelError(format!("{} is a Real state", var.name))),
                },
                None => write(&mut trial, vr, v.clone()),
            };
            if let Err(e) = written {
                return self.fail(&format!("{f}: {e}"));
            }
        }
        // While stepping the outputs follow from the state: a value that makes them non-finite
        // (e.g. a huge wind speed) is refused here, naming it, rather than returned later.
        let fresh = phase == Phase::Stepping;
        if fresh {
            let set: Vec<String> = vrs
                .iter()
                .zip(values)
                .map(|(&vr, v)| format!("{} = {v:?}", table.name(vr)))
                .collect();
            if let Err(e) = trial.update_outputs() {
                return self.fail(&format!("{f}: {}: {e}", set.join(", ")));
            }
            if let Some(bad) = trial.non_finite_outputs() {
                return self.fail(&format!(
                    "{f}: {} refused: it makes the outputs {bad} non-finite (out of range)",
                    set.join(", ")
                ));
            }
        }
        self.model = trial;
        self.outputs_stale = !fresh;
        Status::Ok
    }

    pub fn do_step(&mut self, f: &str, t: f64, h: f64) -> Status {
        self.log_call(&format!("{f}(t = {t}, h = {h})"));
        if let Err(s) = self.check(f) {
            return s;
        }
        if !(t.is_finite() && h.is_finite()) || h <= 0.0 {
            return self.fail(&format!(
                "{f}: communicationStepSize = {h} must be finite and > 0 (at t = {t})"
            ));
        }
        if h < min_step(t) {
            // The master's mistake, not a corrupted instance: state unchanged, still usable.
            return self.refuse(&format!(
                "{f}: communicationStepSize = {h:e} is below the time resolution at t = {t} \
                 (the smallest step there is {:e}); the instance is unchanged",
                min_step(t)
            ));
        }
        let now = self.model.time();
        if (t - now).abs() > 1e-9 * now.abs().max(1.0) {
            return self.fail(&format!(
                "{f}: currentCommunicationPoint = {t} does not match the FMU time {now}"
            ));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return self.fail(&format!(
                    "{f}: step to t = {} goes past the stop time {stop} the master set",
                    t + h
                ));
            }
        }
        if let Err(s) = self.refresh() {
            return s;
        }
        let before = self.model.clone();
        match self.model.do_step(t, h) {
            Ok(()) => match self.model.non_finite_outputs() {
                Some(bad) => {
                    self.model = before;
                    self.state = self.table.after_discarded_step;
                    self.discard(&format!(
                        "{f}: outputs {bad} would not be finite at t = {}; state kept at t = {t}",
                        t + h
                    ))
                }
                None => {
                    self.last_successful_time = self.model.time();
                    Status::Ok
                }
            },
            Err(StepError::Discard(msg)) => {
                self.state = self.table.after_discarded_step;
                self.discard(&format!("{f}: {msg}"))
            }
            Err(StepError::Error(msg)) => self.fail(&format!("{f}: {msg}")),
        }
    }

    /// A Model Exchange mode change (enter event mode, enter continuous-time mode).
    pub fn enter_mode(&mut self, f: &str, state: MachineState) -> Status {
        self.log_call(&format!("{f}()"));
        if let Err(s) = self.check(f) {
            return s;
        }
        self.state = state;
        Status::Ok
    }

    /// The models have no discrete states and no events: the event update only checks the
    /// call.
    pub fn update_discrete_states(&mut self, f: &str) -> Status {
        self.log_call(&format!("{f}()"));
        match self.check(f) {
            Ok(_) => Status::Ok,
            Err(s) => s,
        }
    }

    /// An accepted integrator step: no events, so (enterEventMode, terminateSimulation) =
    /// (false, false); the accepted point is the last successful time.
    pub fn completed_integrator_step(&mut self, f: &str) -> Status {
        if let Err(s) = self.check(f) {
            return s;
        }
        self.last_successful_time = self.model.time();
        Status::Ok
    }

    pub fn set_time(&mut self, f: &str, t: f64) -> Status {
        self.log_call(&format!("{f}({t})"));
        if let Err(s) = self.check(f) {
            return s;
        }
        let moved = self.model.set_time(t);
        self.moved(f, moved)
    }

    /// Refused as a whole (instance unchanged) if any value is invalid.
    pub fn set_continuous_states(&mut self, f: &str, x: &[f64]) -> Status {
        if let Err(s) = self.check(f) {
            return s;
        }
        let moved = self.model.set_continuous_states(x);
        self.moved(f, moved)
    }

    /// After the master moved the time or the states: outputs to recompute, or the error.
    fn moved(&mut self, f: &str, result: Result<(), ModelError>) -> Status {
        match result {
            Ok(()) => {
                self.outputs_stale = true;
                Status::Ok
            }
            Err(e) => self.fail(&format!("{f}: {e}")),
        }
    }

    /// Copies the states, their derivatives or their nominals into `out`, whose length must be
    /// the number of states. From Initialization Mode on the model is brought up to date first
    /// (in Initialization Mode: its initial state from the parameters; FMI 2.0.5 §3.2.3 and FMI
    /// 3.0.2 §2.3.3 allow the derivatives there); in the Error state the values are read as they
    /// are. Derivatives that cannot be evaluated are a Discard (FMI 2.0.5 §3.2.2: "fmi2Discard
    /// is possible"; FMI 3.0.2 §3.2.1), the instance unchanged.
    pub fn get_state_vector(&mut self, f: &str, what: StateVector, out: &mut [f64]) -> Status {
        if let Err(s) = self.check(f) {
            return s;
        }
        let n = M::table().number_of_states();
        if out.len() != n {
            return self.refuse(&format!(
                "{f}: nx = {} but the model has {n} states",
                out.len()
            ));
        }
        if !matches!(self.state, MachineState::Instantiated | MachineState::Error) {
            if let Err(s) = self.refresh() {
                return s;
            }
        }
        let values = match what {
            StateVector::States => self.model.continuous_states(),
            StateVector::Nominals => self.model.nominals(),
            StateVector::Derivatives => match self.model.derivatives() {
                Ok(d) if d.iter().all(|x| x.is_finite()) => d,
                Ok(_) => {
                    let t = self.model.time();
                    return self
                        .discard(&format!("{f}: the derivatives are not finite at t = {t}"));
                }
                Err(e) => return self.discard(&format!("{f}: {e}")),
            },
        };
        if values.iter().all(|x| x.is_finite()) {
            out.copy_from_slice(&values);
            Status::Ok
        } else {
            self.fail(&format!("{f}: the values are not finite"))
        }
    }

    /// The models have no event indicators: only `ni = 0` is valid.
    pub fn get_event_indicators(&mut self, f: &str, ni: usize) -> Status {
        if let Err(s) = self.check(f) {
            return s;
        }
        if ni != 0 {
            return self.refuse(&format!(
                "{f}: ni = {ni}, but the model has no event indicators"
            ));
        }
        Status::Ok
    }

    /// The exact derivative of the `unknowns` (outputs, state derivatives) along `seed` on the
    /// `knowns` (states, Real inputs), any subset in any order.
    pub fn directional_derivative(
        &mut self,
        f: &str,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        self.log_call(&format!(
            "{f}(nUnknowns = {}, nKnowns = {})",
            unknowns.len(),
            knowns.len()
        ));
        if let Err(s) = self.check(f) {
            return s;
        }
        if let Some(bad) = seed.iter().find(|v| !v.is_finite()) {
            return self.fail(&format!("{f}: seed value {bad} is not finite"));
        }
        if let Err(s) = self.refresh() {
            return s;
        }
        let seeds: Vec<(u32, f64)> = knowns.iter().copied().zip(seed.iter().copied()).collect();
        match self.model.directional_derivative(&seeds, unknowns) {
            Ok(d) => match unknowns.iter().zip(&d).find(|(_, v)| !v.is_finite()) {
                Some((u, _)) => {
                    let name = M::table().name(*u).to_owned();
                    self.fail(&format!("{f}: the derivative of {name} is not finite"))
                }
                None => {
                    out.copy_from_slice(&d);
                    Status::Ok
                }
            },
            Err(e) => self.fail(&format!("{f}: {e}")),
        }
    }

    /// Sets input derivatives (FMI 2.0 `fmi2SetRealInputDerivatives`): all or none, a refused
    /// call (not a continuous Real input, an order other than 1, a value not finite) logged
    /// naming the variable and the order, the instance unchanged.
    pub fn set_input_derivatives(
        &mut self,
        f: &str,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Status {
        self.log_call(&format!("{f}(nvr = {})", vrs.len()));
        if let Err(s) = self.check(f) {
            return s;
        }
        let mut trial = self.model.clone();
        for ((&vr, &order), &v) in vrs.iter().zip(orders).zip(values) {
            if let Err(e) = trial.set_input_derivative(vr, order, v) {
                return self.refuse(&format!("{f}: {e}"));
            }
        }
        self.model = trial;
        Status::Ok
    }

    /// The exact time derivatives of outputs (FMI 2.0 `fmi2GetRealOutputDerivatives`, FMI 3.0
    /// `fmi3GetOutputDerivatives`) at the current time.
    pub fn output_derivatives(
        &mut self,
        f: &str,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Status {
        self.log_call(&format!("{f}(nvr = {})", vrs.len()));
        if let Err(s) = self.check(f) {
            return s;
        }
        if self.state != MachineState::Error {
            if let Err(s) = self.refresh() {
                return s;
            }
        }
        match self.model.output_derivatives(vrs, orders) {
            Ok(d) => match vrs.iter().zip(&d).find(|(_, v)| !v.is_finite()) {
                Some((vr, v)) => {
                    let name = M::table().name(*vr).to_owned();
                    self.refuse(&format!(
                        "{f}: the derivative of {name} = {v} is not finite"
                    ))
                }
                None => {
                    out.copy_from_slice(&d);
                    Status::Ok
                }
            },
            Err(e) => self.refuse(&format!("{f}: {e}")),
        }
    }

    /// The model (for tests and diagnostics).
    pub fn model(&self) -> &CoSim<M> {
        &self.model
    }

    pub fn last_successful_time(&self) -> f64 {
        self.last_successful_time
    }

    /// True once the instance can no longer step (after a discarded step).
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
    const MAGIC: &'static [u8; 8] = b"FMUSTATE";
    const FORMAT_VERSION: u32 = 3;

    pub fn serialize(snapshot: &Snapshot<M>) -> Vec<u8> {
        let info = M::table().info;
        let mut w = ByteWriter::default();
        w.bytes.extend_from_slice(Self::MAGIC);
        w.u32(Self::FORMAT_VERSION)
            .str(info.guid)
            .u32(snapshot.state.code())
            .f64(snapshot.last_successful_time)
            .blob(&snapshot.model.serialize());
        seal(w.bytes)
    }

    /// Inverse of [`Instance::serialize`]: checksum, header, then a model whose every value
    /// passed its setter ([`CoSim::deserialize`]) with finite outputs.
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
        let info = M::table().info;
        if guid != info.guid {
            return Err(format!(
                "serialized state belongs to FMU {guid}, not {}",
                info.guid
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
        // Once initialised, outputs are finite (before, exit initialisation checks them; in the
        // Error state they are as they were, for debugging).
        let initialised = !matches!(
            state,
            MachineState::Instantiated | MachineState::InitializationMode | MachineState::Error
        );
        if let Some(bad) = model.non_finite_outputs().filter(|_| initialised) {
            return Err(format!("serialized state: outputs {bad} are not finite"));
        }
        Ok(Snapshot {
            model,
            state,
            last_successful_time,
        })
    }
}
