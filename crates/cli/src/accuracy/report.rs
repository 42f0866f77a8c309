//! The accuracy report (Markdown text, JSON, CSV) and its Pareto chart.

use super::*;
use crate::output::{Sink, write_json_pretty};
use crate::plot::{AxisSpec, Series, line_plot};
use cohesion_forces::capillary::accuracy_measure::{Measured, Row};
use std::path::Path;

/// Writes the report in `format`.
pub(super) fn write(m: &Measured, format: Format, output: Option<&Path>) -> Result<(), CliError> {
    let rows = &m.rows;
    let mut sink = Sink::open(output)?;
    let w = sink.writer();
    match format {
        Format::Json => {
            write_json_pretty(w, m)?;
        }
        Format::Csv => {
            use crate::output::{RecordWriter, Value};
            let columns = [
                "model",
                "regime",
                "points",
                "refused",
                "median_relative_error",
                "max_relative_error",
                "reference",
            ];
            let finite = |x: f64| {
                if x.is_finite() {
                    Value::Num(x)
                } else {
                    Value::Missing
                }
            };
            let mut out = RecordWriter::new(&mut *w, Format::Csv, columns, false)?;
            for r in rows {
                out.write(&[
                    Value::Str(r.model.to_string()),
                    Value::Str(r.regime.to_string()),
                    Value::Int(r.answered as i64),
                    Value::Int(r.refused as i64),
                    finite(r.median),
                    finite(r.max),
                    Value::Str(r.reference.to_string()),
                ])?;
            }
            out.finish()?;
        }
        Format::Text => write_text(w, m)?,
    }
    sink.finish()
}

/// The Pareto chart: median error against time per evaluation.
pub(super) fn write_plot(m: &Measured, path: &Path) -> Result<(), CliError> {
    let (times, exact_ns) = (&m.times, m.exact_ns);
    let mut series: Vec<Series> = times
        .iter()
        .filter(|(_, t, m)| t.is_finite() && m.is_finite() && *m > 0.0)
        .map(|(model, t, median)| Series::markers(model.name(), vec![(*t, *median)]))
        .collect();
    series.push(Series::markers(
        "young-laplace (reference; quadrature refinement agrees to 1e-11)",
        vec![(exact_ns, 1e-11)],
    ));
    let x = AxisSpec::plain("time per evaluation (ns)", true);
    let y = AxisSpec::plain("median relative error against Young-Laplace", true);
    line_plot(
        path,
        "Capillary models: error against cost",
        &x,
        &y,
        &series,
    )?;
    Ok(())
}

/// One Markdown table of models' errors, a line per row.
fn error_table<'a>(
    w: &mut dyn std::io::Write,
    rows: impl Iterator<Item = &'a Row>,
) -> Result<(), CliError> {
    let io = |e| CliError::io("output", e);
    writeln!(
        w,
        "| model | regime | points | refused | median rel. error | max rel. error |"
    )
    .map_err(io)?;
    writeln!(w, "|---|---|---:|---:|---:|---:|").map_err(io)?;
    for r in rows {
        writeln!(
            w,
            "| {} | {} | {} | {} | {:.2e} | {:.2e} |",
            r.model, r.regime, r.answered, r.refused, r.median, r.max
        )
        .map_err(io)?;
    }
    Ok(())
}

/// The Markdown tables of the report.
fn write_text(w: &mut dyn std::io::Write, m: &Measured) -> Result<(), CliError> {
    let Measured {
        families,
        rows,
        failed,
        times,
        exact_ns,
        exact_cp_ns,
    } = m;
    let (exact_ns, exact_cp_ns) = (*exact_ns, *exact_cp_ns);
    let io = |e| CliError::io("output", e);
    let fixed_volume_failures = failed
        .iter()
        .filter(|(f, _)| f.solver == "young-laplace")
        .count();
    writeln!(w, "Grid: {} families (geometry x V/R*^3 x theta) x {} gaps; the exact fixed-volume solution failed for {} families, the constant-pressure one for {} (left out, listed below).\n", families, cohesion_forces::capillary::accuracy::GAP_FRACTIONS.len(), fixed_volume_failures, failed.len() - fixed_volume_failures).map_err(io)?;
    error_table(w, rows.iter().filter(|r| r.reference == "young-laplace"))?;
    writeln!(
        w,
        "\nConstant radius (volatile liquids), against the exact constant-pressure family \
         (young-laplace-constant-pressure): `laplace-constant-radius` on the same grid, its \
         family through the exact contact bridge of each volume; the Kelvin meniscus of seed \
         Eq. 3-6 over |r_K|/R1 = 1e-6 ... 1e-2 x theta x geometry (regimes also by |r_K|/R1).\n"
    )
    .map_err(io)?;
    error_table(w, rows.iter().filter(|r| r.reference != "young-laplace"))?;
    writeln!(w, "\n| model | time per evaluation |").map_err(io)?;
    writeln!(w, "|---|---:|").map_err(io)?;
    for (m, t, _) in times {
        writeln!(w, "| {} | {:.0} ns |", m.name(), t).map_err(io)?;
    }
    writeln!(
        w,
        "| young-laplace (exact, a new bridge per call: seeded, traced where the seed table does not serve it) | {:.0} µs |",
        exact_ns / 1000.0
    )
    .map_err(io)?;
    writeln!(
        w,
        "| young-laplace-constant-pressure (exact, contact + family per call) | {:.0} µs |",
        exact_cp_ns / 1000.0
    )
    .map_err(io)?;
    if !failed.is_empty() {
        writeln!(w, "\nExact-solver failures:").map_err(io)?;
        for (s, e) in failed {
            writeln!(
                w,
                "- {} {} ({}), theta = {}°: {e}",
                s.geometry, s.parameter, s.solver, s.theta_deg
            )
            .map_err(io)?;
        }
    }
    Ok(())
}
