//! de Larrard's compressible packing model (CPM) for multicomponent mixtures.

use crate::PackingError;

/// Compaction index K of the CPM for a given packing process (de Larrard's calibration):
/// simple pouring 4.1, rodding 4.75, vibration 5.5, vibration + compression 9.
pub const COMPACTION_VIBRATED_COMPRESSED: f64 = 9.0;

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
    let phi0 = super::check_monosize_packing_fraction(monosize_packing_fraction)?;
    let k = compaction_index;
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
                let b = 1.0 - (1.0 - d[i] / d[j]).max(0.0).powf(1.50);
                s += (1.0 - beta + b * beta * (1.0 - 1.0 / beta)) * y[j];
            } else {
                // j finer than i: loosening effect.
                let a = (1.0 - (1.0 - d[j] / d[i]).max(0.0).powf(1.02)).sqrt();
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
