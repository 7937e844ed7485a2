//! What the command-line tools (`gallop-stability`, `tether-stability`) share: `main` with one
//! clear error line and a non-zero exit code for bad input (also for an unexpected panic), and
//! the `START:STOP:COUNT` range syntax.

use std::process::ExitCode;

use clap::Parser;

/// Parses the command line into `C` and runs `run`: clap errors print their first line and exit
/// with 2, errors from `run` print `error: <first line>` and exit with 1, help/version exit 0.
pub fn main_with<C: Parser>(run: fn(C) -> Result<(), String>) -> ExitCode {
    // Any unexpected panic still ends with one line and a non-zero code, no backtrace.
    std::panic::set_hook(Box::new(|info| {
        let msg = info
            .payload()
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| info.payload().downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown".into());
        eprintln!(
            "error: internal error: {}",
            msg.lines().next().unwrap_or("")
        );
    }));
    let cli = match C::try_parse() {
        Ok(c) => c,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                let _ = e.print();
                return ExitCode::SUCCESS;
            }
            let text = e.render().to_string();
            let line = text
                .lines()
                .find(|l| !l.trim().is_empty())
                .unwrap_or("error: invalid arguments");
            eprintln!("{line}");
            return ExitCode::from(2);
        }
    };
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {}", e.lines().next().unwrap_or(&e));
            ExitCode::from(1)
        }
    }
}

/// Parses `START:STOP:COUNT` (COUNT evenly spaced values, both ends included) given to option
/// `option` (named in the errors).
pub fn parse_range(option: &str, s: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = s.split(':').collect();
    if parts.len() != 3 {
        return Err(format!(
            "{option} '{s}' must be START:STOP:COUNT, e.g. 2:30:15"
        ));
    }
    let number = |p: &str| {
        p.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("{option}: '{p}' is not a number"))
    };
    let (start, stop) = (number(parts[0])?, number(parts[1])?);
    let count: usize = parts[2]
        .trim()
        .parse()
        .map_err(|_| format!("{option}: count '{}' is not a whole number", parts[2]))?;
    if count == 0 {
        return Err(format!("{option} '{s}' has no points (COUNT = 0)"));
    }
    if count > 1 && stop < start {
        return Err(format!(
            "{option} '{s}' is empty: STOP is smaller than START"
        ));
    }
    Ok(if count == 1 {
        vec![start]
    } else {
        (0..count)
            .map(|i| start + (stop - start) * i as f64 / (count - 1) as f64)
            .collect()
    })
}

#[cfg(test)]
mod tests {
    use super::parse_range;

    #[test]
    fn ranges_and_their_errors() {
        assert_eq!(parse_range("--r", "1:2:3").unwrap(), vec![1.0, 1.5, 2.0]);
        assert_eq!(parse_range("--r", "-1:-1:1").unwrap(), vec![-1.0]);
        for (bad, what) in [
            ("1:2", "START:STOP:COUNT"),
            ("a:2:3", "'a' is not a number"),
            ("1:2:x", "count 'x'"),
            ("1:2:0", "COUNT = 0"),
            ("2:1:3", "STOP is smaller"),
        ] {
            let e = parse_range("--r", bad).unwrap_err();
            assert!(e.starts_with("--r") && e.contains(what), "{e}");
        }
    }
}
