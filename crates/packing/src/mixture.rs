//! Partial coordination numbers Z_ij and contact fractions f_ij of multicomponent mixtures,
//! predicted without simulating.
//!
//! Every model returns Z_ij with the pair symmetry n_i Z_ij = n_j Z_ji (contacts counted from
//! either side) and contact fractions over unordered class pairs that sum to 1.

use crate::PackingError;
use crate::psd::SizeDistribution;

/// The analytic mixture models.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MixtureModel {
    /// Contacts in proportion to surface area: Z_i ∝ d_i², partners chosen by surface fraction.
    SurfaceArea,
    /// Every particle has the mean coordination; partners chosen by number fraction (baseline).
    Number,
}

impl MixtureModel {
    /// The command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Self::SurfaceArea => "surface-area",
            Self::Number => "number",
        }
    }

    /// Looks a model up by name.
    pub fn from_name(name: &str) -> Result<Self, PackingError> {
        match name {
            "surface-area" => Ok(Self::SurfaceArea),
            "number" => Ok(Self::Number),
            other => Err(PackingError::Invalid {
                parameter: "model",
                reason: format!("unknown mixture model '{other}'; expected surface-area or number"),
            }),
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

/// Predicts Z_ij and f_ij for a size distribution at mean coordination Z̄.
///
/// # Formula
/// Surface area: Z_i = Z̄ d_i²/M₂ (M₂ = Σ n_k d_k², so Σ n_i Z_i = Z̄), Z_ij = Z_i s_j with the
/// surface fraction s_j = n_j d_j²/M₂; then n_i Z_ij = Z̄ n_i d_i² n_j d_j²/M₂² is symmetric.
/// Number: Z_i = Z̄, Z_ij = Z̄ n_j. Both reduce to Z_ij = Z̄ for one class, and splitting a class
/// into identical classes changes no statistic of the union.
/// Validity: random (unsegregated) mixtures; the surface-area model ignores the geometric limit
/// on how many coarse neighbours a fine particle can touch, so it is a first estimate for size
/// ratios beyond ~3.
///
/// # References
/// Physics.md §3.2. The surface-area rule is the zeroth-order random-mixing estimate that
/// geometric models (N. Ouchiyama, T. Tanaka, Ind. Eng. Chem. Fundam. 20 (1981) 66; K. Suzuki,
/// T. Oshima, Powder Technol. 35 (1983) 159) refine; those are not implemented here.
///
/// ```
/// # use cohesion_packing::{psd::SizeDistribution, mixture::*};
/// let d = SizeDistribution::bimodal(45e-6, 130e-6, 0.6).unwrap();
/// let m = predict_mixture_contacts(&d, MixtureModel::SurfaceArea, 6.0).unwrap();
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
    let n = distribution.number_fractions();
    let d = distribution.diameters_m();
    let k = n.len();
    let (zi, partner): (Vec<f64>, Vec<f64>) = match model {
        MixtureModel::SurfaceArea => {
            let m2 = distribution.moment(2);
            (
                d.iter()
                    .map(|di| mean_coordination * di * di / m2)
                    .collect(),
                distribution.surface_fractions(),
            )
        }
        MixtureModel::Number => (vec![mean_coordination; k], n.to_vec()),
    };
    let z: Vec<Vec<f64>> = (0..k)
        .map(|i| (0..k).map(|j| zi[i] * partner[j]).collect())
        .collect();
    let mean = n.iter().zip(&zi).map(|(a, b)| a * b).sum();
    Ok(MixtureContacts {
        contact_fractions: contact_fractions(n, &z),
        class_coordination: zi,
        partial_coordination: z,
        mean_coordination: mean,
    })
}
