//! Two flat parallel plates (half-spaces).

use super::VdwInteraction;
use super::hamaker::check_hamaker;
use crate::error::{Result, check};
use core::f64::consts::PI;

/// Non-retarded van der Waals interaction of two half-spaces, per unit area.
///
/// # Formula
/// W = −A/(12πH²) (J/m²), F = A/(6πH³) (Pa, attractive positive). Exact for the pairwise
/// (Hamaker) model at every H > 0; there is no separate "full" form.
///
/// # References
/// Israelachvili, *Intermolecular and Surface Forces*, Table 13.1 (3rd ed.); seed Table 3-1.
///
/// ```
/// # use cohesion_forces::vdw::plates::plate_plate;
/// let w = plate_plate(1e-19, 1e-9).unwrap();
/// assert!((w.force_n - 1e-19 / (6.0 * std::f64::consts::PI * 1e-27)).abs() < 1e-6 * w.force_n);
/// ```
pub fn plate_plate(hamaker_j: f64, separation_m: f64) -> Result<VdwInteraction> {
    let a = check_hamaker(hamaker_j)?;
    let h = check::positive("separation_m", separation_m)?;
    let inv = 1.0 / h;
    let energy_j = -a / (12.0 * PI) * inv * inv;
    let force_n = a / (6.0 * PI) * inv * inv * inv;
    VdwInteraction::checked("plate-plate", force_n, energy_j)
}
