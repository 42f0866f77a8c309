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

/// Whether a gap `separation_m` (≥ 0) lies beyond Lian's rupture distance of a bridge of
/// `volume_m3` (≥ 0): H > (1 + θ/2)V^{1/3}, compared as cubes, H³ > (1 + θ/2)³V, so that the
/// models' hot paths take no cube root (21 ns of a 45 ns energy-route evaluation, criterion).
/// The margin of 8ε keeps H = [`lian_rupture_distance_m`] itself on the bridge's side despite
/// rounding; a vanishing bridge is ruptured at any gap.
#[cfg(test)]
pub(crate) fn beyond_lian_rupture(
    volume_m3: f64,
    contact_angle: ContactAngle,
    separation_m: f64,
) -> bool {
    beyond_lian_cube(
        lian_rupture_cube_m3(volume_m3, contact_angle),
        volume_m3,
        separation_m,
    )
}

/// (1 + θ/2)³V(1 + 8ε): the cube [`beyond_lian_rupture`] compares H³ with, which a [`Bridge`]
/// keeps (`Bridge::beyond_lian_rupture`).
///
/// [`Bridge`]: super::Bridge
pub(crate) fn lian_rupture_cube_m3(volume_m3: f64, contact_angle: ContactAngle) -> f64 {
    let k = 1.0 + 0.5 * contact_angle.radians();
    k * k * k * volume_m3 * (1.0 + 8.0 * f64::EPSILON)
}

/// Whether H³ exceeds the cube `limit_m3` of [`lian_rupture_cube_m3`] (always, for H > 0 and
/// a vanishing bridge).
pub(crate) fn beyond_lian_cube(limit_m3: f64, volume_m3: f64, separation_m: f64) -> bool {
    let h = separation_m;
    h > 0.0 && (volume_m3 == 0.0 || h * h * h > limit_m3)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rupture_distance_itself_holds_and_the_next_gap_does_not() {
        for (v, deg) in [(1e-18, 0.0), (3.7e-21, 40.0), (1e-3, 89.0), (0.7, 10.0)] {
            let theta = ContactAngle::from_degrees(deg).unwrap();
            let s = lian_rupture_distance_m(v, theta).unwrap();
            assert!(!beyond_lian_rupture(v, theta, s), "V {v} θ {deg}");
            assert!(!beyond_lian_rupture(v, theta, 0.0));
            assert!(
                beyond_lian_rupture(v, theta, s * (1.0 + 1e-14)),
                "V {v} θ {deg}"
            );
        }
        assert!(beyond_lian_rupture(0.0, ContactAngle::ZERO, 1e-12));
        assert!(!beyond_lian_rupture(0.0, ContactAngle::ZERO, 0.0));
    }
}
