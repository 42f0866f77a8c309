//! de Larrard's compressible packing model (CPM) for multicomponent mixtures.

use crate::PackingError;

/// Compaction index K of the CPM for a given packing process (de Larrard's calibration):
/// simple pouring 4.1, rodding 4.75, vibration 5.5, vibration + compression 9.
pub const COMPACTION_VIBRATED_COMPRESSED: f64 = 9.0;

/// The constants of the CPM: its compaction index K and the exponents of its two interaction
/// functions, loosening a_ij = (1 − (1 − d_j/d_i)^p)^q (j finer) and wall effect
/// b_ij = 1 − (1 − d_i/d_j)^s (j coarser).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CpmParameters {
    /// Compaction index K (> 0): how close the packing process comes to the virtual packing.
    pub compaction_index: f64,
    /// The inner exponent p of the loosening function.
    pub loosening_inner_exponent: f64,
    /// The outer exponent q of the loosening function.
    pub loosening_outer_exponent: f64,
    /// The exponent s of the wall-effect function.
    pub wall_exponent: f64,
}

/// de Larrard's calibration on crushed and rounded aggregates: p = 1.02, q = 1/2, s = 1.50, and
/// the compaction index of vibration with compression, K = 9.
pub const DE_LARRARD: CpmParameters = CpmParameters {
    compaction_index: COMPACTION_VIBRATED_COMPRESSED,
    loosening_inner_exponent: 1.02,
    loosening_outer_exponent: 0.5,
    wall_exponent: 1.50,
};

/// The CPM refitted to frictionless jammed sphere packings of `cohesion pack` (monosize 0.64):
/// de Larrard's K = 9 kept, the exponents p, q and s fitted by least squares in φ to the binary
/// mixtures at 10, 40, 60 and 90 % fines of size ratios 1.5, 2, 3 and 5, the 1:10 mixture at
/// 10 % and one three-class mixture (`python3 tools/fit_jammed_cpm.py`); the 25, 50 and 75 %
/// mixtures and two three-class ones are held out. Measured (docs/mixture_vs_simulation.md):
/// rms 0.0036 on the fit set; rms 0.0060 and at most 0.020 (1:5 at 20 % fines) held out.
/// The exponents are tools/fit_jammed_cpm.py's, rounded to 4 decimals (a CI test refits them).
pub const JAMMED_FRICTIONLESS: CpmParameters = CpmParameters {
    compaction_index: COMPACTION_VIBRATED_COMPRESSED,
    loosening_inner_exponent: 4.1983,
    loosening_outer_exponent: 5.7194,
    wall_exponent: 2.3777,
};

/// Packing fraction of a mixture by the compressible packing model.
///
/// # Formula
/// Classes sorted by decreasing diameter, volume fractions y_i, residual (virtual monosize)
/// packing densities β_i. Virtual packing density with class i dominant:
/// γ_i = β_i / (1 − Σ_{j<i} [1 − β_i + b_ij β_i(1 − 1/β_j)] y_j − Σ_{j>i} [1 − a_ij β_i/β_j] y_j),
/// loosening a_ij = √(1 − (1 − d_j/d_i)^1.02) (j finer), wall effect
/// b_ij = 1 − (1 − d_i/d_j)^1.50 (j coarser). The actual packing fraction Φ solves
/// K = Σ_i (y_i/β_i)/(1/Φ − 1/γ_i) (bisection; Φ < min γ_i). Monosize: Φ = βK/(1 + K), so β is
/// set from the monosize packing fraction φ₀ as β = φ₀(1 + K)/K.
///
/// # References
/// F. de Larrard, *Concrete Mixture Proportioning: a Scientific Approach* (E & FN Spon, 1999),
/// ch. 1; F. de Larrard, T. Sedran, Cem. Concr. Res. 24 (1994) 997.
///
/// ```
/// # use cohesion_packing::packing_fraction::cpm::cpm_packing_fraction;
/// // One class: the monosize packing fraction comes back.
/// let phi = cpm_packing_fraction(&[(50e-6, 1.0)], 0.64, 9.0).unwrap();
/// assert!((phi - 0.64).abs() < 1e-12);
/// // Fines in the voids of coarse grains pack denser than either alone.
/// let mix = cpm_packing_fraction(&[(500e-6, 0.7), (20e-6, 0.3)], 0.64, 9.0).unwrap();
/// assert!(mix > 0.7);
/// ```
pub fn cpm_packing_fraction(
    classes: &[(f64, f64)],
    monosize_packing_fraction: f64,
    compaction_index: f64,
) -> Result<f64, PackingError> {
    cpm_packing_fraction_with(
        classes,
        monosize_packing_fraction,
        &CpmParameters {
            compaction_index,
            ..DE_LARRARD
        },
    )
}

/// Packing fraction of a mixture by the compressible packing model with the constants
/// `parameters` ([`DE_LARRARD`], [`JAMMED_FRICTIONLESS`] or a user's own).
///
/// # Formula
/// As [`cpm_packing_fraction`], with a_ij = (1 − (1 − d_j/d_i)^p)^q and
/// b_ij = 1 − (1 − d_i/d_j)^s.
///
/// # Errors
/// [`PackingError::OutOfRange`] for a monosize packing fraction outside (0, 1), a compaction
/// index or exponent that is not positive and finite, or a residual density φ₀(1 + K)/K ≥ 1;
/// [`PackingError::Invalid`] for no classes, a diameter ≤ 0 or negative fractions.
///
/// # References
/// de Larrard (1999), ch. 1; the refit: docs/mixture_vs_simulation.md.
///
/// ```
/// # use cohesion_packing::packing_fraction::cpm::{cpm_packing_fraction_with, JAMMED_FRICTIONLESS};
/// // 1:3 at 25 % fines: the jammed packings of `cohesion pack` reach 0.720.
/// let phi = cpm_packing_fraction_with(&[(100e-6, 0.75), (33.3e-6, 0.25)], 0.64, &JAMMED_FRICTIONLESS)
///     .unwrap();
/// assert!((phi - 0.720).abs() < 0.01, "{phi}");
/// ```
pub fn cpm_packing_fraction_with(
    classes: &[(f64, f64)],
    monosize_packing_fraction: f64,
    parameters: &CpmParameters,
) -> Result<f64, PackingError> {
    let phi0 = super::check_monosize_packing_fraction(monosize_packing_fraction)?;
    let k = parameters.compaction_index;
    for (parameter, value) in [
        (
            "loosening_inner_exponent",
            parameters.loosening_inner_exponent,
        ),
        (
            "loosening_outer_exponent",
            parameters.loosening_outer_exponent,
        ),
        ("wall_exponent", parameters.wall_exponent),
    ] {
        if !(value.is_finite() && value > 0.0) {
            return Err(PackingError::OutOfRange {
                parameter,
                value,
                valid: "> 0 and finite",
            });
        }
    }
    if !(k.is_finite() && k > 0.0) {
        return Err(PackingError::OutOfRange {
            parameter: "compaction_index",
            value: k,
            valid: "> 0 and finite",
        });
    }
    let c = super::sorted_classes(classes)?;
    let y: Vec<f64> = c.iter().map(|x| x.1).collect();
    let d: Vec<f64> = c.iter().map(|x| x.0).collect();
    let beta = phi0 * (1.0 + k) / k;
    if !(beta < 1.0) {
        return Err(PackingError::OutOfRange {
            parameter: "packing_fraction",
            value: phi0,
            valid: "such that the residual packing density phi (1 + K)/K stays below 1",
        });
    }
    let n = d.len();
    let mut gamma = vec![0.0; n];
    for i in 0..n {
        let mut s = 0.0;
        for j in 0..n {
            if y[j] == 0.0 || j == i {
                continue;
            }
            if j < i {
                // j coarser than i: wall effect.
                let b = 1.0 - (1.0 - d[i] / d[j]).max(0.0).powf(parameters.wall_exponent);
                s += (1.0 - beta + b * beta * (1.0 - 1.0 / beta)) * y[j];
            } else {
                // j finer than i: loosening effect.
                let inner = 1.0
                    - (1.0 - d[j] / d[i])
                        .max(0.0)
                        .powf(parameters.loosening_inner_exponent);
                // sqrt for de Larrard's q = 1/2 keeps its answers to the last bit.
                let q = parameters.loosening_outer_exponent;
                let a = if q == 0.5 {
                    inner.sqrt()
                } else {
                    inner.powf(q)
                };
                s += (1.0 - a * beta / beta) * y[j];
            }
        }
        gamma[i] = beta / (1.0 - s);
    }
    let gamma_min = gamma.iter().cloned().fold(f64::INFINITY, f64::min);
    let f = |phi: f64| -> f64 {
        (0..n)
            .filter(|&i| y[i] > 0.0)
            .map(|i| (y[i] / beta) / (1.0 / phi - 1.0 / gamma[i]))
            .sum::<f64>()
            - k
    };
    // f increases from 0 (φ → 0) to +∞ (φ → γ_min): bisection.
    let (mut lo, mut hi) = (0.0, gamma_min);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) < 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-15 {
            break;
        }
    }
    Ok(0.5 * (lo + hi))
}

/// Fines mass fractions of the binary mixtures [`JAMMED_FRICTIONLESS`] was fitted to.
const FIT_FINES: [f64; 4] = [0.1, 0.4, 0.6, 0.9];

/// Whether a mixture of (diameter, mass fraction) classes is one of those
/// [`JAMMED_FRICTIONLESS`] was fitted to: a binary mixture at 10, 40, 60 or 90 % fines by mass, or
/// three classes of equal mass fractions (tools/fit_jammed_cpm.py selects the same).
pub fn in_jammed_fit_set(classes: &[(f64, f64)]) -> bool {
    let total: f64 = classes.iter().map(|c| c.1).sum();
    let mut c = classes.to_vec();
    c.sort_by(|a, b| a.0.total_cmp(&b.0));
    match c.as_slice() {
        [fine, _] => FIT_FINES.iter().any(|x| (fine.1 / total - x).abs() < 1e-9),
        [_, _, _] => c.iter().all(|x| (x.1 / total - 1.0 / 3.0).abs() < 1e-9),
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn de_larrards_constants_give_the_classic_model_to_the_last_bit() {
        let classes = [(100e-6, 0.6), (33e-6, 0.25), (10e-6, 0.15)];
        for k in [4.1, 9.0, 20.0] {
            let classic = cpm_packing_fraction(&classes, 0.64, k).unwrap();
            let with = cpm_packing_fraction_with(
                &classes,
                0.64,
                &CpmParameters {
                    compaction_index: k,
                    ..DE_LARRARD
                },
            )
            .unwrap();
            assert_eq!(classic.to_bits(), with.to_bits());
        }
    }

    #[test]
    fn the_refit_keeps_the_limits_of_the_model() {
        let p = &JAMMED_FRICTIONLESS;
        // One class, or classes of one size: the monosize packing fraction.
        let one = cpm_packing_fraction_with(&[(50e-6, 1.0)], 0.64, p).unwrap();
        assert!((one - 0.64).abs() < 1e-12, "{one}");
        let same = cpm_packing_fraction_with(&[(50e-6, 0.3), (50e-6, 0.7)], 0.64, p).unwrap();
        assert!((same - 0.64).abs() < 1e-12, "{same}");
        // φ rises with the size ratio at 25 % fines and stays below the Furnas bound.
        let mut last = 0.64;
        for ratio in [1.5, 2.0, 3.0, 5.0, 10.0, 100.0] {
            let phi = cpm_packing_fraction_with(&[(100e-6, 0.75), (100e-6 / ratio, 0.25)], 0.64, p)
                .unwrap();
            assert!(phi > last && phi < 0.64 / 0.75, "ratio {ratio}: {phi}");
            last = phi;
        }
    }

    #[test]
    fn exponents_that_are_not_positive_are_refused_by_name() {
        for (bad, name) in [
            (
                CpmParameters {
                    loosening_inner_exponent: 0.0,
                    ..JAMMED_FRICTIONLESS
                },
                "loosening_inner_exponent",
            ),
            (
                CpmParameters {
                    loosening_outer_exponent: f64::NAN,
                    ..JAMMED_FRICTIONLESS
                },
                "loosening_outer_exponent",
            ),
            (
                CpmParameters {
                    wall_exponent: -1.0,
                    ..JAMMED_FRICTIONLESS
                },
                "wall_exponent",
            ),
        ] {
            let e = cpm_packing_fraction_with(&[(1e-4, 0.5), (5e-5, 0.5)], 0.64, &bad).unwrap_err();
            assert!(e.to_string().contains(name), "{e}");
        }
    }

    #[test]
    fn the_fit_set_is_the_four_fines_fractions_and_the_equal_three_class_mixture() {
        let binary = |x: f64| in_jammed_fit_set(&[(20e-6, x), (100e-6, 1.0 - x)]);
        assert!(binary(0.1) && binary(0.4) && binary(0.6) && binary(0.9));
        assert!(!binary(0.25) && !binary(0.5) && !binary(0.75));
        // Order and normalisation do not matter.
        assert!(in_jammed_fit_set(&[(100e-6, 54.0), (20e-6, 36.0)]));
        let third = 1.0 / 3.0;
        assert!(in_jammed_fit_set(&[
            (1e-4, third),
            (5e-5, third),
            (2.5e-5, third)
        ]));
        assert!(!in_jammed_fit_set(&[
            (1e-4, 0.2),
            (5e-5, 0.3),
            (2.5e-5, 0.5)
        ]));
        assert!(!in_jammed_fit_set(&[(1e-4, 1.0)]));
    }
}
