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

pub(crate) const TERM_COLUMNS: [&str; 5] = [
    "fc_pa",
    "capillary_pa",
    "van_der_waals_pa",
    "friction_pa",
    "viscous_pa",
];
/// Columns added when σ₁ is known (the scene's or a varied one).
pub(crate) const FLOW_COLUMNS: [&str; 3] = ["ffc", "flowability", "valid"];
const SIGMA1_KEY: &str = "stress.major_principal_stress_pa";
const CHUNK: usize = 1 << 15;

/// ffc, its class and whether the point is a valid Mohr state (f_c ≤ σ₁), as `strength` gives
/// them.
fn flow_values(sigma1_pa: Option<f64>, fc_pa: f64) -> [Value; 3] {
    use cohesion_perc::comparators::jenike;
    use cohesion_perc::plan::model_flowability;
    let Some(s1) = sigma1_pa else {
        return [Value::Missing, Value::Missing, Value::Missing];
    };
    let ffc = jenike::flow_factor(s1, fc_pa);
    [
        ffc.map_or(Value::Missing, Value::Num),
        Value::Str(model_flowability(ffc)),
        Value::Str(ffc.is_none_or(|f| f >= 1.0).to_string()),
    ]
}

/// Warnings on stderr, before the sweep: axis values that look like unit slips, and a varied
/// key that changes nothing in this scene (same terms at both ends of its axis).
fn warn_about_axes(scene: &cohesion_perc::scene::Scene, grid: &Grid) {
    use cohesion_perc::plan::evaluate_terms;
    use cohesion_perc::plausibility::scene_warnings;
    let base = scene_warnings(scene);
    for w in &base {
        eprintln!("cohesion: warning: {w}");
    }
    for axis in &grid.axes {
        let (Some(&first), Some(&last)) = (axis.values.first(), axis.values.last()) else {
            continue;
        };
        let at = |v: f64| {
            let mut s = scene.clone();
            s.set_number(&axis.key, v).ok()?;
            Some(s)
        };
        let (Some(a), Some(b)) = (at(first), at(last)) else {
            continue;
        };
        let mut said = std::collections::HashSet::new();
        for s in [&a, &b] {
            for w in scene_warnings(s) {
                if !base.contains(&w) && said.insert(w.clone()) {
                    eprintln!("cohesion: warning: --vary {}: {w}", axis.key);
                }
            }
        }
        if first != last
            && let (Ok(ta), Ok(tb)) = (evaluate_terms(&a), evaluate_terms(&b))
            && ta == tb
        {
            let why = if axis.key.starts_with("environment.") && scene.binder.is_some() {
                "the scene has a binder, whose bridges fill the contacts: humidity and temperature enter no model it uses"
            } else {
                "the key enters no model this scene uses (`cohesion strength` lists the models used and the skipped terms)"
            };
            eprintln!(
                "cohesion: warning: --vary {}: changes nothing in this scene (f_c and its terms are the same at {first} and {last}): {why}",
                axis.key
            );
        }
    }
}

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
            "--plot draws sweeps over one or two keys, unsharded (for shards: `cohesion merge SHARDS... --plot FILE.svg`)",
        ));
    }
    let pool = crate::threads::pool(a.threads)?;
    warn_about_axes(&scene, &grid);
    // ffc and its class when σ₁ is known: the scene's, or the varied one.
    let sigma1_axis = grid.axes.iter().position(|axis| axis.key == SIGMA1_KEY);
    let base_sigma1 = scene.stress.major_principal_stress_pa;
    let with_ffc = sigma1_axis.is_some() || base_sigma1.is_some();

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
    if with_ffc {
        columns.extend(FLOW_COLUMNS.map(String::from));
    }

    let progress = (std::io::stderr().is_terminal() && indices.len() >= 10_000).then(|| {
        let bar = indicatif::ProgressBar::new(indices.len() as u64);
        bar.set_style(
            indicatif::ProgressStyle::with_template("{bar:40} {pos}/{len} points, {eta} left")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        bar
    });
    let mut plot_points: Vec<PlotPoint> = Vec::new();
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
                let record = csv::ReaderBuilder::new()
                    .has_headers(false)
                    .from_reader(line.as_bytes())
                    .records()
                    .next()
                    .and_then(Result::ok)
                    .ok_or("not a CSV row")?;
                let fields: Vec<&str> = record.iter().collect();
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
                    // The flow columns: ffc may be empty (no cohesion), the class and validity
                    // are words; they follow from the numbers, which are checked.
                    if FLOW_COLUMNS.contains(&column.as_str()) {
                        continue;
                    }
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
                if with_ffc {
                    let sigma1 = sigma1_axis.map(|i| row.values[i]).or(base_sigma1);
                    values.extend(flow_values(sigma1, t.total_pa()));
                }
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
        let log_x: Vec<bool> = a.vary.iter().map(|s| s.ends_with(":log")).collect();
        plot_sweep(path, &title, &grid, &log_x, a.plot_log_y, &plot_points)?;
    }
    sink.finish()
}

/// The outer-axis values drawn as curves of a two-key sweep plot: all of them up to
/// [`MAX_CURVES`], else that many spread evenly, always with the first and the last.
fn outer_selection(n: usize) -> Vec<usize> {
    if n <= MAX_CURVES {
        return (0..n).collect();
    }
    let mut picked: Vec<usize> = (0..MAX_CURVES)
        .map(|k| ((k * (n - 1)) as f64 / (MAX_CURVES - 1) as f64).round() as usize)
        .collect();
    picked.dedup();
    picked
}

/// The most curves a two-key sweep plot draws (the legend names each; the CSV has all rows).
const MAX_CURVES: usize = 10;

/// The points of a sweep plot: varied values, f_c and its four terms.
pub(crate) type PlotPoint = (Vec<f64>, f64, [f64; 4]);

/// Draws f_c (and its terms, for one key) against the last varied key; `log_x[i]` says whether
/// axis i has geometric steps.
pub(crate) fn plot_sweep(
    path: &std::path::Path,
    name: &str,
    grid: &Grid,
    log_x: &[bool],
    log_y: bool,
    points: &[PlotPoint],
) -> Result<(), CliError> {
    let is_log = |i: usize| log_x.get(i).copied().unwrap_or(false);
    let y = AxisSpec::si("unconfined yield strength f_c", "Pa", log_y);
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
        outer_selection(outer.values.len())
            .into_iter()
            .map(|i| {
                let v = outer.values[i];
                Series::line(
                    format!("{} = {}", outer.key, crate::plot::ticks::short_number(v)),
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
    let x = AxisSpec::of_key(&grid.axes[x_axis].key, is_log(x_axis));
    let outer = grid.axes[0].values.len();
    let title = if grid.axes.len() == 2 && outer > MAX_CURVES {
        format!(
            "f_c of {name} ({} of {outer} values of {}, ends included)",
            series.len(),
            grid.axes[0].key
        )
    } else {
        format!("f_c of {name}")
    };
    line_plot(path, &title, &x, &y, &series)
}
