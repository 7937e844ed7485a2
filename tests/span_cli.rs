//! The `cable-span` command line: the modes table against Irvine, a small study's CSV and plots,
//! and one clear error line with a non-zero exit code for bad input.

mod common;

use std::process::Command;

use common::cli::{one_error_line, run_ok, tmp_dir};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cable-span"))
}

#[test]
fn modes_table_lists_every_mode_next_to_its_closed_form() {
    let out = run_ok(bin().args(["modes", "--modes", "6,4,1"]));
    let text = String::from_utf8(out.stdout).unwrap();
    let rows: Vec<&str> = text.lines().skip(2).collect();
    assert_eq!(rows.len(), 11, "{text}");
    // Every error column is below 0.5 % (Irvine's symmetric roots with 6 sines).
    for r in rows {
        let err: f64 = r
            .rsplit_once(' ')
            .unwrap()
            .0
            .trim()
            .rsplit(' ')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        assert!(err.abs() < 0.5, "{r}");
    }
    assert!(text.starts_with("T = 25000.0 N"), "{text}");
}

#[test]
fn wind_study_writes_csv_and_plots_and_finds_galloping_above_the_onset() {
    let dir = tmp_dir("cable-span", "wind");
    run_ok(bin().args([
        "wind",
        "--speeds",
        "1,8",
        "--eccentricities",
        "0",
        "--duration",
        "60",
        "--out",
        dir.to_str().unwrap(),
        "--quiet",
    ]));
    let csv = std::fs::read_to_string(dir.join("span_wind.csv")).unwrap();
    let rows: Vec<Vec<f64>> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 2);
    assert!(csv.starts_with("U_m_s,L_e_m,support_amplitude_m,amplitude_y_m"));
    // 1 m/s is below the onset: the 5 cm seed decays; 8 m/s gallops beyond it.
    assert!(rows[0][3] < 0.05 && rows[1][3] > 0.05, "{csv}");
    for f in ["span_wind.png", "span_wind.svg"] {
        assert!(std::fs::metadata(dir.join(f)).unwrap().len() > 1000, "{f}");
    }
}

#[test]
fn bad_input_gives_one_error_line_and_a_nonzero_exit() {
    let e = one_error_line(bin(), &["modes", "--T", "-5"]);
    assert!(e.contains("T = -5"), "{e}");
    let e = one_error_line(bin(), &["modes", "--modes", "1,2"]);
    assert!(e.contains("--modes needs three counts"), "{e}");
    let e = one_error_line(bin(), &["modes", "--modes", "11,1,1"]);
    assert!(e.contains("n_in = 11"), "{e}");
    let e = one_error_line(bin(), &["wind", "--speeds", "5,-1", "--quiet"]);
    assert!(e.contains("--speeds"), "{e}");
    let e = one_error_line(bin(), &["wind", "--table", "/nonexistent.csv", "--quiet"]);
    assert!(e.contains("/nonexistent.csv"), "{e}");
    let e = one_error_line(bin(), &["support", "--amplitudes", "0.01,nan", "--quiet"]);
    assert!(e.contains("--amplitudes"), "{e}");
    let e = one_error_line(bin(), &["bogus"]);
    assert!(e.contains("bogus"), "{e}");
}
