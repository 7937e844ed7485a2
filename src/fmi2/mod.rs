//! Generic FMI 2.0 co-simulation glue, free of physics (in the spirit of the Modelica
//! Reference-FMUs' `fmi2Functions.c` + `cosimulation.c`): a model implements [`model::Model`] and
//! its cdylib calls [`export_fmi2!`](crate::export_fmi2).

pub mod api;
pub mod bytes;
pub mod clock;
pub mod continuous;
pub mod data_file;
pub mod hold;
pub mod instance;
pub mod model;
#[cfg(test)]
pub mod state_tests;
pub mod sys;
pub mod uri;

pub use model::{
    Causality, Model, ModelError, ModelInfo, Start, StepError, UnitDef, VarType, Variability,
    Variable,
};
