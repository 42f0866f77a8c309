//! The `cohesion` command as a library: [`run_main`] parses a command line, runs it and returns
//! the process exit code, so the binary is one line and the fuzz targets (`fuzz/`) drive the very
//! code users run, readers and all.
//!
//! Exit codes: 0 success, 2 invalid input (one line on stderr naming the parameter), 1 any other
//! failure. Results go to stdout or `--output FILE` (written atomically).

mod accuracy;
mod dem;
mod engine_process;
mod error;
mod fit;
mod force;
#[doc(hidden)]
pub mod fuzzing;
mod input;
mod merge;
mod output;
mod packing_cmd;
mod plot;
mod profile;
mod scene_file;
mod shear_test;
mod strength;
mod sweep;
mod threads;
mod warn_once;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
pub use error::CliError;

/// Predicts how cohesive powders flow from the forces between their particles.
#[derive(Debug, Parser)]
#[command(name = "cohesion", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Force between two particles: capillary bridge, van der Waals or viscous.
    #[command(subcommand)]
    Force(force::ForceCommand),
    /// Unconfined yield strength f_c of a scene (default: 50 um glass beads, 1 wt% oil).
    Strength(strength::StrengthArgs),
    /// f_c over a cartesian grid of scene keys, in parallel.
    Sweep(sweep::SweepArgs),
    /// Join `sweep --shard` outputs back into grid order.
    Merge(merge::MergeArgs),
    /// Force against separation for one configuration (several models, optional SVG plot).
    #[command(subcommand)]
    Profile(profile::ProfileCommand),
    /// Speed against error of the capillary models, measured against the exact Young-Laplace solver.
    Accuracy(accuracy::AccuracyArgs),
    /// A random jammed packing of frictionless spheres in a periodic box (FIRE, enthalpy at a
    /// small pressure).
    Pack(packing_cmd::PackArgs),
    /// Contact statistics of a packing file or LAMMPS/LIGGGHTS dump.
    Contacts(packing_cmd::ContactsArgs),
    /// Predicted contact statistics of a size distribution (no simulation).
    Mixture(packing_cmd::MixtureArgs),
    /// Shear-cell analysis: yield loci to f_c, σ₁, ffc and the flow function.
    ShearTest(shear_test::ShearTestArgs),
    /// Calibrate model parameters against measurements.
    #[command(subcommand)]
    Fit(fit::FitCommand),
    /// Drive the DEM engine LIGGGHTS (decks, runs, cross-checks of its contact laws).
    #[command(subcommand)]
    Dem(dem::DemCommand),
}

fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Force(f) => force::run(f),
        Command::Strength(a) => strength::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Merge(a) => merge::merge(a),
        Command::Fit(f) => fit::run(f),
        Command::ShearTest(a) => shear_test::run(a),
        Command::Pack(a) => packing_cmd::pack(a),
        Command::Contacts(a) => packing_cmd::contacts(a),
        Command::Accuracy(a) => accuracy::run(a),
        Command::Profile(p) => profile::run(p),
        Command::Mixture(a) => packing_cmd::mixture(a),
        Command::Dem(d) => dem::run(d),
    }
}

/// The command line.
fn command() -> clap::Command {
    Cli::command()
}

/// Whether `s` is a value that starts with a minus sign and a digit or a dot: a negative number
/// in any notation (`-6.5e-20`, `-.5`, `-1E-5`), or a `--class` value with a negative diameter
/// (`-45e-6:0.6`). clap takes such a token for a short flag unless it is a plain decimal.
fn is_negative_value(s: &std::ffi::OsStr) -> bool {
    let b = s.as_encoded_bytes();
    b.len() >= 2 && b[0] == b'-' && (b[1].is_ascii_digit() || b[1] == b'.')
}

/// `args` with every `--name VALUE` whose VALUE is negative joined into `--name=VALUE`, so
/// negative numbers reach the value parser and then the range check that names the parameter.
/// Nothing in this command line takes a short flag made of digits, so no meaning is lost.
fn join_negative_values(args: Vec<std::ffi::OsString>) -> Vec<std::ffi::OsString> {
    let mut out: Vec<std::ffi::OsString> = Vec::with_capacity(args.len());
    let mut iter = args.into_iter().peekable();
    while let Some(a) = iter.next() {
        let b = a.as_encoded_bytes();
        let long_without_value = b.starts_with(b"--") && b.len() > 2 && !b.contains(&b'=');
        if long_without_value && iter.peek().is_some_and(|v| is_negative_value(v)) {
            let mut joined = a;
            joined.push("=");
            if let Some(v) = iter.next() {
                joined.push(v);
            }
            out.push(joined);
        } else {
            out.push(a);
        }
    }
    out
}

/// Parses `args` (the program name first, as in [`std::env::args_os`]), runs the command and
/// returns the exit code: 0 success, 2 invalid input, 1 any other failure. Errors are printed on
/// stderr as one line starting `cohesion: `; help and version go to stdout.
pub fn run_main<I, T>(args: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    output::remove_unfinished_outputs_on_interrupt();
    match run_args(args) {
        Ok(()) | Err(CliError::BrokenPipe) => 0,
        Err(e) => {
            eprintln!("cohesion: {e}");
            e.exit_code()
        }
    }
}

/// Parses `args` and runs the command, returning its error instead of printing it (help and
/// version requests print and return `Ok`; other argument errors are [`CliError::Usage`] with
/// clap's explanation).
pub fn run_args<I, T>(args: I) -> Result<(), CliError>
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let args = join_negative_values(args.into_iter().map(Into::into).collect());
    let parsed = command()
        .try_get_matches_from(args)
        .and_then(|m| Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            return match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    e.print().map_err(|e| CliError::io("stdout", e))
                }
                ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    let _ = e.print();
                    Err(CliError::input("a subcommand is required (see --help)"))
                }
                _ => {
                    // clap's whole explanation: the error, its "did you mean" tip or the possible
                    // values, and the usage line (blank lines dropped).
                    let text = e.render().to_string();
                    let lines: Vec<&str> = text
                        .lines()
                        .filter(|l| !l.trim().is_empty())
                        .map(|l| l.trim_start_matches("error: "))
                        .collect();
                    Err(CliError::Usage(if lines.is_empty() {
                        "invalid arguments (see --help)".to_owned()
                    } else {
                        lines.join("\n")
                    }))
                }
            };
        }
    };
    run(cli)
}
