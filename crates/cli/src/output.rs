//! Output formats and atomic output files.
//!
//! Results go to stdout or to `--output FILE`; a file is written to a temporary sibling and
//! renamed into place only when the command succeeds, so a failed or interrupted run leaves the
//! old file (or none), never a partial one.

use crate::error::CliError;
use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

/// Temporary output files not yet renamed into place: removed if the process is interrupted.
static UNFINISHED: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

fn track(tmp: &Path) {
    if let Ok(mut v) = UNFINISHED.lock() {
        v.push(tmp.to_path_buf());
    }
}

fn untrack(tmp: &Path) {
    if let Ok(mut v) = UNFINISHED.lock() {
        v.retain(|p| p != tmp);
    }
}

/// Installs (once) the handler that, on Ctrl-C, SIGTERM or SIGHUP, removes the temporary files
/// of unfinished outputs and exits with code 130, so an interrupted command leaves the old output
/// file or none, and no temporary file. A sweep's resumable `FILE.partial` is kept.
pub fn remove_unfinished_outputs_on_interrupt() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        let _ = ctrlc::set_handler(|| {
            if let Ok(v) = UNFINISHED.lock() {
                for p in v.iter() {
                    let _ = std::fs::remove_file(p);
                }
            }
            std::process::exit(130);
        });
    });
}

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
    /// A count or index, written without a decimal point.
    Int(i64),
    /// A string.
    Str(String),
    /// An absent optional value (empty in CSV, `null` in JSON).
    Missing,
}

/// Where output goes: stdout, or a temporary file renamed into place at the end.
pub struct Sink {
    writer: BufWriter<Box<dyn Write>>,
    target: Option<(PathBuf, PathBuf)>,
    /// A resumable partial file is kept when the command stops early.
    keep_partial: bool,
    /// The option that named the file, for errors (`--output`, `--plot`).
    flag: String,
}

impl Sink {
    /// Opens stdout (`None`) or a temporary file next to `path` (errors name `--output`).
    pub fn open(path: Option<&Path>) -> Result<Self, CliError> {
        Self::open_for("--output", path)
    }

    /// [`Sink::open`] for the file of option `flag` (`--plot`), which errors name.
    pub fn open_for(flag: &str, path: Option<&Path>) -> Result<Self, CliError> {
        match path {
            None => Ok(Self {
                writer: BufWriter::with_capacity(1 << 16, Box::new(io::stdout().lock())),
                target: None,
                keep_partial: false,
                flag: flag.to_owned(),
            }),
            Some(p) => {
                let name = p.file_name().ok_or_else(|| {
                    CliError::input(format!("{flag} {}: not a file name", p.display()))
                })?;
                let mut tmp_name = std::ffi::OsString::from(".");
                tmp_name.push(name);
                tmp_name.push(format!(".tmp-{}", std::process::id()));
                let tmp = p.with_file_name(tmp_name);
                track(&tmp);
                let file = File::create(&tmp).map_err(|e| {
                    untrack(&tmp);
                    CliError::io(&format!("{flag} {}", p.display()), e)
                })?;
                Ok(Self {
                    writer: BufWriter::with_capacity(1 << 16, Box::new(file)),
                    target: Some((tmp, p.to_path_buf())),
                    keep_partial: false,
                    flag: flag.to_owned(),
                })
            }
        }
    }

    /// A resumable CSV output: rows go to `FILE.partial`, which survives an interrupted run and
    /// is renamed to FILE at the end. With `resume`, an existing partial file whose header is
    /// `header` is continued after its last complete line; returns the sink and the number of
    /// complete rows already there (0 for a new file, whose header the caller writes).
    /// `check_row(i, line)` vets the i-th complete row (0-based, after the header) before it is
    /// kept: a partial file that is not this sweep's own output is refused, naming the line.
    pub fn open_resumable(
        path: &Path,
        header: &str,
        resume: bool,
        mut check_row: impl FnMut(usize, &str) -> Result<(), String>,
    ) -> Result<(Self, usize), CliError> {
        let mut name = path.as_os_str().to_owned();
        name.push(".partial");
        let partial = PathBuf::from(name);
        let what = format!("--output {}", path.display());
        let existing = if resume && partial.exists() {
            let text = crate::error::read_utf8_file(&partial, "--resume")?;
            // Only complete lines count; an interrupted last line is dropped.
            let complete = text.rfind('\n').map_or(0, |i| i + 1);
            (complete > 0).then(|| (text[..complete].to_owned(), complete))
        } else {
            None
        };
        let (file, done) = match existing {
            Some((text, complete)) => {
                let mut lines = text.lines();
                if lines.next() != Some(header) {
                    return Err(CliError::input(format!(
                        "--resume: {} was written for a different sweep (its header differs); remove it or drop --resume",
                        partial.display()
                    )));
                }
                let mut done = 0;
                for (i, line) in lines.enumerate() {
                    check_row(i, line).map_err(|m| {
                        CliError::input(format!(
                            "--resume: {}: line {}: {m}; remove the file or drop --resume",
                            partial.display(),
                            i + 2
                        ))
                    })?;
                    done += 1;
                }
                let mut f = std::fs::OpenOptions::new()
                    .write(true)
                    .open(&partial)
                    .map_err(|e| CliError::io(&what, e))?;
                f.set_len(complete as u64)
                    .map_err(|e| CliError::io(&what, e))?;
                use std::io::Seek;
                f.seek(std::io::SeekFrom::End(0))
                    .map_err(|e| CliError::io(&what, e))?;
                (f, done)
            }
            None => {
                let mut f = File::create(&partial).map_err(|e| CliError::io(&what, e))?;
                writeln!(f, "{header}").map_err(|e| CliError::io(&what, e))?;
                (f, 0)
            }
        };
        let sink = Self {
            writer: BufWriter::with_capacity(1 << 16, Box::new(file)),
            target: Some((partial, path.to_path_buf())),
            keep_partial: true,
            flag: "--output".to_owned(),
        };
        Ok((sink, done))
    }

    /// The underlying writer.
    pub fn writer(&mut self) -> &mut dyn Write {
        &mut self.writer
    }

    /// Flushes and, for a file, renames the temporary file into place.
    pub fn finish(mut self) -> Result<(), CliError> {
        self.writer.flush().map_err(|e| CliError::io("output", e))?;
        if let Some((tmp, dest)) = self.target.take() {
            let renamed = std::fs::rename(&tmp, &dest);
            untrack(&tmp);
            if let Err(e) = renamed {
                if !self.keep_partial {
                    let _ = std::fs::remove_file(&tmp);
                }
                return Err(CliError::io(
                    &format!("{} {}", self.flag, dest.display()),
                    e,
                ));
            }
        }
        Ok(())
    }
}

impl Drop for Sink {
    fn drop(&mut self) {
        // Not finished: remove the temporary file so no partial output is left behind (a
        // resumable partial file is kept for `--resume`, under its own name).
        if let Some((tmp, _)) = self.target.take() {
            if self.keep_partial {
                let _ = self.writer.flush();
            } else {
                let _ = std::fs::remove_file(&tmp);
                untrack(&tmp);
            }
        }
    }
}

/// Writes `value` as pretty-printed JSON followed by a newline.
pub fn write_json_pretty<T: serde::Serialize + ?Sized>(
    w: &mut dyn Write,
    value: &T,
) -> Result<(), CliError> {
    let text =
        serde_json::to_string_pretty(value).map_err(|e| CliError::Failure(format!("json: {e}")))?;
    writeln!(w, "{text}").map_err(|e| CliError::io("output", e))
}

fn plain(v: &Value) -> String {
    match v {
        // -0 is written as 0 (a user's `-0` echoed back as `-0.0` reads as a sign error).
        Value::Num(x) => format!("{:?}", x + 0.0),
        Value::Int(i) => i.to_string(),
        Value::Str(s) => s.clone(),
        Value::Missing => String::new(),
    }
}

fn json(v: &Value) -> serde_json::Value {
    match v {
        Value::Num(x) => serde_json::Number::from_f64(*x + 0.0)
            .map(serde_json::Value::Number)
            .unwrap_or(serde_json::Value::Null),
        Value::Int(i) => serde_json::Value::Number((*i).into()),
        Value::Str(s) => serde_json::Value::String(s.clone()),
        Value::Missing => serde_json::Value::Null,
    }
}

/// Where a [`RecordWriter`] writes: through the csv crate (quoting, field counts) for CSV,
/// directly otherwise.
enum Out<'a> {
    Csv(Box<csv::Writer<&'a mut dyn Write>>),
    Plain(&'a mut dyn Write),
}

/// A CSV writer over `sink`: quoted where needed, `\n` line ends, every record as long as the
/// header (a record of another length is an error, not a ragged file).
fn csv_writer(sink: &mut dyn Write) -> csv::Writer<&mut dyn Write> {
    csv::WriterBuilder::new()
        .has_headers(false)
        .flexible(false)
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(sink)
}

fn csv_failure(e: csv::Error) -> CliError {
    match e.into_kind() {
        csv::ErrorKind::Io(io) => CliError::io("output", io),
        other => CliError::Failure(format!("csv output: {other:?}")),
    }
}

/// Streams records with fixed columns in one format.
pub struct RecordWriter<'a> {
    format: Format,
    columns: Vec<String>,
    rows: usize,
    single: bool,
    out: Out<'a>,
}

impl<'a> RecordWriter<'a> {
    /// Starts a table (`single = false`) or a single record (`single = true`).
    pub fn new(
        sink: &'a mut dyn Write,
        format: Format,
        columns: impl IntoIterator<Item = impl Into<String>>,
        single: bool,
    ) -> Result<Self, CliError> {
        let out = if format == Format::Csv {
            Out::Csv(Box::new(csv_writer(sink)))
        } else {
            Out::Plain(sink)
        };
        let mut w = Self {
            format,
            columns: columns.into_iter().map(Into::into).collect(),
            rows: 0,
            single,
            out,
        };
        match (format, single) {
            (Format::Csv, _) => {
                let header = w.columns.clone();
                w.csv_record(header.iter().map(String::as_str))?;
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
        match &mut self.out {
            Out::Plain(w) => w
                .write_all(s.as_bytes())
                .map_err(|e| CliError::io("output", e)),
            Out::Csv(_) => Err(CliError::Failure(
                "internal: raw text written into a CSV table".into(),
            )),
        }
    }

    fn csv_record<'v>(
        &mut self,
        fields: impl IntoIterator<Item = &'v str>,
    ) -> Result<(), CliError> {
        match &mut self.out {
            Out::Csv(w) => w.write_record(fields).map_err(csv_failure),
            Out::Plain(_) => Err(CliError::Failure(
                "internal: a CSV record written into a text table".into(),
            )),
        }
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
                let fields: Vec<String> = values.iter().map(plain).collect();
                self.csv_record(fields.iter().map(String::as_str))?;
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

    /// A CSV table continuing an existing file: no header is written.
    pub fn continuing(
        sink: &'a mut dyn Write,
        columns: impl IntoIterator<Item = impl Into<String>>,
    ) -> Self {
        Self {
            format: Format::Csv,
            columns: columns.into_iter().map(Into::into).collect(),
            rows: 0,
            single: false,
            out: Out::Csv(Box::new(csv_writer(sink))),
        }
    }

    /// Flushes the underlying writer.
    pub fn flush(&mut self) -> Result<(), CliError> {
        match &mut self.out {
            Out::Csv(w) => w.flush(),
            Out::Plain(w) => w.flush(),
        }
        .map_err(|e| CliError::io("output", e))
    }

    /// Closes the table (the JSON array) and flushes what is buffered.
    pub fn finish(mut self) -> Result<(), CliError> {
        if self.format == Format::Json && !self.single {
            let end = if self.rows == 0 { "]\n" } else { "\n]\n" };
            self.raw(end)?;
        }
        self.flush()
    }
}
