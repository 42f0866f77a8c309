//! Several scene parameters fitted at once: n_l with the wet and/or dry friction coefficient,
//! their intervals (delta method) and correlations.

use super::{Point, Weighting, fit_linear, fit_warnings};
use crate::error::{PercError, Result};
use crate::scene::Scene;

/// A scene parameter the calibration can fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitParameter {
    /// `packing.shear_layers` n_l (only n_l·p is identifiable; p is held at the scene's value).
    ShearLayers,
    /// `binder.friction_wet` µ of wet contacts.
    FrictionWet,
    /// `particles.friction_dry` µ of dry (and water-bridged) contacts.
    FrictionDry,
}

impl FitParameter {
    /// Every parameter, in the order of the coefficients.
    pub const ALL: [Self; 3] = [Self::ShearLayers, Self::FrictionWet, Self::FrictionDry];

    /// The name on the command line and in reports.
    pub fn name(self) -> &'static str {
        match self {
            Self::ShearLayers => "shear_layers",
            Self::FrictionWet => "friction_wet",
            Self::FrictionDry => "friction_dry",
        }
    }

    /// The scene key the parameter sets.
    pub fn scene_key(self) -> &'static str {
        match self {
            Self::ShearLayers => "packing.shear_layers",
            Self::FrictionWet => "binder.friction_wet",
            Self::FrictionDry => "particles.friction_dry",
        }
    }

    /// A parameter by name (`shear_layers`, `friction_wet`, `friction_dry`, or the scene key).
    ///
    /// # Errors
    /// An unknown name, listing the valid ones.
    pub fn from_name(name: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|p| p.name() == name || p.scene_key() == name)
            .ok_or_else(|| PercError::Unsupported {
                model: "fit perc",
                reason: format!(
                    "--parameters: '{name}' cannot be fitted; the parameters are shear_layers, friction_wet and friction_dry (f_c is linear in n_l·p and in n_l·p·µ)"
                ),
            })
    }

    pub(super) fn why_undetermined(self) -> &'static str {
        match self {
            Self::ShearLayers => "f_c does not scale with it at these points",
            Self::FrictionWet => {
                "the wet friction term does not change f_c independently of the others here (no binder bridges, the basic perc or rumpf model, or a friction share that is the same fraction of f_c at every point: vary binder content and size)"
            }
            Self::FrictionDry => {
                "the dry friction term does not change f_c independently of the others here (no dry or water-bridged contacts, the basic perc or rumpf model, or the same share of f_c at every point)"
            }
        }
    }
}

/// One fitted parameter with its 95 % interval.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FittedParameter {
    /// `shear_layers`, `friction_wet` or `friction_dry`.
    pub parameter: &'static str,
    /// The fitted value.
    pub value: f64,
    /// Its standard error (delta method).
    pub standard_error: f64,
    /// Lower end of the 95 % interval.
    pub ci_low: f64,
    /// Upper end of the 95 % interval.
    pub ci_high: f64,
}

/// A joint fit of several parameters.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct JointFit {
    /// The parameters, in the order asked.
    pub parameters: Vec<FittedParameter>,
    /// Correlation matrix of the estimates (same order).
    pub correlation: Vec<Vec<f64>>,
    /// Confidence level of the intervals (0.95).
    pub confidence: f64,
    /// The rupture probability p held fixed.
    pub rupture_probability: f64,
    /// Number of points.
    pub points: usize,
    /// Coefficient of determination (on the weighted scale).
    pub r_squared: f64,
    /// Predicted f_c at each point (Pa).
    pub predicted_pa: Vec<f64>,
    /// Relative residuals (measured − predicted)/measured.
    pub relative_residuals: Vec<f64>,
    /// Why the fit should not be trusted as it is (empty when nothing is suspect).
    pub warnings: Vec<String>,
}

/// Fits `parameters` (which must include `shear_layers`) to measured points.
///
/// # Formula
/// f_c,i = Σⱼ Xᵢⱼβⱼ with β = (n_l·p, n_l·p·µ₁, …) (weighted least squares, column-pivoted QR,
/// covariance C = s²(XᵀWX)⁻¹ at m − n degrees of freedom). n_l = β₀/p, µ_k = β_k/β₀; their
/// covariance J C Jᵀ with J the Jacobian of that map (delta method); intervals
/// value ± t_{0.975, m−n}·SE.
///
/// # Errors
/// No `shear_layers` among the parameters, a parameter twice, fewer points than parameters + 1,
/// a parameter these points cannot separate from the others (named), the errors of
/// [`super::fit_shear_layers`].
///
/// # References
/// N. R. Draper, H. Smith, *Applied Regression Analysis* (3rd ed.), ch. 5 (multiple regression);
/// G. W. Oehlert, "A note on the delta method", *Am. Stat.* 46 (1992) 27.
///
/// ```
/// # use cohesion_perc::calibrate::{FitParameter, Weighting, fit_parameters};
/// # use cohesion_perc::{plan::evaluate_terms, scene::Scene};
/// let scene = Scene::default_scene()?;
/// let mut points = Vec::new();
/// for c in [0.002, 0.005, 0.01, 0.02, 0.04] {
///     let mut s = scene.clone();
///     s.set_number("binder.mass_fraction", c)?;
///     s.set_number("packing.shear_layers", 6.0)?;
///     s.set_number("binder.friction_wet", 0.12)?;
///     points.push((vec![("binder.mass_fraction".to_owned(), c)], evaluate_terms(&s)?.total_pa()));
/// }
/// let fit = fit_parameters(&scene, &points, &[FitParameter::ShearLayers, FitParameter::FrictionWet], Weighting::Relative)?;
/// assert!((fit.parameters[0].value - 6.0).abs() < 1e-9 && (fit.parameters[1].value - 0.12).abs() < 1e-9);
/// # Ok::<(), cohesion_perc::PercError>(())
/// ```
pub fn fit_parameters(
    base: &Scene,
    points: &[Point],
    parameters: &[FitParameter],
    weighting: Weighting,
) -> Result<JointFit> {
    check_parameters(parameters)?;
    // Coefficient order: n_l·p first, then the frictions in the order asked.
    let order: Vec<FitParameter> = std::iter::once(FitParameter::ShearLayers)
        .chain(
            parameters
                .iter()
                .copied()
                .filter(|p| *p != FitParameter::ShearLayers),
        )
        .collect();
    let linear = fit_linear(base, points, &order, weighting)?;
    let p = base.packing.rupture_probability;
    let beta = &linear.solution.coefficients;
    let c = &linear.solution.covariance;
    let n = order.len();
    let (theta, cov) = delta_method(beta, c, p);
    let se: Vec<f64> = (0..n).map(|k| cov[k][k].max(0.0).sqrt()).collect();
    let t = linear.t_quantile;
    let fitted: Vec<FittedParameter> = (0..n)
        .map(|k| FittedParameter {
            parameter: order[k].name(),
            value: theta[k],
            standard_error: se[k],
            ci_low: theta[k] - t * se[k],
            ci_high: theta[k] + t * se[k],
        })
        .collect();
    let correlation = (0..n)
        .map(|a| {
            (0..n)
                .map(|b| match se[a] * se[b] {
                    _ if a == b => 1.0,
                    s if s > 0.0 => cov[a][b] / s,
                    _ => 0.0,
                })
                .collect()
        })
        .collect::<Vec<Vec<f64>>>();
    let mut warnings = fit_warnings(
        theta[0],
        fitted[0].ci_low,
        linear.r_squared,
        linear.measured.len(),
    );
    warnings.extend(joint_warnings(&fitted, &correlation));
    // Report in the order asked.
    let position = |name: &str| fitted.iter().position(|f| f.parameter == name).unwrap_or(0);
    let asked: Vec<usize> = parameters.iter().map(|p| position(p.name())).collect();
    Ok(JointFit {
        parameters: asked.iter().map(|&i| fitted[i].clone()).collect(),
        correlation: asked
            .iter()
            .map(|&a| asked.iter().map(|&b| correlation[a][b]).collect())
            .collect(),
        confidence: 0.95,
        rupture_probability: p,
        points: linear.measured.len(),
        r_squared: linear.r_squared,
        predicted_pa: linear.predicted_pa,
        relative_residuals: linear.relative_residuals,
        warnings,
    })
}

/// θ = (β₀/p, β₁/β₀, …) and its covariance J C Jᵀ (J = ∂θ/∂β).
fn delta_method(beta: &[f64], c: &[Vec<f64>], p: f64) -> (Vec<f64>, Vec<Vec<f64>>) {
    let n = beta.len();
    // Jacobian of θ = (β₀/p, β₁/β₀, …) with respect to β.
    let mut jac = vec![vec![0.0; n]; n];
    jac[0][0] = 1.0 / p;
    for k in 1..n {
        jac[k][0] = -beta[k] / (beta[0] * beta[0]);
        jac[k][k] = 1.0 / beta[0];
    }
    let cov: Vec<Vec<f64>> = (0..n)
        .map(|a| {
            (0..n)
                .map(|b| {
                    (0..n)
                        .flat_map(|i| (0..n).map(move |j| (i, j)))
                        .map(|(i, j)| jac[a][i] * c[i][j] * jac[b][j])
                        .sum()
                })
                .collect()
        })
        .collect();
    let theta: Vec<f64> = (0..n)
        .map(|k| {
            if k == 0 {
                beta[0] / p
            } else {
                beta[k] / beta[0]
            }
        })
        .collect();
    (theta, cov)
}

fn check_parameters(parameters: &[FitParameter]) -> Result<()> {
    let bad = |reason: String| PercError::Unsupported {
        model: "fit perc",
        reason,
    };
    if !parameters.contains(&FitParameter::ShearLayers) {
        return Err(bad("--parameters must include shear_layers: every PERC term scales with n_l·p, so a friction coefficient is only identifiable beside it".into()));
    }
    for (i, p) in parameters.iter().enumerate() {
        if parameters[..i].contains(p) {
            return Err(bad(format!("--parameters names {} twice", p.name())));
        }
    }
    Ok(())
}

/// Negative friction coefficients and estimates the data barely separate.
fn joint_warnings(fitted: &[FittedParameter], correlation: &[Vec<f64>]) -> Vec<String> {
    let mut w = Vec::new();
    for f in fitted.iter().skip(1) {
        if f.value < 0.0 {
            w.push(format!(
                "{} = {:.3e} < 0 is unphysical: the data ask for less strength than the non-friction terms give (check the scene's binder, coordination and units)",
                f.parameter, f.value
            ));
        }
    }
    for a in 0..fitted.len() {
        for b in a + 1..fitted.len() {
            if correlation[a][b].abs() > 0.99 {
                w.push(format!(
                    "{} and {} are correlated {:+.3}: the points barely separate them (measure over a wider range of binder contents and sizes)",
                    fitted[a].parameter, fitted[b].parameter, correlation[a][b]
                ));
            }
        }
    }
    w
}
