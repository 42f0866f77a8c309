//! Measured particle size distributions: the CSV files laser-diffraction instruments export
//! (after renaming their columns, docs/cli.md), and their discretisation into size classes.
//!
//! A file gives one size per row (`diameter_m` or `diameter_um`) or bin edges (`lower_*`,
//! `upper_*`), and one amount column: the per cent of volume (= mass), or of number, in the bin
//! (`volume_percent`, `mass_percent`, `number_percent`) or finer than its size (the
//! `cumulative_*_percent` undersize curve). Rows may run upwards or downwards in size; `#` starts
//! a comment line. Every bin is held as a volume fraction at its representative diameter (the
//! geometric mean of its edges); [`discretise`](MeasuredPsd::discretise) merges bins into classes.

mod columns;
mod discretise;

pub use columns::{Basis, Form, Layout, Sizes};
pub use discretise::{Discretised, MOMENT_TOLERANCE, Moments};

use crate::PackingError;

/// The largest PSD file read (16 MiB; an instrument's export is a few kB).
pub const MAX_FILE_BYTES: u64 = 16 << 20;
/// The most rows a PSD file may have.
pub const MAX_ROWS: usize = 100_000;

/// A measured size distribution: bins in ascending size with their volume fractions.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredPsd {
    /// (lower, upper) edges of each bin (m), where the file gives them or a cumulative curve
    /// implies them.
    edges_m: Option<Vec<(f64, f64)>>,
    /// Representative diameter of each bin (m).
    diameters_m: Vec<f64>,
    /// Volume fraction of each bin (sums to 1).
    volume_fractions: Vec<f64>,
    /// What was read with a likely slip or a repair (normalised sums, a cut-off tail).
    pub warnings: Vec<String>,
}

/// Bin edges (lower, upper) (m).
type Edges = Vec<(f64, f64)>;

/// One data row: line, first size, upper edge, amount.
type RawRow = (usize, f64, Option<f64>, f64);

fn parse_error(line: usize, reason: String) -> PackingError {
    PackingError::Parse { line, reason }
}

fn number(line: usize, column: &str, text: &str) -> Result<f64, PackingError> {
    let v: f64 = text
        .trim()
        .parse()
        .map_err(|_| parse_error(line, format!("column '{column}': '{text}' is not a number")))?;
    if !v.is_finite() {
        return Err(parse_error(
            line,
            format!("column '{column}': {v} is not finite"),
        ));
    }
    Ok(v)
}

impl MeasuredPsd {
    /// Reads a PSD file (at most [`MAX_FILE_BYTES`]).
    ///
    /// # Errors
    /// [`PackingError::Invalid`] naming the file when it cannot be read; the errors of
    /// [`MeasuredPsd::from_csv`] with the file's name.
    pub fn read(path: &std::path::Path) -> Result<Self, PackingError> {
        use std::io::Read;
        let shown = path.display().to_string();
        let invalid = |reason: String| PackingError::Invalid {
            parameter: "size distribution file",
            reason,
        };
        let file = std::fs::File::open(path).map_err(|e| invalid(format!("{shown}: {e}")))?;
        let mut text = String::new();
        file.take(MAX_FILE_BYTES + 1)
            .read_to_string(&mut text)
            .map_err(|e| invalid(format!("{shown}: {e}")))?;
        if text.len() as u64 > MAX_FILE_BYTES {
            return Err(invalid(format!(
                "{shown}: larger than {MAX_FILE_BYTES} bytes, the limit of a PSD file"
            )));
        }
        Self::from_csv(&text).map_err(|e| invalid(format!("{shown}: {e}")))
    }

    /// Parses the text of a PSD file.
    ///
    /// # Errors
    /// [`PackingError::Parse`] with the line: an unknown, repeated or missing column, a cell
    /// that is not a number, a size ≤ 0, sizes out of order or bins that overlap, a negative
    /// amount, a cumulative curve that falls or has more than 1 % below its smallest size;
    /// [`PackingError::Invalid`] naming the amount column: amounts that do not sum (or rise) to
    /// 100 % within 1 % (fractions summing to 1 are named as such), or all zero.
    ///
    /// ```
    /// # use cohesion_packing::psd_file::MeasuredPsd;
    /// let psd = MeasuredPsd::from_csv("diameter_um,mass_percent\n45,30\n130,70\n").unwrap();
    /// assert_eq!(psd.diameters_m(), &[45e-6, 130e-6]);
    /// assert_eq!(psd.volume_fractions(), &[0.3, 0.7]);
    /// ```
    pub fn from_csv(text: &str) -> Result<Self, PackingError> {
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(true)
            .comment(Some(b'#'))
            .trim(csv::Trim::All)
            .from_reader(text.as_bytes());
        let header = reader
            .headers()
            .map_err(|e| parse_error(1, format!("header: {e}")))?
            .clone();
        let names: Vec<&str> = header.iter().collect();
        let layout = Layout::from_header(&names)?;
        let mut rows: Vec<RawRow> = Vec::new();
        for record in reader.records() {
            let record = record.map_err(|e| {
                let line = e.position().map_or(0, |p| p.line() as usize);
                parse_error(line, format!("{e}"))
            })?;
            let line = record.position().map_or(0, |p| p.line() as usize);
            if rows.len() == MAX_ROWS {
                return Err(parse_error(line, format!("more than {MAX_ROWS} rows")));
            }
            rows.push(row(&layout, &names, &record, line)?);
        }
        if rows.is_empty() {
            return Err(parse_error(2, "no rows after the header".into()));
        }
        Self::from_rows(&layout, rows)
    }

    /// Checks the rows and turns them into bins with volume fractions.
    fn from_rows(layout: &Layout, mut rows: Vec<RawRow>) -> Result<Self, PackingError> {
        if rows.len() > 1 && rows[0].1 > rows[rows.len() - 1].1 {
            rows.reverse();
        }
        for pair in rows.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            let ordered = match layout.sizes {
                Sizes::Diameter => a.1 < b.1,
                Sizes::Edges => a.2.is_some_and(|upper| upper <= b.1 * (1.0 + 1e-9)),
            };
            if !ordered {
                return Err(parse_error(
                    b.0,
                    "sizes out of order (or bins that overlap): rows must run upwards or downwards in size".into(),
                ));
            }
        }
        let mut warnings = Vec::new();
        let (edges, shares) = match layout.form {
            Form::Differential => (
                rows.iter()
                    .map(|r| r.2.map(|u| (r.1, u)))
                    .collect::<Option<Vec<_>>>(),
                differential_shares(layout, &rows, &mut warnings)?,
            ),
            Form::Cumulative => cumulative_bins(layout, &rows, &mut warnings)?,
        };
        let diameters_m: Vec<f64> = match &edges {
            Some(e) => e.iter().map(|(a, b)| (a * b).sqrt()).collect(),
            None => rows.iter().map(|r| r.1).collect(),
        };
        let volume: Vec<f64> = match layout.basis {
            Basis::Volume => shares,
            Basis::Number => shares
                .iter()
                .zip(&diameters_m)
                .map(|(n, d)| n * d * d * d)
                .collect(),
        };
        let total: f64 = volume.iter().sum();
        if !(total > 0.0) {
            return Err(parse_error(
                2,
                format!("every '{}' is 0", layout.amount_name),
            ));
        }
        Ok(Self {
            edges_m: edges,
            diameters_m,
            volume_fractions: volume.iter().map(|v| v / total).collect(),
            warnings,
        })
    }

    /// Representative diameters of the bins (m), ascending.
    pub fn diameters_m(&self) -> &[f64] {
        &self.diameters_m
    }

    /// Volume (mass) fractions of the bins.
    pub fn volume_fractions(&self) -> &[f64] {
        &self.volume_fractions
    }

    /// Bin edges (m), where known.
    pub fn edges_m(&self) -> Option<&[(f64, f64)]> {
        self.edges_m.as_deref()
    }
}

/// One row's sizes (in metres) and amount.
fn row(
    layout: &Layout,
    names: &[&str],
    record: &csv::StringRecord,
    line: usize,
) -> Result<RawRow, PackingError> {
    let cell = |i: usize| number(line, names[i].trim(), record.get(i).unwrap_or(""));
    let (first, upper) = layout.size_columns;
    let a = cell(first)? / layout.per_metre;
    let b = upper.map(cell).transpose()?.map(|v| v / layout.per_metre);
    if !(a > 0.0) {
        return Err(parse_error(
            line,
            format!("column '{}': size {a:e} m must be > 0", names[first].trim()),
        ));
    }
    if let Some(b) = b
        && !(b > a)
    {
        return Err(parse_error(
            line,
            format!("upper edge {b:e} m is not above the lower edge {a:e} m"),
        ));
    }
    let amount = cell(layout.amount_column)?;
    if amount < 0.0 {
        return Err(parse_error(
            line,
            format!("column '{}': {amount} % is negative", layout.amount_name),
        ));
    }
    Ok((line, a, b, amount))
}

/// A sum (or the top of a cumulative curve) of per cents, checked against 100.
fn check_hundred(
    layout: &Layout,
    sum: f64,
    what: &str,
    warnings: &mut Vec<String>,
) -> Result<(), PackingError> {
    let invalid = |reason: String| PackingError::Invalid {
        parameter: layout.amount_name,
        reason,
    };
    if (sum - 1.0).abs() <= 0.01 {
        return Err(invalid(format!(
            "{what} {sum}: fractions, not per cent; multiply by 100 (the column is in %)"
        )));
    }
    if (sum - 100.0).abs() > 1.0 {
        return Err(invalid(format!(
            "{what} {sum} %, not 100 % within 1 %: a truncated export or another column"
        )));
    }
    if (sum - 100.0).abs() > 0.05 {
        warnings.push(format!(
            "'{}' {what} {sum} %: normalised to 100 %",
            layout.amount_name
        ));
    }
    Ok(())
}

fn differential_shares(
    layout: &Layout,
    rows: &[RawRow],
    warnings: &mut Vec<String>,
) -> Result<Vec<f64>, PackingError> {
    let sum: f64 = rows.iter().map(|r| r.3).sum();
    check_hundred(layout, sum, "sums to", warnings)?;
    Ok(rows.iter().map(|r| r.3).collect())
}

/// Bins and shares of a cumulative undersize curve: between consecutive sizes (one size per
/// row; what lies below the smallest goes to the first bin) or per bin (edges).
fn cumulative_bins(
    layout: &Layout,
    rows: &[RawRow],
    warnings: &mut Vec<String>,
) -> Result<(Option<Edges>, Vec<f64>), PackingError> {
    for pair in rows.windows(2) {
        if pair[1].3 < pair[0].3 - 1e-9 {
            return Err(parse_error(
                pair[1].0,
                format!(
                    "'{}' falls from {} to {}: an undersize curve rises with size",
                    layout.amount_name, pair[0].3, pair[1].3
                ),
            ));
        }
    }
    let top = rows[rows.len() - 1].3;
    check_hundred(layout, top, "reaches", warnings)?;
    let rise = |i: usize| (rows[i].3 - rows[i - 1].3).max(0.0);
    match layout.sizes {
        Sizes::Edges => {
            let edges = rows.iter().map(|r| (r.1, r.2.unwrap_or(r.1))).collect();
            let shares = (0..rows.len())
                .map(|i| if i == 0 { rows[0].3 } else { rise(i) })
                .collect();
            Ok((Some(edges), shares))
        }
        Sizes::Diameter => {
            if rows.len() < 2 {
                return Err(parse_error(
                    rows[0].0,
                    "a cumulative curve needs at least two sizes".into(),
                ));
            }
            let below = rows[0].3;
            if below > 1.0 {
                return Err(parse_error(
                    rows[0].0,
                    format!(
                        "{below} % lies below the smallest size {:e} m: the distribution is cut off (more than 1 %)",
                        rows[0].1
                    ),
                ));
            }
            if below > 0.0 {
                warnings.push(format!(
                    "{below} % below the smallest size {:e} m is counted in the first bin",
                    rows[0].1
                ));
            }
            let edges = rows.windows(2).map(|p| (p[0].1, p[1].1)).collect();
            let shares = (1..rows.len())
                .map(|i| rise(i) + if i == 1 { below } else { 0.0 })
                .collect();
            Ok((Some(edges), shares))
        }
    }
}

#[cfg(test)]
mod tests;
