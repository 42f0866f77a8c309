//! One input record with named fields: a point from flags or a line of a CSV file.
//!
//! Both are a [`Row`], so a command evaluates a flag point and a CSV line the same way, and every
//! error names the field (and, for files, the line). Numbers come back in SI: a `…_kpa` or
//! `…_um` column (the spelling rule of [`super::header`]) is converted on reading.

use super::header::{ColumnAt, Header};
use crate::error::CliError;

/// The fields of one record: trimmed texts in one buffer.
#[derive(Debug, Default, Clone)]
pub struct Fields {
    text: String,
    ends: Vec<usize>,
}

impl Fields {
    /// Fields from separate texts (the flags of a single point).
    pub fn from_texts<'s>(texts: impl IntoIterator<Item = &'s str>) -> Self {
        let mut f = Self::default();
        for t in texts {
            f.text.push_str(t.trim());
            f.ends.push(f.text.len());
        }
        f
    }

    /// Replaces the fields with those of `text` split at `ends` (each field trimmed).
    pub(super) fn set(&mut self, text: &str, ends: &[usize]) {
        self.text.clear();
        self.ends.clear();
        push_trimmed(&mut self.text, &mut self.ends, text, ends);
    }

    /// The number of fields.
    pub fn len(&self) -> usize {
        self.ends.len()
    }

    /// Field `i`, if there is one.
    pub fn get(&self, i: usize) -> Option<&str> {
        self.view().get(i)
    }

    /// The fields as a [`Row`] reads them.
    pub fn view(&self) -> FieldsRef<'_> {
        FieldsRef {
            text: &self.text,
            start: 0,
            ends: &self.ends,
        }
    }
}

/// Appends the fields of `text` split at `ends`, each trimmed, to `out` and their ends (offsets
/// in `out`) to `out_ends`.
pub(super) fn push_trimmed(
    out: &mut String,
    out_ends: &mut Vec<usize>,
    text: &str,
    ends: &[usize],
) {
    let mut start = 0;
    for &end in ends {
        out.push_str(text[start..end].trim());
        out_ends.push(out.len());
        start = end;
    }
}

/// The fields of one record, borrowed from where they are kept (a [`Fields`], or a chunk of
/// records kept one after another): field `i` ends at `ends[i]` in `text`, the first starting
/// at `start`.
#[derive(Debug, Clone, Copy)]
pub struct FieldsRef<'a> {
    pub(super) text: &'a str,
    pub(super) start: usize,
    pub(super) ends: &'a [usize],
}

impl<'a> FieldsRef<'a> {
    /// Field `i`, if there is one.
    pub fn get(&self, i: usize) -> Option<&'a str> {
        let end = *self.ends.get(i)?;
        let start = if i == 0 { self.start } else { self.ends[i - 1] };
        self.text.get(start..end)
    }
}

/// One input record with named fields.
pub struct Row<'a> {
    header: &'a Header,
    fields: FieldsRef<'a>,
    line: Option<u64>,
}

impl<'a> Row<'a> {
    /// A row of `fields` under `header`; `line` is the file line (None for flags).
    pub fn new(header: &'a Header, fields: &'a Fields, line: Option<u64>) -> Self {
        Self::of(header, fields.view(), line)
    }

    /// A row of borrowed `fields` (a record of a chunk) under `header`.
    pub fn of(header: &'a Header, fields: FieldsRef<'a>, line: Option<u64>) -> Self {
        Self {
            header,
            fields,
            line,
        }
    }

    /// The file line of this row (None for flags).
    pub fn line(&self) -> Option<u64> {
        self.line
    }

    /// The resolved header (canonical column names).
    pub fn header(&self) -> &'a Header {
        self.header
    }

    /// Wraps an error with the line number of a file row.
    pub fn context(&self, e: impl Into<CliError>) -> CliError {
        match (e.into(), self.line) {
            (CliError::Input(m), Some(line)) => CliError::input(format!("line {line}: {m}")),
            (other, _) => other,
        }
    }

    /// The trimmed text of field `i` (in file order), if the row has it.
    pub fn field(&self, i: usize) -> Option<&'a str> {
        self.fields.get(i)
    }

    /// Whether the input has a column `name` (its value may still be empty).
    pub fn has_column(&self, name: &str) -> bool {
        self.header.has(name)
    }

    /// The trimmed text of `name`, or None if the column is absent or empty.
    pub fn text(&self, name: &str) -> Option<&'a str> {
        self.text_at(self.header.column(name))
    }

    /// The trimmed text of the column `c` (of this row's header), or None if the input has
    /// no such column or the field is empty.
    pub fn text_at(&self, c: ColumnAt<'_>) -> Option<&'a str> {
        let v = self.fields.get(c.at?.0)?;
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

    /// A required text field of the column `c`.
    pub fn required_text_at(&self, c: ColumnAt<'_>) -> Result<&'a str, CliError> {
        self.text_at(c).ok_or_else(|| self.missing(c.name))
    }

    /// A required number, in SI.
    pub fn number(&self, name: &str) -> Result<f64, CliError> {
        self.number_at(self.header.column(name))
    }

    /// A required number of the column `c`, in SI.
    pub fn number_at(&self, c: ColumnAt<'_>) -> Result<f64, CliError> {
        self.optional_number_at(c)?
            .ok_or_else(|| self.missing(c.name))
    }

    /// An optional number in SI: None when absent or empty, an error when not a number.
    pub fn optional_number(&self, name: &str) -> Result<Option<f64>, CliError> {
        self.optional_number_at(self.header.column(name))
    }

    /// An optional number of the column `c` in SI (None when the input has no such column or
    /// the field is empty).
    pub fn optional_number_at(&self, c: ColumnAt<'_>) -> Result<Option<f64>, CliError> {
        let name = c.name;
        let Some((i, factor)) = c.at else {
            return Ok(None);
        };
        match self.fields.get(i).filter(|t| !t.is_empty()) {
            None => Ok(None),
            Some(t) => match t.parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(Some(factor.apply(v))),
                // NaN and infinities are never inputs (a plane is `geometry = sphere-plane`,
                // not an infinite radius).
                Ok(_) => Err(self.context(CliError::input(format!(
                    "{name} = '{t}' is not a finite number"
                )))),
                Err(_) => {
                    Err(self.context(CliError::input(format!("{name} = '{t}' is not a number"))))
                }
            },
        }
    }
}
