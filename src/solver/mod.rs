//! Time integration used inside `fmi2DoStep`.

pub mod dopri5;

pub use dopri5::{Dopri5, OdeState, SolverError, Stats};

/// The range of relative tolerances the integrator accepts.
pub const REL_TOL_RANGE: std::ops::RangeInclusive<f64> = 1e-14..=0.1;

/// The one rule for a relative tolerance, whoever gives it (the parameter `rel_tol`, the master's
/// `fmi2SetupExperiment` tolerance, a serialized state): `v` when in [`REL_TOL_RANGE`], else an
/// error naming `name`.
pub fn check_tolerance(name: &str, v: f64) -> Result<f64, String> {
    if REL_TOL_RANGE.contains(&v) {
        Ok(v)
    } else {
        Err(format!(
            "{name} = {v} is invalid: must be in [{:e}, {}]",
            REL_TOL_RANGE.start(),
            REL_TOL_RANGE.end()
        ))
    }
}

/// Relative tolerances the FMUs accept for their integrator (parameter `rel_tol`).
pub fn check_rel_tol(v: f64) -> Result<f64, String> {
    check_tolerance("rel_tol", v)
}
