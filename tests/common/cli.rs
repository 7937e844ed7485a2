//! Helpers for the command-line tests: successful runs, scratch directories and the "one clear
//! error line, non-zero exit code" check.

use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs the command and asserts that it succeeded (stderr in the failure message).
pub fn run_ok(cmd: &mut Command) -> Output {
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// An empty scratch directory `<tool>-test-<pid>-<name>` in the system temp directory.
pub fn tmp_dir(tool: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("{tool}-test-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Runs `cmd` with `args` and checks it failed with exactly one non-empty stderr line starting
/// with "error:" and no panic; returns the line.
pub fn one_error_line(mut cmd: Command, args: &[&str]) -> String {
    let out: Output = cmd.args(args).output().unwrap();
    assert!(!out.status.success(), "{args:?} succeeded");
    assert!(out.status.code().is_some_and(|c| c != 0));
    let err = String::from_utf8_lossy(&out.stderr);
    let lines: Vec<&str> = err.lines().filter(|l| !l.trim().is_empty()).collect();
    assert_eq!(lines.len(), 1, "{args:?}: stderr was {err:?}");
    assert!(lines[0].starts_with("error:"), "{}", lines[0]);
    assert!(!err.contains("panicked"), "{err}");
    lines[0].to_string()
}
