//! `cohesion force capillary|vdw|viscous`: one contact, from flags or a streamed CSV batch.
//!
//! One module per force family (its flags, input schema, output columns and row evaluation);
//! this one holds what they share: the common options, the two bodies, and the driver that
//! evaluates a flag point or every CSV row.

mod capillary;
mod vdw;
mod viscous;

pub use capillary::CapillaryArgs;
pub use vdw::VdwArgs;
pub(crate) use vdw::vdw_quantities;
pub use viscous::ViscousArgs;

use crate::error::CliError;
use crate::input::{Chunk, ColumnAt, Fields, Header, Row, Schema, for_each_csv_chunk_with};
use crate::output::{CsvRenderer, Format, RecordWriter, Sink, Value};
use crate::warn_once::WarnOnce;
use clap::{Args, Subcommand};
use cohesion_forces::Geometry;
use cohesion_forces::plausible::Quantity;
use std::path::PathBuf;

/// The three force families.
#[derive(Debug, Subcommand)]
pub enum ForceCommand {
    /// Liquid-bridge force (columns geometry,r1_m,r2_m,volume_m3,contact_angle_deg,surface_tension_n_m,separation_m).
    Capillary(CapillaryArgs),
    /// van der Waals force and energy (columns geometry,r1_m,r2_m,hamaker_j,separation_m).
    Vdw(VdwArgs),
    /// Viscous (Reynolds lubrication) force (columns geometry,r1_m,r2_m,viscosity_pa_s,speed_m_s,separation_m).
    Viscous(ViscousArgs),
}

/// Options every force command shares.
#[derive(Debug, Args)]
pub struct Common {
    /// Read many points from a CSV file ('-' for stdin) instead of the flags.
    #[arg(long, value_name = "FILE|-")]
    pub input: Option<PathBuf>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Text)]
    pub format: Format,
    /// Write the result to FILE (atomically) instead of stdout.
    #[arg(long, value_name = "FILE")]
    pub output: Option<PathBuf>,
    /// Worker threads for an --input batch (default: every core). The output is the same,
    /// byte for byte, for any count.
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// With --input, a row that cannot be evaluated: `stop` ends the batch with its error (an
    /// --output file is not written); `record` writes it with its input echoed, its results
    /// empty and the error in a last column `error` (empty for every other row), and goes on.
    #[arg(long, value_enum, default_value_t = OnError::Stop)]
    pub on_error: OnError,
}

/// `--on-error`: what a batch does with a row it cannot evaluate.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum OnError {
    /// The batch ends with the row's error (exit 2 or 1); an --output file is not written.
    Stop,
    /// The row is written with its error in the column `error`; the batch goes on (exit 0,
    /// the count of such rows said on stderr).
    Record,
}

/// The two bodies, shared by every force command.
#[derive(Debug, Args)]
pub struct PairArgs {
    /// sphere-sphere or sphere-plane (vdw also: plate-plate, crossed-cylinders, parallel-cylinders).
    #[arg(long)]
    pub geometry: Option<String>,
    /// Radius of the first body (m); ignored for plate-plate.
    #[arg(long = "r1-m")]
    pub r1_m: Option<f64>,
    /// Radius of the second body (m); ignored for sphere-plane and plate-plate.
    #[arg(long = "r2-m")]
    pub r2_m: Option<f64>,
}

impl PairArgs {
    /// The flag values as named input fields.
    fn fields(&self) -> [(&'static str, Option<String>); 3] {
        [
            ("geometry", self.geometry.clone()),
            ("r1_m", self.r1_m.map(|v| v.to_string())),
            ("r2_m", self.r2_m.map(|v| v.to_string())),
        ]
    }
}

fn number_field(name: &'static str, v: Option<f64>) -> (&'static str, Option<String>) {
    (name, v.map(|v| v.to_string()))
}

/// Runs one force command.
pub fn run(command: ForceCommand) -> Result<(), CliError> {
    let warn = WarnOnce::default();
    match command {
        ForceCommand::Capillary(a) => capillary::run(a, &warn),
        ForceCommand::Vdw(a) => vdw::run(a, &warn),
        ForceCommand::Viscous(a) => viscous::run(a, &warn),
    }
}

/// Rows of a batch evaluated together (in parallel), then written in input order: the memory
/// a batch holds, whatever its length.
const CHUNK_ROWS: usize = 4096;

/// Evaluates the flag point or every CSV row and streams the records; `columns` gives the
/// output columns from the input's header (the flags' names for a single point). A batch is
/// evaluated by chunks of [`CHUNK_ROWS`] rows on `--threads` workers; each row's warnings are
/// collected and said in input order with its record, and the first error in input order ends
/// the batch (nothing is written), so the output and the warnings do not depend on the thread
/// count. `prepare` reads the header once (where each column a row needs is) and `eval` gets
/// what it made with every row.
fn drive<P: Sync>(
    common: &Common,
    flags: &[(&'static str, Option<String>)],
    schema: &Schema<'_>,
    columns: &dyn Fn(&Header) -> Vec<&'static str>,
    warn: &WarnOnce,
    prepare: impl Fn(&Header) -> P,
    eval: impl Fn(&P, &Row<'_>, &WarnOnce, &mut Vec<Value>) -> Result<(), CliError> + Sync,
) -> Result<(), CliError> {
    // Every batch also takes the pair labels `i` and `j` (as `contacts --pairs` writes them),
    // echoed first.
    let optional: Vec<&str> = schema.optional.iter().copied().chain(LABELS).collect();
    let schema = &Schema {
        required: schema.required,
        optional: &optional,
    };
    let record = common.on_error == OnError::Record;
    if record && common.input.is_none() {
        return Err(CliError::input(
            "--on-error record goes with --input (a single point's error is the command's)",
        ));
    }
    let columns = &|header: &Header| {
        let mut c: Vec<&'static str> = LABELS.into_iter().filter(|l| header.has(l)).collect();
        c.extend(columns(header));
        if record {
            c.push(ERROR_COLUMN);
        }
        c
    };
    // Where each column is, found once per header and passed to every row (by name in every
    // row, the lookups' string compares took 6.5 % of an `auto` batch's instructions,
    // callgrind: 20 098 a row against 18 787).
    let prepare = |header: &Header| (Labels::of(header), prepare(header));
    let eval = |plan: &(Labels, P), row: &Row<'_>, warn: &WarnOnce, values: &mut Vec<Value>| {
        plan.0.push(row, values)?;
        eval(&plan.1, row, warn, values)
    };
    if common.input.is_some()
        && let Some((name, _)) = flags.iter().find(|(_, v)| v.is_some())
    {
        return Err(CliError::input(format!(
            "--{} cannot be combined with --input (give it as a column instead)",
            name.replace('_', "-")
        )));
    }
    // A bad --threads is refused with or without --input.
    let pool = crate::threads::pool(common.threads)?;
    let mut sink = Sink::open(common.output.as_deref())?;
    {
        let out = match &common.input {
            None => {
                let names: Vec<&str> = flags.iter().map(|(n, _)| *n).collect();
                let header = Header::canonical(&names);
                let fields =
                    Fields::from_texts(flags.iter().map(|(_, v)| v.as_deref().unwrap_or("")));
                let mut out =
                    RecordWriter::new(sink.writer(), common.format, columns(&header), true)?;
                let row = Row::new(&header, &fields, None);
                let mut values = Vec::new();
                eval(&prepare(&header), &row, warn, &mut values)?;
                out.write(&values)?;
                out
            }
            Some(path) => {
                let progress = batch_progress();
                let mut failed = FailedRows::default();
                let (out, _) = for_each_csv_chunk_with(
                    path,
                    schema,
                    CHUNK_ROWS,
                    |header| {
                        let out = RecordWriter::new(
                            sink.writer(),
                            common.format,
                            columns(header),
                            false,
                        )?;
                        Ok((out, prepare(header)))
                    },
                    |(out, plan), header, rows| {
                        let eval = |row: &Row<'_>, warn: &WarnOnce, values: &mut Vec<Value>| {
                            eval(plan, row, warn, values)
                        };
                        // CSV records are rendered by the workers, the error column (empty on
                        // a good row) included.
                        let render = (common.format == Format::Csv).then(|| Render {
                            columns: columns(header).len(),
                            error_column: record,
                        });
                        let blocks = evaluate_chunk(&pool, header, rows, &eval, render);
                        let names = if record { columns(header) } else { Vec::new() };
                        let failures = record.then_some((&mut failed, &names[..]));
                        write_chunk(out, header, rows, blocks, warn, failures)?;
                        if let Some(bar) = &progress {
                            bar.inc(rows.len() as u64);
                        }
                        Ok(())
                    },
                )?;
                if let Some(bar) = progress {
                    bar.finish_and_clear();
                }
                failed.say();
                out
            }
        };
        out.finish()?;
    }
    sink.finish()
}

/// The optional pair-label columns of every batch: indices of the two spheres of a contact.
const LABELS: [&str; 2] = ["i", "j"];

/// Writes a chunk's evaluated blocks in input order, replaying each row's warnings. A row's
/// error ends the batch, or with `failures` (`--on-error record`: the tally and the output
/// columns) is written as its record, every good row then getting an empty `error`.
fn write_chunk(
    out: &mut RecordWriter<'_>,
    header: &Header,
    rows: &Chunk,
    blocks: Vec<Block>,
    warn: &WarnOnce,
    mut failures: Option<(&mut FailedRows, &[&'static str])>,
) -> Result<(), CliError> {
    let mut rows = rows.iter();
    for block in blocks {
        // The rendered records of consecutive good rows go out in one write.
        let mut pending = 0..0;
        for (evaluated, row_warnings) in block.rows {
            let (fields, line) = rows.next().ok_or_else(|| {
                CliError::Failure("internal: more evaluated rows than read".into())
            })?;
            warn.replay(row_warnings);
            if let (Ok(Evaluated::Csv(end)), tally) = (&evaluated, failures.as_mut()) {
                if let Some((tally, _)) = tally {
                    tally.rows += 1;
                }
                pending.end = *end;
                continue;
            }
            out.write_rendered(&block.csv[pending.clone()])?;
            pending = pending.end..pending.end;
            match (evaluated, failures.as_mut()) {
                (Ok(Evaluated::Csv(_)), _) => {}
                (Ok(Evaluated::Values(v)), None) => out.write(&v)?,
                (Err(e), None) => return Err(e),
                (Ok(Evaluated::Values(mut v)), Some((tally, _))) => {
                    tally.rows += 1;
                    v.push(Value::Missing);
                    out.write(&v)?;
                }
                (Err(e), Some((tally, columns))) => {
                    tally.rows += 1;
                    let row = Row::of(header, fields, Some(line));
                    out.write(&tally.record(&row, columns, &e))?;
                }
            }
        }
        out.write_rendered(&block.csv[pending])?;
    }
    Ok(())
}

/// The last column of a batch run with `--on-error record`.
const ERROR_COLUMN: &str = "error";

/// The rows of a batch, and those `--on-error record` wrote with their error.
#[derive(Debug, Default)]
struct FailedRows {
    rows: u64,
    failed: u64,
    first: Option<String>,
}

impl FailedRows {
    /// The record of a row that could not be evaluated: each input column echoed (a number in
    /// SI, else its text), every result empty, the error last.
    fn record(&mut self, row: &Row<'_>, columns: &[&'static str], e: &CliError) -> Vec<Value> {
        let message = e.to_string();
        self.failed += 1;
        self.first.get_or_insert_with(|| message.clone());
        let mut values: Vec<Value> = columns
            .iter()
            .take(columns.len().saturating_sub(1))
            .map(|&name| echo(row, name))
            .collect();
        values.push(Value::Str(message));
        values
    }

    /// Says on stderr how many rows were written with an error, and the first.
    fn say(&self) {
        if let Some(first) = &self.first {
            eprintln!(
                "cohesion: warning: {} of {} rows could not be evaluated; their `{ERROR_COLUMN}` column says why (the first: {first})",
                self.failed, self.rows
            );
        }
    }
}

/// An input column of a row that could not be evaluated, as written back so that every column
/// keeps its type: the geometry as its text, a pair label as an integer, a number in SI; a value
/// that is not of its column's type (the error quotes it) and a result column empty.
fn echo(row: &Row<'_>, name: &str) -> Value {
    if !row.has_column(name) {
        return Value::Missing;
    }
    let text = row.text(name);
    if name == "geometry" {
        return text.map_or(Value::Missing, |t| Value::Str(t.to_string()));
    }
    if LABELS.contains(&name) {
        return text
            .and_then(|t| t.parse::<u32>().ok())
            .map_or(Value::Missing, |i| Value::Int(i64::from(i)));
    }
    match row.optional_number(name) {
        Ok(Some(x)) if x.is_finite() => Value::Num(x),
        _ => Value::Missing,
    }
}

/// Where a batch's pair labels are ([`LABELS`]), found once per header.
struct Labels([ColumnAt<'static>; 2]);

impl Labels {
    fn of(header: &Header) -> Self {
        Self(LABELS.map(|l| header.column(l)))
    }

    /// Appends a row's pair labels (each a non-negative integer) to `values`.
    fn push(&self, row: &Row<'_>, values: &mut Vec<Value>) -> Result<(), CliError> {
        for c in self.0.iter().filter(|c| c.is_present()) {
            let text = row.text_at(*c).unwrap_or("");
            let label = text.parse::<u32>().map_err(|_| {
                row.context(CliError::input(format!(
                    "{} = '{text}': a pair label must be a non-negative integer (a sphere's index)",
                    c.name()
                )))
            })?;
            values.push(Value::Int(i64::from(label)));
        }
        Ok(())
    }
}

/// A row as a worker leaves it: its values, or (a CSV table) where its rendered record ends in
/// its block's bytes (it starts where the row before it ended).
enum Evaluated {
    Values(Vec<Value>),
    Csv(usize),
}

/// Consecutive rows of a chunk as one worker evaluated them: a CSV table's records rendered
/// into one buffer (no allocation per row), and each row's outcome with its own warnings.
struct Block {
    csv: Vec<u8>,
    rows: Vec<(Result<Evaluated, CliError>, WarnOnce)>,
}

/// The rows of a [`Block`]: enough to share a chunk out over the workers (a chunk of
/// [`CHUNK_ROWS`] is 64 blocks), few enough that the per-block allocations are negligible.
const BLOCK_ROWS: usize = 64;

/// How the workers render a CSV table's records: its column count, and whether a good row gets
/// the empty `error` column of `--on-error record`.
#[derive(Clone, Copy)]
struct Render {
    columns: usize,
    error_column: bool,
}

/// Every row of a chunk evaluated on the pool by blocks, in input order, each row with its own
/// warnings; a CSV table's records rendered there too (`render`).
fn evaluate_chunk(
    pool: &rayon::ThreadPool,
    header: &Header,
    rows: &Chunk,
    eval: &(impl Fn(&Row<'_>, &WarnOnce, &mut Vec<Value>) -> Result<(), CliError> + Sync),
    render: Option<Render>,
) -> Vec<Block> {
    use rayon::prelude::*;
    let starts: Vec<usize> = (0..rows.len()).step_by(BLOCK_ROWS).collect();
    pool.install(|| {
        starts
            .par_iter()
            .map_init(
                || (render.map(|r| CsvRenderer::new(r.columns)), Vec::new()),
                |(renderer, values), &start| {
                    let records = start..(start + BLOCK_ROWS).min(rows.len());
                    // A record is about 250 bytes: the buffer rarely grows.
                    let mut block = Block {
                        csv: Vec::with_capacity(render.map_or(0, |_| 256 * records.len())),
                        rows: Vec::with_capacity(records.len()),
                    };
                    for (fields, line) in records.filter_map(|k| rows.get(k)) {
                        let row_warnings = WarnOnce::collecting();
                        values.clear();
                        let evaluated =
                            eval(&Row::of(header, fields, Some(line)), &row_warnings, values)
                                .and_then(|()| match (renderer.as_mut(), render) {
                                    (Some(r), Some(how)) => {
                                        if how.error_column {
                                            values.push(Value::Missing);
                                        }
                                        r.render_into(values, &mut block.csv)?;
                                        Ok(Evaluated::Csv(block.csv.len()))
                                    }
                                    _ => Ok(Evaluated::Values(std::mem::take(values))),
                                });
                        block.rows.push((evaluated, row_warnings));
                    }
                    block
                },
            )
            .collect()
    })
}

/// A row counter on an interactive stderr (a long batch shows that it is working and how
/// fast); nothing when stderr is a file or a pipe.
fn batch_progress() -> Option<indicatif::ProgressBar> {
    use std::io::IsTerminal;
    std::io::stderr().is_terminal().then(|| {
        let bar = indicatif::ProgressBar::new_spinner();
        bar.set_style(
            indicatif::ProgressStyle::with_template("{spinner} {human_pos} rows in {elapsed}")
                .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
        );
        bar.enable_steady_tick(std::time::Duration::from_millis(200));
        bar
    })
}

fn num(x: f64) -> Value {
    Value::Num(x)
}

fn opt_num(x: Option<f64>) -> Value {
    x.map_or(Value::Missing, Value::Num)
}

/// Where a pair's columns are (`geometry`, `r1_m`, `r2_m`), found once per header.
#[derive(Debug, Clone, Copy)]
struct PairColumns {
    geometry: ColumnAt<'static>,
    r1: ColumnAt<'static>,
    r2: ColumnAt<'static>,
}

impl PairColumns {
    fn of(header: &Header) -> Self {
        Self {
            geometry: header.column("geometry"),
            r1: header.column("r1_m"),
            r2: header.column("r2_m"),
        }
    }
}

/// A row's pair: its geometry, the geometry's name, R₁ and the R₂ echoed (m).
fn sphere_geometry(
    row: &Row<'_>,
    at: &PairColumns,
) -> Result<(Geometry, &'static str, f64, Option<f64>), CliError> {
    let name = row.required_text_at(at.geometry)?;
    let r1 = row.number_at(at.r1)?;
    // A plane has no second radius: a value in the column is checked, not used, not echoed.
    let r2 = if name == "sphere-plane" {
        row.optional_number_at(at.r2)?;
        None
    } else if name == "sphere-sphere" {
        Some(row.number_at(at.r2)?)
    } else {
        None
    };
    let geometry = Geometry::from_name(name, r1, r2).map_err(|e| row.context(e))?;
    Ok((geometry, geometry.name(), r1, r2))
}

/// Warns (once per column) about radii that look like unit slips.
fn check_radii(row: &Row<'_>, r1: f64, r2: Option<f64>, warn: &WarnOnce) {
    warn.check(Quantity::particle_radius("r1_m"), r1, row.line());
    if let Some(r2) = r2.filter(|r| r.is_finite()) {
        warn.check(Quantity::particle_radius("r2_m"), r2, row.line());
    }
}
