//! The continuous-state view of a model, ẋ = f(t, x, u), y = g(t, x, u), and the co-simulation
//! built on it: [`CoSim`] integrates the same right-hand side that Model Exchange hands to the
//! master's integrator, with the Dormand–Prince 5(4) solver inside `fmi2DoStep`, so no model is
//! written twice (the pattern of the Reference-FMUs' `cosimulation.c`, with error control).

use std::path::PathBuf;

use super::bytes::{ByteReader, ByteWriter};
use super::clock::{read_solver_step, write_solver_step};
use super::model::{check_finite, Model, ModelError, ModelInfo, StepError};
use crate::solver::Dopri5;

/// A model given by its continuous states. Variables other than the states are read and written
/// by value reference as in [`Model`]; outputs follow from the current time, states and inputs.
pub trait Continuous: Clone + Send + 'static {
    fn info() -> &'static ModelInfo;
    fn new(resources: Option<PathBuf>) -> Self;

    fn get_real(&self, vr: u32) -> Result<f64, ModelError>;
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError>;
    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        Err(super::model::no_variable("Integer", vr))
    }
    fn set_integer(&mut self, vr: u32, _value: i32) -> Result<(), ModelError> {
        Err(super::model::no_variable("Integer", vr))
    }
    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        Err(super::model::no_variable("Boolean", vr))
    }
    fn set_boolean(&mut self, vr: u32, _value: bool) -> Result<(), ModelError> {
        Err(super::model::no_variable("Boolean", vr))
    }
    fn get_string(&self, vr: u32) -> Result<String, ModelError> {
        Err(super::model::no_variable("String", vr))
    }
    fn set_string(&mut self, vr: u32, _value: &str) -> Result<(), ModelError> {
        Err(super::model::no_variable("String", vr))
    }

    /// `fmi2SetupExperiment`: tolerance (if defined) and start time.
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64);
    /// Recomputes the outputs (and `der(·)` values) from the current time, states and inputs.
    fn update_outputs(&mut self) -> Result<(), ModelError>;
    /// Validates everything, loads data files and fixes the initial state.
    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError>;
    fn time(&self) -> f64;

    /// The states, in the order of the model's `der(·)` variables.
    fn states(&self) -> Vec<f64>;
    /// Their nominal magnitudes: the integrators' absolute-tolerance scale.
    fn nominals(&self) -> Vec<f64>;
    /// Indices of the states that move, in the order the co-simulation step integrates them
    /// (default: all, in state order). The others stay 0 with ẋ = 0 and zero Jacobian rows and
    /// columns (values a master sets there are ignored and read back 0): a model declaring its
    /// largest state vector integrates only what its parameters use, with the error norm and
    /// steps of that smaller system.
    fn active_states(&self) -> Vec<usize> {
        (0..self.states().len()).collect()
    }
    /// The co-simulation solver's absolute tolerances over the active states: 10⁻³ · rtol ·
    /// nominal unless a model keeps an older rounding of the same scale.
    fn absolute_tolerances(&self) -> Vec<f64> {
        let nominals = self.nominals();
        let rtol = self.rtol();
        self.active_states()
            .iter()
            .map(|&i| 1e-3 * rtol * nominals[i])
            .collect()
    }
    /// Relative tolerance in force and the internal step budget of one communication step.
    fn rtol(&self) -> f64;
    fn max_steps(&self) -> usize;
    /// ẋ at time `t ≥ time()` and states `x`, with the inputs as the model holds them over a
    /// communication step (at `t = time()`: the inputs as set). `None`: not evaluable there.
    fn derivatives_at(&self, t: f64, x: &[f64]) -> Option<Vec<f64>>;
    /// ẋ of the active states only, for active states `xa` (the inactive ones at their current
    /// values): what the co-simulation integrates when not all states are active. A model whose
    /// equations live on its active states overrides it to skip the spreading.
    fn active_derivatives_at(&self, t: f64, xa: &[f64]) -> Option<Vec<f64>> {
        let active = self.active_states();
        let mut x = self.states();
        for (&i, v) in active.iter().zip(xa) {
            x[i] = *v;
        }
        let d = self.derivatives_at(t, &x)?;
        Some(active.iter().map(|&i| d[i]).collect())
    }
    /// Moves the model to time `t` and states `x`. `advance_inputs`: an accepted co-simulation
    /// step, input holds move along with it; otherwise (Model Exchange) inputs keep their values.
    fn set_point(&mut self, t: f64, x: &[f64], advance_inputs: bool);
    /// Exact directional derivative at the current point: for seeds on known value references
    /// (states and Real inputs), the derivative of every output and `der(·)` variable.
    fn directional_derivative(&self, seeds: &[(u32, f64)]) -> Result<Vec<(u32, f64)>, ModelError>;

    /// Explicit, versioned byte encoding of the model's state (without the co-simulation solver).
    fn serialize(&self) -> Vec<u8>;
    /// Inverse of [`Continuous::serialize`]; on error the model must be unchanged.
    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError>;
}

/// The error for a directional-derivative known that is neither a state nor a Real input of the
/// model described by `info` (the glue prefixes the function name).
pub fn not_a_known(info: &ModelInfo, vr: u32) -> ModelError {
    ModelError(format!(
        "value reference {vr} ({}) is not a state or a Real input",
        super::model::variable_name(info.variables, vr)
    ))
}

/// A [`Continuous`] model as a co-simulation [`Model`] (and its Model Exchange view).
#[derive(Debug, Clone)]
pub struct CoSim<M> {
    model: M,
    solver: Dopri5<Vec<f64>>,
}

impl<M: Continuous> CoSim<M> {
    /// The continuous model inside.
    pub fn inner(&self) -> &M {
        &self.model
    }

    /// A solver for the model's tolerance and absolute tolerances over its active states.
    fn new_solver(model: &M) -> Dopri5<Vec<f64>> {
        Dopri5::new(model.rtol(), model.absolute_tolerances())
    }

    /// Checks a state vector from the master: the declared length, every value finite. (Values
    /// of inactive states are accepted and ignored: a master's finite-difference Jacobian, as
    /// CVode's, perturbs every state.)
    fn checked_states(x: &[f64]) -> Result<(), ModelError> {
        let n = M::info().number_of_states();
        if x.len() != n {
            return Err(format!("{} states given, the model has {n}", x.len()).into());
        }
        for ((der, state), v) in M::info().derivatives().zip(x) {
            let name = super::model::variable_name(M::info().variables, state);
            check_finite(name, *v)
                .map_err(|e| ModelError(format!("{e} (state of {})", der.name)))?;
        }
        Ok(())
    }
}

impl<M: Continuous> Model for CoSim<M> {
    fn info() -> &'static ModelInfo {
        M::info()
    }

    fn new(resources: Option<PathBuf>) -> Self {
        let model = M::new(resources);
        let solver = Self::new_solver(&model);
        Self { model, solver }
    }

    fn get_real(&self, vr: u32) -> Result<f64, ModelError> {
        self.model.get_real(vr)
    }
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError> {
        self.model.set_real(vr, value)
    }
    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        self.model.get_integer(vr)
    }
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError> {
        self.model.set_integer(vr, value)
    }
    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        self.model.get_boolean(vr)
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ModelError> {
        self.model.set_boolean(vr, value)
    }
    fn get_string(&self, vr: u32) -> Result<String, ModelError> {
        self.model.get_string(vr)
    }
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), ModelError> {
        self.model.set_string(vr, value)
    }

    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.model.setup_experiment(tolerance, start_time);
    }

    fn update_outputs(&mut self) -> Result<(), ModelError> {
        self.model.update_outputs()
    }

    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError> {
        let events = self.model.exit_initialization()?;
        self.solver = Self::new_solver(&self.model);
        Ok(events)
    }

    fn time(&self) -> f64 {
        self.model.time()
    }

    /// Integrates from the model's own time (the master's `t` agrees with it to the glue's time
    /// resolution) to `t + h`, as the models' own solvers did, and only the active states.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError> {
        let t_end = t + h;
        let mut trial_solver = self.solver.clone();
        trial_solver.max_steps = self.model.max_steps();
        let x = self.model.states();
        let active = self.model.active_states();
        let model = &self.model;
        let integrated = if active.is_empty() {
            Ok(x)
        } else if active.len() == x.len() {
            let rhs = |tau: f64, x: &Vec<f64>| model.derivatives_at(tau, x);
            trial_solver
                .integrate(rhs, model.time(), x, t_end)
                .map(|(y, _stats)| y)
        } else {
            // The active sub-vector, integrated on its own and scattered back for the model.
            let rhs = |tau: f64, xa: &Vec<f64>| model.active_derivatives_at(tau, xa);
            let xa = active.iter().map(|&i| x[i]).collect();
            trial_solver
                .integrate(rhs, model.time(), xa, t_end)
                .map(|(xa, _stats)| {
                    let mut x = x.clone();
                    for (&i, v) in active.iter().zip(&xa) {
                        x[i] = *v;
                    }
                    x
                })
        };
        let x = integrated.map_err(|e| {
            StepError::Discard(format!(
                "integration from t = {t} to {t_end} failed: {e}; state kept at t = {t}"
            ))
        })?;
        let mut trial = self.model.clone();
        trial.set_point(t_end, &x, true);
        trial.update_outputs().map_err(|e| {
            StepError::Discard(format!("{e} at t = {t_end}; state kept at t = {t}"))
        })?;
        self.model = trial;
        self.solver = trial_solver;
        Ok(())
    }

    fn serialize(&self) -> Vec<u8> {
        let mut w = ByteWriter::default();
        w.blob(&self.model.serialize());
        write_solver_step(&mut w, self.solver.h_next);
        w.bytes
    }

    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = ByteReader::new(bytes);
        let payload = r.blob("model state")?;
        let h_next = read_solver_step(&mut r)?;
        r.finish()?;
        let mut model = self.model.clone();
        model.deserialize(payload)?;
        let mut solver = Self::new_solver(&model);
        solver.h_next = h_next;
        self.model = model;
        self.solver = solver;
        Ok(())
    }

    fn continuous_states(&self) -> Result<Vec<f64>, ModelError> {
        Ok(self.model.states())
    }

    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        Self::checked_states(x)?;
        let t = self.model.time();
        self.model.set_point(t, x, false);
        Ok(())
    }

    fn set_time(&mut self, t: f64) -> Result<(), ModelError> {
        let t = check_finite("time", t)?;
        let x = self.model.states();
        self.model.set_point(t, &x, false);
        Ok(())
    }

    fn derivatives(&self) -> Result<Vec<f64>, ModelError> {
        let t = self.model.time();
        self.model
            .derivatives_at(t, &self.model.states())
            .ok_or_else(|| ModelError(format!("the derivatives cannot be evaluated at t = {t}")))
    }

    fn nominals(&self) -> Result<Vec<f64>, ModelError> {
        Ok(self.model.nominals())
    }

    fn directional_derivative(&self, seeds: &[(u32, f64)]) -> Result<Vec<(u32, f64)>, ModelError> {
        self.model.directional_derivative(seeds)
    }
}
