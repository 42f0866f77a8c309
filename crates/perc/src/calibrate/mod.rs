//! Calibration of the shear-zone parameters against measured strengths (physics.md §3.3).
//!
//! Every PERC term is proportional to n_l·p (layers × rupture probability), so the model is
//! f_c,i = β·g_i with β = n_l·p and g_i the strength of point i at n_l = p = 1. Only the product
//! is identifiable from strength data; we fit β by (weighted) least squares through the origin
//! and report n_l = β/p at the scene's p, with a Student-t confidence interval.

//!
//! Several parameters at once ([`fit_parameters`]): f_c is linear in β = (n_l·p, n_l·p·µ_wet,
//! n_l·p·µ_dry), so measured strengths over several binder contents and sizes fix n_l and the
//! friction coefficients together (faer's least squares), with intervals and correlations by
//! the delta method.

pub mod columns;
mod design;
mod joint;

pub use design::Point;
pub use joint::{FitParameter, FittedParameter, JointFit, fit_parameters};

use crate::error::{PercError, Result};
use crate::scene::Scene;
use crate::stats::{LeastSquares, Rank, lstsq};

/// How residuals are weighted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Weighting {
    /// Relative residuals (f − βg)/f: every point counts alike whatever its magnitude.
    Relative,
    /// Absolute residuals f − βg (Pa): large strengths dominate.
    Absolute,
}

/// A fitted n_l with its uncertainty.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PercFit {
    /// Fitted shear-layer count n_l (at the scene's rupture probability p).
    pub shear_layers: f64,
    /// Standard error of n_l.
    pub standard_error: f64,
    /// Confidence level of the interval (0.95).
    pub confidence: f64,
    /// Lower end of the confidence interval of n_l.
    pub ci_low: f64,
    /// Upper end of the confidence interval of n_l.
    pub ci_high: f64,
    /// The rupture probability p held fixed.
    pub rupture_probability: f64,
    /// Number of points.
    pub points: usize,
    /// Coefficient of determination of the fit (on the weighted scale).
    pub r_squared: f64,
    /// Predicted f_c at each point (Pa).
    pub predicted_pa: Vec<f64>,
    /// Relative residuals (measured − predicted)/measured.
    pub relative_residuals: Vec<f64>,
    /// Why the fit should not be trusted as it is (empty when nothing is suspect): a poor fit
    /// (R² < 0.5), a layer count below one layer, an interval reaching zero.
    pub warnings: Vec<String>,
}

/// The warnings of a fit of n_l (see [`PercFit::warnings`]).
fn fit_warnings(shear_layers: f64, ci_low: f64, r_squared: f64, points: usize) -> Vec<String> {
    let mut w = Vec::new();
    if r_squared < 0.5 {
        w.push(format!(
            "R² = {r_squared:.3} < 0.5: the model explains little of the measured variation (check units, the varied keys, or whether this powder's strength follows PERC's scalings)"
        ));
    }
    if shear_layers < 1.0 {
        w.push(format!(
            "n_l = {shear_layers:.3} is below one layer: a shear zone is at least one particle layer thick, so the model over-predicts these strengths (check the scene's other inputs: coordination, friction, binder)"
        ));
    }
    if ci_low <= 0.0 {
        w.push(format!(
            "the 95 % interval reaches {ci_low:.3} <= 0: the data do not determine n_l ({points} points); measure more points or over a wider range"
        ));
    }
    w
}

/// Fits n_l to measured points: each point sets some scene keys and gives a measured f_c.
///
/// # Formula
/// β = argmin Σ w_i(f_i − βg_i)², w_i = 1/f_i² (relative) or 1 (absolute):
/// β = Σw_i g_i f_i / Σw_i g_i², SE(β) = s/√(Σw_i g_i²), s² = Σw_i(f_i − βg_i)²/(m − 1);
/// CI = β ± t_{0.975, m−1}·SE. n_l = β/p.
///
/// # Errors
/// Fewer than 2 points, a non-positive measured f_c, a point whose keys make the scene invalid,
/// a scene that predicts no strength, strengths too many decades apart to weigh together.
///
/// # References
/// Seed §5 (n_l ≈ 8–10 for smooth glass beads); N. R. Draper, H. Smith, *Applied Regression
/// Analysis* (3rd ed.), ch. 1 (regression through the origin).
pub fn fit_shear_layers(base: &Scene, points: &[Point], weighting: Weighting) -> Result<PercFit> {
    let linear = fit_linear(base, points, &[FitParameter::ShearLayers], weighting)?;
    let p = base.packing.rupture_probability;
    let beta = linear.solution.coefficients[0];
    let se = linear.solution.standard_error(0);
    let t = linear.t_quantile;
    let ci_low = (beta - t * se) / p;
    Ok(PercFit {
        shear_layers: beta / p,
        standard_error: se / p,
        confidence: 0.95,
        ci_low,
        ci_high: (beta + t * se) / p,
        rupture_probability: p,
        points: linear.measured.len(),
        r_squared: linear.r_squared,
        warnings: fit_warnings(beta / p, ci_low, linear.r_squared, linear.measured.len()),
        predicted_pa: linear.predicted_pa,
        relative_residuals: linear.relative_residuals,
    })
}

/// A solved calibration: the least-squares solution and what the reports need of it.
pub(crate) struct Linear {
    pub(crate) solution: LeastSquares,
    pub(crate) measured: Vec<f64>,
    pub(crate) predicted_pa: Vec<f64>,
    pub(crate) relative_residuals: Vec<f64>,
    pub(crate) r_squared: f64,
    /// t_{0.975, m − n}.
    pub(crate) t_quantile: f64,
}

/// Evaluates the design at every point and solves it (weighted), with R² on the weighted scale.
pub(crate) fn fit_linear(
    base: &Scene,
    points: &[Point],
    parameters: &[FitParameter],
    weighting: Weighting,
) -> Result<Linear> {
    let n = parameters.len();
    if points.len() <= n {
        return Err(PercError::Unsupported {
            model: "fit perc",
            reason: format!(
                "needs at least {} measured points for {n} parameter{}, got {}",
                n + 1,
                if n == 1 { "" } else { "s" },
                points.len()
            ),
        });
    }
    let (rows, f) = design::design(base, points, parameters)?;
    let w: Vec<f64> = match weighting {
        Weighting::Relative => f.iter().map(|x| 1.0 / (x * x)).collect(),
        Weighting::Absolute => vec![1.0; f.len()],
    };
    let row_refs: Vec<&[f64]> = rows.iter().map(|r| r.as_slice()).collect();
    let solution = match lstsq(&row_refs, &f, Some(&w)) {
        Ok(s) => s,
        Err(Rank::Deficient { column, .. }) => {
            return Err(PercError::Unsupported {
                model: "fit perc",
                reason: format!(
                    "{} cannot be fitted from these points: {}",
                    parameters[column].name(),
                    parameters[column].why_undetermined()
                ),
            });
        }
        Err(_) => return Err(not_finite(&f)),
    };
    let m = f.len();
    let mean_f: f64 = f.iter().zip(&w).map(|(f, w)| w * f).sum::<f64>() / w.iter().sum::<f64>();
    let ss_tot: f64 = f
        .iter()
        .zip(&w)
        .map(|(f, w)| w * (f - mean_f).powi(2))
        .sum();
    let ss_res = solution.residual_sum_of_squares;
    let r_squared = if ss_tot > 0.0 {
        1.0 - ss_res / ss_tot
    } else {
        1.0
    };
    let t_quantile = crate::stats::student_t_quantile(0.975, (m - n) as f64)?;
    let predicted_pa: Vec<f64> = f
        .iter()
        .zip(&solution.residuals)
        .map(|(f, r)| f - r)
        .collect();
    let relative_residuals = f
        .iter()
        .zip(&solution.residuals)
        .map(|(f, r)| r / f)
        .collect();
    let se0 = solution.standard_error(0);
    if ![solution.coefficients[0], se0, r_squared]
        .iter()
        .all(|v| v.is_finite())
    {
        return Err(not_finite(&f));
    }
    Ok(Linear {
        solution,
        measured: f,
        predicted_pa,
        relative_residuals,
        r_squared,
        t_quantile,
    })
}

/// Strengths many decades apart (1e-155 Pa beside kPa) square to under- or overflow.
fn not_finite(f: &[f64]) -> PercError {
    let (lo, hi) = f.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
        (lo.min(*v), hi.max(*v))
    });
    PercError::Unsupported {
        model: "fit perc",
        reason: format!(
            "the fit is not a finite number: the measured fc_pa span {} to {} Pa, too many decades to weigh together (check the units of the column)",
            cohesion_forces::error::brief(lo),
            cohesion_forces::error::brief(hi)
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn recovers_the_layer_count_of_synthetic_data() {
        let scene = Scene::default_scene().unwrap();
        let truth = 7.5;
        let mut points = Vec::new();
        for (i, c) in [0.002, 0.005, 0.01, 0.02, 0.04].iter().enumerate() {
            let mut s = scene.clone();
            s.set_number("binder.mass_fraction", *c).unwrap();
            s.packing.shear_layers = truth;
            let noise = 1.0 + 0.02 * if i % 2 == 0 { 1.0 } else { -1.0 };
            points.push((
                vec![("binder.mass_fraction".to_owned(), *c)],
                crate::plan::evaluate_terms(&s).unwrap().total_pa() * noise,
            ));
        }
        let fit = fit_shear_layers(&scene, &points, Weighting::Relative).unwrap();
        assert!((fit.shear_layers - truth).abs() < 0.1, "{fit:?}");
        assert!(fit.ci_low < truth && truth < fit.ci_high);
        let exact: Vec<_> = points
            .iter()
            .map(|(k, f)| {
                (
                    k.clone(),
                    *f / if k[0].1 == 0.002 || k[0].1 == 0.01 || k[0].1 == 0.04 {
                        1.02
                    } else {
                        0.98
                    },
                )
            })
            .collect();
        let fit = fit_shear_layers(&scene, &exact, Weighting::Absolute).unwrap();
        assert!((fit.shear_layers / truth - 1.0).abs() < 1e-12 && fit.standard_error < 1e-9);
    }
}
