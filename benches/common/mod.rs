//! Shared by the benches: the timing rule (median of 7 runs) and the section's bundled galloping
//! setup (illustrative table, eccentric ice, U = 15 m/s, psi = 0.7 rad).
#![allow(dead_code)]

use std::path::PathBuf;
use std::time::Instant;

use icedsection::physics::{AeroTable, SectionParams, Wind};

/// The FMUs' resources folder.
pub fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu/resources")
}

/// Median over 7 runs of the wall time of one call of `f`, from `calls` calls per run, in ns.
pub fn median_ns(calls: usize, mut f: impl FnMut()) -> f64 {
    let mut runs: Vec<f64> = (0..7)
        .map(|_| {
            let t0 = Instant::now();
            for _ in 0..calls {
                f();
            }
            t0.elapsed().as_secs_f64() / calls as f64 * 1e9
        })
        .collect();
    runs.sort_by(f64::total_cmp);
    runs[runs.len() / 2]
}

/// The bundled table, the section with L_e = 4 mm and a 15 m/s wind at psi = 0.7 rad normal to
/// the cable: the physics the section benches call directly.
pub fn galloping_physics() -> (AeroTable, SectionParams, Wind) {
    let table = AeroTable::from_file(&resources().join("iced_conductor_illustrative.csv")).unwrap();
    let p = SectionParams {
        eccentricity: 0.004,
        ..Default::default()
    };
    let wind = Wind {
        speed: 15.0,
        psi: 0.7,
        phi: std::f64::consts::FRAC_PI_2,
    };
    (table, p, wind)
}
