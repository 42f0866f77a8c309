//! A CSV header resolved against the columns a command accepts.
//!
//! One spelling rule for every reader (docs/cli.md, "Input columns"):
//! - names are matched case-insensitively (`normal_stress_kPa` is `normal_stress_kpa`);
//! - a column whose unit is pascal (`…_pa`) may be given in kilopascal (`…_kpa`), and one whose
//!   unit is metre (`…_m`, a length) in micrometre (`…_um`); values are converted to SI on
//!   reading;
//! - a column that is not accepted, or one given twice (in any spelling or unit), is an error
//!   naming the column, its line and the accepted set, never silently ignored.

use crate::error::CliError;

/// The columns one reader accepts: `required` must be present, `optional` may be.
#[derive(Debug, Clone, Copy)]
pub struct Schema<'a> {
    /// Columns every file must have (canonical SI names).
    pub required: &'a [&'a str],
    /// Columns a file may have.
    pub optional: &'a [&'a str],
}

impl Schema<'_> {
    fn accepted(&self) -> impl Iterator<Item = &str> {
        self.required.iter().chain(self.optional).copied()
    }
}

/// How the values of a column convert to SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ToSi {
    /// Already SI.
    Same,
    /// Multiply by this (kPa: 1e3).
    Times(f64),
    /// Divide by this (µm: 1e6; dividing by an exact power of ten rounds `25` µm to the same
    /// double as `25e-6` m, which multiplying by 1e-6 does not).
    Over(f64),
}

impl ToSi {
    /// `v` in SI.
    pub fn apply(self, v: f64) -> f64 {
        match self {
            Self::Same => v,
            Self::Times(f) => v * f,
            Self::Over(d) => v / d,
        }
    }
}

/// One input column: its canonical name and how its values convert to SI.
#[derive(Debug, Clone)]
struct Column {
    name: String,
    factor: ToSi,
}

/// A canonical column as the input has it: its name and, where the input has the column, its
/// field index and SI conversion; found once per header ([`Header::column`]) so that a batch
/// row reads its fields without looking up names.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColumnAt<'n> {
    pub(super) name: &'n str,
    pub(super) at: Option<(usize, ToSi)>,
}

impl<'n> ColumnAt<'n> {
    /// The column's canonical name.
    pub fn name(&self) -> &'n str {
        self.name
    }

    /// Whether the input has the column (its values may still be empty).
    pub fn is_present(&self) -> bool {
        self.at.is_some()
    }
}

/// The resolved header: the canonical column of each input field, in file order.
#[derive(Debug, Clone)]
pub struct Header {
    columns: Vec<Column>,
}

/// The alternative units of the spelling rule: (SI suffix, other suffix, factor to SI).
const UNIT_ALIASES: [(&str, &str, ToSi); 2] = [
    ("_pa", "_kpa", ToSi::Times(1e3)),
    ("_m", "_um", ToSi::Over(1e6)),
];

/// Whether the canonical `name` is a length in metres or a stress in pascals (and so takes the
/// alternative unit): `surface_tension_n_m` (N/m) and `viscosity_pa_s` (Pa s) do not.
fn takes_alias(name: &str, si_suffix: &str) -> bool {
    name.ends_with(si_suffix) && !(si_suffix == "_m" && name.ends_with("_n_m"))
}

/// The canonical column `given` stands for, with its factor to SI.
fn resolve(given: &str, schema: &Schema<'_>) -> Option<(String, ToSi)> {
    let lower = given.to_ascii_lowercase();
    if let Some(c) = schema.accepted().find(|c| c.eq_ignore_ascii_case(&lower)) {
        return Some((c.to_owned(), ToSi::Same));
    }
    for (si, other, factor) in UNIT_ALIASES {
        if let Some(base) = lower.strip_suffix(other) {
            let canonical = format!("{base}{si}");
            if let Some(c) = schema
                .accepted()
                .find(|c| c.eq_ignore_ascii_case(&canonical) && takes_alias(c, si))
            {
                return Some((c.to_owned(), factor));
            }
        }
    }
    None
}

/// The accepted name closest to `given` (a typo's likely intent), if any is close.
fn closest<'a>(given: &str, schema: &Schema<'a>) -> Option<&'a str> {
    let lower = given.to_ascii_lowercase();
    schema
        .required
        .iter()
        .chain(schema.optional)
        .map(|c| (strsim::damerau_levenshtein(&lower, c), *c))
        .filter(|(d, c)| *d <= 3.max(c.len() / 5))
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

impl Header {
    /// Resolves the header `fields` (trimmed names) of `file` at `line` against `schema`.
    ///
    /// # Errors
    /// An unknown, empty or repeated column, or a missing required one, naming the column,
    /// the line and the accepted set.
    pub fn resolve(
        fields: &[&str],
        schema: &Schema<'_>,
        file: &str,
        line: u64,
    ) -> Result<Self, CliError> {
        let accepted = || schema.accepted().collect::<Vec<_>>().join(", ");
        let mut columns: Vec<Column> = Vec::with_capacity(fields.len());
        for (i, given) in fields.iter().enumerate() {
            let Some((name, factor)) = resolve(given, schema) else {
                let hint = unknown_hint(given, schema);
                return Err(CliError::input(format!(
                    "{file}: line {line}: unknown column '{given}' (column {}){hint}; accepted columns: {}",
                    i + 1,
                    accepted()
                )));
            };
            if let Some(j) = columns.iter().position(|c| c.name == name) {
                return Err(CliError::input(format!(
                    "{file}: line {line}: column {name} is given twice ('{}' in column {} and '{given}' in column {}); give each column once",
                    fields[j],
                    j + 1,
                    i + 1
                )));
            }
            columns.push(Column { name, factor });
        }
        let missing: Vec<&str> = schema
            .required
            .iter()
            .copied()
            .filter(|r| !columns.iter().any(|c| c.name == *r))
            .collect();
        if !missing.is_empty() {
            return Err(CliError::input(format!(
                "{file}: line {line}: missing column{} {}; required columns: {}{}",
                if missing.len() > 1 { "s" } else { "" },
                missing.join(", "),
                schema.required.join(", "),
                if schema.optional.is_empty() {
                    String::new()
                } else {
                    format!("; optional: {}", schema.optional.join(", "))
                }
            )));
        }
        Ok(Self { columns })
    }

    /// A header of canonical names, as the flags of a single point give it.
    pub fn canonical(names: &[&str]) -> Self {
        Self {
            columns: names
                .iter()
                .map(|n| Column {
                    name: (*n).to_owned(),
                    factor: ToSi::Same,
                })
                .collect(),
        }
    }

    /// The field index and SI conversion of the canonical column `name`.
    pub fn find(&self, name: &str) -> Option<(usize, ToSi)> {
        self.column(name).at
    }

    /// The canonical column `name` as the input has it (or does not).
    pub fn column<'n>(&self, name: &'n str) -> ColumnAt<'n> {
        ColumnAt {
            name,
            at: self
                .columns
                .iter()
                .position(|c| c.name == name)
                .map(|index| (index, self.columns[index].factor)),
        }
    }

    /// Whether the input has the column `name`.
    pub fn has(&self, name: &str) -> bool {
        self.find(name).is_some()
    }

    /// The canonical names of the input's columns, in file order.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.columns.iter().map(|c| c.name.as_str())
    }

    /// The number of fields a row must have.
    pub fn len(&self) -> usize {
        self.columns.len()
    }
}

/// Why `given` is unknown, when a likely intent can be named.
fn unknown_hint(given: &str, schema: &Schema<'_>) -> String {
    let lower = given.to_ascii_lowercase();
    if given.trim().is_empty() {
        return ": a column has no name".to_owned();
    }
    for (si, other, _) in UNIT_ALIASES {
        let with_unit = format!("{lower}{si}");
        if schema
            .accepted()
            .any(|c| c == with_unit && takes_alias(c, si))
        {
            return format!(": it has no unit: name it {lower}{si} (or {lower}{other})");
        }
    }
    match closest(given, schema) {
        Some(c) => format!(": did you mean {c}?"),
        None => String::new(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const SCHEMA: Schema<'static> = Schema {
        required: &["normal_stress_pa", "r1_m", "kind"],
        optional: &["surface_tension_n_m", "roughness_rms_m"],
    };

    fn header(fields: &[&str]) -> Result<Header, String> {
        Header::resolve(fields, &SCHEMA, "f.csv", 3).map_err(|e| e.to_string())
    }

    #[test]
    fn units_and_case_follow_the_spelling_rule() {
        let h = header(&["Normal_Stress_kPa", "r1_um", "KIND"]).unwrap();
        assert_eq!(h.find("normal_stress_pa"), Some((0, ToSi::Times(1e3))));
        assert_eq!(h.find("r1_m"), Some((1, ToSi::Over(1e6))));
        assert_eq!(ToSi::Over(1e6).apply(25.0), 25e-6);
        assert_eq!(h.find("kind"), Some((2, ToSi::Same)));
        // N/m is not a length: no micrometre form.
        let e = header(&["normal_stress_pa", "r1_m", "kind", "surface_tension_n_um"]).unwrap_err();
        assert!(e.contains("unknown column 'surface_tension_n_um'"), "{e}");
    }

    #[test]
    fn unknown_repeated_and_missing_columns_are_named() {
        let e = header(&["normal_stress_pa", "r1_m", "kind", "roughnes_rms_m"]).unwrap_err();
        assert!(
            e.contains("f.csv: line 3: unknown column 'roughnes_rms_m' (column 4)")
                && e.contains("did you mean roughness_rms_m?")
                && e.contains("accepted columns: normal_stress_pa, r1_m, kind"),
            "{e}"
        );
        let e = header(&["normal_stress_pa", "r1_m", "kind", "r1_um"]).unwrap_err();
        assert!(e.contains("column r1_m is given twice"), "{e}");
        let e = header(&["normal_stress_pa"]).unwrap_err();
        assert!(
            e.contains(
                "missing columns r1_m, kind; required columns: normal_stress_pa, r1_m, kind"
            ),
            "{e}"
        );
        let e = header(&["normal_stress", "r1_m", "kind"]).unwrap_err();
        assert!(e.contains("no unit: name it normal_stress_pa"), "{e}");
    }
}
