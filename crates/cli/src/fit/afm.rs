//! `cohesion fit afm`: bridge volume (and surface tension) from a retracting AFM force curve.

use crate::error::CliError;
use crate::input::{Schema, for_each_csv_row};
use crate::output::{Format, RecordWriter, Sink, Value, write_json_pretty};
use crate::scene_file::scene_error;
use clap::Args;
use std::path::PathBuf;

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

pub(super) fn fit_afm(a: FitAfmArgs) -> Result<(), CliError> {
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
    write(&fit, a.format, a.output.as_deref())
}

/// Writes the fitted bridge in `format` to `output` (stdout when absent).
fn write(
    fit: &cohesion_perc::afm_fit::AfmFit,
    format: Format,
    output: Option<&std::path::Path>,
) -> Result<(), CliError> {
    let mut sink = Sink::open(output)?;
    let w = sink.writer();
    let io = |e| CliError::io("output", e);
    match format {
        Format::Json => write_json_pretty(w, fit)?,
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
