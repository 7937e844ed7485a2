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
