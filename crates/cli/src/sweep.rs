//! `cohesion sweep` and `cohesion merge`.

use crate::error::CliError;
use crate::output::{Format, RecordWriter, Sink, Value};
use crate::plot::{AxisSpec, Series, line_plot};
use crate::scene_file::{load_scene, scene_error};
use clap::Args;
use cohesion_perc::sweep::{Axis, Grid, Shard, evaluate_points};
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
    /// Evaluate only the K-th of N interleaved parts (adds a grid_index column; see `merge`).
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
}

const TERM_COLUMNS: [&str; 5] = [
    "fc_pa",
    "capillary_pa",
    "van_der_waals_pa",
    "friction_pa",
    "viscous_pa",
];
const CHUNK: usize = 1 << 15;

/// Runs `sweep`.
pub fn run(a: SweepArgs) -> Result<(), CliError> {
    let scene = load_scene(a.scene.as_deref())?;
    let name = a
        .scene
        .as_ref()
        .map_or("default scene".to_owned(), |p| p.display().to_string());
    let axes = a
        .vary
        .iter()
        .map(|s| Axis::parse(s))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| CliError::input(e.to_string()))?;
    let grid = Grid::new(axes).map_err(|e| CliError::input(e.to_string()))?;
    let shard = a
        .shard
        .as_deref()
        .map(Shard::parse)
        .transpose()
        .map_err(|e| CliError::input(e.to_string()))?;
    if a.plot.is_some() && (grid.axes.len() > 2 || shard.is_some()) {
        return Err(CliError::input(
            "--plot draws sweeps over one or two keys, unsharded (plot a merged file instead)",
        ));
    }
    let pool = crate::threads::pool(a.threads)?;

    let total = grid.len();
    let indices: Vec<usize> = match shard {
        Some(s) => s.indices(total).collect(),
        None => (0..total).collect(),
    };
    let mut columns: Vec<String> = Vec::new();
    if shard.is_some() {
        columns.push("grid_index".into());
    }
    columns.extend(grid.axes.iter().map(|axis| axis.key.clone()));
    columns.extend(TERM_COLUMNS.map(String::from));

    let progress = (std::io::stderr().is_terminal() && indices.len() >= 10_000).then(|| {
        let bar = indicatif::ProgressBar::new(indices.len() as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} points, {eta} left")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    });
    let mut plot_points: Vec<(Vec<f64>, f64, [f64; 4])> = Vec::new();
    if a.resume && (a.output.is_none() || a.format != Format::Csv || a.plot.is_some()) {
        return Err(CliError::input(
            "--resume needs --output FILE with --format csv (and no --plot)",
        ));
    }
    let (mut sink, done) = match (&a.output, a.format) {
        (Some(path), Format::Csv) => {
            let keys = usize::from(shard.is_some()) + grid.axes.len();
            let check_row = |i: usize, line: &str| -> Result<(), String> {
                let index = *indices
                    .get(i)
                    .ok_or("the partial file has more rows than this sweep")?;
                let fields: Vec<&str> = line.split(',').collect();
                if fields.len() != columns.len() {
                    return Err(format!(
                        "{} fields where the header has {}",
                        fields.len(),
                        columns.len()
                    ));
                }
                let mut expected = Vec::with_capacity(keys);
                if shard.is_some() {
                    expected.push(index as f64);
                }
                expected.extend(grid.point(index));
                for (k, (field, column)) in fields.iter().zip(&columns).enumerate() {
                    let v: f64 = field
                        .parse()
                        .ok()
                        .filter(|v: &f64| v.is_finite())
                        .ok_or_else(|| format!("{column} = '{field}' is not a finite number"))?;
                    if let Some(&e) = expected.get(k)
                        && v != e
                    {
                        return Err(format!(
                            "{column} = {field} is not this sweep's grid value {e:?}"
                        ));
                    }
                }
                Ok(())
            };
            Sink::open_resumable(path, &columns.join(","), a.resume, check_row)?
        }
        _ => (Sink::open(a.output.as_deref())?, 0),
    };
    if done > indices.len() {
        return Err(CliError::input(
            "--resume: the partial file has more rows than this sweep",
        ));
    }
    let remaining = &indices[done..];
    if let Some(bar) = &progress {
        bar.inc(done as u64);
    }
    let resumable = a.output.is_some() && a.format == Format::Csv;
    {
        let mut out = if resumable {
            RecordWriter::continuing(sink.writer(), columns)
        } else {
            RecordWriter::new(sink.writer(), a.format, columns, false)?
        };
        for chunk in remaining.chunks(CHUNK) {
            let rows = pool
                .install(|| evaluate_points(&scene, &grid, chunk))
                .map_err(|e| scene_error(&name, e))?;
            for row in rows {
                let t = row.terms;
                let mut values = Vec::with_capacity(row.values.len() + 6);
                if shard.is_some() {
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
                out.write(&values)?;
                if a.plot.is_some() {
                    plot_points.push((
                        row.values,
                        t.total_pa(),
                        [
                            t.capillary_pa,
                            t.van_der_waals_pa,
                            t.friction_pa,
                            t.viscous_pa,
                        ],
                    ));
                }
            }
            if let Some(bar) = &progress {
                bar.inc(chunk.len() as u64);
            }
            // Checkpoint: what is flushed survives an interruption for --resume.
            out.flush()?;
        }
        out.finish()?;
    }
    if let Some(bar) = progress {
        bar.finish_and_clear();
    }
    if let Some(path) = &a.plot {
        // The title names the scene file, not where it happens to live.
        let title = a
            .scene
            .as_ref()
            .and_then(|p| p.file_name())
            .map_or(name.clone(), |f| f.to_string_lossy().into_owned());
        plot_sweep(path, &title, &grid, &a.vary, a.plot_log_y, &plot_points)?;
    }
    sink.finish()
}

fn plot_sweep(
    path: &std::path::Path,
    name: &str,
    grid: &Grid,
    specs: &[String],
    log_y: bool,
    points: &[(Vec<f64>, f64, [f64; 4])],
) -> Result<(), CliError> {
    let is_log = |i: usize| specs.get(i).is_some_and(|s| s.ends_with(":log"));
    let y = AxisSpec {
        label: "unconfined yield strength (Pa)".into(),
        log: log_y,
    };
    let series = if grid.axes.len() == 1 {
        let labels = ["capillary", "van der Waals", "friction", "viscous"];
        let mut s = vec![Series::line(
            "f_c",
            points.iter().map(|p| (p.0[0], p.1)).collect(),
        )];
        for (j, label) in labels.iter().enumerate() {
            if points.iter().any(|p| p.2[j] != 0.0) {
                s.push(Series::line(
                    *label,
                    points.iter().map(|p| (p.0[0], p.2[j])).collect(),
                ));
            }
        }
        s
    } else {
        let outer = &grid.axes[0];
        let step = (outer.values.len() / 8).max(1);
        outer
            .values
            .iter()
            .enumerate()
            .filter(|(i, _)| i % step == 0)
            .map(|(_, &v)| {
                Series::line(
                    format!("{} = {v:.4e}", outer.key),
                    points
                        .iter()
                        .filter(|p| p.0[0] == v)
                        .map(|p| (p.0[1], p.1))
                        .collect(),
                )
            })
            .collect()
    };
    let x_axis = grid.axes.len() - 1;
    let x = AxisSpec {
        label: grid.axes[x_axis].key.clone(),
        log: is_log(x_axis),
    };
    line_plot(path, &format!("f_c of {name}"), &x, &y, &series)
}

/// `cohesion merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// Shard outputs of `sweep --shard K/N --format csv`, in any order.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Write the merged rows to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// Runs `merge`: joins shard files back into grid order (dropping `grid_index`), checking that
/// every grid point is present exactly once.
pub fn merge(a: MergeArgs) -> Result<(), CliError> {
    let mut header: Option<Vec<String>> = None;
    let mut rows: Vec<(usize, csv::StringRecord)> = Vec::new();
    for file in &a.files {
        let mut reader = csv::ReaderBuilder::new()
            .from_path(file)
            .map_err(|e| CliError::Failure(format!("{}: {e}", file.display())))?;
        let h: Vec<String> = reader
            .headers()
            .map_err(|e| CliError::input(format!("{}: {e}", file.display())))?
            .iter()
            .map(str::to_owned)
            .collect();
        if h.first().map(String::as_str) != Some("grid_index") {
            return Err(CliError::input(format!(
                "{}: line 1: first column must be grid_index (a `sweep --shard K/N --format csv` output)",
                file.display()
            )));
        }
        match &header {
            None => header = Some(h),
            Some(first) if *first != h => {
                return Err(CliError::input(format!(
                    "{}: line 1: columns differ from those of {}",
                    file.display(),
                    a.files[0].display()
                )));
            }
            Some(_) => {}
        }
        for (i, record) in reader.records().enumerate() {
            let record = record
                .map_err(|e| CliError::input(format!("{}: line {}: {e}", file.display(), i + 2)))?;
            let index: usize = record
                .get(0)
                .and_then(|s| s.trim().parse::<f64>().ok())
                .filter(|v| *v >= 0.0 && v.fract() == 0.0)
                .map(|v| v as usize)
                .ok_or_else(|| {
                    CliError::input(format!(
                        "{}: line {}: grid_index is not a non-negative integer",
                        file.display(),
                        i + 2
                    ))
                })?;
            rows.push((index, record));
        }
    }
    rows.sort_by_key(|r| r.0);
    for (expected, (index, _)) in rows.iter().enumerate() {
        if *index != expected {
            return Err(CliError::input(format!(
                "merge: grid point {expected} is {} (missing shard or overlapping shards)",
                if *index > expected {
                    "missing"
                } else {
                    "duplicated"
                }
            )));
        }
    }
    let header = header.unwrap_or_default();
    let mut sink = Sink::open(a.output.as_deref())?;
    {
        let w = sink.writer();
        let line = |w: &mut dyn std::io::Write, fields: Vec<&str>| -> Result<(), CliError> {
            writeln!(w, "{}", fields.join(",")).map_err(|e| CliError::io("output", e))
        };
        line(w, header.iter().skip(1).map(String::as_str).collect())?;
        for (_, record) in &rows {
            line(w, record.iter().skip(1).collect())?;
        }
    }
    sink.finish()
}
