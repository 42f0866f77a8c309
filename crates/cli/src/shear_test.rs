//! `cohesion shear-test DATA.csv`: yield loci, Mohr circles, f_c, σ₁, ffc and the flow function.

use crate::error::CliError;
use crate::input::{Schema, for_each_csv_row};
use crate::output::{Format, RecordWriter, Sink, Value, write_json_pretty};
use crate::plot::{AxisSpec, Series, line_plot};
use clap::Args;
use cohesion_perc::shear_cell::{ShearPoint, ShearTest, analyse};
use std::io::Write;
use std::path::{Path, PathBuf};

/// `cohesion shear-test`.
#[derive(Debug, Args)]
pub struct ShearTestArgs {
    /// Shear-cell points: consolidation_id,normal_stress_pa,shear_stress_pa,kind (kind =
    /// preshear|shear); kPa columns (normal_stress_kpa, ...) are accepted too. Or one file per
    /// consolidation: without a consolidation_id column the file name is the id.
    #[arg(required = true)]
    pub data: Vec<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Write the result to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Draw the yield loci with their Mohr circles into an SVG file.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Draw the flow function f_c(σ₁) with the Jenike bands into an SVG file.
    #[arg(long, value_name = "FILE.svg")]
    pub plot_flow_function: Option<PathBuf>,
}

/// The input columns of a shear-test file (stresses also in kPa: `normal_stress_kpa`, …).
const SHEAR_TEST_IN: Schema<'static> = Schema {
    required: &["normal_stress_pa", "shear_stress_pa", "kind"],
    optional: &["consolidation_id"],
};

/// Reads one shear-test file into `points` (ids from the file name when it has no id column).
fn read_points(file: &Path, points: &mut Vec<(String, ShearPoint)>) -> Result<(), CliError> {
    let stem = file.file_stem().map_or_else(
        || file.display().to_string(),
        |s| s.to_string_lossy().into_owned(),
    );
    for_each_csv_row(file, &SHEAR_TEST_IN, |row| {
        let id = if row.has_column("consolidation_id") {
            row.required_text("consolidation_id")?.to_owned()
        } else {
            stem.clone()
        };
        let preshear = match row.required_text("kind")? {
            "preshear" => true,
            "shear" => false,
            other => {
                return Err(row.context(CliError::input(format!(
                    "kind = '{other}' is not valid: must be preshear or shear"
                ))));
            }
        };
        let normal = row.number("normal_stress_pa")?;
        let shear = row.number("shear_stress_pa")?;
        let line = row.line().unwrap_or(0);
        points.push((
            id,
            ShearPoint {
                normal_stress_pa: normal,
                shear_stress_pa: shear,
                preshear,
                line,
            },
        ));
        Ok(())
    })
}

/// Runs `shear-test`.
pub fn run(a: ShearTestArgs) -> Result<(), CliError> {
    let mut points: Vec<(String, ShearPoint)> = Vec::new();
    for file in &a.data {
        read_points(file, &mut points)?;
    }
    let names: Vec<String> = a.data.iter().map(|p| p.display().to_string()).collect();
    let result =
        analyse(&points).map_err(|e| CliError::input(format!("{}: {e}", names.join(", "))))?;
    let mut sink = Sink::open(a.output.as_deref())?;
    match a.format {
        Format::Json => write_json_pretty(sink.writer(), &result)?,
        Format::Csv => write_csv(sink.writer(), &result)?,
        Format::Text => {
            write_text(sink.writer(), &result).map_err(|e| CliError::io("output", e))?
        }
    }
    if let Some(p) = &a.plot {
        let measured: Vec<(f64, f64)> = points
            .iter()
            .map(|(_, p)| (p.normal_stress_pa, p.shear_stress_pa))
            .collect();
        plot_loci(p, &result, &measured)?;
    }
    if let Some(p) = &a.plot_flow_function {
        plot_flow_function(p, &result)?;
    }
    sink.finish()
}

/// The columns of `shear-test --format csv` (also read back by `fit perc`).
pub const SHEAR_TEST_OUT: [&str; 13] = cohesion_perc::calibrate::columns::SHEAR_TEST_COLUMNS;

fn write_csv(w: &mut dyn Write, r: &ShearTest) -> Result<(), CliError> {
    let mut out = RecordWriter::new(w, Format::Csv, SHEAR_TEST_OUT, false)?;
    for c in &r.consolidations {
        out.write(&[
            Value::Str(c.id.clone()),
            Value::Num(c.yield_locus_angle_deg),
            Value::Num(c.cohesion_pa),
            Value::Num(c.tensile_strength_pa),
            Value::Num(c.fc_pa),
            Value::Num(c.fc_ci_pa[0]),
            Value::Num(c.fc_ci_pa[1]),
            Value::Num(c.sigma1_pa),
            Value::Num(c.sigma2_pa),
            Value::Num(c.effective_angle_deg),
            c.ffc.map_or(Value::Missing, Value::Num),
            Value::Str(c.flowability.clone()),
            Value::Num(c.r_squared),
        ])?;
    }
    out.finish()
}

fn write_text(w: &mut dyn Write, r: &ShearTest) -> std::io::Result<()> {
    for c in &r.consolidations {
        writeln!(
            w,
            "Consolidation {} ({} failure points, preshear at σ = {:.4e} Pa)",
            c.id, c.failure_points, c.preshear_pa[0]
        )?;
        writeln!(
            w,
            "  yield locus      φ_i = {:.3}° ± {:.3}°, c = {:.4e} ± {:.2e} Pa, tensile intercept {:.4e} Pa, R² = {:.5}",
            c.yield_locus_angle_deg,
            c.yield_locus_angle_se_deg,
            c.cohesion_pa,
            c.cohesion_se_pa,
            c.tensile_strength_pa,
            c.r_squared
        )?;
        writeln!(
            w,
            "  f_c              {:.4e} Pa (95 % CI {:.4e} … {:.4e})",
            c.fc_pa, c.fc_ci_pa[0], c.fc_ci_pa[1]
        )?;
        writeln!(
            w,
            "  σ₁, σ₂           {:.4e} Pa, {:.4e} Pa; effective angle φ_e = {:.3}°",
            c.sigma1_pa, c.sigma2_pa, c.effective_angle_deg
        )?;
        match c.ffc {
            Some(f) => writeln!(w, "  ffc              {f:.3}: {}", c.flowability)?,
            None => writeln!(w, "  ffc              -: {}", c.flowability)?,
        }
    }
    match &r.flow_function {
        Some(ff) => writeln!(
            w,
            "Flow function      f_c = {:.4} σ₁ + {:.4e} Pa (slope ± {:.2e}, intercept ± {:.2e} Pa, R² = {:.4})",
            ff.slope, ff.intercept_pa, ff.slope_se, ff.intercept_se_pa, ff.r_squared
        )?,
        None => writeln!(w, "Flow function      needs at least two consolidations")?,
    }
    Ok(())
}

fn circle(centre: f64, radius: f64) -> Vec<(f64, f64)> {
    (0..=90)
        .map(|i| {
            let t = std::f64::consts::PI * i as f64 / 90.0;
            (centre - radius * t.cos(), radius * t.sin())
        })
        .collect()
}

fn plot_loci(path: &Path, r: &ShearTest, measured: &[(f64, f64)]) -> Result<(), CliError> {
    let mut series = Vec::new();
    for c in &r.consolidations {
        let m = c.yield_locus_angle_deg.to_radians().tan();
        series.push(Series::line(
            format!("{}: yield locus", c.id),
            vec![
                (0.0, c.cohesion_pa),
                (c.preshear_pa[0], c.cohesion_pa + m * c.preshear_pa[0]),
            ],
        ));
        series.push(Series::line(
            format!("{}: f_c circle", c.id),
            circle(0.5 * c.fc_pa, 0.5 * c.fc_pa),
        ));
        series.push(Series::line(
            format!("{}: σ₁ circle", c.id),
            circle(
                0.5 * (c.sigma1_pa + c.sigma2_pa),
                0.5 * (c.sigma1_pa - c.sigma2_pa),
            ),
        ));
    }
    series.push(Series::markers("measured points", measured.to_vec()));
    let x = AxisSpec::si("normal stress σ", "Pa", false);
    let y = AxisSpec::si("shear stress τ", "Pa", false);
    line_plot(path, "Yield loci and Mohr circles", &x, &y, &series)
}

fn plot_flow_function(path: &Path, r: &ShearTest) -> Result<(), CliError> {
    let max_s1 = r
        .consolidations
        .iter()
        .map(|c| c.sigma1_pa)
        .fold(0.0, f64::max)
        * 1.1;
    let mut series = vec![Series::markers(
        "measured f_c(σ₁)",
        r.consolidations
            .iter()
            .map(|c| (c.sigma1_pa, c.fc_pa))
            .collect(),
    )];
    if let Some(ff) = &r.flow_function {
        series.push(Series::line(
            "fit f_c = a₁σ₁ + f_c0",
            vec![
                (0.0, ff.intercept_pa),
                (max_s1, ff.intercept_pa + ff.slope * max_s1),
            ],
        ));
    }
    for ffc in [1.0, 2.0, 4.0, 10.0] {
        series.push(Series::line(
            format!("ffc = {ffc} (Jenike)"),
            vec![(0.0, 0.0), (max_s1, max_s1 / ffc)],
        ));
    }
    let x = AxisSpec::si("major principal stress σ₁", "Pa", false);
    let y = AxisSpec::si("unconfined yield strength f_c", "Pa", false);
    line_plot(path, "Flow function with Jenike bands", &x, &y, &series)
}
