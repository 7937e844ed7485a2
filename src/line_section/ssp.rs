//! The SSP of a line section (SystemStructure.ssd, one SSV per component, example.json for
//! examples/cosim.py's runners, optionally the zipped .ssp with the FMUs), and the same case as
//! one parameter set of the monolithic LineSection FMU (`component.variable` names).
//! The SSD dialect is examples/tower_line's, which libcosim and fmpy.ssp accept.

use std::collections::BTreeSet;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use icedsection_fmi::{Causality, UnitDef};
use icedsection_models::registry::Registered;

use super::case::{Case, Component, Value, CROSSARM, DERIVED_WIND, STATIONS_PER_SPAN};

/// One SSD connection: (start component, start connector) → (end component, end connector).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub struct Connection {
    pub from: (String, String),
    pub to: (String, String),
}

/// A CableSpan station output of the kind `in_plane`, `out_of_plane` or `twist` at station k,
/// checked against the CableSpan table (a rename there fails the tests, not a run).
pub fn station_output(span: &Registered, kind: &str, k: usize) -> String {
    let name = format!("{kind}_{k}");
    debug_assert!(
        span.variables().iter().any(|v| v.name == name),
        "CableSpan has no {name}"
    );
    name
}

/// The members of terminal `terminal` of a component's model, as (variable, member).
fn members(c: &Component, terminal: &str) -> &'static [(&'static str, &'static str)] {
    c.registered()
        .info
        .terminals
        .iter()
        .find(|t| t.name == terminal)
        .unwrap_or_else(|| panic!("{} has a terminal {terminal}", c.fmu()))
        .members
}

fn causality(c: &Component, variable: &str) -> Causality {
    c.registered()
        .variables()
        .iter()
        .find(|v| v.name == variable)
        .unwrap_or_else(|| panic!("{} has a variable {variable}", c.fmu()))
        .causality
}

/// The connections joining terminal `ta` of `a` to terminal `tb` of `b` member by member, each
/// from the side where it is an output.
fn join(a: &Component, ta: &str, b: &Component, tb: &str, out: &mut Vec<Connection>) {
    for (va, member) in members(a, ta) {
        let (vb, _) = members(b, tb)
            .iter()
            .find(|(_, m)| m == member)
            .unwrap_or_else(|| panic!("{tb} of {} has member {member}", b.fmu()));
        let pa = (a.name.clone(), va.to_string());
        let pb = (b.name.clone(), vb.to_string());
        match (causality(a, va), causality(b, vb)) {
            (Causality::Output, Causality::Input) => out.push(Connection { from: pa, to: pb }),
            (Causality::Input, Causality::Output) => out.push(Connection { from: pb, to: pa }),
            (x, y) => panic!("{va} ({x:?}) and {vb} ({y:?}) do not connect"),
        }
    }
}

/// Every connection of the section: the wind into each span, each span's two ends both ways
/// with the supports (a dead end's span end, a suspension point's end_B for span k and end_A
/// for span k+1).
pub fn connections(case: &Case) -> Vec<Connection> {
    let mut out = Vec::new();
    let n = case.n_spans();
    let wire = |station: usize, field: &str, span: &Component, input: String| Connection {
        from: (case.wind.name.clone(), format!("{field}_{}", station + 1)),
        to: (span.name.clone(), input),
    };
    for (j, span) in case.spans.iter().enumerate() {
        let mid = case.midpoint_station(j);
        for (field, input) in [("U", "U"), ("psi", "psi")] {
            out.push(wire(mid, field, span, input.into()));
        }
        // Three stations per span: the speeds at A, the midpoint and B into U_w_1..U_w_3
        // (CableSpan's wind_stations = 3), the supports' stations shared by their two spans.
        if case.stations_per_span == 3 {
            for i in 0..3 {
                out.push(wire(2 * j + i, "U", span, format!("U_w_{}", i + 1)));
            }
        }
        for (end, k) in [("end_A", j), ("end_B", j + 1)] {
            let support = &case.supports[k];
            let port = if k == 0 || k == n { "span_end" } else { end };
            join(span, end, support, port, &mut out);
        }
    }
    out
}

/// The signals recorded in a run (example.json's `record`): what `line-section report` reads.
pub fn recorded(case: &Case) -> Vec<(String, String)> {
    let span_model = case.spans[0].registered();
    let mut out = Vec::new();
    for j in 0..case.n_spans() {
        let station = case.midpoint_station(j) + 1;
        out.push(("wind".to_string(), format!("U_{station}")));
    }
    for span in &case.spans {
        let mut names: Vec<String> = ["in_plane", "out_of_plane", "twist"]
            .iter()
            .map(|kind| station_output(&span_model, kind, 2))
            .collect();
        names.extend(
            [
                "T_total", "F_A_X", "F_A_Y", "F_A_Z", "F_B_X", "F_B_Y", "F_B_Z",
            ]
            .map(String::from),
        );
        out.extend(names.into_iter().map(|v| (span.name.clone(), v)));
    }
    for (k, support) in case.supports.iter().enumerate() {
        let names: &[&str] = if k == 0 || k == case.n_spans() {
            &["x", "y", "z"]
        } else {
            &[
                "phi_x", "phi_y", "T_string", "F_x", "F_y", "F_z", "x_top", "y_top", "z_top",
            ]
        };
        let model = support.registered();
        for name in names {
            if model.variables().iter().any(|v| v.name == *name) {
                out.push((support.name.clone(), name.to_string()));
            }
        }
    }
    out
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// One `<ssv:Parameter>` line.
fn parameter_line(name: &str, value: &Value) -> String {
    let (kind, text, comment) = match value {
        Value::Real(v) => ("Real", format!("{v:?}"), String::new()),
        Value::Integer(i, item) => (
            "Integer",
            i.to_string(),
            item.map(|n| format!(" <!-- {n} -->")).unwrap_or_default(),
        ),
        Value::Boolean(b) => ("Boolean", b.to_string(), String::new()),
        Value::String(s) => ("String", escape(s), String::new()),
    };
    format!(
        "    <ssv:Parameter name=\"{}\"><ssv:{kind} value=\"{text}\"/></ssv:Parameter>{comment}\n",
        escape(name)
    )
}

/// An SSV parameter set named "default" of `(name, value)`.
pub fn ssv<'a>(parameters: impl IntoIterator<Item = (String, &'a Value)>) -> String {
    let mut s = String::from(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssv:ParameterSet \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         version=\"1.0\" name=\"default\">\n  <ssv:Parameters>\n",
    );
    for (name, value) in parameters {
        s.push_str(&parameter_line(&name, value));
    }
    s.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
    s
}

/// A span's wind-profile parameters, which the SSP sets from its wind station and LineSection
/// from its wind field.
const SPAN_PROFILE: [&str; 3] = ["z_ref", "alpha_profile", "wind_stations"];

/// The case as one parameter set of the monolithic LineSection FMU: `spanj.P`, `supportk.P`,
/// `wind.P` (not the station positions and heights, nor the spans' z_ref and α, which
/// LineSection derives the same way) and
/// `n_spans`. A suspension point's elastic crossarm, which the generator chooses, is
/// LineSection's only kind and not written.
pub fn line_section_parameters(case: &Case) -> Vec<(String, Value)> {
    let mut out = vec![(
        "n_spans".to_string(),
        Value::Integer(case.n_spans() as i32, None),
    )];
    if case.stations_per_span != 1 {
        out.push((
            format!("wind.{STATIONS_PER_SPAN}"),
            Value::Integer(case.stations_per_span as i32, None),
        ));
    }
    for c in case.components() {
        for (name, value) in &c.params.0 {
            let derived_wind = c.model == "windfield" && DERIVED_WIND.contains(&name.as_str());
            // LineSection takes each span's wind profile from its wind field's z_ref and α
            // (and its wind stations from `wind.stations_per_span`).
            let profile = c.model == "span" && SPAN_PROFILE.contains(&name.as_str());
            let elastic = name == CROSSARM && matches!(value, Value::Integer(1, _));
            if !(derived_wind || profile || elastic) {
                out.push((format!("{}.{name}", c.name), value.clone()));
            }
        }
    }
    out
}

/// The unit `name` as SSC base-unit exponents, from the models' unit tables.
fn unit_xml(name: &str, case: &Case) -> Option<String> {
    let def: UnitDef = case
        .components()
        .flat_map(|c| c.registered().info.units.iter().copied())
        .find(|u| u.name == name)?;
    let mut attrs = String::new();
    for (base, e) in [("kg", def.kg), ("m", def.m), ("s", def.s), ("rad", def.rad)] {
        if e != 0 {
            let _ = write!(attrs, " {base}=\"{e}\"");
        }
    }
    Some(format!(
        "    <ssc:Unit name=\"{}\"><ssc:BaseUnit{attrs}/></ssc:Unit>\n",
        escape(name)
    ))
}

/// SystemStructure.ssd of the section.
pub fn system_structure(case: &Case, name: &str) -> String {
    let connections = connections(case);
    let recorded = recorded(case);
    let mut units = BTreeSet::new();
    let mut s = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssd:SystemStructureDescription\n    \
         xmlns:ssc=\"http://ssp-standard.org/SSP1/SystemStructureCommon\"\n    \
         xmlns:ssd=\"http://ssp-standard.org/SSP1/SystemStructureDescription\"\n    \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\"\n    \
         name=\"{name}\" version=\"1.0\">\n  <ssd:System name=\"{name}\"\n      \
         description=\"A line section of {} spans (written by line-section ssp): wind field \
         -&gt; spans &lt;-&gt; dead-end towers and suspension points\">\n    <ssd:Elements>\n",
        case.n_spans()
    );
    for c in case.components() {
        let model = c.registered();
        let _ = writeln!(
            s,
            "      <ssd:Component name=\"{}\" source=\"resources/{}\" \
             type=\"application/x-fmu-sharedlibrary\">\n        <ssd:Connectors>",
            c.name,
            c.fmu()
        );
        // Its connected variables, then its recorded outputs, each once, in table order.
        let used: BTreeSet<&str> = connections
            .iter()
            .flat_map(|k| [&k.from, &k.to])
            .chain(recorded.iter())
            .filter(|(comp, _)| *comp == c.name)
            .map(|(_, v)| v.as_str())
            .collect();
        for v in model
            .variables()
            .iter()
            .filter(|v| used.contains(v.name.as_str()))
        {
            let kind = if v.causality == Causality::Input {
                "input"
            } else {
                "output"
            };
            let unit = match v.unit.filter(|u| !u.is_empty()) {
                Some(u) => {
                    units.insert(u);
                    format!(" unit=\"{}\"", escape(u))
                }
                None => String::new(),
            };
            let _ = writeln!(
                s,
                "          <ssd:Connector name=\"{}\" kind=\"{kind}\"><ssc:Real{unit}/></ssd:Connector>",
                v.name
            );
        }
        let _ = writeln!(
            s,
            "        </ssd:Connectors>\n        <ssd:ParameterBindings>\n          \
             <ssd:ParameterBinding source=\"resources/{}.ssv\"/>\n        \
             </ssd:ParameterBindings>\n      </ssd:Component>",
            c.name
        );
    }
    s.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
    for k in &connections {
        let _ = writeln!(
            s,
            "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" \
             endConnector=\"{}\"/>",
            k.from.0, k.from.1, k.to.0, k.to.1
        );
    }
    s.push_str("    </ssd:Connections>\n  </ssd:System>\n  <ssd:Units>\n");
    for u in units {
        if let Some(xml) = unit_xml(u, case) {
            s.push_str(&xml);
        }
    }
    let _ = write!(
        s,
        "  </ssd:Units>\n  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{:?}\"/>\n\
         </ssd:SystemStructureDescription>\n",
        case.run.stop
    );
    s
}

/// example.json for examples/cosim.py's `Example`: step, stop, the recorded signals, a few
/// plot panels.
pub fn example_json(case: &Case, title: &str) -> String {
    let q = |s: &str| format!("\"{}\"", s.replace('\\', "\\\\").replace('"', "\\\""));
    let signals: Vec<String> = recorded(case)
        .iter()
        .map(|(c, v)| q(&format!("{c}.{v}")))
        .collect();
    let span_model = case.spans[0].registered();
    let mid = station_output(&span_model, "in_plane", 2);
    let spans = |v: &str| {
        case.spans
            .iter()
            .map(|s| q(&format!("{}.{v}", s.name)))
            .collect::<Vec<_>>()
            .join(", ")
    };
    format!(
        "{{\n  \"title\": {},\n  \"step\": {:?},\n  \"stop\": {:?},\n  \"record\": [{}],\n  \
         \"compare\": [{}],\n  \"panels\": [\n    {{\"ylabel\": \"mid-span in-plane [m]\", \
         \"signals\": [{}]}},\n    {{\"ylabel\": \"tension [kN]\", \"signals\": [{}], \
         \"scale\": 0.001}}\n  ]\n}}\n",
        q(title),
        case.run.step,
        case.run.stop,
        signals.join(", "),
        spans(&mid),
        spans(&mid),
        spans("T_total"),
    )
}

/// Writes SystemStructure.ssd, `<component>.ssv` of every component and example.json into
/// `dir`; with `fmu_dir`, also `<dir>/<name>.ssp` holding them with the FMUs under resources/.
/// Returns the files written.
pub fn write_ssp(
    case: &Case,
    name: &str,
    dir: &Path,
    fmu_dir: Option<&Path>,
) -> Result<Vec<PathBuf>, String> {
    let io = |p: &Path, e: std::io::Error| format!("cannot write {}: {e}", p.display());
    std::fs::create_dir_all(dir).map_err(|e| io(dir, e))?;
    let mut files: Vec<(String, Vec<u8>)> = vec![(
        "SystemStructure.ssd".into(),
        system_structure(case, name).into_bytes(),
    )];
    for c in case.components() {
        let text = ssv(c.params.0.iter().map(|(n, v)| (n.clone(), v)));
        files.push((format!("{}.ssv", c.name), text.into_bytes()));
    }
    let title = format!("Line section {name}: {} spans", case.n_spans());
    files.push((
        "example.json".into(),
        example_json(case, &title).into_bytes(),
    ));
    let mut written = Vec::new();
    for (file, bytes) in &files {
        let path = dir.join(file);
        std::fs::write(&path, bytes).map_err(|e| io(&path, e))?;
        written.push(path);
    }
    if let Some(fmu_dir) = fmu_dir {
        let path = dir.join(format!("{name}.ssp"));
        let fmus: BTreeSet<String> = case.components().map(Component::fmu).collect();
        let mut entries = Vec::new();
        for fmu in fmus {
            let source = fmu_dir.join(&fmu);
            let bytes = std::fs::read(&source).map_err(|e| {
                format!(
                    "cannot read {}: {e} (build the FMUs with `make fmu-host`)",
                    source.display()
                )
            })?;
            entries.push((format!("resources/{fmu}"), bytes));
        }
        for (file, bytes) in files.into_iter().filter(|(f, _)| f != "example.json") {
            let entry = if file.ends_with(".ssv") {
                format!("resources/{file}")
            } else {
                file
            };
            entries.push((entry, bytes));
        }
        write_zip(&path, &entries).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        written.push(path);
    }
    Ok(written)
}

fn write_zip(path: &Path, entries: &[(String, Vec<u8>)]) -> Result<(), String> {
    use std::io::Write as _;
    let file = std::fs::File::create(path).map_err(|e| e.to_string())?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}
