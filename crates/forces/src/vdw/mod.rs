//! Non-retarded van der Waals interactions (Hamaker pairwise summation).
//!
//! | geometry | Derjaguin form | full form |
//! |---|---|---|
//! | plate–plate (per area) | [`plates::plate_plate`] | same (exact) |
//! | sphere–plane | [`sphere_plane::sphere_plane_derjaguin`] | [`sphere_plane::sphere_plane_full`] |
//! | sphere–sphere | [`sphere_sphere::sphere_sphere_derjaguin`] | [`sphere_sphere::sphere_sphere_full`] |
//! | crossed cylinders | [`cylinders::crossed_cylinders`] | — |
//! | parallel cylinders (per length) | [`cylinders::parallel_cylinders`] | — |
//!
//! Hamaker constants: [`hamaker`]; roughness (Rabinovich, factor K): [`roughness`]; the generic
//! Derjaguin lift of any plate–plate law: [`derjaguin`]. All forces are positive when attractive.

pub mod cylinders;
pub mod derjaguin;
pub mod hamaker;
pub mod named;
pub mod plates;
pub mod roughness;
pub mod sphere_plane;
pub mod sphere_sphere;

use crate::error::{ForceError, Result, check};

/// Force and energy of one van der Waals interaction.
///
/// Per unit area for plates (Pa, J/m²), per unit length for parallel cylinders (N/m, J/m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VdwInteraction {
    /// Force, positive when attractive (N, or Pa / N/m, see above).
    pub force_n: f64,
    /// Interaction energy, negative when attractive (J, or J/m² / J/m).
    pub energy_j: f64,
}

impl VdwInteraction {
    pub(crate) fn checked(model: &'static str, force_n: f64, energy_j: f64) -> Result<Self> {
        Ok(Self {
            force_n: check::finite_result(model, force_n)?,
            energy_j: check::finite_result(model, energy_j)?,
        })
    }
}

/// Which approximation of the pairwise sum to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VdwForm {
    /// Full Hamaker integration (sphere geometries; plates are exact either way).
    Full,
    /// Derjaguin (proximity) approximation, H ≪ R.
    Derjaguin,
}

/// The geometries of the van der Waals table (seed Table 3-1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum VdwGeometry {
    /// Two half-spaces; results per unit area.
    PlatePlate,
    /// A sphere and a half-space.
    SpherePlane {
        /// Sphere radius (m).
        radius_m: f64,
    },
    /// Two spheres (`r2_m = +∞` is a plane).
    SphereSphere {
        /// First radius (m).
        r1_m: f64,
        /// Second radius (m).
        r2_m: f64,
    },
    /// Two cylinders crossed at right angles.
    CrossedCylinders {
        /// First radius (m).
        r1_m: f64,
        /// Second radius (m).
        r2_m: f64,
    },
    /// Two parallel cylinders; results per unit length.
    ParallelCylinders {
        /// First radius (m).
        r1_m: f64,
        /// Second radius (m).
        r2_m: f64,
    },
}

impl VdwGeometry {
    /// The Derjaguin radius R_eff of [`derjaguin::lift_force_n`], where the lift applies.
    pub fn derjaguin_radius_m(self) -> Option<f64> {
        match self {
            Self::SpherePlane { radius_m } => Some(radius_m),
            Self::SphereSphere { r1_m, r2_m } => {
                Some(crate::geometry::reduced_radius_m(r1_m, r2_m))
            }
            Self::CrossedCylinders { r1_m, r2_m } => Some(r1_m.sqrt() * r2_m.sqrt()),
            Self::PlatePlate | Self::ParallelCylinders { .. } => None,
        }
    }

    /// The name used on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::PlatePlate => "plate-plate",
            Self::SpherePlane { .. } => "sphere-plane",
            Self::SphereSphere { .. } => "sphere-sphere",
            Self::CrossedCylinders { .. } => "crossed-cylinders",
            Self::ParallelCylinders { .. } => "parallel-cylinders",
        }
    }
}

/// Evaluates the van der Waals law of `geometry` in `form` at `separation_m` (> 0).
///
/// # Formula
/// Dispatches to the laws of the table above; see each for its formula and validity.
///
/// # References
/// Israelachvili, *Intermolecular and Surface Forces*, Table 13.1; seed Table 3-1.
///
/// ```
/// # use cohesion_forces::vdw::*;
/// let g = VdwGeometry::SphereSphere { r1_m: 5e-6, r2_m: 5e-6 };
/// let full = evaluate_vdw(g, VdwForm::Full, 1e-19, 4e-9).unwrap();
/// let derj = evaluate_vdw(g, VdwForm::Derjaguin, 1e-19, 4e-9).unwrap();
/// assert!((full.force_n / derj.force_n - 0.9984).abs() < 1e-4);
/// ```
pub fn evaluate_vdw(
    geometry: VdwGeometry,
    form: VdwForm,
    hamaker_j: f64,
    separation_m: f64,
) -> Result<VdwInteraction> {
    match (geometry, form) {
        (VdwGeometry::PlatePlate, _) => plates::plate_plate(hamaker_j, separation_m),
        (VdwGeometry::SpherePlane { radius_m }, VdwForm::Full) => {
            sphere_plane::sphere_plane_full(hamaker_j, radius_m, separation_m)
        }
        (VdwGeometry::SpherePlane { radius_m }, VdwForm::Derjaguin) => {
            sphere_plane::sphere_plane_derjaguin(hamaker_j, radius_m, separation_m)
        }
        (VdwGeometry::SphereSphere { r1_m, r2_m }, VdwForm::Full) => {
            sphere_sphere::sphere_sphere_full(hamaker_j, r1_m, r2_m, separation_m)
        }
        (VdwGeometry::SphereSphere { r1_m, r2_m }, VdwForm::Derjaguin) => {
            sphere_sphere::sphere_sphere_derjaguin(hamaker_j, r1_m, r2_m, separation_m)
        }
        (VdwGeometry::CrossedCylinders { r1_m, r2_m }, VdwForm::Derjaguin) => {
            cylinders::crossed_cylinders(hamaker_j, r1_m, r2_m, separation_m)
        }
        (VdwGeometry::ParallelCylinders { r1_m, r2_m }, VdwForm::Derjaguin) => {
            cylinders::parallel_cylinders(hamaker_j, r1_m, r2_m, separation_m)
        }
        (
            g @ (VdwGeometry::CrossedCylinders { .. } | VdwGeometry::ParallelCylinders { .. }),
            VdwForm::Full,
        ) => Err(ForceError::OutsideDomain {
            model: "vdw full",
            reason: format!(
                "no full Hamaker form is implemented for {} (only the Derjaguin form, H << R); use --form derjaguin",
                g.name()
            ),
        }),
    }
}
