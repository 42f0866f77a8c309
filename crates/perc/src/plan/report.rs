//! The report of a scene: f_c, its terms, what was used and skipped, warnings, validity.

use super::*;

/// A term left out, and why.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Skipped {
    /// The term (`capillary`, `van_der_waals`, `friction`, `viscous`).
    pub term: String,
    /// Why it was left out.
    pub why: String,
}

/// Rumpf and Schubert with the same contacts, for comparison.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Comparators {
    /// Rumpf tensile strength with the mean bond force of the scene (Pa).
    pub rumpf_tensile_pa: f64,
    /// Rumpf, turned into f_c by the Mohr–Coulomb identity (Pa).
    pub rumpf_fc_pa: f64,
    /// Schubert's capillary-state tensile strength (binder scenes only) (Pa).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub schubert_tensile_pa: Option<f64>,
    /// Schubert, turned into f_c by the Mohr–Coulomb identity (Pa).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub schubert_fc_pa: Option<f64>,
}

/// Intermediate quantities a user may want to check.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Details {
    /// Packing fraction used.
    pub packing_fraction: f64,
    /// Coordination number used.
    pub coordination: f64,
    /// Fraction of contacts bridged by liquid.
    pub wet_fraction: f64,
    /// Volume of one bridge (m³), 0 when dry.
    pub bridge_volume_m3: f64,
    /// Half-filling angle of a bridge at contact (rad), 0 when dry.
    pub half_filling_angle_rad: f64,
    /// Liquid saturation of the pores.
    pub saturation: f64,
    /// Roughness factor K of dry contacts (1 = smooth).
    pub roughness_factor: f64,
    /// Critical humidity of the surface for condensation, when humidity matters.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical_relative_humidity: Option<f64>,
    /// Bridges per unit area of a shear plane (1/m²).
    pub bridges_per_area_m2: f64,
    /// Elementary step of the zone (m).
    pub elementary_step_m: f64,
}

/// One class of a polydisperse powder.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ClassStrength {
    /// Diameter (m).
    pub diameter_m: f64,
    /// Mass fraction.
    pub mass_fraction: f64,
    /// f_c of a monosize powder of this class (Pa).
    pub fc_pa: f64,
}

/// Everything `cohesion strength` reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StrengthReport {
    /// Unconfined yield strength (Pa).
    pub fc_pa: f64,
    /// Its terms (Pa).
    pub terms: StrengthTerms,
    /// ffc = σ₁/f_c when the scene gives σ₁ and f_c > 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ffc: Option<f64>,
    /// Jenike class, with the scheme named.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flowability: Option<String>,
    /// The models and values the engine used, and why.
    pub models_used: Vec<String>,
    /// Terms left out, and why.
    pub skipped: Vec<Skipped>,
    /// Where the scene leaves a model's validity domain, and inputs that look like slips.
    pub warnings: Vec<String>,
    /// Why `fc_pa` is not a prediction (empty when it is): a state no model result may
    /// describe (f_c above σ₁), or a scene outside the pendular bridge model. Readers must
    /// check it before using the number.
    pub invalid: Vec<String>,
    /// The assumptions behind the result.
    pub assumptions: Vec<String>,
    /// Intermediate values (of the first class for a mixture).
    pub details: Details,
    /// Classic comparators with the same contacts.
    pub comparators: Comparators,
    /// Per-class strengths of a polydisperse powder.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub classes: Vec<ClassStrength>,
    /// The linear flow function f_c(σ₁) when the scene gives a contact consolidation
    /// coefficient (monosize scenes with dry contacts); `fc_pa` is then its value at σ₁.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flow_function: Option<FlowFunction>,
}
