//! Physics core: the quasi-steady 3DOF iced-section model (seed 000, Eqs. 1–13), the iced cable
//! span built on it (seed 002, [`span`]), the tethered rotorcraft (seed 001, Eqs. 1–24,
//! [`rotorcraft`]) and the standard atmosphere ([`atmosphere`]). Free of FMI types: the FMUs, the
//! stability analyses and the tests all call these functions.

pub mod aero_derivatives;
pub mod aero_table;
pub mod aerodynamics;
pub mod atmosphere;
pub mod dynamics;
pub mod geometry;
pub mod params;
pub mod quadrature;
pub mod rotorcraft;
pub mod span;

pub use aero_table::{AeroTable, CoeffSample, TableError};
pub use aerodynamics::{
    aero_loads, check_wind, relative_flow, AeroLoads, LoadFormulation, RelativeFlow, Wind,
};
pub use dynamics::{
    evaluate, evaluate_with_support, mechanical_energy, mechanical_energy_with_support,
    state_derivative, state_derivative_with_support, support_reaction, Evaluation, State, Support,
    Tangent, STATE_LEN,
};
pub use params::{ParamError, SectionParams, THETA, X, Y};
