//! The van der Waals interaction of a pair given by name, as batch files and bindings give it:
//! a geometry name, the radii it needs, a form and an optional plane roughness.

use super::roughness::{Roughness, rabinovich_rough_sphere_plane};
use super::{VdwForm, VdwGeometry, VdwInteraction, evaluate_vdw};
use crate::error::{ForceError, Result};

/// The names [`VdwGeometry::from_name`] takes, in words.
const GEOMETRY_NAMES: &str =
    "plate-plate, sphere-plane, sphere-sphere, crossed-cylinders or parallel-cylinders";

impl VdwGeometry {
    /// The geometry called `name` ([`VdwGeometry::name`]) with the radii it needs: none for
    /// plate-plate, `r1_m` for sphere-plane, both for the others. Radii a geometry does not use
    /// are ignored; their range is checked by the law that uses them.
    ///
    /// # Errors
    /// [`ForceError::UnknownName`] for another name, [`ForceError::Missing`] for a radius the
    /// geometry needs.
    ///
    /// ```
    /// # use cohesion_forces::vdw::VdwGeometry;
    /// let g = VdwGeometry::from_name("sphere-plane", Some(1e-6), None).unwrap();
    /// assert_eq!(g, VdwGeometry::SpherePlane { radius_m: 1e-6 });
    /// let e = VdwGeometry::from_name("crossed-cylinders", Some(1e-6), None).unwrap_err();
    /// assert_eq!(e.to_string(), "r2_m is required for geometry crossed-cylinders");
    /// ```
    pub fn from_name(name: &str, r1_m: Option<f64>, r2_m: Option<f64>) -> Result<Self> {
        let need = |v: Option<f64>, parameter: &'static str| {
            v.ok_or_else(|| ForceError::Missing {
                parameter,
                needed_by: format!("for geometry {name}"),
            })
        };
        Ok(match name {
            "plate-plate" => Self::PlatePlate,
            "sphere-plane" => Self::SpherePlane {
                radius_m: need(r1_m, "r1_m")?,
            },
            "sphere-sphere" => Self::SphereSphere {
                r1_m: need(r1_m, "r1_m")?,
                r2_m: need(r2_m, "r2_m")?,
            },
            "crossed-cylinders" => Self::CrossedCylinders {
                r1_m: need(r1_m, "r1_m")?,
                r2_m: need(r2_m, "r2_m")?,
            },
            "parallel-cylinders" => Self::ParallelCylinders {
                r1_m: need(r1_m, "r1_m")?,
                r2_m: need(r2_m, "r2_m")?,
            },
            other => {
                return Err(ForceError::UnknownName {
                    parameter: "geometry",
                    value: other.into(),
                    valid: GEOMETRY_NAMES,
                });
            }
        })
    }
}

/// The law a pair is evaluated with: `rabinovich-rough` with a roughness, `exact` for
/// plate-plate (no approximation to name), else the form asked for (`full`, `derjaguin`).
pub fn vdw_law_name(geometry: VdwGeometry, form: VdwForm, rough: bool) -> &'static str {
    match (geometry, form, rough) {
        (_, _, true) => "rabinovich-rough",
        (VdwGeometry::PlatePlate, _, false) => "exact",
        (_, VdwForm::Full, false) => "full",
        (_, VdwForm::Derjaguin, false) => "derjaguin",
    }
}

/// The interaction of a smooth pair ([`evaluate_vdw`]) or, with a plane roughness
/// (`roughness_rms_m` and `asperity_spacing_m` together), of a sphere on a rough plane
/// ([`rabinovich_rough_sphere_plane`]).
///
/// # Formula
/// That of the law it dispatches to.
///
/// # Errors
/// [`ForceError::Missing`] for one roughness parameter without the other,
/// [`ForceError::Inapplicable`] for a roughness on another geometry than sphere-plane, and the
/// errors of the law.
///
/// # References
/// Israelachvili, *Intermolecular and Surface Forces*, Table 13.1; Rabinovich et al., J.
/// Colloid Interface Sci. 232 (2000) 17–24.
///
/// ```
/// # use cohesion_forces::vdw::{VdwForm, VdwGeometry, named::evaluate_named_vdw};
/// let g = VdwGeometry::SpherePlane { radius_m: 10e-6 };
/// let smooth = evaluate_named_vdw(g, VdwForm::Full, 6.5e-20, 4e-10, (None, None)).unwrap();
/// let rough = evaluate_named_vdw(g, VdwForm::Full, 6.5e-20, 4e-10, (Some(5e-9), Some(100e-9))).unwrap();
/// assert!(rough.force_n.abs() < smooth.force_n.abs());
/// ```
pub fn evaluate_named_vdw(
    geometry: VdwGeometry,
    form: VdwForm,
    hamaker_j: f64,
    separation_m: f64,
    (roughness_rms_m, asperity_spacing_m): (Option<f64>, Option<f64>),
) -> Result<VdwInteraction> {
    match (roughness_rms_m, asperity_spacing_m) {
        (None, None) => evaluate_vdw(geometry, form, hamaker_j, separation_m),
        (Some(rms), Some(spacing)) => match geometry {
            VdwGeometry::SpherePlane { radius_m } => {
                let roughness = Roughness::new(rms, spacing)?;
                rabinovich_rough_sphere_plane(hamaker_j, radius_m, roughness, separation_m)
            }
            other => Err(ForceError::Inapplicable {
                parameter: "roughness_rms_m",
                reason: format!(
                    "the Rabinovich roughness model applies to sphere-plane, not {}",
                    other.name()
                ),
            }),
        },
        (Some(_), None) => Err(ForceError::Missing {
            parameter: "asperity_spacing_m",
            needed_by: "with roughness_rms_m".into(),
        }),
        (None, Some(_)) => Err(ForceError::Missing {
            parameter: "roughness_rms_m",
            needed_by: "with asperity_spacing_m".into(),
        }),
    }
}
