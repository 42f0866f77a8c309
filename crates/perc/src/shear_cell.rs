//! Shear-cell analysis: from measured yield loci to f_c, σ₁, ffc and the flow function.
//!
//! For one consolidation, the failure points (σ, τ) at normal loads below the preshear load form
//! the yield locus τ = c + σ tanφ_i (least squares). The Mohr circle through the origin tangent
//! to it gives f_c; the circle through the preshear (steady-state) point tangent to it gives σ₁
//! and σ₂; the line through the origin tangent to the σ₁ circle is the effective yield locus φ_e.
//! Across consolidations f_c(σ₁) is the flow function, fitted as f_c = a₁σ₁ + f_c0 (Tomas).
//!
//! References: D. Schulze, *Powders and Bulk Solids* (Springer, 2008), ch. 3; A. W. Jenike,
//! Bull. 123, Utah Eng. Exp. Stn. (1964); J. Tomas, Part. Sci. Technol. 19 (2001) 95.

use crate::comparators::jenike;
use crate::error::{PercError, Result};
use crate::stats::student_t_quantile;
use serde::Serialize;

/// One measured point of a shear test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ShearPoint {
    /// Normal stress σ (Pa).
    pub normal_stress_pa: f64,
    /// Shear stress τ (Pa).
    pub shear_stress_pa: f64,
    /// True for the steady-state (preshear) point, false for a failure point.
    pub preshear: bool,
    /// Line of the input file, for error messages.
    pub line: u64,
}

/// A straight line τ = intercept + slope·σ fitted by least squares, with its uncertainties.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LineFit {
    /// Slope.
    pub slope: f64,
    /// Intercept.
    pub intercept: f64,
    /// Standard error of the slope (0 with two points).
    pub slope_se: f64,
    /// Standard error of the intercept.
    pub intercept_se: f64,
    /// Covariance of slope and intercept.
    pub covariance: f64,
    /// Coefficient of determination.
    pub r_squared: f64,
    /// Residuals y − ŷ, in input order.
    pub residuals: Vec<f64>,
    /// Residual degrees of freedom (n − 2).
    pub dof: usize,
}

/// Ordinary least squares of y on x, computed about the mean of x (well conditioned), by
/// [`crate::stats::lstsq`]; `None` for fewer than two points or a single x value.
///
/// # Formula
/// slope = Σ(x−x̄)(y−ȳ)/Σ(x−x̄)², intercept = ȳ − slope·x̄, s² = Σr²/(n−2),
/// Var(slope) = s²/Sxx, Var(intercept) = s²(1/n + x̄²/Sxx), Cov = −x̄ s²/Sxx.
///
/// # References
/// N. R. Draper, H. Smith, *Applied Regression Analysis* (3rd ed.), ch. 1.
pub fn fit_line(x: &[f64], y: &[f64]) -> Option<LineFit> {
    let n = x.len();
    if n < 2 || y.len() != n {
        return None;
    }
    let nf = n as f64;
    let mx = x.iter().sum::<f64>() / nf;
    let my = y.iter().sum::<f64>() / nf;
    // Columns 1 and x − x̄: orthogonal, so the QR is as well conditioned as the data allow.
    let design: Vec<[f64; 2]> = x.iter().map(|v| [1.0, v - mx]).collect();
    let rows: Vec<&[f64]> = design.iter().map(|r| r.as_slice()).collect();
    let fit = crate::stats::lstsq(&rows, y, None).ok()?;
    let (level, slope) = (fit.coefficients[0], fit.coefficients[1]);
    let c = &fit.covariance;
    let ss_tot: f64 = y.iter().map(|b| (b - my).powi(2)).sum();
    let ss_res = fit.residual_sum_of_squares;
    Some(LineFit {
        slope,
        intercept: level - slope * mx,
        slope_se: c[1][1].max(0.0).sqrt(),
        intercept_se: (c[0][0] + mx * mx * c[1][1] - 2.0 * mx * c[0][1])
            .max(0.0)
            .sqrt(),
        covariance: c[0][1] - mx * c[1][1],
        r_squared: if ss_tot > 0.0 {
            1.0 - ss_res / ss_tot
        } else {
            1.0
        },
        residuals: fit.residuals,
        dof: fit.degrees_of_freedom,
    })
}

/// f_c of the Mohr circle through the origin tangent to τ = c + σ tanφ.
///
/// # Formula
/// f_c = 2c cosφ/(1 − sinφ) (= 2c/(secφ − tanφ)).
///
/// # References
/// Schulze (2008) §3.3; physics.md §4.
///
/// ```
/// # use cohesion_perc::shear_cell::unconfined_yield_strength_pa;
/// assert!((unconfined_yield_strength_pa(1000.0, 30f64.to_radians()) - 2000.0 * 3f64.sqrt()).abs() < 1e-9);
/// ```
pub fn unconfined_yield_strength_pa(cohesion_pa: f64, angle_rad: f64) -> f64 {
    2.0 * cohesion_pa * angle_rad.cos() / (1.0 - angle_rad.sin())
}

/// The Mohr circle through (σ_p, τ_p) tangent to τ = c + mσ: (centre, radius), the larger of the
/// two whose tangent point lies at or below σ_p (the locus ends at the preshear load).
///
/// # Formula
/// With centre s on the σ axis: (σ_p − s)² + τ_p² = (c + ms)²/(1 + m²), i.e.
/// s² − 2s[σ_p(1+m²) + cm] + (1+m²)(σ_p² + τ_p²) − c² = 0; tangent point σ_T = s − r sinφ.
///
/// # References
/// Schulze (2008) §3.3.
pub fn preshear_circle(
    cohesion_pa: f64,
    slope: f64,
    sigma_p: f64,
    tau_p: f64,
) -> Option<(f64, f64)> {
    let k = 1.0 + slope * slope;
    let b = sigma_p * k + cohesion_pa * slope;
    // b² − c₀ = k(τ_L − τ_p)(τ_L + τ_p) with τ_L the locus at σ_p: no cancellation but the
    // physical one (the distance of the preshear point below the locus).
    let tau_locus = cohesion_pa + slope * sigma_p;
    let disc = k * (tau_locus - tau_p) * (tau_locus + tau_p);
    // A preshear point above the extrapolated locus has no circle through it tangent to the
    // locus; within 5 % of τ we take the circle tangent at the locus end (double root).
    if disc < 0.0 && tau_p > 1.05 * tau_locus {
        return None;
    }
    let disc = disc.max(0.0);
    let root = disc.sqrt();
    let sin_phi = slope / k.sqrt();
    let mut best: Option<(f64, f64)> = None;
    for s in [b + root, b - root] {
        let r = (cohesion_pa + slope * s) / k.sqrt();
        if !(r > 0.0 && s > 0.0) {
            continue;
        }
        let tangent = s - r * sin_phi;
        if tangent <= sigma_p * (1.0 + 1e-9) + 1e-12 && best.is_none_or(|(bs, _)| s > bs) {
            best = Some((s, r));
        }
    }
    best
}

/// Results of one consolidation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Consolidation {
    /// The consolidation's id from the input.
    pub id: String,
    /// Yield-locus angle φ_i (degrees).
    pub yield_locus_angle_deg: f64,
    /// Cohesion c: the locus's intercept at σ = 0 (Pa).
    pub cohesion_pa: f64,
    /// Tensile intercept of the locus, c/tanφ_i (Pa, positive).
    pub tensile_strength_pa: f64,
    /// Unconfined yield strength (Pa).
    pub fc_pa: f64,
    /// Major principal stress of consolidation (Pa).
    pub sigma1_pa: f64,
    /// Minor principal stress of consolidation (Pa).
    pub sigma2_pa: f64,
    /// Effective angle of internal friction φ_e (degrees).
    pub effective_angle_deg: f64,
    /// ffc = σ₁/f_c (absent when f_c ≤ 0).
    pub ffc: Option<f64>,
    /// Jenike class (scheme named).
    pub flowability: String,
    /// R² of the locus fit.
    pub r_squared: f64,
    /// Residuals of the failure points about the locus (Pa).
    pub residuals_pa: Vec<f64>,
    /// Standard error of the cohesion (Pa).
    pub cohesion_se_pa: f64,
    /// Standard error of the locus angle (degrees).
    pub yield_locus_angle_se_deg: f64,
    /// Standard error of f_c by the delta method (Pa).
    pub fc_se_pa: f64,
    /// 95 % interval of f_c (Pa) from the t distribution with n − 2 degrees of freedom.
    pub fc_ci_pa: [f64; 2],
    /// Preshear point used (σ, τ) (Pa).
    pub preshear_pa: [f64; 2],
    /// Number of failure points.
    pub failure_points: usize,
}

/// The flow function across consolidations.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FlowFunction {
    /// a₁ of f_c = a₁σ₁ + f_c0.
    pub slope: f64,
    /// f_c0 (Pa).
    pub intercept_pa: f64,
    /// Standard error of a₁.
    pub slope_se: f64,
    /// Standard error of f_c0 (Pa).
    pub intercept_se_pa: f64,
    /// R² of the fit.
    pub r_squared: f64,
}

/// The whole analysis.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ShearTest {
    /// Per consolidation, in input order.
    pub consolidations: Vec<Consolidation>,
    /// f_c(σ₁) fit, with at least two consolidations.
    pub flow_function: Option<FlowFunction>,
    /// The flowability scheme.
    pub scheme: &'static str,
}

fn row_error(line: u64, message: String) -> PercError {
    PercError::Scene {
        location: format!("line {line}: "),
        message,
    }
}

/// What the checks of one consolidation's points establish.
struct Checked {
    /// Mean preshear normal and shear stress (Pa).
    sigma_p: f64,
    tau_p: f64,
    /// Line of the first preshear point.
    preshear_line: u64,
    failure_points: usize,
}

/// Stresses finite and non-negative; one preshear load (within 1 %); at least two failure points,
/// all below it, with shear rising with normal stress.
fn check_consolidation(id: &str, points: &[ShearPoint]) -> Result<Checked> {
    let pre: Vec<&ShearPoint> = points.iter().filter(|p| p.preshear).collect();
    let mut fail: Vec<&ShearPoint> = points.iter().filter(|p| !p.preshear).collect();
    let first_line = points.first().map_or(0, |p| p.line);
    for p in points {
        if !(p.normal_stress_pa.is_finite() && p.shear_stress_pa.is_finite()) {
            return Err(row_error(p.line, "stresses must be finite".into()));
        }
        if p.normal_stress_pa < 0.0 || p.shear_stress_pa < 0.0 {
            return Err(row_error(
                p.line,
                "stresses must be >= 0 (compression positive)".into(),
            ));
        }
    }
    if pre.is_empty() {
        return Err(row_error(
            first_line,
            format!("consolidation {id}: no preshear point (kind = preshear)"),
        ));
    }
    if fail.len() < 2 {
        return Err(row_error(
            first_line,
            format!(
                "consolidation {id}: {} failure point(s); a yield locus needs at least 2",
                fail.len()
            ),
        ));
    }
    let sigma_p = pre.iter().map(|p| p.normal_stress_pa).sum::<f64>() / pre.len() as f64;
    let tau_p = pre.iter().map(|p| p.shear_stress_pa).sum::<f64>() / pre.len() as f64;
    for p in &pre {
        if (p.normal_stress_pa - sigma_p).abs() > 0.01 * sigma_p {
            return Err(row_error(
                p.line,
                format!(
                    "consolidation {id}: preshear normal stresses differ by more than 1 % (one consolidation, one preshear load)"
                ),
            ));
        }
    }
    for p in &fail {
        if p.normal_stress_pa >= sigma_p {
            return Err(row_error(
                p.line,
                format!(
                    "consolidation {id}: failure point at normal stress {} Pa is not below the preshear load {sigma_p} Pa",
                    p.normal_stress_pa
                ),
            ));
        }
    }
    fail.sort_by(|a, b| {
        a.normal_stress_pa
            .total_cmp(&b.normal_stress_pa)
            .then(a.line.cmp(&b.line))
    });
    for w in fail.windows(2) {
        if w[1].normal_stress_pa == w[0].normal_stress_pa {
            continue;
        }
        if w[1].shear_stress_pa <= w[0].shear_stress_pa {
            return Err(row_error(
                w[1].line,
                format!(
                    "consolidation {id}: shear stress does not rise with normal stress (non-monotone yield locus)"
                ),
            ));
        }
    }
    Ok(Checked {
        sigma_p,
        tau_p,
        preshear_line: pre[0].line,
        failure_points: fail.len(),
    })
}

/// Analyses one consolidation's points.
pub fn analyse_consolidation(id: &str, points: &[ShearPoint]) -> Result<Consolidation> {
    let first_line = points.first().map_or(0, |p| p.line);
    let checked = check_consolidation(id, points)?;
    let (sigma_p, tau_p, failure_points) = (checked.sigma_p, checked.tau_p, checked.failure_points);
    let pre_line = checked.preshear_line;
    // Fit in input order so residuals follow the file.
    let mut ordered: Vec<&ShearPoint> = points.iter().filter(|p| !p.preshear).collect();
    ordered.sort_by_key(|p| p.line);
    let x: Vec<f64> = ordered.iter().map(|p| p.normal_stress_pa).collect();
    let y: Vec<f64> = ordered.iter().map(|p| p.shear_stress_pa).collect();
    let line = fit_line(&x, &y).ok_or_else(|| {
        row_error(
            first_line,
            format!("consolidation {id}: all failure points at one normal stress"),
        )
    })?;
    if !(line.slope > 0.0) {
        return Err(row_error(
            first_line,
            format!("consolidation {id}: the yield locus has no positive slope"),
        ));
    }
    let (c, m) = (line.intercept, line.slope);
    let phi = m.atan();
    let fc = unconfined_yield_strength_pa(c, phi);
    let (s, r) = preshear_circle(c, m, sigma_p, tau_p).ok_or_else(|| {
        row_error(pre_line, format!("consolidation {id}: no Mohr circle through the preshear point is tangent to the yield locus"))
    })?;
    let sigma1 = s + r;
    let sigma2 = s - r;
    let phi_e = (r / s).asin();
    let ffc = jenike::flow_factor(sigma1, fc);
    // Delta method for f_c(c, m): ∂f/∂c = f/c·... computed numerically-exactly.
    let dfdc = 2.0 * phi.cos() / (1.0 - phi.sin());
    // f = 2c·g(φ), g = cosφ/(1 − sinφ), dg/dφ = 1/(1 − sinφ); dφ/dm = 1/(1 + m²).
    let dfdm = 2.0 * c / (1.0 - phi.sin()) / (1.0 + m * m);
    let var = dfdc * dfdc * line.intercept_se.powi(2)
        + dfdm * dfdm * line.slope_se.powi(2)
        + 2.0 * dfdc * dfdm * line.covariance;
    let fc_se = var.max(0.0).sqrt();
    let t = if line.dof > 0 {
        student_t_quantile(0.975, line.dof as f64)?
    } else {
        f64::INFINITY
    };
    let half = if fc_se > 0.0 { t * fc_se } else { 0.0 };
    Ok(Consolidation {
        id: id.to_owned(),
        yield_locus_angle_deg: phi.to_degrees(),
        cohesion_pa: c,
        tensile_strength_pa: c / m,
        fc_pa: fc,
        sigma1_pa: sigma1,
        sigma2_pa: sigma2,
        effective_angle_deg: phi_e.to_degrees(),
        ffc,
        flowability: format!("{} ({})", jenike::flowability(ffc), jenike::SCHEME),
        r_squared: line.r_squared,
        residuals_pa: line.residuals.clone(),
        cohesion_se_pa: line.intercept_se,
        yield_locus_angle_se_deg: (line.slope_se / (1.0 + m * m)).to_degrees(),
        fc_se_pa: fc_se,
        fc_ci_pa: [fc - half, fc + half],
        preshear_pa: [sigma_p, tau_p],
        failure_points,
    })
}

/// Analyses every consolidation (in order of first appearance) and the flow function.
pub fn analyse(points: &[(String, ShearPoint)]) -> Result<ShearTest> {
    let mut ids: Vec<&str> = Vec::new();
    for (id, _) in points {
        if !ids.contains(&id.as_str()) {
            ids.push(id);
        }
    }
    if ids.is_empty() {
        return Err(PercError::Unsupported {
            model: "shear-test",
            reason: "no data rows".into(),
        });
    }
    let mut consolidations = Vec::with_capacity(ids.len());
    for id in ids {
        let mine: Vec<ShearPoint> = points
            .iter()
            .filter(|(i, _)| i == id)
            .map(|(_, p)| *p)
            .collect();
        consolidations.push(analyse_consolidation(id, &mine)?);
    }
    let flow_function = if consolidations.len() >= 2 {
        let x: Vec<f64> = consolidations.iter().map(|c| c.sigma1_pa).collect();
        let y: Vec<f64> = consolidations.iter().map(|c| c.fc_pa).collect();
        fit_line(&x, &y).map(|l| FlowFunction {
            slope: l.slope,
            intercept_pa: l.intercept,
            slope_se: l.slope_se,
            intercept_se_pa: l.intercept_se,
            r_squared: l.r_squared,
        })
    } else {
        None
    };
    Ok(ShearTest {
        consolidations,
        flow_function,
        scheme: jenike::SCHEME,
    })
}
