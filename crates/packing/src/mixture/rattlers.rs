//! Contact-shell mixing of the load-bearing spheres: shell-area random mixing with more contacts
//! between unlike sizes than random placement gives, among the spheres that are not rattlers,
//! the rattler fraction of each class found self-consistently from its coordination.
//!
//! A sphere with fewer than 2 contacts (a rattler) carries no load; in a jammed packing these
//! are mostly fines in the voids of a coarse skeleton. Their fraction r_i follows from the class's
//! own coordination, which in turn depends on how many of its spheres rattle.

use super::{MixtureContacts, contact_fractions};
use crate::PackingError;
use crate::psd::SizeDistribution;

/// Cross-contact enhancement: w_ij = (d_i + d_j)² (1 + c (ρ_ij − 1)) for i ≠ j, ρ_ij the larger
/// diameter over the smaller.
///
/// This and the two rattler constants are fitted (least squares of the load-bearing contact
/// fractions, Nelder–Mead) to our jammed packings of binary mixtures of size ratio 1.5 and 3 at
/// 10–90 wt% fines and of one three-class mixture; the ratios 2 and 5 and two other three-class
/// mixtures are held out (docs/mixture_vs_simulation.md gives both errors).
pub const CROSS_CONTACT: f64 = 0.105;
/// Steepness a (per contact) of the rattler fraction r = 1/(1 + exp(a (Z_i − Z_half))).
pub const RATTLER_STEEPNESS: f64 = 0.886;
/// The class coordination Z_half at which half of a class rattles.
pub const RATTLER_HALF_COORDINATION: f64 = 2.106;

/// Whether a mixture, (diameter, mass fraction) finest first, is one of those the three
/// constants were fitted to: a binary mixture of size ratio 1.5 or 3, or the three-class mixture
/// of equal masses. Every other simulated mixture is held out (`cohesion mixture --accuracy`
/// marks the fitted rows).
pub fn in_fitted_set(classes: &[(f64, f64)]) -> bool {
    match classes {
        [(fine, _), (coarse, _)] => {
            let ratio = coarse / fine;
            (ratio - 1.5).abs() < 1e-9 || (ratio - 3.0).abs() < 1e-9
        }
        [a, b, c] => [a.1, b.1, c.1].iter().all(|x| (x - 1.0 / 3.0).abs() < 1e-9),
        _ => false,
    }
}

/// The pair weight of the load-bearing spheres.
///
/// # Formula
/// w_ij = (d_i + d_j)² (1 + c (ρ_ij − 1)), ρ_ij = max(d_i, d_j)/min(d_i, d_j), c =
/// [`CROSS_CONTACT`]; equal sizes keep the contact-shell weight.
///
/// ```
/// # use cohesion_packing::mixture::rattlers::load_bearing_weight;
/// assert_eq!(load_bearing_weight(1.0, 1.0), 4.0);
/// assert!(load_bearing_weight(1.0, 3.0) > 16.0);
/// ```
pub fn load_bearing_weight(diameter_i: f64, diameter_j: f64) -> f64 {
    let (lo, hi) = if diameter_i <= diameter_j {
        (diameter_i, diameter_j)
    } else {
        (diameter_j, diameter_i)
    };
    let s = lo + hi;
    s * s * (1.0 + CROSS_CONTACT * (hi / lo - 1.0))
}

/// Z_ij, Z_i and the rattler fraction of each class of a mixture at mean coordination Z̄
/// (`rattler_fractions` of the result).
///
/// # Formula
/// With n′_i = n_i (1 − r_i) the load-bearing number fractions and S = Σ n′_k n′_l w_kl,
/// Z_ij = Z̄ (1 − r_i) n′_j w_ij / S (averaged over every class-i sphere, rattlers with none),
/// Z_i = Σ_j Z_ij, r_i = 1/(1 + exp(a (Z_i − Z_half))), iterated (half steps) from r = 0 to a
/// fixed point. Σ n_i Z_i = Z̄ and n_i Z_ij = n_j Z_ji hold at every step.
///
/// # Errors
/// [`PackingError::Invalid`] when the iteration does not settle within 2 000 steps.
///
/// # References
/// The contact shell of N. Ouchiyama, T. Tanaka, Ind. Eng. Chem. Fundam. 19 (1980) 338; the
/// cross-contact factor, the rattler law and their constants are fitted here to frictionless
/// jammed packings of `cohesion pack` (docs/packing.md, docs/mixture_vs_simulation.md).
///
/// ```
/// # use cohesion_packing::{psd::SizeDistribution, mixture::rattlers::load_bearing_contacts};
/// let d = SizeDistribution::bimodal(20e-6, 100e-6, 0.5).unwrap();
/// let m = load_bearing_contacts(&d, 6.0).unwrap();
/// let r = m.rattler_fractions.unwrap();
/// assert!(r[0] > r[1] && r[0] < 0.1);
/// ```
pub fn load_bearing_contacts(
    distribution: &SizeDistribution,
    mean_coordination: f64,
) -> Result<MixtureContacts, PackingError> {
    let n = distribution.number_fractions();
    let scale = distribution
        .diameters_m()
        .iter()
        .cloned()
        .fold(0.0, f64::max);
    let d: Vec<f64> = distribution
        .diameters_m()
        .iter()
        .map(|x| x / scale)
        .collect();
    let k = n.len();
    let w: Vec<Vec<f64>> = (0..k)
        .map(|i| (0..k).map(|j| load_bearing_weight(d[i], d[j])).collect())
        .collect();
    let mut r = vec![0.0; k];
    let mut z = vec![vec![0.0; k]; k];
    for _ in 0..2000 {
        let nl: Vec<f64> = n.iter().zip(&r).map(|(a, b)| a * (1.0 - b)).collect();
        let total: f64 = (0..k)
            .flat_map(|i| (0..k).map(move |j| (i, j)))
            .map(|(i, j)| nl[i] * nl[j] * w[i][j])
            .sum();
        for i in 0..k {
            for j in 0..k {
                z[i][j] = mean_coordination * (1.0 - r[i]) * nl[j] * w[i][j] / total;
            }
        }
        let mut change: f64 = 0.0;
        for i in 0..k {
            let zi: f64 = z[i].iter().sum();
            let target = 1.0 / (1.0 + (RATTLER_STEEPNESS * (zi - RATTLER_HALF_COORDINATION)).exp());
            let next = 0.5 * (r[i] + target);
            change = change.max((next - r[i]).abs());
            r[i] = next;
        }
        if change < 1e-13 {
            let zi: Vec<f64> = z.iter().map(|row| row.iter().sum()).collect();
            let mean = n.iter().zip(&zi).map(|(a, b)| a * b).sum();
            return Ok(MixtureContacts {
                contact_fractions: contact_fractions(n, &z),
                class_coordination: zi,
                partial_coordination: z,
                mean_coordination: mean,
                rattler_fractions: Some(r),
            });
        }
    }
    Err(PackingError::Invalid {
        parameter: "classes",
        reason: "the rattler fractions did not settle".into(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_size_is_a_jammed_monosize_packing() {
        let d = SizeDistribution::from_number_fractions(&[(1e-4, 1.0)]).unwrap();
        let m = load_bearing_contacts(&d, 6.0).unwrap();
        let r = m.rattler_fractions.as_deref().unwrap();
        assert!((m.mean_coordination - 6.0).abs() < 1e-12);
        // Z_11 = Z̄: r = 1/(1 + e^{0.886 (6 − 2.106)}) ≈ 0.03.
        assert!(
            (r[0] - 1.0 / (1.0 + (RATTLER_STEEPNESS * (6.0 - RATTLER_HALF_COORDINATION)).exp()))
                .abs()
                < 1e-9
        );
    }

    #[test]
    fn pair_symmetry_and_the_mean_hold_and_fines_rattle_where_few() {
        for (ratio, fines) in [(2.0, 0.1), (5.0, 0.1), (5.0, 0.5), (1.5, 0.9)] {
            let d = SizeDistribution::bimodal(1e-4 / ratio, 1e-4, fines).unwrap();
            let m = load_bearing_contacts(&d, 6.0).unwrap();
            let r = m.rattler_fractions.as_deref().unwrap();
            let n = d.number_fractions();
            let z = &m.partial_coordination;
            assert!((n[0] * z[0][1] - n[1] * z[1][0]).abs() < 1e-12);
            assert!((m.mean_coordination - 6.0).abs() < 1e-9);
            assert!(r[0] >= r[1], "{ratio} {fines}: {r:?}");
        }
    }
}
