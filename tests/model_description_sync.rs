//! The committed modelDescription/<id>.xml must equal the one generated from the variable table
//! (regenerate with `cargo run --bin fmu-pack -- model-description section --write`).

use icedsection::packaging::model_description::model_description_xml;
use icedsection::packaging::{committed_model_description, fmu_kinds};

#[test]
fn committed_model_descriptions_are_up_to_date() {
    for kind in fmu_kinds() {
        let path = committed_model_description(kind.info);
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

#[test]
fn readme_variable_tables_are_up_to_date() {
    use icedsection::packaging::documentation::variables_markdown;
    let readme =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md")).unwrap();
    for key in ["section", "tower"] {
        let begin = format!("<!-- variables:{key}:begin -->\n");
        let end = format!("<!-- variables:{key}:end -->");
        let start = readme
            .find(&begin)
            .unwrap_or_else(|| panic!("README.md has no {begin:?} marker"));
        let stop = readme
            .find(&end)
            .unwrap_or_else(|| panic!("README.md has no {end:?} marker"));
        let block = &readme[start + begin.len()..stop];
        let kind = fmu_kinds().into_iter().find(|k| k.key == key).unwrap();
        assert!(
            block == variables_markdown(kind.info),
            "README.md variable table {key} is stale: replace it with `cargo run --bin fmu-pack -- variables-md {key}`"
        );
    }
}
