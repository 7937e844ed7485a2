//! The `line-section` generator: a multi-span line section (dead-end towers at both ends,
//! suspension points between, a wind field with one station per span) from one case file, as an
//! SSP for libcosim and fmpy.ssp, as one parameter set of the monolithic LineSection FMU under
//! the same `component.variable` names, and the engineering report of a recorded run.
//! docs/line-generator.md describes the case format and the report.

pub mod case;
pub mod report;
pub mod ssp;

pub use case::{Case, Component, Params, Value};

#[cfg(test)]
mod tests;
