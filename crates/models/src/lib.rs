//! The FMU models on the FMI core: each is one folder whose variable table (`variables.rs`) is its
//! only declaration, and whose `mod.rs` joins the table to the physics. The [`registry`] lists
//! them for the FMU libraries, the packaging and the build.

pub mod initial_state;
pub mod line;
pub mod ports;
pub mod quasi_steady;
pub mod registry;
pub mod rotorcraft;
pub mod section;
pub mod span;
pub mod suspension;
pub mod tower;
pub mod wind;
pub mod windfield;
