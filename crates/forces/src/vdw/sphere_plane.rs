//! A sphere and a flat half-space.

use super::VdwInteraction;
use super::hamaker::check_hamaker;
use crate::error::{Result, check};

/// Below this x = R/(H+R) the energy uses its series (closed form loses ~1.5ε/x² relative).
const SERIES_BELOW_X: f64 = 0.25;

/// Sphere–plane van der Waals interaction in the Derjaguin (H ≪ R) form.
///
/// # Formula
/// W = −AR/(6H), F = AR/(6H²) (attractive positive). Valid for H ≪ R; at H = R/10 it
/// overestimates the force by about 10 %.
///
/// # References
/// Israelachvili, *Intermolecular and Surface Forces*, Table 13.1; seed Table 3-1.
///
/// ```
/// # use cohesion_forces::vdw::sphere_plane::sphere_plane_derjaguin;
/// let w = sphere_plane_derjaguin(1e-19, 1e-6, 1e-9).unwrap();
/// assert!((w.force_n - 1e-19 * 1e-6 / 6e-18).abs() < 1e-12 * w.force_n);
/// ```
pub fn sphere_plane_derjaguin(
    hamaker_j: f64,
    radius_m: f64,
    separation_m: f64,
) -> Result<VdwInteraction> {
    let a = check_hamaker(hamaker_j)?;
    let r = check::positive("r1_m", radius_m)?;
    let h = check::positive("separation_m", separation_m)?;
    let k = a / 6.0 * (r / h);
    VdwInteraction::checked("sphere-plane derjaguin", k / h, -k)
}

/// Sphere–plane van der Waals interaction, full Hamaker integration (any H/R).
///
/// # Formula
/// W = −(A/6)[R/H + R/(H+2R) + ln(H/(H+2R))],  F = 2AR³/(3H²(H+2R)²).
///
/// With x = R/(H+R) the bracket is 2x/(1−x²) − 2 artanh x = Σ_{k≥1} 4k/(2k+1)·x^{2k+1}; the
/// series is used for x < 1/4 (H > 3R), where the three closed-form terms cancel, so the energy
/// keeps full relative precision up to H/R = 10¹⁰⁰ and beyond (far field: W → −2AR³/(9(H+R)³)).
/// The force has no cancellation and is written as a product of ratios.
///
/// # References
/// H. C. Hamaker, Physica 4 (1937) 1058; Israelachvili, *Intermolecular and Surface Forces*,
/// ch. 13; seed Table 3-1.
///
/// ```
/// # use cohesion_forces::vdw::sphere_plane::{sphere_plane_full, sphere_plane_derjaguin};
/// let full = sphere_plane_full(1e-19, 5e-6, 0.4e-9).unwrap();
/// let derj = sphere_plane_derjaguin(1e-19, 5e-6, 0.4e-9).unwrap();
/// assert!((full.force_n / derj.force_n - 1.0).abs() < 1e-4);
/// ```
pub fn sphere_plane_full(
    hamaker_j: f64,
    radius_m: f64,
    separation_m: f64,
) -> Result<VdwInteraction> {
    let a = check_hamaker(hamaker_j)?;
    let r = check::positive("r1_m", radius_m)?;
    let h = check::positive("separation_m", separation_m)?;
    let gap_ratio = r / h; // R/H
    let far = h + 2.0 * r;
    let x = r / (h + r);
    let bracket = if x < SERIES_BELOW_X {
        far_field_series(x)
    } else {
        gap_ratio + r / far - (2.0 * gap_ratio).ln_1p()
    };
    let force_n = 2.0 * a / 3.0 * gap_ratio * gap_ratio * (r / far) / far;
    VdwInteraction::checked("sphere-plane full", force_n, -a / 6.0 * bracket)
}

/// Σ_{k≥1} 4k/(2k+1)·x^{2k+1}, for 0 ≤ x < 1/4.
fn far_field_series(x: f64) -> f64 {
    let x2 = x * x;
    let mut power = x * x2;
    let mut sum = 0.0;
    for k in 1..64 {
        let kf = k as f64;
        let term = 4.0 * kf / (2.0 * kf + 1.0) * power;
        sum += term;
        if term <= 1e-17 * sum {
            break;
        }
        power *= x2;
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_and_closed_form_agree_at_the_switch() {
        let x = SERIES_BELOW_X;
        // x = R/(H+R) -> H/R = 1/x - 1
        let g = 1.0 / x - 1.0;
        let closed = 1.0 / g + 1.0 / (g + 2.0) - (2.0 / g).ln_1p();
        let series = far_field_series(x);
        assert!((closed / series - 1.0).abs() < 1e-13, "{closed} {series}");
    }
}
