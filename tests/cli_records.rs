//! What every command-line tool shares (src/cli.rs): the record it writes beside its results
//! (every option, the version and commit, the SHA-256 of its input files) is a `--config` file
//! that reproduces the run; the command line wins over a `--config` file, relative paths in the
//! file are relative to it, an unknown key is one error line naming it; options that would have
//! no effect are refused with one line.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use common::cli::{one_error_line, run_ok, tmp_dir};

fn gallop() -> Command {
    Command::new(env!("CARGO_BIN_EXE_gallop-stability"))
}

fn geometry() -> Command {
    Command::new(env!("CARGO_BIN_EXE_section-geometry"))
}

fn span() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cable-span"))
}

fn line_section() -> Command {
    Command::new(env!("CARGO_BIN_EXE_line-section"))
}

fn example_case(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("examples/line_section")
        .join(file)
}

fn bundled(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("fmu/resources")
        .join(file)
}

fn read_toml(path: &Path) -> toml::Table {
    std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .parse()
        .unwrap()
}

/// SHA-256 by the system's `sha256sum` (coreutils), independent of the tools' own hashing.
fn sha256sum(path: &Path) -> String {
    let out = Command::new("sha256sum").arg(path).output().unwrap();
    String::from_utf8_lossy(&out.stdout)
        .split_whitespace()
        .next()
        .unwrap()
        .to_string()
}

const SMALL: [&str; 7] = [
    "--alpha-step",
    "10",
    "--speeds",
    "5,15",
    "--zeta-y",
    "0.002",
    "--quiet",
];

#[test]
fn the_record_holds_every_option_the_version_and_the_inputs_hashes() {
    let dir = tmp_dir("records", "gallop");
    run_ok(gallop().args(SMALL).arg("--no-plot").arg("--out").arg(&dir));
    let record = read_toml(&dir.join("gallop-stability.record.toml"));
    // Given options with their values, defaults included, typed.
    assert_eq!(record["alpha-step"].as_integer(), Some(10));
    assert_eq!(record["zeta-y"].as_float(), Some(0.002));
    assert_eq!(record["zeta"].as_float(), Some(0.005));
    assert_eq!(record["sweep-by"].as_str(), Some("wind"));
    assert_eq!(record["no-plot"].as_bool(), Some(true));
    let speeds: Vec<_> = record["speeds"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_integer())
        .collect();
    assert_eq!(speeds, [Some(5), Some(15)]);
    let provenance = record["provenance"].as_table().unwrap();
    assert_eq!(provenance["tool"].as_str(), Some("gallop-stability"));
    assert_eq!(
        provenance["version"].as_str(),
        Some(env!("CARGO_PKG_VERSION"))
    );
    assert!(!provenance["commit"].as_str().unwrap().is_empty());
    assert!(provenance["command_line"]
        .as_array()
        .unwrap()
        .iter()
        .any(|a| a.as_str() == Some("0.002")));
    // The bundled table the run read by default, and what it resolved.
    let table = std::path::absolute(bundled("iced_conductor_illustrative.csv")).unwrap();
    let hashes = provenance["input_sha256"].as_table().unwrap();
    assert_eq!(
        hashes[&table.display().to_string()].as_str(),
        Some(sha256sum(&table).as_str())
    );
    let resolved = provenance["resolved"].as_table().unwrap();
    assert_eq!(resolved["m"].as_float(), Some(1.8));
    assert_eq!(resolved["D"].as_float(), Some(0.0286));
}

#[test]
fn the_record_reruns_the_run_and_the_command_line_wins() {
    let dir = tmp_dir("records", "rerun");
    run_ok(gallop().args(SMALL).arg("--no-plot").arg("--out").arg(&dir));
    let first = std::fs::read(dir.join("stability.csv")).unwrap();
    let record = dir.join("gallop-stability.record.toml");
    let saved = dir.join("case.toml");
    std::fs::copy(&record, &saved).unwrap();
    run_ok(gallop().arg("--config").arg(&saved));
    assert_eq!(std::fs::read(dir.join("stability.csv")).unwrap(), first);

    // --speed-range on the command line replaces the file's --speeds (they conflict).
    run_ok(
        gallop()
            .arg("--config")
            .arg(&saved)
            .args(["--speed-range", "7:7:1"]),
    );
    let csv = std::fs::read_to_string(dir.join("stability.csv")).unwrap();
    assert!(
        csv.lines()
            .skip(1)
            .all(|l| l.split(',').nth(1) == Some("7")),
        "{csv}"
    );
    assert_eq!(csv.lines().count(), 1 + 36);
    // The new record is the new run's.
    let rerun = read_toml(&record);
    assert_eq!(rerun["speed-range"].as_str(), Some("7:7:1"));
    assert!(!rerun.contains_key("speeds"));
}

#[test]
fn relative_paths_in_a_config_file_are_relative_to_it() {
    let dir = tmp_dir("records", "relative");
    std::fs::create_dir_all(dir.join("case")).unwrap();
    std::fs::copy(
        bundled("iced_conductor_illustrative.csv"),
        dir.join("case/my_table.csv"),
    )
    .unwrap();
    let config = dir.join("case/case.toml");
    std::fs::write(
        &config,
        "table = \"my_table.csv\"\nout = \"results\"\nalpha-step = 30\nspeeds = [10]\nquiet = true\nno-plot = true\n",
    )
    .unwrap();
    // Run from elsewhere: the paths still resolve next to the file.
    run_ok(
        gallop()
            .current_dir(std::env::temp_dir())
            .arg("--config")
            .arg(&config),
    );
    let record = read_toml(&dir.join("case/results/gallop-stability.record.toml"));
    let table = record["table"].as_str().unwrap();
    assert!(table.ends_with("case/my_table.csv"), "{table}");
}

#[test]
fn config_errors_are_one_line_naming_the_file_and_key() {
    let dir = tmp_dir("records", "errors");
    let config = dir.join("bad.toml");
    std::fs::write(&config, "speeds = [10]\nzeta-why = 0.1\n").unwrap();
    let e = one_error_line(gallop(), &["--config", config.to_str().unwrap()]);
    assert!(
        e.contains("bad.toml") && e.contains("unknown key 'zeta-why'"),
        "{e}"
    );
    assert!(e.contains("zeta-y"), "the known keys are listed: {e}");

    std::fs::write(&config, "quiet = \"yes\"\n").unwrap();
    let e = one_error_line(gallop(), &["--config", config.to_str().unwrap()]);
    assert!(e.contains("'quiet' is a switch"), "{e}");

    std::fs::write(&config, "speeds = [10\n").unwrap();
    let e = one_error_line(gallop(), &["--config", config.to_str().unwrap()]);
    assert!(e.contains("bad.toml"), "{e}");

    let e = one_error_line(gallop(), &["--config", "/nonexistent/case.toml"]);
    assert!(e.contains("/nonexistent/case.toml"), "{e}");

    // A subcommand's file: `command` selects it, a different one on the command line is refused.
    std::fs::write(&config, "command = \"wind\"\nspeeds = [1]\n").unwrap();
    let e = one_error_line(span(), &["support", "--config", config.to_str().unwrap()]);
    assert!(
        e.contains("is for 'wind'") && e.contains("'support'"),
        "{e}"
    );
}

#[test]
fn a_subcommand_runs_from_its_record() {
    let dir = tmp_dir("records", "span");
    let config = dir.join("wind.toml");
    std::fs::write(
        &config,
        "command = \"wind\"\nspeeds = [1]\neccentricities = [0]\nduration = 2\nout = \"span\"\nquiet = true\n",
    )
    .unwrap();
    run_ok(span().arg("--config").arg(&config));
    let out = dir.join("span");
    let first = std::fs::read(out.join("span_wind.csv")).unwrap();
    let record = read_toml(&out.join("cable-span-wind.record.toml"));
    assert_eq!(record["command"].as_str(), Some("wind"));
    assert_eq!(record["duration"].as_integer(), Some(2));
    run_ok(
        span()
            .arg("--config")
            .arg(out.join("cable-span-wind.record.toml")),
    );
    assert_eq!(std::fs::read(out.join("span_wind.csv")).unwrap(), first);
}

#[test]
fn line_section_records_its_case_and_reruns_from_the_record() {
    let dir = tmp_dir("records", "line");
    let case = example_case("five_span.toml");
    let ssp = dir.join("ssp");
    run_ok(line_section().arg("ssp").arg(&case).arg("--out").arg(&ssp));
    let record_path = ssp.join("line-section-ssp.record.toml");
    let record = read_toml(&record_path);
    assert_eq!(record["command"].as_str(), Some("ssp"));
    let provenance = record["provenance"].as_table().unwrap();
    assert_eq!(provenance["tool"].as_str(), Some("line-section"));
    let hashes = provenance["input_sha256"].as_table().unwrap();
    let case_abs = std::path::absolute(&case).unwrap();
    assert_eq!(
        hashes[&case_abs.display().to_string()].as_str(),
        Some(sha256sum(&case).as_str())
    );
    let ssd = std::fs::read(ssp.join("SystemStructure.ssd")).unwrap();
    std::fs::remove_file(ssp.join("SystemStructure.ssd")).unwrap();
    run_ok(line_section().arg("--config").arg(&record_path));
    assert_eq!(std::fs::read(ssp.join("SystemStructure.ssd")).unwrap(), ssd);
    for k in 0..=5 {
        assert!(ssp.join(format!("support{k}.ssv")).is_file());
    }
    // The LineSection parameter set, its record named after it.
    let ssv = dir.join("p/five.ssv");
    run_ok(
        line_section()
            .arg("parameters")
            .arg(&case)
            .arg("--out")
            .arg(&ssv),
    );
    let text = std::fs::read_to_string(&ssv).unwrap();
    assert!(text.contains(r#"<ssv:Parameter name="n_spans"><ssv:Integer value="5"/>"#));
    assert!(text.contains(r#"name="span4.L"><ssv:Real value="360.0"/>"#));
    assert!(dir.join("p/five.record.toml").is_file());
    // A bad case is one line naming the file and the key.
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, "[line]\nn_spans = 2\nwibble = 1\n").unwrap();
    let e = one_error_line(
        line_section(),
        &["ssp", bad.to_str().unwrap(), "--out", dir.to_str().unwrap()],
    );
    assert!(
        e.contains("bad.toml") && e.contains("unknown key 'wibble'"),
        "{e}"
    );
}

#[test]
fn section_geometry_names_every_output_and_its_positional_argument_is_recorded() {
    let dir = tmp_dir("records", "geometry");
    for name in ["one", "two"] {
        run_ok(
            geometry()
                .arg(bundled("square_prism.toml"))
                .args(["--name", name, "--out"])
                .arg(&dir),
        );
    }
    for name in ["one", "two"] {
        for file in ["_leading_edge.csv", ".png", ".svg", ".record.toml"] {
            assert!(dir.join(format!("{name}{file}")).is_file(), "{name}{file}");
        }
    }
    let record = dir.join("one.record.toml");
    assert!(read_toml(&record)["geometry"]
        .as_str()
        .unwrap()
        .ends_with("square_prism.toml"));
    std::fs::remove_file(dir.join("one_leading_edge.csv")).unwrap();
    run_ok(geometry().arg("--config").arg(&record));
    assert_eq!(
        std::fs::read(dir.join("one_leading_edge.csv")).unwrap(),
        std::fs::read(dir.join("two_leading_edge.csv")).unwrap()
    );
}

#[test]
fn options_that_would_have_no_effect_are_refused() {
    let dir = tmp_dir("records", "refused");
    let out = dir.to_str().unwrap();
    let e = one_error_line(gallop(), &["--psi", "30", "--out", out]);
    assert!(
        e.contains("--psi") && e.contains("--sweep-by section"),
        "{e}"
    );
    let e = one_error_line(
        gallop(),
        &["--zeta-max", "0.5", "--no-required", "--out", out],
    );
    assert!(
        e.contains("--zeta-max") && e.contains("--no-required"),
        "{e}"
    );
    let e = one_error_line(
        gallop(),
        &["--plot-speed", "10", "--no-plot", "--quiet", "--out", out],
    );
    assert!(e.contains("--plot-speed"), "{e}");
    let prism = bundled("square_prism.toml");
    let prism = prism.to_str().unwrap();
    for option in [["--out", out], ["--name", "x"], ["--alpha", "10"]] {
        let mut args = vec![prism, "--no-plot"];
        args.extend(option);
        let e = one_error_line(geometry(), &args);
        assert!(e.contains(option[0]) && e.contains("--no-plot"), "{e}");
    }
    // Nothing was written by the refused runs.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 0);
}
