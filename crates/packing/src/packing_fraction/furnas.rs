//! The Furnas limit: binary packing at infinite size ratio.

use crate::PackingError;

/// Packing fraction of a binary mixture whose fines are infinitely smaller than the coarse.
///
/// # Formula
/// With x the volume (mass) fraction of fines in the solids and φ_c, φ_f the monosize packing
/// fractions: coarse-dominated Φ = φ_c/(1 − x) (fines fill the voids), fines-dominated
/// Φ = 1/(1 − x + x/φ_f) (coarse grains are solid inclusions in the fine packing); the actual
/// limit is the smaller, with its maximum φ_c + (1 − φ_c)φ_f where the two meet.
/// An upper bound for every finite size ratio.
///
/// # References
/// C. C. Furnas, Ind. Eng. Chem. 23 (1931) 1052; A. E. R. Westman, H. R. Hugill, J. Am. Ceram.
/// Soc. 13 (1930) 767.
///
/// ```
/// # use cohesion_packing::packing_fraction::furnas::furnas_binary_limit;
/// let peak = 0.64 + 0.36 * 0.64;
/// let x_star = 1.0 - 0.64 / peak;
/// assert!((furnas_binary_limit(0.64, 0.64, x_star).unwrap() - peak).abs() < 1e-12);
/// assert!((furnas_binary_limit(0.64, 0.64, 0.0).unwrap() - 0.64).abs() < 1e-15);
/// ```
pub fn furnas_binary_limit(
    phi_coarse: f64,
    phi_fine: f64,
    fines_fraction: f64,
) -> Result<f64, PackingError> {
    for (name, v) in [("phi_coarse", phi_coarse), ("phi_fine", phi_fine)] {
        if !(v.is_finite() && v > 0.0 && v < 1.0) {
            return Err(PackingError::OutOfRange {
                parameter: name,
                value: v,
                valid: "in (0, 1)",
            });
        }
    }
    let x = fines_fraction;
    if !(x.is_finite() && (0.0..=1.0).contains(&x)) {
        return Err(PackingError::OutOfRange {
            parameter: "fines_fraction",
            value: x,
            valid: "in [0, 1]",
        });
    }
    let coarse_dominated = if x < 1.0 {
        phi_coarse / (1.0 - x)
    } else {
        f64::INFINITY
    };
    let fines_dominated = 1.0 / (1.0 - x + x / phi_fine);
    Ok(coarse_dominated.min(fines_dominated))
}
