//! Output formats ([`RecordWriter`]: text, JSON, CSV through the csv crate) and where output
//! goes ([`sink`]: stdout, atomic files, special files, resumable sweep files).

mod number;
mod sink;

pub use sink::{Sink, remove_unfinished_outputs_on_interrupt};

use crate::error::CliError;
use std::io::Write;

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
    /// A fixed name (a geometry, a model): a batch row's names without an allocation each.
    Name(&'static str),
    /// An absent optional value (empty in CSV, `null` in JSON).
    Missing,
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
    let mut s = String::new();
    plain_into(&mut s, v);
    s
}

/// Appends the text of `v` to `out`.
fn plain_into(out: &mut String, v: &Value) {
    match v {
        // -0 is written as 0 (a user's `-0` echoed back as `-0.0` reads as a sign error).
        Value::Num(x) => number::push_f64(out, x + 0.0),
        Value::Int(i) => {
            use std::fmt::Write as _;
            let _ = write!(out, "{i}");
        }
        Value::Str(s) => out.push_str(s),
        Value::Name(s) => out.push_str(s),
        Value::Missing => {}
    }
}

fn json(v: &Value) -> serde_json::Value {
    match v {
        Value::Num(x) => serde_json::Number::from_f64(*x + 0.0)
            .map(serde_json::Value::Number)
            .unwrap_or(serde_json::Value::Null),
        Value::Int(i) => serde_json::Value::Number((*i).into()),
        Value::Str(s) => serde_json::Value::String(s.clone()),
        Value::Name(s) => serde_json::Value::String((*s).to_owned()),
        Value::Missing => serde_json::Value::Null,
    }
}

/// Where a [`RecordWriter`] writes: through the csv crate (quoting, field counts) for CSV,
/// directly otherwise.
enum Out<'a> {
    Csv(Box<csv::Writer<Held<'a>>>),
    Plain(&'a mut dyn Write),
}

/// The sink under a csv writer, holding back the writer's flush on drop: a table dropped
/// unfinished (its first row failed) must not push its header out through the sink; an explicit
/// [`RecordWriter::flush`] flushes the sink itself.
struct Held<'a> {
    /// In a cell so that [`RecordWriter::write_rendered`] reaches it through the csv writer's
    /// shared reference.
    sink: std::cell::RefCell<&'a mut dyn Write>,
    /// Set while an explicit flush passes through.
    pass: std::cell::Cell<bool>,
}

impl Write for Held<'_> {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.sink.get_mut().write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        if self.pass.get() {
            self.sink.get_mut().flush()
        } else {
            Ok(())
        }
    }
}

/// The settings of every CSV table this tool writes (the table's own writer and the workers'
/// [`CsvRenderer`]s): no header row of the crate's own, `\n` line ends, every record as long as
/// the first.
fn csv_builder() -> csv::WriterBuilder {
    let mut b = csv::WriterBuilder::new();
    b.has_headers(false)
        .flexible(false)
        .terminator(csv::Terminator::Any(b'\n'));
    b
}

/// A CSV writer over `sink`: quoted where needed, `\n` line ends, every record as long as the
/// header (a record of another length is an error, not a ragged file).
fn csv_writer(sink: &mut dyn Write) -> csv::Writer<Held<'_>> {
    csv_builder().from_writer(Held {
        sink: std::cell::RefCell::new(sink),
        pass: std::cell::Cell::new(false),
    })
}

fn csv_failure(e: csv::Error) -> CliError {
    match e.into_kind() {
        csv::ErrorKind::Io(io) => CliError::io("output", io),
        other => CliError::Failure(format!("csv output: {other:?}")),
    }
}

/// Appends the text of each value to `text` and the end of each to `ends` (both cleared first):
/// one CSV row's fields, without allocating per value.
fn fill_fields(text: &mut String, ends: &mut Vec<usize>, values: &[Value]) {
    text.clear();
    ends.clear();
    for v in values {
        plain_into(text, v);
        ends.push(text.len());
    }
}

/// The fields `fill_fields` wrote.
fn fields<'t>(text: &'t str, ends: &'t [usize]) -> impl Iterator<Item = &'t str> + 't {
    let starts = std::iter::once(0).chain(ends.iter().copied());
    starts.zip(ends).map(|(a, &b)| &text[a..b])
}

/// Renders CSV records where they are computed (a batch's workers), quoted and ended as a
/// [`RecordWriter`]'s own, for [`RecordWriter::write_rendered`] to write in input order: the
/// number formatting then runs on every worker instead of the writer's one thread.
///
/// The records are written here rather than through the csv crate's writer, into the caller's
/// buffer: a number's text (digits, `.`, `-`, `e`) never needs quotes, so only a text field asks
/// csv-core, with the table writer's own settings, whether it must be quoted. Why: the crate's
/// writer scans every byte of every number through its state machine and hands each record back
/// in a buffer of its own; perf put the writer's pass and the renderer at 5.7 % of a 10⁶-row
/// `auto` batch's samples, besides the allocation per record. The bytes are the table writer's
/// (tested, quoting included).
pub struct CsvRenderer {
    columns: usize,
    /// Asked which text fields need quotes (the table writer's settings).
    quoting: csv_core::Writer,
    /// A number's text, reused.
    text: String,
}

impl CsvRenderer {
    /// A renderer of records of `columns` fields.
    pub fn new(columns: usize) -> Self {
        Self {
            columns,
            quoting: csv_core::WriterBuilder::new()
                .terminator(csv_core::Terminator::Any(b'\n'))
                .build(),
            text: String::new(),
        }
    }

    /// Appends the bytes of one record, its line end included, to `out`.
    ///
    /// # Errors
    /// An internal failure when `values` does not have the renderer's column count (a table is
    /// never ragged); `out` is then unchanged.
    pub fn render_into(&mut self, values: &[Value], out: &mut Vec<u8>) -> Result<(), CliError> {
        if values.len() != self.columns {
            return Err(CliError::Failure(format!(
                "internal: a record of {} values under {} columns",
                values.len(),
                self.columns
            )));
        }
        let start = out.len();
        for (k, v) in values.iter().enumerate() {
            if k > 0 {
                out.push(b',');
            }
            match v {
                Value::Str(s) => self.text_field(s, out),
                Value::Name(s) => self.text_field(s, out),
                Value::Num(_) | Value::Int(_) | Value::Missing => {
                    self.text.clear();
                    plain_into(&mut self.text, v);
                    out.extend_from_slice(self.text.as_bytes());
                }
            }
        }
        // A record of one empty field is `""`, as csv writes it (a bare empty line is no record).
        if out.len() == start && values.len() == 1 {
            out.extend_from_slice(b"\"\"");
        }
        out.push(b'\n');
        Ok(())
    }

    /// Appends a text field, quoted (its quotes doubled by csv-core) where csv would quote it.
    fn text_field(&self, s: &str, out: &mut Vec<u8>) {
        if !self.quoting.should_quote(s.as_bytes()) {
            out.extend_from_slice(s.as_bytes());
            return;
        }
        out.push(b'"');
        let start = out.len();
        // Every byte doubled at most: room enough for one call.
        out.resize(start + 2 * s.len(), 0);
        let (_, _, written) = csv_core::quote(s.as_bytes(), &mut out[start..], b'"', b'\\', true);
        out.truncate(start + written);
        out.push(b'"');
    }
}

/// Streams records with fixed columns in one format.
pub struct RecordWriter<'a> {
    format: Format,
    columns: Vec<String>,
    rows: usize,
    single: bool,
    out: Out<'a>,
    /// A CSV row's text, reused.
    text: String,
    /// The end of each field in `text`.
    ends: Vec<usize>,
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
            text: String::new(),
            ends: Vec::new(),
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
                // One reused buffer for the row's text and its field ends: no allocation per
                // value (a batch writes millions).
                let mut text = std::mem::take(&mut self.text);
                let mut ends = std::mem::take(&mut self.ends);
                fill_fields(&mut text, &mut ends, values);
                let written = self.csv_record(fields(&text, &ends));
                self.text = text;
                self.ends = ends;
                written?;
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

    /// Writes CSV records a [`CsvRenderer`] of this table's column count rendered (after
    /// whatever the table's own writer holds, so that the order is kept); nothing for none.
    ///
    /// # Errors
    /// An I/O failure of the output; an internal failure on a table that is not CSV.
    pub fn write_rendered(&mut self, records: &[u8]) -> Result<(), CliError> {
        if records.is_empty() {
            return Ok(());
        }
        match &mut self.out {
            Out::Csv(w) => {
                // The csv writer's buffer goes first (Held passes no flush to the sink itself).
                w.flush().map_err(|e| CliError::io("output", e))?;
                w.get_ref()
                    .sink
                    .borrow_mut()
                    .write_all(records)
                    .map_err(|e| CliError::io("output", e))?;
            }
            Out::Plain(_) => {
                return Err(CliError::Failure(
                    "internal: a rendered CSV record written into a text table".into(),
                ));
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
            text: String::new(),
            ends: Vec::new(),
        }
    }

    /// Flushes the underlying writer.
    pub fn flush(&mut self) -> Result<(), CliError> {
        match &mut self.out {
            Out::Csv(w) => {
                w.get_ref().pass.set(true);
                let flushed = w.flush();
                w.get_ref().pass.set(false);
                flushed
            }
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

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// A table written value by value, and the same table with its records rendered apart and
    /// written whole (mixed, as a batch with `--on-error record` mixes them): the same bytes,
    /// quoting included.
    #[test]
    fn rendered_records_are_the_writers_own() {
        let columns = ["a", "b", "c", "d"];
        let records = [
            vec![
                Value::Num(-0.0),
                Value::Int(7),
                Value::Str("plain".into()),
                Value::Missing,
            ],
            vec![
                Value::Num(1.5e-300),
                Value::Int(-3),
                Value::Str("a, \"quoted\"\nline".into()),
                Value::Str(String::new()),
            ],
            vec![
                Value::Missing,
                Value::Missing,
                Value::Missing,
                Value::Missing,
            ],
        ];
        let mut direct = Vec::new();
        {
            let mut w = RecordWriter::new(&mut direct, Format::Csv, columns, false).unwrap();
            for r in &records {
                w.write(r).unwrap();
            }
            w.finish().unwrap();
        }
        let mut mixed = Vec::new();
        {
            let mut w = RecordWriter::new(&mut mixed, Format::Csv, columns, false).unwrap();
            let mut renderer = CsvRenderer::new(columns.len());
            for (k, r) in records.iter().enumerate() {
                if k == 1 {
                    w.write(r).unwrap();
                } else {
                    let mut bytes = Vec::new();
                    renderer.render_into(r, &mut bytes).unwrap();
                    w.write_rendered(&bytes).unwrap();
                }
            }
            w.finish().unwrap();
        }
        assert_eq!(
            String::from_utf8(mixed).unwrap(),
            String::from_utf8(direct).unwrap()
        );
        // A record of another length is refused, not written ragged, and nothing is appended.
        let mut renderer = CsvRenderer::new(3);
        let mut bytes = b"kept".to_vec();
        assert!(renderer.render_into(&records[0], &mut bytes).is_err());
        assert_eq!(bytes, b"kept");
    }

    /// The bytes of `records` written by the table's own csv writer, and rendered.
    fn both_ways(records: &[Vec<Value>]) -> (String, String) {
        let columns: Vec<String> = (0..records[0].len()).map(|k| format!("c{k}")).collect();
        let mut direct = Vec::new();
        let mut rendered = Vec::new();
        {
            let mut w = RecordWriter::new(&mut direct, Format::Csv, &columns, false).unwrap();
            for r in records {
                w.write(r).unwrap();
            }
            w.finish().unwrap();
        }
        {
            let mut w = RecordWriter::new(&mut rendered, Format::Csv, &columns, false).unwrap();
            let mut renderer = CsvRenderer::new(columns.len());
            let mut bytes = Vec::new();
            for r in records {
                renderer.render_into(r, &mut bytes).unwrap();
            }
            w.write_rendered(&bytes).unwrap();
            w.finish().unwrap();
        }
        (
            String::from_utf8(rendered).unwrap(),
            String::from_utf8(direct).unwrap(),
        )
    }

    #[test]
    fn a_record_of_one_empty_field_is_written_as_csv_writes_it() {
        for v in [Value::Missing, Value::Str(String::new()), Value::Name("")] {
            let (rendered, direct) = both_ways(&[vec![v.clone()], vec![Value::Int(1)]]);
            assert_eq!(rendered, direct);
            assert_eq!(direct, "c0\n\"\"\n1\n");
        }
    }

    fn value() -> impl Strategy<Value = Value> {
        prop_oneof![
            any::<f64>()
                .prop_filter("finite", |x| x.is_finite())
                .prop_map(Value::Num),
            any::<i64>().prop_map(Value::Int),
            "[a-z,\"\r\n #;é\t-]{0,8}".prop_map(Value::Str),
            Just(Value::Name("sphere-sphere")),
            Just(Value::Missing),
        ]
    }

    proptest! {
        /// Any records, text with every byte csv quotes for among them: the renderer's bytes
        /// are the csv writer's.
        #[test]
        fn rendered_bytes_are_the_csv_writers(
            records in (1usize..5).prop_flat_map(|n| {
                proptest::collection::vec(proptest::collection::vec(value(), n), 1..6)
            })
        ) {
            let (rendered, direct) = both_ways(&records);
            prop_assert_eq!(rendered, direct);
        }
    }
}
