//! The case file of a line section (TOML): the spans, the supports and the wind, each parameter
//! under its FMU name and checked against that FMU's variable table (name, type, bounds), so the
//! case, the SSP's parameter sets and the monolithic LineSection's parameter set share one
//! vocabulary. docs/line-generator.md describes the format.

use std::path::Path;

use serde::Deserialize;

use icedsection_fmi::{Causality, Start, VarType, VariableSpec};
use icedsection_models::registry::{self, Registered};

/// The most spans a section may have: one wind-field station per span.
pub const MAX_SPANS: usize = icedsection_physics::wind::field::MAX_STATIONS;

/// Keys of `[[span]]` and `[line]` that are not CableSpan parameters: the height difference
/// end B − end A [m], an alternative to `chord_angle`.
const HEIGHT_DIFFERENCE: &str = "dz";

/// CableSpan parameters the generator derives (from the chain of spans and the wind), refused
/// in `[[span]]` (z_A also in `[line]`, where it is the height of span 1's end A).
const DERIVED_SPAN: [&str; 4] = ["z_A", "z_ref", "alpha_profile", "wind_stations"];

/// The `[wind]` key that is LineSection's, not WindField's: the field's stations per span, 1 (at
/// each chord midpoint) or 3 (at both ends and the midpoint, shared at the supports; each span's
/// `U_w_1..U_w_3` wired to them), as LineSection's `wind.stations_per_span`.
pub const STATIONS_PER_SPAN: &str = "stations_per_span";

/// WindField parameters the generator derives from the spans.
pub const DERIVED_WIND: [&str; 2] = ["positions", "heights"];

/// The SuspensionPoint parameter choosing the crossarm (0 prescribed, 1 elastic tower top);
/// the generator sets it to elastic unless the case gives it.
pub const CROSSARM: &str = "crossarm";

/// A parameter value of the type its FMU variable has.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    /// An Integer or an Enumeration (then with the item's name, for the comment in an SSV).
    Integer(i32, Option<&'static str>),
    Boolean(bool),
    String(String),
}

/// One component's parameter values, in the order they were set (given ones, then derived).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Params(pub Vec<(String, Value)>);

impl Params {
    pub fn get(&self, name: &str) -> Option<&Value> {
        self.0.iter().find(|(n, _)| n == name).map(|(_, v)| v)
    }

    /// Sets `name`, replacing an earlier value.
    pub fn set(&mut self, name: &str, value: Value) {
        match self.0.iter_mut().find(|(n, _)| n == name) {
            Some(slot) => slot.1 = value,
            None => self.0.push((name.to_string(), value)),
        }
    }

    fn remove(&mut self, name: &str) -> Option<Value> {
        let i = self.0.iter().position(|(n, _)| n == name)?;
        Some(self.0.remove(i).1)
    }
}

/// A component of the section: its instance name, its model and its parameters.
#[derive(Debug, Clone)]
pub struct Component {
    pub name: String,
    /// The registry key of its model (`span`, `tower`, `suspension`, `windfield`).
    pub model: &'static str,
    pub params: Params,
}

impl Component {
    pub fn registered(&self) -> Registered {
        registry::find(self.model).expect("a registered model")
    }

    /// The value of Real parameter `name`: the case's or the FMU's start value.
    pub fn params_real(&self, name: &str) -> f64 {
        match self.params.get(name) {
            Some(Value::Real(v)) => *v,
            _ => start_real(&self.registered(), name),
        }
    }

    /// The FMU file name, `<modelIdentifier>.fmu`.
    pub fn fmu(&self) -> String {
        format!("{}.fmu", self.registered().info.model_identifier)
    }
}

/// How the co-simulation runs (example.json of the SSP folder).
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct Run {
    /// Communication step [s].
    #[serde(default = "default_step")]
    pub step: f64,
    /// Stop time [s].
    #[serde(default = "default_stop")]
    pub stop: f64,
}

fn default_step() -> f64 {
    0.01
}

fn default_stop() -> f64 {
    60.0
}

impl Default for Run {
    fn default() -> Self {
        Run {
            step: default_step(),
            stop: default_stop(),
        }
    }
}

/// The case file as written: the sections' tables, checked against the FMUs' tables later.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CaseFile {
    line: toml::Table,
    #[serde(default)]
    wind: toml::Table,
    #[serde(default)]
    span: Vec<toml::Table>,
    #[serde(default)]
    support: Vec<toml::Table>,
    #[serde(default)]
    run: Run,
}

/// A resolved line section: the wind field, the spans and the supports with every parameter the
/// case gives or the generator derives (the rest are the FMUs' start values).
#[derive(Debug, Clone)]
pub struct Case {
    pub wind: Component,
    /// span1 … spanN.
    pub spans: Vec<Component>,
    /// support0 … supportN: dead ends (SupportTower) at both ends, suspension points between.
    pub supports: Vec<Component>,
    /// The wind field's stations, (position along the line, height above ground) [m]: one per
    /// span at its chord midpoint, or with `stations_per_span` = 3 at end A, the midpoint and
    /// end B of every span, 2n + 1 in all (span j's are 2j, 2j + 1, 2j + 2).
    pub stations: Vec<[f64; 2]>,
    /// 1 or 3 ([`STATIONS_PER_SPAN`]).
    pub stations_per_span: usize,
    pub run: Run,
}

impl Case {
    /// Reads and checks the case file at `path`; errors are one line naming the file and the key.
    pub fn read(path: &Path) -> Result<Case, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        Case::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Parses and checks a case from its TOML text.
    pub fn parse(text: &str) -> Result<Case, String> {
        let mut file: CaseFile = toml::from_str(text).map_err(|e| {
            let line = e
                .span()
                .map(|s| format!("line {}: ", text[..s.start].lines().count().max(1)))
                .unwrap_or_default();
            format!("{line}{}", e.message().trim())
        })?;
        let span_model = registry::find("span")?;
        let mut line = file.line;
        let n = match line.remove("n_spans") {
            Some(toml::Value::Integer(n)) if (1..=MAX_SPANS as i64).contains(&n) => n as usize,
            Some(v) => {
                return Err(format!(
                    "[line] n_spans = {v} is invalid: must be an integer in [1, {MAX_SPANS}]"
                ))
            }
            None => return Err("[line] needs n_spans (the number of spans)".into()),
        };
        // [line]: z_A (the first attachment height) and defaults for every span.
        let first_height = match line.remove("z_A") {
            Some(v) => real_value(&span_model, "[line]", "z_A", &v)?,
            None => start_real(&span_model, "z_A"),
        };
        if let Some(key) = DERIVED_SPAN.iter().find(|k| line.contains_key(**k)) {
            return Err(derived_span_error("[line]", key));
        }
        let defaults = params_of(&span_model, "[line]", &line, &[HEIGHT_DIFFERENCE])?;
        if !file.span.is_empty() && file.span.len() != n {
            return Err(format!(
                "[line] n_spans = {n} but the case has {} [[span]] entries (give none or one \
                 per span)",
                file.span.len()
            ));
        }
        if !file.support.is_empty() && file.support.len() != n + 1 {
            return Err(format!(
                "[line] n_spans = {n} needs {} [[support]] entries (support0 to support{n}), \
                 the case has {}",
                n + 1,
                file.support.len()
            ));
        }
        let wind_model = registry::find("windfield")?;
        let stations_per_span = match file.wind.remove(STATIONS_PER_SPAN) {
            None => 1,
            Some(toml::Value::Integer(k @ (1 | 3))) => k as usize,
            Some(v) => {
                return Err(format!(
                    "[wind] {STATIONS_PER_SPAN} = {v} is invalid: 1 (a station at each chord \
                     midpoint) or 3 (at both ends and the midpoint of every span)"
                ))
            }
        };
        if stations_per_span * n + 1 > MAX_SPANS && stations_per_span > 1 {
            return Err(format!(
                "[wind] {STATIONS_PER_SPAN} = 3 needs 2 n_spans + 1 <= {MAX_SPANS} wind-field \
                 stations: n_spans = {n} is too many (at most {})",
                (MAX_SPANS - 1) / 2
            ));
        }
        if let Some(key) = DERIVED_WIND.iter().find(|k| file.wind.contains_key(**k)) {
            return Err(format!(
                "[wind] {key} is derived from the spans (one station per span at its chord \
                 midpoint); remove it"
            ));
        }
        let mut wind = Component {
            name: "wind".into(),
            model: "windfield",
            params: params_of(&wind_model, "[wind]", &file.wind, &[])?,
        };

        let empty = toml::Table::new();
        let mut spans = Vec::with_capacity(n);
        let mut stations = Vec::with_capacity(n * stations_per_span + 1);
        let (mut x_a, mut z_a) = (0.0, first_height);
        for j in 0..n {
            let section = format!("[[span]] {}", j + 1);
            let table = file.span.get(j).unwrap_or(&empty);
            if let Some(key) = DERIVED_SPAN.iter().find(|k| table.contains_key(**k)) {
                return Err(derived_span_error(&section, key));
            }
            let mut params = defaults.clone();
            for (name, value) in params_of(&span_model, &section, table, &[HEIGHT_DIFFERENCE])?.0 {
                params.set(&name, value);
            }
            let length = match params.get("L") {
                Some(Value::Real(l)) => *l,
                _ => start_real(&span_model, "L"),
            };
            if table.contains_key("chord_angle") && !table.contains_key(HEIGHT_DIFFERENCE) {
                params.remove(HEIGHT_DIFFERENCE); // the span's own angle wins over [line] dz
            }
            // The height difference, when given, sets the chord angle (in [[span]] it wins over
            // a chord_angle of [line]).
            if let Some(Value::Real(dz)) = params.remove(HEIGHT_DIFFERENCE) {
                if table.contains_key("chord_angle") && table.contains_key(HEIGHT_DIFFERENCE) {
                    return Err(format!("{section}: give chord_angle or dz, not both"));
                }
                if !(dz.is_finite() && dz.abs() < length) {
                    return Err(format!(
                        "{section}: dz = {dz} is invalid: |dz| must be < L = {length}"
                    ));
                }
                let angle = (dz / length).asin();
                let spec = parameter(&span_model, "chord_angle").expect("CableSpan.chord_angle");
                spec.check(angle)
                    .map_err(|e| format!("{section}: dz = {dz} gives {e}"))?;
                params.set("chord_angle", Value::Real(angle));
            }
            let angle = match params.get("chord_angle") {
                Some(Value::Real(a)) => *a,
                _ => start_real(&span_model, "chord_angle"),
            };
            // The station at the chord midpoint: the span's wind is the field's there, uniform
            // over the span (CableSpan's alpha_profile = 0), as LineSection takes it; a profile
            // of its own would also lower the wind at the sag, which LineSection does not.
            let (dx, dz) = (length * angle.cos(), length * angle.sin());
            let station = [x_a + dx / 2.0, z_a + dz / 2.0];
            if !(station[1].is_finite() && station[1] > 0.0) {
                return Err(format!(
                    "{section}: its chord midpoint is {} m above ground, must be > 0 (raise \
                     [line] z_A)",
                    station[1]
                ));
            }
            params.set("z_A", Value::Real(z_a));
            params.set("z_ref", Value::Real(station[1]));
            params.set("alpha_profile", Value::Real(0.0));
            if stations_per_span == 3 {
                params.set("wind_stations", Value::Integer(3, None));
            }
            for (name, value) in &params.0 {
                if let Value::Real(v) = value {
                    let spec = parameter(&span_model, name).expect("checked above");
                    spec.check(*v)
                        .map_err(|e| format!("{section}: derived {e}"))?;
                }
            }
            spans.push(Component {
                name: format!("span{}", j + 1),
                model: "span",
                params,
            });
            if stations_per_span == 3 {
                stations.push([x_a, z_a]);
            }
            stations.push(station);
            x_a += dx;
            z_a += dz;
        }
        if stations_per_span == 3 {
            if !(z_a.is_finite() && z_a > 0.0) {
                return Err(format!(
                    "[[span]] {n}: its end B is {z_a} m above ground, must be > 0 (a wind \
                     station sits there; raise [line] z_A)"
                ));
            }
            stations.push([x_a, z_a]);
        }
        let text_list = |values: Vec<f64>| {
            values
                .iter()
                .map(f64::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        };
        wind.params.set(
            "positions",
            Value::String(text_list(stations.iter().map(|s| s[0]).collect())),
        );
        wind.params.set(
            "heights",
            Value::String(text_list(stations.iter().map(|s| s[1]).collect())),
        );

        let mut supports = Vec::with_capacity(n + 1);
        for k in 0..=n {
            let dead_end = k == 0 || k == n;
            let model = if dead_end { "tower" } else { "suspension" };
            let registered = registry::find(model)?;
            let section = format!(
                "[[support]] {k} ({})",
                if dead_end { "dead end" } else { "suspension" }
            );
            let table = file.support.get(k).unwrap_or(&empty);
            let mut params = params_of(&registered, &section, table, &[])?;
            if !dead_end && params.get(CROSSARM).is_none() {
                if let Some(spec) = parameter(&registered, CROSSARM) {
                    let elastic = spec.enumeration.and_then(|e| e.item(1)).map(|i| i.name);
                    params.set(CROSSARM, Value::Integer(1, elastic));
                }
            }
            supports.push(Component {
                name: format!("support{k}"),
                model,
                params,
            });
        }
        if !(file.run.step.is_finite() && file.run.step > 0.0) {
            return Err(format!(
                "[run] step = {} is invalid: must be finite and > 0",
                file.run.step
            ));
        }
        if !(file.run.stop.is_finite() && file.run.stop >= file.run.step) {
            return Err(format!(
                "[run] stop = {} is invalid: must be finite and >= step",
                file.run.stop
            ));
        }
        Ok(Case {
            wind,
            spans,
            supports,
            stations,
            stations_per_span,
            run: file.run,
        })
    }

    pub fn n_spans(&self) -> usize {
        self.spans.len()
    }

    /// The field station at span j's chord midpoint (0-based, as `stations`).
    pub fn midpoint_station(&self, j: usize) -> usize {
        icedsection_models::line::midpoint_station(self.stations_per_span, j)
    }

    /// Every component: wind, span1 … spanN, support0 … supportN.
    pub fn components(&self) -> impl Iterator<Item = &Component> {
        std::iter::once(&self.wind)
            .chain(&self.spans)
            .chain(&self.supports)
    }
}

fn derived_span_error(section: &str, key: &str) -> String {
    format!(
        "{section}: {key} is derived (z_A from [line] z_A and the spans before, z_ref and \
         alpha_profile = 0 (its wind uniform, the chord-midpoint station's), wind_stations \
         from [wind] stations_per_span); remove it"
    )
}

/// The parameter `name` of `model`.
pub fn parameter<'a>(model: &'a Registered, name: &str) -> Option<&'a VariableSpec> {
    model
        .variables()
        .iter()
        .find(|v| v.name == name && v.causality == Causality::Parameter)
}

fn start_real(model: &Registered, name: &str) -> f64 {
    match parameter(model, name).map(|v| &v.start) {
        Some(Start::Real(v)) => *v,
        _ => unreachable!("{name} is a Real parameter of {}", model.info.model_name),
    }
}

fn real_value(
    model: &Registered,
    section: &str,
    key: &str,
    v: &toml::Value,
) -> Result<f64, String> {
    match typed(model, section, key, v)? {
        Value::Real(x) => Ok(x),
        _ => unreachable!("{key} is Real"),
    }
}

/// The table's entries as `model`'s parameter values (keys in `extra` pass as Reals unchecked).
fn params_of(
    model: &Registered,
    section: &str,
    table: &toml::Table,
    extra: &[&str],
) -> Result<Params, String> {
    let mut params = Params::default();
    for (key, v) in table {
        let value = if extra.contains(&key.as_str()) {
            match v {
                toml::Value::Float(x) => Value::Real(*x),
                toml::Value::Integer(i) => Value::Real(*i as f64),
                _ => {
                    return Err(format!(
                        "{section}: {key} = {v} is invalid: must be a number"
                    ))
                }
            }
        } else {
            typed(model, section, key, v)?
        };
        params.set(key, value);
    }
    Ok(params)
}

/// `v` as the value of `model`'s parameter `key`, by its type and bounds.
fn typed(model: &Registered, section: &str, key: &str, v: &toml::Value) -> Result<Value, String> {
    let fmu = model.info.model_name;
    let spec = parameter(model, key)
        .ok_or_else(|| format!("{section}: unknown key '{key}' (not a parameter of {fmu})"))?;
    let wrong = |what: &str| format!("{section}: {key} = {v} is invalid: must be {what} ({fmu})");
    let checked = |r: Result<Value, icedsection_fmi::ModelError>| {
        r.map_err(|e| format!("{section}: {e} ({fmu})"))
    };
    match (spec.ty, v) {
        (VarType::Real, toml::Value::Float(x)) => checked(spec.check(*x).map(Value::Real)),
        (VarType::Real, toml::Value::Integer(i)) => checked(spec.check(*i as f64).map(Value::Real)),
        (VarType::Real, _) => Err(wrong("a number")),
        (VarType::Integer, toml::Value::Integer(i)) => {
            let i = i32::try_from(*i).map_err(|_| wrong("a 32-bit integer"))?;
            let item = spec.enumeration.and_then(|e| e.item(i)).map(|it| it.name);
            checked(spec.check_integer(i).map(|i| Value::Integer(i, item)))
        }
        (VarType::Integer, toml::Value::String(s)) if spec.enumeration.is_some() => {
            let e = spec.enumeration.expect("checked");
            e.items
                .iter()
                .find(|it| it.name == s)
                .map(|it| Value::Integer(it.value, Some(it.name)))
                .ok_or_else(|| wrong(&format!("one of {}", e.choices())))
        }
        (VarType::Integer, _) if spec.enumeration.is_some() => Err(wrong(&format!(
            "one of {}",
            spec.enumeration.expect("checked").choices()
        ))),
        (VarType::Integer, _) => Err(wrong("an integer")),
        (VarType::Boolean, toml::Value::Boolean(b)) => Ok(Value::Boolean(*b)),
        (VarType::Boolean, _) => Err(wrong("true or false")),
        (VarType::String, toml::Value::String(s)) => Ok(Value::String(s.clone())),
        (VarType::String, _) => Err(wrong("a string")),
    }
}
