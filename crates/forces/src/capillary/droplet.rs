//! Sessile droplet caps and the contact angle from AFM jump-in distances (seed Eq. 3-22, 3-23).

use crate::angle::ContactAngle;
use crate::error::{ForceError, Result, check};
use core::f64::consts::PI;

/// Volume of a sessile spherical cap of height H_d and contact angle θ.
///
/// # Formula
/// V_d = (πH_d³/3)(2 + cosθ)/(1 − cosθ), with 1 − cosθ = 2sin²(θ/2) (no cancellation at small θ).
/// θ = 0 is a flat film (no cap of finite height): refused. θ up to 180°.
///
/// # References
/// Seed Eq. 3-22; elementary geometry of the spherical cap.
///
/// ```
/// # use cohesion_forces::{ContactAngle, capillary::droplet::sessile_cap_volume_m3};
/// // A hemisphere (90°): V = 2πh³/3.
/// let v = sessile_cap_volume_m3(1e-6, ContactAngle::from_degrees(90.0).unwrap()).unwrap();
/// assert!((v - 2.0 * std::f64::consts::PI / 3.0 * 1e-18).abs() < 1e-30);
/// ```
pub fn sessile_cap_volume_m3(height_m: f64, contact_angle: ContactAngle) -> Result<f64> {
    let h = check::non_negative("cap_height_m", height_m)?;
    let one_minus = contact_angle.one_minus_cos();
    if one_minus <= 0.0 {
        return Err(ForceError::OutOfRange {
            parameter: "contact_angle_deg",
            value: contact_angle.degrees(),
            valid: "> 0 (at 0 the liquid spreads as a flat film: no cap of finite height)",
        });
    }
    check::finite_result(
        "sessile cap",
        PI * h.powi(3) / 3.0 * (2.0 + contact_angle.cos()) / one_minus,
    )
}

/// Contact angle from a bridge volume and the jump-in distance at which it formed.
///
/// # Formula
/// Two equal caps of height H_c/2 meet at H_c and form a bridge V = 2V_d, so with
/// Q = 12V/(πH_c³) = (2 + cosθ)/(1 − cosθ): cosθ = (Q − 2)/(Q + 1), computed as
/// θ = 2·arcsin√(3/(2(Q + 1))) (stable as θ → 0). Needs Q ≥ 1/2 (θ ≤ 180°).
///
/// # References
/// Seed Eq. 3-22, 3-23 (oil on glass: θ ≈ 3.7°).
///
/// ```
/// # use cohesion_forces::{ContactAngle, capillary::droplet::*};
/// let theta = ContactAngle::from_degrees(3.7).unwrap();
/// let v = 2.0 * sessile_cap_volume_m3(10e-9, theta).unwrap();
/// let back = contact_angle_from_jump_in(v, 20e-9).unwrap();
/// assert!((back.degrees() - 3.7).abs() < 1e-9);
/// ```
pub fn contact_angle_from_jump_in(volume_m3: f64, jump_in_distance_m: f64) -> Result<ContactAngle> {
    let v = check::positive("volume_m3", volume_m3)?;
    let hc = check::positive("jump_in_distance_m", jump_in_distance_m)?;
    angle_from_q(12.0 * v / (PI * hc.powi(3)))
}

fn angle_from_q(q: f64) -> Result<ContactAngle> {
    if !(q.is_finite() && q >= 0.5) {
        return Err(ForceError::OutsideDomain {
            model: "jump-in contact angle",
            reason: format!(
                "12V/(pi Hc^3) = {q} must be finite and >= 0.5: the volume is too small for caps \
                 that meet at this distance"
            ),
        });
    }
    let s = (1.5 / (q + 1.0)).sqrt().min(1.0);
    ContactAngle::from_radians(2.0 * s.asin())
}

/// A log–log fit of bridge volume against jump-in distance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JumpInFit {
    /// Contact angle from the fit with the slope fixed at 3 (spherical caps).
    pub contact_angle: ContactAngle,
    /// Slope of the free log–log fit (3 for caps of one contact angle).
    pub free_slope: f64,
    /// Root-mean-square residual of ln V about the slope-3 line.
    pub rms_log_residual: f64,
}

/// Contact angle from several (jump-in distance, volume) points by a log–log fit.
///
/// # Formula
/// ln V = 3 ln H_c + b fitted by least squares (b = mean of ln V − 3 ln H_c), then
/// Q = 12e^b/π as in [`contact_angle_from_jump_in`]; the free slope is reported as a check.
///
/// # References
/// Seed Eq. 3-23 and its Figure 3-x (θ = 3.7° for oil on glass).
///
/// ```
/// # use cohesion_forces::{ContactAngle, capillary::droplet::*};
/// let theta = ContactAngle::from_degrees(20.0).unwrap();
/// let pts: Vec<(f64, f64)> = [10e-9, 20e-9, 40e-9].iter()
///     .map(|&hc| (hc, 2.0 * sessile_cap_volume_m3(hc / 2.0, theta).unwrap())).collect();
/// let fit = fit_contact_angle_from_jump_ins(&pts).unwrap();
/// assert!((fit.contact_angle.degrees() - 20.0).abs() < 1e-9 && (fit.free_slope - 3.0).abs() < 1e-9);
/// ```
pub fn fit_contact_angle_from_jump_ins(points: &[(f64, f64)]) -> Result<JumpInFit> {
    if points.len() < 2 {
        return Err(ForceError::OutsideDomain {
            model: "jump-in fit",
            reason: format!(
                "needs at least 2 (jump-in distance, volume) points, got {}",
                points.len()
            ),
        });
    }
    let mut logs = Vec::with_capacity(points.len());
    for &(hc, v) in points {
        let hc = check::positive("jump_in_distance_m", hc)?;
        let v = check::positive("volume_m3", v)?;
        logs.push((hc.ln(), v.ln()));
    }
    let n = logs.len() as f64;
    let b = logs.iter().map(|(x, y)| y - 3.0 * x).sum::<f64>() / n;
    let mean_x = logs.iter().map(|p| p.0).sum::<f64>() / n;
    let mean_y = logs.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = logs.iter().map(|p| (p.0 - mean_x).powi(2)).sum();
    let sxy: f64 = logs.iter().map(|p| (p.0 - mean_x) * (p.1 - mean_y)).sum();
    if !(sxx > 0.0) {
        return Err(ForceError::OutsideDomain {
            model: "jump-in fit",
            reason: "all jump-in distances are equal: the slope is undefined".into(),
        });
    }
    let rms = (logs
        .iter()
        .map(|(x, y)| (y - 3.0 * x - b).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    Ok(JumpInFit {
        contact_angle: angle_from_q(12.0 * b.exp() / PI)?,
        free_slope: sxy / sxx,
        rms_log_residual: rms,
    })
}
