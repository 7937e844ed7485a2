//! Writes FMI 2.0 `modelDescription.xml` from a [`ModelInfo`] (the variable table), element order
//! and attributes as required by fmi2ModelDescription.xsd. Deterministic (no timestamp), so the
//! committed copy under `modelDescription/` can be compared with a fresh one in a test.

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, Event};
use quick_xml::Writer;

use icedsection_fmi::{
    Causality, EnumType, Start, VarType, Variability, VariableSpec as Variable, LOG_CATEGORIES,
};
use icedsection_models::registry::Registered;

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Continuous => "continuous",
    }
}

/// FMI 2.0 writes an enumeration as an Integer with the items' range: libcosim (OSP, libcosimpy
/// 0.0.6), a master of the FMI 2.0 archives, drops FMI 2.0 Enumeration variables (neither listed
/// nor settable, from an SSV or by value reference); the FMI 3.0 archive has them.
fn type_element(v: &Variable) -> &'static str {
    match v.ty {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// 1-based index of a variable in ModelVariables, as ModelStructure refers to it.
fn index(model: &Registered, vr: u32) -> usize {
    model
        .variables()
        .iter()
        .position(|v| v.vr == vr)
        .map(|i| i + 1)
        .unwrap_or_else(|| panic!("no variable with value reference {vr}"))
}

/// Index of a `depends_on` entry: an input or, with Model Exchange, a continuous state.
fn dependency_index(model: &Registered, vr: u32) -> usize {
    let is_input = model
        .variables()
        .iter()
        .any(|v| v.vr == vr && v.causality == Causality::Input);
    let is_state = model.derivatives().any(|(_, s)| s == vr);
    assert!(
        is_input || is_state,
        "depends_on refers to {vr}, which is not an input or a continuous state"
    );
    index(model, vr)
}

/// `<Unknown index=… dependencies=…/>` for a variable and its direct dependencies.
fn unknown_with_dependencies(w: &mut W, model: &Registered, index: usize, v: &Variable) {
    let mut deps: Vec<usize> = v
        .depends_on
        .iter()
        .map(|&r| dependency_index(model, r))
        .collect();
    deps.sort_unstable();
    let deps: Vec<String> = deps.iter().map(usize::to_string).collect();
    empty(
        w,
        "Unknown",
        &[
            ("index", index.to_string()),
            ("dependencies", deps.join(" ")),
        ],
    );
}

pub(crate) type W = Writer<Vec<u8>>;

pub(crate) fn empty(w: &mut W, name: &str, attrs: &[(&str, String)]) {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Empty(e)).expect("write to Vec");
}

pub(crate) fn open(w: &mut W, name: &str, attrs: &[(&str, String)]) {
    let mut e = BytesStart::new(name);
    for (k, v) in attrs {
        e.push_attribute((*k, v.as_str()));
    }
    w.write_event(Event::Start(e)).expect("write to Vec");
}

pub(crate) fn close(w: &mut W, name: &str) {
    w.write_event(Event::End(BytesEnd::new(name)))
        .expect("write to Vec");
}

pub(crate) fn num(v: f64) -> String {
    format!("{v:?}")
}

/// A variable's name, value reference, description, causality, variability and initial: the
/// same attributes in FMI 2.0 (`ScalarVariable`) and 3.0 (the typed elements).
pub(crate) fn variable_attributes(v: &Variable) -> Vec<(&'static str, String)> {
    let mut attrs = vec![
        ("name", v.name.to_string()),
        ("valueReference", v.vr.to_string()),
        ("description", v.description.to_string()),
        ("causality", causality(v.causality).to_string()),
        ("variability", variability(v.variability).to_string()),
    ];
    if let Some(initial) = v.initial() {
        attrs.push(("initial", initial.to_string()));
    }
    attrs
}

fn variable(w: &mut W, model: &Registered, v: &Variable) {
    open(w, "ScalarVariable", &variable_attributes(v));
    let mut t = Vec::new();
    if let Some(u) = v.unit {
        t.push(("unit", u.to_string()));
    }
    if let Some(d) = v.display_unit {
        t.push(("displayUnit", d.to_string()));
    }
    match &v.start {
        Start::Real(x) => t.push(("start", num(*x))),
        Start::Integer(i) => t.push(("start", i.to_string())),
        Start::Boolean(b) => t.push(("start", b.to_string())),
        Start::String(s) => t.push(("start", s.to_string())),
        Start::None => {}
    }
    let int = v.ty == VarType::Integer;
    let fmt_bound = |x: f64| if int { format!("{}", x as i64) } else { num(x) };
    if let Some(m) = v.min.map(|b| b.value) {
        t.push(("min", fmt_bound(m)));
    }
    if let Some(m) = v.max.map(|b| b.value) {
        t.push(("max", fmt_bound(m)));
    }
    if let Some(e) = v.enumeration {
        let values = || e.items.iter().map(|i| i.value);
        t.push(("min", values().min().expect("items").to_string()));
        t.push(("max", values().max().expect("items").to_string()));
    }
    if let Some(state) = v.derivative_of {
        t.push(("derivative", index(model, state).to_string()));
    }
    empty(w, type_element(v), &t);
    close(w, "ScalarVariable");
}

/// Author, license and copyright written to every modelDescription.xml.
pub const AUTHOR: &str = "icedsection contributors";
pub const LICENSE: &str = env!("CARGO_PKG_LICENSE");
pub const COPYRIGHT: &str = "Copyright (c) icedsection contributors, MIT license";

/// UTC date and time of `epoch` seconds as xs:dateTime ("2000-02-29T00:00:00Z"), by the civil
/// calendar algorithm of H. Hinnant, "chrono-Compatible Low-Level Date Algorithms" (days_from_civil
/// inverted).
/// Whether the model has a continuous Real input (what input derivatives apply to).
fn has_real_inputs(model: &Registered) -> bool {
    model
        .variables()
        .iter()
        .any(|v| v.causality == Causality::Input && v.ty == VarType::Real)
}

pub fn utc_date_time(epoch: i64) -> String {
    let (days, secs) = (epoch.div_euclid(86_400), epoch.rem_euclid(86_400));
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        secs / 3600,
        secs / 60 % 60,
        secs % 60
    )
}

/// `generationDateAndTime` for a packaged FMU: the `SOURCE_DATE_EPOCH` environment variable
/// (reproducible builds; scripts/build_fmus.sh sets it to the commit date), None when unset.
pub fn generation_date_time() -> Result<Option<String>, String> {
    match std::env::var("SOURCE_DATE_EPOCH") {
        Err(_) => Ok(None),
        Ok(v) => v
            .trim()
            .parse::<i64>()
            .map(|e| Some(utc_date_time(e)))
            .map_err(|_| format!("SOURCE_DATE_EPOCH = '{v}' is not a number of seconds")),
    }
}

/// The root element's attributes: the FMI version, the identity (FMI 2.0 `guid`, FMI 3.0
/// `instantiationToken`), authorship and tool, `generationDateAndTime` when given, then `tail`.
pub(crate) fn root_attributes(
    model: &Registered,
    (version, identity): (&str, &'static str),
    generated: Option<&str>,
    tail: &[(&'static str, &str)],
) -> Vec<(&'static str, String)> {
    [
        ("fmiVersion", version.to_string()),
        ("modelName", model.info.model_name.into()),
        (identity, model.info.guid.into()),
        ("description", model.info.description.into()),
        ("version", model.info.version.into()),
        ("author", AUTHOR.into()),
        ("copyright", COPYRIGHT.into()),
        ("license", LICENSE.into()),
        (
            "generationTool",
            format!("icedsection {}", env!("CARGO_PKG_VERSION")),
        ),
    ]
    .into_iter()
    .chain(generated.map(|g| ("generationDateAndTime", g.to_string())))
    .chain(tail.iter().map(|(k, v)| (*k, v.to_string())))
    .collect()
}

/// `UnitDefinitions`: the same in FMI 2.0 and 3.0.
pub(crate) fn unit_definitions(w: &mut W, model: &Registered) {
    open(w, "UnitDefinitions", &[]);
    for u in model.info.units {
        open(w, "Unit", &[("name", u.name.into())]);
        let mut base = Vec::new();
        for (k, e) in [("kg", u.kg), ("m", u.m), ("s", u.s), ("rad", u.rad)] {
            if e != 0 {
                base.push((k, e.to_string()));
            }
        }
        empty(w, "BaseUnit", &base);
        for (name, factor) in u.display {
            empty(
                w,
                "DisplayUnit",
                &[("name", (*name).into()), ("factor", num(*factor))],
            );
        }
        close(w, "Unit");
    }
    close(w, "UnitDefinitions");
}

/// The enumeration types of the model's variables, each once, in declaration order.
pub(crate) fn enumeration_types(model: &Registered) -> Vec<&'static EnumType> {
    let mut types: Vec<&'static EnumType> = Vec::new();
    for e in model.variables().iter().filter_map(|v| v.enumeration) {
        match types.iter().find(|t| t.name == e.name) {
            Some(t) => assert!(*t == e, "two enumeration types named {}", e.name),
            None => types.push(e),
        }
    }
    types
}

/// The `<Item>`s of an FMI 3.0 enumeration type.
pub(crate) fn enumeration_items(w: &mut W, e: &EnumType) {
    for i in e.items {
        empty(
            w,
            "Item",
            &[
                ("name", i.name.into()),
                ("value", i.value.to_string()),
                ("description", i.description.into()),
            ],
        );
    }
}

/// `LogCategories` and `DefaultExperiment`: the same in FMI 2.0 and 3.0.
pub(crate) fn categories_and_experiment(w: &mut W, model: &Registered) {
    open(w, "LogCategories", &[]);
    for (name, description) in LOG_CATEGORIES {
        empty(
            w,
            "Category",
            &[("name", name.into()), ("description", description.into())],
        );
    }
    close(w, "LogCategories");

    let (start, stop, tol, step) = model.info.default_experiment;
    empty(
        w,
        "DefaultExperiment",
        &[
            ("startTime", num(start)),
            ("stopTime", num(stop)),
            ("tolerance", num(tol)),
            ("stepSize", num(step)),
        ],
    );
}

/// The complete modelDescription.xml text, without `generationDateAndTime` (the committed copies
/// in modelDescription/; see [`model_description_xml_at`]).
pub fn model_description_xml(model: &Registered) -> String {
    model_description_xml_at(model, None)
}

/// The complete modelDescription.xml text with `generationDateAndTime` when given.
pub fn model_description_xml_at(model: &Registered, generated: Option<&str>) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .expect("write to Vec");
    let root = root_attributes(
        model,
        ("2.0", "guid"),
        generated,
        &[
            ("variableNamingConvention", "flat"),
            ("numberOfEventIndicators", "0"),
        ],
    );
    open(&mut w, "fmiModelDescription", &root);
    let yes = || "true".to_string();
    let no = || "false".to_string();
    // Every model has the continuous view: Model Exchange, and directional derivatives in both.
    empty(
        &mut w,
        "ModelExchange",
        &[
            ("modelIdentifier", model.info.model_identifier.into()),
            ("needsExecutionTool", no()),
            ("completedIntegratorStepNotNeeded", yes()),
            ("canBeInstantiatedOnlyOncePerProcess", no()),
            ("canNotUseMemoryManagementFunctions", yes()),
            ("canGetAndSetFMUstate", yes()),
            ("canSerializeFMUstate", yes()),
            ("providesDirectionalDerivative", yes()),
        ],
    );
    empty(
        &mut w,
        "CoSimulation",
        &[
            ("modelIdentifier", model.info.model_identifier.into()),
            ("needsExecutionTool", no()),
            ("canHandleVariableCommunicationStepSize", yes()),
            // The core interpolates every continuous Real input to first order over a step
            // (icedsection_fmi::cosim); output derivatives are exact, but not of outputs that
            // are explicit functions of time.
            ("canInterpolateInputs", has_real_inputs(model).to_string()),
            (
                "maxOutputDerivativeOrder",
                model.max_output_derivative_order.to_string(),
            ),
            ("canRunAsynchronuously", no()),
            ("canBeInstantiatedOnlyOncePerProcess", no()),
            ("canNotUseMemoryManagementFunctions", yes()),
            ("canGetAndSetFMUstate", yes()),
            ("canSerializeFMUstate", yes()),
            ("providesDirectionalDerivative", yes()),
        ],
    );

    unit_definitions(&mut w, model);
    categories_and_experiment(&mut w, model);

    open(&mut w, "ModelVariables", &[]);
    for v in model.variables() {
        variable(&mut w, model, v);
    }
    close(&mut w, "ModelVariables");

    open(&mut w, "ModelStructure", &[]);
    let outputs: Vec<(usize, &Variable)> = model
        .variables()
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| (i + 1, v))
        .collect();
    if !outputs.is_empty() {
        open(&mut w, "Outputs", &[]);
        for (index, v) in &outputs {
            unknown_with_dependencies(&mut w, model, *index, v);
        }
        close(&mut w, "Outputs");
    }
    let derivatives: Vec<(usize, &Variable)> = model
        .derivatives()
        .map(|(v, _)| (index(model, v.vr), v))
        .collect();
    if !derivatives.is_empty() {
        open(&mut w, "Derivatives", &[]);
        for (index, v) in &derivatives {
            unknown_with_dependencies(&mut w, model, *index, v);
        }
        close(&mut w, "Derivatives");
    }
    // Every output, state and derivative has initial="calculated": all are initial unknowns (in
    // ascending index order, FMI 2.0 §2.2.8); they may depend on any parameter or input, so
    // `dependencies` is omitted ("depends on all").
    let mut initial: Vec<usize> = outputs.iter().map(|(i, _)| *i).collect();
    initial.extend(
        model
            .derivatives()
            .flat_map(|(d, s)| [index(model, d.vr), index(model, s)]),
    );
    initial.sort_unstable();
    initial.dedup();
    if !initial.is_empty() {
        open(&mut w, "InitialUnknowns", &[]);
        for index in initial {
            empty(&mut w, "Unknown", &[("index", index.to_string())]);
        }
        close(&mut w, "InitialUnknowns");
    }
    close(&mut w, "ModelStructure");
    close(&mut w, "fmiModelDescription");
    let mut text = String::from_utf8(w.into_inner()).expect("UTF-8");
    text.push('\n');
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    fn section() -> Registered {
        icedsection_models::registry::find("section").unwrap()
    }

    #[test]
    fn structure_and_dependencies() {
        let xml = model_description_xml(&section());
        // Element order of fmi2ModelDescription.xsd.
        let pos = |s: &str| xml.find(s).unwrap_or_else(|| panic!("{s} missing"));
        assert!(pos("<CoSimulation") < pos("<UnitDefinitions"));
        assert!(pos("<UnitDefinitions") < pos("<LogCategories"));
        assert!(pos("<LogCategories") < pos("<DefaultExperiment"));
        assert!(pos("<DefaultExperiment") < pos("<ModelVariables"));
        assert!(pos("<ModelVariables") < pos("<ModelStructure"));
        // x (index 10) is a state; F_x (index 16) depends on U, psi, phi and (theta, vx, vy,
        // omega); the support reaction R_x (index 23) on x_s, vx_s, x, vx.
        let unknown =
            |i: usize, deps: &str| format!(r#"<Unknown index="{i}" dependencies="{deps}"/>"#);
        assert!(xml.contains(&unknown(10, "10")), "{xml}");
        assert!(xml.contains(&unknown(16, "1 2 3 12 13 14 15")));
        assert!(xml.contains(&unknown(23, "4 7 10 13")));
        assert!(xml.contains(&unknown(28, "13")), "der(x) = vx");
        // Outputs, derivatives, and the initial unknowns (outputs and derivatives).
        assert_eq!(xml.matches("<Unknown ").count(), 18 + 6 + 24);
        // Unique value references per type.
        let mut seen = std::collections::HashSet::new();
        for v in section().variables() {
            assert!(seen.insert((v.vr, v.ty as u8)), "duplicate vr {}", v.vr);
        }
    }

    /// Issue 13: author, license, copyright, and a reproducible generationDateAndTime (checked
    /// against GNU `date -u -d @EPOCH`).
    #[test]
    fn identity_attributes_and_reproducible_generation_date() {
        assert_eq!(utc_date_time(0), "1970-01-01T00:00:00Z");
        assert_eq!(utc_date_time(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(utc_date_time(1_797_191_015), "2026-12-13T19:43:35Z");
        assert_eq!(utc_date_time(-1), "1969-12-31T23:59:59Z");
        let xml = model_description_xml_at(&section(), Some("2026-12-13T19:43:35Z"));
        for a in [
            r#"author="icedsection contributors""#,
            r#"license="MIT""#,
            r#"generationDateAndTime="2026-12-13T19:43:35Z""#,
            "copyright=",
        ] {
            assert!(xml.contains(a), "{a}");
        }
        assert!(!model_description_xml(&section()).contains("generationDateAndTime"));
    }
}
