//! Packing statistics measured in a packing file or a DEM dump (`packing.contacts_file`): the
//! packing fraction, mean coordination and partial coordination numbers that then drive the
//! strength instead of the analytic packing models.

use crate::error::{PercError, Result};
use cohesion_packing::contacts::{ContactOptions, ContactStats, contact_statistics};
use cohesion_packing::io::{read_lammps_dump, read_packing};
use std::io::BufRead;
use std::path::Path;

/// Relative difference up to which a class of the file is a class of the scene.
const CLASS_MATCH: f64 = 0.02;

/// What a packing file says about its contacts.
#[derive(Debug, Clone, PartialEq)]
pub struct MeasuredPacking {
    /// The file (as the scene names it).
    pub file: String,
    /// Spheres counted (away from walls).
    pub particles: usize,
    /// Σ sphere volumes / box volume.
    pub packing_fraction: f64,
    /// Mean coordination 2C/N (rattlers included).
    pub mean_coordination: f64,
    /// Class diameters (m), ascending.
    pub class_diameters_m: Vec<f64>,
    /// Mass (volume) fractions of the classes among the counted spheres.
    pub class_mass_fractions: Vec<f64>,
    /// Z_ij: mean number of class-j neighbours of a class-i sphere.
    pub partial_coordination: Vec<Vec<f64>>,
}

impl MeasuredPacking {
    /// Reads and analyses a packing file (`x y z r` lines with a `# box` header) or a
    /// LAMMPS/LIGGGHTS text dump (recognised by its `ITEM:` lines), with the contact analysis of
    /// `cohesion contacts` at its default gap tolerance (1e-3 of the smaller diameter).
    pub fn read(path: &Path, name: &str) -> Result<Self> {
        let bad = |message: String| PercError::Scene {
            location: String::new(),
            message: format!("packing.contacts_file = '{name}': {message}"),
        };
        // A regular file only (not a device or a pipe that never ends).
        let meta = std::fs::metadata(path).map_err(|e| bad(e.to_string()))?;
        if !meta.is_file() {
            return Err(bad("not a regular file".into()));
        }
        let file = std::fs::File::open(path).map_err(|e| bad(e.to_string()))?;
        let mut reader = std::io::BufReader::with_capacity(1 << 16, file);
        let dump = reader
            .fill_buf()
            .map(|head| {
                String::from_utf8_lossy(head)
                    .trim_start()
                    .starts_with("ITEM:")
            })
            .map_err(|e| bad(e.to_string()))?;
        let packing = if dump {
            read_lammps_dump(reader)
        } else {
            read_packing(reader)
        }
        .map_err(|e| bad(e.to_string()))?;
        let stats = contact_statistics(&packing, &ContactOptions::default())
            .map_err(|e| bad(e.to_string()))?;
        Self::from_statistics(name, &stats).map_err(|e| bad(e.to_string()))
    }

    /// The measured quantities of a contact analysis.
    pub fn from_statistics(name: &str, stats: &ContactStats) -> Result<Self> {
        if stats.particles == 0 || stats.contacts == 0 {
            return Err(PercError::Unsupported {
                model: "measured packing",
                reason: "the packing has no counted particles or no contacts".into(),
            });
        }
        let volumes: Vec<f64> = stats
            .classes
            .iter()
            .map(|c| c.count as f64 * c.radius_m.powi(3))
            .collect();
        let total: f64 = volumes.iter().sum();
        Ok(Self {
            file: name.to_owned(),
            particles: stats.particles,
            packing_fraction: stats.packing_fraction,
            mean_coordination: stats.mean_coordination,
            class_diameters_m: stats.classes.iter().map(|c| 2.0 * c.radius_m).collect(),
            class_mass_fractions: volumes.iter().map(|v| v / total).collect(),
            partial_coordination: stats.partial_coordination.clone(),
        })
    }

    /// The measured quantities of a frictionless packing's load-bearing spheres: as
    /// [`Self::from_statistics`], with Z_ij those of the backbone (the 4-core of the
    /// force-bearing contacts) per sphere of each class, rattlers with none, and the mean
    /// coordination theirs, as the default mixture model predicts them.
    pub fn load_bearing(
        name: &str,
        stats: &ContactStats,
        backbone: &cohesion_packing::mechanics::BackboneStats,
    ) -> Result<Self> {
        let mut m = Self::from_statistics(name, stats)?;
        if backbone.counts != stats.classes.iter().map(|c| c.count).collect::<Vec<_>>() {
            return Err(PercError::Unsupported {
                model: "measured packing",
                reason: "the backbone's classes are not the contact analysis's".into(),
            });
        }
        let total: usize = backbone.counts.iter().sum();
        m.partial_coordination = backbone
            .partial_coordination
            .iter()
            .zip(&backbone.backbone_fractions)
            .map(|(row, b)| row.iter().map(|z| b * z).collect())
            .collect();
        m.mean_coordination = m
            .partial_coordination
            .iter()
            .zip(&backbone.counts)
            .map(|(row, &c)| c as f64 / total.max(1) as f64 * row.iter().sum::<f64>())
            .sum();
        Ok(m)
    }

    /// Z_ij and the file's mass fractions in the order of the scene's class diameters (each
    /// scene class matched to the nearest file class, within 2 % of its diameter, one to one),
    /// or an error naming both lists.
    pub fn classes_for(&self, scene_diameters_m: &[f64]) -> Result<(Vec<Vec<f64>>, Vec<f64>)> {
        let mismatch = || PercError::Scene {
            location: String::new(),
            message: format!(
                "packing.contacts_file = '{}': its size classes {:?} um do not match the scene's {:?} um (within {} %)",
                self.file,
                self.class_diameters_m
                    .iter()
                    .map(|d| d * 1e6)
                    .collect::<Vec<_>>(),
                scene_diameters_m
                    .iter()
                    .map(|d| d * 1e6)
                    .collect::<Vec<_>>(),
                100.0 * CLASS_MATCH
            ),
        };
        if scene_diameters_m.len() != self.class_diameters_m.len() {
            return Err(mismatch());
        }
        // Each scene class takes the nearest file class, which must be within CLASS_MATCH.
        let index: Vec<usize> = scene_diameters_m
            .iter()
            .map(|&d| {
                let distance = |f: f64| ((f - d) / d).abs();
                self.class_diameters_m
                    .iter()
                    .enumerate()
                    .min_by(|a, b| distance(*a.1).total_cmp(&distance(*b.1)))
                    .filter(|(_, f)| distance(**f) <= CLASS_MATCH)
                    .map(|(i, _)| i)
                    .ok_or_else(mismatch)
            })
            .collect::<Result<_>>()?;
        let mut seen = index.clone();
        seen.sort_unstable();
        seen.dedup();
        if seen.len() != index.len() {
            return Err(mismatch());
        }
        let z = index
            .iter()
            .map(|&i| {
                index
                    .iter()
                    .map(|&j| self.partial_coordination[i][j])
                    .collect()
            })
            .collect();
        let x = index
            .iter()
            .map(|&i| self.class_mass_fractions[i])
            .collect();
        Ok((z, x))
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use cohesion_packing::mechanics::{BackboneRule, backbone_statistics};

    /// A squeezed simple cubic lattice of 64 spheres with a small sphere touching one of them
    /// (two force-bearing contacts would not hold it): within the gap tolerance the small
    /// sphere has a contact, in the backbone it has none and the lattice keeps its 6.
    #[test]
    fn a_rattler_has_contacts_but_no_load_bearing_ones() {
        let mut text = String::from("# box 0 3.96 0 3.96 0 3.96 periodic\n");
        for i in 0..4 {
            for j in 0..4 {
                for k in 0..4 {
                    let (x, y, z) = (0.99 * i as f64, 0.99 * j as f64, 0.99 * k as f64);
                    text += &format!("{x} {y} {z} 0.5\n");
                }
            }
        }
        // Touching the sphere at the origin along the cell diagonal, overlapping it slightly.
        let c = (0.5 + 0.1 - 1e-3) / 3f64.sqrt();
        text += &format!("{c} {c} {c} 0.1\n");
        let p = read_packing(text.as_bytes()).unwrap();
        let stats = contact_statistics(&p, &ContactOptions::default()).unwrap();
        let all = MeasuredPacking::from_statistics("cage", &stats).unwrap();
        assert_eq!(all.partial_coordination[0][1], 1.0);
        let b = backbone_statistics(&p, None, BackboneRule::Frictionless).unwrap();
        let lb = MeasuredPacking::load_bearing("cage", &stats, &b).unwrap();
        assert_eq!(
            lb.partial_coordination,
            vec![vec![0.0, 0.0], vec![0.0, 6.0]]
        );
        assert!((lb.mean_coordination - 64.0 * 6.0 / 65.0).abs() < 1e-12);
        assert_eq!(lb.class_mass_fractions, all.class_mass_fractions);
    }
}
