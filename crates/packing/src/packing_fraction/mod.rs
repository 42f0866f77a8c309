//! Packing fraction of mixtures: de Larrard's compressible packing model ([`cpm`]), Yu and
//! Standish's linear packing model ([`yu_standish`]) and the Furnas limit ([`furnas`]).

pub mod cpm;
pub mod furnas;
pub mod yu_standish;

use crate::PackingError;

/// A monosize packing fraction in (0, 1).
fn check_monosize_packing_fraction(phi0: f64) -> Result<f64, PackingError> {
    if phi0.is_finite() && phi0 > 0.0 && phi0 < 1.0 {
        Ok(phi0)
    } else {
        Err(PackingError::OutOfRange {
            parameter: "packing_fraction",
            value: phi0,
            valid: "in (0, 1)",
        })
    }
}

/// Classes (diameter, volume fraction) sorted by decreasing diameter, fractions normalised to 1.
fn sorted_classes(classes: &[(f64, f64)]) -> Result<Vec<(f64, f64)>, PackingError> {
    let invalid = |reason: &str| PackingError::Invalid {
        parameter: "classes",
        reason: reason.into(),
    };
    if classes.is_empty() {
        return Err(invalid("at least one class is needed"));
    }
    if classes
        .iter()
        .any(|&(d, x)| !(d.is_finite() && d > 0.0 && x.is_finite() && x >= 0.0))
    {
        return Err(invalid("diameters > 0 and fractions >= 0 are needed"));
    }
    let total: f64 = classes.iter().map(|c| c.1).sum();
    if !(total > 0.0 && total.is_finite()) {
        return Err(invalid("the fractions must have a positive, finite sum"));
    }
    let mut c: Vec<(f64, f64)> = classes.iter().map(|&(d, x)| (d, x / total)).collect();
    c.sort_by(|a, b| b.0.total_cmp(&a.0));
    Ok(c)
}
