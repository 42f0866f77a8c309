//! `cohesion sweep`: f_c over a cartesian grid of scene keys, in parallel, in grid order.
//!
//! - [`points`]: the grid indices of the run (the grid or one shard), never listed;
//! - [`resume`]: the sweep's fingerprint and the check of a partial file's rows;
//! - [`checks`]: ffc per row and the warnings about the axes;
//! - [`plot`]: the sweep plot (also drawn by `merge --plot`).

mod checks;
mod plot;
mod points;
mod resume;

pub use plot::{PlotPoint, plot_sweep};

use crate::error::CliError;
use crate::output::{Format, RecordWriter, Sink, Value};
use crate::scene_file::{load_scene, scene_error};
use clap::Args;
use cohesion_perc::scene::Scene;
use cohesion_perc::sweep::{Grid, Shard, SweepRow, evaluate_points};
use points::Points;
use std::io::IsTerminal;
use std::path::PathBuf;

/// `cohesion sweep`.
#[derive(Debug, Args)]
pub struct SweepArgs {
    /// Scene file (TOML); the embedded default scene when absent.
    pub scene: Option<PathBuf>,
    /// A varied key: `KEY=START:STOP:N[:log]` (repeatable; the last varies fastest).
    #[arg(long = "vary", value_name = "KEY=START:STOP:N[:log]", required = true)]
    pub vary: Vec<String>,
    /// Worker threads (default: all cores). Results are identical for any count.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Evaluate only the K-th of N interleaved parts (adds grid_index, shard, grid_points and
    /// sweep_fingerprint columns; see `merge`).
    #[arg(long, value_name = "K/N")]
    pub shard: Option<String>,
    /// Output format (csv by default for sweeps).
    #[arg(long, value_enum, default_value_t = Format::Csv)]
    pub format: Format,
    /// Write the rows to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Draw f_c and its terms against the varied key(s) (one or two keys) into an SVG file.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Logarithmic strength axis on the plot (the x axis is logarithmic for `:log` steps).
    #[arg(long)]
    pub plot_log_y: bool,
    /// Continue an interrupted CSV sweep from `OUTPUT.partial` without recomputing its rows
    /// (rows are checkpointed there; the output appears, complete, only at the end).
    #[arg(long)]
    pub resume: bool,
    /// Stop as an interruption would after this many new rows (tests of --resume).
    #[arg(long, hide = true)]
    pub interrupt_after_rows: Option<usize>,
}

/// The strength columns of every row.
pub(crate) const TERM_COLUMNS: [&str; 5] = [
    "fc_pa",
    "capillary_pa",
    "van_der_waals_pa",
    "friction_pa",
    "viscous_pa",
];
/// Columns added when σ₁ is known (the scene's or a varied one).
pub(crate) const FLOW_COLUMNS: [&str; 3] = ["ffc", "flowability", "valid"];
/// Columns that end every row of a shard: which shard, of how large a grid, of which sweep
/// (`merge` checks them; they are not in the merged output).
pub(crate) const SHARD_COLUMNS: [&str; 3] = ["shard", "grid_points", "sweep_fingerprint"];
const SIGMA1_KEY: &str = "stress.major_principal_stress_pa";
const CHUNK: usize = 1 << 15;

/// Everything a run decided before its first row.
struct Plan {
    scene: Scene,
    name: String,
    grid: Grid,
    points: Points,
    columns: Vec<String>,
    sigma1_axis: Option<usize>,
    base_sigma1_pa: Option<f64>,
    fingerprint: String,
}

impl Plan {
    fn new(a: &SweepArgs) -> Result<Self, CliError> {
        let scene = load_scene(a.scene.as_deref())?;
        let name = a
            .scene
            .as_ref()
            .map_or("default scene".to_owned(), |p| p.display().to_string());
        let grid = Grid::parse(&a.vary).map_err(|e| CliError::input(e.to_string()))?;
        let shard = a
            .shard
            .as_deref()
            .map(Shard::parse)
            .transpose()
            .map_err(|e| CliError::input(e.to_string()))?;
        let points = Points::new(grid.len(), shard);
        let sigma1_axis = grid.axes.iter().position(|axis| axis.key == SIGMA1_KEY);
        let base_sigma1_pa = scene.stress.major_principal_stress_pa;
        let mut columns: Vec<String> = Vec::new();
        if points.is_shard() {
            columns.push("grid_index".into());
        }
        columns.extend(grid.axes.iter().map(|axis| axis.key.clone()));
        columns.extend(TERM_COLUMNS.map(String::from));
        if sigma1_axis.is_some() || base_sigma1_pa.is_some() {
            columns.extend(FLOW_COLUMNS.map(String::from));
        }
        if points.is_shard() {
            columns.extend(SHARD_COLUMNS.map(String::from));
        }
        let fingerprint = resume::fingerprint(&scene, &grid);
        Ok(Self {
            scene,
            name,
            grid,
            points,
            columns,
            sigma1_axis,
            base_sigma1_pa,
            fingerprint,
        })
    }

    /// The output values of one evaluated row.
    fn values(&self, row: &SweepRow) -> Vec<Value> {
        let t = &row.terms;
        let mut values = Vec::with_capacity(self.columns.len());
        if self.points.is_shard() {
            values.push(Value::Int(row.index as i64));
        }
        values.extend(row.values.iter().map(|&v| Value::Num(v)));
        values.extend(
            [
                t.total_pa(),
                t.capillary_pa,
                t.van_der_waals_pa,
                t.friction_pa,
                t.viscous_pa,
            ]
            .map(Value::Num),
        );
        if self.sigma1_axis.is_some() || self.base_sigma1_pa.is_some() {
            let sigma1 = self
                .sigma1_axis
                .map(|i| row.values[i])
                .or(self.base_sigma1_pa);
            values.extend(checks::flow_values(sigma1, t.total_pa()));
        }
        if self.points.is_shard() {
            values.push(Value::Str(self.points.shard_spec()));
            values.push(Value::Int(self.grid.len() as i64));
            values.push(Value::Str(self.fingerprint.clone()));
        }
        values
    }
}

/// Runs `sweep`.
pub fn run(a: SweepArgs) -> Result<(), CliError> {
    let plan = Plan::new(&a)?;
    if a.plot.is_some() && (plan.grid.axes.len() > 2 || plan.points.is_shard()) {
        return Err(CliError::input(
            "--plot draws sweeps over one or two keys, unsharded (for shards: `cohesion merge SHARDS... --plot FILE.svg`)",
        ));
    }
    if a.resume && (a.output.is_none() || a.format != Format::Csv || a.plot.is_some()) {
        return Err(CliError::input(
            "--resume needs --output FILE with --format csv (and no --plot)",
        ));
    }
    if let (Some(o), Some(p)) = (&a.output, &a.plot)
        && o == p
    {
        return Err(CliError::input(format!(
            "--output and --plot name the same file {}: give two files",
            o.display()
        )));
    }
    let pool = crate::threads::pool(a.threads)?;
    checks::warn_about_axes(&plan.scene, &plan.grid);
    let resumable = a.output.is_some() && a.format == Format::Csv;
    let (mut sink, done) = match &a.output {
        Some(path) if resumable => Sink::open_resumable(
            path,
            &plan.columns.join(","),
            &resume::resume_stamp(&plan.fingerprint, &plan.points),
            a.resume,
            |i, line| resume::check_row(i, line, &plan.columns, &plan.grid, &plan.points),
        )?,
        _ => (Sink::open(a.output.as_deref())?, 0),
    };
    let plot_points = write_rows(&a, &plan, &pool, &mut sink, done, resumable)?;
    if let Some(path) = &a.plot {
        // The title names the scene file, not where it happens to live.
        let title = a
            .scene
            .as_ref()
            .and_then(|p| p.file_name())
            .map_or(plan.name.clone(), |f| f.to_string_lossy().into_owned());
        let log_x: Vec<bool> = a.vary.iter().map(|s| s.ends_with(":log")).collect();
        plot_sweep(path, &title, &plan.grid, &log_x, a.plot_log_y, &plot_points)?;
    }
    sink.finish()
}

/// Evaluates the points after the `done` ones, in chunks, writing each chunk in grid order and
/// flushing it (a checkpoint for `--resume`); returns the plot's points when it has one.
fn write_rows(
    a: &SweepArgs,
    plan: &Plan,
    pool: &rayon::ThreadPool,
    sink: &mut Sink,
    done: usize,
    resumable: bool,
) -> Result<Vec<PlotPoint>, CliError> {
    let total = plan.points.len();
    let progress = (std::io::stderr().is_terminal() && total >= 10_000).then(|| {
        let bar = indicatif::ProgressBar::new(total as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} points, {eta} left")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar.inc(done as u64);
        bar
    });
    let mut plot_points: Vec<PlotPoint> = Vec::new();
    let mut out = if resumable {
        RecordWriter::continuing(sink.writer(), plan.columns.clone())
    } else {
        RecordWriter::new(sink.writer(), a.format, plan.columns.clone(), false)?
    };
    let mut written = 0;
    let mut from = done;
    while from < total {
        let chunk = plan.points.range(from, from + CHUNK);
        from += chunk.len();
        let rows = pool
            .install(|| evaluate_points(&plan.scene, &plan.grid, &chunk))
            .map_err(|e| scene_error(&plan.name, e))?;
        for row in rows {
            out.write(&plan.values(&row))?;
            written += 1;
            if a.interrupt_after_rows == Some(written) {
                out.flush()?;
                return Err(CliError::Interrupted(format!(
                    "interrupted after {written} rows (--interrupt-after-rows)"
                )));
            }
            if a.plot.is_some() {
                let t = row.terms;
                let terms = [
                    t.capillary_pa,
                    t.van_der_waals_pa,
                    t.friction_pa,
                    t.viscous_pa,
                ];
                plot_points.push((row.values, t.total_pa(), terms));
            }
        }
        if let Some(bar) = &progress {
            bar.inc(chunk.len() as u64);
        }
        // Checkpoint: what is flushed survives an interruption for --resume.
        out.flush()?;
    }
    out.finish()?;
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    Ok(plot_points)
}
