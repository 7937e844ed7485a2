//! Time integration used inside `fmi2DoStep`.

pub mod dopri5;

pub use dopri5::{Dopri5, OdeState, SolverError, Stats};

/// Relative tolerances the FMUs accept for their integrator (parameter `rel_tol`).
pub fn check_rel_tol(v: f64) -> Result<f64, String> {
    if v.is_finite() && (1e-14..=0.1).contains(&v) {
        Ok(v)
    } else {
        Err(format!("rel_tol = {v} is invalid: must be in [1e-14, 0.1]"))
    }
}
