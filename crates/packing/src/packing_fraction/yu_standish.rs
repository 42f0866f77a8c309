//! Yu and Standish's linear packing model for multicomponent mixtures of spheres.

use crate::PackingError;

/// Size ratio from which two classes do not interact in the linear packing model: the root
/// 1/1.35 = 0.7407 of its binary interaction polynomial (1 − r)(1 − 1.35 r). The paper rounds
/// it to 0.741; between the two the polynomial is negative and a mixture would pack looser
/// than its classes, so the root itself is used.
pub const NO_INTERACTION_SIZE_RATIO: f64 = 1.0 / 1.35;

/// Packing fraction of a mixture by the linear packing model.
///
/// # Formula
/// Classes sorted by decreasing diameter, volume fractions x_j, monosize packing fraction φ₀
/// for every class. For each pair, with r = d_small/d_large ≤ 1:
/// the binary maximum packing fraction p_ij = φ₀ + φ₀(1 − φ₀)(1 − 2.35 r + 1.35 r²) and the
/// volume fraction of j at that maximum X_ij = (1 − r²)/(2 − φ₀) when j is coarser than i,
/// X_ij = 1 − (1 − r²)/(2 − φ₀) when j is finer; pairs with r ≥ 1/1.35 ≈ 0.741 do not interact
/// (p_ij = φ₀). With class i dominant the mixture packs at
/// Φ_i = φ₀ / (1 − Σ_{j≠i} (1 − φ₀/p_ij) x_j / X_ij),
/// linear in x in terms of the specific volume 1/Φ_i; the mixture's packing fraction is
/// Φ = min_i Φ_i (a denominator ≤ 0 sets no limit). At r → 0 the binary model is the Furnas
/// limit ([`furnas_binary_limit`](super::furnas::furnas_binary_limit)); it never exceeds it;
/// it falls monotonically to φ₀ as r rises to 1/1.35.
/// Validity: random packings of spheres of one material and one packing process (φ₀ for
/// that process); fitted to binary and ternary packings of glass beads and coal; size ratios
/// between 1/1.35 and 1 are predicted to pack exactly as the monosize spheres, a known
/// simplification (simulations gain about 1 % there).
///
/// # References
/// A. B. Yu, N. Standish, Powder Technol. 52 (1987) 233–241 (the multicomponent model and
/// its binary interaction functions, as used for the maximum packing of polydisperse solids
/// in MFIX).
///
/// ```
/// # use cohesion_packing::packing_fraction::yu_standish::yu_standish_packing_fraction;
/// // One class: the monosize packing fraction.
/// let one = yu_standish_packing_fraction(&[(50e-6, 1.0)], 0.64).unwrap();
/// assert!((one - 0.64).abs() < 1e-15);
/// // 70 % of 100 µm and 30 % of 50 µm by volume (value from tools/oracles/yu_standish.py).
/// let mix = yu_standish_packing_fraction(&[(100e-6, 0.7), (50e-6, 0.3)], 0.64).unwrap();
/// assert!((mix - 0.664_565_941_426_496_8).abs() < 1e-12);
/// ```
pub fn yu_standish_packing_fraction(
    classes: &[(f64, f64)],
    monosize_packing_fraction: f64,
) -> Result<f64, PackingError> {
    let phi0 = super::check_monosize_packing_fraction(monosize_packing_fraction)?;
    let c = super::sorted_classes(classes)?;
    let mut packing = f64::INFINITY;
    for (i, &(di, _)) in c.iter().enumerate() {
        let mut s = 0.0;
        for (j, &(dj, xj)) in c.iter().enumerate() {
            if j == i || xj == 0.0 {
                continue;
            }
            let r = di.min(dj) / di.max(dj);
            if r >= NO_INTERACTION_SIZE_RATIO {
                continue;
            }
            let binary_max = phi0 + phi0 * (1.0 - phi0) * (1.0 - r) * (1.0 - 1.35 * r);
            let coarse_share = (1.0 - r * r) / (2.0 - phi0);
            // Equal diameters sort in input order; they are at r = 1, never here.
            let at_max = if dj > di {
                coarse_share
            } else {
                1.0 - coarse_share
            };
            s += (1.0 - phi0 / binary_max) * xj / at_max;
        }
        if s < 1.0 {
            packing = packing.min(phi0 / (1.0 - s));
        }
    }
    // The finest class always sets a limit (its sum stays below 1 − φ₀), so `packing` is finite.
    Ok(packing)
}
