//! Physics core of the quasi-steady 3DOF iced-section model (seed paper, Eqs. 1–13).
//! Free of FMI types: the FMU, the stability analysis and the tests all call these functions.

pub mod aero_table;
pub mod aerodynamics;
pub mod dynamics;
pub mod params;

pub use aero_table::{AeroTable, CoeffSample, TableError};
pub use aerodynamics::{aero_loads, relative_flow, AeroLoads, RelativeFlow, Wind};
pub use dynamics::{evaluate, mechanical_energy, state_derivative, Evaluation, State, STATE_LEN};
pub use params::{ParamError, SectionParams, THETA, X, Y};
