//! Crossed and parallel cylinders (Derjaguin forms, H ≪ R).

use super::VdwInteraction;
use super::hamaker::check_hamaker;
use crate::error::{Result, check};
use crate::geometry::reduced_radius_m;
use core::f64::consts::SQRT_2;

/// Two cylinders crossed at right angles.
///
/// # Formula
/// W = −A√(R₁R₂)/(6H), F = A√(R₁R₂)/(6H²) (attractive positive), √(R₁R₂) taken as √R₁·√R₂.
/// Valid for H ≪ R₁, R₂ (Derjaguin); equal radii behave like a sphere of radius R on a plane.
///
/// # References
/// Israelachvili, *Intermolecular and Surface Forces*, Table 13.1; seed Table 3-1.
///
/// ```
/// # use cohesion_forces::vdw::cylinders::crossed_cylinders;
/// let w = crossed_cylinders(1e-19, 4e-6, 1e-6, 1e-9).unwrap();
/// assert!((w.energy_j + 1e-19 * 2e-6 / 6e-9).abs() < 1e-12 * w.energy_j.abs());
/// ```
pub fn crossed_cylinders(
    hamaker_j: f64,
    r1_m: f64,
    r2_m: f64,
    separation_m: f64,
) -> Result<VdwInteraction> {
    let a = check_hamaker(hamaker_j)?;
    let r1 = check::positive("r1_m", r1_m)?;
    let r2 = check::positive("r2_m", r2_m)?;
    let h = check::positive("separation_m", separation_m)?;
    let k = a / 6.0 * (r1.sqrt() * r2.sqrt() / h);
    VdwInteraction::checked("crossed-cylinders", k / h, -k)
}

/// Two parallel cylinders, per unit length.
///
/// # Formula
/// W = −(A/(12√2 H^{3/2}))·√(R₁R₂/(R₁+R₂)) (J/m), F = (A/(8√2 H^{5/2}))·√(R₁R₂/(R₁+R₂)) (N/m).
/// Valid for H ≪ R₁, R₂.
///
/// # References
/// Israelachvili, *Intermolecular and Surface Forces*, Table 13.1; seed Table 3-1.
///
/// ```
/// # use cohesion_forces::vdw::cylinders::parallel_cylinders;
/// let w = parallel_cylinders(1e-19, 1e-6, 1e-6, 1e-9).unwrap();
/// // F = -dW/dH: W ~ H^{-3/2} so F·H = (3/2)|W|.
/// assert!((w.force_n * 1e-9 / w.energy_j.abs() - 1.5).abs() < 1e-12);
/// ```
pub fn parallel_cylinders(
    hamaker_j: f64,
    r1_m: f64,
    r2_m: f64,
    separation_m: f64,
) -> Result<VdwInteraction> {
    let a = check_hamaker(hamaker_j)?;
    let r1 = check::positive("r1_m", r1_m)?;
    let r2 = check::positive("r2_m", r2_m)?;
    let h = check::positive("separation_m", separation_m)?;
    let root = (reduced_radius_m(r1, r2) / h).sqrt();
    let per_h = a / h * root; // A sqrt(Reff/H)/H
    let energy = -per_h / (12.0 * SQRT_2);
    let force = per_h / (8.0 * SQRT_2 * h);
    VdwInteraction::checked("parallel-cylinders", force, energy)
}
