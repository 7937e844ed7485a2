//! What every command-line tool of this crate shares: one clear error line and a non-zero exit
//! code on bad input or failure, never a backtrace.

use std::process::ExitCode;

/// Parses the command line into `C` and runs `run`: exit 0 on success, 2 on bad arguments (the
/// first line of clap's message), 1 with `error: <first line>` when `run` fails or panics.
pub fn main_with<C: clap::Parser>(run: impl FnOnce(C) -> Result<(), String>) -> ExitCode {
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
