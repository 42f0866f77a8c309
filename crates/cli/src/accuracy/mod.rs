//! `cohesion accuracy`: the speed-against-error report of the capillary models.
//!
//! The measurement is the library's (`cohesion_forces::capillary::accuracy_measure`: errors
//! against the exact solvers on the grid, times per evaluation); here:
//! - [`report`]: the report (text, JSON, CSV) and its Pareto plot;
//! - [`region_map`]: the measured region map of `--model auto`.

mod region_map;
mod report;

use crate::error::CliError;
use crate::output::Format;
use clap::Args;
use cohesion_forces::CapillaryModel;
use cohesion_forces::capillary::accuracy::FamilySpec;
use std::path::PathBuf;

/// `cohesion accuracy`.
#[derive(Debug, Args)]
pub struct AccuracyArgs {
    /// Draw median error against time per evaluation (a Pareto chart) into an SVG file.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Output format (text is a Markdown table).
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Write the report to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Worker threads for the exact solutions (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Instead of the report, measure the region map of `--model auto` and write it as CSV
    /// (the committed map is crates/forces/data/auto_region_map.csv).
    #[arg(long, value_name = "FILE.csv")]
    pub region_map: Option<PathBuf>,
}

/// Runs `accuracy`.
pub fn run(a: AccuracyArgs) -> Result<(), CliError> {
    let pool = crate::threads::pool(a.threads)?;
    if let Some(path) = &a.region_map {
        return region_map::write_region_map(path, &pool);
    }
    let measured = pool.install(cohesion_forces::capillary::accuracy_measure::measure);
    report::write(&measured, a.format, a.output.as_deref())?;
    if let Some(path) = &a.plot {
        report::write_plot(&measured, path)?;
    }
    Ok(())
}
