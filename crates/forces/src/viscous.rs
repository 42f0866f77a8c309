//! Viscous (lubrication) force of the bridge liquid.

use crate::error::{Result, check};
use crate::geometry::Geometry;
use core::f64::consts::PI;

/// Reynolds lubrication force of a liquid film between two bodies moving along their line of
/// centres.
///
/// # Formula
/// F_v = 6πη R_eff² v/H, R_eff = R (sphere–plane) or R₁R₂/(R₁+R₂) (two spheres).
/// `speed_m_s` > 0 is separation: the film resists it, so the force is attractive (positive);
/// approach (v < 0) gives a repulsive, negative force. Valid for H ≪ R_eff, a fully flooded gap
/// and low Reynolds number; it diverges at contact, so H must be > 0.
///
/// # References
/// O. Reynolds, Phil. Trans. R. Soc. 177 (1886) 157; G. Lian, M. J. Adams, C. Thornton, J. Fluid
/// Mech. 311 (1996) 141; seed §2.8.
///
/// ```
/// # use cohesion_forces::{Geometry, viscous::viscous_force_n};
/// let g = Geometry::sphere_sphere(25e-6, 25e-6).unwrap();
/// let f = viscous_force_n(g, 5e-3, 50e-6, 1e-9).unwrap();
/// let r = 12.5e-6;
/// assert!((f - 6.0 * std::f64::consts::PI * 5e-3 * r * r * 50e-6 / 1e-9).abs() < 1e-12 * f);
/// ```
pub fn viscous_force_n(
    geometry: Geometry,
    viscosity_pa_s: f64,
    speed_m_s: f64,
    separation_m: f64,
) -> Result<f64> {
    let eta = check::non_negative("viscosity_pa_s", viscosity_pa_s)?;
    let v = check::finite("speed_m_s", speed_m_s)?;
    let h = check::positive("separation_m", separation_m)?;
    let r = geometry.reduced_radius_m();
    check::finite_result("viscous", 6.0 * PI * eta * r * (r / h) * v)
}
