//! Willett, Adams, Johnson & Seville (2000): closed-form fits to exact Young–Laplace bridges.

use super::{Bridge, CapillaryForce, CapillaryModel, check_separation};
use crate::error::{ForceError, Result};
use core::f64::consts::PI;

/// Lower end of the fitted volume range V* = V/R*³.
pub const WILLETT_MIN_VOLUME: f64 = 1e-5;
/// Upper end of the fitted volume range.
pub const WILLETT_MAX_VOLUME: f64 = 0.1;
/// Largest fitted contact angle (rad, 50°).
pub const WILLETT_MAX_ANGLE_RAD: f64 = 50.0 * PI / 180.0;

/// Which Willett form.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WillettForm {
    /// The full fit (their Eq. A1).
    Full,
    /// The simple form F = 2πγR*cosθ/(1 + 2.1S⁺ + 10S⁺²).
    Simple,
}

/// The Willett et al. model with its own rupture distance; refuses outside the fitted range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Willett {
    form: WillettForm,
}

impl Willett {
    /// The model in the given form.
    pub fn new(form: WillettForm) -> Self {
        Self { form }
    }
}

/// Dimensionless force F* = F/(2πγR*) of the full fit.
///
/// # Formula
/// With V* = V/R*³, L = ln V*, S⁺ = (S/2)√(R*/V) (S the full gap) and θ in radians:
/// ln F* = f₁ − f₂·exp(f₃ ln S⁺ + f₄(ln S⁺)²) (S = 0: F* = exp f₁), where
/// f₁ = (−0.44507 + 0.050832θ − 1.1466θ²) + (−0.1119 − 0.000411θ − 0.1490θ²)L
///      + (−0.012101 − 0.0036456θ − 0.01255θ²)L² + (−0.0005 − 0.0003505θ − 0.00029076θ²)L³,
/// f₂ = (1.9222 − 0.57473θ − 1.2918θ²) + (−0.0668 − 0.1201θ − 0.22574θ²)L
///      + (−0.0013375 − 0.0068988θ − 0.01137θ²)L²,
/// f₃ = (1.268 − 0.01396θ − 0.23566θ²) + (0.198 + 0.092θ − 0.06418θ²)L
///      + (0.02232 + 0.02238θ − 0.009853θ²)L² + (0.0008585 + 0.001318θ − 0.00053θ²)L³,
/// f₄ = (−0.010703 + 0.073776θ − 0.34742θ²) + (0.03345 + 0.04543θ − 0.09056θ²)L
///      + (0.0018574 + 0.004456θ − 0.006257θ²)L².
/// Fitted for 1e-5 ≤ V* ≤ 0.1 and θ ≤ 50°; outside, the cubic in L diverges, so the caller must
/// refuse (see [`Willett`]).
///
/// # References
/// C. D. Willett, M. J. Adams, S. A. Johnson, J. P. K. Seville, Langmuir 16 (2000) 9396,
/// Appendix Eq. A1; physics.md §2.7.
///
/// ```
/// # use cohesion_forces::capillary::willett::willett_full_force_ratio;
/// // Small perfectly wetting bridge at contact: close to the Derjaguin value 1.
/// let f = willett_full_force_ratio(1e-3, 0.0, 0.0);
/// assert!(f > 0.9 && f < 1.0);
/// ```
pub fn willett_full_force_ratio(reduced_volume: f64, theta_rad: f64, s_plus: f64) -> f64 {
    let t = theta_rad;
    let t2 = t * t;
    let l = reduced_volume.ln();
    let (l2, l3) = (l * l, l * l * l);
    let f1 = (-0.44507 + 0.050832 * t - 1.1466 * t2)
        + (-0.1119 - 0.000411 * t - 0.1490 * t2) * l
        + (-0.012101 - 0.0036456 * t - 0.01255 * t2) * l2
        + (-0.0005 - 0.0003505 * t - 0.00029076 * t2) * l3;
    if s_plus == 0.0 {
        return f1.exp();
    }
    let f2 = (1.9222 - 0.57473 * t - 1.2918 * t2)
        + (-0.0668 - 0.1201 * t - 0.22574 * t2) * l
        + (-0.0013375 - 0.0068988 * t - 0.01137 * t2) * l2;
    let f3 = (1.268 - 0.01396 * t - 0.23566 * t2)
        + (0.198 + 0.092 * t - 0.06418 * t2) * l
        + (0.02232 + 0.02238 * t - 0.009853 * t2) * l2
        + (0.0008585 + 0.001318 * t - 0.00053 * t2) * l3;
    let f4 = (-0.010703 + 0.073776 * t - 0.34742 * t2)
        + (0.03345 + 0.04543 * t - 0.09056 * t2) * l
        + (0.0018574 + 0.004456 * t - 0.006257 * t2) * l2;
    let ls = s_plus.ln();
    (f1 - f2 * (f3 * ls + f4 * ls * ls).exp()).exp()
}

/// Willett's rupture distance.
///
/// # Formula
/// S_c = R*(1 + θ/2)(V*^{1/3} + 0.1V*^{2/3}), V* = V/R*³.
///
/// # References
/// Willett et al., Langmuir 16 (2000) 9396; physics.md §2.7.
///
/// ```
/// # use cohesion_forces::capillary::willett::willett_rupture_distance_m;
/// let s = willett_rupture_distance_m(1.0, 1e-3, 0.0);
/// assert!((s - (0.1 + 0.1 * 0.01)).abs() < 1e-15);
/// ```
pub fn willett_rupture_distance_m(harmonic_radius_m: f64, volume_m3: f64, theta_rad: f64) -> f64 {
    let v = volume_m3 / harmonic_radius_m.powi(3);
    harmonic_radius_m * (1.0 + 0.5 * theta_rad) * (v.cbrt() + 0.1 * v.cbrt().powi(2))
}

impl Willett {
    fn check(&self, bridge: &Bridge) -> Result<(f64, f64)> {
        let r_star = bridge.geometry().harmonic_radius_m();
        let v = bridge.volume_m3() / r_star.powi(3);
        let theta = bridge.contact_angle().radians();
        if !(WILLETT_MIN_VOLUME..=WILLETT_MAX_VOLUME).contains(&v) || theta > WILLETT_MAX_ANGLE_RAD
        {
            return Err(ForceError::OutsideDomain {
                model: "willett",
                reason: format!(
                    "V/R*^3 = {v:.3e} and theta = {:.1} deg: fitted only for 1e-5 <= V/R*^3 <= 0.1 and theta <= 50 deg (refused, not extrapolated; use young-laplace)",
                    theta.to_degrees()
                ),
            });
        }
        Ok((r_star, v))
    }
}

impl CapillaryModel for Willett {
    fn name(&self) -> &'static str {
        match self.form {
            WillettForm::Full => "willett",
            WillettForm::Simple => "willett-simple",
        }
    }

    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64> {
        bridge.require_one_contact_angle(self.name())?;
        let (r_star, _) = self.check(bridge)?;
        Ok(willett_rupture_distance_m(
            r_star,
            bridge.volume_m3(),
            bridge.contact_angle().radians(),
        ))
    }

    /// # Formula
    /// F = 2πγR*·F*, F* from the full fit or the simple form 1/(1 + 2.1S⁺ + 10S⁺²) (times cosθ).
    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce> {
        bridge.require_one_contact_angle(self.name())?;
        let h = check_separation(separation_m)?;
        let (r_star, v) = self.check(bridge)?;
        let theta = bridge.contact_angle();
        if h > willett_rupture_distance_m(r_star, bridge.volume_m3(), theta.radians()) {
            return Ok(CapillaryForce::RUPTURED);
        }
        let s_plus = 0.5 * h * (r_star / bridge.volume_m3()).sqrt();
        let ratio = match self.form {
            WillettForm::Full => willett_full_force_ratio(v, theta.radians(), s_plus),
            WillettForm::Simple => theta.cos() / (1.0 + 2.1 * s_plus + 10.0 * s_plus * s_plus),
        };
        let force_n = 2.0 * PI * bridge.surface_tension_n_m() * r_star * ratio;
        // Half-filling angle from the small-bridge contact radius (not part of the fit).
        let alpha = (2.0 * v / PI).sqrt().sqrt().min(1.0).asin();
        Ok(CapillaryForce {
            force_n: crate::error::check::finite_result("willett", force_n)?,
            half_filling_angle_rad: alpha,
            ruptured: false,
        })
    }
}
