//! The measured error of the default mixture model: its largest error in the load-bearing
//! (backbone) contact fractions f_ij, which it predicts, against our jammed packings over the
//! binary grid of `cohesion mixture --accuracy` (size ratios 1.5–5 at 10–90 % fines by mass,
//! 1:10 at 10 %), so that a caller can decide whether the analytic model meets a tolerance or a
//! packing must be simulated.
//!
//! The table is `data/mixture_model_error.csv`, written by `cohesion mixture --accuracy
//! --simulations docs/data/mixture_simulations.json --error-map FILE` from the committed
//! simulations (a test checks that it is their own).

use crate::PackingError;

/// The committed table.
const TABLE: &str = include_str!("../../data/mixture_model_error.csv");

/// One measured mixture: size ratio (coarse / fine), fines mass fraction, largest |Δf_ij|.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Point {
    ratio: f64,
    fines: f64,
    max_abs_df: f64,
}

/// The table's points, parsed once per process (a sweep decides per point).
fn points() -> Result<&'static [Point], PackingError> {
    static POINTS: std::sync::OnceLock<Result<Vec<Point>, String>> = std::sync::OnceLock::new();
    POINTS
        .get_or_init(|| parse_points().map_err(|e| e.to_string()))
        .as_deref()
        .map_err(|reason| PackingError::Invalid {
            parameter: "mixture_model_error.csv",
            reason: reason.clone(),
        })
}

fn parse_points() -> Result<Vec<Point>, PackingError> {
    let bad = |reason: String| PackingError::Invalid {
        parameter: "mixture_model_error.csv",
        reason,
    };
    let mut reader = csv::Reader::from_reader(TABLE.as_bytes());
    let mut out = Vec::new();
    for record in reader.records() {
        let r = record.map_err(|e| bad(e.to_string()))?;
        let num = |k: usize| -> Result<f64, PackingError> {
            r.get(k)
                .and_then(|s| s.parse().ok())
                .ok_or_else(|| bad(format!("row {:?}", r)))
        };
        out.push(Point {
            ratio: num(0)?,
            fines: num(1)?,
            max_abs_df: num(3)?,
        });
    }
    Ok(out)
}

/// The measured bound on the default mixture model's largest error in the contact fractions
/// f_ij (absolute) for a mixture of (diameter m, mass fraction) classes, or `None` where it was
/// not measured.
///
/// # Formula
/// One class: 0 (no split to predict). Two classes with size ratio r = d_coarse/d_fine and fines
/// mass fraction x inside the grid: the largest measured |Δf_ij| at the four grid mixtures
/// around (r, x) (the grid's neighbouring ratios and fractions). Otherwise (more classes, a
/// ratio or fraction beyond the grid, or a cell with a corner not simulated, as every cell
/// between ratios 5 and 10 above 10 % fines): `None`.
///
/// The measured values include the sampling error of the simulations (about 0.005 where the
/// coarse class has 150 spheres).
///
/// # Errors
/// [`PackingError::Invalid`] if the committed table cannot be read (a build defect).
///
/// # References
/// docs/mixture_vs_simulation.md (the simulations and every model's errors).
///
/// ```
/// # use cohesion_packing::mixture::measured_error::measured_contact_fraction_error;
/// // 45/130 um at 50 % fines: within the ratio 2-3 cell, about 0.011.
/// let e = measured_contact_fraction_error(&[(45e-6, 0.5), (130e-6, 0.5)]).unwrap().unwrap();
/// assert!(e > 0.0 && e < 0.015, "{e}");
/// // Ratio 10 at 50 % fines: not measured (only 1:10 at 10 % is).
/// assert_eq!(measured_contact_fraction_error(&[(10e-6, 0.5), (100e-6, 0.5)]).unwrap(), None);
/// ```
pub fn measured_contact_fraction_error(
    classes: &[(f64, f64)],
) -> Result<Option<f64>, PackingError> {
    let live: Vec<(f64, f64)> = classes.iter().copied().filter(|c| c.1 > 0.0).collect();
    let (fine, coarse) = match live.as_slice() {
        [_] => return Ok(Some(0.0)),
        [a, b] if a.0 <= b.0 => (*a, *b),
        [a, b] => (*b, *a),
        _ => return Ok(None),
    };
    let ratio = coarse.0 / fine.0;
    let x = fine.1 / (fine.1 + coarse.1);
    let pts = points()?;
    let axis = |values: Vec<f64>, v: f64| -> Option<(f64, f64)> {
        let mut grid = values;
        grid.sort_by(f64::total_cmp);
        grid.dedup();
        let eps = 1e-9;
        let lo = grid.iter().rev().find(|&&g| g <= v + eps)?;
        let hi = grid.iter().find(|&&g| g >= v - eps)?;
        Some((*lo, *hi))
    };
    let Some((r0, r1)) = axis(pts.iter().map(|p| p.ratio).collect(), ratio) else {
        return Ok(None);
    };
    let Some((x0, x1)) = axis(pts.iter().map(|p| p.fines).collect(), x) else {
        return Ok(None);
    };
    let corner = |r: f64, f: f64| {
        pts.iter()
            .find(|p| (p.ratio - r).abs() < 1e-9 && (p.fines - f).abs() < 1e-9)
            .map(|p| p.max_abs_df)
    };
    let corners = [
        corner(r0, x0),
        corner(r0, x1),
        corner(r1, x0),
        corner(r1, x1),
    ];
    Ok(corners
        .iter()
        .copied()
        .collect::<Option<Vec<f64>>>()
        .map(|c| c.into_iter().fold(0.0, f64::max)))
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn grid_points_give_their_own_value_and_cells_their_largest_corner() {
        let at = |r: f64, x: f64| {
            measured_contact_fraction_error(&[(100e-6 / r, x), (100e-6, 1.0 - x)])
                .unwrap()
                .unwrap()
        };
        assert_eq!(at(3.0, 0.1), 0.020026);
        assert_eq!(at(5.0, 0.1), 0.150998);
        // The one mixture of ratio 10: no fine carries load, and the model says so.
        assert_eq!(at(10.0, 0.1), 0.0);
        // Between ratios 5 and 10 at 10 % fines: the larger of the two.
        assert_eq!(at(7.0, 0.1), 0.150998);
        // Between ratios 3 and 5 at 20 % fines: the larger of the two (1:5, below the filling
        // of the coarse voids, is the model's worst).
        assert_eq!(at(4.0, 0.2), 0.224078);
        // Between ratios 3 and 5 and 10-15 % fines: the worst of the four.
        assert_eq!(at(4.0, 0.12), 0.150998);
        // Order of the classes does not matter.
        let e = measured_contact_fraction_error(&[(100e-6, 0.5), (50e-6, 0.5)]).unwrap();
        assert_eq!(e, Some(at(2.0, 0.5)));
    }

    #[test]
    fn outside_the_grid_is_not_measured() {
        let none = |c: &[(f64, f64)]| measured_contact_fraction_error(c).unwrap();
        assert_eq!(none(&[(50e-6, 0.05), (100e-6, 0.95)]), None);
        assert_eq!(none(&[(80e-6, 0.5), (100e-6, 0.5)]), None, "ratio 1.25");
        assert_eq!(
            none(&[(14e-6, 0.15), (100e-6, 0.85)]),
            None,
            "ratio 7: (10, 0.25) missing"
        );
        assert_eq!(none(&[(5e-6, 0.1), (100e-6, 0.9)]), None, "ratio 20");
        assert_eq!(none(&[(10e-6, 0.3), (20e-6, 0.3), (40e-6, 0.4)]), None);
        assert_eq!(none(&[(50e-6, 1.0)]), Some(0.0));
    }
}
