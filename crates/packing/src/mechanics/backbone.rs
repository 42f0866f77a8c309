//! Contact statistics of the load-bearing spheres: the backbone of a packing, the k-core of its
//! force-bearing contact graph, by size class.
//!
//! # Formula
//! A sphere in a frictionless packing at mechanical equilibrium under a pressure carries load
//! only if it has at least d + 1 = 4 force-bearing contacts (forces along the normals cannot
//! balance with fewer unless all vanish). With friction the contact forces may lean off the
//! normals (within the friction cone), and two contacts can hold a sphere (two equal and opposite
//! forces along the chord between the contact points, when it is within the cone of each); one
//! never can. So the rule ([`BackboneRule`]) is k = 4 without friction, k = 2 with it. Removing,
//! repeatedly, every sphere with fewer than k overlapping (δ_ij > 0) contacts leaves the
//! backbone, independent of the removal order; the spheres removed are the rattlers. Per class
//! i: the backbone fraction b_i (backbone spheres over class spheres), Z_ij^b (contacts with
//! backbone class-j spheres per backbone class-i sphere) and the backbone's contact fractions
//! f_ij over unordered class pairs.
//!
//! The frictional rule is a necessary condition only: a sphere with two or three contacts is
//! kept though its forces may not balance within the cone. The overlaps are read as force-bearing
//! contacts, as the contact law of every DEM packing here (harmonic or Hertz, repulsive) makes
//! them.
//!
//! # References
//! C. S. O'Hern, L. E. Silbert, A. J. Liu, S. R. Nagel, Phys. Rev. E 68 (2003) 011306 (rattlers:
//! fewer than d + 1 contacts, removed recursively); A. Donev, S. Torquato, F. H. Stillinger,
//! Phys. Rev. E 71 (2005) 011105; I. Agnolin, J.-N. Roux, Phys. Rev. E 76 (2007) 061302
//! (frictional packings' force-carrying backbone and its coordination).

use super::harmonic_contacts;
use crate::PackingError;
use crate::contacts::{assign_classes, counted_particles};
use crate::io::Packing;
use crate::mixture::contact_fractions;

/// Which spheres can carry load: the rule that tells the backbone from the rattlers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum BackboneRule {
    /// Normal contact forces only (`cohesion pack`'s packings, a DEM run without friction): at
    /// least d + 1 = 4 force-bearing contacts.
    #[default]
    Frictionless,
    /// Frictional contacts (a DEM run with sliding friction): at least 2.
    Frictional,
}

impl BackboneRule {
    /// The fewest force-bearing contacts of a backbone sphere: 4 or 2.
    pub fn min_contacts(self) -> usize {
        match self {
            Self::Frictionless => 4,
            Self::Frictional => 2,
        }
    }

    /// The rule of a packing made with sliding friction `friction` (the DEM's μ): frictional for
    /// any μ > 0.
    pub fn for_friction(friction: f64) -> Self {
        if friction > 0.0 {
            Self::Frictional
        } else {
            Self::Frictionless
        }
    }
}

/// The backbone's statistics by size class (classes ordered by diameter, finest first).
#[derive(Debug, Clone, PartialEq)]
pub struct BackboneStats {
    /// The fewest force-bearing contacts of a backbone sphere: 4 (frictionless) or 2
    /// (frictional), [`BackboneRule::min_contacts`].
    pub min_contacts: usize,
    /// Counted spheres of each class (periodic axes: all; walls: those a largest diameter away).
    pub counts: Vec<usize>,
    /// b_i: the fraction of each class's counted spheres in the backbone.
    pub backbone_fractions: Vec<f64>,
    /// Contacts per backbone sphere among the counted backbone spheres (6 at isostaticity).
    pub coordination: f64,
    /// Z_ij^b: backbone class-j neighbours per counted backbone class-i sphere (0 for a class
    /// with none in the backbone).
    pub partial_coordination: Vec<Vec<f64>>,
    /// f_ij of the backbone's contacts over unordered class pairs, keyed "i-j", summing to 1
    /// (all 0 when the backbone is empty).
    pub contact_fractions: Vec<(String, f64)>,
}

/// The backbone statistics of a packing whose force-bearing contacts are its overlaps, by the
/// rule `rule`; classes by `class_edges_m` (diameters, m) or, with `None`, by distinct radii.
///
/// # Errors
/// [`PackingError::Invalid`] for bad class edges, more than 64 distinct radii without edges, or
/// no counted sphere.
///
/// ```
/// # use cohesion_packing::{io::read_packing, mechanics::backbone_statistics};
/// // Simple cubic lattice squeezed by 1 %: every sphere has 6 force-bearing contacts.
/// let mut text = String::from("# box 0 3.96 0 3.96 0 3.96 periodic\n");
/// for i in 0..4 { for j in 0..4 { for k in 0..4 {
///     text += &format!("{} {} {} 0.5\n", 0.99 * i as f64, 0.99 * j as f64, 0.99 * k as f64);
/// }}}
/// # use cohesion_packing::mechanics::BackboneRule;
/// let p = read_packing(text.as_bytes()).unwrap();
/// let s = backbone_statistics(&p, None, BackboneRule::Frictionless).unwrap();
/// assert_eq!(s.backbone_fractions, vec![1.0]);
/// assert_eq!(s.coordination, 6.0);
/// assert_eq!(s.min_contacts, 4);
/// ```
pub fn backbone_statistics(
    p: &Packing,
    class_edges_m: Option<&[f64]>,
    rule: BackboneRule,
) -> Result<BackboneStats, PackingError> {
    let contacts = harmonic_contacts(p)?;
    let n = p.radii.len();
    let alive = super::backbone(n, contacts.iter().map(|c| (c.i, c.j)), rule.min_contacts());
    let (class, k) = assign_classes(&p.radii, class_edges_m)?;
    let counted = counted_particles(p);
    let mut counts = vec![0usize; k];
    let mut in_backbone = vec![0usize; k];
    for i in (0..n).filter(|&i| counted[i]) {
        counts[class[i]] += 1;
        in_backbone[class[i]] += usize::from(alive[i]);
    }
    if counts.iter().sum::<usize>() == 0 {
        return Err(PackingError::Invalid {
            parameter: "packing",
            reason: "every particle lies within one largest diameter of a wall: nothing to count"
                .into(),
        });
    }
    let mut ends = vec![vec![0usize; k]; k];
    for c in contacts.iter().filter(|c| alive[c.i] && alive[c.j]) {
        if counted[c.i] {
            ends[class[c.i]][class[c.j]] += 1;
        }
        if counted[c.j] {
            ends[class[c.j]][class[c.i]] += 1;
        }
    }
    let per = |e: usize, m: usize| if m > 0 { e as f64 / m as f64 } else { 0.0 };
    let z: Vec<Vec<f64>> = ends
        .iter()
        .zip(&in_backbone)
        .map(|(row, &m)| row.iter().map(|&e| per(e, m)).collect())
        .collect();
    let backbone_n: usize = in_backbone.iter().sum();
    let total_ends: usize = ends.iter().flatten().sum();
    let number: Vec<f64> = in_backbone.iter().map(|&m| per(m, backbone_n)).collect();
    let fractions = contact_fractions(&number, &z);
    Ok(BackboneStats {
        backbone_fractions: in_backbone
            .iter()
            .zip(&counts)
            .map(|(&b, &m)| per(b, m))
            .collect(),
        coordination: per(total_ends, backbone_n),
        partial_coordination: z,
        contact_fractions: fractions
            .into_iter()
            .map(|((i, j), f)| (format!("{i}-{j}"), f))
            .collect(),
        counts,
        min_contacts: rule.min_contacts(),
    })
}

#[cfg(test)]
pub(crate) mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::io::read_packing;

    /// The packing text of a simple cubic lattice of 64 unit spheres in a periodic box, squeezed
    /// by 1 % (six overlapping contacts each): the tests' backbone.
    pub(crate) fn squeezed_lattice() -> String {
        let mut text = String::from("# box 0 3.96 0 3.96 0 3.96 periodic\n");
        for i in 0..4 {
            for j in 0..4 {
                for k in 0..4 {
                    let (x, y, z) = (0.99 * i as f64, 0.99 * j as f64, 0.99 * k as f64);
                    text += &format!("{x} {y} {z} 0.5\n");
                }
            }
        }
        text
    }

    /// A squeezed simple cubic lattice of 64 large spheres with one small sphere in a cell's
    /// centre: the small sphere touches nothing (a rattler); the lattice is all backbone.
    #[test]
    fn a_sphere_in_a_cage_is_a_rattler_and_the_cage_is_backbone() {
        let mut text = squeezed_lattice();
        text += "0.495 0.495 0.495 0.1\n";
        let s = backbone_statistics(
            &read_packing(text.as_bytes()).unwrap(),
            None,
            BackboneRule::Frictionless,
        )
        .unwrap();
        assert_eq!(s.counts, vec![1, 64]);
        assert_eq!(s.backbone_fractions, vec![0.0, 1.0]);
        assert_eq!(s.partial_coordination, vec![vec![0.0, 0.0], vec![0.0, 6.0]]);
        assert_eq!(
            s.contact_fractions,
            vec![
                ("0-0".into(), 0.0),
                ("0-1".into(), 0.0),
                ("1-1".into(), 1.0)
            ]
        );
    }

    /// A chain of spheres each touching two others (a ring through the periodic box) has no
    /// 4-core: every sphere rattles, the statistics are zeros, not NaN.
    #[test]
    fn a_packing_without_a_backbone_gives_zeros() {
        let mut text = String::from("# box 0 3.96 0 10 0 10 periodic\n");
        for i in 0..4 {
            text += &format!("{} 5 5 0.5\n", 0.99 * i as f64);
        }
        let s = backbone_statistics(
            &read_packing(text.as_bytes()).unwrap(),
            None,
            BackboneRule::Frictionless,
        )
        .unwrap();
        assert_eq!(s.backbone_fractions, vec![0.0]);
        assert_eq!(s.coordination, 0.0);
        assert!(s.contact_fractions.iter().all(|(_, f)| *f == 0.0));
    }

    /// The same ring with friction is all backbone (two contacts can hold a frictional sphere),
    /// and a sphere that touches the ring once rattles under either rule.
    #[test]
    fn a_frictional_ring_carries_load_and_a_sphere_on_one_contact_does_not() {
        let mut text = String::from("# box 0 3.96 0 10 0 10 periodic\n");
        for i in 0..4 {
            text += &format!("{} 5 5 0.5\n", 0.99 * i as f64);
        }
        // Touching the first ring sphere from above (overlap 0.01 of a diameter), nothing else.
        text += "0 5.99 5 0.5\n";
        let p = read_packing(text.as_bytes()).unwrap();
        let frictional = backbone_statistics(&p, None, BackboneRule::Frictional).unwrap();
        assert_eq!(frictional.min_contacts, 2);
        assert_eq!(frictional.backbone_fractions, vec![0.8]);
        assert_eq!(frictional.coordination, 2.0);
        let frictionless = backbone_statistics(&p, None, BackboneRule::Frictionless).unwrap();
        assert_eq!(frictionless.min_contacts, 4);
        assert_eq!(frictionless.backbone_fractions, vec![0.0]);
        assert_eq!(BackboneRule::for_friction(0.3), BackboneRule::Frictional);
        assert_eq!(BackboneRule::for_friction(0.0), BackboneRule::Frictionless);
    }
}
