//! Mechanical stability of a packing's backbone: is its Hessian positive definite?

use super::{HarmonicContact, backbone, harmonic_contacts};
use crate::PackingError;
use crate::io::Packing;
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::cholesky::{SymmetricOrdering, factorize_symbolic_cholesky};
use faer::sparse::{SparseColMat, Triplet};
use faer::{Par, Side};
use nalgebra::Matrix3;

/// Relative margin of the test: H − ε·max(diag H)·I must factor, ε = 1e-9. An exact zero mode
/// (a floppy network) then fails instead of passing on a rounding-error pivot of 1e-17, while a
/// jammed packing's softest mode (of order p and 1/L², far above 1e-9 k) passes.
pub const STABILITY_MARGIN: f64 = 1e-9;

/// The verdict on a packing's backbone.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Stability {
    /// Whether the backbone's Hessian (global translations pinned) is positive definite.
    pub positive_definite: bool,
    /// Spheres in the backbone (rattlers removed).
    pub backbone_spheres: usize,
    /// Contacts among them.
    pub backbone_contacts: usize,
    /// Unknowns of the Hessian: 3 × (backbone spheres − 1), one sphere pinned.
    pub degrees_of_freedom: usize,
    /// The sphere (index into the packing) at which the factorisation first met a non-positive
    /// pivot, when not positive definite.
    pub failing_sphere: Option<usize>,
    /// Why it is not positive definite, in words (empty when it is).
    pub reason: String,
}

/// Assembles the Hessian of the backbone of `p` and tests it for positive definiteness by a
/// sparse Cholesky factorisation (faer, approximate-minimum-degree ordering).
///
/// # Formula
/// Per contact the 3 × 3 block B = k nnᵀ − (f/r)(I − nnᵀ) (stiffness along the normal, the
/// pre-stress term across it); H_ii += B, H_jj += B, H_ij = H_ji −= B over the backbone contacts.
/// One backbone sphere is pinned (its three rows and columns removed: the periodic box's global
/// translations). Stable when H − ε max(diag H) I is positive definite ([`STABILITY_MARGIN`]).
///
/// # Errors
/// A packing that is not periodic on every axis (walls are not modelled, so translations and
/// rotations would be spurious zero modes), or whose contacts cannot be found.
///
/// # References
/// C. S. O'Hern, L. E. Silbert, A. J. Liu, S. R. Nagel, Phys. Rev. E 68 (2003) 011306 (the
/// dynamical matrix of jammed packings); M. van Hecke, J. Phys.: Condens. Matter 22 (2010)
/// 033101 (pre-stress and the stability of jammed packings).
///
/// ```
/// # use cohesion_packing::jamming::{JammingOptions, generate_jammed_packing};
/// # use cohesion_packing::mechanics::mechanical_stability;
/// let (packing, _) = generate_jammed_packing(&JammingOptions::monosize(64, 1e-4, 3), &mut |_| {})?;
/// assert!(mechanical_stability(&packing)?.positive_definite);
/// # Ok::<(), cohesion_packing::PackingError>(())
/// ```
pub fn mechanical_stability(p: &Packing) -> Result<Stability, PackingError> {
    if p.periodic.iter().any(|&a| !a) {
        return Err(PackingError::Invalid {
            parameter: "box",
            reason: "the stability check needs a box periodic on every axis (walls are not part of the harmonic model)".into(),
        });
    }
    let contacts = harmonic_contacts(p)?;
    // The generator's law is frictionless: its backbone is the 4-core.
    let alive = backbone(
        p.radii.len(),
        contacts.iter().map(|c| (c.i, c.j)),
        super::BackboneRule::Frictionless.min_contacts(),
    );
    let members: Vec<usize> = (0..alive.len()).filter(|&i| alive[i]).collect();
    let inner: Vec<&HarmonicContact> = contacts
        .iter()
        .filter(|c| alive[c.i] && alive[c.j])
        .collect();
    let mut verdict = Stability {
        positive_definite: false,
        backbone_spheres: members.len(),
        backbone_contacts: inner.len(),
        degrees_of_freedom: 3 * members.len().saturating_sub(1),
        failing_sphere: None,
        reason: String::new(),
    };
    if members.len() < 2 {
        verdict.reason = "no backbone: after removing the rattlers (fewer than 4 contacts, repeatedly) fewer than two spheres are left, so nothing is jammed".into();
        return Ok(verdict);
    }
    // Unknowns: 3 per backbone sphere but the first (pinned).
    let mut slot = vec![usize::MAX; alive.len()];
    for (k, &i) in members.iter().enumerate().skip(1) {
        slot[i] = 3 * (k - 1);
    }
    let triplets = assemble(&inner, &slot);
    let diag_max = triplets
        .iter()
        .filter(|t| t.row == t.col)
        .map(|t| t.val)
        .fold(0.0, f64::max);
    let dof = verdict.degrees_of_freedom;
    let mut shifted = triplets;
    shifted.extend((0..dof).map(|k| Triplet::new(k, k, -STABILITY_MARGIN * diag_max)));
    match first_non_positive_pivot(dof, &shifted)? {
        None => verdict.positive_definite = true,
        Some(k) => {
            let sphere = members[k / 3 + 1];
            verdict.failing_sphere = Some(sphere);
            verdict.reason = format!(
                "the Hessian is not positive definite: the factorisation fails at sphere {sphere} (line {}), a direction in which the backbone does not resist motion",
                p.lines.get(sphere).copied().unwrap_or(sphere + 1)
            );
        }
    }
    Ok(verdict)
}

/// The triplets of the backbone's Hessian (duplicates summed by faer), lower and upper.
fn assemble(contacts: &[&HarmonicContact], slot: &[usize]) -> Vec<Triplet<usize, usize, f64>> {
    let mut t = Vec::with_capacity(36 * contacts.len());
    for c in contacts {
        let n = c.branch / c.distance;
        let nn = n * n.transpose();
        let b: Matrix3<f64> =
            c.stiffness * nn - (c.force / c.distance) * (Matrix3::identity() - nn);
        let (si, sj) = (slot[c.i], slot[c.j]);
        for a in 0..3 {
            for d in 0..3 {
                let v = b[(a, d)];
                if si != usize::MAX {
                    t.push(Triplet::new(si + a, si + d, v));
                }
                if sj != usize::MAX {
                    t.push(Triplet::new(sj + a, sj + d, v));
                }
                if si != usize::MAX && sj != usize::MAX {
                    t.push(Triplet::new(si + a, sj + d, -v));
                    t.push(Triplet::new(sj + a, si + d, -v));
                }
            }
        }
    }
    t
}

/// The unknown (in the matrix's own numbering) at which the sparse Cholesky factorisation of
/// the symmetric `n × n` matrix first meets a non-positive pivot, or `None` when it factors.
///
/// faer reports the failing column as a 1-based position in its fill-reducing order (measured,
/// and pinned by this module's tests); the permutation maps it back.
fn first_non_positive_pivot(
    n: usize,
    triplets: &[Triplet<usize, usize, f64>],
) -> Result<Option<usize>, PackingError> {
    let failed = |what: String| PackingError::Invalid {
        parameter: "stability",
        reason: format!("the sparse factorisation could not run: {what}"),
    };
    let h = SparseColMat::<usize, f64>::try_new_from_triplets(n, n, triplets)
        .map_err(|e| failed(format!("{e:?}")))?;
    let symbolic = factorize_symbolic_cholesky(
        h.symbolic(),
        Side::Lower,
        SymmetricOrdering::Amd,
        Default::default(),
    )
    .map_err(|e| failed(format!("{e:?}")))?;
    let mut values = vec![0.0; symbolic.len_val()];
    let mut memory = MemBuffer::try_new(
        symbolic.factorize_numeric_llt_scratch::<f64>(Par::Seq, Default::default()),
    )
    .map_err(|e| failed(format!("{e:?}")))?;
    let outcome = symbolic.factorize_numeric_llt::<f64>(
        &mut values,
        h.as_ref(),
        Side::Lower,
        Default::default(),
        Par::Seq,
        MemStack::new(&mut memory),
        Default::default(),
    );
    match outcome {
        Ok(_) => Ok(None),
        Err(faer::linalg::cholesky::llt::factor::LltError::NonPositivePivot { index }) => {
            let position = index.saturating_sub(1).min(n.saturating_sub(1));
            Ok(Some(match symbolic.perm() {
                Some(perm) => perm.arrays().0[position],
                None => position,
            }))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A banded positive-definite matrix with one column made indefinite: the factorisation
    /// names that column, for small (simplicial) and large (supernodal) matrices.
    #[test]
    fn the_failing_unknown_is_named_in_the_original_numbering() {
        for n in [6usize, 300, 3000] {
            for bad in [0, n / 3, n - 1] {
                let mut t = Vec::new();
                for i in 0..n {
                    t.push(Triplet::new(i, i, if i == bad { -1.0 } else { 4.0 }));
                    for d in [1usize, 7] {
                        if i + d < n {
                            t.push(Triplet::new(i + d, i, 0.5));
                            t.push(Triplet::new(i, i + d, 0.5));
                        }
                    }
                }
                assert_eq!(first_non_positive_pivot(n, &t).unwrap(), Some(bad), "n {n}");
                t.retain(|x| !(x.row == bad && x.col == bad));
                t.push(Triplet::new(bad, bad, 4.0));
                assert_eq!(first_non_positive_pivot(n, &t).unwrap(), None, "n {n}");
            }
        }
    }
}
