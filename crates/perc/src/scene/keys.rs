//! The numeric keys a sweep may vary, and setting one on a scene.

use super::Scene;
use super::schema::{Environment, standard_temperature_k};
use crate::error::{PercError, Result};

impl Scene {
    /// The numeric keys a sweep may vary.
    pub const NUMERIC_KEYS: [&'static str; 23] = [
        "particles.density_kg_m3",
        "particles.diameter_m",
        "particles.hamaker_j",
        "particles.roughness_rms_m",
        "particles.asperity_spacing_m",
        "particles.closest_approach_m",
        "particles.friction_dry",
        "binder.mass_fraction",
        "binder.density_kg_m3",
        "binder.surface_tension_n_m",
        "binder.contact_angle_deg",
        "binder.friction_wet",
        "binder.viscosity_pa_s",
        "environment.relative_humidity",
        "environment.temperature_k",
        "packing.packing_fraction",
        "packing.coordination",
        "packing.shear_layers",
        "packing.rupture_probability",
        "stress.yield_locus_angle_deg",
        "stress.major_principal_stress_pa",
        "stress.shear_rate_1_s",
        "stress.consolidation_coefficient",
    ];

    /// Sets one numeric key (dotted path) without revalidating; see [`Scene::NUMERIC_KEYS`].
    /// `particles.classes[0].mass_fraction`-style paths are not supported; for a bimodal
    /// mixture use `particles.fines_mass_fraction` (the first class's fraction; the second
    /// gets the rest).
    pub fn set_number(&mut self, key: &str, value: f64) -> Result<()> {
        let missing = |table: &str| PercError::Scene {
            location: String::new(),
            message: format!("{key}: the scene has no [{table}] table to vary"),
        };
        match key {
            "particles.density_kg_m3" => self.particles.density_kg_m3 = value,
            "particles.diameter_m" => self.particles.diameter_m = Some(value),
            "particles.hamaker_j" => self.particles.hamaker_j = Some(value),
            "particles.roughness_rms_m" => self.particles.roughness_rms_m = Some(value),
            "particles.asperity_spacing_m" => self.particles.asperity_spacing_m = Some(value),
            "particles.closest_approach_m" => self.particles.closest_approach_m = Some(value),
            "particles.friction_dry" => self.particles.friction_dry = Some(value),
            "particles.fines_mass_fraction" if self.particles.size_distribution_file.is_some() => {
                return Err(PercError::Scene {
                    location: String::new(),
                    message: format!(
                        "{key}: the classes come from particles.size_distribution_file; give two [[particles.classes]] to vary their fractions"
                    ),
                });
            }
            "particles.fines_mass_fraction" => match self.particles.classes.as_mut() {
                Some(c) if c.len() == 2 => {
                    c[0].mass_fraction = value;
                    c[1].mass_fraction = 1.0 - value;
                }
                _ => {
                    return Err(PercError::Scene {
                        location: String::new(),
                        message: format!("{key}: needs exactly two [[particles.classes]]"),
                    });
                }
            },
            "binder.mass_fraction"
            | "binder.density_kg_m3"
            | "binder.surface_tension_n_m"
            | "binder.contact_angle_deg"
            | "binder.friction_wet"
            | "binder.viscosity_pa_s" => {
                let b = self.binder.as_mut().ok_or_else(|| missing("binder"))?;
                set_binder(b, key, value);
            }
            "environment.relative_humidity" => {
                self.environment
                    .get_or_insert_with(default_environment)
                    .relative_humidity = Some(value)
            }
            "environment.temperature_k" => {
                self.environment
                    .get_or_insert_with(default_environment)
                    .temperature_k = value
            }
            "packing.packing_fraction" => self.packing.packing_fraction = Some(value),
            "packing.coordination" => self.packing.coordination = Some(value),
            "packing.shear_layers" => self.packing.shear_layers = value,
            "packing.rupture_probability" => self.packing.rupture_probability = value,
            "stress.yield_locus_angle_deg" => self.stress.yield_locus_angle_deg = value,
            "stress.major_principal_stress_pa" => {
                self.stress.major_principal_stress_pa = Some(value)
            }
            "stress.shear_rate_1_s" => self.stress.shear_rate_1_s = Some(value),
            "stress.consolidation_coefficient" => {
                self.stress.consolidation_coefficient = Some(value)
            }
            other => {
                return Err(PercError::Scene {
                    location: String::new(),
                    message: format!(
                        "'{other}' is not a numeric scene key; expected one of {} or particles.fines_mass_fraction",
                        Self::NUMERIC_KEYS.join(", ")
                    ),
                });
            }
        }
        Ok(())
    }
}

/// One `binder.*` key (the caller matched the name).
fn set_binder(b: &mut super::Binder, key: &str, value: f64) {
    match key {
        "binder.mass_fraction" => b.mass_fraction = value,
        "binder.density_kg_m3" => b.density_kg_m3 = value,
        "binder.surface_tension_n_m" => b.surface_tension_n_m = value,
        "binder.contact_angle_deg" => b.contact_angle_deg = value,
        "binder.friction_wet" => b.friction_wet = Some(value),
        "binder.viscosity_pa_s" => b.viscosity_pa_s = Some(value),
        _ => {}
    }
}

fn default_environment() -> Environment {
    Environment {
        relative_humidity: None,
        temperature_k: standard_temperature_k(),
        water_contact_angle_deg: 0.0,
    }
}
