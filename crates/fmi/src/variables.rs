//! The variable table: one declaration per variable (name, value reference, causality,
//! variability, unit, start, limits, description, dependencies, and how to read and write it),
//! from which everything else is derived: value-reference dispatch of the getters and setters,
//! the setters' finiteness and range checks, the start values of a new instance, the serialized
//! FMU state, both modelDescription.xml files and the documentation tables.
//!
//! A model declares its table with [`crate::variables!`]; each row is built with the methods of
//! [`Variable`]: a constructor for its role ([`Variable::input`], [`Variable::output`],
//! [`Variable::parameter`], [`Variable::state`], [`Variable::derivative`]), then its start value
//! and limits, then its accessors ([`Variable::real`], …) and, for the knowns and unknowns of the
//! directional derivative, [`Variable::seed`] and [`Variable::tangent`].

use std::collections::HashMap;
use std::fmt;

use crate::error::ModelError;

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
    /// A calculated local: the continuous states that are not outputs and their derivatives.
    Local,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Continuous,
}

/// A start value; calculated variables have none.
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
    None,
}

impl From<f64> for Start {
    fn from(v: f64) -> Self {
        Start::Real(v)
    }
}
impl From<i32> for Start {
    fn from(v: i32) -> Self {
        Start::Integer(v)
    }
}
impl From<bool> for Start {
    fn from(v: bool) -> Self {
        Start::Boolean(v)
    }
}
impl From<&str> for Start {
    fn from(v: &str) -> Self {
        Start::String(v.to_owned())
    }
}

/// A bound of a numeric variable: `min`/`max` in modelDescription.xml, and the setters' check
/// (an exclusive bound refuses the bound itself; FMI can only say "min = 0", the description and
/// the error say "> 0").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    pub value: f64,
    pub inclusive: bool,
}

/// The items of a choice: an FMI 2.0 `<SimpleType><Enumeration>`, an FMI 3.0
/// `<EnumerationType>` (its variables are read and written as Integer, FMI 3.0: Int64).
#[derive(Debug, PartialEq)]
pub struct EnumType {
    /// The declared type's name in modelDescription.xml.
    pub name: &'static str,
    pub description: &'static str,
    pub items: &'static [EnumItem],
}

#[derive(Debug, PartialEq)]
pub struct EnumItem {
    pub name: &'static str,
    pub value: i32,
    pub description: &'static str,
}

impl EnumType {
    /// The item with value `v`.
    pub fn item(&self, v: i32) -> Option<&EnumItem> {
        self.items.iter().find(|i| i.value == v)
    }

    /// "0 = constant, 1 = ramp, …".
    pub fn choices(&self) -> String {
        let items: Vec<String> = self
            .items
            .iter()
            .map(|i| format!("{} = {}", i.value, i.name))
            .collect();
        items.join(", ")
    }
}

/// Everything declared about a variable except its accessors: what modelDescription.xml, the
/// documentation and the FMI layers read.
#[derive(Debug, Clone, PartialEq)]
pub struct VariableSpec {
    pub name: String,
    pub vr: u32,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub start: Start,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub min: Option<Bound>,
    pub max: Option<Bound>,
    /// Declared without bounds on purpose ([`Variable::unbounded`]): every Real or Integer
    /// parameter and input is bounded, an enumeration, or marked so.
    pub unbounded: bool,
    /// For an Integer variable that is a choice: its enumeration type (FMI `<Enumeration>`).
    pub enumeration: Option<&'static EnumType>,
    pub description: String,
    /// For outputs and derivatives: the inputs and states it depends on directly.
    pub depends_on: Vec<u32>,
    /// For a state derivative `der(x)`: the value reference of the state x.
    pub derivative_of: Option<u32>,
    /// For an input the model holds to first order ([`crate::hold::FirstOrderHold`]: value +
    /// rate · age): the Real input whose value is its rate, so its time derivative between sets
    /// (what output derivatives move it by when the master gives it no input derivative).
    pub held_by: Option<u32>,
}

impl VariableSpec {
    /// FMI `initial`: exact for parameters, calculated for outputs and locals, none for inputs.
    pub fn initial(&self) -> Option<&'static str> {
        match self.causality {
            Causality::Parameter => Some("exact"),
            Causality::Input => None,
            Causality::Output | Causality::Local => Some("calculated"),
        }
    }

    /// True when the master may set the variable in `phase` (FMI 2.0 §4.2.4, FMI 3.0 §2.3.3).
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

    /// "must be finite and > 0" and the like: the rule [`Table`]'s setters apply to a number.
    pub fn rule(&self) -> String {
        let mut rule = String::from("must be finite");
        let bound = |b: &Bound, lower: bool| match (lower, b.inclusive) {
            (true, true) => format!(">= {}", b.value),
            (true, false) => format!("> {}", b.value),
            (false, true) => format!("<= {}", b.value),
            (false, false) => format!("< {}", b.value),
        };
        match (&self.min, &self.max) {
            (Some(lo), Some(hi)) if lo.inclusive && hi.inclusive => {
                rule = format!("must be in [{}, {}]", lo.value, hi.value);
            }
            (lo, hi) => {
                for (b, lower) in [(lo, true), (hi, false)] {
                    if let Some(b) = b {
                        rule.push_str(" and ");
                        rule.push_str(&bound(b, lower));
                    }
                }
            }
        }
        rule
    }

    /// An Integer `v` when it passes the rule, or is an item of the enumeration.
    pub fn check_integer(&self, v: i32) -> Result<i32, ModelError> {
        match self.enumeration {
            Some(e) if e.item(v).is_none() => Err(ModelError(format!(
                "{} = {v} is invalid: must be one of {}",
                self.name,
                e.choices()
            ))),
            Some(_) => Ok(v),
            None => self.check(f64::from(v)).map(|_| v),
        }
    }

    /// `v` when it passes [`VariableSpec::rule`], else the error naming the variable.
    pub fn check(&self, v: f64) -> Result<f64, ModelError> {
        let within = |b: &Option<Bound>, lower: bool| {
            b.is_none_or(|b| match (lower, b.inclusive) {
                (true, true) => v >= b.value,
                (true, false) => v > b.value,
                (false, true) => v <= b.value,
                (false, false) => v < b.value,
            })
        };
        if v.is_finite() && within(&self.min, true) && within(&self.max, false) {
            Ok(v)
        } else {
            Err(ModelError(format!(
                "{} = {v} is invalid: {}",
                self.name,
                self.rule()
            )))
        }
    }
}

/// A model's variable table, and the spaces its seeds and tangents work in (implemented by
/// [`crate::variables!`]).
pub trait Variables: Sized + 'static {
    /// A direction in the space of the knowns of the directional derivative (states and Real
    /// inputs), filled by the table's seeds.
    type Direction;
    /// The derivative of every unknown (outputs, state derivatives) along a direction, read by
    /// the table's tangents.
    type Tangent;

    fn table() -> &'static Table<Self>;
}

/// Phases of the life cycle that decide what the master may set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Phase {
    Instantiated,
    Initialization,
    Stepping,
}

type Get<M, T> = Box<dyn Fn(&M) -> T + Send + Sync>;
type Set<M, T> = Box<dyn Fn(&mut M, T) -> Result<(), ModelError> + Send + Sync>;

/// How a variable is read and written.
enum Access<M> {
    Undeclared,
    Real(Get<M, f64>, Option<Set<M, f64>>),
    Integer(Get<M, i32>, Option<Set<M, i32>>),
    Boolean(Get<M, bool>, Option<Set<M, bool>>),
    String(Get<M, String>, Option<Set<M, String>>),
}

type Seed<M> = Box<dyn Fn(&mut <M as Variables>::Direction, f64) + Send + Sync>;
type TangentOf<M> = Box<dyn Fn(&<M as Variables>::Tangent) -> f64 + Send + Sync>;

/// One row of a model's table: its [`VariableSpec`] and its accessors.
pub struct Variable<M: Variables> {
    pub spec: VariableSpec,
    access: Access<M>,
    /// For the knowns of the directional derivative (states, Real inputs): adds a seed to a
    /// direction.
    seed: Option<Seed<M>>,
    /// For the unknowns (outputs, derivatives): its derivative along the direction.
    tangent: Option<TangentOf<M>>,
}

impl<M: Variables> Variable<M> {
    fn new(name: impl Into<String>, causality: Causality, variability: Variability) -> Self {
        Self {
            spec: VariableSpec {
                name: name.into(),
                vr: 0,
                ty: VarType::Real,
                causality,
                variability,
                start: Start::None,
                unit: None,
                display_unit: None,
                min: None,
                max: None,
                unbounded: false,
                enumeration: None,
                description: String::new(),
                depends_on: Vec::new(),
                derivative_of: None,
                held_by: None,
            },
            access: Access::Undeclared,
            seed: None,
            tangent: None,
        }
    }

    fn described(mut self, unit: &'static str, description: impl Into<String>) -> Self {
        self.spec.unit = (!unit.is_empty()).then_some(unit);
        self.spec.description = description.into();
        self
    }

    /// A continuous input (give its start value with [`Variable::start`]).
    pub fn input(
        name: impl Into<String>,
        unit: &'static str,
        description: impl Into<String>,
    ) -> Self {
        Self::new(name, Causality::Input, Variability::Continuous).described(unit, description)
    }

    /// A continuous output, calculated from the states and inputs.
    pub fn output(
        name: impl Into<String>,
        unit: &'static str,
        description: impl Into<String>,
    ) -> Self {
        Self::new(name, Causality::Output, Variability::Continuous).described(unit, description)
    }

    /// A fixed parameter (see [`Variable::tunable`]); `unit` "" for none.
    pub fn parameter(
        name: impl Into<String>,
        unit: &'static str,
        description: impl Into<String>,
    ) -> Self {
        Self::new(name, Causality::Parameter, Variability::Fixed).described(unit, description)
    }

    /// A continuous state that is not an output (a calculated local).
    pub fn state(
        name: impl Into<String>,
        unit: &'static str,
        description: impl Into<String>,
    ) -> Self {
        Self::new(name, Causality::Local, Variability::Continuous).described(unit, description)
    }

    /// The derivative of the state with value reference `state`, named `der(<state>)` by the
    /// table.
    pub fn derivative(state: u32, unit: &'static str, description: impl Into<String>) -> Self {
        let mut v =
            Self::new("", Causality::Local, Variability::Continuous).described(unit, description);
        v.spec.derivative_of = Some(state);
        v
    }

    /// A parameter the master may change between communication steps.
    pub fn tunable(mut self) -> Self {
        self.spec.variability = Variability::Tunable;
        self
    }

    pub fn start(mut self, start: impl Into<Start>) -> Self {
        self.spec.start = start.into();
        self
    }

    pub fn display(mut self, display_unit: &'static str) -> Self {
        self.spec.display_unit = Some(display_unit);
        self
    }

    /// Inclusive lower bound.
    pub fn min(mut self, min: f64) -> Self {
        self.spec.min = Some(Bound {
            value: min,
            inclusive: true,
        });
        self
    }

    /// Exclusive lower bound ("> min").
    pub fn above(mut self, min: f64) -> Self {
        self.spec.min = Some(Bound {
            value: min,
            inclusive: false,
        });
        self
    }

    /// Inclusive upper bound.
    pub fn max(mut self, max: f64) -> Self {
        self.spec.max = Some(Bound {
            value: max,
            inclusive: true,
        });
        self
    }

    /// Exclusive upper bound ("< max").
    pub fn below(mut self, max: f64) -> Self {
        self.spec.max = Some(Bound {
            value: max,
            inclusive: false,
        });
        self
    }

    /// Any finite value is admissible (a displacement, a force, an initial state, an angle that
    /// wraps): said explicitly, since every other Real or Integer parameter and input is bounded.
    pub fn unbounded(mut self) -> Self {
        self.spec.unbounded = true;
        self
    }

    /// The inputs and states (value references) an output or derivative depends on directly.
    pub fn depends_on(mut self, knowns: &[u32]) -> Self {
        self.spec.depends_on = knowns.to_vec();
        self
    }

    /// For an input held to first order with input `rate` (a displacement extrapolated with its
    /// velocity over a step): the core then knows its time derivative between sets.
    pub fn held_by(mut self, rate: u32) -> Self {
        self.spec.held_by = Some(rate);
        self
    }

    /// A Real variable read by `get` and, for parameters and inputs, written by `set` (after the
    /// table's check of finiteness and bounds).
    pub fn real(
        mut self,
        get: impl Fn(&M) -> f64 + Send + Sync + 'static,
        set: impl Fn(&mut M, f64) + Send + Sync + 'static,
    ) -> Self {
        let set: Set<M, f64> = Box::new(move |m, v| {
            set(m, v);
            Ok(())
        });
        self.spec.ty = VarType::Real;
        self.access = Access::Real(Box::new(get), Some(set));
        self
    }

    /// A Real variable whose setter may refuse a value that passed the table's checks (a rule
    /// across variables).
    pub fn real_checked(
        mut self,
        get: impl Fn(&M) -> f64 + Send + Sync + 'static,
        set: impl Fn(&mut M, f64) -> Result<(), ModelError> + Send + Sync + 'static,
    ) -> Self {
        self.spec.ty = VarType::Real;
        self.access = Access::Real(Box::new(get), Some(Box::new(set)));
        self
    }

    /// A Real variable that is only read (outputs, states, derivatives).
    pub fn value(mut self, get: impl Fn(&M) -> f64 + Send + Sync + 'static) -> Self {
        self.spec.ty = VarType::Real;
        self.access = Access::Real(Box::new(get), None);
        self
    }

    pub fn integer(
        mut self,
        get: impl Fn(&M) -> i32 + Send + Sync + 'static,
        set: impl Fn(&mut M, i32) -> Result<(), ModelError> + Send + Sync + 'static,
    ) -> Self {
        self.spec.ty = VarType::Integer;
        self.access = Access::Integer(Box::new(get), Some(Box::new(set)));
        self
    }

    /// A choice among the items of `ty`, read and written as an Integer: `set` receives only
    /// item values (the table refuses others, naming the items).
    pub fn enumeration(
        mut self,
        ty: &'static EnumType,
        get: impl Fn(&M) -> i32 + Send + Sync + 'static,
        set: impl Fn(&mut M, i32) + Send + Sync + 'static,
    ) -> Self {
        self.spec.ty = VarType::Integer;
        self.spec.enumeration = Some(ty);
        let set: Set<M, i32> = Box::new(move |m, v| {
            set(m, v);
            Ok(())
        });
        self.access = Access::Integer(Box::new(get), Some(set));
        self
    }

    pub fn boolean(
        mut self,
        get: impl Fn(&M) -> bool + Send + Sync + 'static,
        set: impl Fn(&mut M, bool) + Send + Sync + 'static,
    ) -> Self {
        self.spec.ty = VarType::Boolean;
        let set: Set<M, bool> = Box::new(move |m, v| {
            set(m, v);
            Ok(())
        });
        self.access = Access::Boolean(Box::new(get), Some(set));
        self
    }

    pub fn string(
        mut self,
        get: impl Fn(&M) -> String + Send + Sync + 'static,
        set: impl Fn(&mut M, String) -> Result<(), ModelError> + Send + Sync + 'static,
    ) -> Self {
        self.spec.ty = VarType::String;
        self.access = Access::String(Box::new(get), Some(Box::new(set)));
        self
    }

    /// For a state or a Real input: how a seed on it enters a direction of the knowns.
    pub fn seed(mut self, seed: impl Fn(&mut M::Direction, f64) + Send + Sync + 'static) -> Self {
        self.seed = Some(Box::new(seed));
        self
    }

    /// For an output or a derivative: its derivative along a direction, from the tangent.
    pub fn tangent(mut self, tangent: impl Fn(&M::Tangent) -> f64 + Send + Sync + 'static) -> Self {
        self.tangent = Some(Box::new(tangent));
        self
    }

    /// Sets the value reference (done by [`crate::variables!`]).
    #[doc(hidden)]
    pub fn at(mut self, vr: u32) -> Self {
        self.spec.vr = vr;
        self
    }
}

/// Identity and capabilities of a model, as written to `modelDescription.xml`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelInfo {
    pub model_name: &'static str,
    pub model_identifier: &'static str,
    pub guid: &'static str,
    /// One sentence for tool dialogs; the model's page in docs/ says the rest.
    pub description: &'static str,
    pub version: &'static str,
    pub units: &'static [UnitDef],
    /// (start, stop, tolerance, step size).
    pub default_experiment: (f64, f64, f64, f64),
    /// Ports for system editors (FMI 3.0 archives' `terminalsAndIcons.xml`).
    pub terminals: &'static [Terminal],
    /// The introduction of the archive's `documentation/index.html` (trusted HTML).
    pub documentation: &'static str,
    /// Files the archive carries in `resources/`, relative to the repository root.
    pub resources: &'static [&'static str],
}

/// A port a system editor connects as one: variables with the member names they match by in a
/// terminal of the same kind on another FMU (FMI 3.0 `terminalsAndIcons.xml`, matching rule "bus").
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Terminal {
    pub name: &'static str,
    /// The `terminalKind` shared by the terminals that connect.
    pub kind: &'static str,
    pub description: &'static str,
    /// (variable name, member name).
    pub members: &'static [(&'static str, &'static str)],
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
    pub const N_M: UnitDef = UnitDef::new("N.m", 1, 2, -2, 0);
    pub const N_S: UnitDef = UnitDef::new("N.s", 1, 1, -1, 0);
    pub const N_M_S: UnitDef = UnitDef::new("N.m.s", 1, 2, -1, 0);
    pub const N_M2: UnitDef = UnitDef::new("N.m2", 1, 3, -2, 0);
    pub const JOULE: UnitDef = UnitDef::new("J", 1, 2, -2, 0);
}

/// Log categories declared by every FMU: (name, description).
pub const LOG_CATEGORIES: [(&str, &str); 5] = [
    (
        "logEvents",
        "Initialisation, table loading, reset and FMU-state events",
    ),
    ("logStatusWarning", "Messages with status Warning"),
    (
        "logStatusDiscard",
        "Messages with status Discard (a step that could not be completed)",
    ),
    (
        "logStatusError",
        "Messages with status Error (bad input, illegal calls)",
    ),
    ("logCalls", "Every FMI function call with its arguments"),
];

/// A model's variables with their accessors, in declaration order, and its identity.
pub struct Table<M: Variables> {
    pub info: &'static ModelInfo,
    specs: Vec<VariableSpec>,
    rows: Vec<Variable<M>>,
    by_vr: HashMap<u32, usize>,
    /// The value references of the states, in the order of their derivatives.
    states: Vec<u32>,
}

/// A table that contradicts itself (found when it is built: every table is built by a test).
#[derive(Debug)]
pub struct TableError(pub String);

impl fmt::Display for TableError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "variable table: {}", self.0)
    }
}

impl<M: Variables> Table<M> {
    /// Checks the rows against each other and indexes them; panics with the contradiction (a
    /// declaration bug, which the registry's test finds before any FMU is built).
    pub fn new(info: &'static ModelInfo, rows: Vec<Variable<M>>) -> Self {
        Self::build(info, rows).unwrap_or_else(|e| panic!("{}: {e}", info.model_identifier))
    }

    fn build(info: &'static ModelInfo, mut rows: Vec<Variable<M>>) -> Result<Self, TableError> {
        let err = |m: String| Err(TableError(m));
        let mut by_vr = HashMap::new();
        for (i, r) in rows.iter().enumerate() {
            if by_vr.insert(r.spec.vr, i).is_some() {
                return err(format!("value reference {} declared twice", r.spec.vr));
            }
        }
        // Derivatives are named after their states.
        for i in 0..rows.len() {
            if let Some(state) = rows[i].spec.derivative_of {
                let Some(&s) = by_vr.get(&state) else {
                    return err(format!("a derivative of undeclared state {state}"));
                };
                rows[i].spec.name = format!("der({})", rows[s].spec.name);
            }
        }
        let mut names = std::collections::HashSet::new();
        for r in &rows {
            let s = &r.spec;
            let name = &s.name;
            if !names.insert(name.clone()) {
                return err(format!("name '{name}' declared twice"));
            }
            let settable = matches!(s.causality, Causality::Parameter | Causality::Input);
            let (ty, has_set) = match &r.access {
                Access::Undeclared => return err(format!("'{name}' has no accessor")),
                Access::Real(_, set) => (VarType::Real, set.is_some()),
                Access::Integer(_, set) => (VarType::Integer, set.is_some()),
                Access::Boolean(_, set) => (VarType::Boolean, set.is_some()),
                Access::String(_, set) => (VarType::String, set.is_some()),
            };
            if settable != has_set {
                return err(format!(
                    "'{name}' ({:?}) {} a setter",
                    s.causality,
                    if has_set { "has" } else { "lacks" }
                ));
            }
            let start_ok = matches!(
                (&s.start, ty),
                (Start::Real(_), VarType::Real)
                    | (Start::Integer(_), VarType::Integer)
                    | (Start::Boolean(_), VarType::Boolean)
                    | (Start::String(_), VarType::String)
            );
            if settable != start_ok {
                return err(format!(
                    "'{name}' ({:?}, {ty:?}) has start {:?}",
                    s.causality, s.start
                ));
            }
            if let Start::Real(v) = s.start {
                s.check(v)
                    .map_err(|e| TableError(format!("start value: {e}")))?;
            }
            if let Start::Integer(v) = s.start {
                s.check_integer(v)
                    .map_err(|e| TableError(format!("start value: {e}")))?;
            }
            let numeric = matches!(ty, VarType::Real | VarType::Integer);
            let bounded = s.min.is_some() || s.max.is_some();
            let declared = [bounded, s.unbounded, s.enumeration.is_some()]
                .iter()
                .filter(|&&b| b)
                .count();
            if settable && numeric && declared != 1 {
                return err(format!(
                    "'{name}' must be exactly one of: bounded (min/max), .unbounded(), an enumeration"
                ));
            }
            if let Some(e) = s.enumeration {
                let mut values: Vec<i32> = e.items.iter().map(|i| i.value).collect();
                values.sort_unstable();
                values.dedup();
                let mut names: Vec<&str> = e.items.iter().map(|i| i.name).collect();
                names.sort_unstable();
                names.dedup();
                if e.items.is_empty()
                    || values.len() != e.items.len()
                    || names.len() != e.items.len()
                {
                    return err(format!("'{name}': enumeration {} repeats an item", e.name));
                }
            }
            if let Some(rate) = s.held_by {
                let is_real_input = |r: &Variable<M>| {
                    r.spec.causality == Causality::Input && r.spec.ty == VarType::Real
                };
                let ok = by_vr.get(&rate).is_some_and(|&k| is_real_input(&rows[k]));
                if !(ok && is_real_input(r)) {
                    return err(format!(
                        "'{name}' is held by {rate}: both must be Real inputs"
                    ));
                }
            }
            for d in &s.depends_on {
                let ok = by_vr.get(d).is_some_and(|&k| {
                    let known = &rows[k];
                    known.spec.causality == Causality::Input || known.seed.is_some()
                });
                if !ok {
                    return err(format!("'{name}' depends on {d}, not an input or a state"));
                }
            }
        }
        let states: Vec<u32> = rows.iter().filter_map(|r| r.spec.derivative_of).collect();
        for r in &rows {
            let s = &r.spec;
            let is_state = states.contains(&s.vr);
            let real_input = s.causality == Causality::Input && s.ty == VarType::Real;
            if (is_state || real_input) != r.seed.is_some() {
                return err(format!(
                    "'{}': the states and Real inputs, and only they, take a seed",
                    s.name
                ));
            }
            let unknown = s.causality == Causality::Output || s.derivative_of.is_some();
            if unknown != r.tangent.is_some() {
                return err(format!(
                    "'{}': the outputs and derivatives, and only they, have a tangent",
                    s.name
                ));
            }
        }
        let specs = rows.iter().map(|r| r.spec.clone()).collect();
        Ok(Self {
            info,
            specs,
            rows,
            by_vr,
            states,
        })
    }

    /// Every variable's declaration, in declaration order.
    pub fn variables(&self) -> &[VariableSpec] {
        &self.specs
    }

    /// The value references of the continuous states, in the order of their derivatives.
    pub fn states(&self) -> &[u32] {
        &self.states
    }

    pub fn number_of_states(&self) -> usize {
        self.states.len()
    }

    /// The unknowns of the directional derivative: every output and state derivative, in
    /// declaration order.
    pub fn unknowns(&self) -> Vec<u32> {
        self.rows
            .iter()
            .filter(|r| r.tangent.is_some())
            .map(|r| r.spec.vr)
            .collect()
    }

    /// The declaration with value reference `vr`.
    pub fn find(&self, vr: u32) -> Option<&VariableSpec> {
        self.by_vr.get(&vr).map(|&i| &self.specs[i])
    }

    /// The declaration named `name`.
    pub fn by_name(&self, name: &str) -> Option<&VariableSpec> {
        self.specs.iter().find(|v| v.name == name)
    }

    /// Name of the variable `vr` ("?" when there is none).
    pub fn name(&self, vr: u32) -> &str {
        self.find(vr).map_or("?", |v| v.name.as_str())
    }

    fn row(&self, vr: u32, ty: VarType) -> Result<&Variable<M>, ModelError> {
        match self.by_vr.get(&vr).map(|&i| &self.rows[i]) {
            Some(r) if r.spec.ty == ty => Ok(r),
            _ => Err(ModelError(format!(
                "no {ty:?} variable with value reference {vr}"
            ))),
        }
    }

    fn not_settable(r: &Variable<M>) -> ModelError {
        ModelError(format!(
            "{:?} variable {} ({}) cannot be set",
            r.spec.ty, r.spec.vr, r.spec.name
        ))
    }

    pub fn get_real(&self, m: &M, vr: u32) -> Result<f64, ModelError> {
        match &self.row(vr, VarType::Real)?.access {
            Access::Real(get, _) => Ok(get(m)),
            _ => unreachable!("typed row"),
        }
    }

    /// Checks `v` against the variable's rule, then sets it.
    pub fn set_real(&self, m: &mut M, vr: u32, v: f64) -> Result<(), ModelError> {
        let r = self.row(vr, VarType::Real)?;
        match &r.access {
            Access::Real(_, Some(set)) => set(m, r.spec.check(v)?),
            _ => Err(Self::not_settable(r)),
        }
    }

    pub fn get_integer(&self, m: &M, vr: u32) -> Result<i32, ModelError> {
        match &self.row(vr, VarType::Integer)?.access {
            Access::Integer(get, _) => Ok(get(m)),
            _ => unreachable!("typed row"),
        }
    }

    pub fn set_integer(&self, m: &mut M, vr: u32, v: i32) -> Result<(), ModelError> {
        let r = self.row(vr, VarType::Integer)?;
        match &r.access {
            Access::Integer(_, Some(set)) => set(m, r.spec.check_integer(v)?),
            _ => Err(Self::not_settable(r)),
        }
    }

    pub fn get_boolean(&self, m: &M, vr: u32) -> Result<bool, ModelError> {
        match &self.row(vr, VarType::Boolean)?.access {
            Access::Boolean(get, _) => Ok(get(m)),
            _ => unreachable!("typed row"),
        }
    }

    pub fn set_boolean(&self, m: &mut M, vr: u32, v: bool) -> Result<(), ModelError> {
        let r = self.row(vr, VarType::Boolean)?;
        match &r.access {
            Access::Boolean(_, Some(set)) => set(m, v),
            _ => Err(Self::not_settable(r)),
        }
    }

    pub fn get_string(&self, m: &M, vr: u32) -> Result<String, ModelError> {
        match &self.row(vr, VarType::String)?.access {
            Access::String(get, _) => Ok(get(m)),
            _ => unreachable!("typed row"),
        }
    }

    pub fn set_string(&self, m: &mut M, vr: u32, v: &str) -> Result<(), ModelError> {
        let r = self.row(vr, VarType::String)?;
        match &r.access {
            Access::String(_, Some(set)) => set(m, v.to_owned()),
            _ => Err(Self::not_settable(r)),
        }
    }

    /// Sets every parameter and input to its start value, in declaration order (a new
    /// instance's values: the start values are declared once, here).
    pub fn apply_starts(&self, m: &mut M) {
        for r in &self.rows {
            let result = match (&r.access, &r.spec.start) {
                (Access::Real(_, Some(set)), Start::Real(v)) => set(m, *v),
                (Access::Integer(_, Some(set)), Start::Integer(v)) => set(m, *v),
                (Access::Boolean(_, Some(set)), Start::Boolean(v)) => set(m, *v),
                (Access::String(_, Some(set)), Start::String(v)) => set(m, v.clone()),
                _ => Ok(()),
            };
            if let Err(e) = result {
                panic!(
                    "{}: start value of '{}' refused: {e}",
                    self.info.model_identifier, r.spec.name
                );
            }
        }
    }

    /// Writes the value of every parameter and input, in declaration order.
    pub fn write_values(&self, m: &M, w: &mut crate::bytes::ByteWriter) {
        for r in self.rows.iter().filter(|r| is_settable_row(r)) {
            match &r.access {
                Access::Real(get, _) => {
                    w.f64(get(m));
                }
                Access::Integer(get, _) => {
                    w.u32(get(m) as u32);
                }
                Access::Boolean(get, _) => {
                    w.bool(get(m));
                }
                Access::String(get, _) => {
                    w.str(&get(m));
                }
                Access::Undeclared => {}
            }
        }
    }

    /// Inverse of [`Table::write_values`]: each value through its setter and the table's checks,
    /// so that a serialized state can never carry a value the setters refuse.
    pub fn read_values(
        &self,
        m: &mut M,
        r: &mut crate::bytes::ByteReader,
    ) -> Result<(), ModelError> {
        for row in self.rows.iter().filter(|r| is_settable_row(r)) {
            let name = row.spec.name.as_str();
            let vr = row.spec.vr;
            match &row.access {
                Access::Real(..) => self.set_real(m, vr, r.f64(name)?),
                Access::Integer(..) => self.set_integer(m, vr, r.u32(name)? as i32),
                Access::Boolean(..) => self.set_boolean(m, vr, r.bool(name)?),
                Access::String(..) => self.set_string(m, vr, &r.str(name)?),
                Access::Undeclared => Ok(()),
            }
            .map_err(|e| ModelError(format!("serialized state: {e}")))?;
        }
        Ok(())
    }

    /// A hash of the names and types of the parameters and inputs in order: a serialized state
    /// of a table with other variables is refused rather than misread.
    pub fn fingerprint(&self) -> u64 {
        let mut text = String::new();
        for r in self.rows.iter().filter(|r| is_settable_row(r)) {
            text.push_str(&format!("{}:{:?};", r.spec.name, r.spec.ty));
        }
        crate::bytes::fnv1a64(text.as_bytes())
    }

    /// Adds the seed on known `vr` to direction `d`.
    pub fn seed(&self, d: &mut M::Direction, vr: u32, seed: f64) -> Result<(), ModelError> {
        match self
            .by_vr
            .get(&vr)
            .and_then(|&i| self.rows[i].seed.as_ref())
        {
            Some(f) => {
                f(d, seed);
                Ok(())
            }
            None => Err(ModelError(format!(
                "value reference {vr} ({}) is not a state or a Real input",
                self.name(vr)
            ))),
        }
    }

    /// The derivative of unknown `vr` from tangent `t`.
    pub fn tangent(&self, t: &M::Tangent, vr: u32) -> Result<f64, ModelError> {
        match self
            .by_vr
            .get(&vr)
            .and_then(|&i| self.rows[i].tangent.as_ref())
        {
            Some(f) => Ok(f(t)),
            None => Err(ModelError(format!(
                "value reference {vr} ({}) is not an output or a state derivative",
                self.name(vr)
            ))),
        }
    }

    /// The Real outputs of `m` that are not finite, as "name = value" (None when all are).
    pub fn non_finite_outputs(&self, m: &M) -> Option<String> {
        let bad: Vec<String> = self
            .rows
            .iter()
            .filter(|r| r.spec.causality == Causality::Output)
            .filter_map(|r| match &r.access {
                Access::Real(get, _) => {
                    let x = get(m);
                    (!x.is_finite()).then(|| format!("{} = {x}", r.spec.name))
                }
                _ => None,
            })
            .collect();
        (!bad.is_empty()).then(|| bad.join(", "))
    }
}

fn is_settable_row<M: Variables>(r: &Variable<M>) -> bool {
    matches!(r.spec.causality, Causality::Parameter | Causality::Input)
}

/// Declares a model's variable table and generates its value-reference constants (module `vr`)
/// and its [`crate::Variables`] implementation (with the model's direction and tangent types):
///
/// ```ignore
/// icedsection_fmi::variables! {
///     Tower, &INFO, Direction, Tangent;
///     R_X = 0 => V::input("R_x", "N/m", "Reaction per unit length along x").start(0.0)
///         .real(|m| m.reaction[0], |m, v| m.reaction[0] = v).seed(|d, s| d.reaction[0] += s),
///     // A family: rows k = 0..n with value references 130 + k (the constant is the first).
///     Q_IN[10] = 130 => |k| V::output(format!("q_in_{}", k + 1), "m", "…").value(move |m| …),
/// }
/// ```
/// Each value reference is written once, here; rows refer to others by their constants.
#[macro_export]
macro_rules! variables {
    ($model:ty, $info:expr, $direction:ty, $tangent:ty; $( $(#[$doc:meta])* $name:ident $([$count:expr])? = $vr:literal => $row:expr ),* $(,)?) => {
        /// Value references, as declared in the variable table.
        #[allow(dead_code)]
        pub mod vr {
            $( $(#[$doc])* pub const $name: u32 = $vr; )*
        }

        impl $crate::Variables for $model {
            type Direction = $direction;
            type Tangent = $tangent;

            fn table() -> &'static $crate::Table<Self> {
                static TABLE: ::std::sync::LazyLock<$crate::Table<$model>> =
                    ::std::sync::LazyLock::new(|| {
                        #[allow(unused_imports)]
                        use vr::*;
                        #[allow(dead_code)]
                        type V = $crate::Variable<$model>;
                        let mut rows: Vec<$crate::Variable<$model>> = Vec::new();
                        $( $crate::variables!(@row rows, $vr, [$($count)?], $row); )*
                        $crate::Table::new($info, rows)
                    });
                &TABLE
            }
        }
    };
    (@row $rows:ident, $vr:expr, [], $row:expr) => {
        $rows.push(($row).at($vr));
    };
    (@row $rows:ident, $vr:expr, [$count:expr], $row:expr) => {
        for k in 0..($count) {
            $rows.push(($row)(k).at($vr + k as u32));
        }
    };
}
