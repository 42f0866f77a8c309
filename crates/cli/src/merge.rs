//! `cohesion merge`: shard outputs of `sweep --shard K/N` joined back into grid order.

use crate::error::CliError;
use crate::input::{Schema, for_each_csv_row_with};
use crate::output::{Format, RecordWriter, Sink, Value};
use crate::sweep::{FLOW_COLUMNS, PlotPoint, SHARD_COLUMNS, TERM_COLUMNS, plot_sweep};
use clap::Args;
use cohesion_perc::scene::Scene;
use cohesion_perc::sweep::Grid;
use std::path::PathBuf;

/// `cohesion merge`.
#[derive(Debug, Args)]
pub struct MergeArgs {
    /// Shard outputs of `sweep --shard K/N --format csv`, in any order.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Write the merged rows to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Draw the merged sweep (one or two varied keys) into an SVG file, as `sweep --plot` does.
    #[arg(long, value_name = "FILE.svg")]
    pub plot: Option<PathBuf>,
    /// Logarithmic strength axis on the plot (the x axis is logarithmic when its values are
    /// geometric steps).
    #[arg(long)]
    pub plot_log_y: bool,
}

/// The plot of merged shard rows: the grid rebuilt from the key columns (each axis's values in
/// order of first appearance, which is grid order) and the term columns.
fn plot_merged(
    a: &MergeArgs,
    path: &std::path::Path,
    header: &[String],
    rows: &[ShardRow],
) -> Result<(), CliError> {
    let at = |name: &str| header.iter().position(|h| h == name);
    let fc = at("fc_pa")
        .ok_or_else(|| CliError::input("merge --plot: the shards have no fc_pa column"))?;
    let keys: Vec<usize> = (1..fc).collect();
    if keys.is_empty() || keys.len() > 2 {
        return Err(CliError::input(format!(
            "merge --plot draws sweeps over one or two keys; these shards vary {}",
            keys.len()
        )));
    }
    let number = |r: &Vec<String>, i: usize| -> Result<f64, CliError> {
        r.get(i)
            .and_then(|t| t.trim().parse::<f64>().ok())
            .ok_or_else(|| CliError::input(format!("merge --plot: {} is not a number", header[i])))
    };
    let mut axes: Vec<cohesion_perc::sweep::Axis> = keys
        .iter()
        .map(|&i| cohesion_perc::sweep::Axis {
            key: header[i].clone(),
            values: Vec::new(),
        })
        .collect();
    let mut points: Vec<PlotPoint> = Vec::with_capacity(rows.len());
    for (_, r) in rows {
        let values = keys
            .iter()
            .map(|&i| number(r, i))
            .collect::<Result<Vec<_>, _>>()?;
        for (axis, v) in axes.iter_mut().zip(&values) {
            if !axis.values.contains(v) {
                axis.values.push(*v);
            }
        }
        let mut terms = [0.0; 4];
        for (j, t) in terms.iter_mut().enumerate() {
            *t = number(r, fc + 1 + j)?;
        }
        points.push((values, number(r, fc)?, terms));
    }
    let log_x: Vec<bool> = axes.iter().map(|a| geometric(&a.values)).collect();
    let grid = Grid::new(axes).map_err(|e| CliError::input(e.to_string()))?;
    let title = format!("a sweep merged from {} shards", a.files.len());
    plot_sweep(path, &title, &grid, &log_x, a.plot_log_y, &points)
}

/// Whether positive `values` are geometric steps (equal ratios, as `:log` axes make).
fn geometric(values: &[f64]) -> bool {
    if values.len() < 3 || values.iter().any(|v| *v <= 0.0) {
        return false;
    }
    let r = values[1] / values[0];
    (r - 1.0).abs() > 1e-12
        && values
            .windows(2)
            .all(|w| ((w[1] / w[0]) / r - 1.0).abs() < 1e-6)
}

/// One shard row: its grid index and its fields (the index among them).
type ShardRow = (usize, Vec<String>);

/// The columns a shard may have: its index, the varied scene keys, the terms and (with σ₁) the
/// flow columns.
fn shard_schema<'a>(optional: &'a mut Vec<&'static str>) -> Schema<'a> {
    optional.extend(Scene::NUMERIC_KEYS);
    optional.push("particles.fines_mass_fraction");
    optional.extend(FLOW_COLUMNS);
    let optional: &Vec<&'static str> = optional;
    Schema {
        required: &SHARD_REQUIRED,
        optional,
    }
}

const SHARD_REQUIRED: [&str; 9] = [
    "grid_index",
    TERM_COLUMNS[0],
    TERM_COLUMNS[1],
    TERM_COLUMNS[2],
    TERM_COLUMNS[3],
    TERM_COLUMNS[4],
    SHARD_COLUMNS[0],
    SHARD_COLUMNS[1],
    SHARD_COLUMNS[2],
];

/// Which shard of which sweep a file holds, read from its rows (the same on every row).
#[derive(Debug, Clone, PartialEq)]
struct ShardId {
    k: usize,
    n: usize,
    grid_points: usize,
    fingerprint: String,
}

impl ShardId {
    /// The rows shard K of N of a grid of `grid_points` has (indices K−1, K−1+N, …).
    fn expected_rows(&self) -> usize {
        self.grid_points.saturating_sub(self.k - 1).div_ceil(self.n)
    }
}

/// The shard identity of one row.
fn shard_id(row: &crate::input::Row<'_>) -> Result<ShardId, CliError> {
    let bad = |what: &str| {
        row.context(CliError::input(format!(
            "{what} is not a shard's (shard K/N, grid_points, sweep_fingerprint)"
        )))
    };
    let spec = row.text("shard").ok_or_else(|| bad("shard"))?;
    let (k, n) = spec.split_once('/').ok_or_else(|| bad("shard"))?;
    let (k, n): (usize, usize) = (
        k.parse().map_err(|_| bad("shard"))?,
        n.parse().map_err(|_| bad("shard"))?,
    );
    if k == 0 || n == 0 || k > n {
        return Err(bad("shard"));
    }
    Ok(ShardId {
        k,
        n,
        grid_points: row
            .text("grid_points")
            .and_then(|t| t.parse().ok())
            .ok_or_else(|| bad("grid_points"))?,
        fingerprint: row
            .text("sweep_fingerprint")
            .ok_or_else(|| bad("sweep_fingerprint"))?
            .to_owned(),
    })
}

/// Reads one shard (through the input layer: line numbers, column checks) into `rows`;
/// returns its header and its identity (checked to be the same on every row, and its row count
/// to be the shard's: a truncated shard is refused).
fn read_shard(
    file: &std::path::Path,
    schema: &Schema<'_>,
    rows: &mut Vec<ShardRow>,
) -> Result<(Vec<String>, ShardId), CliError> {
    let mut id: Option<ShardId> = None;
    let mut count = 0;
    let names = for_each_csv_row_with(
        file,
        schema,
        |header| {
            let names: Vec<String> = header.names().map(str::to_owned).collect();
            if names.first().map(String::as_str) != Some("grid_index") {
                return Err(CliError::input(format!(
                    "{}: the first column must be grid_index (a `sweep --shard K/N --format csv` output)",
                    file.display()
                )));
            }
            Ok(names)
        },
        |names, row| {
            let index = row
                .text("grid_index")
                .and_then(|s| s.parse::<u64>().ok())
                .ok_or_else(|| {
                    row.context(CliError::input("grid_index is not a non-negative integer"))
                })?;
            let this = shard_id(row)?;
            match &id {
                None => id = Some(this),
                Some(first) if *first != this => {
                    return Err(row.context(CliError::input(format!(
                        "this row is of shard {}/{} of sweep {}, the first of {}/{} of sweep {}: a file holds one shard",
                        this.k, this.n, this.fingerprint, first.k, first.n, first.fingerprint
                    ))));
                }
                Some(_) => {}
            }
            let fields = (0..names.len())
                .map(|i| row.field(i).unwrap_or("").to_owned())
                .collect();
            rows.push((index as usize, fields));
            count += 1;
            Ok(())
        },
    )?;
    let id = id.ok_or_else(|| CliError::input(format!("{}: no rows", file.display())))?;
    if count != id.expected_rows() {
        return Err(CliError::input(format!(
            "{}: shard {}/{} of a {}-point grid has {} rows, this file {count} (truncated or extended?)",
            file.display(),
            id.k,
            id.n,
            id.grid_points,
            id.expected_rows()
        )));
    }
    Ok((names, id))
}

/// Checks that the shards are all of one sweep, each of 1..N once.
fn check_shards(a: &MergeArgs, ids: &[ShardId]) -> Result<(), CliError> {
    let Some(first) = ids.first() else {
        return Ok(());
    };
    for (file, id) in a.files.iter().zip(ids) {
        if (id.n, id.grid_points, &id.fingerprint)
            != (first.n, first.grid_points, &first.fingerprint)
        {
            return Err(CliError::input(format!(
                "{}: a shard of sweep {} ({} points in {} shards), but {} is of sweep {} ({} points in {} shards): shards of different scenes, grids or versions do not merge",
                file.display(),
                id.fingerprint,
                id.grid_points,
                id.n,
                a.files[0].display(),
                first.fingerprint,
                first.grid_points,
                first.n
            )));
        }
    }
    for k in 1..=first.n {
        let holders = ids.iter().filter(|id| id.k == k).count();
        if holders != 1 {
            let how = if holders == 0 {
                "missing".to_owned()
            } else {
                format!("given {holders} times")
            };
            return Err(CliError::input(format!(
                "merge: shard {k}/{} is {how} (each of the {} shards once)",
                first.n, first.n
            )));
        }
    }
    Ok(())
}

/// Runs `merge`: joins shard files back into grid order (dropping `grid_index` and the shard
/// columns), checking that the shards are all of one sweep, complete, and that every grid point
/// is present exactly once.
pub fn merge(a: MergeArgs) -> Result<(), CliError> {
    let mut optional = Vec::new();
    let schema = shard_schema(&mut optional);
    let mut header: Option<Vec<String>> = None;
    let mut rows: Vec<ShardRow> = Vec::new();
    let mut ids = Vec::new();
    for file in &a.files {
        let (h, id) = read_shard(file, &schema, &mut rows)?;
        match &header {
            None => header = Some(h),
            Some(first) if *first != h => {
                return Err(CliError::input(format!(
                    "{}: columns differ from those of {}",
                    file.display(),
                    a.files[0].display()
                )));
            }
            Some(_) => {}
        }
        ids.push(id);
    }
    check_shards(&a, &ids)?;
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
    if let Some(path) = &a.plot {
        plot_merged(&a, path, &header, &rows)?;
    }
    // The merged columns: all but grid_index and the shard columns.
    let keep: Vec<usize> = (1..header.len())
        .filter(|&i| !SHARD_COLUMNS.contains(&header[i].as_str()))
        .collect();
    let mut sink = Sink::open(a.output.as_deref())?;
    {
        let columns: Vec<&str> = keep.iter().map(|&i| header[i].as_str()).collect();
        let mut out = RecordWriter::new(sink.writer(), Format::Csv, columns, false)?;
        for (_, fields) in &rows {
            let values: Vec<Value> = keep
                .iter()
                .map(|&i| Value::Str(fields[i].clone()))
                .collect();
            out.write(&values)?;
        }
        out.finish()?;
    }
    sink.finish()
}
