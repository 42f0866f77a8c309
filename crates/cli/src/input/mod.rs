//! The one input-checking layer every CSV reader of the command line goes through (force
//! batches, shear-test, `fit perc`, `fit afm`).
//!
//! - [`lines`]: physical lines, numbered right for `\n`, `\r\n` and `\r`, each at most 1 MiB;
//! - [`header`]: the header resolved against the accepted columns (case, units `_kpa`/`_um`,
//!   unknown, repeated and missing columns are errors naming the column, line and accepted set);
//! - [`row`]: a record with named fields, numbers in SI, errors naming field and line.
//!
//! Blank lines and lines starting with `#` are skipped; a UTF-8 byte-order mark is dropped;
//! fields are trimmed; every record has as many fields as the header.

pub mod chunk;
pub mod header;
pub mod lines;
pub mod row;

pub use chunk::Chunk;
pub use header::{ColumnAt, Header, Schema};
pub use row::{Fields, Row};

use crate::error::CliError;
use std::io::{BufRead, BufReader, Read};
use std::path::Path;

/// Reads CSV rows of `path` (or stdin, `-`) under `schema` and calls `each` on every row,
/// streaming.
pub fn for_each_csv_row(
    path: &Path,
    schema: &Schema<'_>,
    mut each: impl FnMut(&Row<'_>) -> Result<(), CliError>,
) -> Result<(), CliError> {
    for_each_csv_row_with(path, schema, |_| Ok(()), |_, row| each(row))
}

/// [`for_each_csv_row`] with a state made from the resolved header (`start`, e.g. an output
/// whose columns echo the input's) that every row's `each` gets, and that is returned at the end.
pub fn for_each_csv_row_with<S>(
    path: &Path,
    schema: &Schema<'_>,
    start: impl FnOnce(&Header) -> Result<S, CliError>,
    mut each: impl FnMut(&mut S, &Row<'_>) -> Result<(), CliError>,
) -> Result<S, CliError> {
    let file = path.display().to_string();
    let (mut records, header) = open_records(path, &file, schema)?;
    let mut state = start(&header)?;
    let mut fields = Fields::default();
    while records.next_checked(&mut fields, &header)? {
        each(
            &mut state,
            &Row::new(&header, &fields, Some(records.line())),
        )?;
    }
    Ok(state)
}

/// [`for_each_csv_row_with`] by chunks of at most `chunk` rows (each with its file line), for
/// callers that evaluate a chunk in parallel and write it in input order: memory stays bounded
/// by the chunk. A record with the wrong number of fields ends the chunk before it, so the rows
/// before it are handed on (and their errors come first) before its own error.
///
/// The input is read ahead on a thread of its own: the next chunk is read while `each` works on
/// this one (at most three chunks exist at once: one read, one waiting, one handed on). The
/// chunks, their rows and the errors are those and in the order a reading on the caller's
/// thread gives.
pub fn for_each_csv_chunk_with<S>(
    path: &Path,
    schema: &Schema<'_>,
    chunk: usize,
    start: impl FnOnce(&Header) -> Result<S, CliError>,
    mut each: impl FnMut(&mut S, &Header, &Chunk) -> Result<(), CliError>,
) -> Result<S, CliError> {
    use std::sync::mpsc::{channel, sync_channel};
    let chunk = chunk.max(1);
    std::thread::scope(|scope| {
        let (header_tx, header_rx) = sync_channel::<Result<Header, CliError>>(1);
        let (full_tx, full_rx) = sync_channel::<ReadChunk>(1);
        // Chunks handed back, so that their buffers are reused (no allocation per row).
        let (spare_tx, spare_rx) = channel::<Chunk>();
        scope.spawn(move || {
            let file = path.display().to_string();
            let (mut records, header) = match open_records(path, &file, schema) {
                Ok(opened) => opened,
                Err(e) => {
                    let _ = header_tx.send(Err(e));
                    return;
                }
            };
            if header_tx.send(Ok(header.clone())).is_err() {
                return;
            }
            loop {
                let mut rows = spare_rx.try_recv().unwrap_or_default();
                let ended = read_chunk(&mut records, &header, &mut rows, chunk);
                let last = !matches!(ended, Ok(true));
                // A closed channel: the caller stopped (an error of its own); so does the reader.
                if full_tx.send(ReadChunk { rows, ended }).is_err() || last {
                    return;
                }
            }
        });
        let header = header_rx.recv().map_err(|_| reader_gone())??;
        let mut state = start(&header)?;
        loop {
            let ReadChunk { rows, ended } = full_rx.recv().map_err(|_| reader_gone())?;
            if !rows.is_empty() {
                each(&mut state, &header, &rows)?;
            }
            if !ended? {
                return Ok(state);
            }
            let _ = spare_tx.send(rows);
        }
    })
}

/// A chunk as the reader hands it on: its rows, and whether the input goes on (`Ok(true)`),
/// ended, or failed at the record after them.
struct ReadChunk {
    rows: Chunk,
    ended: Result<bool, CliError>,
}

/// The reader thread ended without a word: it panicked (a bug, said as such).
fn reader_gone() -> CliError {
    CliError::Failure("internal: the input reader stopped unexpectedly".into())
}

/// Reads up to `chunk` records into `rows` (emptied first, its buffers reused), returning
/// whether the input goes on after them; a record of the wrong field count is not kept.
fn read_chunk<R: BufRead>(
    records: &mut Records<'_, R>,
    header: &Header,
    rows: &mut Chunk,
    chunk: usize,
) -> Result<bool, CliError> {
    rows.clear();
    while rows.len() < chunk {
        let Some(r) = records.next_record()? else {
            return Ok(false);
        };
        let count = rows.push(r.text, r.ends, r.line);
        if count != header.len() {
            rows.pop();
            return Err(records.field_count_error(count, header));
        }
    }
    Ok(true)
}

/// The records of an input file or stdin.
type FileRecords<'f> = Records<'f, BufReader<Box<dyn Read>>>;

/// The records of `path` (or stdin, `-`) after its header, resolved against `schema`.
fn open_records<'f>(
    path: &Path,
    file: &'f str,
    schema: &Schema<'_>,
) -> Result<(FileRecords<'f>, Header), CliError> {
    let what = format!("--input {}", path.display());
    let reader: Box<dyn Read> = if path.as_os_str() == "-" {
        Box::new(std::io::stdin().lock())
    } else {
        Box::new(std::fs::File::open(path).map_err(|e| CliError::io(&what, e))?)
    };
    let mut records = Records::new(BufReader::with_capacity(1 << 16, reader), file);
    let mut fields = Fields::default();
    if !records.next_into(&mut fields)? {
        return Err(CliError::input(format!(
            "{file}: no header line (the file is empty or only comments)"
        )));
    }
    let names: Vec<&str> = (0..fields.len()).filter_map(|i| fields.get(i)).collect();
    let header = Header::resolve(&names, schema, file, records.line())?;
    Ok((records, header))
}

/// One record as the parser leaves it, borrowed from its reader: its file line, its text
/// (quotes dropped) and the end of each field in it, untrimmed.
struct Record<'r> {
    line: u64,
    text: &'r str,
    ends: &'r [usize],
}

/// CSV records, one per non-blank, non-comment physical line.
struct Records<'f, R> {
    lines: lines::Lines<R>,
    file: &'f str,
    bytes: Vec<u8>,
    out: Vec<u8>,
    ends: Vec<usize>,
    parser: csv_core::Reader,
}

impl<'f, R: BufRead> Records<'f, R> {
    fn new(reader: R, file: &'f str) -> Self {
        Self {
            lines: lines::Lines::new(reader, format!("--input {file}")),
            file,
            bytes: Vec::new(),
            out: Vec::new(),
            ends: Vec::new(),
            parser: csv_core::Reader::new(),
        }
    }

    /// The line of the last record.
    fn line(&self) -> u64 {
        self.lines.number()
    }

    /// Reads the next record into `fields` and checks its field count against `header`;
    /// `false` at the end of the input.
    fn next_checked(&mut self, fields: &mut Fields, header: &Header) -> Result<bool, CliError> {
        if !self.next_into(fields)? {
            return Ok(false);
        }
        if fields.len() != header.len() {
            return Err(self.field_count_error(fields.len(), header));
        }
        Ok(true)
    }

    /// The error of the last record having `count` fields where `header` has another number.
    fn field_count_error(&self, count: usize, header: &Header) -> CliError {
        CliError::input(format!(
            "{}: line {}: {count} fields where the header has {}",
            self.file,
            self.line(),
            header.len()
        ))
    }

    /// Reads the next record into `fields`; `false` at the end of the input.
    fn next_into(&mut self, fields: &mut Fields) -> Result<bool, CliError> {
        let Some(r) = self.next_record()? else {
            return Ok(false);
        };
        fields.set(r.text, r.ends);
        Ok(true)
    }

    /// Reads and splits the next record; `None` at the end of the input.
    fn next_record(&mut self) -> Result<Option<Record<'_>>, CliError> {
        loop {
            if !self.lines.next_into(&mut self.bytes)? {
                return Ok(None);
            }
            if self.lines.number() == 1 && self.bytes.starts_with(b"\xEF\xBB\xBF") {
                self.bytes.drain(..3);
            }
            let text = std::str::from_utf8(&self.bytes).map_err(|_| {
                CliError::input(format!(
                    "{}: line {}: not valid UTF-8",
                    self.file,
                    self.line()
                ))
            })?;
            let trimmed = text.trim();
            if trimmed.is_empty() || trimmed.starts_with('#') {
                continue;
            }
            return self.parse().map(Some);
        }
    }

    /// Splits the current line into fields (RFC 4180 quoting within the line).
    fn parse(&mut self) -> Result<Record<'_>, CliError> {
        self.bytes.push(b'\n');
        self.out.resize(self.bytes.len(), 0);
        self.ends.resize(self.bytes.len() + 1, 0);
        self.parser.reset();
        let (result, _, nout, nend) =
            self.parser
                .read_record(&self.bytes, &mut self.out, &mut self.ends);
        if result != csv_core::ReadRecordResult::Record {
            return Err(CliError::input(format!(
                "{}: line {}: a quoted field is not closed on its line",
                self.file,
                self.line()
            )));
        }
        // The parser only drops quotes, so a valid UTF-8 line stays valid.
        let text = std::str::from_utf8(&self.out[..nout]).map_err(|_| {
            CliError::input(format!(
                "{}: line {}: not valid UTF-8",
                self.file,
                self.line()
            ))
        })?;
        Ok(Record {
            line: self.lines.number(),
            text,
            ends: &self.ends[..nend],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCHEMA: Schema<'static> = Schema {
        required: &["a_m", "b"],
        optional: &[],
    };

    fn read(bytes: &[u8]) -> Result<Vec<(u64, f64, String)>, String> {
        let mut records = Records::new(bytes, "f.csv");
        let mut fields = Fields::default();
        assert!(records.next_into(&mut fields).map_err(|e| e.to_string())?);
        let names: Vec<&str> = (0..fields.len()).filter_map(|i| fields.get(i)).collect();
        let header =
            Header::resolve(&names, &SCHEMA, "f.csv", records.line()).map_err(|e| e.to_string())?;
        let mut out = Vec::new();
        while records.next_into(&mut fields).map_err(|e| e.to_string())? {
            let row = Row::new(&header, &fields, Some(records.line()));
            out.push((
                records.line(),
                row.number("a_m").map_err(|e| e.to_string())?,
                row.required_text("b")
                    .map_err(|e| e.to_string())?
                    .to_owned(),
            ));
        }
        Ok(out)
    }

    #[test]
    fn line_numbers_count_comments_blank_lines_and_every_line_ending() {
        let want = vec![(4, 2e-6, "x, y".to_owned()), (6, 3.0, "z".to_owned())];
        let unix = b"# made by hand\na_um, b\n\n2,\"x, y\"\n# a comment\n3e6,z\n";
        assert_eq!(read(unix).unwrap(), want);
        let crlf = String::from_utf8(unix.to_vec())
            .unwrap()
            .replace('\n', "\r\n");
        assert_eq!(read(crlf.as_bytes()).unwrap(), want);
        let cr = String::from_utf8(unix.to_vec())
            .unwrap()
            .replace('\n', "\r");
        assert_eq!(read(cr.as_bytes()).unwrap(), want);
        let bom = [b"\xEF\xBB\xBF".as_slice(), unix].concat();
        assert_eq!(read(&bom).unwrap(), want);
    }

    #[test]
    fn a_bad_value_names_its_line() {
        let e = read(b"a_m,b\r\n1,x\r\n\r\n# c\r\nnope,y\r\n").unwrap_err();
        assert!(e.contains("line 5") && e.contains("a_m = 'nope'"), "{e}");
        let e = read(b"a_m,b\n1,\"open\n").unwrap_err();
        assert!(e.contains("line 2") && e.contains("quoted field"), "{e}");
    }
}
