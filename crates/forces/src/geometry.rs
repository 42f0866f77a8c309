//! Contact geometries of one pair of bodies and their effective radii.

use crate::error::{ForceError, Result, check};

/// A sphere against a flat plane, or two spheres.
///
/// `SphereSphere` accepts `r2_m = +∞`, which is a plane: every law tends continuously to its
/// sphere–plane form as `r2_m` grows.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Geometry {
    /// A sphere of radius `radius_m` and a plane.
    SpherePlane {
        /// Sphere radius (m).
        radius_m: f64,
    },
    /// Two spheres of radii `r1_m` and `r2_m`.
    SphereSphere {
        /// First radius (m).
        r1_m: f64,
        /// Second radius (m); `+∞` for a plane.
        r2_m: f64,
    },
}

impl Geometry {
    /// A sphere on a plane; the radius must be positive and finite.
    pub fn sphere_plane(radius_m: f64) -> Result<Self> {
        Ok(Self::SpherePlane {
            radius_m: check::positive("r1_m", radius_m)?,
        })
    }

    /// Two spheres; `r1_m` positive and finite, `r2_m` positive (may be `+∞`).
    pub fn sphere_sphere(r1_m: f64, r2_m: f64) -> Result<Self> {
        let r1_m = check::positive("r1_m", r1_m)?;
        if !(r2_m > 0.0) {
            return Err(ForceError::OutOfRange {
                parameter: "r2_m",
                value: r2_m,
                valid: "> 0 (may be +inf for a plane)",
            });
        }
        Ok(Self::SphereSphere { r1_m, r2_m })
    }

    /// The geometry named `sphere-plane` or `sphere-sphere` (the names of the command line and
    /// of batch files), with its radii: a plane has no second radius, so `r2_m` is not used
    /// there; two spheres need it.
    ///
    /// # Errors
    /// [`ForceError::UnknownName`] for another name, [`ForceError::Missing`] for two spheres
    /// without `r2_m`, and the range errors of [`Geometry::sphere_plane`] and
    /// [`Geometry::sphere_sphere`].
    ///
    /// ```
    /// # use cohesion_forces::Geometry;
    /// let g = Geometry::from_name("sphere-sphere", 10e-6, Some(20e-6)).unwrap();
    /// assert_eq!(g.smaller_radius_m(), 10e-6);
    /// let e = Geometry::from_name("sphere-sphere", 10e-6, None).unwrap_err();
    /// assert_eq!(e.to_string(), "r2_m is required for geometry sphere-sphere");
    /// assert!(Geometry::from_name("sphere-cube", 1.0, None).is_err());
    /// ```
    pub fn from_name(name: &str, r1_m: f64, r2_m: Option<f64>) -> Result<Self> {
        match name {
            "sphere-plane" => Self::sphere_plane(r1_m),
            "sphere-sphere" => {
                let r2_m = r2_m.ok_or_else(|| ForceError::Missing {
                    parameter: "r2_m",
                    needed_by: "for geometry sphere-sphere".into(),
                })?;
                Self::sphere_sphere(r1_m, r2_m)
            }
            other => Err(ForceError::UnknownName {
                parameter: "geometry",
                value: other.into(),
                valid: "sphere-sphere or sphere-plane",
            }),
        }
    }

    /// The name [`Geometry::from_name`] takes.
    pub fn name(self) -> &'static str {
        match self {
            Self::SpherePlane { .. } => "sphere-plane",
            Self::SphereSphere { .. } => "sphere-sphere",
        }
    }

    /// Reduced radius R₁R₂/(R₁+R₂) (sphere–plane: R), the Derjaguin radius of two spheres.
    pub fn reduced_radius_m(self) -> f64 {
        match self {
            Self::SpherePlane { radius_m } => radius_m,
            Self::SphereSphere { r1_m, r2_m } => reduced_radius_m(r1_m, r2_m),
        }
    }

    /// Harmonic radius R* = 2R₁R₂/(R₁+R₂) (sphere–plane: 2R).
    pub fn harmonic_radius_m(self) -> f64 {
        2.0 * self.reduced_radius_m()
    }

    /// The smaller radius of the pair (the sphere's for sphere–plane).
    pub fn smaller_radius_m(self) -> f64 {
        match self {
            Self::SpherePlane { radius_m } => radius_m,
            Self::SphereSphere { r1_m, r2_m } => r1_m.min(r2_m),
        }
    }

    /// The pair with its smaller body first: (smaller radius, larger radius (`+∞` for a
    /// plane), whether the given order was swapped). Laws written for R₁ ≤ R₂ swap per-solid
    /// data (contact angles) with the radii when `swapped`.
    ///
    /// ```
    /// # use cohesion_forces::Geometry;
    /// assert_eq!(Geometry::sphere_sphere(3.0, 1.0)?.smaller_first(), (1.0, 3.0, true));
    /// assert_eq!(Geometry::sphere_plane(2.0)?.smaller_first(), (2.0, f64::INFINITY, false));
    /// # Ok::<(), cohesion_forces::ForceError>(())
    /// ```
    pub fn smaller_first(self) -> (f64, f64, bool) {
        match self {
            Self::SpherePlane { radius_m } => (radius_m, f64::INFINITY, false),
            Self::SphereSphere { r1_m, r2_m } if r1_m <= r2_m => (r1_m, r2_m, false),
            Self::SphereSphere { r1_m, r2_m } => (r2_m, r1_m, true),
        }
    }

    /// True for a sphere–plane pair or a sphere–sphere pair with `r2_m = +∞`.
    pub fn is_plane(self) -> bool {
        match self {
            Self::SpherePlane { .. } => true,
            Self::SphereSphere { r2_m, .. } => r2_m.is_infinite(),
        }
    }
}

/// R₁R₂/(R₁+R₂), computed as a/(1 + a/b) with a ≤ b: exact for b = ∞, symmetric in its
/// arguments bit for bit, and free of overflow in R₁R₂.
///
/// ```
/// # use cohesion_forces::geometry::reduced_radius_m;
/// assert_eq!(reduced_radius_m(1e-6, f64::INFINITY), 1e-6);
/// assert_eq!(reduced_radius_m(2e-6, 2e-6), 1e-6);
/// assert_eq!(reduced_radius_m(1e300, 1e300), 5e299);
/// ```
pub fn reduced_radius_m(r1_m: f64, r2_m: f64) -> f64 {
    let (a, b) = if r1_m <= r2_m {
        (r1_m, r2_m)
    } else {
        (r2_m, r1_m)
    };
    a / (1.0 + a / b)
}
