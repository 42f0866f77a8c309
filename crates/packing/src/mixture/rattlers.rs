//! Contact-shell mixing of the load-bearing spheres: the backbone of a frictionless jammed
//! packing (the 4-core of its force-bearing contacts, [`crate::mechanics::backbone_statistics`]),
//! its class fractions found self-consistently from each class's coordination and from how full
//! the voids of the coarser classes are.
//!
//! A sphere with fewer than 4 force-bearing contacts (a rattler) carries no load; in a jammed
//! mixture these are mostly fines. Two mechanisms decide how many of a class carry load: its
//! coordination among the load-bearing spheres (a fine between coarse spheres joins the
//! skeleton where it bridges their gaps, as at size ratios up to about 3), and the filling of
//! the coarser classes' voids (a fine small enough to sit in a void carries load only where its
//! void is full: at a size ratio of 10 and 10 % fines none does).

use super::{MixtureContacts, contact_fractions};
use crate::PackingError;
use crate::psd::SizeDistribution;

/// Cross-contact enhancement: w_ij = (d_i + d_j)² (1 + c (ρ_ij − 1)) for i ≠ j, ρ_ij the larger
/// diameter over the smaller.
///
/// This and the three other constants are fitted (`python3 tools/fit_backbone_mixing.py`: least
/// squares of the backbone's contact fractions and class fractions, Nelder–Mead) to our jammed
/// packings of binary mixtures of size ratio 1.5 and 3 at 10–90 wt% fines and of one three-class
/// mixture; the ratios 2, 5 and 10 and two other three-class mixtures are held out
/// (docs/mixture_vs_simulation.md gives both errors).
pub const CROSS_CONTACT: f64 = 0.0977;
/// Steepness a (per contact) of the coordination law 1/(1 + exp(−a (Z_i − Z_half))).
pub const BACKBONE_STEEPNESS: f64 = 2.1935;
/// The backbone coordination Z_half of a class at which the coordination law is ½.
pub const BACKBONE_HALF_COORDINATION: f64 = 3.9282;
/// κ: spheres of diameter d that a void cell of a skeleton of (Sauter mean) diameter d_J holds
/// at jamming, over (d_J/d)³.
pub const VOID_CAPACITY: f64 = 0.04603;
/// Z_b: the backbone coordination the two laws are evaluated at, the mean over our frictionless
/// jammed packings (6.04–6.10; isostatic 6). The model predicts the structure of such a packing
/// (which spheres carry load, how their contacts split); the magnitude is the caller's mean
/// coordination.
pub const BACKBONE_COORDINATION: f64 = 6.07;
/// The packing fraction of the skeleton whose voids the finer classes fill (the monosize
/// jammed value, as the packing-fraction models start from).
pub const SKELETON_PACKING_FRACTION: f64 = 0.64;

/// Whether a mixture, (diameter, mass fraction) finest first, is one of those the four
/// constants were fitted to: a binary mixture of size ratio 1.5 or 3 at 10, 25, 40, 50, 60, 75
/// or 90 % fines, or the three-class mixture of equal masses. Every other simulated mixture is
/// held out, the 15 and 20 % fines mixtures added to the grid after the fit included
/// (`cohesion mixture --accuracy` marks the fitted rows).
pub fn in_fitted_set(classes: &[(f64, f64)]) -> bool {
    const FIT_FINES: [f64; 7] = [0.1, 0.25, 0.4, 0.5, 0.6, 0.75, 0.9];
    match classes {
        [(fine, x), (coarse, y)] => {
            let ratio = coarse / fine;
            let fines = x / (x + y);
            ((ratio - 1.5).abs() < 1e-9 || (ratio - 3.0).abs() < 1e-9)
                && FIT_FINES.iter().any(|f| (fines - f).abs() < 1e-9)
        }
        [a, b, c] => [a.1, b.1, c.1].iter().all(|x| (x - 1.0 / 3.0).abs() < 1e-9),
        _ => false,
    }
}

/// The filling law: the probability g_i that a sphere of diameter `diameter` lies in a full
/// void of the classes coarser than it, given every class as (diameter, mass fraction).
///
/// # Formula
/// J = the classes coarser than d_i, x_J their mass fraction, d_J their Sauter mean diameter
/// (x_J / Σ_J x_j/d_j). A void cell of J holds m = κ (d_J/d_i)³ class-i spheres at jamming
/// ([`VOID_CAPACITY`]); the finer classes fill X = (1 − x_J)/((1 − φ₀) x_J) of the voids
/// (φ₀ = [`SKELETON_PACKING_FRACTION`]), so a cell holds Poisson(λ = X m) of them and a sphere
/// lies in a full one with the size-biased probability g = P(Poisson(λ) ≥ m − 1) = P(m − 1, λ),
/// the regularized lower incomplete gamma function. g = 1 where m ≤ 1 (the sphere does not fit
/// a void) and where no class is coarser; g = 0 where the finer classes have no mass.
///
/// # Errors
/// [`PackingError::Invalid`] if the incomplete gamma function refuses its arguments (it cannot
/// for finite positive diameters and fractions).
///
/// # References
/// The filling of a coarse skeleton's voids by fines: R. K. McGeary, J. Am. Ceram. Soc. 44
/// (1961) 513; the Poisson occupancy of voids and κ are this model's, fitted as
/// [`CROSS_CONTACT`] says.
///
/// ```
/// # use cohesion_packing::mixture::rattlers::void_filling;
/// let classes = [(10e-6, 0.1), (100e-6, 0.9)];
/// // Fines of a tenth of the coarse diameter at 10 %: a third of the voids' room, none full.
/// assert!(void_filling(&classes, 10e-6).unwrap() < 1e-6);
/// // The coarse spheres have nothing coarser; fines of 2/3 do not fit a void.
/// assert_eq!(void_filling(&classes, 100e-6).unwrap(), 1.0);
/// assert_eq!(void_filling(&[(66e-6, 0.1), (100e-6, 0.9)], 66e-6).unwrap(), 1.0);
/// ```
pub fn void_filling(classes: &[(f64, f64)], diameter: f64) -> Result<f64, PackingError> {
    let coarser = classes.iter().filter(|c| c.0 > diameter * (1.0 + 1e-9));
    let skeleton: f64 = coarser.clone().map(|c| c.1).sum();
    let total: f64 = classes.iter().map(|c| c.1).sum();
    if skeleton <= 0.0 {
        return Ok(1.0);
    }
    let sauter = skeleton / coarser.map(|c| c.1 / c.0).sum::<f64>();
    let capacity = VOID_CAPACITY * (sauter / diameter).powi(3);
    if capacity <= 1.0 {
        return Ok(1.0);
    }
    let fill = (total - skeleton) / ((1.0 - SKELETON_PACKING_FRACTION) * skeleton);
    if fill <= 0.0 {
        // No finer mass (an empty class of a sweep's end point): no void is full.
        return Ok(0.0);
    }
    statrs::function::gamma::checked_gamma_lr(capacity - 1.0, fill * capacity).map_err(|e| {
        PackingError::Invalid {
            parameter: "classes",
            reason: format!("the void filling of diameter {diameter:e} m: {e}"),
        }
    })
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

/// Z_ij, Z_i and the rattler fraction of each class of a mixture of mean coordination Z̄
/// (`rattler_fractions` of the result), its contacts all among the load-bearing spheres.
///
/// # Formula
/// With b_i the fraction of class i in the backbone, ν_i = n_i b_i / Σ_k n_k b_k and
/// S = Σ_kl ν_k ν_l w_kl ([`load_bearing_weight`]), a backbone class-i sphere has
/// Z_ij^b = Z_b ν_j w_ij / S backbone class-j neighbours, Z_i^b = Σ_j Z_ij^b, and
/// b_i = g_i / (1 + exp(−a (Z_i^b − Z_half))) (g_i the [`void_filling`] law, a =
/// [`BACKBONE_STEEPNESS`], Z_half = [`BACKBONE_HALF_COORDINATION`], Z_b =
/// [`BACKBONE_COORDINATION`]), iterated (half steps) from b = 1 (every sphere in the backbone,
/// as the 4-core is pruned from the whole packing) to a fixed point. Z̄ is read as a monosize
/// packing's mean coordination over all its spheres (what a coordination correlation or a
/// scene gives), whose fraction b₁ = law(Z_b) ≈ 0.99 carries load; so the load-bearing spheres
/// of the mixture carry Z̄/b₁ and the returned Z_ij, per class-i sphere with rattlers at none,
/// are Z_ij = (Z̄/(b₁ Z_b)) b_i Z_ij^b: n_i Z_ij = n_j Z_ji, Σ n_i Z_i = Z̄ Σ n_i b_i / b₁ (below
/// Z̄ where more spheres rattle than in a monosize packing; one class: Z_11 = Z̄). The rattler
/// fractions 1 − b_i and the backbone's contact fractions f_ij do not depend on Z̄.
///
/// The structure is that of frictionless jammed packings, where it is measured
/// (docs/mixture_vs_simulation.md): fitted mixtures within 0.024 in every f_ij; held-out ones
/// within 0.05 except below the filling of the coarse voids (size ratios 3–5 at 10–25 % fines:
/// up to 0.22 at 1:5 and 20 %), where which fines carry load changes fast. A frictional
/// packing's rattlers are not this model's (docs/packing.md).
///
/// # Errors
/// [`PackingError::Invalid`] when the iteration does not settle within 2 000 steps or the void
/// filling cannot be evaluated.
///
/// # References
/// The contact shell of N. Ouchiyama, T. Tanaka, Ind. Eng. Chem. Fundam. 19 (1980) 338; the
/// backbone (rattlers: fewer than d + 1 = 4 contacts, removed recursively) of C. S. O'Hern et
/// al., Phys. Rev. E 68 (2003) 011306; the cross-contact factor, both laws and their constants
/// are fitted here to frictionless jammed packings of `cohesion pack` (docs/packing.md,
/// docs/mixture_vs_simulation.md).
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
    let diameters = distribution.diameters_m();
    let d_max = diameters.iter().cloned().fold(0.0, f64::max);
    let d: Vec<f64> = diameters.iter().map(|x| x / d_max).collect();
    let k = n.len();
    let w: Vec<Vec<f64>> = (0..k)
        .map(|i| (0..k).map(|j| load_bearing_weight(d[i], d[j])).collect())
        .collect();
    let classes: Vec<(f64, f64)> = d
        .iter()
        .copied()
        .zip(distribution.mass_fractions())
        .collect();
    let g = d
        .iter()
        .map(|&di| void_filling(&classes, di))
        .collect::<Result<Vec<f64>, _>>()?;
    let mut b = vec![1.0; k];
    let mut z = vec![vec![0.0; k]; k];
    for _ in 0..2000 {
        backbone_coordinations(n, &b, &w, BACKBONE_COORDINATION, &mut z);
        let mut change: f64 = 0.0;
        for i in 0..k {
            let next = 0.5 * (b[i] + g[i] * coordination_law(z[i].iter().sum()));
            change = change.max((next - b[i]).abs());
            b[i] = next;
        }
        if change < 1e-13 {
            backbone_coordinations(n, &b, &w, BACKBONE_COORDINATION, &mut z);
            // One class settles at b = law(Z_b): Z̄ is a monosize packing's mean over all its
            // spheres, so its load-bearing ones carry Z̄/law(Z_b).
            let scale = mean_coordination
                / (BACKBONE_COORDINATION * coordination_law(BACKBONE_COORDINATION));
            for (row, bi) in z.iter_mut().zip(&b) {
                row.iter_mut().for_each(|v| *v *= scale * bi);
            }
            let zi: Vec<f64> = z.iter().map(|row| row.iter().sum()).collect();
            let mean = n.iter().zip(&zi).map(|(a, b)| a * b).sum();
            return Ok(MixtureContacts {
                contact_fractions: contact_fractions(n, &z),
                class_coordination: zi,
                partial_coordination: z,
                mean_coordination: mean,
                rattler_fractions: Some(b.iter().map(|bi| 1.0 - bi).collect()),
            });
        }
    }
    Err(PackingError::Invalid {
        parameter: "classes",
        reason: "the backbone fractions did not settle".into(),
    })
}

/// 1/(1 + exp(−a (Z − Z_half))): the coordination law of the backbone fractions.
fn coordination_law(z: f64) -> f64 {
    1.0 / (1.0 + (-BACKBONE_STEEPNESS * (z - BACKBONE_HALF_COORDINATION)).exp())
}

/// Z_ij^b = Z_b ν_j w_ij / S of a backbone class-i sphere, into `z`.
fn backbone_coordinations(n: &[f64], b: &[f64], w: &[Vec<f64>], zb: f64, z: &mut [Vec<f64>]) {
    let t: f64 = n.iter().zip(b).map(|(a, c)| a * c).sum();
    let nu: Vec<f64> = n.iter().zip(b).map(|(a, c)| a * c / t).collect();
    let s: f64 = nu
        .iter()
        .zip(w)
        .map(|(ni, row)| ni * nu.iter().zip(row).map(|(nj, wij)| nj * wij).sum::<f64>())
        .sum();
    for (row, wr) in z.iter_mut().zip(w) {
        for ((v, nj), wij) in row.iter_mut().zip(&nu).zip(wr) {
            *v = zb * nj * wij / s;
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    fn law(z: f64) -> f64 {
        1.0 / (1.0 + (-BACKBONE_STEEPNESS * (z - BACKBONE_HALF_COORDINATION)).exp())
    }

    #[test]
    fn one_size_is_a_jammed_monosize_packing() {
        let d = SizeDistribution::from_number_fractions(&[(1e-4, 1.0)]).unwrap();
        let m = load_bearing_contacts(&d, 6.0).unwrap();
        let r = m.rattler_fractions.as_deref().unwrap();
        // One class: Z^b = Z_b whatever b, so b = law(Z_b) ≈ 0.99 (our monosize packings: 0.98),
        // and every contact is the class's own.
        let b = law(BACKBONE_COORDINATION);
        assert!((r[0] - (1.0 - b)).abs() < 1e-12, "{r:?}");
        assert!((m.mean_coordination - 6.0).abs() < 1e-12);
        assert!((m.partial_coordination[0][0] - 6.0).abs() < 1e-12);
    }

    #[test]
    fn pair_symmetry_and_the_mean_hold_and_fines_rattle_where_few() {
        for (ratio, fines) in [(2.0, 0.1), (5.0, 0.1), (5.0, 0.5), (1.5, 0.9), (10.0, 0.1)] {
            let d = SizeDistribution::bimodal(1e-4 / ratio, 1e-4, fines).unwrap();
            let m = load_bearing_contacts(&d, 6.0).unwrap();
            let r = m.rattler_fractions.as_deref().unwrap();
            let n = d.number_fractions();
            let z = &m.partial_coordination;
            assert!((n[0] * z[0][1] - n[1] * z[1][0]).abs() < 1e-12);
            let carried: f64 = n.iter().zip(r).map(|(a, x)| a * (1.0 - x)).sum();
            let expected = 6.0 * carried / law(BACKBONE_COORDINATION);
            assert!((m.mean_coordination - expected).abs() < 1e-9 * expected);
            // Where nearly all fines rattle the coarse skeleton keeps about a monosize packing's
            // coordination (it does not take the rattlers' share of the mean).
            if fines <= 0.1 && ratio >= 5.0 {
                assert!(m.class_coordination[1] < 7.5, "{ratio} {fines}: {m:?}");
            }
            assert!(r[0] >= r[1], "{ratio} {fines}: {r:?}");
            assert!(r.iter().all(|x| (0.0..=1.0).contains(x)));
        }
    }

    /// The model against its independent implementation in tools/fit_backbone_mixing.py
    /// (`predict` with these constants): rattler fractions and backbone contact fractions, which
    /// do not depend on the mean coordination asked for.
    #[test]
    fn the_model_is_the_fit_scripts_own() {
        type Case = (&'static [(f64, f64)], &'static [f64], &'static [f64]);
        let cases: [Case; 4] = [
            (
                &[(20e-6, 0.1), (100e-6, 0.9)],
                &[0.9940210596280769, 0.005222755288563752],
                &[
                    0.0002571665007322134,
                    0.0771233168631883,
                    0.9226195166360796,
                ],
            ),
            (
                &[(10e-6, 0.1), (100e-6, 0.9)],
                &[0.9999999999851241, 0.009030837474671927],
                &[
                    2.7820002492373055e-20,
                    1.896400539867886e-09,
                    0.9999999981035994,
                ],
            ),
            (
                &[(50e-6, 0.25), (100e-6, 0.75)],
                &[0.18840494540051145, 8.251156236260826e-06],
                &[0.2417608025276214, 0.5517855954426709, 0.20645360202970772],
            ),
            (
                &[(25e-6, 0.5), (50e-6, 0.3), (100e-6, 0.2)],
                &[0.04037082322605656, 1.1100548258369258e-08, 0.0],
                &[
                    0.6550925667446826,
                    0.25290456249034554,
                    0.06896382954479068,
                    0.01600583340531283,
                    0.006588601321516547,
                    0.00044460649335166367,
                ],
            ),
        ];
        for (classes, rattlers, fractions) in cases {
            let d = SizeDistribution::from_mass_fractions(classes).unwrap();
            let m = load_bearing_contacts(&d, 4.5).unwrap();
            for (a, b) in m.rattler_fractions.as_deref().unwrap().iter().zip(rattlers) {
                assert!(
                    (a - b).abs() < 1e-9,
                    "{classes:?}: rattlers {a} against {b}"
                );
            }
            for (a, b) in m.contact_fractions.iter().zip(fractions) {
                assert!(
                    (a.1 - b).abs() < 1e-9,
                    "{classes:?}: f{:?} {} against {b}",
                    a.0,
                    a.1
                );
            }
        }
    }

    #[test]
    fn splitting_a_class_in_two_changes_nothing() {
        let one = SizeDistribution::from_mass_fractions(&[(20e-6, 0.2), (100e-6, 0.8)]).unwrap();
        let two =
            SizeDistribution::from_mass_fractions(&[(20e-6, 0.2), (100e-6, 0.5), (100e-6, 0.3)])
                .unwrap();
        assert_eq!(two.diameters_m().len(), 3);
        let a = load_bearing_contacts(&one, 6.0).unwrap();
        let b = load_bearing_contacts(&two, 6.0).unwrap();
        let (ra, rb) = (a.rattler_fractions.unwrap(), b.rattler_fractions.unwrap());
        assert!((ra[0] - rb[0]).abs() < 1e-12 && (ra[1] - rb[rb.len() - 1]).abs() < 1e-12);
        assert!((a.mean_coordination - b.mean_coordination).abs() < 1e-12);
    }

    #[test]
    fn the_void_filling_rises_through_the_filling_point() {
        // Size ratio 5: a void cell holds κ 125 ≈ 5.8 fines; filled at about 26 % fines by mass.
        let g = |fines: f64| void_filling(&[(20e-6, fines), (100e-6, 1.0 - fines)], 20e-6).unwrap();
        let values: Vec<f64> = [0.05, 0.1, 0.2, 0.26, 0.4, 0.6]
            .iter()
            .map(|&x| g(x))
            .collect();
        assert!(values.windows(2).all(|w| w[0] < w[1]), "{values:?}");
        assert!(values[0] < 0.01 && values[5] > 0.99, "{values:?}");
        // Without a coarser class, or with a mass-free one, nothing to fill.
        assert_eq!(void_filling(&[(20e-6, 1.0)], 20e-6).unwrap(), 1.0);
        assert_eq!(
            void_filling(&[(20e-6, 1.0), (100e-6, 0.0)], 20e-6).unwrap(),
            1.0
        );
        // An empty fine class (a sweep's end point): nothing fills the voids, no error.
        assert_eq!(
            void_filling(&[(20e-6, 0.0), (100e-6, 1.0)], 20e-6).unwrap(),
            0.0
        );
        let pure = SizeDistribution::from_mass_fractions(&[(20e-6, 0.0), (100e-6, 1.0)]).unwrap();
        let m = load_bearing_contacts(&pure, 6.0).unwrap();
        assert!((m.partial_coordination[1][1] - 6.0).abs() < 1e-12, "{m:?}");
    }
}
