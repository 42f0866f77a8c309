//! Work of separation: the energy a bridge takes with it when it ruptures.

use super::{Bridge, CapillaryModel};
use crate::error::{ForceError, Result};
use crate::numeric::quadrature::integrate;

/// Work of separation of a bridge and how it was computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorkOfSeparation {
    /// E = ∫₀^{S_c} F dH (J).
    pub work_j: f64,
    /// Estimated absolute quadrature error (J).
    pub abs_error_j: f64,
    /// The rupture distance S_c used as upper limit (m).
    pub rupture_distance_m: f64,
}

/// Work to pull a bridge from contact to rupture.
///
/// # Formula
/// E = ∫₀^{S_c} F(H) dH, by adaptive Gauss–Kronrod quadrature (relative tolerance 1e-10) of the
/// model's force; S_c is the model's rupture distance. For the Kelvin meniscus
/// F = 2πγR*(cosθ − H/(2r)) this is E = 2πγR*·r·cos²θ exactly.
///
/// # References
/// Seed §2.6 and ch. 5 (the energy, not the peak force, controls flow); G. Lian et al., J.
/// Colloid Interface Sci. 161 (1993) 138.
///
/// ```
/// # use cohesion_forces::{Bridge, Geometry, ContactAngle};
/// # use cohesion_forces::capillary::{kelvin_meniscus::KelvinMeniscus, work::work_of_separation};
/// let b = Bridge::new(Geometry::sphere_plane(10e-6).unwrap(), 0.0,
///     ContactAngle::from_degrees(30.0).unwrap(), 0.0728).unwrap();
/// let w = work_of_separation(&KelvinMeniscus::new(1e-9).unwrap(), &b).unwrap();
/// let exact = 4.0 * std::f64::consts::PI * 0.0728 * 10e-6 * 1e-9 * 0.75;
/// assert!((w.work_j / exact - 1.0).abs() < 1e-10);
/// ```
pub fn work_of_separation(model: &dyn CapillaryModel, bridge: &Bridge) -> Result<WorkOfSeparation> {
    let rupture = model.rupture_distance_m(bridge)?;
    let mut failure: Option<ForceError> = None;
    let integrand = |h: f64| match model.force(bridge, h) {
        Ok(f) => f.force_n,
        Err(e) => {
            failure.get_or_insert(e);
            0.0
        }
    };
    let q = integrate("work of separation", integrand, 0.0, rupture, 0.0, 1e-10)?;
    if let Some(e) = failure {
        return Err(e);
    }
    Ok(WorkOfSeparation {
        work_j: q.value,
        abs_error_j: q.abs_error,
        rupture_distance_m: rupture,
    })
}
