//! Input rows: one point from flags, or many from a streamed CSV file.
//!
//! Both are a [`Row`] with named fields, so a command evaluates a flag point and a CSV line the
//! same way, and every error names the field (and, for files, the line).

use crate::error::CliError;
use std::io::{BufRead, BufReader, Read};
use std::path::Path;

/// One input record with named fields.
pub struct Row<'a> {
    header: &'a [String],
    record: &'a csv::StringRecord,
    line: Option<u64>,
}

impl<'a> Row<'a> {
    /// A row of `record` under `header`; `line` is the file line (None for flags).
    pub fn new(header: &'a [String], record: &'a csv::StringRecord, line: Option<u64>) -> Self {
        Self {
            header,
            record,
            line,
        }
    }

    /// The file line of this row (None for flags).
    pub fn line(&self) -> Option<u64> {
        self.line
    }

    /// The column names.
    pub fn header(&self) -> &'a [String] {
        self.header
    }

    /// Wraps an error with the line number of a file row.
    pub fn context(&self, e: impl Into<CliError>) -> CliError {
        match (e.into(), self.line) {
            (CliError::Input(m), Some(line)) => CliError::input(format!("line {line}: {m}")),
            (other, _) => other,
        }
    }

    /// The trimmed text of `name`, or None if the column is absent or empty.
    /// Whether the input has a column `name` (its value may still be empty).
    pub fn has_column(&self, name: &str) -> bool {
        self.header.iter().any(|h| h == name)
    }

    pub fn text(&self, name: &str) -> Option<&'a str> {
        let i = self.header.iter().position(|h| h == name)?;
        let v = self.record.get(i)?.trim();
        if v.is_empty() { None } else { Some(v) }
    }

    fn missing(&self, name: &str) -> CliError {
        match self.line {
            Some(line) => CliError::input(format!("line {line}: missing value for {name}")),
            None => CliError::input(format!(
                "missing --{} (required unless --input is given)",
                name.replace('_', "-")
            )),
        }
    }

    /// A required text field.
    pub fn required_text(&self, name: &str) -> Result<&'a str, CliError> {
        self.text(name).ok_or_else(|| self.missing(name))
    }

    /// A required number.
    pub fn number(&self, name: &str) -> Result<f64, CliError> {
        self.optional_number(name)?
            .ok_or_else(|| self.missing(name))
    }

    /// An optional number: None when absent or empty, an error when not a number.
    pub fn optional_number(&self, name: &str) -> Result<Option<f64>, CliError> {
        match self.text(name) {
            None => Ok(None),
            Some(t) => t.parse::<f64>().map(Some).map_err(|_| {
                self.context(CliError::input(format!("{name} = '{t}' is not a number")))
            }),
        }
    }
}

/// Reads CSV rows from a file or stdin (`-`) and calls `each` on every row, streaming.
pub fn for_each_csv_row(
    path: &Path,
    required: &[&str],
    mut each: impl FnMut(&Row<'_>) -> Result<(), CliError>,
) -> Result<(), CliError> {
    for_each_csv_row_with(path, required, |_| Ok(()), |_, row| each(row))
}

/// [`for_each_csv_row`] with a state made from the header (`start`, e.g. an output whose
/// columns echo the input's) that every row's `each` gets, and that is returned at the end.
pub fn for_each_csv_row_with<S>(
    path: &Path,
    required: &[&str],
    start: impl FnOnce(&[String]) -> Result<S, CliError>,
    mut each: impl FnMut(&mut S, &Row<'_>) -> Result<(), CliError>,
) -> Result<S, CliError> {
    let reader: Box<dyn Read> = if path.as_os_str() == "-" {
        Box::new(std::io::stdin().lock())
    } else {
        Box::new(
            std::fs::File::open(path)
                .map_err(|e| CliError::io(&format!("--input {}", path.display()), e))?,
        )
    };
    let buffered: Box<dyn BufRead> = Box::new(BufReader::with_capacity(1 << 16, reader));
    let mut csv = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .flexible(false)
        .from_reader(buffered);
    let header: Vec<String> = csv
        .headers()
        .map_err(|e| csv_error(path, e))?
        .iter()
        .map(str::to_owned)
        .collect();
    for name in required {
        if !header.iter().any(|h| h == name) {
            return Err(CliError::input(format!(
                "{}: line 1: missing column {name} (expected columns: {})",
                path.display(),
                required.join(",")
            )));
        }
    }
    let mut state = start(&header)?;
    let mut record = csv::StringRecord::new();
    loop {
        match csv.read_record(&mut record) {
            Ok(false) => break,
            Ok(true) => {
                let line = record.position().map(|p| p.line());
                each(&mut state, &Row::new(&header, &record, line))?;
            }
            Err(e) => return Err(csv_error(path, e)),
        }
    }
    Ok(state)
}

fn csv_error(path: &Path, e: csv::Error) -> CliError {
    let line = e.position().map(|p| p.line());
    match e.into_kind() {
        csv::ErrorKind::Io(io) => CliError::io(&format!("--input {}", path.display()), io),
        csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => CliError::input(format!(
            "{}: line {}: {len} fields where the header has {expected_len}",
            path.display(),
            line.unwrap_or(0)
        )),
        csv::ErrorKind::Utf8 { .. } => CliError::input(format!(
            "{}: line {}: not valid UTF-8",
            path.display(),
            line.unwrap_or(0)
        )),
        other => CliError::input(format!("{}: {other:?}", path.display())),
    }
}
