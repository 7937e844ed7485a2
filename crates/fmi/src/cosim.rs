//! A [`Continuous`] model as an FMU's model: its variables through its table, its continuous
//! view for Model Exchange, and co-simulation by integrating the same right-hand side with the
//! Dormand–Prince 5(4) solver inside the step (the pattern of [RefFMUs]
//! `src/cosimulation.c`, with error control; keys of docs/references.md).
//!
//! Input and output derivatives (FMI 2.0 §4.2.1 `fmi2SetRealInputDerivatives`,
//! `fmi2GetRealOutputDerivatives`; FMI 3.0 `fmi3GetOutputDerivatives`) are written here once for
//! every model: over a step the model sees each input with a derivative as u + u̇ (t − t_step)
//! at every right-hand-side evaluation, and an output's time derivative is the exact tangent
//! along (ẋ, u̇).

use std::collections::BTreeMap;
use std::path::PathBuf;

use icedsection_numerics::{Dopri5, SolverError};

use crate::bytes::{ByteReader, ByteWriter};
use crate::clock::{read_solver_step, write_solver_step, Clock};
use crate::error::{check_finite, ModelError, StepError};
use crate::model::Continuous;
use crate::variables::{Causality, Table, VarType, Variability};

/// The highest order of input derivative a step interpolates with (FMI 2.0: order 1, linear).
pub const MAX_INPUT_DERIVATIVE_ORDER: i32 = 1;
/// The highest order of output derivative given exactly (`maxOutputDerivativeOrder`).
pub const MAX_OUTPUT_DERIVATIVE_ORDER: i32 = 1;

/// A continuous model with its co-simulation solver.
#[derive(Debug, Clone)]
pub struct CoSim<M> {
    model: M,
    solver: Dopri5<Vec<f64>>,
    resources: Option<PathBuf>,
    /// First time derivatives of Real inputs set by the master, by value reference: over a
    /// step the model sees u + u̇ (t − t_step_start), and the step ends with u + u̇ h set (so a
    /// derivative goes on extrapolating step after step). Setting the input's value clears its
    /// derivative (the master's new value starts a new interpolation). An input the model holds
    /// to first order (a displacement with its velocity, [`crate::hold`]) is set through its
    /// setter at every evaluation, which folds the hold in: its input derivative replaces the
    /// hold's rate for its own extrapolation, never adds to it.
    input_derivatives: BTreeMap<u32, f64>,
    /// The derivative of the integrated states at the end of the last step (its last stage),
    /// the next step's first stage while nothing has changed since: every setter clears it.
    last_derivative: Option<Vec<f64>>,
}

/// (value reference, value at the step's start, derivative) of the inputs with a derivative.
type Interpolated = Vec<(u32, f64, f64)>;

impl<M: Continuous> CoSim<M> {
    /// A model with every variable at its start value. `resources` is the FMU's resources
    /// folder.
    pub fn new(resources: Option<PathBuf>) -> Self {
        let mut model = M::new(resources.clone());
        M::table().apply_starts(&mut model);
        let solver = Self::new_solver(&model);
        Self {
            model,
            solver,
            resources,
            input_derivatives: BTreeMap::new(),
            last_derivative: None,
        }
    }

    pub fn table() -> &'static Table<M> {
        M::table()
    }

    /// The continuous model inside.
    pub fn inner(&self) -> &M {
        &self.model
    }

    /// A solver for the model's tolerance and absolute tolerances over its active states.
    fn new_solver(model: &M) -> Dopri5<Vec<f64>> {
        Dopri5::new(model.clock().rtol(), model.absolute_tolerances())
    }

    pub fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        M::table().get_real(&self.model, vr)
    }
    /// Sets a value as the master does: a Real input's derivative is cleared with it.
    pub fn set_real(&mut self, vr: u32, v: f64) -> Result<(), ModelError> {
        self.last_derivative = None;
        M::table().set_real(&mut self.model, vr, v)?;
        self.input_derivatives.remove(&vr);
        Ok(())
    }

    /// Sets the `order`-th time derivative of continuous Real input `vr` (only order 1: the
    /// inputs are interpolated linearly over a step).
    pub fn set_input_derivative(
        &mut self,
        vr: u32,
        order: i32,
        value: f64,
    ) -> Result<(), ModelError> {
        self.last_derivative = None;
        let table = M::table();
        let var = table
            .find(vr)
            .ok_or_else(|| ModelError(format!("no variable with value reference {vr}")))?;
        let continuous_input = var.causality == Causality::Input
            && var.ty == VarType::Real
            && var.variability == Variability::Continuous;
        if !continuous_input {
            return Err(format!(
                "{} ({:?} {:?}) is not a continuous Real input: it has no input derivative",
                var.name, var.causality, var.ty
            )
            .into());
        }
        if order != MAX_INPUT_DERIVATIVE_ORDER {
            return Err(format!(
                "derivative order {order} of {} is not supported: inputs are interpolated to \
                 order {MAX_INPUT_DERIVATIVE_ORDER} only",
                var.name
            )
            .into());
        }
        let value = check_finite(&format!("der({}, {order})", var.name), value)?;
        if value == 0.0 {
            self.input_derivatives.remove(&vr);
        } else {
            self.input_derivatives.insert(vr, value);
        }
        Ok(())
    }

    /// The derivative the master set on input `vr` (0 when none).
    pub fn input_derivative(&self, vr: u32) -> f64 {
        self.input_derivatives.get(&vr).copied().unwrap_or(0.0)
    }

    /// The exact first time derivatives of the Real outputs `vrs` (orders all 1) at the current
    /// point: the tangent along the direction the knowns move in ([`CoSim::time_direction`]).
    pub fn output_derivatives(&self, vrs: &[u32], orders: &[i32]) -> Result<Vec<f64>, ModelError> {
        let table = M::table();
        for (&vr, &order) in vrs.iter().zip(orders) {
            let var = table
                .find(vr)
                .ok_or_else(|| ModelError(format!("no variable with value reference {vr}")))?;
            if var.causality != Causality::Output || var.ty != VarType::Real {
                return Err(format!(
                    "{} is not a Real output: it has no output derivative",
                    var.name
                )
                .into());
            }
            if !(1..=MAX_OUTPUT_DERIVATIVE_ORDER).contains(&order) {
                return Err(format!(
                    "derivative order {order} of {} is not provided: output derivatives are \
                     exact to order {MAX_OUTPUT_DERIVATIVE_ORDER} (maxOutputDerivativeOrder)",
                    var.name
                )
                .into());
            }
        }
        if M::EXPLICIT_TIME && !vrs.is_empty() {
            return Err(format!(
                "the outputs of {} are explicit functions of time: no output derivatives \
                 (maxOutputDerivativeOrder = 0)",
                table.info.model_identifier
            )
            .into());
        }
        let t = self.model.tangent(&self.time_direction()?)?;
        vrs.iter().map(|&vr| table.tangent(&t, vr)).collect()
    }

    /// The direction the knowns move in along time: each state with its ẋ, each Real input with
    /// its input derivative or, when it has none and the model holds it to first order, with
    /// the value of its rate input ([`crate::Variable::held_by`]).
    fn time_direction(&self) -> Result<M::Direction, ModelError> {
        let table = M::table();
        let mut d = self.model.direction();
        for (&state, v) in table.states().iter().zip(self.derivatives()?) {
            if v != 0.0 {
                table.seed(&mut d, state, v)?;
            }
        }
        let inputs = table
            .variables()
            .iter()
            .filter(|v| v.causality == Causality::Input && v.ty == VarType::Real);
        for var in inputs {
            let rate = match (self.input_derivatives.get(&var.vr), var.held_by) {
                (Some(&r), _) => r,
                (None, Some(by)) => table.get_real(&self.model, by)?,
                (None, None) => 0.0,
            };
            if rate != 0.0 {
                table.seed(&mut d, var.vr, rate)?;
            }
        }
        Ok(d)
    }

    /// The inputs with a derivative, with their values now.
    fn interpolated_inputs(&self) -> Result<Interpolated, ModelError> {
        let table = M::table();
        self.input_derivatives
            .iter()
            .map(|(&vr, &du)| Ok((vr, table.get_real(&self.model, vr)?, du)))
            .collect()
    }

    /// `model` at time `tau` (holds advanced to it), with the interpolated inputs set to their
    /// values `tau − t0` after the step's start `t0`.
    fn with_inputs_at(
        model: &M,
        inputs: &Interpolated,
        t0: f64,
        tau: f64,
    ) -> Result<M, ModelError> {
        let table = M::table();
        let mut m = model.clone();
        m.set_point(tau, &model.states(), true);
        for &(vr, u, du) in inputs {
            table.set_real(&mut m, vr, u + du * (tau - t0))?;
        }
        Ok(m)
    }
    pub fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        M::table().get_integer(&self.model, vr)
    }
    pub fn set_integer(&mut self, vr: u32, v: i32) -> Result<(), ModelError> {
        self.last_derivative = None;
        M::table().set_integer(&mut self.model, vr, v)
    }
    pub fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        M::table().get_boolean(&self.model, vr)
    }
    pub fn set_boolean(&mut self, vr: u32, v: bool) -> Result<(), ModelError> {
        self.last_derivative = None;
        M::table().set_boolean(&mut self.model, vr, v)
    }
    pub fn get_string(&self, vr: u32) -> Result<String, ModelError> {
        M::table().get_string(&self.model, vr)
    }
    pub fn set_string(&mut self, vr: u32, v: &str) -> Result<(), ModelError> {
        self.last_derivative = None;
        M::table().set_string(&mut self.model, vr, v)
    }

    /// The master's tolerance (if any) and start time.
    /// The time and tolerance bookkeeping of the model.
    pub fn clock(&self) -> &Clock {
        self.model.clock()
    }

    pub fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.last_derivative = None;
        self.model.clock_mut().setup(tolerance, start_time);
    }

    pub fn update_outputs(&mut self) -> Result<(), ModelError> {
        self.model.update_outputs()
    }

    pub fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        self.last_derivative = None;
        let events = self.model.exit_initialization()?;
        self.solver = Self::new_solver(&self.model);
        Ok(events)
    }

    pub fn time(&self) -> f64 {
        self.model.clock().time
    }

    /// The Real outputs that are not finite, as "name = value".
    pub fn non_finite_outputs(&self) -> Option<String> {
        M::table().non_finite_outputs(&self.model)
    }

    /// Integrates the active states from the model's time (the master's `t` agrees with it to the
    /// FMI layer's time resolution) to `t + h`. On error the model is unchanged.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError> {
        let t_end = t + h;
        let mut trial_solver = self.solver.clone();
        let clock = self.model.clock();
        trial_solver.max_steps = clock.max_steps;
        let budget = clock.max_step_time;
        // A budget beyond what the clock can represent (1e300 s) is no deadline.
        trial_solver.deadline = std::time::Duration::try_from_secs_f64(budget)
            .ok()
            .and_then(|d| std::time::Instant::now().checked_add(d));
        let x = self.model.states();
        let active = self.model.active_states();
        let model = &self.model;
        let t0 = model.clock().time;
        let inputs = self
            .interpolated_inputs()
            .map_err(|e| StepError::Error(e.0))?;
        // Linear in time: within its bounds over the step when it is at both ends.
        let table = M::table();
        for &(vr, u, du) in &inputs {
            if let Some(var) = table.find(vr) {
                var.check(u + du * h).map_err(|e| {
                    StepError::Discard(format!(
                        "input {} extrapolated with its derivative {du} over the step to \
                         t = {t_end}: {e}; state kept at t = {t}",
                        var.name
                    ))
                })?;
            }
        }
        // Interpolated inputs make each step's right-hand side its own: no carried derivative.
        // Taken, not copied: a failed step only costs the next one its first evaluation.
        let first = self.last_derivative.take().filter(|_| inputs.is_empty());
        let integrated = if active.is_empty() {
            Ok((x, Vec::new()))
        } else if active.len() == x.len() {
            let rhs = |tau: f64, x: &Vec<f64>| match inputs.is_empty() {
                true => model.derivatives_at(tau, x),
                false => Self::with_inputs_at(model, &inputs, t0, tau)
                    .ok()?
                    .derivatives_at(tau, x),
            };
            trial_solver
                .integrate_from(rhs, t0, x, first, t_end)
                .map(|(y, last, _stats)| (y, last))
        } else {
            // The active sub-vector, integrated on its own and scattered back for the model.
            let rhs = |tau: f64, xa: &Vec<f64>| match inputs.is_empty() {
                true => model.active_derivatives_at(tau, xa),
                false => Self::with_inputs_at(model, &inputs, t0, tau)
                    .ok()?
                    .active_derivatives_at(tau, xa),
            };
            let xa = active.iter().map(|&i| x[i]).collect();
            trial_solver
                .integrate_from(rhs, t0, xa, first, t_end)
                .map(|(xa, last, _stats)| {
                    let mut x = x.clone();
                    for (&i, v) in active.iter().zip(&xa) {
                        x[i] = *v;
                    }
                    (x, last)
                })
        };
        let (x, last) = integrated.map_err(|e| {
            let why = match e {
                SolverError::OverTime { t: reached } => format!(
                    "the step took longer than its wall-clock budget max_step_time = {budget} s \
                     (stopped at t = {reached})"
                ),
                e => e.to_string(),
            };
            StepError::Discard(format!(
                "integration from t = {t} to {t_end} failed: {why}; state kept at t = {t}"
            ))
        })?;
        let mut trial = self.model.clone();
        trial.set_point(t_end, &x, true);
        // The interpolated inputs as they are at the end of the step.
        for &(vr, u, du) in &inputs {
            table.set_real(&mut trial, vr, u + du * h).map_err(|e| {
                StepError::Discard(format!("{e} at t = {t_end}; state kept at t = {t}"))
            })?;
        }
        trial.update_outputs().map_err(|e| {
            StepError::Discard(format!("{e} at t = {t_end}; state kept at t = {t}"))
        })?;
        self.model = trial;
        self.solver = trial_solver;
        self.last_derivative = (inputs.is_empty() && !last.is_empty()).then_some(last);
        Ok(())
    }

    /// The model's state: the table's fingerprint, every parameter and input, the clock, what
    /// the model saves, and the solver's next step.
    pub fn serialize(&self) -> Vec<u8> {
        let table = M::table();
        let mut w = ByteWriter::default();
        w.u32(M::STATE_VERSION).u64(table.fingerprint());
        table.write_values(&self.model, &mut w);
        self.model.clock().write(&mut w);
        self.model.save(&mut w);
        write_solver_step(&mut w, self.solver.h_next);
        w.u32(self.input_derivatives.len() as u32);
        for (&vr, &du) in &self.input_derivatives {
            w.u32(vr).f64(du);
        }
        w.bytes
    }

    /// Inverse of [`CoSim::serialize`], into a new model: every value through its setter, then
    /// the clock and the model's own part. On error this model is unchanged.
    pub fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let table = M::table();
        let mut r = ByteReader::new(bytes);
        r.expect_version("model state version", M::STATE_VERSION)?;
        if r.u64("variable table")? != table.fingerprint() {
            return Err(format!(
                "serialized state of {} with other variables (a different version of the FMU)",
                table.info.model_identifier
            )
            .into());
        }
        let mut model = M::new(self.resources.clone());
        table.read_values(&mut model, &mut r)?;
        model.clock_mut().read(&mut r)?;
        model.restore(&mut r)?;
        let h_next = read_solver_step(&mut r)?;
        let mut restored = Self {
            model,
            solver: Self::new_solver(&self.model),
            resources: self.resources.clone(),
            input_derivatives: BTreeMap::new(),
            last_derivative: None,
        };
        for _ in 0..r.u32("input derivatives")? {
            let vr = r.u32("input derivative")?;
            let du = r.f64("input derivative")?;
            restored
                .set_input_derivative(vr, MAX_INPUT_DERIVATIVE_ORDER, du)
                .map_err(|e| ModelError(format!("serialized state: {e}")))?;
        }
        r.finish()?;
        restored.solver = Self::new_solver(&restored.model);
        restored.solver.h_next = h_next;
        *self = restored;
        Ok(())
    }

    /// Checks a state vector from the master: the declared length, every value finite. (Values
    /// of inactive states are accepted and ignored: a master's finite-difference Jacobian, as
    /// CVode's, perturbs every state.)
    fn checked_states(x: &[f64]) -> Result<(), ModelError> {
        let table = M::table();
        let n = table.number_of_states();
        if x.len() != n {
            return Err(format!("{} states given, the model has {n}", x.len()).into());
        }
        for (&state, v) in table.states().iter().zip(x) {
            check_finite(table.name(state), *v)
                .map_err(|e| ModelError(format!("{e} (continuous state)")))?;
        }
        Ok(())
    }

    pub fn continuous_states(&self) -> Vec<f64> {
        self.model.states()
    }

    /// Sets the continuous states; inputs keep their set values.
    pub fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        Self::checked_states(x)?;
        self.last_derivative = None;
        let t = self.time();
        self.model.set_point(t, x, false);
        Ok(())
    }

    /// Sets continuous state `i` alone (an element of the vector [`CoSim::set_continuous_states`]
    /// sets), the others as they are.
    pub fn set_state(&mut self, i: usize, x: f64) -> Result<(), ModelError> {
        let mut states = self.continuous_states();
        states[i] = x;
        self.set_continuous_states(&states)
    }

    /// Sets the model time; states and inputs keep their values.
    pub fn set_time(&mut self, t: f64) -> Result<(), ModelError> {
        let t = check_finite("time", t)?;
        self.last_derivative = None;
        let x = self.model.states();
        self.model.set_point(t, &x, false);
        Ok(())
    }

    /// ẋ at the current time, states and inputs.
    pub fn derivatives(&self) -> Result<Vec<f64>, ModelError> {
        let t = self.time();
        self.model
            .derivatives_at(t, &self.model.states())
            .ok_or_else(|| ModelError(format!("the derivatives cannot be evaluated at t = {t}")))
    }

    pub fn nominals(&self) -> Vec<f64> {
        self.model.nominals()
    }

    /// The exact directional derivative: for `seeds` on known value references (states and
    /// Real inputs; a known given twice adds up), the derivative of each of the `unknowns`
    /// (outputs and state derivatives).
    pub fn directional_derivative(
        &self,
        seeds: &[(u32, f64)],
        unknowns: &[u32],
    ) -> Result<Vec<f64>, ModelError> {
        let table = M::table();
        let mut d = self.model.direction();
        for &(known, seed) in seeds {
            table.seed(&mut d, known, seed)?;
        }
        let t = self.model.tangent(&d)?;
        unknowns.iter().map(|&u| table.tangent(&t, u)).collect()
    }
}
