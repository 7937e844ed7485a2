//! The variable table in docs/wind.md must equal the one generated from the wind source's
//! variable table (replace it with `cargo run --bin fmu-pack -- variables-md wind`).

use icedsection::packaging::documentation::variables_markdown;

#[test]
fn wind_doc_variable_table_is_up_to_date() {
    let doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/wind.md")).unwrap();
    let (begin, end) = (
        "<!-- variables:wind:begin -->\n",
        "<!-- variables:wind:end -->",
    );
    let start = doc
        .find(begin)
        .expect("docs/wind.md has no variables:wind:begin marker");
    let stop = doc
        .find(end)
        .expect("docs/wind.md has no variables:wind:end marker");
    assert!(
        doc[start + begin.len()..stop] == variables_markdown(&icedsection::wind::variables::INFO),
        "docs/wind.md variable table is stale: replace it with \
         `cargo run --bin fmu-pack -- variables-md wind`"
    );
}
