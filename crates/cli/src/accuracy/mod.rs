//! `cohesion accuracy`: the speed-against-error report of the capillary models.
//!
//! - [`measure`]: errors against the exact solvers on the grid, times per evaluation;
//! - [`report`]: the report (text, JSON, CSV) and its Pareto plot;
//! - [`constant_radius`]: the constant-radius models against the exact constant-pressure family;
//! - [`region_map`]: the measured region map of `--model auto`.

mod constant_radius;
mod measure;
mod region_map;
mod report;

use crate::error::CliError;
use crate::output::Format;
use clap::Args;
use cohesion_forces::CapillaryModel;
use cohesion_forces::capillary::accuracy::{FamilySpec, KelvinSpec, PointError, Regime};
use cohesion_forces::capillary::model::CapillaryModelKind;
use std::path::PathBuf;
use std::time::Instant;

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

pub(crate) struct Row {
    pub(crate) model: &'static str,
    /// The exact solution the model is measured against.
    pub(crate) reference: &'static str,
    pub(crate) regime: String,
    pub(crate) answered: usize,
    pub(crate) refused: usize,
    pub(crate) median: f64,
    pub(crate) max: f64,
}

pub(crate) fn summarise(points: &[&PointError]) -> (usize, usize, f64, f64) {
    let errs: Vec<f64> = points.iter().filter_map(|p| p.relative_error).collect();
    let (answered, median, max) = summarise_errors(errs);
    (answered, points.len() - answered, median, max)
}

/// (count, median, max) of relative errors.
pub(crate) fn summarise_errors(mut errs: Vec<f64>) -> (usize, f64, f64) {
    errs.sort_by(f64::total_cmp);
    let median = if errs.is_empty() {
        f64::NAN
    } else if errs.len() % 2 == 1 {
        errs[errs.len() / 2]
    } else {
        0.5 * (errs[errs.len() / 2 - 1] + errs[errs.len() / 2])
    };
    (errs.len(), median, errs.last().copied().unwrap_or(f64::NAN))
}

/// Median time per force evaluation (ns) of `model` over the given points.
pub(crate) fn time_per_evaluation_ns(
    model: CapillaryModelKind,
    points: &[(FamilySpec, f64)],
    repeats: usize,
) -> f64 {
    let bridges: Vec<_> = points
        .iter()
        .filter_map(|(s, h)| s.bridge().ok().map(|b| (b, *h)))
        .collect();
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        let start = Instant::now();
        let mut sink = 0.0;
        for (b, h) in &bridges {
            if let Ok(f) = model.force(b, *h) {
                sink += f.force_n;
            }
        }
        let ns = start.elapsed().as_nanos() as f64 / bridges.len().max(1) as f64;
        std::hint::black_box(sink);
        best = best.min(ns);
    }
    best
}

/// A family whose exact solution failed: geometry, the family parameter, θ, and the solver.
pub(crate) struct Failed {
    pub(crate) geometry: &'static str,
    pub(crate) parameter: String,
    pub(crate) theta_deg: f64,
    pub(crate) solver: &'static str,
}

impl Failed {
    pub(crate) fn volume(s: &FamilySpec, solver: &'static str) -> Self {
        Self {
            geometry: s.geometry,
            parameter: format!("V/R*^3 = {:e}", s.volume_ratio),
            theta_deg: s.theta_deg,
            solver,
        }
    }

    pub(crate) fn kelvin(s: &KelvinSpec) -> Self {
        Self {
            geometry: s.geometry,
            parameter: format!("|r_K|/R1 = {:e}", s.kelvin_ratio),
            theta_deg: s.theta_deg,
            solver: "young-laplace-constant-pressure",
        }
    }
}

/// Runs `accuracy`.
pub fn run(a: AccuracyArgs) -> Result<(), CliError> {
    let pool = crate::threads::pool(a.threads)?;
    if let Some(path) = &a.region_map {
        return region_map::write_region_map(path, &pool);
    }
    let measured = measure::measure(&pool);
    report::write(&measured, a.format, a.output.as_deref())?;
    if let Some(path) = &a.plot {
        report::write_plot(&measured, path)?;
    }
    Ok(())
}
