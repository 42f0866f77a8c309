//! The contact laws of one pair of spheres: the wet bond (binder or water bridge) and the dry
//! bond (van der Waals), each with its energy, pull-off force and friction, as the plan decided.
//!
//! - [`binder`]: a binder bridge (surface energy or work of separation, friction, viscous work);
//! - [`water`]: a water meniscus condensed from humid air (Eq. 3-6 or the exact meniscus);
//! - [`dry`]: van der Waals with roughness, and dry friction.

mod binder;
mod dry;
mod water;

use super::*;

pub(crate) fn angle(path: &str, deg: f64) -> Result<ContactAngle> {
    ContactAngle::from_degrees(deg)
        .map_err(|_| crate::error::out_of_range(path, deg, "in [0, 180]"))
}

/// The wet and dry contact laws of one pair of spheres (R₁, R₂) in a scene.
#[derive(Default)]
pub(crate) struct Laws {
    pub(crate) wet: ContactLaw,
    pub(crate) dry: ContactLaw,
    pub(crate) wet_fraction: f64,
    pub(crate) bridge_volume: f64,
    pub(crate) alpha: f64,
    pub(crate) saturation: f64,
    pub(crate) critical_rh: Option<f64>,
    pub(crate) surface_tension: Option<f64>,
    pub(crate) k_factor: f64,
}

/// The pair itself: its geometry and the closest approach of its dry contact.
pub(crate) struct Pair {
    pub(crate) r1: f64,
    pub(crate) r2: f64,
    pub(crate) geometry: Geometry,
    pub(crate) closest_approach_m: f64,
}

/// Contact laws of a pair: bridge volume from the chain (monosize) or given (mixtures).
///
/// This, the per-liquid laws and `evaluate_monosize` are `#[inline]`: out of line they cost the
/// sweep fast path 5.7 % more instructions than the single function they replaced (callgrind,
/// 20 000 points: 1 702 instructions per evaluation before the split, 1 799 out of line, 1 746
/// inlined).
#[inline]
pub(crate) fn contact_laws(
    plan: &Plan<'_>,
    r1: f64,
    r2: f64,
    bridge_volume_override: Option<f64>,
    notes: &mut Notes,
) -> Result<Laws> {
    let pair = Pair {
        r1,
        r2,
        geometry: Geometry::sphere_sphere(r1, r2)?,
        closest_approach_m: plan
            .scene
            .particles
            .closest_approach_m
            .unwrap_or(DEFAULT_CLOSEST_APPROACH_M),
    };
    let mut laws = Laws {
        k_factor: 1.0,
        ..Laws::default()
    };
    match plan.liquid {
        Liquid::Dry => {
            if !plan.basic_only() {
                notes.skip("viscous", || "no liquid bridges".into());
            }
        }
        Liquid::Binder => binder::laws(plan, &pair, bridge_volume_override, &mut laws, notes)?,
        Liquid::Water {
            kelvin_radius_m,
            start_gap_m,
            rh_c,
        } => water::laws(
            plan,
            &pair,
            water::Meniscus {
                kelvin_radius_m,
                start_gap_m,
                critical_rh: rh_c,
            },
            &mut laws,
            notes,
        )?,
    }
    dry::laws(plan, &pair, &mut laws, notes)?;
    Ok(laws)
}

/// Excess of seed Eq. 3-6's work of separation (from contact) over the exact Kelvin meniscus, in
/// units of (|r_K|/R*)^(1/2), for equal spheres at θ = 0: measured, and pinned by
/// `tests/young_laplace.rs` (2.15; 2.8 at θ = 40°).
pub const EQ_3_6_WORK_EXCESS: f64 = 2.2;
