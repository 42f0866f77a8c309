//! Two spheres, equal or unequal.

use super::VdwInteraction;
use super::hamaker::check_hamaker;
use super::sphere_plane;
use crate::error::{ForceError, Result, check};
use crate::geometry::reduced_radius_m;

/// Below this y = 4R₁R₂/((H+2R₁)(H+2R₂)) the energy uses its series.
const SERIES_BELOW_Y: f64 = 0.2;

fn check_radii(r1_m: f64, r2_m: f64) -> Result<(f64, f64)> {
    let r1 = check::positive("r1_m", r1_m)?;
    if !(r2_m > 0.0) {
        return Err(ForceError::OutOfRange {
            parameter: "r2_m",
            value: r2_m,
            valid: "> 0 (may be +inf for a plane)",
        });
    }
    Ok((r1, r2_m))
}

/// Sphere–sphere van der Waals interaction in the Derjaguin (H ≪ R) form.
///
/// # Formula
/// W = −A R₁R₂/(6H(R₁+R₂)), F = A R₁R₂/(6H²(R₁+R₂)); equal spheres F = AR/(12H²).
/// R₁R₂/(R₁+R₂) is computed as a/(1 + a/b) (a ≤ b), so `r2_m = +∞` gives the sphere–plane law.
///
/// # References
/// B. V. Derjaguin, Kolloid-Z. 69 (1934) 155; Israelachvili, Table 13.1; seed Table 3-1.
///
/// ```
/// # use cohesion_forces::vdw::sphere_sphere::sphere_sphere_derjaguin;
/// let w = sphere_sphere_derjaguin(1e-19, 1e-6, 1e-6, 1e-9).unwrap();
/// assert!((w.force_n - 1e-19 * 1e-6 / 12e-18).abs() < 1e-12 * w.force_n);
/// ```
pub fn sphere_sphere_derjaguin(
    hamaker_j: f64,
    r1_m: f64,
    r2_m: f64,
    separation_m: f64,
) -> Result<VdwInteraction> {
    let a = check_hamaker(hamaker_j)?;
    let (r1, r2) = check_radii(r1_m, r2_m)?;
    let h = check::positive("separation_m", separation_m)?;
    let k = a / 6.0 * (reduced_radius_m(r1, r2) / h);
    VdwInteraction::checked("sphere-sphere derjaguin", k / h, -k)
}

/// Sphere–sphere van der Waals interaction, full Hamaker integration, unequal radii.
///
/// # Formula
/// With r = R₁+R₂+H:
/// W = −(A/6)[2R₁R₂/(r²−(R₁+R₂)²) + 2R₁R₂/(r²−(R₁−R₂)²) + ln((r²−(R₁+R₂)²)/(r²−(R₁−R₂)²))],
/// F = (A/6)·64R₁³R₂³ r / [(r²−(R₁+R₂)²)²(r²−(R₁−R₂)²)²].
///
/// Written without cancellation: r²−(R₁+R₂)² = H(H+2(R₁+R₂)) =: a and
/// r²−(R₁−R₂)² = (H+2R₁)(H+2R₂) = a + b with b = 4R₁R₂. With q = b/a and y = b/(a+b),
/// W = −(A/6)·g, g = (q+y)/2 − ln(1+q) = Σ_{n≥3} (n−2)/(2n)·yⁿ (series used for y < 0.2,
/// where the closed form cancels to O(y³)), and F = A q²y²(H+R₁+R₂)/(24R₁R₂).
/// All lengths are scaled by the smaller radius first; `r2_m = +∞` is the sphere–plane law.
/// Equal spheres: W = −(A/6)[2R²/(H(4R+H)) + 2R²/(2R+H)² + ln(H(4R+H)/(2R+H)²)] [3-3].
///
/// # References
/// H. C. Hamaker, Physica 4 (1937) 1058; Israelachvili, ch. 13; seed Eq. 3-3.
///
/// ```
/// # use cohesion_forces::vdw::sphere_sphere::*;
/// // Oracle of physics.md: equal 5 um spheres, full/Derjaguin force ratio 0.854 at 400 nm.
/// let f = sphere_sphere_full(1e-19, 5e-6, 5e-6, 400e-9).unwrap().force_n;
/// let d = sphere_sphere_derjaguin(1e-19, 5e-6, 5e-6, 400e-9).unwrap().force_n;
/// assert!((f / d - 0.854).abs() < 5e-4);
/// ```
pub fn sphere_sphere_full(
    hamaker_j: f64,
    r1_m: f64,
    r2_m: f64,
    separation_m: f64,
) -> Result<VdwInteraction> {
    let a = check_hamaker(hamaker_j)?;
    let (r1, r2) = check_radii(r1_m, r2_m)?;
    let h = check::positive("separation_m", separation_m)?;
    let (small, large) = if r1 <= r2 { (r1, r2) } else { (r2, r1) };
    if large.is_infinite() {
        return sphere_plane::sphere_plane_full(a, small, h);
    }
    let rho = large / small; // >= 1
    let hs = h / small;
    let sum = 1.0 + rho; // (R1+R2)/R_small
    let a_gap = hs * (hs + 2.0 * sum);
    let b = 4.0 * rho;
    let y = b / (a_gap + b);
    let q = b / a_gap;
    let g = if y < SERIES_BELOW_Y {
        far_field_series(y)
    } else {
        0.5 * (q + y) - q.ln_1p()
    };
    let force_n = a / small * (q * y) * (q * y) * (hs + sum) / (24.0 * rho);
    VdwInteraction::checked("sphere-sphere full", force_n, -a / 6.0 * g)
}

/// Σ_{n≥3} (n−2)/(2n)·yⁿ for 0 ≤ y < 0.2.
fn far_field_series(y: f64) -> f64 {
    let mut power = y * y * y;
    let mut sum = 0.0;
    for n in 3..80 {
        let nf = n as f64;
        let term = (nf - 2.0) / (2.0 * nf) * power;
        sum += term;
        if term <= 1e-17 * sum {
            break;
        }
        power *= y;
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn series_and_closed_form_agree_at_the_switch() {
        let y = SERIES_BELOW_Y;
        let q = y / (1.0 - y);
        let closed = 0.5 * (q + y) - q.ln_1p();
        assert!((closed / far_field_series(y) - 1.0).abs() < 1e-12);
    }
}
