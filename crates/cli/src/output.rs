//! Output formats and atomic output files.
//!
//! Results go to stdout or to `--output FILE`; a file is written to a temporary sibling and
//! renamed into place only when the command succeeds, so a failed or interrupted run leaves the
//! old file (or none), never a partial one.

use crate::error::CliError;
use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// `--format text|json|csv`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// For people: aligned columns or `name: value` lines.
    Text,
    /// Machine-readable JSON (an object for one point, an array for a batch).
    Json,
    /// Machine-readable CSV with a header line.
    Csv,
}

/// One output value.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A number (always finite by construction of the libraries).
    Num(f64),
    /// A string.
    Str(String),
    /// An absent optional value (empty in CSV, `null` in JSON).
    Missing,
}

/// Where output goes: stdout, or a temporary file renamed into place at the end.
pub struct Sink {
    writer: BufWriter<Box<dyn Write>>,
    target: Option<(PathBuf, PathBuf)>,
}

impl Sink {
    /// Opens stdout (`None`) or a temporary file next to `path`.
    pub fn open(path: Option<&Path>) -> Result<Self, CliError> {
        match path {
            None => Ok(Self {
                writer: BufWriter::with_capacity(1 << 16, Box::new(io::stdout().lock())),
                target: None,
            }),
            Some(p) => {
                let name = p.file_name().ok_or_else(|| {
                    CliError::input(format!("--output {}: not a file name", p.display()))
                })?;
                let mut tmp_name = std::ffi::OsString::from(".");
                tmp_name.push(name);
                tmp_name.push(format!(".tmp-{}", std::process::id()));
                let tmp = p.with_file_name(tmp_name);
                let file = File::create(&tmp)
                    .map_err(|e| CliError::io(&format!("--output {}", p.display()), e))?;
                Ok(Self {
                    writer: BufWriter::with_capacity(1 << 16, Box::new(file)),
                    target: Some((tmp, p.to_path_buf())),
                })
            }
        }
    }

    /// The underlying writer.
    pub fn writer(&mut self) -> &mut dyn Write {
        &mut self.writer
    }

    /// Flushes and, for a file, renames the temporary file into place.
    pub fn finish(mut self) -> Result<(), CliError> {
        self.writer.flush().map_err(|e| CliError::io("output", e))?;
        if let Some((tmp, dest)) = self.target.take() {
            std::fs::rename(&tmp, &dest)
                .map_err(|e| CliError::io(&format!("--output {}", dest.display()), e))?;
        }
        Ok(())
    }
}

impl Drop for Sink {
    fn drop(&mut self) {
        // Not finished: remove the temporary file so no partial output is left behind.
        if let Some((tmp, _)) = self.target.take() {
            let _ = std::fs::remove_file(tmp);
        }
    }
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_owned()
    }
}

fn plain(v: &Value) -> String {
    match v {
        Value::Num(x) => format!("{x:?}"),
        Value::Str(s) => s.clone(),
        Value::Missing => String::new(),
    }
}

fn json(v: &Value) -> serde_json::Value {
    match v {
        Value::Num(x) => serde_json::Number::from_f64(*x)
            .map(serde_json::Value::Number)
            .unwrap_or(serde_json::Value::Null),
        Value::Str(s) => serde_json::Value::String(s.clone()),
        Value::Missing => serde_json::Value::Null,
    }
}

/// Streams records with fixed columns in one format.
pub struct RecordWriter<'a> {
    format: Format,
    columns: Vec<String>,
    rows: usize,
    single: bool,
    sink: &'a mut dyn Write,
}

impl<'a> RecordWriter<'a> {
    /// Starts a table (`single = false`) or a single record (`single = true`).
    pub fn new(
        sink: &'a mut dyn Write,
        format: Format,
        columns: impl IntoIterator<Item = impl Into<String>>,
        single: bool,
    ) -> Result<Self, CliError> {
        let mut w = Self {
            format,
            columns: columns.into_iter().map(Into::into).collect(),
            rows: 0,
            single,
            sink,
        };
        match (format, single) {
            (Format::Csv, _) => {
                let line = w.columns.join(",");
                w.line(&line)?;
            }
            (Format::Text, false) => {
                let line = w
                    .columns
                    .iter()
                    .map(|c| format!("{c:>24}"))
                    .collect::<Vec<_>>()
                    .join(" ");
                w.line(line.trim_start())?;
            }
            (Format::Json, false) => w.raw("[")?,
            _ => {}
        }
        Ok(w)
    }

    fn raw(&mut self, s: &str) -> Result<(), CliError> {
        self.sink
            .write_all(s.as_bytes())
            .map_err(|e| CliError::io("output", e))
    }

    fn line(&mut self, s: &str) -> Result<(), CliError> {
        self.raw(s)?;
        self.raw("\n")
    }

    /// Writes one record; `values` must match the columns.
    pub fn write(&mut self, values: &[Value]) -> Result<(), CliError> {
        debug_assert_eq!(values.len(), self.columns.len());
        match (self.format, self.single) {
            (Format::Csv, _) => {
                let line = values
                    .iter()
                    .map(|v| csv_field(&plain(v)))
                    .collect::<Vec<_>>()
                    .join(",");
                self.line(&line)?;
            }
            (Format::Text, true) => {
                let width = self.columns.iter().map(|c| c.len()).max().unwrap_or(0);
                let lines: Vec<String> = self
                    .columns
                    .iter()
                    .zip(values)
                    .map(|(c, v)| format!("{c:<width$}  {}", plain(v)))
                    .collect();
                for l in lines {
                    self.line(&l)?;
                }
            }
            (Format::Text, false) => {
                let line = values
                    .iter()
                    .map(|v| format!("{:>24}", plain(v)))
                    .collect::<Vec<_>>()
                    .join(" ");
                self.line(line.trim_start())?;
            }
            (Format::Json, single) => {
                let mut map = serde_json::Map::new();
                for (c, v) in self.columns.iter().zip(values) {
                    map.insert(c.clone(), json(v));
                }
                let text = serde_json::Value::Object(map).to_string();
                if single {
                    self.line(&text)?;
                } else {
                    let sep = if self.rows == 0 { "\n" } else { ",\n" };
                    self.raw(sep)?;
                    self.raw(&text)?;
                }
            }
        }
        self.rows += 1;
        Ok(())
    }

    /// Closes the table (the JSON array).
    pub fn finish(mut self) -> Result<(), CliError> {
        if self.format == Format::Json && !self.single {
            let end = if self.rows == 0 { "]\n" } else { "\n]\n" };
            self.raw(end)?;
        }
        Ok(())
    }
}
