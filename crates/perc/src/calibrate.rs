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
    let t = student_t_quantile(0.975, (m - 1) as f64);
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

/// ln Γ(x) for x > 0 (Lanczos approximation, g = 7, nine terms; relative error < 1e-13).
fn ln_gamma(x: f64) -> f64 {
    const C: [f64; 9] = [
        0.999_999_999_999_809_9,
        676.520_368_121_885_1,
        -1_259.139_216_722_402_8,
        771.323_428_777_653_1,
        -176.615_029_162_140_6,
        12.507_343_278_686_905,
        -0.138_571_095_265_720_12,
        9.984_369_578_019_572e-6,
        1.505_632_735_149_311_6e-7,
    ];
    if x < 0.5 {
        // Reflection: Γ(x)Γ(1−x) = π/sin(πx).
        return (core::f64::consts::PI / (core::f64::consts::PI * x).sin()).ln()
            - ln_gamma(1.0 - x);
    }
    let x = x - 1.0;
    let mut a = C[0];
    let t = x + 7.5;
    for (i, c) in C.iter().enumerate().skip(1) {
        a += c / (x + i as f64);
    }
    0.5 * (2.0 * core::f64::consts::PI).ln() + (x + 0.5) * t.ln() - t + a.ln()
}

/// Regularised incomplete beta I_x(a, b), by its continued fraction (modified Lentz).
fn incomplete_beta(x: f64, a: f64, b: f64) -> f64 {
    if x <= 0.0 {
        return 0.0;
    }
    if x >= 1.0 {
        return 1.0;
    }
    let front =
        (ln_gamma(a + b) - ln_gamma(a) - ln_gamma(b) + a * x.ln() + b * (1.0 - x).ln()).exp();
    if x > (a + 1.0) / (a + b + 2.0) {
        return 1.0 - incomplete_beta(1.0 - x, b, a);
    }
    let tiny = 1e-300;
    let mut c = 1.0;
    let mut d = 1.0 - (a + b) * x / (a + 1.0);
    if d.abs() < tiny {
        d = tiny;
    }
    d = 1.0 / d;
    let mut h = d;
    for m in 1..300 {
        let m = m as f64;
        // Even step.
        let num = m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
        d = 1.0 + num * d;
        d = if d.abs() < tiny { 1.0 / tiny } else { 1.0 / d };
        c = 1.0 + num / c;
        if c.abs() < tiny {
            c = tiny;
        }
        h *= d * c;
        // Odd step.
        let num = -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
        d = 1.0 + num * d;
        d = if d.abs() < tiny { 1.0 / tiny } else { 1.0 / d };
        c = 1.0 + num / c;
        if c.abs() < tiny {
            c = tiny;
        }
        let delta = d * c;
        h *= delta;
        if (delta - 1.0).abs() < 1e-15 {
            break;
        }
    }
    front * h / a
}

/// Student-t cumulative distribution with ν degrees of freedom.
fn student_t_cdf(t: f64, nu: f64) -> f64 {
    let tail = 0.5 * incomplete_beta(nu / (nu + t * t), 0.5 * nu, 0.5);
    if t >= 0.0 { 1.0 - tail } else { tail }
}

/// Quantile of the Student-t distribution (bisection on the CDF, to 1e-12).
pub fn student_t_quantile(probability: f64, nu: f64) -> f64 {
    let (mut lo, mut hi) = (-1e4, 1e4);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if student_t_cdf(mid, nu) < probability {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-12 {
            break;
        }
    }
    0.5 * (lo + hi)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn t_quantiles_match_tables() {
        for (nu, q) in [
            (1.0, 12.706_204_736),
            (2.0, 4.302_652_730),
            (5.0, 2.570_581_836),
            (10.0, 2.228_138_852),
            (30.0, 2.042_272_456),
            (1e6, 1.959_966_0),
        ] {
            let t = student_t_quantile(0.975, nu);
            assert!((t - q).abs() < 1e-6 * q, "nu {nu}: {t} vs {q}");
        }
    }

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
