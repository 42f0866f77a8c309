//! Scenes: the TOML description of a powder, its binder, environment, packing and stress state.
//!
//! Unknown keys are errors with their path and line; values are validated with the dotted path
//! as parameter name. Optional keys with a documented physical standard get it (temperature
//! 293.15 K, closest approach 0.3 nm, rupture probability 1); everything else is either given or
//! the engine says what it assumed (`models_used`).

use crate::error::{PercError, Result, out_of_range};
use crate::measured_packing::MeasuredPacking;
use serde::{Deserialize, Serialize};

/// The embedded default scene: the seed's 50 µm glass beads with 1 wt% mineral oil.
pub const DEFAULT_SCENE_TOML: &str = include_str!("default_scene.toml");

/// A whole scene.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// The solid particles.
    pub particles: Particles,
    /// A deliberately added liquid; absent means dry (or water from humid air).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub binder: Option<Binder>,
    /// The surrounding air.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub environment: Option<Environment>,
    /// Packing and shear-zone parameters.
    pub packing: Packing,
    /// The stress state.
    pub stress: Stress,
    /// What to compute; absent means the engine decides.
    #[serde(default)]
    pub model: ModelChoice,
    /// The statistics of `packing.contacts_file`, once [`Scene::load_measured_packing`] has
    /// read it (not part of the TOML).
    #[serde(skip)]
    pub measured_packing: Option<std::sync::Arc<MeasuredPacking>>,
}

/// `[particles]`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Particles {
    /// Solid density ρ_s (kg/m³).
    pub density_kg_m3: f64,
    /// Diameter of a monosize powder (m); or give `classes`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub diameter_m: Option<f64>,
    /// Size classes of a polydisperse powder.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub classes: Option<Vec<SizeClass>>,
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

fn standard_temperature_k() -> f64 {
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

/// `[model]`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelChoice {
    /// `perc`, `perc-extended`, `perc-weighted`, `rumpf`; absent: the engine decides.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub strength: Option<String>,
    /// Capillary force model for the work-of-separation bond energy (as `force capillary
    /// --model`); `auto` by default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub capillary: Option<String>,
    /// Tolerance of auto choices.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// `surface` (the seed's E₁ = 2πγR²α²cosθ, default) or `work-of-separation` (∫F dH to
    /// rupture with the capillary model).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bridge_energy: Option<String>,
}

/// 1-based line of a byte offset.
fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

impl Scene {
    /// Parses and validates a scene; errors carry the TOML path and line.
    ///
    /// ```
    /// # use cohesion_perc::scene::{Scene, DEFAULT_SCENE_TOML};
    /// let s = Scene::from_toml_str(DEFAULT_SCENE_TOML).unwrap();
    /// assert_eq!(s.particles.diameter_m, Some(50e-6));
    /// let bad = DEFAULT_SCENE_TOML.replace("volatile = false", "volatile = false\ncolour = 1");
    /// let e = Scene::from_toml_str(&bad).unwrap_err().to_string();
    /// assert!(e.contains("binder.colour") && e.contains("line 15"), "{e}");
    /// ```
    pub fn from_toml_str(text: &str) -> Result<Self> {
        let de = toml::Deserializer::parse(text).map_err(|e| scene_error(text, None, &e))?;
        let scene: Scene = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            scene_error(text, Some(path), e.inner())
        })?;
        scene.validate()?;
        Ok(scene)
    }

    /// The scene as TOML (every key it holds; [`Scene::from_toml_str`] reads it back to the
    /// same scene).
    ///
    /// ```
    /// # use cohesion_perc::scene::Scene;
    /// let s = Scene::default_scene().unwrap();
    /// assert_eq!(Scene::from_toml_str(&s.to_toml().unwrap()).unwrap(), s);
    /// ```
    pub fn to_toml(&self) -> Result<String> {
        toml::to_string(self).map_err(|e| PercError::Scene {
            location: String::new(),
            message: format!("the scene cannot be written as TOML: {e}"),
        })
    }

    /// The embedded default scene.
    pub fn default_scene() -> Result<Self> {
        Self::from_toml_str(DEFAULT_SCENE_TOML)
    }

    /// The statistics of `packing.contacts_file`, or an error if the scene names a file that
    /// [`Scene::load_measured_packing`] has not read.
    pub fn measured_packing(&self) -> Result<Option<&MeasuredPacking>> {
        match (&self.packing.contacts_file, &self.measured_packing) {
            (_, Some(m)) => Ok(Some(m)),
            (None, None) => Ok(None),
            (Some(name), None) => Err(PercError::Scene {
                location: String::new(),
                message: format!(
                    "packing.contacts_file = '{name}' was not read (Scene::load_measured_packing)"
                ),
            }),
        }
    }

    /// Reads and analyses `packing.contacts_file` (if the scene names one and it is not read
    /// yet), a relative path taken from `base_dir` (the scene file's directory).
    pub fn load_measured_packing(&mut self, base_dir: Option<&std::path::Path>) -> Result<()> {
        let Some(name) = self.packing.contacts_file.as_deref() else {
            return Ok(());
        };
        if self.measured_packing.is_none() {
            let path = std::path::Path::new(name);
            let full = match base_dir {
                Some(dir) if path.is_relative() => dir.join(path),
                _ => path.to_path_buf(),
            };
            self.measured_packing = Some(std::sync::Arc::new(MeasuredPacking::read(&full, name)?));
        }
        Ok(())
    }

    /// Checks every value against its range; the error names the dotted path.
    pub fn validate(&self) -> Result<()> {
        let p = &self.particles;
        positive("particles.density_kg_m3", p.density_kg_m3)?;
        match (&p.diameter_m, &p.classes) {
            (Some(d), None) => positive("particles.diameter_m", *d)?,
            (None, Some(classes)) => {
                if classes.is_empty() {
                    return Err(PercError::Scene {
                        location: String::new(),
                        message: "particles.classes is empty: give at least one class".into(),
                    });
                }
                let max = cohesion_packing::psd::MAX_CLASSES;
                if classes.len() > max {
                    return Err(PercError::Scene {
                        location: String::new(),
                        message: format!(
                            "particles.classes has {} classes, more than the limit of {max}",
                            classes.len()
                        ),
                    });
                }
                let mut sum = 0.0;
                for (i, c) in classes.iter().enumerate() {
                    positive(&format!("particles.classes[{i}].diameter_m"), c.diameter_m)?;
                    in_closed(
                        &format!("particles.classes[{i}].mass_fraction"),
                        c.mass_fraction,
                        0.0,
                        1.0,
                        "in [0, 1]",
                    )?;
                    sum += c.mass_fraction;
                }
                if (sum - 1.0).abs() > 1e-6 {
                    return Err(out_of_range(
                        "particles.classes[].mass_fraction (sum)",
                        sum,
                        "1 (within 1e-6)",
                    ));
                }
            }
            (Some(_), Some(_)) => {
                return Err(PercError::Scene {
                    location: String::new(),
                    message: "particles.diameter_m and particles.classes are both given: give one of them".into(),
                });
            }
            (None, None) => {
                return Err(PercError::Scene {
                    location: String::new(),
                    message: "particles: missing diameter_m (or a [[particles.classes]] list)"
                        .into(),
                });
            }
        }
        if let Some(a) = p.hamaker_j {
            finite("particles.hamaker_j", a)?;
        }
        if let Some(r) = p.roughness_rms_m {
            positive("particles.roughness_rms_m", r)?;
        }
        if let Some(l) = p.asperity_spacing_m {
            positive("particles.asperity_spacing_m", l)?;
        }
        if let Some(h) = p.closest_approach_m {
            positive("particles.closest_approach_m", h)?;
        }
        if let Some(m) = p.friction_dry {
            non_negative("particles.friction_dry", m)?;
        }
        if let Some(b) = &self.binder {
            non_negative("binder.mass_fraction", b.mass_fraction)?;
            positive("binder.density_kg_m3", b.density_kg_m3)?;
            positive("binder.surface_tension_n_m", b.surface_tension_n_m)?;
            in_closed(
                "binder.contact_angle_deg",
                b.contact_angle_deg,
                0.0,
                180.0,
                "in [0, 180]",
            )?;
            if let Some(m) = b.friction_wet {
                non_negative("binder.friction_wet", m)?;
            }
            if let Some(v) = b.viscosity_pa_s {
                non_negative("binder.viscosity_pa_s", v)?;
            }
        }
        if let Some(e) = &self.environment {
            if let Some(rh) = e.relative_humidity
                && !(rh.is_finite() && (0.0..1.0).contains(&rh))
            {
                return Err(out_of_range(
                    "environment.relative_humidity",
                    rh,
                    "in [0, 1)",
                ));
            }
            positive("environment.temperature_k", e.temperature_k)?;
            in_closed(
                "environment.water_contact_angle_deg",
                e.water_contact_angle_deg,
                0.0,
                180.0,
                "in [0, 180]",
            )?;
        }
        let k = &self.packing;
        if let Some(phi) = k.packing_fraction
            && !(phi.is_finite() && phi > 0.0 && phi < crate::chain::HEXAGONAL_PACKING_FRACTION)
        {
            return Err(out_of_range(
                "packing.packing_fraction",
                phi,
                "in (0, 0.7405) (below hexagonal close packing)",
            ));
        }
        if let Some(z) = k.coordination {
            positive("packing.coordination", z)?;
        }
        positive("packing.shear_layers", k.shear_layers)?;
        if !(k.rupture_probability > 0.0 && k.rupture_probability <= 1.0) {
            return Err(out_of_range(
                "packing.rupture_probability",
                k.rupture_probability,
                "in (0, 1]",
            ));
        }
        let s = &self.stress;
        if !(s.yield_locus_angle_deg.is_finite() && (0.0..90.0).contains(&s.yield_locus_angle_deg))
        {
            return Err(out_of_range(
                "stress.yield_locus_angle_deg",
                s.yield_locus_angle_deg,
                "in [0, 90)",
            ));
        }
        if let Some(x) = s.major_principal_stress_pa {
            positive("stress.major_principal_stress_pa", x)?;
        }
        if let Some(x) = s.shear_rate_1_s {
            non_negative("stress.shear_rate_1_s", x)?;
        }
        if let Some(x) = s.consolidation_coefficient {
            non_negative("stress.consolidation_coefficient", x)?;
        }
        if let Some(t) = self.model.tolerance
            && !(t.is_finite() && t > 0.0 && t < 1.0)
        {
            return Err(out_of_range("model.tolerance", t, "in (0, 1)"));
        }
        Ok(())
    }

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
            "binder.mass_fraction" => {
                self.binder
                    .as_mut()
                    .ok_or_else(|| missing("binder"))?
                    .mass_fraction = value
            }
            "binder.density_kg_m3" => {
                self.binder
                    .as_mut()
                    .ok_or_else(|| missing("binder"))?
                    .density_kg_m3 = value
            }
            "binder.surface_tension_n_m" => {
                self.binder
                    .as_mut()
                    .ok_or_else(|| missing("binder"))?
                    .surface_tension_n_m = value
            }
            "binder.contact_angle_deg" => {
                self.binder
                    .as_mut()
                    .ok_or_else(|| missing("binder"))?
                    .contact_angle_deg = value
            }
            "binder.friction_wet" => {
                self.binder
                    .as_mut()
                    .ok_or_else(|| missing("binder"))?
                    .friction_wet = Some(value)
            }
            "binder.viscosity_pa_s" => {
                self.binder
                    .as_mut()
                    .ok_or_else(|| missing("binder"))?
                    .viscosity_pa_s = Some(value)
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

fn default_environment() -> Environment {
    Environment {
        relative_humidity: None,
        temperature_k: standard_temperature_k(),
        water_contact_angle_deg: 0.0,
    }
}

fn scene_error(text: &str, path: Option<String>, e: &toml::de::Error) -> PercError {
    let line = e.span().map(|s| line_of(text, s.start));
    let mut location = String::new();
    if let Some(l) = line {
        location.push_str(&format!("line {l}: "));
    }
    let message = e.message().trim().to_owned();
    match path {
        Some(p) if p != "." && !p.is_empty() => PercError::Scene {
            location,
            message: format!("{p}: {message}"),
        },
        _ => PercError::Scene { location, message },
    }
}

fn positive(name: &str, v: f64) -> Result<()> {
    // Subnormal values have lost their digits; their powers underflow to a silent 0.
    if v.is_finite() && v >= f64::MIN_POSITIVE {
        Ok(())
    } else {
        Err(out_of_range(name, v, "> 0 and finite (not subnormal)"))
    }
}

fn non_negative(name: &str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(out_of_range(name, v, ">= 0 and finite"))
    }
}

fn finite(name: &str, v: f64) -> Result<()> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(out_of_range(name, v, "finite"))
    }
}

fn in_closed(name: &str, v: f64, lo: f64, hi: f64, valid: &'static str) -> Result<()> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(out_of_range(name, v, valid))
    }
}
