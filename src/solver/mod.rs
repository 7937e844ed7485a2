//! Time integration used inside `fmi2DoStep`.

pub mod dopri5;

pub use dopri5::{Dopri5, SolverError, Stats};
