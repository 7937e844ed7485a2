//! Loading a packaged FMU with the rust-fmi importer, as a third-party master would.

use std::path::PathBuf;

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::Common;

/// The FMU named by environment variable `env` or, by default, `out/<file>`; built by `make fmu`.
pub fn import(env: &str, file: &str) -> Fmi2Import {
    let path = std::env::var_os(env).map(PathBuf::from).unwrap_or_else(|| {
        PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("out")
            .join(file)
    });
    assert!(
        path.exists(),
        "{} not found: build it with `make fmu` (or set {env})",
        path.display()
    );
    fmi::import::from_path::<Fmi2Import>(&path).expect("import FMU")
}

/// Reads Real values by value reference.
pub fn get(inst: &mut impl Common, vrs: &[u32]) -> Vec<f64> {
    let mut v = vec![0.0; vrs.len()];
    inst.get_real(vrs, &mut v).expect("get_real");
    v
}
