//! `--psd FILE [--psd-classes K]`: the size classes of a measured distribution, for `mixture`
//! and `pack`.

use crate::error::CliError;
use cohesion_packing::psd_file::{Discretised, MeasuredPsd};
use serde_json::{Value, json};
use std::path::Path;

/// The classes (diameter m, mass fraction) of the PSD file at `path`, the file's warnings said
/// on stderr, and a note of the discretisation for the report.
pub(crate) fn psd_classes(
    path: &Path,
    classes: Option<usize>,
) -> Result<(Vec<(f64, f64)>, Discretised), CliError> {
    let psd = MeasuredPsd::read(path).map_err(|e| match e {
        cohesion_packing::PackingError::Invalid { reason, .. } => {
            CliError::input(format!("--psd {reason}"))
        }
        other => CliError::input(format!("--psd {}: {other}", path.display())),
    })?;
    for w in &psd.warnings {
        eprintln!("cohesion: warning: --psd {}: {w}", path.display());
    }
    let d = psd
        .discretise(classes)
        .map_err(|e| CliError::input(format!("--psd-classes: {e}")))?;
    if let Some(deviation) = d.moments_moved() {
        eprintln!(
            "cohesion: warning: --psd {}: {} classes keep the moments only within {:.1} % (d32, d43, span); more classes keep them within 1 %",
            path.display(),
            d.classes.len(),
            100.0 * deviation
        );
    }
    Ok((d.classes.clone(), d))
}

/// One line on the discretisation, for the report's notes.
pub(crate) fn psd_note(path: &Path, d: &Discretised) -> String {
    d.note(&path.display().to_string())
}

/// The discretisation as JSON.
pub(crate) fn psd_json(path: &Path, d: &Discretised) -> Value {
    let moments = |m: &cohesion_packing::psd_file::Moments| json!({"d32_m": m.d32_m, "d43_m": m.d43_m, "span": m.span});
    json!({
        "file": path.display().to_string(),
        "bins": d.bins,
        "classes": d.classes.len(),
        "measured": moments(&d.measured),
        "kept": moments(&d.classes_moments),
    })
}
