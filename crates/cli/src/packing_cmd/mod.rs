//! `cohesion contacts FILE` ([`contacts`]), `cohesion mixture` ([`mixture`]) and `cohesion pack`
//! ([`pack`]).

use crate::error::CliError;
use crate::output::{Format, Sink, write_json_pretty};
use clap::Args;
use cohesion_packing::contacts::{ContactOptions, ContactStats};
use cohesion_packing::io::{Frames, Packing, read_lammps_dump_frames, read_packing};
use cohesion_packing::mixture::MixtureModel;
use cohesion_packing::mixture::report::{MixtureRequest, PackingFractionModel, mixture_report};
use cohesion_packing::psd::SizeDistribution;
use serde_json::{Value, json};
use std::io::Write;
use std::path::PathBuf;

pub(crate) mod contacts;
mod mixture;
mod mixture_accuracy;
mod pack;
mod pairs;
mod psd;

pub use contacts::{ContactsArgs, contacts};
pub use mixture::{MixtureArgs, mixture, parse_class};
pub use pack::{PackArgs, pack};

/// `--format-in`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum InputFormat {
    /// `x y z r` lines with a `# box ...` header.
    Packing,
    /// LAMMPS/LIGGGHTS text dump (last frame).
    LammpsDump,
    /// LAMMPS/LIGGGHTS data file, atom_style sphere (read as periodic unless its title says
    /// walls).
    LammpsData,
}

/// `pack --format`: the file written.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PackingFormat {
    /// `x y z r` lines with a `# box ...` header and the report in comments.
    Packing,
    /// LAMMPS/LIGGGHTS data file (`read_data`), atom_style sphere, SI units; needs --density.
    LammpsData,
}

/// `mixture --packing-model`: how the packing fraction of a mixture is predicted.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum PackingModel {
    /// de Larrard's compressible packing model (monosize 0.64, compaction index K = 9).
    Cpm,
    /// Yu and Standish's linear packing model (monosize 0.64).
    YuStandish,
    /// The compressible packing model refitted to frictionless jammed packings (monosize 0.64).
    CpmJammed,
}

fn write_value(
    sink: &mut Sink,
    format: Format,
    v: &Value,
    text: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), CliError> {
    let w = sink.writer();
    match format {
        Format::Json => write_json_pretty(w, v),
        Format::Csv => write_long_csv(w, v),
        Format::Text => text(w).map_err(|e| CliError::io("output", e)),
    }
}

/// The numbers of a report as a long table, one value per cell: `quantity,i,j,value`, where
/// `i` (and `j`) index the class (pair) of a per-class (per-pair) quantity and are empty for a
/// scalar; a histogram's `i` is the contact count. Text notes (the models used) are in the text
/// and JSON formats only.
fn write_long_csv(w: &mut dyn Write, v: &Value) -> Result<(), CliError> {
    write_long_tables(w, &[(None, v)])
}

/// Several reports in one long table; where a report has a timestep (a dump's frames), a first
/// column `timestep` says which.
fn write_long_tables(w: &mut dyn Write, tables: &[(Option<u64>, &Value)]) -> Result<(), CliError> {
    use crate::output::{RecordWriter, Value as Cell};
    let timesteps = tables.iter().any(|t| t.0.is_some());
    let mut columns = vec!["quantity", "i", "j", "value"];
    if timesteps {
        columns.insert(0, "timestep");
    }
    let mut out = RecordWriter::new(w, Format::Csv, columns, false)?;
    for (timestep, v) in tables {
        for row in long_rows(v) {
            if timesteps {
                let t = timestep.map_or(Cell::Missing, |t| Cell::Int(t as i64));
                let [q, i, j, x] = row;
                out.write(&[t, q, i, j, x])?;
            } else {
                out.write(&row)?;
            }
        }
    }
    out.finish()
}

/// The rows `quantity, i, j, value` of one report ([`write_long_csv`]).
fn long_rows(v: &Value) -> Vec<[crate::output::Value; 4]> {
    use crate::output::Value as Cell;
    let mut rows = Vec::new();
    let cell = |x: &Value| match x {
        Value::Number(n) => match (n.as_i64(), n.as_f64()) {
            (Some(i), _) => Some(Cell::Int(i)),
            (None, Some(f)) => Some(Cell::Num(f)),
            (None, None) => None,
        },
        Value::Null => Some(Cell::Missing),
        _ => None,
    };
    let index = |k: usize| Cell::Int(k as i64);
    for (name, value) in v.as_object().into_iter().flatten() {
        let q = || Cell::Str(name.clone());
        match value {
            Value::Array(items) => {
                for (i, item) in items.iter().enumerate() {
                    if let Value::Array(row) = item {
                        for (j, x) in row.iter().enumerate() {
                            if let Some(c) = cell(x) {
                                rows.push([q(), index(i), index(j), c]);
                            }
                        }
                    } else if let Value::Object(fields) = item {
                        // Per-class records (`classes`): `classes.radius_m` at i, a per-class
                        // histogram at (i, contact count).
                        for (field, x) in fields {
                            let fq = || Cell::Str(format!("{name}.{field}"));
                            match x {
                                Value::Array(xs) => {
                                    for (j, x) in xs.iter().enumerate() {
                                        if let Some(c) = cell(x) {
                                            rows.push([fq(), index(i), index(j), c]);
                                        }
                                    }
                                }
                                x => {
                                    if let Some(c) = cell(x) {
                                        rows.push([fq(), index(i), Cell::Missing, c]);
                                    }
                                }
                            }
                        }
                    } else if let Some(c) = cell(item) {
                        rows.push([q(), index(i), Cell::Missing, c]);
                    }
                }
            }
            Value::Object(pairs) => {
                for (key, x) in pairs {
                    let (i, j) = key.split_once('-').unwrap_or((key.as_str(), ""));
                    let parse = |t: &str| t.parse::<i64>().map_or(Cell::Missing, Cell::Int);
                    if let Some(c) = cell(x) {
                        rows.push([q(), parse(i), parse(j), c]);
                    }
                }
            }
            scalar => {
                if let Some(c) = cell(scalar) {
                    rows.push([q(), Cell::Missing, Cell::Missing, c]);
                }
            }
        }
    }
    rows
}
