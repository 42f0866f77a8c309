//! The pressure-difference (Laplace) formula for a sphere on a plate, with both boundary
//! conditions: seed Eq. 3-7…3-21.
//!
//! Two equal spheres follow by mirror symmetry: each half of the bridge is a bridge between one
//! sphere and the mid-plane with a 90° contact angle there, at half the gap and half the volume.

use super::rupture::lian_rupture_distance_m;
use super::{Bridge, CapillaryForce, CapillaryModel, check_separation};
use crate::angle::ContactAngle;
use crate::error::{ForceError, Result, check};
use crate::geometry::Geometry;
use crate::numeric::root::find_root_brent;
use core::f64::consts::PI;

/// The pressure-difference force of a sphere–plate meniscus with contact-line radius x = x̄R.
///
/// # Formula
/// F = γR{2π x̄²[cos(θ_p+α) + cosθ_s]/(2H̄ + x̄²) − π x̄[1 − 2 sin(θ_p+α)]},  α = arcsin x̄,
/// H̄ = H/R: the Laplace pressure γ(1/r − 1/x) on the neck area πx², plus the vertical pull of the
/// surface tension on the contact line, minus the azimuthal-curvature term πγx. At H̄ = 0 and
/// x̄ → 0 it is 2πγR(cosθ_p + cosθ_s) (= 4πγR cosθ for equal angles); that limit is returned
/// exactly at x̄ = H̄ = 0. Valid for x̄ ≪ 1 and a meniscus radius r ≪ R.
///
/// # References
/// Seed Eq. 3-7…3-10, 4-8…4-10; J. S. McFarlane, D. Tabor, Proc. R. Soc. A 202 (1950) 224.
///
/// ```
/// # use cohesion_forces::{ContactAngle, capillary::pressure_difference::sphere_plate_pressure_force_n};
/// let t = ContactAngle::from_degrees(0.0).unwrap();
/// let f = sphere_plate_pressure_force_n(25e-6, 0.03, t, t.cos(), 0.0, 0.0).unwrap();
/// assert!((f - 4.0 * std::f64::consts::PI * 0.03 * 25e-6).abs() < 1e-18);
/// ```
pub fn sphere_plate_pressure_force_n(
    radius_m: f64,
    surface_tension_n_m: f64,
    particle_angle: ContactAngle,
    plate_cos: f64,
    contact_radius_ratio: f64,
    separation_ratio: f64,
) -> Result<f64> {
    let r = check::positive("r1_m", radius_m)?;
    let gamma = check::positive("surface_tension_n_m", surface_tension_n_m)?;
    let cs = check::closed("plate_cos", plate_cos, -1.0, 1.0, "in [-1, 1]")?;
    let x = check::closed(
        "contact_radius_ratio",
        contact_radius_ratio,
        0.0,
        1.0,
        "in [0, 1] (contact line below the sphere's equator)",
    )?;
    let h = check::non_negative("separation_ratio", separation_ratio)?;
    let alpha = x.asin();
    let pressure = if x == 0.0 && h == 0.0 {
        2.0 * PI * (particle_angle.cos() + cs)
    } else {
        2.0 * PI * (x * x) * (particle_angle.cos_plus(alpha) + cs) / (2.0 * h + x * x)
    };
    let tension = PI * x * (1.0 - 2.0 * particle_angle.sin_plus(alpha));
    check::finite_result("pressure difference", gamma * r * (pressure - tension))
}

/// Contact-line radius over R of a constant-volume sphere–plate bridge (small-x̄ closed form).
///
/// # Formula
/// From V ≈ πR³(x̄²H̄ + x̄⁴/4) [3-12…3-15]: x̄⁴ + 4H̄x̄² − 4v = 0 with v = V/(πR³), so
/// x̄² = 2(−H̄ + √(H̄² + v)) = 2v/(H̄ + √(H̄² + v)), the second form free of cancellation when
/// v ≪ H̄² and exact (x̄ = (4v)^{1/4}) at H̄ = 0. Valid for x̄ ≪ 1.
///
/// # References
/// Seed Eq. 3-12…3-15.
///
/// ```
/// # use cohesion_forces::capillary::pressure_difference::constant_volume_contact_radius_ratio;
/// assert_eq!(constant_volume_contact_radius_ratio(0.25, 0.0).unwrap(), 1.0);
/// let x = constant_volume_contact_radius_ratio(1e-30, 1.0).unwrap();
/// assert!((x * x / 1e-30 - 1.0).abs() < 1e-15);
/// ```
pub fn constant_volume_contact_radius_ratio(
    reduced_volume: f64,
    separation_ratio: f64,
) -> Result<f64> {
    let v = check::non_negative("reduced_volume", reduced_volume)?;
    let h = check::non_negative("separation_ratio", separation_ratio)?;
    if v == 0.0 {
        return Ok(0.0);
    }
    Ok((2.0 * v / (h + h.hypot(v.sqrt()))).sqrt())
}

/// How the meniscus responds when the gap changes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Boundary {
    /// Non-volatile liquid (oil): the volume stays fixed.
    ConstantVolume,
    /// Volatile liquid: the meniscus radius stays at the value of the bridge at contact
    /// (its volume at H = 0 is the bridge volume).
    ConstantRadiusFromContactVolume,
    /// Volatile liquid in equilibrium with its vapour: meniscus radius |r_K| given (m).
    ConstantRadius {
        /// Meniscus (Kelvin) radius |r| (m).
        meniscus_radius_m: f64,
    },
}

/// The pressure-difference model of a bridge with one boundary condition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressureDifference {
    boundary: Boundary,
}

/// Reduced sphere–plate problem: radius, reduced volume V/(πR³), cosθ_s, and the factor from the
/// plate-problem gap to the real gap (1 on a plane, 2 for the mirror half of two spheres).
struct Reduced {
    radius_m: f64,
    reduced_volume: f64,
    plate_cos: f64,
    gap_factor: f64,
}

impl PressureDifference {
    /// A validated model (a given meniscus radius must be > 0 and finite).
    pub fn new(boundary: Boundary) -> Result<Self> {
        if let Boundary::ConstantRadius { meniscus_radius_m } = boundary {
            check::positive("meniscus_radius_m", meniscus_radius_m)?;
        }
        Ok(Self { boundary })
    }

    fn reduce(bridge: &Bridge) -> Result<Reduced> {
        match bridge.geometry() {
            Geometry::SpherePlane { radius_m } => Ok(Reduced {
                radius_m,
                reduced_volume: bridge.volume_m3() / (PI * radius_m.powi(3)),
                plate_cos: bridge.contact_angle().cos(),
                gap_factor: 1.0,
            }),
            Geometry::SphereSphere { r1_m, r2_m } if r2_m.is_infinite() => Ok(Reduced {
                radius_m: r1_m,
                reduced_volume: bridge.volume_m3() / (PI * r1_m.powi(3)),
                plate_cos: bridge.contact_angle().cos(),
                gap_factor: 1.0,
            }),
            Geometry::SphereSphere { r1_m, r2_m } if r1_m == r2_m => Ok(Reduced {
                radius_m: r1_m,
                reduced_volume: 0.5 * bridge.volume_m3() / (PI * r1_m.powi(3)),
                plate_cos: 0.0,
                gap_factor: 2.0,
            }),
            Geometry::SphereSphere { .. } => Err(ForceError::OutsideDomain {
                model: "laplace",
                reason: "the pressure-difference model needs r2_m = r1_m for two spheres (mirror \
                         symmetry); use rabinovich for unequal spheres"
                    .into(),
            }),
        }
    }

    /// Meniscus radius over R, r/R, for the constant-radius boundary conditions.
    fn meniscus_ratio(&self, bridge: &Bridge, red: &Reduced) -> Result<f64> {
        match self.boundary {
            Boundary::ConstantRadius { meniscus_radius_m } => Ok(meniscus_radius_m / red.radius_m),
            _ => {
                // At contact x̄₀⁴ = 4v, r₀/R = √v/(cosθ_s + cos(θ_p + α₀)).
                let x0 = (4.0 * red.reduced_volume).sqrt().sqrt();
                if x0 >= 1.0 {
                    return Err(too_large(x0));
                }
                let alpha0 = x0.asin();
                let c = red.plate_cos + bridge.contact_angle().cos_plus(alpha0);
                if c <= 0.0 {
                    return Ok(0.0);
                }
                Ok(red.reduced_volume.sqrt() / c)
            }
        }
    }
}

fn too_large(x: f64) -> ForceError {
    ForceError::OutsideDomain {
        model: "laplace",
        reason: format!(
            "contact-line radius x/R = {x:.3} >= 1: the bridge is wider than the sphere, outside \
             the pendular small-bridge domain"
        ),
    }
}

impl CapillaryModel for PressureDifference {
    fn name(&self) -> &'static str {
        match self.boundary {
            Boundary::ConstantVolume => "laplace-constant-volume",
            _ => "laplace-constant-radius",
        }
    }

    /// Constant volume: Lian's estimate (the closed form itself never ruptures). Constant
    /// radius: the end of the meniscus branch, H = r(cosθ_s + cosθ_p)·(gap factor).
    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64> {
        bridge.require_one_contact_angle(self.name())?;
        match self.boundary {
            Boundary::ConstantVolume => {
                lian_rupture_distance_m(bridge.volume_m3(), bridge.contact_angle())
            }
            _ => {
                let red = Self::reduce(bridge)?;
                let ratio = self.meniscus_ratio(bridge, &red)?;
                let h = ratio * (red.plate_cos + bridge.contact_angle().cos());
                check::finite_result("laplace", (h * red.radius_m * red.gap_factor).max(0.0))
            }
        }
    }

    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce> {
        bridge.require_one_contact_angle(self.name())?;
        let h = check_separation(separation_m)?;
        let red = Self::reduce(bridge)?;
        let hbar = h / (red.gap_factor * red.radius_m);
        let theta = bridge.contact_angle();
        let x = match self.boundary {
            Boundary::ConstantVolume => {
                if h > self.rupture_distance_m(bridge)? {
                    return Ok(CapillaryForce::RUPTURED);
                }
                constant_volume_contact_radius_ratio(red.reduced_volume, hbar)?
            }
            _ => {
                let ratio = self.meniscus_ratio(bridge, &red)?;
                let g = |x: f64| {
                    x * x - 2.0 * (ratio * (red.plate_cos + theta.cos_plus(x.asin())) - hbar)
                };
                let g0 = g(0.0);
                if g0 >= 0.0 {
                    return Ok(CapillaryForce::RUPTURED);
                }
                if g(1.0) <= 0.0 {
                    return Err(too_large(1.0));
                }
                find_root_brent("constant-radius contact line x(H)", g, 0.0, 1.0, 1e-15)?
            }
        };
        if x >= 1.0 {
            return Err(too_large(x));
        }
        let force_n = sphere_plate_pressure_force_n(
            red.radius_m,
            bridge.surface_tension_n_m(),
            theta,
            red.plate_cos,
            x,
            hbar,
        )?;
        Ok(CapillaryForce {
            force_n,
            half_filling_angle_rad: x.asin(),
            ruptured: false,
        })
    }
}
