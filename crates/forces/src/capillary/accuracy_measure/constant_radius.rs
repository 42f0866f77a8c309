//! The constant-radius models (volatile liquids) against the exact constant-pressure family.

use super::{Failed, Row, summarise, summarise_errors};
use crate::capillary::accuracy::{
    COMPARED_CONSTANT_RADIUS, FamilySpec, KelvinSpec, PointError, Regime,
    compare_family_constant_pressure, compare_kelvin, kelvin_grid,
};
use rayon::prelude::*;

/// The constant-radius rows and the families whose exact solution failed.
pub struct ConstantRadius {
    /// The rows.
    pub rows: Vec<Row>,
    /// The failed families, with why.
    pub failed: Vec<(Failed, String)>,
}

/// Rows of the constant-radius models against the exact constant-pressure family.
pub fn constant_radius_rows(grid: &[FamilySpec]) -> ConstantRadius {
    const REFERENCE: &str = "young-laplace-constant-pressure";
    let mut rows = Vec::new();
    let mut failed = Vec::new();
    let results: Vec<Result<Vec<PointError>, String>> = grid
        .par_iter()
        .map(|spec| {
            compare_family_constant_pressure(*spec, &COMPARED_CONSTANT_RADIUS)
                .map_err(|e| e.to_string())
        })
        .collect();
    let mut points = Vec::new();
    for (spec, r) in grid.iter().zip(results) {
        match r {
            Ok(p) => points.extend(p),
            Err(e) => failed.push((Failed::volume(spec, REFERENCE), e)),
        }
    }
    for model in COMPARED_CONSTANT_RADIUS {
        let mine: Vec<&PointError> = points.iter().filter(|p| p.model == model).collect();
        for regime in [
            Some(Regime::Contact),
            Some(Regime::MidRange),
            Some(Regime::NearRupture),
            None,
        ] {
            let sel: Vec<&PointError> = mine
                .iter()
                .copied()
                .filter(|p| regime.is_none_or(|r| Regime::of(p.gap_fraction) == r))
                .collect();
            let (answered, refused, median, max) = summarise(&sel);
            rows.push(Row {
                model: model.name(),
                reference: REFERENCE,
                regime: regime.map_or("all", Regime::name).to_owned(),
                answered,
                refused,
                median,
                max,
            });
        }
    }
    kelvin_rows(&mut rows, &mut failed);
    ConstantRadius { rows, failed }
}

/// Rows of seed Eq. 3-6 (the Kelvin meniscus) against the exact constant-pressure family, per
/// regime overall and per |r_K|/R₁; the families whose exact solution failed go to `failed`.
fn kelvin_rows(rows: &mut Vec<Row>, failed: &mut Vec<(Failed, String)>) {
    const REFERENCE: &str = "young-laplace-constant-pressure";
    let kelvin = kelvin_grid();
    let results: Vec<Result<Vec<(f64, f64)>, String>> = kelvin
        .par_iter()
        .map(|spec| compare_kelvin(*spec).map_err(|e| e.to_string()))
        .collect();
    let mut errors: Vec<(KelvinSpec, f64, f64)> = Vec::new();
    for (spec, r) in kelvin.iter().zip(results) {
        match r {
            Ok(p) => errors.extend(p.into_iter().map(|(frac, e)| (*spec, frac, e))),
            Err(e) => failed.push((Failed::kelvin(spec), e)),
        }
    }
    let regimes = [Regime::Contact, Regime::MidRange, Regime::NearRupture];
    let mut push = |regime: String, sel: Vec<f64>| {
        // Eq. 3-6 answers everywhere (zero force beyond its reach counts as an error).
        let (answered, median, max) = summarise_errors(sel);
        rows.push(Row {
            model: "kelvin-meniscus (Eq. 3-6)",
            reference: REFERENCE,
            regime,
            answered,
            refused: 0,
            median,
            max,
        });
    };
    for regime in regimes {
        push(
            regime.name().to_owned(),
            errors
                .iter()
                .filter(|(_, f, _)| Regime::of(*f) == regime)
                .map(|e| e.2)
                .collect(),
        );
    }
    push("all".to_owned(), errors.iter().map(|e| e.2).collect());
    for ratio in crate::capillary::accuracy::KELVIN_RATIOS {
        for regime in regimes {
            let label = format!("{}, |r_K|/R1 = {ratio:e}", regime.name());
            push(
                label,
                errors
                    .iter()
                    .filter(|(s, f, _)| s.kelvin_ratio == ratio && Regime::of(*f) == regime)
                    .map(|e| e.2)
                    .collect(),
            );
        }
    }
}
