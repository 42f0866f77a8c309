//! `cohesion fit perc`: calibrate n_l against measured strengths.

use crate::error::CliError;
use crate::input::{Schema, for_each_csv_row};
use crate::output::{Format, RecordWriter, Sink, Value, write_json_pretty};
use crate::scene_file::{load_scene, scene_error};
use crate::shear_test::SHEAR_TEST_OUT;
use clap::{Args, Subcommand};
use cohesion_perc::calibrate::{Weighting, fit_shear_layers};
use cohesion_perc::scene::Scene;
use std::path::PathBuf;

/// Columns of `cohesion shear-test --format csv` that set scene keys.
const SHEAR_TEST_KEYS: [(&str, &str); 2] = [
    ("yield_locus_angle_deg", "stress.yield_locus_angle_deg"),
    ("sigma1_pa", "stress.major_principal_stress_pa"),
];

/// What to fit.
#[derive(Debug, Subcommand)]
pub enum FitCommand {
    /// Fit the shear-layer count n_l to measured (scene keys, fc_pa) points.
    Perc(FitPercArgs),
    /// Fit bridge volume (and surface tension) to a retracting AFM force curve.
    Afm(FitAfmArgs),
}

/// `cohesion fit afm CURVE.csv`.
#[derive(Debug, Args)]
pub struct FitAfmArgs {
    /// Force curve: columns separation_m,force_n (attractive positive).
    pub curve: PathBuf,
    /// sphere-plane (colloid probe on a flat) or sphere-sphere.
    #[arg(long, default_value = "sphere-plane")]
    pub geometry: String,
    /// Probe (sphere) radius (m).
    #[arg(long = "radius-m", visible_alias = "radius")]
    pub radius_m: f64,
    /// Second sphere radius (m), for sphere-sphere.
    #[arg(long = "r2-m")]
    pub r2_m: Option<f64>,
    /// Contact angle (degrees).
    #[arg(long = "contact-angle-deg")]
    pub contact_angle_deg: f64,
    /// Surface tension (N/m); fitted when absent.
    #[arg(long = "surface-tension-n-m")]
    pub surface_tension_n_m: Option<f64>,
    /// Capillary model of the fit.
    #[arg(long, default_value = "rabinovich")]
    pub model: String,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Write the result to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

fn fit_afm(a: FitAfmArgs) -> Result<(), CliError> {
    use cohesion_forces::capillary::model::CapillaryModelKind;
    use cohesion_forces::{ContactAngle, Geometry};
    let geometry = match a.geometry.as_str() {
        "sphere-plane" => Geometry::sphere_plane(a.radius_m)?,
        "sphere-sphere" => Geometry::sphere_sphere(
            a.radius_m,
            a.r2_m
                .ok_or_else(|| CliError::input("--r2-m is required for sphere-sphere"))?,
        )?,
        other => {
            return Err(CliError::input(format!(
                "--geometry = '{other}' is not valid: must be sphere-plane or sphere-sphere"
            )));
        }
    };
    let theta = ContactAngle::from_degrees(a.contact_angle_deg)?;
    if let Some(g) = a.surface_tension_n_m
        && !(g.is_finite() && g > 0.0)
    {
        return Err(CliError::input(format!(
            "--surface-tension-n-m = {g} is out of range: must be > 0"
        )));
    }
    let model = CapillaryModelKind::from_name(&a.model)
        .map_err(|e| CliError::input(format!("--model: {e}")))?;
    let mut points = Vec::new();
    let schema = Schema {
        required: &["separation_m", "force_n"],
        optional: &[],
    };
    for_each_csv_row(&a.curve, &schema, |row| {
        points.push((row.number("separation_m")?, row.number("force_n")?));
        Ok(())
    })?;
    let fit = cohesion_perc::afm_fit::fit_afm_curve(
        geometry,
        theta,
        model,
        a.surface_tension_n_m,
        &points,
    )
    .map_err(|e| scene_error(&a.curve.display().to_string(), e))?;
    let mut sink = Sink::open(a.output.as_deref())?;
    let w = sink.writer();
    let io = |e| CliError::io("output", e);
    match a.format {
        Format::Json => write_json_pretty(w, &fit)?,
        Format::Csv => {
            let columns = [
                "model",
                "volume_m3",
                "volume_ci_low_m3",
                "volume_ci_high_m3",
                "surface_tension_n_m",
                "surface_tension_ci_low_n_m",
                "surface_tension_ci_high_n_m",
                "rms_residual_n",
                "points",
            ];
            let mut out = RecordWriter::new(&mut *w, Format::Csv, columns, true)?;
            out.write(&[
                Value::Str(fit.model.to_string()),
                Value::Num(fit.volume_m3),
                Value::Num(fit.volume_ci_m3[0]),
                Value::Num(fit.volume_ci_m3[1]),
                Value::Num(fit.surface_tension_n_m),
                Value::Num(fit.surface_tension_ci_n_m[0]),
                Value::Num(fit.surface_tension_ci_n_m[1]),
                Value::Num(fit.rms_residual_n),
                Value::Int(fit.points as i64),
            ])?;
            out.finish()?;
        }
        Format::Text => {
            writeln!(
                w,
                "Bridge volume  {:.4e} m3 (95 % CI {:.4e} … {:.4e}), model {}",
                fit.volume_m3, fit.volume_ci_m3[0], fit.volume_ci_m3[1], fit.model
            )
            .map_err(io)?;
            if fit.surface_tension_fitted {
                writeln!(
                    w,
                    "Surface tension {:.5} N/m (95 % CI {:.5} … {:.5})",
                    fit.surface_tension_n_m,
                    fit.surface_tension_ci_n_m[0],
                    fit.surface_tension_ci_n_m[1]
                )
                .map_err(io)?;
            } else {
                writeln!(
                    w,
                    "Surface tension {:.5} N/m (given)",
                    fit.surface_tension_n_m
                )
                .map_err(io)?;
            }
            writeln!(
                w,
                "rms residual   {:.3e} N over {} points",
                fit.rms_residual_n, fit.points
            )
            .map_err(io)?;
        }
    }
    sink.finish()
}

/// `cohesion fit perc DATA.csv [SCENE.toml]`.
#[derive(Debug, Args)]
pub struct FitPercArgs {
    /// Measured points: columns named by numeric scene keys (e.g. binder.mass_fraction), plus
    /// fc_pa; or the CSV output of `cohesion shear-test`.
    pub data: PathBuf,
    /// Scene giving everything the data does not vary (default: the embedded default scene).
    pub scene: Option<PathBuf>,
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
        FitCommand::Afm(a) => return fit_afm(a),
    };
    let scene = load_scene(a.scene.as_deref())?;
    let mut points: Vec<(Vec<(String, f64)>, f64)> = Vec::new();
    // Either measured points (numeric scene keys and fc_pa) or `shear-test --format csv`
    // output, whose yield locus angle and σ₁ set each consolidation's stress state.
    let mut scene_keys: Vec<&str> = Scene::NUMERIC_KEYS.to_vec();
    scene_keys.push("particles.fines_mass_fraction");
    let mut optional = scene_keys.clone();
    optional.extend(SHEAR_TEST_OUT.iter().filter(|c| **c != "fc_pa"));
    let schema = Schema {
        required: &["fc_pa"],
        optional: &optional,
    };
    for_each_csv_row(&a.data, &schema, |row| {
        let shear_test = row.has_column("consolidation_id");
        let mut values = Vec::new();
        for column in row.header().names().filter(|c| *c != "fc_pa") {
            let key = if shear_test {
                match SHEAR_TEST_KEYS.iter().find(|(col, _)| *col == column) {
                    Some((_, key)) => *key,
                    None if SHEAR_TEST_OUT.contains(&column) => continue,
                    None => {
                        return Err(CliError::input(format!(
                            "{}: column {column} cannot be mixed with shear-test output columns (consolidation_id, ...)",
                            a.data.display()
                        )));
                    }
                }
            } else if scene_keys.contains(&column) {
                column
            } else {
                return Err(CliError::input(format!(
                    "{}: column {column} is shear-test output, but the file has no consolidation_id column",
                    a.data.display()
                )));
            };
            values.push((key.to_owned(), row.number(column)?));
        }
        points.push((values, row.number("fc_pa")?));
        Ok(())
    })?;
    let weighting = match a.weighting {
        WeightingArg::Relative => Weighting::Relative,
        WeightingArg::Absolute => Weighting::Absolute,
    };
    let fit = fit_shear_layers(&scene, &points, weighting)
        .map_err(|e| scene_error(&a.data.display().to_string(), e))?;
    let mut sink = Sink::open(a.output.as_deref())?;
    let w = sink.writer();
    let io = |e| CliError::io("output", e);
    match a.format {
        Format::Json => write_json_pretty(w, &fit)?,
        Format::Csv => {
            let columns = [
                "shear_layers",
                "standard_error",
                "ci_low",
                "ci_high",
                "confidence",
                "rupture_probability",
                "points",
                "r_squared",
            ];
            let mut out = RecordWriter::new(&mut *w, Format::Csv, columns, true)?;
            out.write(&[
                Value::Num(fit.shear_layers),
                Value::Num(fit.standard_error),
                Value::Num(fit.ci_low),
                Value::Num(fit.ci_high),
                Value::Num(fit.confidence),
                Value::Num(fit.rupture_probability),
                Value::Int(fit.points as i64),
                Value::Num(fit.r_squared),
            ])?;
            out.finish()?;
        }
        Format::Text => {
            writeln!(
                w,
                "Shear-layer count n_l = {:.4} ± {:.4} (standard error)",
                fit.shear_layers, fit.standard_error
            )
            .map_err(io)?;
            writeln!(
                w,
                "  {:.0} % confidence interval [{:.4}, {:.4}], {} points, R² = {:.4}",
                100.0 * fit.confidence,
                fit.ci_low,
                fit.ci_high,
                fit.points,
                fit.r_squared
            )
            .map_err(io)?;
            writeln!(
                w,
                "  at rupture probability p = {} (only n_l·p is identifiable from strengths)",
                fit.rupture_probability
            )
            .map_err(io)?;
            for (i, (p, r)) in fit
                .predicted_pa
                .iter()
                .zip(&fit.relative_residuals)
                .enumerate()
            {
                writeln!(
                    w,
                    "  point {:>3}: predicted {p:.4e} Pa, residual {:+.2} %",
                    i + 1,
                    100.0 * r
                )
                .map_err(io)?;
            }
            if !fit.warnings.is_empty() {
                writeln!(w, "Warnings:").map_err(io)?;
                for s in &fit.warnings {
                    writeln!(w, "  - {s}").map_err(io)?;
                }
            }
        }
    }
    if a.format != Format::Text {
        for s in &fit.warnings {
            eprintln!("cohesion: warning: {s}");
        }
    }
    sink.finish()
}
