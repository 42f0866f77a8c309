//! Meniscus of fixed Kelvin radius across a gap (condensed water): seed Eq. 3-6.

use super::{Bridge, CapillaryForce, CapillaryModel, check_separation};
use crate::angle::ContactAngle;
use crate::error::{Result, check};
use crate::geometry::Geometry;
use core::f64::consts::PI;

/// Capillary force of a condensed meniscus of Kelvin radius r across a gap H.
///
/// # Formula
/// F = 2πγR*(cosθ − H/(2r)) for H < 2r·cosθ, and 0 beyond, with R* the harmonic radius
/// (2R for sphere–plane, which is seed Eq. 3-6, F = 4πγR cosθ(1 − H/(2r cosθ))). The form
/// without division by cosθ stays exact as θ → 90°. Equal spheres follow by mirror symmetry
/// (a 90° contact angle on the mid-plane at half the gap). Valid for r ≪ R; H may be the
/// asperity height of a rough substrate. Written in terms of |r| (r_K itself is negative).
///
/// # References
/// J. N. Israelachvili, *Intermolecular and Surface Forces*, §17.7; seed Eq. 3-6.
///
/// ```
/// # use cohesion_forces::{Geometry, ContactAngle};
/// # use cohesion_forces::capillary::kelvin_meniscus::kelvin_meniscus_force_n;
/// let g = Geometry::sphere_plane(10e-6).unwrap();
/// let theta = ContactAngle::from_degrees(0.0).unwrap();
/// let f0 = kelvin_meniscus_force_n(g, 0.0728, theta, 1e-9, 0.0).unwrap();
/// assert!((f0 - 4.0 * std::f64::consts::PI * 0.0728 * 10e-6).abs() < 1e-18);
/// assert_eq!(kelvin_meniscus_force_n(g, 0.0728, theta, 1e-9, 2e-9).unwrap(), 0.0);
/// ```
pub fn kelvin_meniscus_force_n(
    geometry: Geometry,
    surface_tension_n_m: f64,
    contact_angle: ContactAngle,
    kelvin_radius_abs_m: f64,
    separation_m: f64,
) -> Result<f64> {
    let gamma = check::positive("surface_tension_n_m", surface_tension_n_m)?;
    let r = check::positive("kelvin_radius_m", kelvin_radius_abs_m)?;
    let h = check_separation(separation_m)?;
    let reach = contact_angle.cos() - h / (2.0 * r);
    if reach <= 0.0 {
        return Ok(0.0);
    }
    check::finite_result(
        "kelvin meniscus",
        2.0 * PI * gamma * geometry.harmonic_radius_m() * reach,
    )
}

/// Work to pull a Kelvin meniscus from a starting gap H_a to its rupture at 2r·cosθ.
///
/// # Formula
/// E = ∫_{H_a}^{2r cosθ} 2πγR*(cosθ − H/(2r)) dH = πγR*(2r cosθ − H_a)²/(2r) for
/// H_a < 2r cosθ, else 0. H_a = 0 for smooth solids, or the asperity height 1.82·rms of a rough
/// surface (the contact then starts at the asperity tops).
///
/// # References
/// Seed Eq. 3-6 integrated; J. N. Israelachvili, *Intermolecular and Surface Forces*, §17.7.
///
/// ```
/// # use cohesion_forces::{Geometry, ContactAngle};
/// # use cohesion_forces::capillary::kelvin_meniscus::kelvin_meniscus_work_j;
/// let g = Geometry::sphere_sphere(25e-6, 25e-6).unwrap();
/// let e = kelvin_meniscus_work_j(g, 0.0728, ContactAngle::ZERO, 1e-9, 0.0).unwrap();
/// assert!((e - 2.0 * std::f64::consts::PI * 0.0728 * 25e-6 * 1e-9).abs() < 1e-24);
/// ```
pub fn kelvin_meniscus_work_j(
    geometry: Geometry,
    surface_tension_n_m: f64,
    contact_angle: ContactAngle,
    kelvin_radius_abs_m: f64,
    start_separation_m: f64,
) -> Result<f64> {
    let gamma = check::positive("surface_tension_n_m", surface_tension_n_m)?;
    let r = check::positive("kelvin_radius_m", kelvin_radius_abs_m)?;
    let ha = check_separation(start_separation_m)?;
    let reach = 2.0 * r * contact_angle.cos() - ha;
    if reach <= 0.0 {
        return Ok(0.0);
    }
    check::finite_result(
        "kelvin meniscus work",
        PI * gamma * geometry.harmonic_radius_m() * (reach / r) * reach * 0.5,
    )
}

/// The Kelvin-meniscus law as a [`CapillaryModel`]; the bridge volume is not used (the
/// condensate exchanges liquid with the vapour and keeps its radius).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KelvinMeniscus {
    kelvin_radius_abs_m: f64,
}

impl KelvinMeniscus {
    /// A meniscus of radius |r_K| > 0 (m).
    pub fn new(kelvin_radius_abs_m: f64) -> Result<Self> {
        Ok(Self {
            kelvin_radius_abs_m: check::positive("kelvin_radius_m", kelvin_radius_abs_m)?,
        })
    }
}

impl CapillaryModel for KelvinMeniscus {
    fn name(&self) -> &'static str {
        "kelvin"
    }

    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64> {
        bridge.require_one_contact_angle(self.name())?;
        Ok((2.0 * self.kelvin_radius_abs_m * bridge.contact_angle().cos()).max(0.0))
    }

    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce> {
        bridge.require_one_contact_angle(self.name())?;
        let h = check_separation(separation_m)?;
        let rupture = self.rupture_distance_m(bridge)?;
        if h >= rupture {
            return Ok(CapillaryForce::RUPTURED);
        }
        let g = bridge.geometry();
        let force_n = kelvin_meniscus_force_n(
            g,
            bridge.surface_tension_n_m(),
            bridge.contact_angle(),
            self.kelvin_radius_abs_m,
            h,
        )?;
        // Contact-line radius x² ≈ 2 R_red (2r cosθ − H); α on the smaller sphere.
        let x = (2.0 * g.reduced_radius_m() * (rupture - h)).sqrt();
        let alpha = (x / g.smaller_radius_m()).min(1.0).asin();
        Ok(CapillaryForce {
            force_n,
            half_filling_angle_rad: alpha,
            ruptured: false,
        })
    }
}
