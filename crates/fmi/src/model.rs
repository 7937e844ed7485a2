//! What a model supplies to the FMI core besides its variable table ([`Variables`], generated
//! by [`crate::variables!`]): its continuous-state view ([`Continuous`]), ẋ = f(t, x, u),
//! y = g(t, x, u). The same right-hand side serves Model Exchange (the master integrates) and
//! co-simulation ([`crate::CoSim`] integrates inside the step), so no model is written twice.

use std::path::PathBuf;

use crate::bytes::{ByteReader, ByteWriter};
use crate::clock::Clock;
use crate::error::{check_finite, ModelError};
use crate::variables::{Variable, Variables};

/// A model given by its continuous states. Parameters, inputs and outputs are read and written
/// through the table's accessors; the model supplies the equations. All methods run inside the
/// FMI layers' `catch_unwind`; none may rely on global state.
pub trait Continuous: Variables + Clone + Send {
    /// A model before its start values (the table applies those through the setters).
    /// `resources` is the FMU's resources folder.
    fn new(resources: Option<PathBuf>) -> Self;

    /// Time, tolerance and step budget.
    fn clock(&self) -> &Clock;
    fn clock_mut(&mut self) -> &mut Clock;

    /// Recomputes the outputs from the current time, states and inputs (before initialisation,
    /// validates the parameters and loads the data files first). Default: nothing to cache (the
    /// outputs are read from the states).
    fn update_outputs(&mut self) -> Result<(), ModelError> {
        Ok(())
    }

    /// Validates everything, loads data files, fixes the initial state; returns the events to
    /// log.
    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError>;

    /// The states, in the order of the `der(·)` variables.
    fn states(&self) -> Vec<f64>;

    /// Their nominal magnitudes: the integrators' absolute-tolerance scale.
    fn nominals(&self) -> Vec<f64>;

    /// Indices of the states that move, in the order the co-simulation step integrates them
    /// (default: all). The others stay 0 with ẋ = 0 and zero Jacobian rows and columns (values a
    /// master sets there are ignored and read back 0): a model declaring its largest state
    /// vector integrates only what its parameters use.
    fn active_states(&self) -> Vec<usize> {
        (0..self.states().len()).collect()
    }

    /// The co-simulation solver's absolute tolerances over the active states: 10⁻³ · rtol ·
    /// nominal.
    fn absolute_tolerances(&self) -> Vec<f64> {
        let nominals = self.nominals();
        let rtol = self.clock().rtol();
        self.active_states()
            .iter()
            .map(|&i| 1e-3 * rtol * nominals[i])
            .collect()
    }

    /// ẋ at time `t ≥ time` and states `x`, with the inputs as the model holds them over a
    /// communication step (at `t = time`: as set). `None`: not evaluable there.
    fn derivatives_at(&self, t: f64, x: &[f64]) -> Option<Vec<f64>>;

    /// ẋ of the active states only, for active states `xa` (the others at their current
    /// values). A model whose equations live on its active states overrides it to skip the
    /// spreading.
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

    /// The zero direction.
    fn direction(&self) -> Self::Direction;

    /// The exact derivative of every unknown along `d` at the current point.
    fn tangent(&self, d: &Self::Direction) -> Result<Self::Tangent, ModelError>;

    /// True for a model whose outputs are explicit functions of time beyond its states and
    /// inputs (a wind record, synthesised turbulence): their time derivatives are not the
    /// tangent along (ẋ, u̇), so [`crate::CoSim::output_derivatives`] refuses them and the model
    /// description declares no output derivatives. Default: time enters only through the states
    /// and the inputs.
    const EXPLICIT_TIME: bool = false;

    /// Layout version of [`Continuous::save`] (bump on any change).
    const STATE_VERSION: u32;

    /// Writes what the serialized FMU state needs beyond the variables' values and the clock
    /// (which the core writes): the states, loaded files, held inputs' age, … Default: the
    /// states.
    fn save(&self, w: &mut ByteWriter) {
        for v in self.states() {
            w.f64(v);
        }
    }

    /// Inverse of [`Continuous::save`], on a model whose variables and clock are already
    /// restored; ends with a consistent model (outputs computed) or an error. Default: the
    /// states, each finite.
    fn restore(&mut self, r: &mut ByteReader) -> Result<(), ModelError> {
        let mut x = self.states();
        for v in x.iter_mut() {
            *v = check_finite("state", r.f64("state")?)?;
        }
        let t = self.clock().time;
        self.set_point(t, &x, false);
        self.update_outputs()
    }
}

impl<M: Continuous> Variable<M> {
    /// The integrator's relative tolerance `rel_tol` every integrating model has, kept in its
    /// clock, in the range the integrator accepts.
    pub fn rel_tol(start: f64) -> Self {
        let range = icedsection_numerics::REL_TOL_RANGE;
        Self::parameter(
            "rel_tol",
            "1",
            "Relative tolerance of the Dormand-Prince 5(4) integrator, used unless the master gives one",
        )
        .start(start)
        .min(*range.start())
        .max(*range.end())
        .real(|m| m.clock().rel_tol, |m, v| m.clock_mut().rel_tol = v)
    }

    /// The wall-clock budget `max_step_time` of one communication step, kept in the model's
    /// clock ([`crate::clock::MAX_STEP_TIME`] unless the master sets another).
    pub fn max_step_time() -> Self {
        Self::parameter(
            "max_step_time",
            "s",
            "Wall-clock time one communication step may take (Discard beyond, naming this budget)",
        )
        .start(crate::clock::MAX_STEP_TIME)
        .above(0.0)
        .real(
            |m| m.clock().max_step_time,
            |m, v| m.clock_mut().max_step_time = v,
        )
    }

    /// The step budget `max_steps` of one communication step, kept in the model's clock.
    pub fn max_steps(start: i32) -> Self {
        Self::parameter(
            "max_steps",
            "",
            "Maximum internal integrator steps per communication step (Discard beyond)",
        )
        .start(start)
        .min(1.0)
        .integer(
            |m| m.clock().max_steps as i32,
            |m, v| {
                m.clock_mut().max_steps = v as usize;
                Ok(())
            },
        )
    }
}
