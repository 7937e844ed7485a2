//! Builds the `.fmu` archive: `modelDescription.xml`, `binaries/linux64/<id>.so`, `resources/`,
//! `documentation/index.html`.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, ZipWriter};

use super::documentation::documentation_html;
use super::model_description::model_description_xml;
use crate::fmi2::model::ModelInfo;

/// What goes into one FMU.
pub struct FmuSpec<'a> {
    pub info: &'a ModelInfo,
    /// The built cdylib (`lib<crate>.so`).
    pub library: PathBuf,
    /// Files copied into `resources/` (flat).
    pub resources: Vec<PathBuf>,
    /// Extra HTML for the documentation page (conventions, usage).
    pub documentation_intro: String,
}

/// Error with the file at fault.
#[derive(Debug)]
pub struct PackError(pub String);

impl std::fmt::Display for PackError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for PackError {}

fn read(path: &Path) -> Result<Vec<u8>, PackError> {
    fs::read(path).map_err(|e| PackError(format!("cannot read '{}': {e}", path.display())))
}

/// Writes the FMU archive to `out`.
pub fn write_fmu(spec: &FmuSpec, out: &Path) -> Result<(), PackError> {
    let io = |e: std::io::Error| PackError(format!("cannot write '{}': {e}", out.display()));
    let zerr =
        |e: zip::result::ZipError| PackError(format!("cannot write '{}': {e}", out.display()));
    if let Some(dir) = out.parent() {
        fs::create_dir_all(dir).map_err(io)?;
    }
    let library = read(&spec.library)?;
    let mut entries: Vec<(String, Vec<u8>)> = vec![
        (
            "modelDescription.xml".into(),
            model_description_xml(spec.info).into_bytes(),
        ),
        (
            format!("binaries/linux64/{}.so", spec.info.model_identifier),
            library,
        ),
        (
            "documentation/index.html".into(),
            documentation_html(spec.info, &spec.documentation_intro).into_bytes(),
        ),
    ];
    for r in &spec.resources {
        let name = r
            .file_name()
            .ok_or_else(|| PackError(format!("resource '{}' has no file name", r.display())))?;
        entries.push((format!("resources/{}", name.to_string_lossy()), read(r)?));
    }
    let file = fs::File::create(out).map_err(io)?;
    let mut zip = ZipWriter::new(file);
    let opts = SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, data) in entries {
        zip.start_file(name, opts).map_err(zerr)?;
        zip.write_all(&data).map_err(io)?;
    }
    zip.finish().map_err(zerr)?;
    Ok(())
}
