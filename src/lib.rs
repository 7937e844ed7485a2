//! Quasi-steady 3DOF (x, y, θ) aeroelastic model of an iced cable section, packaged as an
//! FMI 2.0 co-simulation unit.
//!
//! Layout: [`physics`] (equations, no FMI types) → [`solver`] (time integration) →
//! [`stability`] (linearised criteria of the seed's Eqs. 14–24, on the same physics) →
//! [`section`] (the section model as an FMU model: variables, start values, doStep) →
//! [`fmi2`] (generic FMI 2.0 glue: state machine, logging, FMU state, C exports; no physics) →
//! [`packaging`] (modelDescription.xml and the .fmu archive).

pub mod cli;
pub mod files;
pub mod fmi2;
pub mod fmi3;
pub mod packaging;
pub mod physics;
pub mod plotting;
pub mod rotorcraft;
pub mod section;
pub mod solver;
pub mod span;
pub mod stability;
pub mod study;
pub mod tower;
pub mod wind;
