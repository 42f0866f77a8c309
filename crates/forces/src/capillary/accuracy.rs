//! The accuracy map of the closed-form capillary models against the exact Young–Laplace solver.
//!
//! A fixed, documented grid: geometry (equal spheres, spheres with R₂/R₁ = 4, sphere–plane) ×
//! V/R*³ ∈ {1e-6 … 1e-1} × θ ∈ {0°, 10°, …, 70°} × H/H_rup ∈ {0, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99,
//! 0.999}, H_rup the exact rupture distance. Errors are |F_model − F_exact|/|F_exact|; a model that
//! has already ruptured (F = 0) where the exact bridge still holds has error 1. Regimes: contact
//! (H = 0), mid-range (0 < H/H_rup ≤ 0.75), near rupture (H/H_rup > 0.75).
//!
//! Constant radius (volatile liquids) is measured against the exact constant-pressure family
//! ([`super::young_laplace_pressure`]): `laplace-constant-radius` on the same grid, its family
//! through the exact contact bridge of each volume ([`compare_family_constant_pressure`]); and the
//! Kelvin meniscus of seed Eq. 3-6 over |r_K|/R₁ ∈ {1e-6 … 1e-2} × θ × geometry
//! ([`compare_kelvin`]), gaps as fractions of the exact rupture distance.

use super::kelvin_meniscus::KelvinMeniscus;
use super::model::CapillaryModelKind;
use super::young_laplace::TracedFamily;
use super::young_laplace_pressure::ConstantPressureFamily;
use super::{Bridge, CapillaryModel};
use crate::angle::ContactAngle;
use crate::error::Result;
use crate::geometry::Geometry;

/// Volumes V/R*³ of the grid.
pub const VOLUMES: [f64; 6] = [1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1];
/// Contact angles of the grid (degrees).
pub const ANGLES_DEG: [f64; 8] = [0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0, 70.0];
/// Gaps of the grid as fractions of the exact rupture distance.
pub const GAP_FRACTIONS: [f64; 8] = [0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 0.99, 0.999];
/// Geometries of the grid: (name, R₂/R₁; ∞ for a plane).
pub const GEOMETRIES: [(&str, f64); 3] = [
    ("equal spheres", 1.0),
    ("spheres 1:4", 4.0),
    ("sphere-plane", f64::INFINITY),
];

/// One family of the grid.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FamilySpec {
    /// Geometry name.
    pub geometry: &'static str,
    /// R₂/R₁ (∞: plane).
    pub radius_ratio: f64,
    /// V/R*³.
    pub volume_ratio: f64,
    /// Contact angle (degrees).
    pub theta_deg: f64,
}

impl FamilySpec {
    /// The bridge (R₁ = 1 m, γ = 1 N/m; forces scale out).
    pub fn bridge(&self) -> Result<Bridge> {
        let (geometry, r_star) = if self.radius_ratio.is_infinite() {
            (Geometry::sphere_plane(1.0)?, 2.0)
        } else {
            let g = Geometry::sphere_sphere(1.0, self.radius_ratio)?;
            (g, g.harmonic_radius_m())
        };
        Bridge::new(
            geometry,
            self.volume_ratio * r_star.powi(3),
            ContactAngle::from_degrees(self.theta_deg)?,
            1.0,
        )
    }
}

/// Every family of the grid, in a fixed order.
pub fn accuracy_grid() -> Vec<FamilySpec> {
    let mut out = Vec::new();
    for (geometry, radius_ratio) in GEOMETRIES {
        for volume_ratio in VOLUMES {
            for theta_deg in ANGLES_DEG {
                out.push(FamilySpec {
                    geometry,
                    radius_ratio,
                    volume_ratio,
                    theta_deg,
                });
            }
        }
    }
    out
}

/// Where on the force–distance curve a point lies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Regime {
    /// H = 0.
    Contact,
    /// 0 < H/H_rup ≤ 0.75.
    MidRange,
    /// H/H_rup > 0.75.
    NearRupture,
}

impl Regime {
    /// Regime of a gap fraction.
    pub fn of(gap_fraction: f64) -> Self {
        if gap_fraction == 0.0 {
            Self::Contact
        } else if gap_fraction <= 0.75 {
            Self::MidRange
        } else {
            Self::NearRupture
        }
    }

    /// Display name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Contact => "contact",
            Self::MidRange => "mid-range",
            Self::NearRupture => "near rupture",
        }
    }
}

/// One compared point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointError {
    /// The family.
    pub spec: FamilySpec,
    /// H/H_rup.
    pub gap_fraction: f64,
    /// Gap (m; R₁ = 1 m).
    pub separation_m: f64,
    /// The model.
    pub model: CapillaryModelKind,
    /// Exact force (N).
    pub exact_n: f64,
    /// Relative error, or None when the model refused the configuration (outside its domain).
    pub relative_error: Option<f64>,
}

/// Compares `models` with the exact solution over one family; `Err` if the exact solver fails.
pub fn compare_family(spec: FamilySpec, models: &[CapillaryModelKind]) -> Result<Vec<PointError>> {
    let bridge = spec.bridge()?;
    let exact = TracedFamily::new(&bridge)?;
    compare_at_gap_fractions(spec, &bridge, models, exact.rupture_distance_m(), |h| {
        exact.force_n(1.0, h)
    })
}

/// Compares `models` with the exact constant-pressure family through the exact contact bridge of
/// the family's volume; gaps are fractions of that family's rupture distance. `Err` if an exact
/// solver fails.
pub fn compare_family_constant_pressure(
    spec: FamilySpec,
    models: &[CapillaryModelKind],
) -> Result<Vec<PointError>> {
    let bridge = spec.bridge()?;
    let exact = ConstantPressureFamily::through_contact(&bridge)?;
    compare_at_gap_fractions(spec, &bridge, models, exact.rupture_distance_m(), |h| {
        exact.force_n(1.0, h)
    })
}

/// Every model against `exact_force_n` at the gaps [`GAP_FRACTIONS`] × `rupture_m`.
fn compare_at_gap_fractions(
    spec: FamilySpec,
    bridge: &Bridge,
    models: &[CapillaryModelKind],
    rupture_m: f64,
    exact_force_n: impl Fn(f64) -> Result<f64>,
) -> Result<Vec<PointError>> {
    let mut out = Vec::with_capacity(GAP_FRACTIONS.len() * models.len());
    for frac in GAP_FRACTIONS {
        let h = frac * rupture_m;
        let f_exact = exact_force_n(h)?;
        for &model in models {
            let relative_error = model
                .force(bridge, h)
                .ok()
                .map(|f| ((f.force_n - f_exact) / f_exact).abs());
            out.push(PointError {
                spec,
                gap_fraction: frac,
                separation_m: h,
                model,
                exact_n: f_exact,
                relative_error,
            });
        }
    }
    Ok(out)
}

/// The closed-form constant-radius models the report measures against the exact
/// constant-pressure family.
pub const COMPARED_CONSTANT_RADIUS: [CapillaryModelKind; 1] =
    [CapillaryModelKind::LaplaceConstantRadius];

/// Kelvin radii |r_K|/R₁ of the Kelvin-meniscus grid.
pub const KELVIN_RATIOS: [f64; 5] = [1e-6, 1e-5, 1e-4, 1e-3, 1e-2];

/// One Kelvin-meniscus family of the grid: geometry, |r_K|/R₁, θ.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KelvinSpec {
    /// Geometry name.
    pub geometry: &'static str,
    /// R₂/R₁ (∞: plane).
    pub radius_ratio: f64,
    /// |r_K|/R₁.
    pub kelvin_ratio: f64,
    /// Contact angle (degrees).
    pub theta_deg: f64,
}

/// Every Kelvin-meniscus family of the grid, in a fixed order.
pub fn kelvin_grid() -> Vec<KelvinSpec> {
    let mut out = Vec::new();
    for (geometry, radius_ratio) in GEOMETRIES {
        for kelvin_ratio in KELVIN_RATIOS {
            for theta_deg in ANGLES_DEG {
                out.push(KelvinSpec {
                    geometry,
                    radius_ratio,
                    kelvin_ratio,
                    theta_deg,
                });
            }
        }
    }
    out
}

/// (H/H_rup, relative error of seed Eq. 3-6) over one Kelvin family, H_rup the exact rupture
/// distance (Eq. 3-6 at zero force where the exact meniscus still holds: error 1).
pub fn compare_kelvin(spec: KelvinSpec) -> Result<Vec<(f64, f64)>> {
    let geometry = if spec.radius_ratio.is_infinite() {
        Geometry::sphere_plane(1.0)?
    } else {
        Geometry::sphere_sphere(1.0, spec.radius_ratio)?
    };
    let theta = ContactAngle::from_degrees(spec.theta_deg)?;
    let exact = ConstantPressureFamily::from_kelvin_radius(geometry, theta, -spec.kelvin_ratio)?;
    let model = KelvinMeniscus::new(spec.kelvin_ratio)?;
    // The bridge's volume does not enter Eq. 3-6.
    let bridge = Bridge::new(geometry, 0.0, theta, 1.0)?;
    let rupture = exact.rupture_distance_m();
    GAP_FRACTIONS
        .iter()
        .map(|&frac| {
            let h = frac * rupture;
            let f_exact = exact.force_n(1.0, h)?;
            let f = model.force(&bridge, h)?.force_n;
            Ok((frac, ((f - f_exact) / f_exact).abs()))
        })
        .collect()
}

/// The closed-form models the report compares (fixed volume; the constant-radius model answers
/// a different boundary condition and is left out).
pub const COMPARED: [CapillaryModelKind; 8] = [
    CapillaryModelKind::YoungLaplaceTable,
    CapillaryModelKind::Rabinovich,
    CapillaryModelKind::LaplaceConstantVolume,
    CapillaryModelKind::Willett,
    CapillaryModelKind::WillettSimple,
    CapillaryModelKind::Soulie,
    CapillaryModelKind::Toroidal,
    CapillaryModelKind::ToroidalBoundary,
];

/// Sample points of every region of the `auto` map: for each geometry (unequal spheres sampled at
/// R₂/R₁ = 2, 4 and 10), each volume decade and angle band at their two edges and centre, and
/// gaps at the edges and centre of each gap band (fractions of Lian's S_c). Returns
/// (region, family, gap fractions of S_c).
pub fn sample_regions() -> Vec<(super::auto::Region, FamilySpec, Vec<f64>)> {
    use super::auto::{GAP_BANDS, Region};
    let mut out = Vec::new();
    let geometries: [(u8, &str, &[f64]); 3] = [
        (0, "equal spheres", &[1.0]),
        (1, "unequal spheres", &[2.0, 4.0, 10.0]),
        (2, "sphere-plane", &[f64::INFINITY]),
    ];
    for (g, name, ratios) in geometries {
        for k in 0..5u8 {
            for j in 0..7u8 {
                let lv = -6.0 + k as f64;
                for &ratio in ratios {
                    for v in [
                        10f64.powf(lv),
                        10f64.powf(lv + 0.5),
                        10f64.powf(lv + 1.0) * 0.999,
                    ] {
                        for theta in [
                            10.0 * j as f64,
                            10.0 * j as f64 + 5.0,
                            10.0 * j as f64 + 9.99,
                        ] {
                            let spec = FamilySpec {
                                geometry: name,
                                radius_ratio: ratio,
                                volume_ratio: v,
                                theta_deg: theta,
                            };
                            for (b, &hi) in GAP_BANDS.iter().enumerate() {
                                let lo = if b == 0 { 0.0 } else { GAP_BANDS[b - 1] };
                                let gaps = if b == 0 {
                                    vec![0.0]
                                } else {
                                    vec![lo + 1e-6, 0.5 * (lo + hi), hi]
                                };
                                let region = Region {
                                    geometry: g,
                                    volume_decade: k,
                                    angle_band: j,
                                    gap_band: b as u8,
                                };
                                out.push((region, spec, gaps));
                            }
                        }
                    }
                }
            }
        }
    }
    out
}
