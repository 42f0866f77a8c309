//! The fabric tensor of a contact network: how contact directions are distributed.
//!
//! # Formula
//! F = (1/N_c) Σ_c n_c ⊗ n_c over the N_c contacts, n_c the unit vector between the two centres
//! (minimum image on periodic axes); tr F = 1, F = I/3 for an isotropic network. Its eigenvalues
//! (descending) are the principal fabric; the deviatoric anisotropy is the von Mises norm of the
//! deviator, a = √(3/2 F′:F′), F′ = F − I/3: 0 when isotropic, 1/2 for contacts in one plane
//! spread evenly in it, 1 for contacts along one axis.
//!
//! # References
//! M. Satake, in *Deformation and Failure of Granular Materials* (1982) 63 (the fabric tensor);
//! L. Rothenburg, R. J. Bathurst, Géotechnique 39 (1989) 601 (anisotropy and shear strength).

use crate::io::Packing;
use nalgebra::{Matrix3, Vector3};

/// The fabric of a set of contacts.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Fabric {
    /// The contacts it is averaged over.
    pub contacts: usize,
    /// F = ⟨n ⊗ n⟩ (rows of the symmetric 3×3 matrix).
    pub tensor: [[f64; 3]; 3],
    /// Its eigenvalues, largest first (they sum to 1).
    pub eigenvalues: [f64; 3],
    /// √(3/2 F′:F′), F′ the deviator: 0 isotropic, 1/2 planar, 1 uniaxial.
    pub deviatoric_anisotropy: f64,
}

/// The unit branch vector of a contact (minimum image on periodic axes).
fn direction(p: &Packing, i: usize, j: usize) -> Option<Vector3<f64>> {
    Vector3::from(p.branch_vector(i, j)).try_normalize(0.0)
}

/// The fabric of `contacts` (pairs of sphere indices) in packing `p`; `None` without contacts.
///
/// ```
/// # use cohesion_packing::{io::read_packing, contacts::*, fabric::fabric};
/// // Simple cubic lattice: contacts along the three axes, F = I/3.
/// let mut text = String::from("# box 0 4 0 4 0 4 periodic\n");
/// for i in 0..4 { for j in 0..4 { for k in 0..4 {
///     text += &format!("{}.5 {}.5 {}.5 0.5\n", i, j, k);
/// }}}
/// let p = read_packing(text.as_bytes()).unwrap();
/// let f = fabric(&p, &find_contacts(&p, &ContactOptions::default()).unwrap()).unwrap();
/// assert!(f.eigenvalues.iter().all(|e| (e - 1.0 / 3.0).abs() < 1e-12));
/// assert!(f.deviatoric_anisotropy < 1e-12);
/// ```
pub fn fabric(p: &Packing, contacts: &[(usize, usize)]) -> Option<Fabric> {
    let mut sum = Matrix3::<f64>::zeros();
    let mut count = 0;
    for &(i, j) in contacts {
        if let Some(n) = direction(p, i, j) {
            sum += n * n.transpose();
            count += 1;
        }
    }
    if count == 0 {
        return None;
    }
    let f = sum / count as f64;
    let mut eigenvalues: Vec<f64> = f.symmetric_eigen().eigenvalues.iter().copied().collect();
    eigenvalues.sort_by(|a, b| b.total_cmp(a));
    let deviator = f - Matrix3::identity() * (f.trace() / 3.0);
    let anisotropy = (1.5 * deviator.component_mul(&deviator).sum()).sqrt();
    Some(Fabric {
        contacts: count,
        tensor: [0, 1, 2].map(|r| [0, 1, 2].map(|c| f[(r, c)])),
        eigenvalues: [eigenvalues[0], eigenvalues[1], eigenvalues[2]],
        deviatoric_anisotropy: anisotropy,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contacts::{ContactOptions, find_contacts};

    /// A periodic lattice of `cells`³ unit cells of edge `a` with the given basis, radius r.
    fn lattice(basis: &[[f64; 3]], a: f64, cells: usize, r: f64, edge: [f64; 3]) -> Packing {
        let mut centres = Vec::new();
        for i in 0..cells {
            for j in 0..cells {
                for k in 0..cells {
                    for b in basis {
                        centres.push([
                            (i as f64 + b[0]) * a * edge[0],
                            (j as f64 + b[1]) * a * edge[1],
                            (k as f64 + b[2]) * a * edge[2],
                        ]);
                    }
                }
            }
        }
        let n = centres.len();
        Packing {
            box_min: [0.0; 3],
            box_max: edge.map(|e| cells as f64 * a * e),
            periodic: [true; 3],
            centres,
            radii: vec![r; n],
            lines: (1..=n).collect(),
        }
    }

    fn fabric_of(p: &Packing) -> Fabric {
        fabric(p, &find_contacts(p, &ContactOptions::default()).unwrap()).unwrap()
    }

    #[test]
    fn cubic_lattices_are_isotropic() {
        let sc = lattice(&[[0.0; 3]], 1.0, 4, 0.5, [1.0; 3]);
        // BCC: nearest neighbours along the body diagonals, at a√3/2.
        let bcc = lattice(&[[0.0; 3], [0.5; 3]], 1.0, 4, 3f64.sqrt() / 4.0, [1.0; 3]);
        // FCC: 12 neighbours at a/√2.
        let fcc = lattice(
            &[
                [0.0, 0.0, 0.0],
                [0.5, 0.5, 0.0],
                [0.5, 0.0, 0.5],
                [0.0, 0.5, 0.5],
            ],
            1.0,
            4,
            0.5 / 2f64.sqrt(),
            [1.0; 3],
        );
        for (name, p, per_sphere) in [("sc", sc, 6), ("bcc", bcc, 8), ("fcc", fcc, 12)] {
            let f = fabric_of(&p);
            assert_eq!(f.contacts, p.radii.len() * per_sphere / 2, "{name}");
            for e in f.eigenvalues {
                assert!((e - 1.0 / 3.0).abs() < 1e-12, "{name}: {:?}", f.eigenvalues);
            }
            assert!(f.deviatoric_anisotropy < 1e-12, "{name}");
        }
    }

    #[test]
    fn a_square_planar_lattice_has_planar_fabric() {
        // Touching in x and y; layers 1.5 diameters apart in z, beyond the gap tolerance.
        let p = lattice(&[[0.0; 3]], 1.0, 4, 0.5, [1.0, 1.0, 1.5]);
        let f = fabric_of(&p);
        let want = [0.5, 0.5, 0.0];
        for (e, w) in f.eigenvalues.iter().zip(want) {
            assert!((e - w).abs() < 1e-12, "{:?}", f.eigenvalues);
        }
        assert!((f.deviatoric_anisotropy - 0.5).abs() < 1e-12);
        assert!((f.tensor[2][2]).abs() < 1e-12);
    }
}
