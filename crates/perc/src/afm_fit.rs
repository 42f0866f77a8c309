//! Fitting a capillary model to a retracting AFM force curve: bridge volume (and, optionally,
//! surface tension) with confidence intervals — what the seed did by hand.

use crate::error::{PercError, Result};
use crate::stats::{lstsq, student_t_quantile};
use cohesion_forces::capillary::model::CapillaryModelKind;
use cohesion_forces::{Bridge, CapillaryModel, ContactAngle, Geometry};

/// A fitted bridge.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct AfmFit {
    /// Model used.
    pub model: &'static str,
    /// Bridge volume (m³).
    pub volume_m3: f64,
    /// 95 % interval of the volume (m³), from the interval of ln V.
    pub volume_ci_m3: [f64; 2],
    /// Surface tension (N/m): fitted, or the given value.
    pub surface_tension_n_m: f64,
    /// 95 % interval of the surface tension (N/m); equal ends when it was given.
    pub surface_tension_ci_n_m: [f64; 2],
    /// Whether γ was fitted.
    pub surface_tension_fitted: bool,
    /// Root-mean-square residual (N).
    pub rms_residual_n: f64,
    /// Points used.
    pub points: usize,
}

/// Fits V (and γ unless `surface_tension` is given) to (separation, force) points.
///
/// # Formula
/// Every capillary force is proportional to γ: F = γ f(H; V). For each V the best γ is
/// Σ F_i f_i / Σ f_i² (or the given one); ln V minimises Σ (F_i − γ f(H_i; V))² (golden section
/// over 1e-30…1e-9 m³, then refined). Intervals: covariance s²(JᵀJ)⁻¹ of (ln V, γ) with
/// s² = SSR/(n − p) and the Student-t quantile at n − p degrees of freedom; J's rank is read
/// off its column-pivoted QR ([`crate::stats::lstsq`]).
///
/// # References
/// Seed ch. 3 (AFM capillary forces, volume from the force curve); N. R. Draper, H. Smith,
/// *Applied Regression Analysis*, ch. 24 (nonlinear least squares).
pub fn fit_afm_curve(
    geometry: Geometry,
    contact_angle: ContactAngle,
    model: CapillaryModelKind,
    surface_tension: Option<f64>,
    points: &[(f64, f64)],
) -> Result<AfmFit> {
    let p = if surface_tension.is_some() { 1 } else { 2 };
    if points.len() <= p {
        return Err(PercError::Unsupported {
            model: "fit afm",
            reason: format!("needs more than {p} points, got {}", points.len()),
        });
    }
    check_points(points)?;
    let fit = Curves {
        geometry,
        contact_angle,
        model,
        surface_tension,
        points,
    };
    let ln_v = minimise_ln_volume(&|ln_v| fit.ssr(ln_v))?;
    let f = fit.unit_curve(ln_v).ok_or(PercError::Unsupported {
        model: "fit afm",
        reason: "model failed at the optimum".into(),
    })?;
    let gamma = fit.best_gamma(&f);
    let ssr_min = fit.residual_sum(&f, gamma);
    let dof = (points.len() - p) as f64;
    let dv = fit.d_ln_v(ln_v, gamma);
    let t = student_t_quantile(0.975, dof)?;
    let (var_lnv, var_g) = variances(Optimum {
        ln_v,
        gamma,
        unit_curve: &f,
        d_ln_v: &dv,
        points,
        parameters: p,
        t,
    })?;
    let (sd_v, sd_g) = (var_lnv.max(0.0).sqrt(), var_g.max(0.0).sqrt());
    Ok(AfmFit {
        model: model.name(),
        volume_m3: ln_v.exp(),
        volume_ci_m3: [(ln_v - t * sd_v).exp(), (ln_v + t * sd_v).exp()],
        surface_tension_n_m: gamma,
        surface_tension_ci_n_m: [gamma - t * sd_g, gamma + t * sd_g],
        surface_tension_fitted: surface_tension.is_none(),
        rms_residual_n: (ssr_min / points.len() as f64).sqrt(),
        points: points.len(),
    })
}

/// The model curves of one fit: the bridge's solids and liquid, the model, γ if it is given,
/// and the measured (separation (m), force (N)) points.
struct Curves<'a> {
    geometry: Geometry,
    contact_angle: ContactAngle,
    model: CapillaryModelKind,
    surface_tension: Option<f64>,
    points: &'a [(f64, f64)],
}

impl Curves<'_> {
    /// The unit-γ model force at each point for volume e^(ln V); `None` if the model fails.
    fn unit_curve(&self, ln_v: f64) -> Option<Vec<f64>> {
        let b = Bridge::new(self.geometry, ln_v.exp(), self.contact_angle, 1.0).ok()?;
        self.points
            .iter()
            .map(|&(h, _)| self.model.force(&b, h).ok().map(|c| c.force_n))
            .collect()
    }

    /// γ: the given one, or the least-squares scale Σ f·F / Σ f² of the unit curve f.
    fn best_gamma(&self, f: &[f64]) -> f64 {
        self.surface_tension.unwrap_or_else(|| {
            let num: f64 = f.iter().zip(self.points).map(|(a, p)| a * p.1).sum();
            let den: f64 = f.iter().map(|a| a * a).sum();
            if den > 0.0 { num / den } else { f64::NAN }
        })
    }

    /// Σ (F − γ f)² over the points.
    fn residual_sum(&self, f: &[f64], gamma: f64) -> f64 {
        f.iter()
            .zip(self.points)
            .map(|(a, p)| (p.1 - gamma * a).powi(2))
            .sum()
    }

    /// The residual sum at ln V with its best γ; +∞ where the model fails or γ ≤ 0.
    fn ssr(&self, ln_v: f64) -> f64 {
        match self.unit_curve(ln_v) {
            Some(f) => {
                let g = self.best_gamma(&f);
                if !(g.is_finite() && g > 0.0) {
                    return f64::INFINITY;
                }
                self.residual_sum(&f, g)
            }
            None => f64::INFINITY,
        }
    }

    /// ∂(γ f)/∂ln V at each point by central differences (step 1e-4); zeros where the model
    /// fails on either side.
    fn d_ln_v(&self, ln_v: f64, gamma: f64) -> Vec<f64> {
        let h = 1e-4;
        match (self.unit_curve(ln_v + h), self.unit_curve(ln_v - h)) {
            (Some(fp), Some(fm)) => fp
                .iter()
                .zip(&fm)
                .map(|(a, b)| gamma * (a - b) / (2.0 * h))
                .collect(),
            _ => vec![0.0; self.points.len()],
        }
    }
}

/// The fit at its optimum: what its covariance needs.
struct Optimum<'a> {
    ln_v: f64,
    gamma: f64,
    /// The unit-γ model force at each point.
    unit_curve: &'a [f64],
    /// γ ∂f/∂ln V at each point.
    d_ln_v: &'a [f64],
    points: &'a [(f64, f64)],
    /// 1 (V) or 2 (V and γ).
    parameters: usize,
    /// t_{0.975, n − p}.
    t: f64,
}

/// Var(ln V) and Var(γ) (0 when γ was given), or the error of a curve that does not determine
/// the bridge.
fn variances(o: Optimum<'_>) -> Result<(f64, f64)> {
    let (f, dv, points, p, t) = (o.unit_curve, o.d_ln_v, o.points, o.parameters, o.t);
    let gamma = o.gamma;
    let dof = (points.len() - p) as f64;
    let ssr_min: f64 = f
        .iter()
        .zip(points)
        .map(|(m, q)| (q.1 - gamma * m).powi(2))
        .sum();
    let s2 = ssr_min / dof;
    let degenerate = || PercError::Unsupported {
        model: "fit afm",
        reason: format!(
            "the curve does not determine the bridge: near the best fit (V = {:.3e} m3, \
             gamma = {:.3e} N/m) the model's force hardly changes with the volume, so its \
             confidence interval is unbounded; check the units and that the curve shows the \
             bridge's decay with separation",
            o.ln_v.exp(),
            o.gamma
        ),
    };
    // The linearised problem J δ = r at the optimum: its least-squares covariance
    // s²(JᵀJ)⁻¹ (s² = SSR/(n − p), the step δ ≈ 0) is that of (ln V, γ); a Jacobian of rank
    // below p (volume and surface tension not separately identifiable) is found from R.
    let residuals: Vec<f64> = f.iter().zip(points).map(|(m, p)| p.1 - gamma * m).collect();
    let jacobian: Vec<[f64; 2]> = dv.iter().zip(f).map(|(a, b)| [*a, *b]).collect();
    let rows: Vec<&[f64]> = jacobian.iter().map(|r| &r[..p]).collect();
    let linear = lstsq(&rows, &residuals, None).map_err(|_| degenerate())?;
    let s2_linear = linear.residual_sum_of_squares / dof;
    // The covariance with the nonlinear fit's own s² (the linear step leaves SSR unchanged to
    // first order; rescaled so the interval is that of the fitted curve exactly).
    let scale = if s2_linear > 0.0 { s2 / s2_linear } else { 1.0 };
    let var_lnv = scale * linear.covariance[0][0];
    let var_g = if p == 2 {
        scale * linear.covariance[1][1]
    } else {
        0.0
    };
    if !(var_lnv.is_finite() && var_g.is_finite() && o.ln_v + t * var_lnv.max(0.0).sqrt() < 700.0) {
        return Err(degenerate());
    }
    Ok((var_lnv, var_g))
}

/// Separations ≥ 0 and finite forces.
fn check_points(points: &[(f64, f64)]) -> Result<()> {
    for (i, &(h, f)) in points.iter().enumerate() {
        if !(h.is_finite() && h >= 0.0 && f.is_finite()) {
            return Err(PercError::Scene {
                location: format!("point {}: ", i + 1),
                message: "separation_m must be >= 0 and force_n finite".into(),
            });
        }
    }
    Ok(())
}

/// The ln V that minimises `ssr` over 1e-30 … 1e-9 m³: a coarse scan of 61 points, then golden
/// section around the best of them to 1e-10 in ln V.
fn minimise_ln_volume(ssr: &dyn Fn(f64) -> f64) -> Result<f64> {
    // Coarse scan then golden section around the best point.
    let (lo, hi) = (1e-30f64.ln(), 1e-9f64.ln());
    let n = 60;
    let mut best = (f64::INFINITY, lo);
    for k in 0..=n {
        let x = lo + (hi - lo) * k as f64 / n as f64;
        let s = ssr(x);
        if s < best.0 {
            best = (s, x);
        }
    }
    if !best.0.is_finite() {
        return Err(PercError::Unsupported {
            model: "fit afm",
            reason: "the model gives no bridge for any volume at these separations".into(),
        });
    }
    let step = (hi - lo) / n as f64;
    let (mut a, mut b) = (best.1 - step, best.1 + step);
    let g = 0.5 * (5f64.sqrt() - 1.0);
    let (mut x1, mut x2) = (b - g * (b - a), a + g * (b - a));
    let (mut f1, mut f2) = (ssr(x1), ssr(x2));
    for _ in 0..100 {
        if f1 < f2 {
            b = x2;
            x2 = x1;
            f2 = f1;
            x1 = b - g * (b - a);
            f1 = ssr(x1);
        } else {
            a = x1;
            x1 = x2;
            f1 = f2;
            x2 = a + g * (b - a);
            f2 = ssr(x2);
        }
        if b - a < 1e-10 {
            break;
        }
    }
    Ok(0.5 * (a + b))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic normal(0, 1) numbers (xorshift + Box–Muller).
    struct Normal(u64);
    impl Normal {
        fn uniform(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            ((self.0 >> 11) as f64 + 0.5) / (1u64 << 53) as f64
        }
        fn next(&mut self) -> f64 {
            let (u, v) = (self.uniform(), self.uniform());
            (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
        }
    }

    #[test]
    fn recovers_volume_and_surface_tension_with_intervals_that_cover_the_truth() {
        let g = Geometry::sphere_plane(10e-6).unwrap();
        let t = ContactAngle::from_degrees(10.0).unwrap();
        let m = CapillaryModelKind::Rabinovich;
        let truth = Bridge::new(g, 2e-19, t, 0.03).unwrap();
        let s_c = m.rupture_distance_m(&truth).unwrap();
        let clean: Vec<(f64, f64)> = (0..30)
            .map(|i| {
                let h = s_c * i as f64 / 32.0;
                (h, m.force(&truth, h).unwrap().force_n)
            })
            .collect();
        // Noise-free: exact recovery.
        let fit = fit_afm_curve(g, t, m, None, &clean).unwrap();
        assert!((fit.volume_m3 / 2e-19 - 1.0).abs() < 1e-6, "{fit:?}");
        assert!(
            (fit.surface_tension_n_m / 0.03 - 1.0).abs() < 1e-6,
            "{fit:?}"
        );
        // Noisy (iid, 2 % of the contact force): intervals cover at about their stated rate.
        let mut rng = Normal(0x2545_F491_4F6C_DD1D);
        let scale = 0.02 * clean[0].1;
        let trials = 200;
        let (mut cover_v, mut cover_g) = (0, 0);
        for _ in 0..trials {
            let noisy: Vec<(f64, f64)> = clean
                .iter()
                .map(|&(h, f)| (h, f + scale * rng.next()))
                .collect();
            let fit = fit_afm_curve(g, t, m, None, &noisy).unwrap();
            cover_v += usize::from(fit.volume_ci_m3[0] <= 2e-19 && 2e-19 <= fit.volume_ci_m3[1]);
            cover_g += usize::from(
                fit.surface_tension_ci_n_m[0] <= 0.03 && 0.03 <= fit.surface_tension_ci_n_m[1],
            );
        }
        let (rv, rg) = (
            cover_v as f64 / trials as f64,
            cover_g as f64 / trials as f64,
        );
        assert!(
            (0.88..=0.99).contains(&rv) && (0.88..=0.99).contains(&rg),
            "coverage V {rv}, gamma {rg}"
        );
        let fixed = fit_afm_curve(g, t, m, Some(0.03), &clean).unwrap();
        assert!((fixed.volume_m3 / 2e-19 - 1.0).abs() < 1e-6);
    }
}
