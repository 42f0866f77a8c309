//! Scenes: the TOML description of a powder, its binder, environment, packing and stress state.
//!
//! Unknown keys are errors with their path and line; values are validated with the dotted path
//! as parameter name. Optional keys with a documented physical standard get it (temperature
//! 293.15 K, closest approach 0.3 nm, rupture probability 1); everything else is either given or
//! the engine says what it assumed (`models_used`).

//!
//! - [`schema`]: the tables and their keys (serde, unknown keys refused);
//! - [`validate`]: the range of every value, named by its dotted path;
//! - [`model_choice`]: `[model]`, its names parsed into enums;
//! - [`keys`]: the numeric keys a sweep may vary, and setting one;
//! - [`dem`]: `[dem]`, the contact mechanics and protocol of a DEM packing, defaults resolved.

pub mod dem;
mod keys;
mod model_choice;
mod schema;
mod validate;

pub use model_choice::{BridgeEnergy, CapillaryChoice, ModelChoice, StrengthModel};
pub use schema::{Binder, Environment, Packing, Particles, SizeClass, Stress};

use crate::error::{PercError, Result};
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
    /// The DEM engine's contact mechanics and protocol (`cohesion dem deck`); absent means
    /// the documented defaults of [`dem::Dem`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dem: Option<dem::Dem>,
    /// The statistics of `packing.contacts_file`, once [`Scene::load_measured_packing`] has
    /// read it (not part of the TOML).
    #[serde(skip)]
    pub measured_packing: Option<std::sync::Arc<MeasuredPacking>>,
    /// The discretisation of `particles.size_distribution_file`, once
    /// [`Scene::load_size_distribution`] has read it into `particles.classes` (not part of the
    /// TOML).
    #[serde(skip)]
    pub size_distribution: Option<std::sync::Arc<SizeDistributionFile>>,
    /// What `packing.tolerance` decided ([`Scene::decide_packing`]; not part of the TOML).
    #[serde(skip)]
    pub packing_decision: Option<std::sync::Arc<crate::packing_on_demand::PackingDecision>>,
}

/// A measured size distribution read for a scene: its file name and discretisation.
#[derive(Debug, Clone, PartialEq)]
pub struct SizeDistributionFile {
    /// The file as the scene names it.
    pub file: String,
    /// Its classes and moments.
    pub discretised: cohesion_packing::psd_file::Discretised,
    /// What the reader warned about.
    pub warnings: Vec<String>,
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
        // Classes read from a size-distribution file are the file's, not the scene's.
        let mut own = self.clone();
        if own.size_distribution.is_some() {
            own.particles.classes = None;
        }
        toml::to_string(&own).map_err(|e| PercError::Scene {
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

    /// Reads every file the scene names (`particles.size_distribution_file`,
    /// `packing.contacts_file`), relative paths from `base_dir` (the scene file's directory).
    /// With `packing.tolerance`, then decides between the mixture model and a simulated
    /// packing ([`Scene::decide_packing`], the cache of
    /// [`crate::packing_on_demand::PackingCache::from_env`]).
    pub fn load_referenced_files(&mut self, base_dir: Option<&std::path::Path>) -> Result<()> {
        self.load_size_distribution(base_dir)?;
        self.load_measured_packing(base_dir)?;
        self.decide_packing(&crate::packing_on_demand::PackingCache::from_env())
    }

    /// Reads and discretises `particles.size_distribution_file` (if the scene names one and it
    /// is not read yet) into `particles.classes`, a relative path taken from `base_dir`.
    pub fn load_size_distribution(&mut self, base_dir: Option<&std::path::Path>) -> Result<()> {
        let Some(name) = self.particles.size_distribution_file.clone() else {
            return Ok(());
        };
        if self.size_distribution.is_some() {
            return Ok(());
        }
        let path = std::path::Path::new(&name);
        let full = match base_dir {
            Some(dir) if path.is_relative() => dir.join(path),
            _ => path.to_path_buf(),
        };
        let file_error = |e: cohesion_packing::PackingError| PercError::Scene {
            location: String::new(),
            message: match e {
                cohesion_packing::PackingError::Invalid { reason, .. } => {
                    format!("particles.size_distribution_file: {reason}")
                }
                other => format!("particles.size_distribution_file: {other}"),
            },
        };
        let psd = cohesion_packing::psd_file::MeasuredPsd::read(&full).map_err(file_error)?;
        let discretised = psd
            .discretise(self.particles.size_distribution_classes)
            .map_err(file_error)?;
        self.particles.classes = Some(
            discretised
                .classes
                .iter()
                .map(|&(diameter_m, mass_fraction)| SizeClass {
                    diameter_m,
                    mass_fraction,
                })
                .collect(),
        );
        self.size_distribution = Some(std::sync::Arc::new(SizeDistributionFile {
            file: name,
            discretised,
            warnings: psd.warnings,
        }));
        self.validate()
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
