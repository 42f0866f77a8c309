//! The virial (Cauchy) stress tensor of a packing's contact forces.

use super::{harmonic_contacts, unit_length_m};
use crate::PackingError;
use crate::io::Packing;
use nalgebra::Matrix3;

/// The virial stress of a packing, in units of k/d_min (compression positive).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct VirialStress {
    /// σ (rows of the symmetric 3×3 matrix).
    pub tensor: [[f64; 3]; 3],
    /// Its eigenvalues, largest first.
    pub principal: [f64; 3],
    /// p = tr σ / 3: the generator's pressure.
    pub pressure: f64,
    /// q = √(3/2 σ′:σ′) (von Mises), σ′ the deviator: 0 for an isotropic state.
    pub deviatoric: f64,
}

/// The virial stress of the overlapping contacts of `p` under the harmonic law.
///
/// # Formula
/// σ = (1/V) Σ_c f_c n_c ⊗ d_c (reduced units: V in d_min³, f = k δ with k_ij = r_i + r_j), so
/// that tr σ/3 = (1/3V) Σ f |d| is the generator's pressure.
///
/// # Errors
/// An invalid packing or one whose contacts cannot be found ([`crate::contacts::find_contacts`]).
///
/// # References
/// J. Christoffersen, M. M. Mehrabadi, S. Nemat-Nasser, J. Appl. Mech. 48 (1981) 339 (the
/// micromechanical stress of a granular assembly).
///
/// ```
/// # use cohesion_packing::jamming::{JammingOptions, generate_jammed_packing};
/// # use cohesion_packing::mechanics::virial_stress;
/// let (packing, report) = generate_jammed_packing(&JammingOptions::monosize(64, 1e-4, 3), &mut |_| {})?;
/// let s = virial_stress(&packing)?;
/// assert!((s.pressure / report.pressure - 1.0).abs() < 1e-6);
/// # Ok::<(), cohesion_packing::PackingError>(())
/// ```
pub fn virial_stress(p: &Packing) -> Result<VirialStress, PackingError> {
    let unit = unit_length_m(p);
    let volume: f64 = p.lengths_m().iter().map(|l| l / unit).product();
    let mut sum = Matrix3::<f64>::zeros();
    for c in harmonic_contacts(p)? {
        sum += (c.force / c.distance) * c.branch * c.branch.transpose();
    }
    let sigma = sum / volume;
    let mut principal: Vec<f64> = sigma
        .symmetric_eigen()
        .eigenvalues
        .iter()
        .copied()
        .collect();
    principal.sort_by(|a, b| b.total_cmp(a));
    let pressure = sigma.trace() / 3.0;
    let deviator = sigma - Matrix3::identity() * pressure;
    Ok(VirialStress {
        tensor: [0, 1, 2].map(|r| [0, 1, 2].map(|c| sigma[(r, c)])),
        principal: [principal[0], principal[1], principal[2]],
        pressure,
        deviatoric: (1.5 * deviator.component_mul(&deviator).sum()).sqrt(),
    })
}
