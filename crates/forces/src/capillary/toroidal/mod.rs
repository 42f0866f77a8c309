//! The toroidal (circular-meridian) approximation of a pendular bridge, with the force taken at
//! the gorge (neck) or at the contact line (boundary).
//!
//! [`meridian`] gives the circle through the contact lines at a filling angle (its volume from
//! the closed-form [`moments`]), [`filling_angle`] the angle that holds the bridge's volume.

mod filling_angle;
mod meridian;
mod moments;

use super::rupture::lian_rupture_distance_m;
use super::{Bridge, CapillaryForce, CapillaryModel, check_separation};
use crate::angle::ContactAngle;
use crate::error::{ForceError, Result};
use crate::geometry::Geometry;
use core::f64::consts::PI;
use filling_angle::filling_angle;
use meridian::{Frame, NoShape};

/// Where the toroidal force is evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ToroidalForce {
    /// At the neck: F = πγr_n(1 + r_n/ρ).
    Gorge,
    /// At the contact line: F = 2πγR sinβ sin(β + θ) − πR² sin²β Δp.
    Boundary,
}

/// The toroidal model (rupture distance: Lian's).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Toroidal {
    at: ToroidalForce,
}

impl Toroidal {
    /// The model with the force taken at `at`.
    pub fn new(at: ToroidalForce) -> Self {
        Self { at }
    }
}

/// Geometry of a toroidal bridge at filling angle β.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToroidalShape {
    /// Meridian (circle) radius ρ (m).
    pub meridian_radius_m: f64,
    /// Neck radius r_n (m).
    pub neck_radius_m: f64,
    /// Liquid volume (m³).
    pub volume_m3: f64,
}

/// The circular meridian through the contact lines at filling angle β.
///
/// # Formula
/// Spheres (R → R* for unequal radii): ρ = (H/2 + R(1 − cosβ))/cos(β + θ);
/// sphere–plane: ρ = (H + R(1 − cosβ))/(cosθ + cos(β + θ)); r_n = R sinβ − ρ(1 − sin(β + θ)).
/// Volume: π∫(a − √(ρ² − u²))² du over the meridian, a = r_n + ρ, minus the spherical cap(s)
/// πh²(3R − h)/3, h = R(1 − cosβ). With u = ρ sinψ the integrand is (r_n + 2ρ sin²(ψ/2))² ρ cosψ,
/// whose integral is a sum of three positive moments of the meridian ([`moments`]'s closed
/// forms, and their series where the meridian straightens, β + θ → 90°, ρ → ∞, and the expanded
/// antiderivative loses every digit), over ψ from −(90° − β − θ) (or −(90° − θ) on the plane)
/// to 90° − β − θ.
///
/// # Errors
/// [`ForceError::OutsideDomain`] where no circular meridian meets both solids at this filling
/// angle, or where it crosses the axis (no neck).
///
/// # References
/// R. A. Fisher, J. Agric. Sci. 16 (1926) 492; G. Lian, C. Thornton, M. J. Adams, J. Colloid
/// Interface Sci. 161 (1993) 138; physics.md §2.7.
///
/// ```
/// # use cohesion_forces::{Geometry, ContactAngle, capillary::toroidal::toroidal_shape};
/// let s = toroidal_shape(Geometry::sphere_sphere(1.0, 1.0).unwrap(), ContactAngle::ZERO, 0.1, 0.0).unwrap();
/// assert!(s.neck_radius_m > 0.0 && s.neck_radius_m < 0.1f64.sin());
/// ```
pub fn toroidal_shape(
    geometry: Geometry,
    theta: ContactAngle,
    beta: f64,
    separation_m: f64,
) -> Result<ToroidalShape> {
    let m = Frame::new(geometry, theta, separation_m)
        .at(beta)
        .map_err(|why| ForceError::OutsideDomain {
            model: "toroidal",
            reason: match why {
                NoShape::NoMeridian => "no circular meridian at this filling angle",
                NoShape::NoNeck => "the circular meridian crosses the axis (no neck)",
            }
            .into(),
        })?;
    Ok(ToroidalShape {
        meridian_radius_m: m.rho_m,
        neck_radius_m: m.neck_m,
        volume_m3: m.volume_m3,
    })
}

impl CapillaryModel for Toroidal {
    fn name(&self) -> &'static str {
        match self.at {
            ToroidalForce::Gorge => "toroidal",
            ToroidalForce::Boundary => "toroidal-boundary",
        }
    }

    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64> {
        bridge.require_one_contact_angle(self.name())?;
        lian_rupture_distance_m(bridge.volume_m3(), bridge.contact_angle())
    }

    /// # Formula
    /// Gorge: F = πγr_n(1 + r_n/ρ); boundary: F = 2πγR sinβ sin(β + θ) − πR² sin²β·γ(1/r_n − 1/ρ).
    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce> {
        bridge.require_one_contact_angle(self.name())?;
        let h = check_separation(separation_m)?;
        if bridge.beyond_lian_rupture(h) || bridge.volume_m3() == 0.0 {
            return Ok(CapillaryForce::RUPTURED);
        }
        if !(bridge.contact_angle().cos() > 0.0) {
            return Err(ForceError::OutsideDomain {
                model: "toroidal",
                reason: "contact angle >= 90 degrees".into(),
            });
        }
        let frame = Frame::new(bridge.geometry(), bridge.contact_angle(), h);
        let (beta, m) = filling_angle(&frame, bridge.volume_m3())?;
        let gamma = bridge.surface_tension_n_m();
        let (rho, rn) = (m.rho_m, m.neck_m);
        let force_n = match self.at {
            ToroidalForce::Gorge => PI * gamma * rn * (1.0 + rn / rho),
            ToroidalForce::Boundary => {
                let contact = frame.radius_m * m.sin_beta;
                let dp = gamma * (1.0 / rn - 1.0 / rho);
                2.0 * PI * gamma * contact * m.sin_beta_plus_theta - PI * contact * contact * dp
            }
        };
        Ok(CapillaryForce {
            force_n: crate::error::check::finite_result("toroidal", force_n)?,
            half_filling_angle_rad: beta,
            ruptured: false,
        })
    }
}
