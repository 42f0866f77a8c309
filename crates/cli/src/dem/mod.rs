//! `cohesion dem`: driving the DEM engine LIGGGHTS.
//!
//! - [`deck`]: the packing deck of a scene;
//! - [`engine`]: finding and running LIGGGHTS (MPI through mpirun);
//! - [`engine_law`]: what the engine's bridge law does with its inputs;
//! - [`pair`]: the two-sphere pull-off deck of `easo/capillary/viscous`;
//! - [`pair_compare`]: its force curve beside ours;
//! - [`run`]: running a deck and reading its last frame.

mod deck;
mod engine;
mod engine_law;
mod pair;
mod pair_compare;
mod run;

use crate::error::CliError;
use clap::Subcommand;

pub use deck::DemDeckArgs;
pub use pair::DemPairArgs;
pub use run::DemRunArgs;

/// `cohesion dem ...`.
#[derive(Debug, Subcommand)]
pub enum DemCommand {
    /// Two spheres with a liquid bridge pulled apart in LIGGGHTS (easo/capillary/viscous),
    /// the engine's force against `--model soulie` and the exact solution.
    Pair(DemPairArgs),
    /// A LIGGGHTS deck for a frictional (and, with a binder, cohesive) jammed packing of a
    /// scene's particles: insertion, compression to a target pressure, relaxation, final dump.
    Deck(DemDeckArgs),
    /// Runs a deck of `dem deck` in LIGGGHTS (mpirun for --np above 1) with progress, and
    /// reads its last frame: contact statistics and, with --strength, the scene's f_c.
    Run(DemRunArgs),
}

/// Runs a `dem` command.
pub fn run(command: DemCommand) -> Result<(), CliError> {
    match command {
        DemCommand::Pair(a) => pair::run(a),
        DemCommand::Deck(a) => deck::run(a),
        DemCommand::Run(a) => run::run(a),
    }
}
