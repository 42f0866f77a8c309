//! Mechanics of a soft-sphere packing under the generator's harmonic contact law: its
//! force-bearing contacts, the rattler-free backbone, the virial stress tensor and the
//! mechanical stability of the backbone (its Hessian positive definite).
//!
//! # Formula
//! In reduced units (lengths over the smallest diameter d_min), the pair law of
//! [`crate::jamming`]: U_ij = ½ k_ij δ_ij², k_ij = r_i + r_j, δ_ij = r_i + r_j − |d_ij| > 0, so the
//! contact force is f_ij = k_ij δ_ij (repulsive) along n_ij = d_ij/|d_ij|, d_ij = x_j − x_i by
//! minimum image. Stresses are in units of k/d_min, as the generator's pressure.
//!
//! - [`virial`]: σ = (1/V) Σ_c f_c n_c ⊗ d_c, its principal values;
//! - [`stability`]: the Hessian of the backbone, and whether it is positive definite.

pub mod backbone;
pub mod stability;
pub mod virial;

pub use backbone::{BackboneRule, BackboneStats, backbone_statistics};
pub use stability::{Stability, mechanical_stability};
pub use virial::{VirialStress, virial_stress};

use crate::PackingError;
use crate::contacts::ContactOptions;
use crate::io::Packing;
use nalgebra::Vector3;

/// A force-bearing (overlapping) contact, in reduced units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct HarmonicContact {
    pub(crate) i: usize,
    pub(crate) j: usize,
    /// x_j − x_i by minimum image.
    pub(crate) branch: Vector3<f64>,
    /// |x_j − x_i|.
    pub(crate) distance: f64,
    /// k_ij = r_i + r_j.
    pub(crate) stiffness: f64,
    /// f_ij = k_ij δ_ij > 0.
    pub(crate) force: f64,
}

/// The smallest diameter of a packing (m): the reduced unit of length.
pub(crate) fn unit_length_m(p: &Packing) -> f64 {
    2.0 * p.radii.iter().copied().fold(f64::INFINITY, f64::min)
}

/// The overlapping pairs of `p` with their harmonic forces (reduced units).
pub(crate) fn harmonic_contacts(p: &Packing) -> Result<Vec<HarmonicContact>, PackingError> {
    let unit = unit_length_m(p);
    // Gap tolerance 0: only pairs that overlap carry a force in the harmonic law; any overlap
    // short of coincident centres is a state of the law (an unconverged quench has deep ones).
    let options = ContactOptions {
        gap_tolerance: 0.0,
        max_overlap: f64::INFINITY,
        ..ContactOptions::default()
    };
    let pairs = crate::contacts::find_contacts(p, &options)?;
    Ok(pairs
        .into_iter()
        .filter_map(|(i, j)| {
            let branch = Vector3::from(p.branch_vector(i, j)) / unit;
            let distance = branch.norm();
            let sigma = (p.radii[i] + p.radii[j]) / unit;
            (distance < sigma && distance > 0.0).then_some(HarmonicContact {
                i,
                j,
                branch,
                distance,
                stiffness: sigma,
                force: sigma * (sigma - distance),
            })
        })
        .collect())
}

/// The backbone: the spheres left after removing, repeatedly, those with fewer than
/// `min_contacts` contacts (the rattlers: 4 in a frictionless packing, 2 in a frictional one,
/// [`BackboneRule`]). The `min_contacts`-core of the contact graph, independent of the removal
/// order.
pub(crate) fn backbone(
    n: usize,
    pairs: impl Iterator<Item = (usize, usize)> + Clone,
    min_contacts: usize,
) -> Vec<bool> {
    let mut incident: Vec<Vec<usize>> = vec![Vec::new(); n];
    for (i, j) in pairs.clone() {
        incident[i].push(j);
        incident[j].push(i);
    }
    let mut degree: Vec<usize> = incident.iter().map(Vec::len).collect();
    let mut alive = vec![true; n];
    let mut stack: Vec<usize> = (0..n).filter(|&i| degree[i] < min_contacts).collect();
    while let Some(i) = stack.pop() {
        if !alive[i] {
            continue;
        }
        alive[i] = false;
        for &other in &incident[i] {
            if alive[other] {
                degree[other] -= 1;
                if degree[other] < min_contacts {
                    stack.push(other);
                }
            }
        }
    }
    alive
}
