//! `cohesion dem deck`: a LIGGGHTS deck that makes a frictional (and, with a wetting binder,
//! cohesive) jammed packing of a scene's particles.
//!
//! - [`plan`]: every number of the deck, decided once;
//! - [`text`]: the deck written from the plan.

pub mod plan;
mod text;

use crate::error::CliError;
use crate::output::Sink;
use crate::scene_file::load_scene;
use clap::{Args, ValueEnum};
use plan::DeckPlan;
use std::path::{Path, PathBuf};

/// The deck's file in DIR.
pub const DECK_FILE: &str = "in.cohesion";
/// The plan, for `dem run`.
pub const PLAN_FILE: &str = "deck.json";
/// The scene, as the deck used it (classes inline), for `dem run --strength`.
pub const SCENE_FILE: &str = "scene.toml";
/// The last frame the deck writes.
pub const FINAL_DUMP: &str = "dump.final";

/// The DEM engines a deck can be written for.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Engine {
    /// LIGGGHTS-PUBLIC 3.8 (Debian package `liggghts`).
    Liggghts,
}

/// `cohesion dem deck`.
#[derive(Debug, Args)]
pub struct DemDeckArgs {
    /// Scene file (TOML); the embedded default scene when absent. Its `[dem]` table sets the
    /// contact mechanics and the target pressure (docs/liggghts.md).
    pub scene: Option<PathBuf>,
    /// The engine the deck is written for.
    #[arg(long, value_enum, default_value_t = Engine::Liggghts)]
    pub engine: Engine,
    /// Number of spheres.
    #[arg(long)]
    pub n: usize,
    /// Directory of the deck (in.cohesion), its plan (deck.json) and the scene (scene.toml);
    /// `dem run DIR` runs it there.
    #[arg(long, value_name = "DIR")]
    pub output: PathBuf,
}

/// Writes `text` to `dir/name` atomically.
fn write_file(dir: &Path, name: &str, text: &str) -> Result<(), CliError> {
    let mut sink = Sink::open(Some(&dir.join(name)))?;
    std::io::Write::write_all(sink.writer(), text.as_bytes()).map_err(|e| CliError::io(name, e))?;
    sink.finish()
}

/// Runs `dem deck`.
pub fn run(a: DemDeckArgs) -> Result<(), CliError> {
    let scene = load_scene(a.scene.as_deref())?;
    let name = a
        .scene
        .as_ref()
        .map_or("the default scene".to_owned(), |p| p.display().to_string());
    let plan = DeckPlan::new(&scene, a.n)?;
    // The scene as the deck used it: classes inline (a size-distribution file's discretisation
    // included), no packing file or packing tolerance (the run's dump takes their place).
    let mut own = scene.clone();
    own.particles.size_distribution_file = None;
    own.particles.size_distribution_classes = None;
    own.size_distribution = None;
    own.packing.contacts_file = None;
    own.packing.tolerance = None;
    own.measured_packing = None;
    own.packing_decision = None;
    let scene_toml = own
        .to_toml()
        .map_err(|e| crate::scene_file::scene_error(&name, e))?;
    let plan_json = serde_json::to_string_pretty(&plan)
        .map_err(|e| CliError::Failure(format!("the deck plan cannot be written: {e}")))?;
    std::fs::create_dir_all(&a.output)
        .map_err(|e| CliError::io(&a.output.display().to_string(), e))?;
    write_file(
        &a.output,
        SCENE_FILE,
        &format!("# The scene of {name} as `cohesion dem deck` used it.\n{scene_toml}"),
    )?;
    write_file(&a.output, PLAN_FILE, &(plan_json + "\n"))?;
    write_file(&a.output, DECK_FILE, &text::deck(&plan, &name))?;
    for w in &plan.warnings {
        eprintln!("cohesion: warning: {w}");
    }
    eprintln!(
        "cohesion: deck of {} spheres written to {}; run it with `cohesion dem run {} --np K`",
        plan.n,
        a.output.join(DECK_FILE).display(),
        a.output.display()
    );
    Ok(())
}
