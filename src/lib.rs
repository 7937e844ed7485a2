//! Aeroelastic co-simulation units for iced cables and tethered systems: the command-line tools
//! (`src/bin`) and the integration tests (`tests/`) over the workspace's crates, in their layers
//! bottom up:
//!
//! * [`numerics`]: ODE integration, quadrature, eigenvalues, Routh–Hurwitz, data files.
//! * [`physics`]: the iced section (seed 000), the cable span (seed 002), the support tower, wind
//!   synthesis, the tethered rotorcraft (seed 001). No FMI.
//! * [`fmi`]: the FMI core, the same for FMI 2.0 and 3.0 (variable tables, the continuous view
//!   and co-simulation, the instance state machine, FMU states); the ABI layers
//!   `icedsection-fmi2` and `icedsection-fmi3` sit beside it.
//! * [`models`]: the five FMU models and their registry.
//! * [`analysis`]: section and rotorcraft stability, span response studies, plots.
//! * [`packaging`]: modelDescription.xml, documentation and `.fmu` archives.
//!
//! docs/design/layers.md draws the layers and follows one call from the C ABI to the physics.

pub mod cli;
pub mod line_section;

pub use icedsection_analysis as analysis;
pub use icedsection_fmi as fmi;
pub use icedsection_models as models;
pub use icedsection_numerics as numerics;
pub use icedsection_packaging as packaging;
pub use icedsection_physics as physics;
