//! The Derjaguin approximation as a generic lift of any plate–plate energy law.

use crate::error::{ForceError, Result, check};
use crate::numeric::quadrature::integrate;
use core::f64::consts::PI;

/// Force between two curved bodies from the plate–plate energy per area at the same gap.
///
/// # Formula
/// F(H) = −2π R_eff W_pp(H) (attractive positive for an attractive, negative W_pp), with
/// R_eff = R (sphere–plane), R₁R₂/(R₁+R₂) (two spheres) or √(R₁R₂) (crossed cylinders) —
/// see [`crate::vdw::VdwGeometry::derjaguin_radius_m`]. Valid when the range of the interaction
/// and H are small compared with R. For capillary bridges it holds only at H = 0.
///
/// # References
/// B. V. Derjaguin, Kolloid-Z. 69 (1934) 155; Israelachvili, §13.6; seed Table 3-2, Eq. 4-12.
///
/// ```
/// # use cohesion_forces::vdw::derjaguin::lift_force_n;
/// let a = 1e-19;
/// let w_pp = |h: f64| -a / (12.0 * std::f64::consts::PI * h * h);
/// let f = lift_force_n(1e-6, w_pp, 1e-9).unwrap();
/// assert!((f - a * 1e-6 / (6.0 * 1e-18)).abs() < 1e-12 * f);
/// ```
pub fn lift_force_n(
    derjaguin_radius_m: f64,
    plate_energy_j_m2: impl Fn(f64) -> f64,
    separation_m: f64,
) -> Result<f64> {
    let r = check::positive("derjaguin_radius_m", derjaguin_radius_m)?;
    let h = check::non_negative("separation_m", separation_m)?;
    let w = plate_energy_j_m2(h);
    check::finite_result("derjaguin lift", -2.0 * PI * r * w)
}

/// Energy between two curved bodies from a plate–plate energy law, by quadrature.
///
/// # Formula
/// W(H) = 2π R_eff ∫_H^∞ W_pp(h) dh, evaluated as 2π R_eff ∫₀¹ W_pp(H/t)·H/t² dt (adaptive
/// Gauss–Kronrod, relative tolerance 1e-10). W_pp must decay faster than 1/h at large h and H
/// must be > 0.
///
/// # References
/// B. V. Derjaguin, Kolloid-Z. 69 (1934) 155; Israelachvili, §13.6.
///
/// ```
/// # use cohesion_forces::vdw::derjaguin::lift_energy_j;
/// let a = 1e-19;
/// let w_pp = |h: f64| -a / (12.0 * std::f64::consts::PI * h * h);
/// let w = lift_energy_j(1e-6, w_pp, 1e-9).unwrap();
/// assert!((w + a * 1e-6 / 6e-9).abs() < 1e-9 * w.abs());
/// ```
pub fn lift_energy_j(
    derjaguin_radius_m: f64,
    plate_energy_j_m2: impl Fn(f64) -> f64,
    separation_m: f64,
) -> Result<f64> {
    let r = check::positive("derjaguin_radius_m", derjaguin_radius_m)?;
    let h = check::positive("separation_m", separation_m)?;
    let integrand = |t: f64| {
        if t <= 0.0 {
            0.0
        } else {
            plate_energy_j_m2(h / t) * h / (t * t)
        }
    };
    let q = integrate("derjaguin energy integral", integrand, 0.0, 1.0, 0.0, 1e-10)?;
    let w = 2.0 * PI * r * q.value;
    if w.is_finite() {
        Ok(w)
    } else {
        Err(ForceError::OutsideDomain {
            model: "derjaguin lift",
            reason: "the plate energy integral diverges; W_pp must decay faster than 1/h".into(),
        })
    }
}
