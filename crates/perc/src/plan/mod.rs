//! Only what a scene needs: the planner decides which terms a scene includes, says why it
//! included or skipped each, warns where the scene leaves a model's validity domain, and
//! evaluates the strength.
//!
//! One code path serves both a full report ([`evaluate_scene`]) and the fast path of sweeps
//! ([`evaluate_terms`]); the notes are only formatted when a report is being built.

mod assemble;
mod contact_resolved;
mod decide;
mod evaluate;
mod flow;
mod laws;
mod liquid;
mod monosize;
mod notes;
mod packing_state;
mod report;
mod routes;
mod validity;

pub use crate::scene::StrengthModel;
pub(crate) use contact_resolved::evaluate_contact_resolved;
pub(crate) use decide::Plan;
pub(crate) use evaluate::evaluate;
pub use laws::EQ_3_6_WORK_EXCESS;
pub(crate) use laws::{Laws, angle, contact_laws};
pub(crate) use liquid::{Liquid, decide_liquid};
pub(crate) use monosize::{Mono, evaluate_monosize};
pub(crate) use notes::Notes;
pub(crate) use packing_state::packing_state;
pub use report::{ClassStrength, Comparators, Details, Skipped, StrengthReport};
pub use validity::{fc_above_sigma1, model_flowability};

use crate::chain::{
    bridge_energy_j, bridge_volume_m3, bridges_per_area_m2, elementary_step_m,
    half_filling_angle_rad,
};
use crate::comparators::{jenike, mohr_coulomb, rumpf, schubert};
use crate::consolidation::{FlowFunction, adhesion_factor, contact_normal_force_n};
use crate::error::{PercError, Result};
use crate::extended::{
    ContactLaw, StrengthTerms, dry_contact, viscous_bridge_energy_j, zone_strength,
};
use crate::scene::Scene;
use cohesion_forces::capillary::kelvin::{Condensate, critical_relative_humidity, kelvin_radius_m};
use cohesion_forces::capillary::kelvin_meniscus::kelvin_meniscus_work_j;
use cohesion_forces::capillary::model::CapillaryModelKind;
use cohesion_forces::capillary::rupture::lian_rupture_distance_m;
use cohesion_forces::capillary::work::work_of_separation;
use cohesion_forces::capillary::young_laplace_pressure::ConstantPressureFamily;
use cohesion_forces::vdw::roughness::{ASPERITY_HEIGHT_PER_RMS, Roughness, roughness_factor};
use cohesion_forces::{Bridge, CapillaryModel, ContactAngle, Geometry};
use cohesion_packing::coordination::monosize::MonosizeCoordination;
use core::f64::consts::PI;
use serde::Serialize;

/// Packing fraction assumed when the scene gives none: random close packing of monosize spheres.
pub const DEFAULT_PACKING_FRACTION: f64 = 0.64;

/// Closest approach of dry contacts when the scene gives none (m).
pub const DEFAULT_CLOSEST_APPROACH_M: f64 = 0.3e-9;

/// Half-filling angle above which "α ≪ 1" is no longer a fair assumption (rad, 20°).
pub const ALPHA_NOT_SMALL_RAD: f64 = 0.35;

/// Half-filling angle at which neighbouring bridges touch in a Z ≈ 6 packing (rad, 30°).
pub const BRIDGE_COALESCENCE_RAD: f64 = PI / 6.0;

/// Saturation above which the pendular regime ends (funicular state).
pub const FUNICULAR_SATURATION: f64 = 0.3;

/// Plans and evaluates a scene into a full report (models used, skipped terms, warnings).
///
/// ```
/// # use cohesion_perc::{plan::evaluate_scene, scene::Scene};
/// let r = evaluate_scene(&Scene::default_scene().unwrap()).unwrap();
/// // 1 wt% oil: every contact is wet, so the dry Hamaker term is skipped, and says why.
/// assert_eq!(r.terms.van_der_waals_pa, 0.0);
/// assert!(r.skipped.iter().any(|s| s.term == "van_der_waals" && s.why.contains("liquid bridge")));
/// // With mu_wet = 0.05 friction is about 40 % of f_c for 50 um beads (physics.md §3.1).
/// assert!((r.terms.friction_pa / r.fc_pa - 0.40).abs() < 0.02);
/// ```
pub fn evaluate_scene(scene: &Scene) -> Result<StrengthReport> {
    let (_, report) = evaluate(scene, true).map_err(|e| with_suspects(scene, e))?;
    report.ok_or_else(|| PercError::Unsupported {
        model: "planner",
        reason: "no report was produced".into(),
    })
}

/// The strength terms only, without notes: the fast path of sweeps.
pub fn evaluate_terms(scene: &Scene) -> Result<StrengthTerms> {
    Ok(evaluate(scene, false)
        .map_err(|e| with_suspects(scene, e))?
        .0)
}

/// An error of a model deep in the evaluation (a force law that overflowed, a solver that
/// refused) names its own parameter, not the scene's: the scene keys outside their plausible
/// ranges are added as the likely cause.
fn with_suspects(scene: &Scene, e: PercError) -> PercError {
    let message = e.to_string();
    let suspects: Vec<String> = crate::plausibility::implausible_inputs(scene)
        .into_iter()
        .filter(|(key, _)| !message.contains(key))
        .map(|(_, warning)| warning)
        .collect();
    if suspects.is_empty() {
        return e;
    }
    PercError::Scene {
        location: String::new(),
        message: format!(
            "{message} (the scene's inputs outside their plausible ranges: {})",
            suspects.join("; ")
        ),
    }
}
