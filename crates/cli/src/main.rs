//! The `cohesion` command: interparticle forces and the strength of cohesive powders.
//!
//! Exit codes: 0 success, 2 invalid input (one line on stderr naming the parameter), 1 any other
//! failure. Results go to stdout or `--output FILE` (written atomically).

mod accuracy;
mod error;
mod fit;
mod force;
mod output;
mod packing_cmd;
mod plot;
mod profile;
mod rows;
mod scene_file;
mod shear_test;
mod strength;
mod sweep;
mod threads;

use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
use error::CliError;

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
    Merge(sweep::MergeArgs),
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
}

fn run(cli: Cli) -> Result<(), CliError> {
    match cli.command {
        Command::Force(f) => force::run(f),
        Command::Strength(a) => strength::run(a),
        Command::Sweep(a) => sweep::run(a),
        Command::Merge(a) => sweep::merge(a),
        Command::Fit(f) => fit::run(f),
        Command::ShearTest(a) => shear_test::run(a),
        Command::Pack(a) => packing_cmd::pack(a),
        Command::Contacts(a) => packing_cmd::contacts(a),
        Command::Accuracy(a) => accuracy::run(a),
        Command::Profile(p) => profile::run(p),
        Command::Mixture(a) => packing_cmd::mixture(a),
    }
}

/// The command line with negative numbers accepted as values everywhere (`--speed-m-s -1e-4`,
/// and `--r1-m -1` reaching the range check that names the parameter).
fn command() -> clap::Command {
    fn walk(c: clap::Command) -> clap::Command {
        c.mut_args(|a| {
            if a.get_action().takes_values() {
                a.allow_negative_numbers(true)
            } else {
                a
            }
        })
        .mut_subcommands(walk)
    }
    walk(Cli::command())
}

fn main() {
    let parsed = command()
        .try_get_matches()
        .and_then(|m| Cli::from_arg_matches(&m));
    let cli = match parsed {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            match e.kind() {
                ErrorKind::DisplayHelp
                | ErrorKind::DisplayVersion
                | ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    let _ = e.print();
                    std::process::exit(
                        if e.kind() == ErrorKind::DisplayVersion
                            || e.kind() == ErrorKind::DisplayHelp
                        {
                            0
                        } else {
                            2
                        },
                    );
                }
                _ => {
                    let text = e.render().to_string();
                    let first = text
                        .lines()
                        .find(|l| !l.trim().is_empty())
                        .unwrap_or("invalid arguments")
                        .trim_start_matches("error: ");
                    eprintln!("cohesion: {first} (see --help)");
                    std::process::exit(2);
                }
            }
        }
    };
    match run(cli) {
        Ok(()) => {}
        Err(CliError::BrokenPipe) => {}
        Err(e) => {
            eprintln!("cohesion: {e}");
            std::process::exit(e.exit_code());
        }
    }
}
