//! The clock and integrator settings of a model that integrates its state inside `fmi2DoStep`:
//! model time, start time, the relative tolerance (parameter `rel_tol`, overridden by the one
//! `fmi2SetupExperiment` defines) and the internal step budget (parameter `max_steps`), with one
//! `do_step` that integrates from the model time to the communication point or leaves the state
//! untouched on failure.

use super::bytes::{ByteReader, ByteWriter};
use super::model::StepError;
use crate::solver::{Dopri5, OdeState};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Clock {
    pub rel_tol: f64,
    pub tolerance_from_master: Option<f64>,
    pub max_steps: i32,
    pub start_time: f64,
    pub time: f64,
}

impl Clock {
    pub fn new(rel_tol: f64, max_steps: i32) -> Self {
        Self {
            rel_tol,
            tolerance_from_master: None,
            max_steps,
            start_time: 0.0,
            time: 0.0,
        }
    }

    /// `fmi2SetupExperiment`.
    pub fn setup(&mut self, tolerance: Option<f64>, start_time: f64) {
        self.tolerance_from_master = tolerance;
        self.start_time = start_time;
        self.time = start_time;
    }

    /// The relative tolerance in force.
    pub fn rtol(&self) -> f64 {
        self.tolerance_from_master.unwrap_or(self.rel_tol)
    }

    /// "initialised at t = … with rtol = … (from …)", for the initialisation event.
    pub fn describe(&self) -> String {
        format!(
            "initialised at t = {} with rtol = {:e}{}",
            self.time,
            self.rtol(),
            if self.tolerance_from_master.is_some() {
                " (from fmi2SetupExperiment)"
            } else {
                " (parameter rel_tol)"
            }
        )
    }

    /// Integrates `state` with `rhs(t, y)` from the model time to `t + h` and advances the clock;
    /// on failure `state`, `solver` and the clock are unchanged and the step is discarded.
    pub fn do_step<S: OdeState>(
        &mut self,
        solver: &mut Dopri5<S>,
        state: &mut S,
        t: f64,
        h: f64,
        rhs: impl FnMut(f64, &S) -> Option<S>,
    ) -> Result<(), StepError> {
        let mut trial = solver.clone();
        trial.max_steps = self.max_steps as usize;
        let t_end = t + h;
        match trial.integrate(rhs, self.time, state.clone(), t_end) {
            Ok((y, _stats)) => {
                *state = y;
                *solver = trial;
                self.time = t_end;
                Ok(())
            }
            Err(e) => Err(StepError::Discard(format!(
                "integration from t = {t} to {t_end} failed: {e}; state kept at t = {t}"
            ))),
        }
    }

    pub fn write(&self, w: &mut ByteWriter) {
        w.f64(self.rel_tol);
        w.opt_f64(self.tolerance_from_master);
        w.u32(self.max_steps as u32)
            .f64(self.start_time)
            .f64(self.time);
    }

    pub fn read(r: &mut ByteReader) -> Result<Self, String> {
        Ok(Self {
            rel_tol: r.f64("rel_tol")?,
            tolerance_from_master: r.opt_f64("tolerance")?,
            max_steps: i32::try_from(r.u32("max_steps")?).map_err(|_| "max_steps out of range")?,
            start_time: r.f64("start time")?,
            time: r.f64("time")?,
        })
    }
}
