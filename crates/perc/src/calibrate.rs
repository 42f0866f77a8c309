//! Calibration of the shear-zone parameters against measured strengths (physics.md §3.3).
//!
//! Every PERC term is proportional to n_l·p (layers × rupture probability), so the model is
//! f_c,i = β·g_i with β = n_l·p and g_i the strength of point i at n_l = p = 1. Only the product
//! is identifiable from strength data; we fit β by (weighted) least squares through the origin
//! and report n_l = β/p at the scene's p, with a Student-t confidence interval.

use crate::error::{PercError, Result};
use crate::plan::evaluate_terms;
use crate::scene::Scene;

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
/// # References
/// Seed §5 (n_l ≈ 8–10 for smooth glass beads); N. R. Draper, H. Smith, *Applied Regression
/// Analysis* (3rd ed.), ch. 1 (regression through the origin).
pub fn fit_shear_layers(
    base: &Scene,
    points: &[(Vec<(String, f64)>, f64)],
    weighting: Weighting,
) -> Result<PercFit> {
    if points.len() < 2 {
        return Err(PercError::Unsupported {
            model: "fit perc",
            reason: format!("needs at least 2 measured points, got {}", points.len()),
        });
    }
    let p = base.packing.rupture_probability;
    let mut g = Vec::with_capacity(points.len());
    let mut f = Vec::with_capacity(points.len());
    for (i, (keys, fc)) in points.iter().enumerate() {
        if !(fc.is_finite() && *fc > 0.0) {
            return Err(crate::error::out_of_range(
                &format!("point {}: fc_pa", i + 1),
                *fc,
                "> 0 and finite",
            ));
        }
        let mut scene = base.clone();
        for (k, v) in keys {
            scene.set_number(k, *v)?;
        }
        scene.packing.shear_layers = 1.0;
        scene.packing.rupture_probability = 1.0;
        scene.validate().map_err(|e| PercError::Scene {
            location: format!("point {}: ", i + 1),
            message: e.to_string(),
        })?;
        let unit = evaluate_terms(&scene)?.total_pa();
        if !(unit > 0.0) {
            return Err(PercError::Unsupported {
                model: "fit perc",
                reason: format!(
                    "point {}: the scene predicts no strength at all (f_c = 0); nothing to scale",
                    i + 1
                ),
            });
        }
        g.push(unit);
        f.push(*fc);
    }
    let w: Vec<f64> = match weighting {
        Weighting::Relative => f.iter().map(|x| 1.0 / (x * x)).collect(),
        Weighting::Absolute => vec![1.0; f.len()],
    };
    let sgg: f64 = g.iter().zip(&w).map(|(g, w)| w * g * g).sum();
    let sgf: f64 = g.iter().zip(&f).zip(&w).map(|((g, f), w)| w * g * f).sum();
    let beta = sgf / sgg;
    let m = f.len();
    let ss_res: f64 = g
        .iter()
        .zip(&f)
        .zip(&w)
        .map(|((g, f), w)| w * (f - beta * g).powi(2))
        .sum();
    let mean_f: f64 = f.iter().zip(&w).map(|(f, w)| w * f).sum::<f64>() / w.iter().sum::<f64>();
    let ss_tot: f64 = f
        .iter()
        .zip(&w)
        .map(|(f, w)| w * (f - mean_f).powi(2))
        .sum();
    let s2 = ss_res / (m - 1) as f64;
    let se = (s2 / sgg).sqrt();
    let t = crate::stats::student_t_quantile(0.975, (m - 1) as f64)?;
    let r_squared = if ss_tot > 0.0 {
        1.0 - ss_res / ss_tot
    } else {
        1.0
    };
    let ci_low = (beta - t * se) / p;
    if ![beta, se, ci_low, r_squared].iter().all(|v| v.is_finite()) {
        // Strengths many decades apart (1e-155 Pa beside kPa) square to under- or overflow.
        let (lo, hi) = f.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), v| {
            (lo.min(*v), hi.max(*v))
        });
        return Err(PercError::Unsupported {
            model: "fit perc",
            reason: format!(
                "the fit is not a finite number: the measured fc_pa span {} to {} Pa, too many decades to weigh together (check the units of the column)",
                cohesion_forces::error::brief(lo),
                cohesion_forces::error::brief(hi)
            ),
        });
    }
    Ok(PercFit {
        shear_layers: beta / p,
        standard_error: se / p,
        confidence: 0.95,
        ci_low,
        ci_high: (beta + t * se) / p,
        rupture_probability: p,
        points: m,
        r_squared,
        predicted_pa: g.iter().map(|g| beta * g).collect(),
        relative_residuals: g.iter().zip(&f).map(|(g, f)| (f - beta * g) / f).collect(),
        warnings: fit_warnings(beta / p, ci_low, r_squared, m),
    })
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
                evaluate_terms(&s).unwrap().total_pa() * noise,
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
