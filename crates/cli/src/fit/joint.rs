//! The report of a joint fit (n_l with friction coefficients): text, JSON, CSV (one row per
//! parameter, with its correlation to each fitted parameter).

use crate::error::CliError;
use crate::output::{Format, RecordWriter, Sink, Value, write_json_pretty};
use cohesion_perc::calibrate::JointFit;
use std::path::Path;

/// Writes `fit` in `format` to `output` (stdout when absent).
pub(super) fn write(fit: &JointFit, format: Format, output: Option<&Path>) -> Result<(), CliError> {
    let mut sink = Sink::open(output)?;
    let w = sink.writer();
    match format {
        Format::Json => write_json_pretty(w, fit)?,
        Format::Csv => {
            let mut columns: Vec<String> = [
                "parameter",
                "value",
                "standard_error",
                "ci_low",
                "ci_high",
                "confidence",
                "rupture_probability",
                "points",
                "r_squared",
            ]
            .map(String::from)
            .to_vec();
            columns.extend(
                fit.parameters
                    .iter()
                    .map(|p| format!("correlation_{}", p.parameter)),
            );
            let mut out = RecordWriter::new(&mut *w, Format::Csv, columns, true)?;
            for (p, corr) in fit.parameters.iter().zip(&fit.correlation) {
                let mut row = vec![
                    Value::Str(p.parameter.to_owned()),
                    Value::Num(p.value),
                    Value::Num(p.standard_error),
                    Value::Num(p.ci_low),
                    Value::Num(p.ci_high),
                    Value::Num(fit.confidence),
                    Value::Num(fit.rupture_probability),
                    Value::Int(fit.points as i64),
                    Value::Num(fit.r_squared),
                ];
                row.extend(corr.iter().map(|c| Value::Num(*c)));
                out.write(&row)?;
            }
            out.finish()?;
        }
        Format::Text => write_text(w, fit)?,
    }
    sink.finish()
}

fn write_text(w: &mut dyn std::io::Write, fit: &JointFit) -> Result<(), CliError> {
    let io = |e| CliError::io("output", e);
    writeln!(
        w,
        "Joint fit of {} parameters, {} points, R² = {:.4} (at rupture probability p = {})",
        fit.parameters.len(),
        fit.points,
        fit.r_squared,
        fit.rupture_probability
    )
    .map_err(io)?;
    for p in &fit.parameters {
        writeln!(
            w,
            "  {:<13} = {:.5} ± {:.5} (standard error), {:.0} % interval [{:.5}, {:.5}]",
            p.parameter,
            p.value,
            p.standard_error,
            100.0 * fit.confidence,
            p.ci_low,
            p.ci_high
        )
        .map_err(io)?;
    }
    writeln!(w, "Correlation of the estimates:").map_err(io)?;
    for (p, row) in fit.parameters.iter().zip(&fit.correlation) {
        let cells: Vec<String> = row.iter().map(|c| format!("{c:+.3}")).collect();
        writeln!(w, "  {:<13} {}", p.parameter, cells.join("  ")).map_err(io)?;
    }
    super::write_points_and_warnings(w, &fit.predicted_pa, &fit.relative_residuals, &fit.warnings)?;
    Ok(())
}
