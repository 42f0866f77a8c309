//! The report of a one-parameter fit (n_l): text, JSON, CSV.

use crate::error::CliError;
use crate::output::{Format, RecordWriter, Sink, Value, write_json_pretty};
use cohesion_perc::calibrate::PercFit;
use std::path::Path;

/// Writes `fit` in `format` to `output` (stdout when absent).
pub(super) fn write(fit: &PercFit, format: Format, output: Option<&Path>) -> Result<(), CliError> {
    let mut sink = Sink::open(output)?;
    let w = sink.writer();
    let io = |e| CliError::io("output", e);
    match format {
        Format::Json => write_json_pretty(w, fit)?,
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
            super::write_points_and_warnings(
                w,
                &fit.predicted_pa,
                &fit.relative_residuals,
                &fit.warnings,
            )?;
        }
    }
    sink.finish()
}
