//! `line-section`: a multi-span line section from one case file, as the SSP of its co-simulation
//! (wind field -> spans <-> dead-end towers and suspension points), as one parameter set of the
//! monolithic LineSection FMU under the same `component.variable` names, and the engineering
//! report of a recorded run. See docs/line-generator.md.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use icedsection::cli::{main_with, Record};
use icedsection::line_section::{report, ssp, Case};

#[derive(Debug, Parser)]
#[command(
    name = "line-section",
    version,
    about = "A multi-span line section: its SSP, its LineSection parameter set, its report"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Writes SystemStructure.ssd, one SSV per component and example.json (and with --fmus the
    /// zipped .ssp with the FMUs).
    Ssp {
        /// The case file (TOML).
        #[arg(value_hint = clap::ValueHint::FilePath)]
        case: PathBuf,
        /// Output directory.
        #[arg(long, default_value = "out/line_section")]
        out: PathBuf,
        /// Directory of the FMUs (e.g. fmu/ after `make fmu-host`): also write <out>/<name>.ssp.
        #[arg(long, value_hint = clap::ValueHint::DirPath)]
        fmus: Option<PathBuf>,
        /// Name of the system and of the .ssp (default: the case file's stem).
        #[arg(long)]
        name: Option<String>,
    },
    /// Writes the case as one SSV parameter set of the monolithic LineSection FMU.
    Parameters {
        /// The case file (TOML).
        #[arg(value_hint = clap::ValueHint::FilePath)]
        case: PathBuf,
        /// The SSV file to write.
        #[arg(long, default_value = "out/line_section/line_section.ssv")]
        out: PathBuf,
    },
    /// The engineering results of a recorded run: galloping ellipses and tension ranges per
    /// span, insulator swing and load ranges per support (CSV, text, plots).
    Report {
        /// The recorded run (CSV with a `time` column and `component.variable` columns).
        #[arg(value_hint = clap::ValueHint::FilePath)]
        results: PathBuf,
        /// The case file the run was made from.
        #[arg(long, value_hint = clap::ValueHint::FilePath)]
        case: PathBuf,
        /// Output directory.
        #[arg(long, default_value = "out/line_section_report")]
        out: PathBuf,
        /// The part of the run the results are taken over: its last fraction.
        #[arg(long, default_value_t = 0.5)]
        last: f64,
        /// No plots.
        #[arg(long)]
        no_plot: bool,
    },
}

fn stem(path: &Path) -> String {
    path.file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_else(|| "line_section".into())
}

fn run(cli: Cli, record: &Record) -> Result<(), String> {
    match cli.command {
        Command::Ssp {
            case,
            out,
            fmus,
            name,
        } => {
            let section = Case::read(&case)?;
            let name = name.unwrap_or_else(|| stem(&case));
            let written = ssp::write_ssp(&section, &name, &out, fmus.as_deref())?;
            record.write(&out)?;
            println!(
                "{} spans, {} components, {} connections: wrote {} files into {}{}",
                section.n_spans(),
                section.components().count(),
                ssp::connections(&section).len(),
                written.len(),
                out.display(),
                if fmus.is_none() {
                    " (no .ssp: pass --fmus <dir> to zip it with the FMUs)"
                } else {
                    ""
                }
            );
            Ok(())
        }
        Command::Parameters { case, out } => {
            let section = Case::read(&case)?;
            let parameters = ssp::line_section_parameters(&section);
            let dir = out
                .parent()
                .filter(|d| !d.as_os_str().is_empty())
                .unwrap_or(Path::new("."));
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
            let text = ssp::ssv(parameters.iter().map(|(n, v)| (n.clone(), v)));
            std::fs::write(&out, text)
                .map_err(|e| format!("cannot write {}: {e}", out.display()))?;
            record.write_as(dir, &stem(&out))?;
            println!(
                "{} parameters of LineSection ({} spans) written to {}",
                parameters.len(),
                section.n_spans(),
                out.display()
            );
            Ok(())
        }
        Command::Report {
            results,
            case,
            out,
            last,
            no_plot,
        } => {
            let section = Case::read(&case)?;
            let summary = report::run(&section, &results, &out, last, !no_plot)?;
            record.write(&out)?;
            print!("{summary}");
            Ok(())
        }
    }
}

fn main() -> ExitCode {
    main_with(run)
}
