//! `cohesion fit`: calibrate model parameters against measurements.
//!
//! - `fit perc`: n_l (and friction coefficients) from measured f_c; [`single`] and [`joint`]
//!   write the reports;
//! - `fit afm` ([`afm`]): bridge volume and surface tension from an AFM force curve.

mod afm;
mod joint;
mod single;

pub use afm::FitAfmArgs;

use crate::error::CliError;
use crate::input::{Schema, for_each_csv_row};
use crate::output::Format;
use crate::scene_file::{load_scene, scene_error};
use clap::{Args, Subcommand};
use cohesion_perc::calibrate::{FitParameter, Point, Weighting, fit_parameters, fit_shear_layers};
use std::path::PathBuf;

/// What to fit.
#[derive(Debug, Subcommand)]
pub enum FitCommand {
    /// Fit the shear-layer count n_l (and friction coefficients) to measured (scene keys,
    /// fc_pa) points.
    Perc(FitPercArgs),
    /// Fit bridge volume (and surface tension) to a retracting AFM force curve.
    Afm(FitAfmArgs),
}

/// `cohesion fit perc DATA.csv [SCENE.toml]`.
#[derive(Debug, Args)]
pub struct FitPercArgs {
    /// Measured points: columns named by numeric scene keys (e.g. binder.mass_fraction), plus
    /// fc_pa; or the CSV output of `cohesion shear-test`.
    pub data: PathBuf,
    /// Scene giving everything the data does not vary (default: the embedded default scene).
    pub scene: Option<PathBuf>,
    /// Parameters to fit, comma-separated: shear_layers (alone, as by default) or with
    /// friction_wet and/or friction_dry (a joint fit: f_c is linear in n_l·p and n_l·p·µ).
    #[arg(long, value_delimiter = ',', default_value = "shear_layers")]
    pub parameters: Vec<String>,
    /// Residual weighting.
    #[arg(long, value_enum, default_value_t = WeightingArg::Relative)]
    pub weighting: WeightingArg,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Write the result to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// `--weighting`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum WeightingArg {
    /// Relative residuals.
    Relative,
    /// Absolute residuals (Pa).
    Absolute,
}

/// Runs `fit`.
pub fn run(command: FitCommand) -> Result<(), CliError> {
    let a = match command {
        FitCommand::Perc(a) => a,
        FitCommand::Afm(a) => return afm::fit_afm(a),
    };
    let scene = load_scene(a.scene.as_deref())?;
    let points = read_points(&a)?;
    let weighting = match a.weighting {
        WeightingArg::Relative => Weighting::Relative,
        WeightingArg::Absolute => Weighting::Absolute,
    };
    let parameters = a
        .parameters
        .iter()
        .map(|p| FitParameter::from_name(p.trim()))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| CliError::input(e.to_string()))?;
    let data = a.data.display().to_string();
    let (warnings, format) = if parameters == [FitParameter::ShearLayers] {
        let fit =
            fit_shear_layers(&scene, &points, weighting).map_err(|e| scene_error(&data, e))?;
        single::write(&fit, a.format, a.output.as_deref())?;
        (fit.warnings, a.format)
    } else {
        let fit = fit_parameters(&scene, &points, &parameters, weighting)
            .map_err(|e| scene_error(&data, e))?;
        joint::write(&fit, a.format, a.output.as_deref())?;
        (fit.warnings, a.format)
    };
    if format != Format::Text {
        for s in &warnings {
            eprintln!("cohesion: warning: {s}");
        }
    }
    Ok(())
}

/// The measured points of `DATA.csv`: scene keys and fc_pa, or `shear-test` output.
fn read_points(a: &FitPercArgs) -> Result<Vec<Point>, CliError> {
    use cohesion_perc::calibrate::columns::{SHEAR_TEST_COLUMNS, point_key, point_keys};
    let mut points: Vec<Point> = Vec::new();
    // Either measured points (numeric scene keys and fc_pa) or `shear-test --format csv`
    // output, whose yield locus angle and σ₁ set each consolidation's stress state.
    let mut optional = point_keys();
    optional.extend(SHEAR_TEST_COLUMNS.iter().filter(|c| **c != "fc_pa"));
    let schema = Schema {
        required: &["fc_pa"],
        optional: &optional,
    };
    for_each_csv_row(&a.data, &schema, |row| {
        let shear_test = row.has_column("consolidation_id");
        let mut values = Vec::new();
        for column in row.header().names().filter(|c| *c != "fc_pa") {
            let key = point_key(column, shear_test)
                .map_err(|e| CliError::input(format!("{}: {e}", a.data.display())))?;
            if let Some(key) = key {
                values.push((key.to_owned(), row.number(column)?));
            }
        }
        points.push((values, row.number("fc_pa")?));
        Ok(())
    })?;
    Ok(points)
}

fn write_points_and_warnings(
    w: &mut dyn std::io::Write,
    predicted_pa: &[f64],
    relative_residuals: &[f64],
    warnings: &[String],
) -> Result<(), CliError> {
    let io = |e| CliError::io("output", e);
    for (i, (p, r)) in predicted_pa.iter().zip(relative_residuals).enumerate() {
        writeln!(
            w,
            "  point {:>3}: predicted {p:.4e} Pa, residual {:+.2} %",
            i + 1,
            100.0 * r
        )
        .map_err(io)?;
    }
    if !warnings.is_empty() {
        writeln!(w, "Warnings:").map_err(io)?;
        for s in warnings {
            writeln!(w, "  - {s}").map_err(io)?;
        }
    }
    Ok(())
}
