//! The physics of the project, free of FMI types: the FMUs, the stability analyses, the CLIs and
//! the tests all call these functions.
//!
//! * [`section`]: the quasi-steady 3DOF iced section (seed 000, Eqs. 1–13) and its geometry.
//! * [`span`]: the inclined iced cable span built on the section's loads (seed 002).
//! * [`tower`]: the support (tower top) as three single-DOF oscillators.
//! * [`suspension`]: a suspension insulator string, a rigid pendulum under two span ends.
//! * [`line`]: a line section of spans, suspension strings and towers as one system.
//! * [`wind`]: wind records, steps and synthesised turbulence (Kaimal, von Kármán).
//! * [`rotorcraft`]: the tethered rotorcraft (seed 001, Eqs. 1–25) and its stability quartic.
//! * [`atmosphere`]: the standard atmosphere.
//!
//! Import order, bottom up with no cycle: atmosphere, section → span; tower → suspension; span, suspension → line; wind;
//! atmosphere → rotorcraft.

use std::fmt;

pub mod atmosphere;
pub mod line;
pub mod rotorcraft;
pub mod section;
pub mod span;
pub mod suspension;
pub mod tower;
pub mod wind;

// The section's vocabulary, which the span and most callers share, at the crate root.
pub use section::{
    aero_loads, check_wind, evaluate, evaluate_with_support, mechanical_energy,
    mechanical_energy_with_support, relative_flow, state_derivative, state_derivative_with_support,
    support_reaction, AeroLoads, AeroTable, CoeffSample, Evaluation, LoadFormulation, RelativeFlow,
    SectionParams, State, Support, TableError, Tangent, Wind, STATE_LEN, THETA, X, Y,
};

/// A parameter outside its physical range; names the parameter.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamError {
    pub name: &'static str,
    pub value: f64,
    pub requirement: &'static str,
}

impl ParamError {
    pub fn new(name: &'static str, value: f64, requirement: &'static str) -> Self {
        Self {
            name,
            value,
            requirement,
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} = {} is invalid: {}",
            self.name, self.value, self.requirement
        )
    }
}

impl std::error::Error for ParamError {}
