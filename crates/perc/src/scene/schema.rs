//! The tables of a scene and their keys: what a scene file may hold, with the documented
//! physical standards of optional keys.

use serde::{Deserialize, Serialize};

/// `[particles]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Particles {
    /// Solid density ρ_s (kg/m³).
    pub density_kg_m3: f64,
    /// Diameter of a monosize powder (m); or give `classes`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub diameter_m: Option<f64>,
    /// Size classes of a polydisperse powder (from `size_distribution_file` once it is read).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub classes: Option<Vec<SizeClass>>,
    /// A measured size distribution (PSD CSV file, docs/cli.md), relative to the scene's
    /// directory; its classes replace `classes` when the scene is loaded.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub size_distribution_file: Option<String>,
    /// At most this many classes from `size_distribution_file` (default: the fewest that keep
    /// d32, d43 and the span within 1 %).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub size_distribution_classes: Option<usize>,
    /// Hamaker constant of the solid in air (J).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hamaker_j: Option<f64>,
    /// rms surface roughness (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub roughness_rms_m: Option<f64>,
    /// Peak-to-peak asperity spacing λ (m); without it the roughness factor uses the mean-plane
    /// term only (negligible asperity contact).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub asperity_spacing_m: Option<f64>,
    /// Closest approach of dry contacts H₀ (m); standard 0.3 nm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub closest_approach_m: Option<f64>,
    /// Friction coefficient of dry contacts.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction_dry: Option<f64>,
}

impl Particles {
    /// (diameter m, mass fraction) of every class: the `classes` list, or one class of
    /// `diameter_m`; `None` when the scene gives neither.
    pub fn diameters_and_mass_fractions(&self) -> Option<Vec<(f64, f64)>> {
        match (&self.classes, self.diameter_m) {
            (Some(c), _) => Some(c.iter().map(|c| (c.diameter_m, c.mass_fraction)).collect()),
            (None, Some(d)) => Some(vec![(d, 1.0)]),
            (None, None) => None,
        }
    }
}

/// One `[[particles.classes]]` entry.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SizeClass {
    /// Diameter (m).
    pub diameter_m: f64,
    /// Mass fraction of the class (the fractions must sum to 1).
    pub mass_fraction: f64,
}

/// `[binder]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Binder {
    /// Binder mass / solid mass C.
    pub mass_fraction: f64,
    /// Liquid density ρ_l (kg/m³).
    pub density_kg_m3: f64,
    /// Surface tension γ (N/m).
    pub surface_tension_n_m: f64,
    /// Contact angle on the particles (degrees).
    pub contact_angle_deg: f64,
    /// True: a volatile liquid, constant-radius bridges; false: constant volume.
    #[serde(default)]
    pub volatile: bool,
    /// Friction coefficient of wet contacts.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction_wet: Option<f64>,
    /// Dynamic viscosity (Pa·s); with `stress.shear_rate_1_s` it switches the viscous term on.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub viscosity_pa_s: Option<f64>,
}

/// `[environment]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Environment {
    /// Relative humidity of the air, in [0, 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub relative_humidity: Option<f64>,
    /// Temperature (K); standard 293.15 K.
    #[serde(default = "standard_temperature_k")]
    pub temperature_k: f64,
    /// Contact angle of condensed water on the particles (degrees); standard 0 (clean
    /// hydrophilic glass or quartz).
    #[serde(default)]
    pub water_contact_angle_deg: f64,
}

pub(super) fn standard_temperature_k() -> f64 {
    293.15
}

/// `[packing]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Packing {
    /// Random packing fraction k_r; from the packing model when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub packing_fraction: Option<f64>,
    /// Mean coordination number; from the packing model when absent.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub coordination: Option<f64>,
    /// Number of shear-zone layers n_l (calibrated; seed ≈ 10 for 50 µm beads).
    pub shear_layers: f64,
    /// Probability that a bridge in the zone breaks; standard 1 (every bridge).
    #[serde(default = "one")]
    pub rupture_probability: f64,
    /// A packing file or LAMMPS/LIGGGHTS dump whose measured packing fraction, coordination
    /// and partial coordination numbers replace the packing models (a relative path is taken
    /// from the scene file's directory); the keys above still win where given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contacts_file: Option<String>,
    /// Largest acceptable error of the contact fractions f_ij (absolute, in (0, 1)): the
    /// mixture model where its measured error meets it, else a simulated jammed packing of the
    /// scene's classes (cached; `packing_on_demand`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
}

fn one() -> f64 {
    1.0
}

/// `[stress]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Stress {
    /// Angle φ of the yield locus (degrees).
    pub yield_locus_angle_deg: f64,
    /// Major principal stress σ₁ (Pa); gives ffc.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub major_principal_stress_pa: Option<f64>,
    /// Shear rate of the zone (1/s); with `binder.viscosity_pa_s` it switches the viscous term on.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shear_rate_1_s: Option<f64>,
    /// Tomas's elastic-plastic contact consolidation coefficient κ ≥ 0: dry adhesion grows with
    /// the normal force that consolidated the contact, F_H = (1 + κ)F_H0 + κF_N, which makes
    /// f_c a linear function of σ₁ (the flow function).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub consolidation_coefficient: Option<f64>,
}
