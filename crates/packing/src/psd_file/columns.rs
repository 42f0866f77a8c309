//! The columns of a PSD CSV file: what each names, and the header's checks.

use crate::PackingError;

/// What a row's size column gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sizes {
    /// One size per row (`diameter_m` or `diameter_um`).
    Diameter,
    /// Bin edges (`lower_m` and `upper_m`, or `lower_um` and `upper_um`).
    Edges,
}

/// The quantity whose share a row gives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Basis {
    /// Volume (= mass for one density).
    Volume,
    /// Number of particles.
    Number,
}

/// Share of the bin (differential) or of everything finer (cumulative undersize).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Form {
    /// Per cent in the bin (or at the size).
    Differential,
    /// Per cent finer than the size (or than the bin's upper edge).
    Cumulative,
}

/// The amount columns, their basis and form.
const AMOUNTS: [(&str, Basis, Form); 6] = [
    ("volume_percent", Basis::Volume, Form::Differential),
    ("mass_percent", Basis::Volume, Form::Differential),
    ("number_percent", Basis::Number, Form::Differential),
    ("cumulative_volume_percent", Basis::Volume, Form::Cumulative),
    ("cumulative_mass_percent", Basis::Volume, Form::Cumulative),
    ("cumulative_number_percent", Basis::Number, Form::Cumulative),
];

/// Size columns and their units per metre (a division by 1e6 rounds 45 µm to 4.5e-5 m
/// exactly; a multiplication by 1e-6 does not).
const SIZES: [(&str, f64); 6] = [
    ("diameter_m", 1.0),
    ("diameter_um", 1e6),
    ("lower_m", 1.0),
    ("upper_m", 1.0),
    ("lower_um", 1e6),
    ("upper_um", 1e6),
];

/// The header of a PSD file, checked: where each column is and what it means.
#[derive(Debug, Clone, Copy)]
pub struct Layout {
    pub(super) sizes: Sizes,
    /// Column of the diameter or of the lower edge, and of the upper edge.
    pub(super) size_columns: (usize, Option<usize>),
    /// Units of the size columns per metre.
    pub(super) per_metre: f64,
    pub(super) amount_column: usize,
    pub(super) amount_name: &'static str,
    pub(super) basis: Basis,
    pub(super) form: Form,
}

fn header_error(reason: String) -> PackingError {
    PackingError::Parse { line: 1, reason }
}

fn valid_columns() -> String {
    let sizes: Vec<&str> = SIZES.iter().map(|s| s.0).collect();
    let amounts: Vec<&str> = AMOUNTS.iter().map(|a| a.0).collect();
    format!(
        "sizes {} and one amount of {}",
        sizes.join(", "),
        amounts.join(", ")
    )
}

impl Layout {
    /// Checks a header: every column known and given once, one way of giving sizes in one unit,
    /// exactly one amount column.
    ///
    /// # Errors
    /// [`PackingError::Parse`] at line 1 naming the column at fault and the valid ones.
    pub fn from_header(names: &[&str]) -> Result<Self, PackingError> {
        let mut seen: Vec<&str> = Vec::new();
        let mut sizes: Vec<(&str, f64, usize)> = Vec::new();
        let mut amount: Option<(&'static str, Basis, Form, usize)> = None;
        for (i, raw) in names.iter().enumerate() {
            let name = raw.trim();
            if seen.contains(&name) {
                return Err(header_error(format!("column '{name}' appears twice")));
            }
            seen.push(name);
            if let Some(&(n, factor)) = SIZES.iter().find(|s| s.0 == name) {
                sizes.push((n, factor, i));
            } else if let Some(&(n, basis, form)) = AMOUNTS.iter().find(|a| a.0 == name) {
                if let Some((other, ..)) = amount {
                    return Err(header_error(format!(
                        "two amount columns, '{other}' and '{n}': give one"
                    )));
                }
                amount = Some((n, basis, form, i));
            } else {
                return Err(header_error(format!(
                    "unknown column '{name}': a PSD file has {}{}",
                    valid_columns(),
                    if name.contains('%') || name.contains('(') {
                        " (rename the instrument's export columns, docs/cli.md)"
                    } else {
                        ""
                    }
                )));
            }
        }
        let Some((amount_name, basis, form, amount_column)) = amount else {
            return Err(header_error(format!(
                "no amount column: {}",
                valid_columns()
            )));
        };
        let layout = |kind, (_, per_metre, first): (&str, f64, usize), upper: Option<usize>| Self {
            sizes: kind,
            size_columns: (first, upper),
            per_metre,
            amount_column,
            amount_name,
            basis,
            form,
        };
        let edges_error = |a: &str, b: &str| {
            header_error(format!(
                "size columns '{a}' and '{b}': give diameter_m, diameter_um, lower_m with upper_m, or lower_um with upper_um"
            ))
        };
        let names: Vec<&str> = sizes.iter().map(|s| s.0).collect();
        match sizes.as_slice() {
            [d] if d.0.starts_with("diameter") => Ok(layout(Sizes::Diameter, *d, None)),
            [a, b] => {
                let (lower, upper) = if a.0.starts_with("lower") {
                    (a, b)
                } else {
                    (b, a)
                };
                // Same unit: the factors agree (lower_um with upper_um, lower_m with upper_m).
                if !(lower.0.starts_with("lower") && upper.0.starts_with("upper"))
                    || lower.1 != upper.1
                {
                    return Err(edges_error(a.0, b.0));
                }
                Ok(layout(Sizes::Edges, *lower, Some(upper.2)))
            }
            [] => Err(header_error(format!("no size column: {}", valid_columns()))),
            _ => Err(header_error(format!(
                "size columns {names:?}: give diameter_m, diameter_um, lower_m with upper_m, or lower_um with upper_um"
            ))),
        }
    }
}
