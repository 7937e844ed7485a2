//! The committed modelDescription/<id>.xml and the variable tables in README.md and docs/ must equal
//! what the models' variable tables generate (regenerate with `cargo run --bin fmu-pack --
//! model-description <kind> --write` and `variables-md <kind>`).

use std::path::Path;

use icedsection::packaging::model_description::model_description_xml;
use icedsection::packaging::{committed_model_description, fmu_kinds};

#[test]
fn committed_model_descriptions_are_up_to_date() {
    for kind in fmu_kinds() {
        let path = committed_model_description(Path::new(env!("CARGO_MANIFEST_DIR")), kind.info);
        let committed = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("cannot read {}: {e}", path.display()));
        let generated = model_description_xml(kind.info);
        assert!(
            committed == generated,
            "{} is stale: run `cargo run --bin fmu-pack -- model-description {} --write`",
            path.display(),
            kind.key
        );
    }
}

/// The variable table between `<!-- variables:KEY:begin -->` and `<!-- variables:KEY:end -->` in
/// `doc` must equal the one generated from the model's variable table.
fn assert_doc_table(doc: &str, key: &str, info: &icedsection::fmi2::ModelInfo) {
    use icedsection::packaging::documentation::variables_markdown;
    let text = std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(doc))
        .unwrap_or_else(|e| panic!("cannot read {doc}: {e}"));
    let (begin, end) = (
        format!("<!-- variables:{key}:begin -->\n"),
        format!("<!-- variables:{key}:end -->"),
    );
    let start = text
        .find(&begin)
        .unwrap_or_else(|| panic!("{doc} has no variables:{key}:begin marker"));
    let stop = text
        .find(&end)
        .unwrap_or_else(|| panic!("{doc} has no variables:{key}:end marker"));
    assert!(
        text[start + begin.len()..stop] == variables_markdown(info),
        "{doc} variable table is stale: replace it with `cargo run --bin fmu-pack -- variables-md {key}`"
    );
}

#[test]
fn documented_variable_tables_are_up_to_date() {
    assert_doc_table(
        "README.md",
        "section",
        &icedsection::section::variables::INFO,
    );
    assert_doc_table("README.md", "tower", &icedsection::tower::variables::INFO);
    assert_doc_table("docs/wind.md", "wind", &icedsection::wind::variables::INFO);
    assert_doc_table("docs/span.md", "span", &icedsection::span::variables::INFO);
    assert_doc_table(
        "docs/rotorcraft.md",
        "rotorcraft",
        &icedsection::rotorcraft::variables::INFO,
    );
}
