//! `cohesion dem run DIR --np K`: runs a deck written by `dem deck` in LIGGGHTS (through
//! `mpirun` for K > 1), shows its progress, stops it cleanly on Ctrl-C, and reads the last frame:
//! the contact statistics and, with `--strength`, the scene's f_c from the measured packing.
//!
//! - [`progress`]: the engine's thermo output as progress;
//! - [`report`]: the last frame read into the report.

mod progress;
mod report;

use super::deck::{DECK_FILE, FINAL_DUMP, PLAN_FILE};
use super::engine::{engine_command, find_liggghts, find_mpirun, last_error_line, mpi_command};
use crate::error::CliError;
use clap::{Args, ValueEnum};
use progress::{Progress, Thermo, deck_message};
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::Stdio;

/// Most MPI ranks `--np` takes.
const MAX_RANKS: usize = 4096;

/// The report's formats.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RunFormat {
    /// Lines for a person.
    Text,
    /// One JSON object.
    Json,
}

/// `cohesion dem run`.
#[derive(Debug, Args)]
pub struct DemRunArgs {
    /// Directory written by `cohesion dem deck` (in.cohesion, deck.json, scene.toml); the
    /// engine's output and dumps stay there.
    pub dir: PathBuf,
    /// MPI ranks (one per core; LIGGGHTS splits the box among them).
    #[arg(long, default_value_t = 1)]
    pub np: usize,
    /// The LIGGGHTS executable (default: `liggghts` on PATH).
    #[arg(long, value_name = "PATH")]
    pub liggghts: Option<PathBuf>,
    /// Also the scene's unconfined yield strength from the measured partial coordination
    /// numbers of the last frame.
    #[arg(long)]
    pub strength: bool,
    /// Output format of the report.
    #[arg(long, value_enum, default_value_t = RunFormat::Text)]
    pub format: RunFormat,
    /// Write the report to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// What the engine's run left: its last thermo row, its messages, its version, its time.
pub struct EngineRun {
    /// The last thermo row.
    pub last: Option<progress::ThermoRow>,
    /// The deck's `cohesion-deck:` messages.
    pub messages: Vec<String>,
    /// The engine's version line.
    pub version: String,
    /// Wall-clock seconds of the run.
    pub wall_time_s: f64,
}

/// The plan's numbers `dem run` needs.
#[derive(Debug, serde::Deserialize)]
pub struct PlanSummary {
    /// Spheres asked for.
    pub n: usize,
    /// The settings (the target pressure).
    pub settings: PlanSettings,
}

/// The settings of the plan `dem run` needs.
#[derive(Debug, serde::Deserialize)]
pub struct PlanSettings {
    /// Target pressure.
    pub pressure_pa: PlanValue,
    /// Sliding friction coefficient (which spheres carry load: the backbone rule).
    pub friction: PlanValue,
}

/// A resolved value of the plan.
#[derive(Debug, serde::Deserialize)]
pub struct PlanValue {
    /// The value.
    pub value: f64,
}

/// Checks DIR and reads its plan.
fn read_plan(dir: &Path) -> Result<PlanSummary, CliError> {
    if !dir.join(DECK_FILE).is_file() {
        return Err(CliError::input(format!(
            "{}: no {DECK_FILE} there; write the deck first with `cohesion dem deck SCENE.toml --n N --output {}`",
            dir.display(),
            dir.display()
        )));
    }
    let path = dir.join(PLAN_FILE);
    let text =
        std::fs::read_to_string(&path).map_err(|e| CliError::io(&path.display().to_string(), e))?;
    serde_json::from_str(&text).map_err(|e| {
        CliError::input(format!(
            "{}: not the plan of `cohesion dem deck` ({e}); write the deck again",
            path.display()
        ))
    })
}

/// Runs `dem run`.
pub fn run(a: DemRunArgs) -> Result<(), CliError> {
    if !(1..=MAX_RANKS).contains(&a.np) {
        return Err(CliError::input(format!(
            "--np = {} is out of range: must be in [1, {MAX_RANKS}]",
            a.np
        )));
    }
    let plan = read_plan(&a.dir)?;
    let liggghts = find_liggghts(a.liggghts.as_deref())?;
    let cores = std::thread::available_parallelism().map_or(1, usize::from);
    let cmd = if a.np == 1 {
        engine_command(&liggghts, &a.dir, DECK_FILE)
    } else {
        if a.np > cores {
            eprintln!(
                "cohesion: warning: --np {} is more ranks than this machine's {cores} cores: they share the cores, which is slower than --np {cores}",
                a.np
            );
        }
        mpi_command(&find_mpirun()?, &liggghts, a.np, &a.dir, DECK_FILE)
    };
    // A stale last frame must never be read as this run's.
    let final_dump = a.dir.join(FINAL_DUMP);
    match std::fs::remove_file(&final_dump) {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => return Err(CliError::io(&final_dump.display().to_string(), e)),
    }
    let engine = run_engine(cmd, &a.dir, plan.settings.pressure_pa.value)?;
    if !final_dump.is_file() {
        return Err(CliError::Failure(format!(
            "LIGGGHTS ended without writing {} (see {})",
            final_dump.display(),
            a.dir.join("screen.liggghts").display()
        )));
    }
    let report = report::DemRunReport::new(&a, &plan, &engine)?;
    report.write(&a)
}

/// Runs the engine to its end with progress on stderr, its output kept in DIR.
fn run_engine(
    mut cmd: std::process::Command,
    dir: &Path,
    target_pressure_pa: f64,
) -> Result<EngineRun, CliError> {
    let screen_path = dir.join("screen.liggghts");
    let err_path = dir.join("stderr.liggghts");
    let io = |p: &Path, e| CliError::io(&p.display().to_string(), e);
    let mut screen = std::io::BufWriter::new(
        std::fs::File::create(&screen_path).map_err(|e| io(&screen_path, e))?,
    );
    let err_file = std::fs::File::create(&err_path).map_err(|e| io(&err_path, e))?;
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(err_file)
        .stdin(Stdio::null())
        .spawn()
        .map_err(|e| CliError::Failure(format!("LIGGGHTS could not be started: {e}")))?;
    crate::engine_process::running(child.id());
    let mut progress = Progress::new(target_pressure_pa);
    let mut thermo = Thermo::default();
    let mut messages = Vec::new();
    let mut version = String::new();
    if let Some(out) = child.stdout.take() {
        for line in BufReader::new(out).lines() {
            let Ok(line) = line else { break };
            let _ = writeln!(screen, "{line}");
            if version.is_empty() && line.starts_with("LIGGGHTS (Version") {
                version = line.trim().to_owned();
            }
            if let Some(m) = deck_message(&line) {
                progress.message(m);
                messages.push(m.to_owned());
            } else if let Some(row) = thermo.read_line(&line) {
                progress.row(&row);
            }
        }
    }
    let status = child.wait();
    let stopped = crate::engine_process::finished();
    let _ = screen.flush();
    let status = status.map_err(|e| CliError::Failure(format!("LIGGGHTS: {e}")))?;
    let step = thermo.last.map_or(0, |r| r.step);
    if stopped {
        return Err(CliError::Interrupted(format!(
            "LIGGGHTS stopped by a signal at step {step}; its snapshots so far are in {}",
            dir.join("dump.packing").display()
        )));
    }
    if !status.success() {
        let text = std::fs::read_to_string(&screen_path).unwrap_or_default()
            + &std::fs::read_to_string(&err_path).unwrap_or_default();
        return Err(CliError::Failure(format!(
            "LIGGGHTS failed ({status}) at step {step}: {} ({})",
            last_error_line(&text),
            screen_path.display()
        )));
    }
    Ok(EngineRun {
        last: thermo.last,
        messages,
        version,
        wall_time_s: progress.elapsed_s(),
    })
}
