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
    /// A calculated local: the state derivatives `der(·)` of Model Exchange.
    Local,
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
    /// For outputs and derivatives: value references of the inputs (and, in a model with
    /// continuous states, the states) it depends on directly.
    pub depends_on: &'static [u32],
    /// For a state derivative `der(x)`: the value reference of the state x.
    pub derivative_of: Option<u32>,
}

impl Variable {
    const fn new(
        name: &'static str,
        vr: u32,
        (ty, causality, variability): (VarType, Causality, Variability),
        start: Start,
        unit: Option<&'static str>,
        description: &'static str,
    ) -> Self {
        Self {
            name,
            vr,
            ty,
            causality,
            variability,
            start,
            unit,
            display_unit: None,
            min: None,
            max: None,
            description,
            depends_on: &[],
            derivative_of: None,
        }
    }

    /// A continuous Real input with its start value.
    pub const fn input(
        name: &'static str,
        vr: u32,
        start: f64,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        let kind = (VarType::Real, Causality::Input, Variability::Continuous);
        Self::new(name, vr, kind, Start::Real(start), Some(unit), description)
    }

    /// A continuous Real output (initial = calculated, no start value).
    pub const fn output(
        name: &'static str,
        vr: u32,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        let kind = (VarType::Real, Causality::Output, Variability::Continuous);
        Self::new(name, vr, kind, Start::None, Some(unit), description)
    }

    /// A continuous state that is not an output (a calculated local, FMI 2.0 §2.2.7): set by the
    /// master through `fmi2SetContinuousStates`, its start the model's initial state.
    pub const fn state(
        name: &'static str,
        vr: u32,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        let kind = (VarType::Real, Causality::Local, Variability::Continuous);
        Self::new(name, vr, kind, Start::None, Some(unit), description)
    }

    /// The derivative `der(state)` of a continuous state (a calculated local, FMI 2.0 §2.2.7).
    pub const fn derivative(
        name: &'static str,
        vr: u32,
        state: u32,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        let kind = (VarType::Real, Causality::Local, Variability::Continuous);
        let mut v = Self::new(name, vr, kind, Start::None, Some(unit), description);
        v.derivative_of = Some(state);
        v
    }

    /// A fixed Real parameter (see [`Variable::tunable`]).
    pub const fn parameter(
        name: &'static str,
        vr: u32,
        start: f64,
        unit: &'static str,
        description: &'static str,
    ) -> Self {
        let kind = (VarType::Real, Causality::Parameter, Variability::Fixed);
        Self::new(name, vr, kind, Start::Real(start), Some(unit), description)
    }

    pub const fn boolean_parameter(
        name: &'static str,
        vr: u32,
        start: bool,
        description: &'static str,
    ) -> Self {
        let kind = (VarType::Boolean, Causality::Parameter, Variability::Fixed);
        Self::new(name, vr, kind, Start::Boolean(start), None, description)
    }

    pub const fn integer_parameter(
        name: &'static str,
        vr: u32,
        start: i32,
        description: &'static str,
    ) -> Self {
        let kind = (VarType::Integer, Causality::Parameter, Variability::Fixed);
        Self::new(name, vr, kind, Start::Integer(start), None, description)
    }

    pub const fn string_parameter(
        name: &'static str,
        vr: u32,
        start: &'static str,
        description: &'static str,
    ) -> Self {
        let kind = (VarType::String, Causality::Parameter, Variability::Fixed);
        Self::new(name, vr, kind, Start::String(start), None, description)
    }

    /// The integrator's relative tolerance parameter `rel_tol` every integrating model has, with
    /// the range of [`crate::solver::check_tolerance`] as min and max.
    pub const fn rel_tol(vr: u32, start: f64) -> Self {
        let range = crate::solver::REL_TOL_RANGE;
        Self::parameter(
            "rel_tol",
            vr,
            start,
            "1",
            "Relative tolerance of the Dormand-Prince 5(4) integrator, used unless fmi2SetupExperiment defines one (same range)",
        )
        .with_min(*range.start())
        .with_max(*range.end())
    }

    /// The internal step budget parameter `max_steps`.
    pub const fn max_steps(vr: u32, start: i32) -> Self {
        Self::integer_parameter(
            "max_steps",
            vr,
            start,
            "Maximum internal integrator steps per communication step (fmi2Discard beyond)",
        )
        .with_min(1.0)
    }

    /// A parameter the master may change between communication steps.
    pub const fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }

    pub const fn with_display(mut self, display_unit: &'static str) -> Self {
        self.display_unit = Some(display_unit);
        self
    }

    pub const fn with_min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }

    pub const fn with_max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }

    /// For outputs: the inputs (value references) it depends on directly.
    pub const fn with_dependencies(mut self, inputs: &'static [u32]) -> Self {
        self.depends_on = inputs;
        self
    }

    /// FMI 2.0 `initial` attribute implied by causality (exact for parameters and inputs'
    /// start values, calculated for outputs).
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality {
            Causality::Parameter => Some("exact"),
            Causality::Input => None,
            Causality::Output | Causality::Local => Some("calculated"),
        }
    }

    /// True when the variable may be set in the given phase (FMI 2.0 §4.2.4 state table).
    pub fn settable(&self, phase: Phase) -> bool {
        match phase {
            Phase::Instantiated | Phase::Initialization => {
                matches!(self.causality, Causality::Parameter | Causality::Input)
            }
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

impl UnitDef {
    pub const fn new(name: &'static str, kg: i32, m: i32, s: i32, rad: i32) -> Self {
        Self {
            name,
            kg,
            m,
            s,
            rad,
            display: &[],
        }
    }
}

/// SI units shared by the models' unit tables.
pub mod units {
    use super::UnitDef;

    pub const ONE: UnitDef = UnitDef::new("1", 0, 0, 0, 0);
    pub const M: UnitDef = UnitDef::new("m", 0, 1, 0, 0);
    pub const S: UnitDef = UnitDef::new("s", 0, 0, 1, 0);
    pub const KG: UnitDef = UnitDef::new("kg", 1, 0, 0, 0);
    pub const M_PER_S: UnitDef = UnitDef::new("m/s", 0, 1, -1, 0);
    pub const RAD: UnitDef = UnitDef {
        display: &[("deg", 57.295_779_513_082_32)],
        ..UnitDef::new("rad", 0, 0, 0, 1)
    };
    pub const RAD_PER_S: UnitDef = UnitDef::new("rad/s", 0, 0, -1, 1);
    pub const HZ: UnitDef = UnitDef::new("Hz", 0, 0, -1, 0);
    pub const KG_PER_M: UnitDef = UnitDef::new("kg/m", 1, -1, 0, 0);
    pub const KG_M2_PER_M: UnitDef = UnitDef::new("kg.m2/m", 1, 1, 0, 0);
    pub const KG_PER_M3: UnitDef = UnitDef::new("kg/m3", 1, -3, 0, 0);
    pub const M2_PER_S: UnitDef = UnitDef::new("m2/s", 0, 2, -1, 0);
    pub const N_PER_M: UnitDef = UnitDef::new("N/m", 1, 0, -2, 0);
    pub const N_M_PER_M: UnitDef = UnitDef::new("N.m/m", 1, 1, -2, 0);
    pub const J_PER_M: UnitDef = UnitDef::new("J/m", 1, 1, -2, 0);
    pub const M_PER_S2: UnitDef = UnitDef::new("m/s2", 0, 1, -2, 0);
    pub const RAD_PER_S2: UnitDef = UnitDef::new("rad/s2", 0, 0, -2, 1);
    pub const N: UnitDef = UnitDef::new("N", 1, 1, -2, 0);
    pub const N_M2: UnitDef = UnitDef::new("N.m2", 1, 3, -2, 0);
    pub const JOULE: UnitDef = UnitDef::new("J", 1, 2, -2, 0);
}

/// A port a system editor connects as one: variables with the member names they match by in a
/// terminal of the same kind on another FMU (FMI 3.0 `terminalsAndIcons.xml`, matching rule "bus").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Terminal {
    pub name: &'static str,
    /// The `terminalKind` shared by the terminals that connect (e.g. a section's support and a
    /// tower top).
    pub kind: &'static str,
    pub description: &'static str,
    /// (variable name, member name).
    pub members: &'static [(&'static str, &'static str)],
}

/// The terminal kinds of this crate's FMUs.
pub mod terminal_kinds {
    /// A section's support motion and reaction ↔ a support tower's top (x, y, vx, vy, R_x, R_y).
    pub const SUPPORT: &str = "org.icedsection.Support";
    /// A span end's motion and force ↔ a support tower (x, y, z, vx, vy, vz, F_x, F_y, F_z).
    pub const SPAN_END: &str = "org.icedsection.SpanEnd";
    /// The wind: U, psi (and phi).
    pub const WIND: &str = "org.icedsection.Wind";
}

/// The wind input port of the models with quasi-steady loads (section, span).
pub const WIND_INPUT_TERMINAL: Terminal = Terminal {
    name: "wind",
    kind: terminal_kinds::WIND,
    description: "Wind speed and direction in",
    members: &[("U", "U"), ("psi", "psi"), ("phi", "phi")],
};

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
    /// The model also has a continuous-state view: FMI 2.0 Model Exchange and exact directional
    /// derivatives (its states are the variables its `der(·)` variables point to, in their order).
    pub model_exchange: bool,
    /// Ports for system editors (FMI 3.0 archives' `terminalsAndIcons.xml`).
    pub terminals: &'static [Terminal],
}

impl ModelInfo {
    /// The state derivatives `der(x)` in state order, each with its state's value reference.
    pub fn derivatives(&self) -> impl Iterator<Item = (&'static Variable, u32)> {
        self.variables
            .iter()
            .filter_map(|v| v.derivative_of.map(|s| (v, s)))
    }

    /// Number of continuous states.
    pub fn number_of_states(&self) -> usize {
        self.derivatives().count()
    }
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
    // A model without variables of a type keeps these defaults: every access is an error naming
    // the value reference.
    fn get_integer(&self, vr: u32) -> Result<i32, ModelError> {
        Err(no_variable("Integer", vr))
    }
    fn set_integer(&mut self, vr: u32, _value: i32) -> Result<(), ModelError> {
        Err(no_variable("Integer", vr))
    }
    fn get_boolean(&self, vr: u32) -> Result<bool, ModelError> {
        Err(no_variable("Boolean", vr))
    }
    fn set_boolean(&mut self, vr: u32, _value: bool) -> Result<(), ModelError> {
        Err(no_variable("Boolean", vr))
    }
    fn get_string(&self, vr: u32) -> Result<String, ModelError> {
        Err(no_variable("String", vr))
    }
    fn set_string(&mut self, vr: u32, _value: &str) -> Result<(), ModelError> {
        Err(no_variable("String", vr))
    }

    /// `fmi2SetupExperiment`: tolerance (if defined) and start time.
    fn setup_experiment(&mut self, tolerance: Option<f64>, start_time: f64);

    /// Recomputes outputs from the current parameters, inputs and state (called before outputs
    /// are read after something was set). Parameters are validated here during initialisation.
    fn update_outputs(&mut self) -> Result<(), ModelError>;

    /// `fmi2ExitInitializationMode`: validate everything, load data files, fix the initial state.
    fn exit_initialization(&mut self) -> Result<Vec<String>, ModelError>;

    /// Current model time.
    fn time(&self) -> f64;

    /// Advances from `t` to `t + h` (the glue has checked that `t` is the model time and `h` > 0).
    /// On error the model must be unchanged.
    fn do_step(&mut self, t: f64, h: f64) -> Result<(), StepError>;

    /// Explicit, versioned byte encoding of the complete model state.
    fn serialize(&self) -> Vec<u8>;

    /// Inverse of [`Model::serialize`]; on error the model must be unchanged.
    fn deserialize(&mut self, bytes: &[u8]) -> Result<(), ModelError>;

    // The continuous-state view (Model Exchange, directional derivatives), for models whose
    // `ModelInfo::model_exchange` is set; the defaults refuse, naming the missing capability.

    /// The continuous states, in the order of the model's `der(·)` variables.
    fn continuous_states(&self) -> Result<Vec<f64>, ModelError> {
        Err(no_model_exchange::<Self>())
    }
    /// Sets the continuous states (`fmi2SetContinuousStates`); inputs keep their set values.
    fn set_continuous_states(&mut self, _x: &[f64]) -> Result<(), ModelError> {
        Err(no_model_exchange::<Self>())
    }
    /// Sets the model time (`fmi2SetTime`); states and inputs keep their values.
    fn set_time(&mut self, _t: f64) -> Result<(), ModelError> {
        Err(no_model_exchange::<Self>())
    }
    /// ẋ at the current time, states and inputs.
    fn derivatives(&self) -> Result<Vec<f64>, ModelError> {
        Err(no_model_exchange::<Self>())
    }
    /// Nominal magnitudes of the states (an ME integrator's absolute-tolerance scale).
    fn nominals(&self) -> Result<Vec<f64>, ModelError> {
        Err(no_model_exchange::<Self>())
    }
    /// Exact directional derivative (`fmi2GetDirectionalDerivative`): for seeds on the known
    /// value references (states and inputs), the derivative of every output and state derivative
    /// as (value reference, value) pairs.
    fn directional_derivative(&self, _seeds: &[(u32, f64)]) -> Result<Vec<(u32, f64)>, ModelError> {
        Err(no_model_exchange::<Self>())
    }
}

fn no_model_exchange<M: Model>() -> ModelError {
    ModelError(format!(
        "{} provides co-simulation only (no continuous-state view)",
        M::info().model_identifier
    ))
}

/// `v` when finite, else an error naming the variable: "`name` = NaN is invalid: must be finite".
pub fn check_finite(name: &str, v: f64) -> Result<f64, ModelError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ModelError(format!(
            "{name} = {v} is invalid: must be finite"
        )))
    }
}

/// Name of the variable with value reference `vr` in a variable table ("?" when there is none).
pub fn variable_name(variables: &[Variable], vr: u32) -> &'static str {
    variables
        .iter()
        .find(|v| v.vr == vr)
        .map_or("?", |v| v.name)
}

/// The error for a value reference that names no variable of type `ty`.
pub fn no_variable(ty: &str, vr: u32) -> ModelError {
    ModelError(format!("no {ty} variable with value reference {vr}"))
}

/// Looks up a variable of the given type by value reference.
pub fn find_variable(info: &ModelInfo, vr: u32, ty: VarType) -> Option<&'static Variable> {
    info.variables.iter().find(|v| v.vr == vr && v.ty == ty)
}

/// The one rule a decoded (deserialized) model must pass: every parameter and input value it holds
/// is given again to its own setter, on a copy. So a serialized state can never carry a value the
/// setters refuse, and no model repeats its setters' rules in its decoder.
pub fn check_through_setters<M: Model>(m: &M) -> Result<(), ModelError> {
    let mut trial = m.clone();
    for v in M::info()
        .variables
        .iter()
        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
    {
        let r = match v.ty {
            VarType::Real => m.get_real(v.vr).and_then(|x| trial.set_real(v.vr, x)),
            VarType::Integer => m.get_integer(v.vr).and_then(|x| trial.set_integer(v.vr, x)),
            VarType::Boolean => m.get_boolean(v.vr).and_then(|x| trial.set_boolean(v.vr, x)),
            VarType::String => m.get_string(v.vr).and_then(|x| trial.set_string(v.vr, &x)),
        };
        r.map_err(|e| ModelError(format!("serialized state: {e}")))?;
    }
    Ok(())
}

/// The Real outputs of `m` that are not finite, as "name = value" (None when all are finite).
pub fn non_finite_outputs<M: Model>(m: &M) -> Option<String> {
    let bad: Vec<String> = M::info()
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
        .filter_map(|v| match m.get_real(v.vr) {
            Ok(x) if x.is_finite() => None,
            Ok(x) => Some(format!("{} = {x}", v.name)),
            Err(e) => Some(format!("{}: {e}", v.name)),
        })
        .collect();
    (!bad.is_empty()).then(|| bad.join(", "))
}
