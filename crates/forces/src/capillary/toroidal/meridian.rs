//! The circular meridian through the contact lines at a filling angle β: its radius, neck,
//! volume and the volume's slope dV/dβ, at fixed solids, contact angle and gap.

use super::moments::moments;
use crate::angle::ContactAngle;
use crate::geometry::Geometry;
use core::f64::consts::{FRAC_PI_2, PI};

/// What stays fixed while the filling angle varies.
#[derive(Debug, Clone, Copy)]
pub(super) struct Frame {
    /// R (the sphere on a plane) or R* (the harmonic radius of two spheres) (m).
    pub(super) radius_m: f64,
    pub(super) plane: bool,
    pub(super) cos_theta: f64,
    /// 90° − θ: the meridian's ψ at the contact line for β = 0 (rad).
    pub(super) complement_rad: f64,
    /// sin and cos of (90° − θ)/2.
    half_complement: (f64, f64),
    /// The gap the meridian spans on each side of its neck's plane: H (plane), H/2 (spheres).
    pub(super) gap_share_m: f64,
    /// Fₖ(90° − θ): the moments of the plane's side (zero for two spheres: the meridian is
    /// symmetric there and its moments are twice the sphere side's).
    plane_moments: [f64; 3],
}

/// Why there is no toroidal bridge at a filling angle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum NoShape {
    /// ρ ≤ 0 or β + θ ≥ 90°: no circle meets both solids at their contact angles.
    NoMeridian,
    /// The circle crosses the axis: r_n ≤ 0.
    NoNeck,
}

/// The meridian at one filling angle.
#[derive(Debug, Clone, Copy)]
pub(super) struct Meridian {
    /// Meridian radius ρ (m).
    pub(super) rho_m: f64,
    /// Neck radius r_n (m).
    pub(super) neck_m: f64,
    /// sin β.
    pub(super) sin_beta: f64,
    /// cos β.
    cos_beta: f64,
    /// sin(β + θ) = cos ψ_b.
    pub(super) sin_beta_plus_theta: f64,
    /// sin ψ_b = cos(β + θ).
    sin_psi: f64,
    /// dρ/dβ, dr_n/dβ (m/rad).
    rho_slope_m: f64,
    neck_slope_m: f64,
    /// Liquid volume V (m³).
    pub(super) volume_m3: f64,
    /// dV/dβ (m³/rad).
    pub(super) slope_m3: f64,
}

impl Frame {
    /// The frame of a pair of solids at contact angle `theta` and gap `separation_m`.
    pub(super) fn new(geometry: Geometry, theta: ContactAngle, separation_m: f64) -> Self {
        let plane = geometry.is_plane();
        let radius_m = if plane {
            geometry.smaller_radius_m()
        } else {
            geometry.harmonic_radius_m()
        };
        let complement_rad = FRAC_PI_2 - theta.radians();
        // sin(90° − θ) = cos θ, cos(90° − θ) = sin θ.
        let plane_moments = if plane {
            moments(complement_rad, theta.cos(), theta.sin())
        } else {
            [0.0; 3]
        };
        Self {
            radius_m,
            plane,
            cos_theta: theta.cos(),
            complement_rad,
            half_complement: (0.5 * complement_rad).sin_cos(),
            gap_share_m: if plane {
                separation_m
            } else {
                0.5 * separation_m
            },
            plane_moments,
        }
    }

    /// The meridian at filling angle β (rad).
    ///
    /// # Formula
    /// h = R(1 − cos β) = 2R sin²(β/2), ψ_b = 90° − θ − β;
    /// ρ = (H/2 + h)/sin ψ_b (spheres), (H + h)/(cos θ + sin ψ_b) (plane);
    /// r_n = R sin β − 2ρ sin²(ψ_b/2);
    /// V = πρ[r_n²A₀ + 4r_nρA₁ + 4ρ²A₂] − n·πh²(3R − h)/3 with n caps and sides (2 or 1) and the
    /// moments Aₖ = 2Fₖ(ψ_b) (spheres) or Fₖ(ψ_b) + Fₖ(90° − θ) (plane) ([`moments`]).
    /// The slope follows by the chain rule with dψ_b/dβ = −1:
    /// ρ′ = (R sin β + ρ cos ψ_b)/d (d the denominator of ρ),
    /// r_n′ = R cos β − 2ρ′ sin²(ψ_b/2) + ρ sin ψ_b, dAₖ/dβ = −n sin²ᵏ(ψ_b/2) cos ψ_b, whose
    /// three terms in V′ sum to −n cos ψ_b (R sin β)², and d(caps)/dβ = n·πh(2R − h)R sin β.
    ///
    /// # Errors
    /// [`NoShape`] where no circular meridian with a neck exists.
    pub(super) fn at(&self, beta: f64) -> Result<Meridian, NoShape> {
        let r = self.radius_m;
        // One sine and cosine, of β/2, gives β's and, by the subtraction theorem, ψ_b/2's
        // (where ψ_b ≥ 1/4: the subtraction then loses at most a factor 8 of sin(ψ_b/2)'s digits;
        // a straighter meridian takes its own sine).
        let (s2, c2) = (0.5 * beta).sin_cos();
        let (sin_beta, cos_beta) = (2.0 * s2 * c2, (c2 - s2) * (c2 + s2));
        let h = 2.0 * r * s2 * s2;
        let psi_b = self.complement_rad - beta;
        let (sh, ch) = if psi_b >= 0.25 {
            let (sa, ca) = self.half_complement;
            (sa * c2 - ca * s2, ca * c2 + sa * s2)
        } else {
            (0.5 * psi_b).sin_cos()
        };
        let q = sh * sh;
        let (sin_b, cos_b) = (2.0 * sh * ch, (ch - sh) * (ch + sh));
        let denominator = if self.plane {
            self.cos_theta + sin_b
        } else {
            sin_b
        };
        let rho = (self.gap_share_m + h) / denominator;
        if !(rho > 0.0 && sin_b > 0.0) {
            return Err(NoShape::NoMeridian);
        }
        let neck = r * sin_beta - 2.0 * rho * q;
        if !(neck > 0.0) {
            return Err(NoShape::NoNeck);
        }
        let f = moments(psi_b, sin_b, cos_b);
        // Sides of the meridian, and spherical caps, below the neck's plane and above it.
        let sides = if self.plane { 1.0 } else { 2.0 };
        let a = if self.plane {
            [
                f[0] + self.plane_moments[0],
                f[1] + self.plane_moments[1],
                f[2] + self.plane_moments[2],
            ]
        } else {
            [2.0 * f[0], 2.0 * f[1], 2.0 * f[2]]
        };
        let body = neck * neck * a[0] + 4.0 * neck * rho * a[1] + 4.0 * rho * rho * a[2];
        let caps = sides * PI * h * h * (3.0 * r - h) / 3.0;
        let rho_slope = (r * sin_beta + rho * cos_b) / denominator;
        let neck_slope = r * cos_beta - 2.0 * rho_slope * q + rho * sin_b;
        let contact = r * sin_beta;
        let body_slope = 2.0 * neck * neck_slope * a[0]
            + 4.0 * (neck_slope * rho + neck * rho_slope) * a[1]
            + 8.0 * rho * rho_slope * a[2]
            - sides * cos_b * contact * contact;
        let caps_slope = sides * PI * h * (2.0 * r - h) * contact;
        Ok(Meridian {
            rho_m: rho,
            neck_m: neck,
            sin_beta,
            cos_beta,
            sin_beta_plus_theta: cos_b,
            sin_psi: sin_b,
            rho_slope_m: rho_slope,
            neck_slope_m: neck_slope,
            volume_m3: PI * rho * body - caps,
            slope_m3: PI * (rho_slope * body + rho * body_slope) - caps_slope,
        })
    }
}

impl Meridian {
    /// The meridian at β + `step` to first order: within ~step² of it, for the last step of a
    /// converged solve (|step| < 1e-7 β, so the error is below ~1e-14 relative).
    pub(super) fn moved(&self, step: f64) -> Self {
        Self {
            rho_m: self.rho_m + self.rho_slope_m * step,
            neck_m: self.neck_m + self.neck_slope_m * step,
            sin_beta: self.sin_beta + self.cos_beta * step,
            cos_beta: self.cos_beta - self.sin_beta * step,
            sin_beta_plus_theta: self.sin_beta_plus_theta + self.sin_psi * step,
            sin_psi: self.sin_psi - self.sin_beta_plus_theta * step,
            volume_m3: self.volume_m3 + self.slope_m3 * step,
            ..*self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_slope_is_the_derivative_of_the_volume() {
        for (geometry, deg, gap, beta) in [
            (Geometry::sphere_sphere(1.0, 1.0).unwrap(), 20.0, 0.05, 0.3),
            (Geometry::sphere_sphere(1.0, 3.0).unwrap(), 60.0, 0.0, 0.1),
            (Geometry::sphere_plane(1.0).unwrap(), 57.3, 0.01, 0.2),
            (Geometry::sphere_plane(1.0).unwrap(), 0.0, 0.0, 0.1),
            (Geometry::sphere_sphere(1.0, 1.0).unwrap(), 85.0, 0.02, 0.08),
        ] {
            let frame = Frame::new(geometry, ContactAngle::from_degrees(deg).unwrap(), gap);
            let m = frame.at(beta).unwrap();
            let e = 1e-6 * beta;
            let (up, down) = (frame.at(beta + e).unwrap(), frame.at(beta - e).unwrap());
            let central = (up.volume_m3 - down.volume_m3) / (2.0 * e);
            assert!(
                (m.slope_m3 / central - 1.0).abs() < 1e-7,
                "θ {deg} β {beta}: {} vs {central}",
                m.slope_m3
            );
        }
    }
}
