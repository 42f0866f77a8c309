//! The exact axisymmetric Young–Laplace bridge at fixed Laplace pressure: a volatile liquid
//! (water condensed at the Kelvin radius) whose menisci keep their mean curvature while the
//! volume follows the gap. The accuracy reference for the constant-radius closed forms
//! ([`super::kelvin_meniscus`], `laplace-constant-radius`).
//!
//! # Formula
//! The meridian equations, first integral and quadratures are those of the fixed-volume solver
//! ([`super::young_laplace`]): lengths in units of R₁ (the smaller sphere), P = Δp R₁/γ,
//! C = r cosφ − Pr²/2 = F/(2πγR₁) constant along the meridian. Here P is given: by a Kelvin radius,
//! P = R₁/r_K (Δp = γ/r_K, r_K < 0 for a concave condensate), or by the Laplace pressure of a
//! bridge of given volume at contact. For each filling angle β₁ on sphere 1, C follows from its
//! contact line (r₁ = sinβ₁, cosφ₁ = sin(θ + β₁)); the second contact line is the root nearest
//! the axis of r₂cosφ₂ − Pr₂²/2 = C: on a plane (cosφ₂ = sinθ) the closed form
//! r₂ = 2C/(sinθ + √(sin²θ − 2PC)), on a sphere of radius ρ = R₂/R₁ a bracketed root in β₂ (β₂ = β₁
//! for equal spheres). The gap H(β₁) = Δz − R₁(1 − cosβ₁) − R₂(1 − cosβ₂) and the volume
//! V(β₁) = π∫r²dz − caps are quadratures. The family runs from contact (H = 0, largest β₁) to a
//! fold at the rupture distance (the largest H with a solution); forces are taken on the thick-neck
//! branch between them, where H decreases monotonically with β₁.
//!
//! Limits (tested): as r_K/R → 0 the force tends to the Derjaguin form of a plate–plate meniscus,
//! F = 2πγR*(cosθ − H/(2|r_K|)) with rupture at 2|r_K|cosθ (seed Eq. 3-6), the force error falling
//! as (|r_K|/R*)^½ (≈ −0.55 (|r_K|/R*)^½ at contact for θ = 0) and the rupture-distance error as
//! (|r_K|/R)^⅓; every fixed-volume bridge near contact lies on the constant-pressure family of its
//! own pressure, with the same force and volume (to 1e-9).
//!
//! Domain: 0 ≤ θ < 90° (the same on both solids), meridians without overhang, attractive bridges
//! (C > 0). Outside it, a typed error.
//!
//! # References
//! Physics.md §2.1 and §2.7; F. M. Orr, L. E. Scriven, A. P. Rivas, J. Fluid Mech. 67 (1975)
//! 723; J. N. Israelachvili, *Intermolecular and Surface Forces*, §17.7 (Kelvin menisci).
//!
//! ```
//! # use cohesion_forces::{ContactAngle, Geometry};
//! # use cohesion_forces::capillary::young_laplace_pressure::ConstantPressureFamily;
//! // Water at 50 % RH (|r_K| = 0.78 nm) between a 10 µm sphere and a plate, θ = 0.
//! let g = Geometry::sphere_plane(10e-6)?;
//! let f = ConstantPressureFamily::from_kelvin_radius(g, ContactAngle::from_degrees(0.0)?, -0.78e-9)?;
//! let f0 = f.force_n(0.0728, 0.0)?;
//! let eq_3_6 = 4.0 * std::f64::consts::PI * 0.0728 * 10e-6;
//! // Seed Eq. 3-6 (the Derjaguin limit) is 0.35 % high here: the error is 0.55·√(|r_K|/R*) ...
//! assert!((f0 / eq_3_6 - 1.0 + 0.0035).abs() < 2e-4);
//! // ... and the meniscus breaks 4 % short of Eq. 3-6's 2|r_K| cos θ (error ∝ (|r_K|/R)^⅓).
//! assert!((f.rupture_distance_m() / 1.56e-9 - 1.0 + 0.043).abs() < 0.005);
//! # Ok::<(), cohesion_forces::ForceError>(())
//! ```

mod family;
mod meniscus;

use super::young_laplace::{cap_height, cap_volume, meridian, outside, solve_contact};
use crate::angle::ContactAngle;
use crate::capillary::{Bridge, CapillaryForce, CapillaryModel, LastBridge, check_separation};
use crate::error::{ForceError, Result, check};
use crate::geometry::Geometry;
use crate::numeric::gauss_legendre::GaussLegendre;
use crate::numeric::root::find_root_brent;
use core::f64::consts::PI;

/// One bridge of a constant-pressure family (lengths over R₁).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantPressureState {
    /// Filling angle on sphere 1 (rad).
    pub beta1_rad: f64,
    /// Filling angle on sphere 2 (rad); for a plane the contact radius over R₁ instead.
    pub second: f64,
    /// First integral C = F/(2πγR₁).
    pub first_integral: f64,
    /// Gap H/R₁.
    pub gap: f64,
    /// Neck (or bulge) radius over R₁ (the extremum of r; a contact radius if none).
    pub neck_radius: f64,
    /// Liquid volume V/R₁³.
    pub volume: f64,
}

/// The solids, angles and pressure of a family: what every bridge of it is solved from.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Meniscus {
    r1_m: f64,
    /// R₂/R₁ (∞ for a plane).
    rho: f64,
    /// Contact angle on sphere 1 (the smaller sphere).
    theta: ContactAngle,
    /// Contact angle on the second solid (sphere 2 or the plane).
    theta2: ContactAngle,
    /// P = Δp R₁/γ.
    pressure: f64,
}

/// The family of bridges at one Laplace pressure, from contact to rupture.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstantPressureFamily {
    meniscus: Meniscus,
    contact: ConstantPressureState,
    fold: ConstantPressureState,
    /// (β₁, H/R₁) on the thick-neck branch, β₁ descending from contact to the fold.
    branch: Vec<(f64, f64)>,
}

/// `value` if finite and non-zero (a zero pressure or Kelvin radius gives no length scale).
fn non_zero(parameter: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value != 0.0 {
        Ok(value)
    } else {
        Err(ForceError::OutOfRange {
            parameter,
            value,
            valid: "non-zero and finite",
        })
    }
}

/// Contact, fold and thick-neck branch table of a traced family.
type Traced = (
    ConstantPressureState,
    ConstantPressureState,
    Vec<(f64, f64)>,
);

/// Points of the scan from contact towards β₁ → 0 that locates the fold.
const SCAN_POINTS: usize = 48;
/// Smallest β₁ scanned, relative to the contact angle β₁ at contact.
const SCAN_DEPTH: f64 = 1e-4;

/// The exact constant-pressure bridge as a [`CapillaryModel`] (`young-laplace-constant-pressure`):
/// the bridge's volume fixes the Laplace pressure at contact (so it coincides with
/// `young-laplace` at H = 0), which then stays fixed as the gap opens: the exact counterpart of
/// `laplace-constant-radius`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct YoungLaplaceConstantPressure;

/// Runs `f` on the family of `bridge`, reusing the last one built on this thread.
fn with_family<T>(
    bridge: &Bridge,
    f: impl FnOnce(&ConstantPressureFamily) -> Result<T>,
) -> Result<T> {
    thread_local! {
        static LAST: LastBridge<ConstantPressureFamily> = const { LastBridge::new() };
    }
    let solved =
        LAST.with(|last| last.get_or_solve(bridge, ConstantPressureFamily::through_contact))?;
    f(&solved)
}

impl CapillaryModel for YoungLaplaceConstantPressure {
    fn name(&self) -> &'static str {
        "young-laplace-constant-pressure"
    }

    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64> {
        with_family(bridge, |f| Ok(f.rupture_distance_m()))
    }

    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce> {
        let h = check_separation(separation_m)?;
        with_family(bridge, |f| match f.at_gap(h)? {
            None => Ok(CapillaryForce::RUPTURED),
            Some(s) => Ok(CapillaryForce {
                force_n: crate::error::check::finite_result(
                    "young-laplace-constant-pressure",
                    2.0 * PI * bridge.surface_tension_n_m() * f.r1_m() * s.first_integral,
                )?,
                half_filling_angle_rad: s.beta1_rad,
                ruptured: false,
            }),
        })
    }
}
