//! `cohesion dem`: driving the DEM engine LIGGGHTS.
//!
//! - [`engine`]: finding and running LIGGGHTS (MPI through mpirun);
//! - [`pair`]: the two-sphere pull-off deck of `easo/capillary/viscous`;
//! - [`pair_compare`]: its force curve beside ours.

mod engine;
mod pair;
mod pair_compare;

use crate::error::CliError;
use clap::Subcommand;

pub use pair::DemPairArgs;

/// `cohesion dem ...`.
#[derive(Debug, Subcommand)]
pub enum DemCommand {
    /// Two spheres with a liquid bridge pulled apart in LIGGGHTS (easo/capillary/viscous),
    /// the engine's force against `--model soulie` and the exact solution.
    Pair(DemPairArgs),
}

/// Runs a `dem` command.
pub fn run(command: DemCommand) -> Result<(), CliError> {
    match command {
        DemCommand::Pair(a) => pair::run(a),
    }
}
