//! What a model supplies to the generic FMI 2.0 glue: its variable table (the single source of
//! truth for `modelDescription.xml` and for value-reference dispatch) and the [`Model`] trait.

use std::fmt;
use std::path::PathBuf;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Continuous,
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
    /// Calculated outputs have no start value.
    None,
}

/// One row of the variable table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    pub name: &'static str,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub start: Start,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub description: &'static str,
    /// For outputs: value references of the inputs this output depends on directly.
    pub depends_on: &'static [u32],
}

impl Variable {
    /// FMI 2.0 `initial` attribute implied by causality (exact for parameters and inputs'
    /// start values, calculated for outputs).
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality {
            Causality::Parameter => Some("exact"),
            Causality::Input => None,
            Causality::Output => Some("calculated"),
        }
    }

    /// True when the variable may be set in the given phase (FMI 2.0 §4.2.4 state table).
    pub fn settable(&self, phase: Phase) -> bool {
        match phase {
            Phase::Instantiated | Phase::Initialization => self.causality != Causality::Output,
            Phase::Stepping => {
                self.causality == Causality::Input || self.variability == Variability::Tunable
            }
        }
    }
}

/// Phases of the FMU life cycle relevant to setters.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    Initialization,
    Stepping,
}

/// A unit and its SI base-unit exponents (kg, m, s, rad) with optional display units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitDef {
    pub name: &'static str,
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
    /// (name, factor) with value_in_display_unit = factor · value.
    pub display: &'static [(&'static str, f64)],
}

/// Identity and capabilities of a model, as written to `modelDescription.xml`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub guid: &'static str,
    pub description: &'static str,
    pub version: &'static str,
    pub variables: &'static [Variable],
    pub units: &'static [UnitDef],
    /// (start, stop, tolerance, step size).
    pub default_experiment: (f64, f64, f64, f64),
}

/// Log categories declared by every FMU of this crate: (name, description).
pub const LOG_CATEGORIES: [(&str, &str); 5] = [
    (
        "logEvents",
        "Initialisation, table loading, reset and FMU-state events",
    ),
    ("logStatusWarning", "Messages with status fmi2Warning"),
    (
        "logStatusDiscard",
        "Messages with status fmi2Discard (a step that could not be completed)",
    ),
    (
        "logStatusError",
        "Messages with status fmi2Error (bad input, illegal calls)",
    ),
    ("logCalls", "Every FMI function call with its arguments"),
];

/// An error a model reports; the glue logs it with the instance name and returns fmi2Error.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError(pub String);

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl<T: Into<String>> From<T> for ModelError {
    fn from(s: T) -> Self {
        ModelError(s.into())
    }
}

/// Outcome of a failed communication step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The step could not be completed; the model kept its state at the start of the step.
    Discard(String),
    /// The call itself was wrong (e.g. a communication point that does not match the model time).
    Error(String),
}

/// A model plugged into the generic FMI 2.0 glue. All methods are called from inside
/// `catch_unwind`; none may rely on global state.
pub trait Model: Clone + Send + 'static {
    fn info() -> &'static ModelInfo;

    /// A model with every variable at its start value. `resources` is the FMU's resources folder.
    fn new(resources: Option<PathBuf>) -> Self;

    fn get_real(&self, vr: u32) -> Result<f64, ModelError>;
    fn set_real(&mut self, vr: u32, value: f64) -> Result<(), ModelError>;
    fn get_integer(&self, vr: u32) -> Result<i32, ModelError>;
    fn set_integer(&mut self, vr: u32, value: i32) -> Result<(), ModelError>;
    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError>;
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ModelError>;
    fn get_string(&self, vr: u32) -> Result<String, ModelError>;
    fn set_string(&mut self, vr: u32, value: &str) -> Result<(), ModelError>;

    /// `fmi2SetupExperiment`: tolerance (if defined) and start time.
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64);

    /// Recomputes outputs from the current parameters, inputs and state (called before outputs
    /// are read after something was set). Parameters are validated here during initialisation.
    fn update_outputs(&mut self) -> Result<(), ModelError>;

    /// `fmi2ExitInitializationMode`: validate everything, load data files, fix the initial state.
    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError>;

    /// Current model time.
    fn time(&self) -> f64;

    /// Advances from `t` to `t + h`. On error the model must be unchanged.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError>;

    /// Explicit, versioned byte encoding of the complete model state.
    fn serialize(&self) -> Vec<u8>;

    /// Inverse of [`Model::serialize`]; on error the model must be unchanged.
    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError>;
}

/// Looks up a variable of the given type by value reference.
pub fn find_variable(info: &ModelInfo, vr: u32, ty: VarType) -> Option<&'static Variable> {
    info.variables.iter().find(|v| v.vr == vr && v.ty == ty)
}
