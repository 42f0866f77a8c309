//! The toroidal (circular-meridian) approximation of a pendular bridge, with the force taken at
//! the gorge (neck) or at the contact line (boundary).

use super::rupture::lian_rupture_distance_m;
use super::{Bridge, CapillaryForce, CapillaryModel, check_separation};
use crate::angle::ContactAngle;
use crate::error::{ForceError, Result};
use crate::geometry::Geometry;
use crate::numeric::gauss_legendre::GaussLegendre;
use crate::numeric::root::find_root_brent;
use core::f64::consts::{FRAC_PI_2, PI};

/// Where the toroidal force is evaluated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ToroidalForce {
    /// At the neck: F = πγr_n(1 + r_n/ρ).
    Gorge,
    /// At the contact line: F = 2πγR sinβ sin(β + θ) − πR² sin²β Δp.
    Boundary,
}

/// The toroidal model (rupture distance: Lian's).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Toroidal {
    at: ToroidalForce,
}

impl Toroidal {
    /// The model with the force taken at `at`.
    pub fn new(at: ToroidalForce) -> Self {
        Self { at }
    }
}

/// Geometry of a toroidal bridge at filling angle β.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToroidalShape {
    /// Meridian (circle) radius ρ (m).
    pub meridian_radius_m: f64,
    /// Neck radius r_n (m).
    pub neck_radius_m: f64,
    /// Liquid volume (m³).
    pub volume_m3: f64,
}

/// The circular meridian through the contact lines at filling angle β.
///
/// # Formula
/// Spheres (R → R* for unequal radii): ρ = (H/2 + R(1 − cosβ))/cos(β + θ);
/// sphere–plane: ρ = (H + R(1 − cosβ))/(cosθ + cos(β + θ)); r_n = R sinβ − ρ(1 − sin(β + θ)).
/// Volume: π∫(a − √(ρ² − u²))² du over the meridian, a = r_n + ρ, minus the spherical cap(s)
/// πh²(3R − h)/3, h = R(1 − cosβ) = 2R sin²(β/2). With u = ρ sinψ the integrand is
/// (r_n + 2ρ sin²(ψ/2))² ρ cosψ, a sum of positive terms: no cancellation as the meridian
/// straightens (β + θ → 90°, ρ → ∞), where the expanded antiderivative loses every digit. It is
/// integrated by 10-point Gauss–Legendre (the integrand is entire in ψ and the interval at most
/// π long: error below 1e-14 relative), from
/// ψ = −(90° − β − θ) (or −(90° − θ) on the plane) to 90° − β − θ.
///
/// # References
/// R. A. Fisher, J. Agric. Sci. 16 (1926) 492; G. Lian, C. Thornton, M. J. Adams, J. Colloid
/// Interface Sci. 161 (1993) 138; physics.md §2.7.
///
/// ```
/// # use cohesion_forces::{Geometry, ContactAngle, capillary::toroidal::toroidal_shape};
/// let s = toroidal_shape(Geometry::sphere_sphere(1.0, 1.0).unwrap(), ContactAngle::ZERO, 0.1, 0.0).unwrap();
/// assert!(s.neck_radius_m > 0.0 && s.neck_radius_m < 0.1f64.sin());
/// ```
pub fn toroidal_shape(
    geometry: Geometry,
    theta: ContactAngle,
    beta: f64,
    separation_m: f64,
) -> Result<ToroidalShape> {
    let (r, plane) = match geometry {
        Geometry::SpherePlane { radius_m } => (radius_m, true),
        g => (g.harmonic_radius_m(), g.is_plane()),
    };
    let r = if plane {
        geometry.smaller_radius_m()
    } else {
        r
    };
    let one_minus_cos = 2.0 * (0.5 * beta).sin().powi(2);
    let h_cap = r * one_minus_cos;
    // ψ at the contact line on the (smaller) sphere: 90° − β − θ, so cos(β + θ) = sin ψ_b and
    // 1 − sin(β + θ) = 2 sin²(ψ_b/2), both without cancellation near 90°.
    let psi_b = (FRAC_PI_2 - theta.radians()) - beta;
    let c_beta = psi_b.sin();
    let (rho, psi_lo) = if plane {
        let rho = (separation_m + h_cap) / (theta.cos() + c_beta);
        (rho, -(FRAC_PI_2 - theta.radians()))
    } else {
        let rho = (0.5 * separation_m + h_cap) / c_beta;
        (rho, -psi_b)
    };
    if !(rho > 0.0 && c_beta > 0.0) {
        return Err(ForceError::OutsideDomain {
            model: "toroidal",
            reason: "no circular meridian at this filling angle".into(),
        });
    }
    let r_n = r * beta.sin() - 2.0 * rho * (0.5 * psi_b).sin().powi(2);
    if !(r_n > 0.0) {
        return Err(ForceError::OutsideDomain {
            model: "toroidal",
            reason: "the circular meridian crosses the axis (no neck)".into(),
        });
    }
    let width = psi_b - psi_lo;
    let gl = GaussLegendre::order_10();
    let integral: f64 = gl
        .nodes
        .iter()
        .zip(&gl.weights)
        .map(|(&x, &w)| {
            let s2 = (0.5 * (psi_lo + width * x)).sin().powi(2);
            let radius = r_n + 2.0 * rho * s2;
            w * radius * radius * rho * (1.0 - 2.0 * s2)
        })
        .sum();
    let caps = if plane { 1.0 } else { 2.0 } * PI * h_cap * h_cap * (3.0 * r - h_cap) / 3.0;
    let volume = PI * width * integral - caps;
    Ok(ToroidalShape {
        meridian_radius_m: rho,
        neck_radius_m: r_n,
        volume_m3: volume,
    })
}

fn solve_beta(bridge: &Bridge, h: f64) -> Result<(f64, ToroidalShape)> {
    let theta = bridge.contact_angle();
    let g = bridge.geometry();
    let target = bridge.volume_m3();
    let upper = (FRAC_PI_2 - theta.radians()).min(FRAC_PI_2) * (1.0 - 1e-9);
    let f = |b: f64| toroidal_shape(g, theta, b, h).map_or(f64::NAN, |s| s.volume_m3 - target);
    // Bracket the root on a geometric scan of β (the toroidal shape exists on an interval).
    let n = 400;
    let start = upper * 1e-7;
    let mut prev: Option<(f64, f64)> = None;
    let mut bracket = None;
    for k in 0..=n {
        let b = start * (upper / start).powf(k as f64 / n as f64);
        let v = f(b);
        if !v.is_finite() {
            prev = None;
            continue;
        }
        if let Some((pb, pv)) = prev
            && pv < 0.0
            && v >= 0.0
        {
            bracket = Some((pb, b));
            break;
        }
        prev = Some((b, v));
    }
    let Some((lo, upper)) = bracket else {
        return Err(ForceError::OutsideDomain {
            model: "toroidal",
            reason: "no toroidal bridge holds this volume at this gap".into(),
        });
    };
    let beta = find_root_brent("toroidal filling angle", f, lo, upper, 1e-15)?;
    Ok((beta, toroidal_shape(g, theta, beta, h)?))
}

impl CapillaryModel for Toroidal {
    fn name(&self) -> &'static str {
        match self.at {
            ToroidalForce::Gorge => "toroidal",
            ToroidalForce::Boundary => "toroidal-boundary",
        }
    }

    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64> {
        bridge.require_one_contact_angle(self.name())?;
        lian_rupture_distance_m(bridge.volume_m3(), bridge.contact_angle())
    }

    /// # Formula
    /// Gorge: F = πγr_n(1 + r_n/ρ); boundary: F = 2πγR sinβ sin(β + θ) − πR² sin²β·γ(1/r_n − 1/ρ).
    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce> {
        bridge.require_one_contact_angle(self.name())?;
        let h = check_separation(separation_m)?;
        if h > self.rupture_distance_m(bridge)? || bridge.volume_m3() == 0.0 {
            return Ok(CapillaryForce::RUPTURED);
        }
        if !(bridge.contact_angle().cos() > 0.0) {
            return Err(ForceError::OutsideDomain {
                model: "toroidal",
                reason: "contact angle >= 90 degrees".into(),
            });
        }
        let (beta, s) = solve_beta(bridge, h)?;
        let gamma = bridge.surface_tension_n_m();
        let (rho, rn) = (s.meridian_radius_m, s.neck_radius_m);
        let force_n = match self.at {
            ToroidalForce::Gorge => PI * gamma * rn * (1.0 + rn / rho),
            ToroidalForce::Boundary => {
                let g = bridge.geometry();
                let r = if g.is_plane() {
                    g.smaller_radius_m()
                } else {
                    g.harmonic_radius_m()
                };
                let dp = gamma * (1.0 / rn - 1.0 / rho);
                let theta: ContactAngle = bridge.contact_angle();
                2.0 * PI * gamma * r * beta.sin() * theta.sin_plus(beta)
                    - PI * (r * beta.sin()).powi(2) * dp
            }
        };
        Ok(CapillaryForce {
            force_n: crate::error::check::finite_result("toroidal", force_n)?,
            half_filling_angle_rad: beta,
            ruptured: false,
        })
    }
}
