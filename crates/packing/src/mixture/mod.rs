//! Partial coordination numbers Z_ij and contact fractions f_ij of multicomponent mixtures,
//! predicted without simulating.
//!
//! Every model here is random mixing with a symmetric pair weight w_ij (one file per model):
//! Z_ij = Z̄ n_j w_ij / Σ_kl n_k n_l w_kl ([`random_mixing`]). This form honours the pair
//! symmetry n_i Z_ij = n_j Z_ji (contacts counted from either side) and the mean Σ n_i Z_i = Z̄
//! by construction, and splitting a class into identical classes changes no statistic of the
//! union. Contact fractions over unordered class pairs sum to 1.
//!
//! Which model is closest to simulated jammed packings is measured in
//! docs/mixture_vs_simulation.md; [`MixtureModel::default`] is that one.

pub mod measured_error;
pub mod number;
pub mod rattlers;
pub mod report;
pub mod shell_area;
pub mod surface_area;

use crate::PackingError;
use crate::psd::SizeDistribution;

/// The analytic mixture models.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MixtureModel {
    /// Contact-shell random mixing, w_ij = (d_i + d_j)² ([`shell_area`]).
    ShellArea,
    /// Surface-area random mixing, w_ij = d_i² d_j² ([`surface_area`]).
    SurfaceArea,
    /// Number random mixing, w_ij = 1 ([`number`]; a size-blind baseline).
    Number,
    /// Contact-shell mixing of the load-bearing spheres (the backbone), with more unlike-size
    /// contacts and each class's rattlers found from its coordination and the filling of the
    /// coarser classes' voids ([`rattlers`]; fitted to our jammed packings, the closest to them
    /// on held-out mixtures, hence the default).
    #[default]
    ShellAreaRattlers,
}

impl MixtureModel {
    /// Every model, in the order the command line lists them.
    pub const ALL: [Self; 4] = [
        Self::ShellArea,
        Self::SurfaceArea,
        Self::Number,
        Self::ShellAreaRattlers,
    ];

    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Self::ShellArea => "shell-area",
            Self::SurfaceArea => "surface-area",
            Self::Number => "number",
            Self::ShellAreaRattlers => "shell-area-rattlers",
        }
    }

    /// Looks a model up by name.
    pub fn from_name(name: &str) -> Result<Self, PackingError> {
        Self::ALL
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| PackingError::Invalid {
                parameter: "model",
                reason: format!(
                    "unknown mixture model '{name}'; expected one of {}",
                    Self::ALL.map(Self::name).join(", ")
                ),
            })
    }

    /// The model's pair weight w_ij for diameters d_i, d_j (any common unit).
    pub fn pair_weight(self, diameter_i: f64, diameter_j: f64) -> f64 {
        match self {
            Self::ShellArea => shell_area::shell_area_weight(diameter_i, diameter_j),
            Self::SurfaceArea => surface_area::surface_area_weight(diameter_i, diameter_j),
            Self::Number => number::number_weight(diameter_i, diameter_j),
            Self::ShellAreaRattlers => rattlers::load_bearing_weight(diameter_i, diameter_j),
        }
    }
}

/// Predicted contact statistics of a mixture.
#[derive(Debug, Clone, PartialEq)]
pub struct MixtureContacts {
    /// Mean coordination of class i, Z_i = Σ_j Z_ij.
    pub class_coordination: Vec<f64>,
    /// Z_ij: mean number of class-j neighbours of a class-i particle.
    pub partial_coordination: Vec<Vec<f64>>,
    /// f_ij over unordered pairs (i ≤ j), summing to 1.
    pub contact_fractions: Vec<((usize, usize), f64)>,
    /// Number-weighted mean coordination Σ n_i Z_i.
    pub mean_coordination: f64,
    /// Fraction of each class that rattles (outside the backbone, the 4-core of the
    /// force-bearing contacts; no load): predicted by
    /// [`MixtureModel::ShellAreaRattlers`]; `None` from the random-mixing models, which do not
    /// say.
    pub rattler_fractions: Option<Vec<f64>>,
}

/// Contact fractions over unordered pairs from Z_ij and number fractions.
///
/// # Formula
/// c_ii = n_i Z_ii/2, c_ij = n_i Z_ij (i < j); f = c/Σc.
pub fn contact_fractions(number_fractions: &[f64], z: &[Vec<f64>]) -> Vec<((usize, usize), f64)> {
    let k = number_fractions.len();
    let mut out = Vec::with_capacity(k * (k + 1) / 2);
    let mut total = 0.0;
    for i in 0..k {
        for j in i..k {
            let c = if i == j {
                0.5 * number_fractions[i] * z[i][i]
            } else {
                0.5 * (number_fractions[i] * z[i][j] + number_fractions[j] * z[j][i])
            };
            total += c;
            out.push(((i, j), c));
        }
    }
    if total > 0.0 {
        for e in &mut out {
            e.1 /= total;
        }
    }
    out
}

/// Partial coordination numbers of random mixing with a symmetric pair weight.
///
/// # Formula
/// Z_ij = Z̄ n_j w_ij / W with W = Σ_kl n_k n_l w_kl, Z_i = Σ_j Z_ij. Then
/// n_i Z_ij = Z̄ n_i n_j w_ij / W is symmetric when w is, Σ_i n_i Z_i = Z̄, one class gives
/// Z_11 = Z̄, and a class split into identical classes (equal w rows) leaves every statistic of
/// the union unchanged.
///
/// # References
/// The common form of the models in this module (see each model's file).
///
/// ```
/// # use cohesion_packing::mixture::random_mixing;
/// let z = random_mixing(&[0.5, 0.5], &[1.0, 2.0], 6.0, |a, b| (a + b) * (a + b)).unwrap();
/// assert!((0.5 * z[0][1] - 0.5 * z[1][0]).abs() < 1e-12);
/// assert!((0.5 * (z[0][0] + z[0][1]) + 0.5 * (z[1][0] + z[1][1]) - 6.0).abs() < 1e-12);
/// ```
pub fn random_mixing(
    number_fractions: &[f64],
    diameters: &[f64],
    mean_coordination: f64,
    weight: impl Fn(f64, f64) -> f64,
) -> Result<Vec<Vec<f64>>, PackingError> {
    let n = number_fractions;
    let k = n.len();
    if k == 0
        || diameters.len() != k
        || diameters.iter().any(|d| !(d.is_finite() && *d > 0.0))
        || n.iter().any(|x| !(x.is_finite() && *x >= 0.0))
    {
        return Err(PackingError::Invalid {
            parameter: "classes",
            reason: "as many diameters (> 0) as number fractions (>= 0), at least one".into(),
        });
    }
    // Diameters relative to the largest, so that powers of µm-sized diameters stay far from
    // underflow; every weight here is homogeneous, so the ratio Z_ij is unchanged.
    let scale = diameters.iter().cloned().fold(0.0, f64::max);
    let d: Vec<f64> = diameters.iter().map(|x| x / scale).collect();
    let w: Vec<Vec<f64>> = (0..k)
        .map(|i| (0..k).map(|j| weight(d[i], d[j])).collect())
        .collect();
    let total: f64 = (0..k)
        .flat_map(|i| (0..k).map(move |j| (i, j)))
        .map(|(i, j)| n[i] * n[j] * w[i][j])
        .sum();
    if !(total > 0.0 && total.is_finite()) {
        return Err(PackingError::Invalid {
            parameter: "classes",
            reason: format!("the pair weights sum to {total} over the mixture (must be > 0)"),
        });
    }
    Ok((0..k)
        .map(|i| {
            (0..k)
                .map(|j| mean_coordination * n[j] * w[i][j] / total)
                .collect()
        })
        .collect())
}

/// Predicts Z_ij and f_ij for a size distribution at mean coordination Z̄.
///
/// # Formula
/// [`random_mixing`] with the model's pair weight: shell area w_ij = (d_i + d_j)²
/// ([`shell_area`]), surface area w_ij = d_i² d_j² ([`surface_area`]), number w_ij = 1
/// ([`number`]); contact fractions by [`contact_fractions`]. Validity: random (unsegregated)
/// mixtures of spheres; none of these models limits how many coarse neighbours fit around a
/// fine sphere, so they are estimates for size ratios beyond ~3 (errors against simulated
/// packings in docs/mixture_vs_simulation.md).
///
/// # References
/// Physics.md §3.2; N. Ouchiyama, T. Tanaka, Ind. Eng. Chem. Fundam. 19 (1980) 338 (contact
/// shell). Their porosity and screening corrections, and K. Suzuki, T. Oshima's solid-angle
/// model (Powder Technol. 35 (1983) 159), are not implemented.
///
/// ```
/// # use cohesion_packing::{psd::SizeDistribution, mixture::*};
/// let d = SizeDistribution::bimodal(45e-6, 130e-6, 0.6).unwrap();
/// let m = predict_mixture_contacts(&d, MixtureModel::ShellArea, 6.0).unwrap();
/// let n = d.number_fractions();
/// assert!((n[0] * m.partial_coordination[0][1] - n[1] * m.partial_coordination[1][0]).abs() < 1e-12);
/// assert!((m.contact_fractions.iter().map(|c| c.1).sum::<f64>() - 1.0).abs() < 1e-12);
/// assert!((m.mean_coordination - 6.0).abs() < 1e-12);
/// ```
pub fn predict_mixture_contacts(
    distribution: &SizeDistribution,
    model: MixtureModel,
    mean_coordination: f64,
) -> Result<MixtureContacts, PackingError> {
    if !(mean_coordination.is_finite() && mean_coordination > 0.0) {
        return Err(PackingError::OutOfRange {
            parameter: "coordination",
            value: mean_coordination,
            valid: "> 0 and finite",
        });
    }
    if model == MixtureModel::ShellAreaRattlers {
        return rattlers::load_bearing_contacts(distribution, mean_coordination);
    }
    let n = distribution.number_fractions();
    let z = random_mixing(n, distribution.diameters_m(), mean_coordination, |a, b| {
        model.pair_weight(a, b)
    })?;
    let zi: Vec<f64> = z.iter().map(|row| row.iter().sum()).collect();
    let mean = n.iter().zip(&zi).map(|(a, b)| a * b).sum();
    Ok(MixtureContacts {
        contact_fractions: contact_fractions(n, &z),
        class_coordination: zi,
        rattler_fractions: None,
        partial_coordination: z,
        mean_coordination: mean,
    })
}
