//! The engine's pull-off curve beside ours: read LIGGGHTS' `fix print` table, evaluate the
//! Soulié law (what the engine implements) and the exact solver at each gap, and say how far
//! apart they are.

use crate::error::CliError;
use crate::output::{Format, RecordWriter, Sink, Value};
use crate::plot::{AxisSpec, Series, line_plot};
use cohesion_forces::capillary::model::CapillaryModelKind;
use cohesion_forces::{Bridge, CapillaryModel};
use std::path::Path;

/// One output row of the engine, with ours.
pub struct Compared {
    /// Surface gap (m).
    pub separation_m: f64,
    /// The engine's force on sphere 1 along the line of centres (N, > 0 attractive).
    pub engine_n: f64,
    /// `soulie` at the engine's volume and angle (N; 0 beyond Lian's rupture distance).
    pub soulie_n: f64,
    /// The exact solution (N; 0 beyond its rupture; NaN where it has no answer).
    pub exact_n: f64,
}

/// The rows `separation_m force_n` of the engine's table (its title line skipped).
pub fn read_force_table(path: &Path) -> Result<Vec<(f64, f64)>, CliError> {
    let name = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|e| CliError::io(&name, e))?;
    let mut rows = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let fields: Vec<&str> = line.split_whitespace().collect();
        if i == 0 || fields.is_empty() {
            continue;
        }
        let parse = |s: &str| s.parse::<f64>().ok().filter(|v| v.is_finite());
        match (fields.as_slice(), fields.first().and_then(|s| parse(s))) {
            ([d, f], Some(_)) => match (parse(d), parse(f)) {
                (Some(d), Some(f)) => rows.push((d, f)),
                _ => {
                    return Err(CliError::Failure(format!(
                        "{name}: line {}: not two numbers: {line}",
                        i + 1
                    )));
                }
            },
            _ => {
                return Err(CliError::Failure(format!(
                    "{name}: line {}: not two numbers: {line}",
                    i + 1
                )));
            }
        }
    }
    if rows.is_empty() {
        return Err(CliError::Failure(format!(
            "{name}: the engine wrote no rows"
        )));
    }
    Ok(rows)
}

/// Ours at every gap of the engine's rows outside contact (overlapping rows carry the elastic
/// force too and are left out).
pub fn compare(bridge: &Bridge, rows: &[(f64, f64)]) -> Result<Vec<Compared>, CliError> {
    let mut out = Vec::with_capacity(rows.len());
    for &(d, engine_n) in rows.iter().filter(|r| r.0 >= 0.0) {
        let soulie_n = CapillaryModelKind::Soulie.force(bridge, d)?.force_n;
        let exact_n = CapillaryModelKind::YoungLaplace
            .force(bridge, d)
            .map_or(f64::NAN, |f| f.force_n);
        out.push(Compared {
            separation_m: d,
            engine_n,
            soulie_n,
            exact_n,
        });
    }
    Ok(out)
}

/// |a − b| / |b| (0 when both are 0; ∞ when only `b` is).
fn relative(a: f64, b: f64) -> f64 {
    if a == b { 0.0 } else { ((a - b) / b).abs() }
}

/// The table of the comparison (CSV, atomically).
pub fn write_table(path: &Path, rows: &[Compared]) -> Result<(), CliError> {
    let columns = vec![
        "separation_m",
        "force_liggghts_n",
        "force_soulie_n",
        "liggghts_vs_soulie",
        "force_exact_n",
        "soulie_vs_exact",
    ];
    let mut sink = Sink::open(Some(path))?;
    let mut w = RecordWriter::new(sink.writer(), Format::Csv, columns, false)?;
    let finite = |x: f64| {
        if x.is_finite() {
            Value::Num(x)
        } else {
            Value::Missing
        }
    };
    for r in rows {
        w.write(&[
            Value::Num(r.separation_m),
            Value::Num(r.engine_n),
            Value::Num(r.soulie_n),
            finite(relative(r.engine_n, r.soulie_n)),
            finite(r.exact_n),
            finite(relative(r.soulie_n, r.exact_n)),
        ])?;
    }
    w.finish()?;
    sink.finish()
}

/// Statistics of the comparison: the largest engine–soulie difference where both have a
/// bridge, the rows where one has and the other has not (at rupture), the engine's last gap
/// with a force, and soulie's error against the exact solution.
pub struct Summary {
    /// Largest |engine − soulie| / soulie where both are bridged.
    pub max_engine_vs_soulie: f64,
    /// Rows bridged in one and not the other.
    pub rupture_mismatches: usize,
    /// The engine's last gap with a force (m).
    pub engine_rupture_m: f64,
    /// Median and largest |soulie − exact| / exact where the exact solution is bridged.
    pub soulie_vs_exact: (f64, f64),
    /// Rows compared.
    pub rows: usize,
}

/// The summary of `rows`.
pub fn summarise(rows: &[Compared]) -> Summary {
    let both: Vec<&Compared> = rows
        .iter()
        .filter(|r| r.engine_n != 0.0 && r.soulie_n != 0.0)
        .collect();
    let max_engine_vs_soulie = both
        .iter()
        .map(|r| relative(r.engine_n, r.soulie_n))
        .fold(0.0, f64::max);
    let rupture_mismatches = rows
        .iter()
        .filter(|r| (r.engine_n == 0.0) != (r.soulie_n == 0.0))
        .count();
    let engine_rupture_m = rows
        .iter()
        .filter(|r| r.engine_n != 0.0)
        .map(|r| r.separation_m)
        .fold(0.0, f64::max);
    let mut errors: Vec<f64> = rows
        .iter()
        .filter(|r| r.exact_n > 0.0 && r.soulie_n > 0.0)
        .map(|r| relative(r.soulie_n, r.exact_n))
        .collect();
    errors.sort_by(f64::total_cmp);
    let median = errors.get(errors.len() / 2).copied().unwrap_or(f64::NAN);
    let max = errors.last().copied().unwrap_or(f64::NAN);
    Summary {
        max_engine_vs_soulie,
        rupture_mismatches,
        engine_rupture_m,
        soulie_vs_exact: (median, max),
        rows: rows.len(),
    }
}

/// One paragraph for the terminal.
pub fn summary(rows: &[Compared], lian_rupture_m: f64) -> String {
    let s = summarise(rows);
    if s.engine_rupture_m == 0.0 && rows.iter().all(|r| r.engine_n == 0.0) {
        return format!(
            "{} gaps compared: LIGGGHTS computed no bridge force at all (it skips bridges below 1e-17 m3 of liquid); `--model soulie` gives one up to Lian's rupture distance {:.4e} m. Table: pair_vs_cohesion.csv",
            s.rows, lian_rupture_m
        );
    }
    format!(
        "{} gaps compared: LIGGGHTS against `--model soulie`, largest relative difference {:.2e} where both have a bridge; {} rows bridged in one and not the other (within one output step of rupture); the engine's last bridged gap {:.4e} m, Lian's rupture distance {:.4e} m. soulie against the exact solution: median relative error {:.2e}, largest {:.2e}. Table: pair_vs_cohesion.csv",
        s.rows,
        s.max_engine_vs_soulie,
        s.rupture_mismatches,
        s.engine_rupture_m,
        lian_rupture_m,
        s.soulie_vs_exact.0,
        s.soulie_vs_exact.1
    )
}

/// The three force curves against the gap.
pub fn plot(path: &Path, rows: &[Compared]) -> Result<(), CliError> {
    let points = |f: fn(&Compared) -> f64| -> Vec<(f64, f64)> {
        rows.iter()
            .filter(|r| f(r).is_finite())
            .map(|r| (r.separation_m, f(r)))
            .collect()
    };
    // Every 5th engine row as a marker: the engine's curve lies on soulie's.
    let engine: Vec<(f64, f64)> = points(|r| r.engine_n).into_iter().step_by(5).collect();
    let all = [
        Series::line("cohesion --model soulie", points(|r| r.soulie_n)),
        Series::markers("LIGGGHTS easo/capillary/viscous (every 5th row)", engine),
        Series::line(
            "cohesion --model young-laplace (exact)",
            points(|r| r.exact_n),
        ),
    ];
    line_plot(
        path,
        "Liquid bridge pulled apart: LIGGGHTS and cohesion",
        &AxisSpec::si("separation", "m", false),
        &AxisSpec::si("capillary force", "N", false),
        &all,
    )
}
