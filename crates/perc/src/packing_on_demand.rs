//! Only what a scene needs, for packing: with `packing.tolerance` (the largest acceptable error
//! of the contact fractions f_ij), the analytic mixture model is used where its measured error
//! meets the tolerance; elsewhere a jammed packing of the scene's classes is simulated (seeded,
//! cached by content in a user cache directory) and its measured load-bearing contacts (the
//! backbone's, as the model predicts them and its error is measured) are used instead.
//!
//! The decision is made once, when the scene's files are read ([`Scene::decide_packing`]), and
//! again for a sweep point only if that point's classes differ ([`Scene::refresh_packing`]).

use crate::error::{PercError, Result};
use crate::measured_packing::MeasuredPacking;
use crate::scene::Scene;
use cohesion_packing::contacts::{ContactOptions, contact_statistics};
use cohesion_packing::io::{read_packing, write_packing};
use cohesion_packing::jamming::mixture_packing::{DEFAULT_MAX_SPHERES, pack_mixture};
use cohesion_packing::mechanics::{BackboneRule, backbone_statistics};
use cohesion_packing::mixture::measured_error::measured_contact_fraction_error;
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};

/// Seed of every simulated packing (the same scene gives the same packing).
pub const SIMULATION_SEED: u64 = 1;
/// Version of the packing recipe in the cache key: a new recipe never reads an old file.
const RECIPE: &str =
    "cohesion-mixture-packing v1 (frictionless, p = 1e-4, 150 coarse, 3000-20000 spheres)";

/// Where simulated packings are kept.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PackingCache {
    /// The directory (`packings/` inside it), or None for no disk cache.
    pub dir: Option<PathBuf>,
}

impl PackingCache {
    /// `COHESION_CACHE_DIR`, else `$XDG_CACHE_HOME/cohesion`, else `$HOME/.cache/cohesion`,
    /// else none.
    pub fn from_env() -> Self {
        let var = |k: &str| {
            std::env::var_os(k)
                .filter(|v| !v.is_empty())
                .map(PathBuf::from)
        };
        let dir = var("COHESION_CACHE_DIR")
            .or_else(|| var("XDG_CACHE_HOME").map(|d| d.join("cohesion")))
            .or_else(|| var("HOME").map(|d| d.join(".cache").join("cohesion")));
        Self { dir }
    }
}

/// What the planner was told to do about the packing, and why (said in `models_used`).
#[derive(Debug, Clone, PartialEq)]
pub struct PackingDecision {
    /// The classes it was decided for (diameter m, mass fraction).
    pub classes: Vec<(f64, f64)>,
    /// `packing.tolerance`.
    pub tolerance: f64,
    /// The mixture model's measured error here, None where it was not measured.
    pub measured_error: Option<f64>,
    /// The simulated packing, when the analytic model does not meet the tolerance.
    pub simulated: Option<Simulated>,
}

/// A simulated packing: its size, its time, and where it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Simulated {
    /// Spheres.
    pub spheres: usize,
    /// Seconds to generate it (0 when read from the cache).
    pub seconds: f64,
    /// The cache file, if any.
    pub file: Option<PathBuf>,
    /// True when it was read from the cache.
    pub cache_hit: bool,
}

impl PackingDecision {
    /// The `models_used` line.
    pub fn describe(&self) -> String {
        let measured = self
            .measured_error
            .map_or("not measured for these classes".to_owned(), |e| {
                format!("measured error {e:.4}")
            });
        match &self.simulated {
            None => format!(
                "packing.tolerance = {}: the mixture model's {measured} meets it, no packing simulated",
                self.tolerance
            ),
            Some(s) => format!(
                "packing.tolerance = {}: the mixture model's {measured} does not meet it, so a jammed packing of the scene's classes was simulated ({} spheres, seed {SIMULATION_SEED}, {}){}",
                self.tolerance,
                s.spheres,
                if s.cache_hit {
                    "read from the cache".to_owned()
                } else {
                    format!("{:.1} s", s.seconds)
                },
                s.file
                    .as_ref()
                    .map_or(String::new(), |f| format!(", {}", f.display()))
            ),
        }
    }
}

/// A simulated packing's statistics and how it was obtained.
type Entry = (Arc<MeasuredPacking>, Simulated);

/// Packings already read or made by this process, by cache key.
static MEMORY: Mutex<Option<HashMap<String, Entry>>> = Mutex::new(None);

/// The cache key of a mixture: FNV-1a (64 bits) of the recipe and the classes' exact bits.
fn key(classes: &[(f64, f64)]) -> (String, String) {
    let text = format!(
        "{RECIPE}; seed {SIMULATION_SEED}; classes {}",
        classes
            .iter()
            .map(|(d, w)| format!("{:016x}:{:016x}", d.to_bits(), w.to_bits()))
            .collect::<Vec<_>>()
            .join(",")
    );
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in text.bytes() {
        h ^= u64::from(b);
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    (format!("{h:016x}"), text)
}

fn failure(message: String) -> PercError {
    PercError::Scene {
        location: String::new(),
        message: format!("packing.tolerance: {message}"),
    }
}

/// The simulated packing of `classes`: from this process's memory, the disk cache, or packed
/// (and written to the cache atomically).
fn simulated_packing(
    classes: &[(f64, f64)],
    cache: &PackingCache,
) -> Result<(Arc<MeasuredPacking>, Simulated)> {
    let (k, text) = key(classes);
    if let Some(hit) = MEMORY
        .lock()
        .ok()
        .and_then(|m| m.as_ref().and_then(|m| m.get(&k).cloned()))
    {
        return Ok(hit);
    }
    let file = cache
        .dir
        .as_ref()
        .map(|d| d.join("packings").join(format!("{k}.txt")));
    let name = format!("a simulated packing of the scene's classes ({k})");
    let stats_of = |p: &cohesion_packing::io::Packing| -> Result<Arc<MeasuredPacking>> {
        let s = contact_statistics(p, &ContactOptions::default())
            .map_err(|e| failure(e.to_string()))?;
        // The load-bearing contacts, which the mixture model's measured error is measured on.
        let b = backbone_statistics(p, None, BackboneRule::Frictionless)
            .map_err(|e| failure(e.to_string()))?;
        Ok(Arc::new(MeasuredPacking::load_bearing(&name, &s, &b)?))
    };
    let cached = file.as_ref().and_then(|f| {
        let body = std::fs::read_to_string(f).ok()?;
        // The first line names the key's text: a collision or an older recipe is not read.
        (body.lines().next()? == format!("# {text}")).then(|| read_packing(body.as_bytes()).ok())?
    });
    let result = if let Some(p) = cached {
        let sim = Simulated {
            spheres: p.radii.len(),
            seconds: 0.0,
            file: file.clone(),
            cache_hit: true,
        };
        (stats_of(&p)?, sim)
    } else {
        let started = std::time::Instant::now();
        let (p, _) = pack_mixture(classes, SIMULATION_SEED, DEFAULT_MAX_SPHERES)
            .map_err(|e| failure(e.to_string()))?;
        let seconds = started.elapsed().as_secs_f64();
        let written = file
            .as_ref()
            .and_then(|f| write_cache(f, &text, &p).ok().map(|()| f.clone()));
        let sim = Simulated {
            spheres: p.radii.len(),
            seconds,
            file: written,
            cache_hit: false,
        };
        (stats_of(&p)?, sim)
    };
    if let Ok(mut m) = MEMORY.lock() {
        m.get_or_insert_with(HashMap::new).insert(k, result.clone());
    }
    Ok(result)
}

/// Writes a packing to the cache through a temporary file renamed into place.
fn write_cache(
    file: &std::path::Path,
    text: &str,
    p: &cohesion_packing::io::Packing,
) -> std::io::Result<()> {
    if let Some(dir) = file.parent() {
        std::fs::create_dir_all(dir)?;
    }
    let tmp = file.with_extension(format!("tmp{}", std::process::id()));
    let mut body = format!("# {text}\n").into_bytes();
    write_packing(&mut body, p)?;
    std::fs::write(&tmp, body)?;
    std::fs::rename(&tmp, file)
}

impl Scene {
    /// With `packing.tolerance` (and no `packing.contacts_file`): decides between the mixture
    /// model and a simulated packing (see the module documentation) and, for the latter, sets
    /// the measured packing. Without the key it does nothing.
    ///
    /// # Errors
    /// The packing generator's, when it must run and fails.
    pub fn decide_packing(&mut self, cache: &PackingCache) -> Result<()> {
        let Some(tolerance) = self.packing.tolerance else {
            return Ok(());
        };
        if self.packing.contacts_file.is_some() {
            return Ok(());
        }
        let classes = self
            .particles
            .diameters_and_mass_fractions()
            .unwrap_or_default();
        let measured_error =
            measured_contact_fraction_error(&classes).map_err(|e| failure(e.to_string()))?;
        let simulated = if measured_error.is_some_and(|e| e <= tolerance) {
            self.measured_packing = None;
            None
        } else {
            let (m, sim) = simulated_packing(&classes, cache)?;
            self.measured_packing = Some(m);
            Some(sim)
        };
        self.packing_decision = Some(Arc::new(PackingDecision {
            classes,
            tolerance,
            measured_error,
            simulated,
        }));
        Ok(())
    }

    /// For a sweep point: decides again (through the cache) only if the classes changed.
    ///
    /// # Errors
    /// As [`Scene::decide_packing`].
    pub fn refresh_packing(&mut self) -> Result<()> {
        let Some(d) = &self.packing_decision else {
            return Ok(());
        };
        let classes = self
            .particles
            .diameters_and_mass_fractions()
            .unwrap_or_default();
        if d.classes == classes && Some(d.tolerance) == self.packing.tolerance {
            return Ok(());
        }
        self.decide_packing(&PackingCache::from_env())
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn the_key_depends_on_every_bit_of_the_classes() {
        let a = key(&[(45e-6, 0.5), (130e-6, 0.5)]).0;
        assert_eq!(a, key(&[(45e-6, 0.5), (130e-6, 0.5)]).0);
        assert_ne!(
            a,
            key(&[(45e-6, 0.5), (130e-6 * (1.0 + f64::EPSILON), 0.5)]).0
        );
        assert_ne!(a, key(&[(130e-6, 0.5), (45e-6, 0.5)]).0);
    }
}
