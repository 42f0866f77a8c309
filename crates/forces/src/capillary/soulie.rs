//! Soulié, Cherblanc, El Youssoufi & Saix (2006): a fitted closed form of the capillary force
//! between two unequal spheres. It is the capillary part of LIGGGHTS' `easo/capillary/viscous`
//! cohesion model, so a DEM run with that model and `cohesion force capillary --model soulie`
//! compute the same law (docs/liggghts.md sets them side by side).

use super::{Bridge, CapillaryForce, CapillaryModel, check_separation};
use crate::error::{ForceError, Result};
use core::f64::consts::PI;

/// The Soulié et al. fit, with Lian's rupture distance (as LIGGGHTS uses it). Two spheres only:
/// the fit scales with √(R₁R₂), which has no sphere–plane limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Soulie;

/// The coefficients (a, b, c) of the fit at V* = V/R₂³ (R₂ the larger radius) and θ (rad).
///
/// # Formula
/// a = −1.1 V*^(−0.53), b = (−0.148 ln V* − 0.96) θ² − 0.0082 ln V* + 0.48,
/// c = 0.0018 ln V* + 0.078.
///
/// # References
/// C. Soulié, F. Cherblanc, M. S. El Youssoufi, C. Saix, Int. J. Numer. Anal. Meth. Geomech. 30
/// (2006) 213–228, Eqs. 13–14.
///
/// ```
/// # use cohesion_forces::capillary::soulie::soulie_coefficients;
/// let (a, b, c) = soulie_coefficients(1e-3, 0.0);
/// assert!((c - (0.0018 * (1e-3f64).ln() + 0.078)).abs() < 1e-15);
/// assert!(a < 0.0 && b > 0.0);
/// ```
pub fn soulie_coefficients(volume_ratio: f64, theta_rad: f64) -> (f64, f64, f64) {
    let l = volume_ratio.ln();
    let a = -1.1 * volume_ratio.powf(-0.53);
    let b = (-0.148 * l - 0.96) * theta_rad * theta_rad - 0.0082 * l + 0.48;
    let c = 0.0018 * l + 0.078;
    (a, b, c)
}

impl Soulie {
    /// (R₁, R₂ the larger radius, V* = V/R₂³) of a two-sphere bridge; refuses a plane and two
    /// contact angles.
    fn radii(&self, bridge: &Bridge) -> Result<(f64, f64, f64)> {
        bridge.require_one_contact_angle("soulie")?;
        match bridge.geometry() {
            crate::Geometry::SphereSphere { r1_m, r2_m } if r2_m.is_finite() => {
                let (small, large) = if r1_m <= r2_m {
                    (r1_m, r2_m)
                } else {
                    (r2_m, r1_m)
                };
                Ok((small, large, bridge.volume_m3() / large.powi(3)))
            }
            _ => Err(ForceError::OutsideDomain {
                model: "soulie",
                reason: "the fit is for two spheres (it scales with sqrt(R1 R2), which has no sphere-plane limit); use young-laplace or willett".into(),
            }),
        }
    }
}

impl CapillaryModel for Soulie {
    fn name(&self) -> &'static str {
        "soulie"
    }

    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64> {
        self.radii(bridge)?;
        super::rupture::lian_rupture_distance_m(bridge.volume_m3(), bridge.contact_angle())
    }

    /// # Formula
    /// F = πγ√(R₁R₂)·[c + exp(a·D/R₂ + b)] up to Lian's rupture distance (1 + θ/2)V^(1/3), 0
    /// beyond; D the gap, R₂ the larger radius, a, b, c from [`soulie_coefficients`]. The
    /// half-filling angle is the small-bridge estimate of the contact (not part of the fit).
    ///
    /// # References
    /// Soulié et al. (2006), Eqs. 13–14; G. Lian, C. Thornton, M. J. Adams, J. Colloid
    /// Interface Sci. 161 (1993) 138 (rupture distance).
    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce> {
        let h = check_separation(separation_m)?;
        let (r1, r2, v) = self.radii(bridge)?;
        let theta = bridge.contact_angle().radians();
        if bridge.beyond_lian_rupture(h) {
            return Ok(CapillaryForce::RUPTURED);
        }
        let (a, b, c) = soulie_coefficients(v, theta);
        let force_n =
            PI * bridge.surface_tension_n_m() * (r1 * r2).sqrt() * (c + (a * h / r2 + b).exp());
        let r_star = bridge.geometry().harmonic_radius_m();
        let v_star = bridge.volume_m3() / r_star.powi(3);
        let alpha = (2.0 * v_star / PI).sqrt().sqrt().min(1.0).asin();
        Ok(CapillaryForce {
            force_n: crate::error::check::finite_result("soulie", force_n)?,
            half_filling_angle_rad: alpha,
            ruptured: false,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{ContactAngle, Geometry};

    fn bridge(r1: f64, r2: f64, v: f64, theta_deg: f64) -> Bridge {
        let angle = ContactAngle::from_degrees(theta_deg).unwrap_or_else(|_| unreachable!());
        Geometry::sphere_sphere(r1, r2)
            .and_then(|g| Bridge::new(g, v, angle, 0.072))
            .unwrap_or_else(|e| unreachable!("{e}"))
    }

    #[test]
    fn the_fit_at_a_point_is_the_published_formula_evaluated_independently() {
        // Written out term by term (mpmath agrees to 1e-16 on these inputs).
        let (r1, r2, v, gamma, d): (f64, f64, f64, f64, f64) = (10e-6, 20e-6, 1e-16, 0.072, 1e-7);
        let theta = 20f64.to_radians();
        let vs = v / (r2 * r2 * r2);
        let a = -1.1 * vs.powf(-0.53);
        let b = (-0.148 * vs.ln() - 0.96) * theta * theta - 0.0082 * vs.ln() + 0.48;
        let c = 0.0018 * vs.ln() + 0.078;
        let expected = PI * gamma * (r1 * r2).sqrt() * (c + (a * d / r2 + b).exp());
        let f = Soulie
            .force(&bridge(r1, r2, v, 20.0), d)
            .unwrap_or_else(|e| unreachable!("{e}"));
        assert!(
            (f.force_n / expected - 1.0).abs() < 1e-14,
            "{} {expected}",
            f.force_n
        );
        // Symmetric in the order of the radii.
        let g = Soulie
            .force(&bridge(r2, r1, v, 20.0), d)
            .unwrap_or_else(|e| unreachable!("{e}"));
        assert_eq!(f.force_n, g.force_n);
    }

    #[test]
    fn it_falls_with_the_gap_and_ends_at_lian_rupture() {
        let b = bridge(25e-6, 25e-6, 1e-16, 10.0);
        let s = Soulie
            .rupture_distance_m(&b)
            .unwrap_or_else(|e| unreachable!("{e}"));
        let mut last = f64::INFINITY;
        for k in 0..=20 {
            let f = Soulie
                .force(&b, s * k as f64 / 20.0)
                .unwrap_or_else(|e| unreachable!("{e}"));
            assert!(f.force_n < last && f.force_n > 0.0);
            last = f.force_n;
        }
        assert!(Soulie.force(&b, s * 1.001).is_ok_and(|f| f.ruptured));
    }

    #[test]
    fn a_plane_is_refused() {
        let angle = ContactAngle::from_degrees(0.0).unwrap_or_else(|_| unreachable!());
        let b = Geometry::sphere_plane(1e-5)
            .and_then(|g| Bridge::new(g, 1e-17, angle, 0.072))
            .unwrap_or_else(|e| unreachable!("{e}"));
        let e = Soulie.force(&b, 0.0).unwrap_err().to_string();
        assert!(e.contains("two spheres"), "{e}");
    }
}
