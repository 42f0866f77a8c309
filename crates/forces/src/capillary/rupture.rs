//! Rupture distance of a pendular bridge.

use crate::angle::ContactAngle;
use crate::error::{Result, check};

/// Rupture distance of a liquid bridge of volume V (Lian, Thornton & Adams 1993).
///
/// # Formula
/// S_c = (1 + θ/2)·V^{1/3} (θ in radians). Derived for two equal spheres and small θ and V/R³;
/// used here for unequal spheres and, as the R₂ → ∞ limit, for sphere–plane. Lian et al. report
/// it within a few per cent of the exact (Young–Laplace) rupture for θ ≲ 40° and V/R³ ≲ 0.1;
/// the exact solver measures its error elsewhere.
///
/// # References
/// G. Lian, C. Thornton, M. J. Adams, J. Colloid Interface Sci. 161 (1993) 138; seed §4.
///
/// ```
/// # use cohesion_forces::{ContactAngle, capillary::rupture::lian_rupture_distance_m};
/// let s = lian_rupture_distance_m(1e-18, ContactAngle::from_degrees(0.0).unwrap()).unwrap();
/// assert!((s - 1e-6).abs() < 1e-21);
/// ```
pub fn lian_rupture_distance_m(volume_m3: f64, contact_angle: ContactAngle) -> Result<f64> {
    let v = check::non_negative("volume_m3", volume_m3)?;
    Ok((1.0 + 0.5 * contact_angle.radians()) * v.cbrt())
}
