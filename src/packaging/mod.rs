//! Packaging: `modelDescription.xml` generated from the variable table, the documentation page,
//! and the `.fmu` zip archive.

pub mod archive;
pub mod documentation;
pub mod model_description;

use std::path::{Path, PathBuf};

use crate::fmi2::model::ModelInfo;

/// One FMU this crate can build.
pub struct FmuKind {
    /// Name used on the command line.
    pub key: &'static str,
    pub info: &'static ModelInfo,
    /// Cargo package of its cdylib and the library file name it produces.
    pub cargo_package: &'static str,
    pub library_file: &'static str,
    /// Resource files, relative to the repository root.
    pub resources: &'static [&'static str],
    pub documentation_intro: &'static str,
}

pub const SECTION_DOC: &str = include_str!("section_doc.html");

/// Every FMU of this repository.
pub fn fmu_kinds() -> Vec<FmuKind> {
    vec![FmuKind {
        key: "section",
        info: &crate::section::variables::INFO,
        cargo_package: "icedsection-fmu",
        library_file: "libicedsection_fmu.so",
        resources: &["fmu/resources/iced_conductor_illustrative.csv"],
        documentation_intro: SECTION_DOC,
    }]
}

/// Repository root (where Cargo.toml of this crate is).
pub fn repo_root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// Path of the committed modelDescription.xml copy for a model.
pub fn committed_model_description(info: &ModelInfo) -> PathBuf {
    repo_root()
        .join("modelDescription")
        .join(format!("{}.xml", info.model_identifier))
}
