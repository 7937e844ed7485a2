//! The variable tables in docs/wind.md and docs/rotorcraft.md must equal the ones generated from
//! the models' variable tables (replace them with `cargo run --bin fmu-pack -- variables-md
//! <kind>`).

use icedsection::fmi2::model::ModelInfo;
use icedsection::packaging::documentation::variables_markdown;

fn check(doc_file: &str, kind: &str, info: &ModelInfo) {
    let path = format!("{}/{doc_file}", env!("CARGO_MANIFEST_DIR"));
    let doc = std::fs::read_to_string(&path).unwrap();
    let (begin, end) = (
        format!("<!-- variables:{kind}:begin -->\n"),
        format!("<!-- variables:{kind}:end -->"),
    );
    let start = doc
        .find(&begin)
        .unwrap_or_else(|| panic!("{doc_file} has no variables:{kind}:begin marker"));
    let stop = doc
        .find(&end)
        .unwrap_or_else(|| panic!("{doc_file} has no variables:{kind}:end marker"));
    assert!(
        doc[start + begin.len()..stop] == variables_markdown(info),
        "{doc_file} variable table is stale: replace it with \
         `cargo run --bin fmu-pack -- variables-md {kind}`"
    );
}

#[test]
fn wind_doc_variable_table_is_up_to_date() {
    check("docs/wind.md", "wind", &icedsection::wind::variables::INFO);
}

#[test]
fn rotorcraft_doc_variable_table_is_up_to_date() {
    check(
        "docs/rotorcraft.md",
        "rotorcraft",
        &icedsection::rotorcraft::variables::INFO,
    );
}
