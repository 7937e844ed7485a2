//! Writes FMI 3.0 `modelDescription.xml` from the same [`ModelInfo`] as FMI 2.0
//! (fmi3ModelDescription.xsd): typed variable elements, the independent variable `time`,
//! ModelStructure by value reference, both interfaces for models with a continuous-state view.

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::model_description::{
    categories_and_experiment, close, empty, enumeration_items, enumeration_types, num, open,
    root_attributes, unit_definitions, variable_attributes, W,
};
use icedsection_fmi::{Causality, Start, VarType, VariableSpec as Variable};
use icedsection_models::registry::Registered;

pub use icedsection_fmi3::TIME_VR;

fn type_element(v: &Variable) -> &'static str {
    if v.enumeration.is_some() {
        return "Enumeration";
    }
    match v.ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

fn variable(w: &mut W, v: &Variable) {
    let mut attrs = variable_attributes(v);
    let int = v.ty == VarType::Integer;
    let fmt_bound = |x: f64| if int { format!("{}", x as i64) } else { num(x) };
    let mut string_start = None;
    match &v.start {
        Start::Real(x) => attrs.push(("start", num(*x))),
        Start::Integer(i) => attrs.push(("start", i.to_string())),
        Start::Boolean(b) => attrs.push(("start", b.to_string())),
        Start::String(s) => string_start = Some(s.clone()),
        Start::None => {}
    }
    if let Some(t) = declared_type(v) {
        attrs.push(("declaredType", t));
    }
    if let Some(m) = v.min.map(|b| b.value) {
        attrs.push(("min", fmt_bound(m)));
    }
    if let Some(m) = v.max.map(|b| b.value) {
        attrs.push(("max", fmt_bound(m)));
    }
    if let Some(state) = v.derivative_of {
        attrs.push(("derivative", state.to_string()));
    }
    match string_start {
        // A String's start value is a child element in FMI 3.0.
        Some(s) => {
            open(w, "String", &attrs);
            empty(w, "Start", &[("value", s.to_string())]);
            close(w, "String");
        }
        None => empty(w, type_element(v), &attrs),
    }
}

/// The declared type carrying a Float64's unit and display unit (see [`type_definitions`]), or
/// an Enumeration's items.
fn declared_type(v: &Variable) -> Option<String> {
    if let Some(e) = v.enumeration {
        return Some(e.name.to_string());
    }
    let unit = v.unit.filter(|_| v.ty == VarType::Real)?;
    Some(match v.display_unit {
        Some(d) => format!("{unit} ({d})"),
        None => unit.to_string(),
    })
}

/// One `Float64Type` per (unit, display unit) of the Float64 variables: units are given through
/// declared types rather than on each variable (both are FMI 3.0; rust-fmi's fmi-schema 0.8 reads
/// only the former); one `EnumerationType` per enumeration type.
fn type_definitions(w: &mut W, model: &Registered) {
    let enumerations = enumeration_types(model);
    let mut types: Vec<(String, &Variable)> = Vec::new();
    for v in model.variables().iter().filter(|v| v.enumeration.is_none()) {
        if let Some(t) = declared_type(v) {
            if !types.iter().any(|(n, _)| *n == t) {
                types.push((t, v));
            }
        }
    }
    if types.is_empty() && enumerations.is_empty() {
        return;
    }
    open(w, "TypeDefinitions", &[]);
    for (name, v) in types {
        let mut attrs = vec![
            ("name", name),
            ("unit", v.unit.unwrap_or_default().to_string()),
        ];
        if let Some(d) = v.display_unit {
            attrs.push(("displayUnit", d.to_string()));
        }
        empty(w, "Float64Type", &attrs);
    }
    for e in enumerations {
        open(
            w,
            "EnumerationType",
            &[
                ("name", e.name.into()),
                ("description", e.description.into()),
            ],
        );
        enumeration_items(w, e);
        close(w, "EnumerationType");
    }
    close(w, "TypeDefinitions");
}

/// `<element valueReference=… dependencies=…/>` with the dependencies by value reference.
fn unknown(w: &mut W, element: &str, v: &Variable) {
    let mut deps = v.depends_on.to_vec();
    deps.sort_unstable();
    let deps: Vec<String> = deps.iter().map(u32::to_string).collect();
    empty(
        w,
        element,
        &[
            ("valueReference", v.vr.to_string()),
            ("dependencies", deps.join(" ")),
        ],
    );
}

/// The complete FMI 3.0 modelDescription.xml text (`generationDateAndTime` when given).
pub fn model_description3_xml(model: &Registered, generated: Option<&str>) -> String {
    assert!(
        model.variables().iter().all(|v| v.vr != TIME_VR),
        "value reference {TIME_VR} is reserved for the independent variable time"
    );
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .expect("write to Vec");
    let root = root_attributes(
        model,
        ("3.0", "instantiationToken"),
        generated,
        &[("variableNamingConvention", "flat")],
    );
    open(&mut w, "fmiModelDescription", &root);
    let flag = |b: bool| b.to_string();
    // Every model has the continuous view: both interfaces, exact derivatives in both.
    let common = [
        ("modelIdentifier", model.info.model_identifier.to_string()),
        ("needsExecutionTool", flag(false)),
        ("canBeInstantiatedOnlyOncePerProcess", flag(false)),
        ("canGetAndSetFMUState", flag(true)),
        ("canSerializeFMUState", flag(true)),
        ("providesDirectionalDerivatives", flag(true)),
        ("providesAdjointDerivatives", flag(true)),
    ];
    let mut me = common.to_vec();
    me.push(("needsCompletedIntegratorStep", flag(false)));
    empty(&mut w, "ModelExchange", &me);
    let mut cs = common.to_vec();
    cs.extend([
        ("canHandleVariableCommunicationStepSize", flag(true)),
        (
            "maxOutputDerivativeOrder",
            model.max_output_derivative_order.to_string(),
        ),
        ("hasEventMode", flag(false)),
        ("providesIntermediateUpdate", flag(false)),
        ("canReturnEarlyAfterIntermediateUpdate", flag(false)),
    ]);
    empty(&mut w, "CoSimulation", &cs);
    unit_definitions(&mut w, model);
    type_definitions(&mut w, model);
    categories_and_experiment(&mut w, model);

    open(&mut w, "ModelVariables", &[]);
    let mut time = vec![
        ("name", "time".to_string()),
        ("valueReference", TIME_VR.to_string()),
        ("description", "Simulation time".into()),
        ("causality", "independent".into()),
        ("variability", "continuous".into()),
    ];
    // Seconds only where the model defines the unit (every unit used must be defined).
    if model.info.units.iter().any(|u| u.name == "s") {
        time.push(("declaredType", "s".into()));
    }
    empty(&mut w, "Float64", &time);
    for v in model.variables() {
        variable(&mut w, v);
    }
    close(&mut w, "ModelVariables");

    open(&mut w, "ModelStructure", &[]);
    let outputs: Vec<&Variable> = model
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .collect();
    for v in &outputs {
        unknown(&mut w, "Output", v);
    }
    for (v, _) in model.derivatives() {
        unknown(&mut w, "ContinuousStateDerivative", v);
    }
    // Initial unknowns: every output, state and derivative (all initial="calculated").
    let mut initial: Vec<u32> = outputs.iter().map(|v| v.vr).collect();
    initial.extend(model.derivatives().flat_map(|(d, s)| [d.vr, s]));
    let mut seen = std::collections::HashSet::new();
    initial.retain(|vr| seen.insert(*vr));
    for vr in initial {
        empty(
            &mut w,
            "InitialUnknown",
            &[("valueReference", vr.to_string())],
        );
    }
    close(&mut w, "ModelStructure");
    close(&mut w, "fmiModelDescription");
    let mut text = String::from_utf8(w.into_inner()).expect("UTF-8");
    text.push('\n');
    text
}

/// `terminalsAndIcons/terminalsAndIcons.xml` of the FMI 3.0 archive (FMI 3.0 §2.4.9): the model's
/// terminals, matching rule "bus" (members connect by name to a terminal of the same kind), no
/// icons. `None` for a model without terminals.
pub fn terminals_and_icons_xml(model: &Registered) -> Option<String> {
    if model.info.terminals.is_empty() {
        return None;
    }
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))
        .expect("write to Vec");
    open(
        &mut w,
        "fmiTerminalsAndIcons",
        &[("fmiVersion", "3.0".into())],
    );
    open(&mut w, "Terminals", &[]);
    for t in model.info.terminals {
        open(
            &mut w,
            "Terminal",
            &[
                ("name", t.name.into()),
                ("matchingRule", "bus".into()),
                ("terminalKind", t.kind.into()),
                ("description", t.description.into()),
            ],
        );
        for (variable, member) in t.members {
            assert!(
                model.variables().iter().any(|v| v.name == *variable),
                "terminal {} names no variable {variable}",
                t.name
            );
            empty(
                &mut w,
                "TerminalMemberVariable",
                &[
                    ("variableName", variable.to_string()),
                    ("memberName", member.to_string()),
                    ("variableKind", "signal".into()),
                ],
            );
        }
        close(&mut w, "Terminal");
    }
    close(&mut w, "Terminals");
    close(&mut w, "fmiTerminalsAndIcons");
    let mut text = String::from_utf8(w.into_inner()).expect("UTF-8");
    text.push('\n');
    Some(text)
}

#[cfg(test)]
mod tests {
    use super::*;
    use icedsection_models::registry::{find, models};

    #[test]
    fn terminals_name_existing_variables_and_connect_by_kind() {
        for k in models() {
            if let Some(xml) = terminals_and_icons_xml(&k) {
                assert!(xml.contains(r#"matchingRule="bus""#), "{}", k.key);
            }
        }
        // The section's support and the tower's top share their kind and the member names the
        // tower has, so an editor connects x_s to x, R_x to R_x, ...
        let member_names = |model: &Registered, name: &str| -> Vec<&str> {
            let t = model
                .info
                .terminals
                .iter()
                .find(|t| t.name == name)
                .unwrap();
            t.members.iter().map(|(_, m)| *m).collect()
        };
        let [section, span, tower, rotorcraft] =
            ["section", "span", "tower", "rotorcraft"].map(|k| find(k).unwrap());
        let section_members = member_names(&section, "support");
        for m in member_names(&tower, "support") {
            assert!(section_members.contains(&m), "{m}");
        }
        assert_eq!(
            member_names(&span, "end_A"),
            member_names(&tower, "span_end")
        );
        assert!(terminals_and_icons_xml(&rotorcraft).is_none());
    }
}
