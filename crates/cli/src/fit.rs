//! `cohesion fit perc`: calibrate n_l against measured strengths.

use crate::error::CliError;
use crate::output::{Format, Sink, write_json_pretty};
use crate::rows::for_each_csv_row;
use crate::scene_file::{load_scene, scene_error};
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
    for_each_csv_row(&a.curve, &["separation_m", "force_n"], |row| {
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
            writeln!(w, "model,volume_m3,volume_ci_low_m3,volume_ci_high_m3,surface_tension_n_m,surface_tension_ci_low_n_m,surface_tension_ci_high_n_m,rms_residual_n,points").map_err(io)?;
            writeln!(
                w,
                "{},{:?},{:?},{:?},{:?},{:?},{:?},{:?},{}",
                fit.model,
                fit.volume_m3,
                fit.volume_ci_m3[0],
                fit.volume_ci_m3[1],
                fit.surface_tension_n_m,
                fit.surface_tension_ci_n_m[0],
                fit.surface_tension_ci_n_m[1],
                fit.rms_residual_n,
                fit.points
            )
            .map_err(io)?;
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
    let mut header_checked = false;
    for_each_csv_row(&a.data, &["fc_pa"], |row| {
        // `cohesion shear-test --format csv` output: each consolidation is a point whose yield
        // locus angle and σ₁ set the scene's stress state.
        let shear_test = row.header().iter().any(|h| h == "consolidation_id");
        let keys: Vec<String> = row
            .header()
            .iter()
            .filter(|h| h.as_str() != "fc_pa")
            .filter(|h| !shear_test || SHEAR_TEST_KEYS.iter().any(|(col, _)| col == h))
            .cloned()
            .collect();
        if !header_checked && !shear_test {
            for k in &keys {
                if !(Scene::NUMERIC_KEYS.contains(&k.as_str())
                    || k == "particles.fines_mass_fraction")
                {
                    return Err(CliError::input(format!(
                        "{}: line 1: column '{k}' is not a numeric scene key (or fc_pa)",
                        a.data.display()
                    )));
                }
            }
            header_checked = true;
        }
        let mut values = Vec::with_capacity(keys.len());
        for k in keys {
            let v = row.number(&k)?;
            let key = SHEAR_TEST_KEYS
                .iter()
                .find(|(col, _)| *col == k)
                .filter(|_| shear_test)
                .map_or(k.clone(), |(_, key)| (*key).to_owned());
            values.push((key, v));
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
            writeln!(w, "shear_layers,standard_error,ci_low,ci_high,confidence,rupture_probability,points,r_squared").map_err(io)?;
            writeln!(
                w,
                "{:?},{:?},{:?},{:?},{:?},{:?},{},{:?}",
                fit.shear_layers,
                fit.standard_error,
                fit.ci_low,
                fit.ci_high,
                fit.confidence,
                fit.rupture_probability,
                fit.points,
                fit.r_squared
            )
            .map_err(io)?;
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
        }
    }
    sink.finish()
}
