//! The span's co-simulation is unchanged by its Model Exchange port (issue 9): runs of the FMI 2.0
//! CS model (moving ends, galloping wind, dynamic and quasi-static twist, several modes) compared
//! bit for bit with `tests/data/span_cs_bits.txt`, which this same probe wrote on the code before
//! the port (main at dd65c9e):
//!
//! ```text
//! git archive dd65c9e | tar -x -C /tmp/ref && cp tests/span_cs_bit_for_bit.rs /tmp/ref/tests/ &&
//!   cp tests/common/bits.rs /tmp/ref/tests/common/
//! cd /tmp/ref && WRITE_BITS=$PWD cargo test --release --test span_cs_bit_for_bit
//! ```
//!
//! Rewritten since at rounding level only: by the right-hand side's reordered sums and the
//! station loads' square roots and direction cosines, the Galerkin matrices' quadrature noise
//! dropped (issue 19, speed; every number within 1e-12 relative of the record before, the
//! Gauss-point count held at that code's). Rewritten again for the stretch parabola's generalised
//! force in the chord-wise end forces (docs/span.md, "End forces"): F_A_X, F_B_X (and F_A_Z, F_B_Z
//! of the inclined case) alone changed, by at most 6.8e-4 relative (16.7 N of 22.4 kN, the case
//! with chord-wise end motion); every other output bit for bit.

#[path = "common/bits.rs"]
mod bits;

use std::path::PathBuf;

use icedsection::fmi::Causality;
use icedsection::models::span::variables::vr;
use icedsection::models::span::SpanModel;

fn resources() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("fmu/resources")
}

/// Real and Integer values set, twist_quasi_static, communication step and number of steps.
type Case = (Vec<(u32, f64)>, Vec<(u32, i32)>, bool, f64, usize);

/// Every Real output after each step of each case, as the hex bits of the f64.
fn probe() -> Vec<f64> {
    #[rustfmt::skip]
    let cases: Vec<Case> = vec![
        // Moving ends, still air, two in-plane modes.
        (vec![(vr::Q_IN1_0, 0.2), (vr::PSI, 0.6), (vr::VZ_B, 0.01), (vr::X_A, 0.002), (vr::VX_A, -0.003)],
         vec![(vr::N_IN, 2)], false, 0.04, 25),
        // Galloping: eccentric ice, several modes of each family, wind profile, inclined chord.
        (vec![(vr::U, 12.0), (vr::THETA_REF, -0.66), (vr::L_E, 0.004), (vr::Q_IN1_0, 0.05),
              (vr::CHORD_ANGLE, 0.1), (vr::ALPHA_PROFILE, 0.16), (vr::VY_B, 0.02)],
         vec![(vr::N_IN, 3), (vr::N_OUT, 2), (vr::N_TWIST, 2)], false, 0.02, 50),
        // Quasi-static twist.
        (vec![(vr::U, 12.0), (vr::THETA_REF, -0.66), (vr::Q_OUT1_0, 0.03), (vr::Z_B, 0.01), (vr::VY_A, 0.01)],
         vec![(vr::N_IN, 2), (vr::N_TWIST, 3)], true, 0.05, 30),
    ];
    let outputs: Vec<u32> = SpanModel::table()
        .variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.vr)
        .collect();
    let mut out: Vec<f64> = Vec::new();
    for (reals, integers, quasi_static, h, steps) in cases {
        let mut m = SpanModel::new(Some(resources()));
        // The reference code's instances had gamma0 = 0 whatever the declared start (−90°) said;
        // fresh instances now start at the declared value, so the probe sets the old one; likewise
        // its one mode per family (seed 002's, the default before issue 19).
        m.set_real(vr::GAMMA0, 0.0).unwrap();
        for r in [vr::N_IN, vr::N_OUT, vr::N_TWIST] {
            m.set_integer(r, 1).unwrap();
        }
        // And theta_ref, whose start is now -38 deg (issue 21).
        m.set_real(vr::THETA_REF, 0.0).unwrap();
        for (r, v) in reals {
            m.set_real(r, v).unwrap();
        }
        let mut modes = [1; 3];
        for (r, v) in integers {
            m.set_integer(r, v).unwrap();
            if let Some(f) = [vr::N_IN, vr::N_OUT, vr::N_TWIST]
                .iter()
                .position(|&n| n == r)
            {
                modes[f] = v;
            }
        }
        // And the Gauss-point count of n_gauss = 0 then, 4 n_max + 8 (now 2 n_max + 12).
        m.set_integer(vr::N_GAUSS, 4 * modes.iter().max().unwrap() + 8)
            .unwrap();
        m.set_boolean(vr::TWIST_QUASI_STATIC, quasi_static).unwrap();
        m.exit_initialization().unwrap();
        for k in 0..steps {
            m.do_step(k as f64 * h, h).unwrap();
            out.extend(outputs.iter().map(|&r| m.get_real(r).unwrap()));
        }
    }
    out
}

#[test]
fn span_co_simulation_is_bit_for_bit_as_before_the_model_exchange_port() {
    bits::assert_as_recorded(&probe(), "span_cs_bits.txt", "the port");
}
