//! The case → SSP and case → LineSection mapping, checked against independent computations of
//! the geometry and against the FMUs' terminals; the report's ellipse against a synthetic one.

use std::collections::BTreeMap;
use std::f64::consts::PI;

use super::case::{Case, Value, CROSSARM};
use super::report::{analyse, ellipse, Run};
use super::ssp::{connections, line_section_parameters, recorded, ssv, system_structure};

const THREE: &str = r#"
[line]
n_spans = 3
z_A = 30.0
m = 2.0
T = 30000.0

[wind]
U_mean = 12.0
alpha_profile = 0.3
spectrum = "vonkarman"
seed = 3

[[span]]
L = 200.0
[[span]]
L = 300.0
dz = 15.0
T = 32000.0
[[span]]
L = 250.0
chord_angle = -0.05

[[support]]
M = 1500.0
[[support]]
l = 4.0
f_x = 2.5
[[support]]
m_tip = 20.0
[[support]]
f_z = 4.0
"#;

fn three() -> Case {
    Case::parse(THREE).unwrap()
}

fn real(v: Option<&Value>) -> f64 {
    match v {
        Some(Value::Real(x)) => *x,
        other => panic!("{other:?}"),
    }
}

#[test]
fn stations_sit_at_the_chord_midpoints_and_heights_follow_the_chain() {
    let case = three();
    // Independently: chord angles 0, asin(15/300), -0.05; end A heights 30, 30, 45.
    let angles = [0.0, (15.0_f64 / 300.0).asin(), -0.05];
    let lengths = [200.0, 300.0, 250.0];
    let mut x = 0.0;
    let mut z = 30.0;
    for j in 0..3 {
        let (dx, dz) = (lengths[j] * angles[j].cos(), lengths[j] * angles[j].sin());
        let station = case.stations[j];
        assert!(
            (station[0] - (x + dx / 2.0)).abs() < 1e-9,
            "span {j}: {station:?}"
        );
        assert!(
            (station[1] - (z + dz / 2.0)).abs() < 1e-9,
            "span {j}: {station:?}"
        );
        let span = &case.spans[j].params;
        assert!((real(span.get("z_A")) - z).abs() < 1e-9);
        assert!((real(span.get("z_ref")) - station[1]).abs() < 1e-9);
        // Uniform over the span, LineSection's wind (docs/line-section.md), whatever the
        // field's profile: CableSpan's own would lower the wind at the sag.
        assert_eq!(span.get("alpha_profile"), Some(&Value::Real(0.0)));
        assert!((case.spans[j].params_real("chord_angle") - angles[j]).abs() < 1e-12);
        x += dx;
        z += dz;
    }
    // z_A of span 2 is 30 + 0 exactly, of span 3 30 + 15.
    assert!((real(case.spans[2].params.get("z_A")) - 45.0).abs() < 1e-9);
    match case.wind.params.get("positions") {
        Some(Value::String(s)) => {
            let p: Vec<f64> = s.split(',').map(|v| v.trim().parse().unwrap()).collect();
            assert_eq!(p.len(), 3);
            assert!((p[0] - 100.0).abs() < 1e-9 && p[1] > p[0] && p[2] > p[1]);
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn line_defaults_apply_to_every_span_and_a_span_overrides_them() {
    let case = three();
    assert_eq!(real(case.spans[0].params.get("m")), 2.0);
    assert_eq!(real(case.spans[2].params.get("m")), 2.0);
    assert_eq!(real(case.spans[0].params.get("T")), 30000.0);
    assert_eq!(real(case.spans[1].params.get("T")), 32000.0);
    // dz is the generator's, never an FMU parameter.
    assert!(case.spans[1].params.get("dz").is_none());
    assert_eq!(
        case.wind.params.get("spectrum"),
        Some(&Value::Integer(1, Some("vonkarman")))
    );
}

#[test]
fn the_line_section_parameter_set_names_every_value_by_component_and_variable() {
    let case = three();
    let set: BTreeMap<String, Value> = line_section_parameters(&case).into_iter().collect();
    assert_eq!(set["n_spans"], Value::Integer(3, None));
    assert_eq!(set["span2.L"], Value::Real(300.0));
    assert_eq!(set["span3.m"], Value::Real(2.0));
    assert_eq!(set["span2.T"], Value::Real(32000.0));
    assert_eq!(set["support0.M"], Value::Real(1500.0));
    assert_eq!(set["support1.l"], Value::Real(4.0));
    assert_eq!(set["support2.m_tip"], Value::Real(20.0));
    assert_eq!(set["support3.f_z"], Value::Real(4.0));
    assert_eq!(set["wind.U_mean"], Value::Real(12.0));
    assert_eq!(set["wind.seed"], Value::Integer(3, None));
    // LineSection derives the stations itself and has only the elastic crossarm.
    assert!(!set.contains_key("wind.positions") && !set.contains_key("wind.heights"));
    assert!(!set.keys().any(|k| k.ends_with(CROSSARM)));
    // ... and every name is one of LineSection's parameters.
    let line = icedsection_models::registry::models()
        .into_iter()
        .find(|m| m.key == "line")
        .unwrap();
    let declared: Vec<&str> = line.variables().iter().map(|v| v.name.as_ref()).collect();
    for name in set.keys() {
        assert!(
            declared.contains(&name.as_str()),
            "LineSection has no {name}"
        );
    }
    // Every name is `component.variable` with a component of the section, and the SSV writes
    // each once.
    let components: Vec<String> = case.components().map(|c| c.name.clone()).collect();
    for name in set.keys().filter(|k| *k != "n_spans") {
        let (c, _) = name.split_once('.').unwrap();
        assert!(components.iter().any(|x| x == c), "{name}");
    }
    let text = ssv(line_section_parameters(&case)
        .iter()
        .map(|(n, v)| (n.clone(), v)));
    assert_eq!(text.matches("<ssv:Parameter ").count(), set.len());
    assert!(text.contains(r#"<ssv:Parameter name="span2.L"><ssv:Real value="300.0"/>"#));
}

#[test]
fn every_span_end_is_connected_both_ways_and_every_input_once() {
    let case = three();
    let all = connections(&case);
    // Per span: U, psi, and 9 members at each end.
    assert_eq!(all.len(), 3 * (2 + 2 * 9));
    let mut inputs = std::collections::BTreeSet::new();
    for c in &all {
        assert!(inputs.insert(c.to.clone()), "{:?} is driven twice", c.to);
    }
    for j in 1..=3 {
        let span = format!("span{j}");
        for end in ["A", "B"] {
            for v in ["X", "Y", "Z", "vX", "vY", "vZ"] {
                assert!(inputs.contains(&(span.clone(), format!("{v}_{end}"))));
            }
        }
        let wind = all
            .iter()
            .find(|c| c.to == (span.clone(), "U".into()))
            .unwrap();
        assert_eq!(wind.from, ("wind".into(), format!("U_{j}")));
    }
    // Dead ends take their span's end force by SupportTower's names; the suspension point
    // between spans 1 and 2 takes span 1's end B and span 2's end A.
    let has = |from: (&str, &str), to: (&str, &str)| {
        all.iter().any(|c| {
            c.from == (from.0.to_string(), from.1.to_string())
                && c.to == (to.0.to_string(), to.1.to_string())
        })
    };
    assert!(has(("span1", "F_A_Z"), ("support0", "F_z")));
    assert!(has(("support0", "vx"), ("span1", "vX_A")));
    assert!(has(("span3", "F_B_X"), ("support3", "F_x")));
    assert!(has(("span1", "F_B_Z"), ("support1", "F_B_Z")));
    assert!(has(("span2", "F_A_X"), ("support1", "F_A_X")));
    assert!(has(("support1", "Z_A"), ("span2", "Z_A")));
    assert!(has(("support2", "vY_B"), ("span2", "vY_B")));
    // The SSD declares every connected variable of every component as a connector.
    let ssd = system_structure(&case, "three");
    assert_eq!(ssd.matches("<ssd:Connection ").count(), all.len());
    assert_eq!(ssd.matches("<ssd:Component ").count(), 1 + 3 + 4);
    assert!(ssd.contains(r#"source="resources/SuspensionPoint.fmu""#));
    let recorded = recorded(&case);
    assert!(recorded.contains(&("support1".into(), "phi_x".into())));
}

#[test]
fn bad_cases_are_one_clear_line_naming_the_key() {
    let cases = [
        ("[line]\nn_spans = 2\nfoo = 1\n", "unknown key 'foo'"),
        ("[line]\nn_spans = 1\n[[span]]\nL = -5.0\n", "L = -5"),
        (
            "[line]\nn_spans = 2\n[[span]]\nL = 100.0\n",
            "2 but the case has 1",
        ),
        (
            "[line]\nn_spans = 1\n[[span]]\nz_A = 3.0\n",
            "z_A is derived",
        ),
        (
            "[line]\nn_spans = 1\n[[span]]\nL = 100.0\ndz = 120.0\n",
            "|dz| must be < L",
        ),
        ("[line]\nn_spans = 0\n", "n_spans = 0 is invalid"),
        (
            "[line]\nn_spans = 1\n[wind]\npositions = \"0\"\n",
            "positions is derived",
        ),
        (
            "[line]\nn_spans = 1\n[wind]\nspectrum = \"pink\"\n",
            "one of 0 = kaimal",
        ),
        (
            "[line]\nn_spans = 2\n[[support]]\n[[support]]\n",
            "needs 3 [[support]]",
        ),
        (
            "[line]\nn_spans = 1\n[[support]]\nl = 2.0\n[[support]]\n",
            "unknown key 'l'",
        ),
        ("[line]\nn_spans = 1\n[extra]\n", "unknown field `extra`"),
        ("[line]\nn_spans = 1\n[run]\nstep = 0.0\n", "step = 0"),
    ];
    for (text, expected) in cases {
        let e = Case::parse(text).unwrap_err();
        assert!(e.contains(expected), "{text:?}: {e}");
        assert_eq!(e.lines().count(), 1, "{e}");
    }
}

/// A point going round an ellipse of semi-axes a, b tilted by β: the report's peak-to-peak
/// values are the ellipse's bounding box, its axes and tilt the ellipse's own.
#[test]
fn the_galloping_ellipse_of_a_synthetic_orbit() {
    let (a, b, beta) = (0.8_f64, 0.2_f64, 35.0_f64.to_radians());
    let n = 4000;
    let (mut h, mut v) = (Vec::new(), Vec::new());
    for i in 0..n {
        let t = 2.0 * PI * i as f64 / n as f64;
        let (p, q) = (a * t.cos(), b * t.sin());
        h.push(0.3 + p * beta.cos() - q * beta.sin());
        v.push(-1.0 + p * beta.sin() + q * beta.cos());
    }
    let e = ellipse(&h, &v);
    // The bounding box of a tilted ellipse: 2 √(a² cos²β + b² sin²β) wide, likewise high.
    let width = 2.0 * (a * a * beta.cos().powi(2) + b * b * beta.sin().powi(2)).sqrt();
    let height = 2.0 * (a * a * beta.sin().powi(2) + b * b * beta.cos().powi(2)).sqrt();
    assert!((e.horizontal_pp - width).abs() < 1e-5, "{e:?}");
    assert!((e.vertical_pp - height).abs() < 1e-5, "{e:?}");
    assert!(
        (e.major - a).abs() < 1e-9 && (e.minor - b).abs() < 1e-9,
        "{e:?}"
    );
    assert!((e.tilt - beta).abs() < 1e-9, "{e:?}");
    assert!((e.centre[0] - 0.3).abs() < 1e-12 && (e.centre[1] + 1.0).abs() < 1e-12);
    // Tilted the other way.
    let flipped: Vec<f64> = h.iter().map(|x| -x).collect();
    assert!((ellipse(&flipped, &v).tilt + beta).abs() < 1e-9);
}

#[test]
fn the_report_takes_ranges_over_the_last_part_of_the_run() {
    let case = Case::parse("[line]\nn_spans = 2\n").unwrap();
    let mut names = vec!["time".to_string()];
    let spans = ["span1", "span2"];
    for s in spans {
        for v in [
            "in_plane_2",
            "out_of_plane_2",
            "T_total",
            "F_A_X",
            "F_A_Y",
            "F_B_X",
            "F_B_Y",
        ] {
            names.push(format!("{s}.{v}"));
        }
    }
    for v in ["phi_x", "phi_y", "F_x", "F_y"] {
        names.push(format!("support1.{v}"));
    }
    let mut text = names.join(",") + "\n";
    for i in 0..=100 {
        let t = i as f64;
        // A spike in the first half that the last half must not see.
        let early = if i < 40 { 100.0 } else { 0.0 };
        let row: Vec<f64> = std::iter::once(t)
            .chain((0..names.len() - 1).map(|c| early + (c as f64 + 1.0) * (0.1 * t).sin()))
            .collect();
        text += &row.iter().map(f64::to_string).collect::<Vec<_>>().join(",");
        text += "\n";
    }
    let run = Run::parse(&text).unwrap();
    let (spans, supports) = analyse(&case, &run, 0.5).unwrap();
    assert_eq!(spans.len(), 2);
    assert_eq!(supports.len(), 3);
    // T_total of span1 is column 3 (factor 3): over t in [50, 100] its range is below 2·3.
    let (lo, hi) = spans[0].tension;
    assert!(
        hi < 3.0 + 1e-12 && lo > -3.0 - 1e-12 && hi - lo > 3.0,
        "{lo} {hi}"
    );
    assert!(supports[0].swing.is_none() && supports[1].swing.is_some());
    assert_eq!(supports[0].load_columns[0], "span1.F_A_X");
    assert_eq!(supports[2].load_columns[1], "span2.F_B_Y");
    assert!(analyse(&case, &run, 1.5).is_err());
}

/// The values of `attribute="…"` in order of appearance.
fn attributes<'a>(xml: &'a str, attribute: &str) -> Vec<&'a str> {
    let key = format!("{attribute}=\"");
    xml.match_indices(&key)
        .map(|(i, _)| {
            let rest = &xml[i + key.len()..];
            &rest[..rest.find('"').unwrap()]
        })
        .collect()
}

/// The connections of an SSD as (from, to) `component.variable` pairs, sorted.
fn ssd_connections(xml: &str) -> Vec<(String, String)> {
    let ends = |a: &str, b: &str| {
        attributes(xml, a)
            .into_iter()
            .zip(attributes(xml, b))
            .map(|(c, v)| format!("{c}.{v}"))
            .collect::<Vec<_>>()
    };
    let mut out: Vec<_> = ends("startElement", "startConnector")
        .into_iter()
        .zip(ends("endElement", "endConnector"))
        .collect();
    out.sort();
    out
}

/// The (name, value) pairs of an SSV.
fn ssv_values(xml: &str) -> Vec<(String, f64)> {
    attributes(xml, "name")
        .into_iter()
        .skip(1) // the parameter set's own name
        .zip(attributes(xml, "value"))
        .map(|(n, v)| (n.to_string(), v.parse().unwrap()))
        .collect()
}

#[test]
fn one_span_is_the_tower_line_example_wired_and_valued_the_same() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let read = |p: &str| std::fs::read_to_string(root.join(p)).unwrap();
    let case = Case::read(&root.join("examples/line_section/one_span.toml")).unwrap();
    // tower_line's names → the generator's: one wind station, towers A and B as the dead ends.
    let rename = |s: String| {
        s.replace("tower_A.", "support0.")
            .replace("tower_B.", "support1.")
            .replace("span.", "span1.")
            .replace("wind.U", "wind.U_1")
            .replace("wind.psi", "wind.psi_1")
    };
    let expected: Vec<(String, String)> = {
        let mut v: Vec<_> = ssd_connections(&read("examples/tower_line/SystemStructure.ssd"))
            .into_iter()
            .map(|(a, b)| (rename(a), rename(b)))
            .collect();
        v.sort();
        v
    };
    assert_eq!(
        ssd_connections(&system_structure(&case, "one_span")),
        expected
    );
    // Every value tower_line gives its span and towers, the case gives them too.
    for (file, component) in [
        ("span.ssv", "span1"),
        ("tower_A.ssv", "support0"),
        ("tower_B.ssv", "support1"),
    ] {
        let c = case.components().find(|c| c.name == component).unwrap();
        for (name, value) in ssv_values(&read(&format!("examples/tower_line/{file}"))) {
            let given = match c.params.get(&name) {
                Some(Value::Real(x)) => *x,
                Some(Value::Integer(i, _)) => f64::from(*i),
                other => panic!("{component}.{name}: {other:?}"),
            };
            assert_eq!(given, value, "{component}.{name}");
        }
    }
    // And the wind parameters that WindField shares with WindSource.
    let wind = read("examples/tower_line/wind.ssv");
    for (name, value) in ssv_values(&wind).into_iter().filter(|(n, _)| n != "mode") {
        match case.wind.params.get(&name) {
            Some(Value::Real(x)) => assert_eq!(*x, value, "wind.{name}"),
            Some(Value::Integer(i, _)) => assert_eq!(f64::from(*i), value, "wind.{name}"),
            other => panic!("wind.{name}: {other:?}"),
        }
    }
}

/// `[wind] stations_per_span = 3`: the field's 2n + 1 stations at every span's ends and
/// midpoint (independently from the chain of chords), each span's U_w_1..U_w_3 wired to its
/// three, the support's station shared by its two spans, U and psi from the midpoint;
/// CableSpan's wind_stations = 3 in the SSP, LineSection's wind.stations_per_span = 3.
#[test]
fn three_stations_per_span_wire_every_span_s_station_speeds_shared_at_the_supports() {
    let text = THREE.replace("seed = 3", "seed = 3\nstations_per_span = 3");
    let case = Case::parse(&text).unwrap();
    let (angles, lengths) = (
        [0.0, (15.0_f64 / 300.0).asin(), -0.05],
        [200.0, 300.0, 250.0],
    );
    let (mut x, mut z) = (0.0, 30.0);
    let mut expected = vec![[x, z]];
    for j in 0..3 {
        let (dx, dz) = (lengths[j] * angles[j].cos(), lengths[j] * angles[j].sin());
        expected.push([x + dx / 2.0, z + dz / 2.0]);
        (x, z) = (x + dx, z + dz);
        expected.push([x, z]);
    }
    assert_eq!(case.stations.len(), 7);
    for (s, e) in case.stations.iter().zip(&expected) {
        assert!(
            (s[0] - e[0]).abs() < 1e-9 && (s[1] - e[1]).abs() < 1e-9,
            "{s:?} vs {e:?}"
        );
    }
    let all = connections(&case);
    assert_eq!(all.len(), 3 * (2 + 3 + 2 * 9));
    let source = |span: usize, input: &str| {
        let to = (format!("span{span}"), input.to_string());
        let c = all.iter().filter(|c| c.to == to).collect::<Vec<_>>();
        assert_eq!(c.len(), 1, "{to:?} driven once");
        assert_eq!(c[0].from.0, "wind");
        c[0].from.1.clone()
    };
    for j in 1..=3 {
        // Span j (from 1) takes stations 2j − 1, 2j, 2j + 1 (from 1).
        for i in 1..=3 {
            assert_eq!(
                source(j, &format!("U_w_{i}")),
                format!("U_{}", 2 * j - 2 + i)
            );
        }
        assert_eq!(source(j, "U"), format!("U_{}", 2 * j));
        assert_eq!(source(j, "psi"), format!("psi_{}", 2 * j));
        assert_eq!(
            case.spans[j - 1].params.get("wind_stations"),
            Some(&Value::Integer(3, None))
        );
    }
    assert_eq!(source(1, "U_w_3"), source(2, "U_w_1"), "shared at support1");
    let set: BTreeMap<String, Value> = line_section_parameters(&case).into_iter().collect();
    assert_eq!(set["wind.stations_per_span"], Value::Integer(3, None));
    assert!(!set.contains_key("span1.wind_stations"));
    assert!(recorded(&case).contains(&("wind".into(), "U_6".into())));
    let e = Case::parse(&THREE.replace("seed = 3", "seed = 3\nstations_per_span = 2")).unwrap_err();
    assert!(
        e.starts_with("[wind] stations_per_span = 2 is invalid"),
        "{e}"
    );
    let e = Case::parse(&THREE.replace("L = 200.0", "L = 200.0\nwind_stations = 3")).unwrap_err();
    assert!(e.contains("wind_stations is derived"), "{e}");
}
