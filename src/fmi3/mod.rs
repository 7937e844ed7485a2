//! The generic FMI 3.0 layer: C types and the C API (Model Exchange and co-simulation) over the
//! instance core of [`crate::fmi2`], model-agnostic like it; a model's cdylib exports both.

pub mod api;
pub mod sys;
