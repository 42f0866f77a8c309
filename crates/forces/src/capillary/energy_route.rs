//! Fixed-volume bridges by the energy route ("rabinovich"): seed Eq. 4-1…4-21.
//!
//! The force is −dW/dH of the total surface energy of the wetted caps at constant volume, plus
//! the vertical pull of the surface tension on the contact line. These are small-bridge (α ≪ 1)
//! closed forms; they deviate from exact Young–Laplace solutions by tens of per cent at large
//! V/R³, large θ and near rupture.

use super::rupture::lian_rupture_distance_m;
use super::{Bridge, CapillaryForce, CapillaryModel, check_separation};
use crate::error::{ForceError, Result};
use crate::geometry::Geometry;
use core::f64::consts::{FRAC_PI_2, PI};

/// Immersion height d = −H + √(H² + c) in the rationalised form c/(H + √(H² + c)).
///
/// Exact at H = 0 (d = √c), free of cancellation for c ≪ H², and 0 for c = 0.
fn immersion_height_m(separation_m: f64, c: f64) -> f64 {
    if c == 0.0 {
        return 0.0;
    }
    // H² may underflow harmlessly; only its overflow needs the (slower) hypot.
    let root = if separation_m < 1e150 && c < 1e300 {
        (separation_m * separation_m + c).sqrt()
    } else {
        separation_m.hypot(c.sqrt())
    };
    c / (separation_m + root)
}

/// Terms of the Taylor series of [`sin_cos_from_square`]: the next terms, x¹²/24! and x¹²/25!
/// at x = (π/2)², are below 1e-19.
const TRIG_TERMS: usize = 12;

/// (−1)ᵏ/(2k)! (cosine) and (−1)ᵏ/(2k + 1)! (sine over α), k = 0 … 11.
const TRIG_SERIES: ([f64; TRIG_TERMS], [f64; TRIG_TERMS]) = {
    let (mut c, mut s) = ([0.0; TRIG_TERMS], [0.0; TRIG_TERMS]);
    let mut factorial = 1.0;
    let mut k = 0;
    while k < TRIG_TERMS {
        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
        // factorial = (2k)! here.
        c[k] = sign / factorial;
        factorial *= (2 * k + 1) as f64;
        s[k] = sign / factorial;
        factorial *= (2 * k + 2) as f64;
        k += 1;
    }
    (c, s)
};

/// Σₖ coefficients[k] xᵏ by Estrin's scheme (pairs, then powers x², x⁴, x⁸): four dependent
/// multiply-and-add steps instead of Horner's eleven. (Plain products and sums, not `mul_add`:
/// a portable build has no fused instruction and would call a library function, and the bits
/// would differ from this build's.)
#[inline]
fn estrin(c: &[f64; TRIG_TERMS], x: f64, x2: f64, x4: f64, x8: f64) -> f64 {
    let p = |k: usize| c[k] + c[k + 1] * x;
    let q0 = p(0) + p(2) * x2;
    let q1 = p(4) + p(6) * x2;
    let q2 = p(8) + p(10) * x2;
    q0 + q1 * x4 + q2 * x8
}

/// sin α and cos α from α (0 ≤ α < π/2) and x = α², by their Taylor series in x.
///
/// Why not `sin_cos`: the energy route already has α² before its square root, and the series
/// (two polynomials of degree 11, evaluated together) take about a third of the libm call's
/// latency, which was 14 of the law's 46 ns per evaluation (criterion, session 16). Within
/// 4.5e-16 (2 ulp) of libm's sine, relative, and 3e-16 of its cosine, absolute, over the whole
/// range (tested).
#[inline]
fn sin_cos_from_square(alpha: f64, x: f64) -> (f64, f64) {
    let x2 = x * x;
    let x4 = x2 * x2;
    let x8 = x4 * x4;
    let (c, s) = &TRIG_SERIES;
    (alpha * estrin(s, x, x2, x4, x8), estrin(c, x, x2, x4, x8))
}

/// Sphere–plane bridge of fixed volume, energy route.
///
/// # Formula
/// F = 4πγR cosθ/(1 + H/d) + 2πγR sinα sin(θ + α),
/// d = (V/(πR))/(H + √(H² + V/(πR))) (immersion height, the stable form of −H + √(H² + V/(πR))),
/// α = √(2d/R). Short range (V/(πRH²) ≫ 1): F ≈ 4πγR cosθ/(1 + H√(πR/V)); long range:
/// F ≈ 2γV cosθ/H², independent of R. At H = 0 and V → 0, F → 4πγR cosθ.
/// Returns (force, α). Valid for α ≪ 1 (refused at α ≥ π/2); zero beyond rupture is the
/// caller's business (see [`EnergyRoute`]).
///
/// # References
/// Y. I. Rabinovich, M. S. Esayanur, B. M. Moudgil, Langmuir 21 (2005) 10992; J. N.
/// Israelachvili, *Intermolecular and Surface Forces*; seed Eq. 4-1…4-6.
///
/// ```
/// # use cohesion_forces::{ContactAngle, capillary::energy_route::sphere_plane_energy_route};
/// let theta = ContactAngle::from_degrees(10.0).unwrap();
/// let (f, alpha) = sphere_plane_energy_route(25e-6, 1e-21, theta, 0.03, 0.0).unwrap();
/// let contact = 4.0 * std::f64::consts::PI * 0.03 * 25e-6 * theta.cos();
/// assert!(alpha < 0.05 && (f / contact - 1.0).abs() < 0.02);
/// ```
pub fn sphere_plane_energy_route(
    radius_m: f64,
    volume_m3: f64,
    contact_angle: crate::ContactAngle,
    surface_tension_n_m: f64,
    separation_m: f64,
) -> Result<(f64, f64)> {
    let geometry = Geometry::sphere_plane(radius_m)?;
    let bridge = Bridge::new(geometry, volume_m3, contact_angle, surface_tension_n_m)?;
    let h = check_separation(separation_m)?;
    evaluate(&bridge, h)
}

/// Sphere–sphere bridge of fixed volume, energy route, unequal radii via the harmonic radius.
///
/// # Formula
/// F = 2πR*γcosθ/(1 + H/(2d)) + 2πγR₁ sinα₁ sin(θ + α₁)   [4-19],
/// d = (V/(πR*))/(H + √(H² + 2V/(πR*)))   [4-20],  α = √(2d/R*),  R* = 2R₁R₂/(R₁+R₂),
/// from W = 2πR*²α²γcosθ and V = πR*²α²H + (π/2)R*³α⁴ [4-15, 4-16]. The contact-line term is
/// taken on the smaller sphere R₁ with its own filling angle α₁ = α·R*/R₁ (the contact radius
/// R*α is shared): for equal spheres this is the seed's 2πγR sinα sin(θ+α), and as R₂ → ∞ the
/// whole force becomes the sphere–plane Eq. 4-1 exactly. At H = 0 and V → 0,
/// F → 2πR*γcosθ = 4πγcosθ·R₁R₂/(R₁+R₂) (Derjaguin). Returns (force, α₁).
///
/// # References
/// Y. I. Rabinovich, M. S. Esayanur, B. M. Moudgil, Langmuir 21 (2005) 10992; seed
/// Eq. 4-15…4-21.
///
/// ```
/// # use cohesion_forces::{ContactAngle, capillary::energy_route::*};
/// let theta = ContactAngle::from_degrees(0.0).unwrap();
/// let (ss, _) = sphere_sphere_energy_route(25e-6, 25e-6, 1e-24, theta, 0.03, 0.0).unwrap();
/// let (sp, _) = sphere_plane_energy_route(25e-6, 1e-24, theta, 0.03, 0.0).unwrap();
/// assert!((sp / ss - 2.0).abs() < 1e-2);
/// ```
pub fn sphere_sphere_energy_route(
    r1_m: f64,
    r2_m: f64,
    volume_m3: f64,
    contact_angle: crate::ContactAngle,
    surface_tension_n_m: f64,
    separation_m: f64,
) -> Result<(f64, f64)> {
    let bridge = Bridge::new(
        Geometry::sphere_sphere(r1_m, r2_m)?,
        volume_m3,
        contact_angle,
        surface_tension_n_m,
    )?;
    evaluate(&bridge, check_separation(separation_m)?)
}

/// The force of either geometry, ignoring rupture. Returns (force, α on the smaller sphere).
///
/// Both geometries share one form. With the reduced radius R_red = R (plane) or R*/2 (spheres),
/// c = V/(πR_red) and q = H + √(H² + c): the immersion height is c/q (sphere–plane) or c/(2q)
/// (spheres), the Laplace share 1/(1 + H/d) (resp. 1/(1 + H/(2d))) is c/(c + Hq) in both, so
/// the first term is 4γV cosθ/(c + Hq) = 4γV cosθ/(q r) with r = √(H² + c) (c + Hq = q r), and the
/// contact radius is √((2V/π)/q) in both. The per-bridge factors come with the bridge
/// ([`Bridge`] computes them once); per gap two divisions and two square roots, no
/// cancellation, exact at H = 0 (one shared reciprocal 1/(q r) was measured 0.7–0.8 ns slower).
fn evaluate(bridge: &Bridge, h: f64) -> Result<(f64, f64)> {
    let theta = bridge.contact_angle();
    let v = bridge.volume_m3();
    if v == 0.0 {
        // The vanishing bridge: its Derjaguin limit at contact, nothing at any gap.
        let f = if h == 0.0 {
            bridge.derjaguin_contact_force_n()
        } else {
            0.0
        };
        return Ok((crate::error::check::finite_result("rabinovich", f)?, 0.0));
    }
    let factors = bridge.small_bridge_factors();
    let c = factors.immersion_c_m2;
    // H² may underflow harmlessly; only its overflow needs the (slower) hypot.
    let root = if h < 1e150 && c < 1e300 {
        (h * h + c).sqrt()
    } else {
        h.hypot(c.sqrt())
    };
    let q = h + root;
    let laplace_n = factors.laplace_numerator_n_m2 / (q * root);
    let alpha_squared = factors.filling_scale_m / q;
    let alpha = alpha_squared.sqrt();
    if !(alpha < FRAC_PI_2) {
        return Err(ForceError::OutsideDomain {
            model: "rabinovich",
            reason: format!(
                "half-filling angle {alpha:.3} rad is not small (bridge wider than the sphere); \
                 the energy-route closed form does not apply"
            ),
        });
    }
    let (sin_a, cos_a) = sin_cos_from_square(alpha, alpha_squared);
    let sin_theta_plus_alpha = theta.sin() * cos_a + theta.cos() * sin_a;
    let contact_line_n = factors.contact_line_n * sin_a * sin_theta_plus_alpha;
    let force = laplace_n + contact_line_n;
    Ok((
        crate::error::check::finite_result("rabinovich", force)?,
        alpha,
    ))
}

/// The energy-route model with Lian's rupture distance, as a [`CapillaryModel`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct EnergyRoute;

impl CapillaryModel for EnergyRoute {
    fn name(&self) -> &'static str {
        "rabinovich"
    }

    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64> {
        bridge.require_one_contact_angle(self.name())?;
        lian_rupture_distance_m(bridge.volume_m3(), bridge.contact_angle())
    }

    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce> {
        bridge.require_one_contact_angle(self.name())?;
        let h = check_separation(separation_m)?;
        if bridge.beyond_lian_rupture(h) {
            return Ok(CapillaryForce::RUPTURED);
        }
        let (force_n, alpha) = evaluate(bridge, h)?;
        Ok(CapillaryForce {
            force_n,
            half_filling_angle_rad: alpha,
            ruptured: false,
        })
    }
}

/// Total surface energy of a fixed-volume bridge at separation H (energy route).
///
/// # Formula
/// Sphere–plane W = −2πγR²α²cosθ [4-7]; sphere–sphere W = −2πγR*²α²cosθ [4-15], with α from
/// the immersion height as in the force laws (negative: the bridge binds). Valid for α ≪ 1.
///
/// # References
/// Y. I. Rabinovich et al., Langmuir 21 (2005) 10992; seed Eq. 4-7, 4-15.
///
/// ```
/// # use cohesion_forces::{Bridge, Geometry, ContactAngle, capillary::energy_route::bridge_surface_energy_j};
/// let b = Bridge::new(Geometry::sphere_plane(25e-6).unwrap(), 1e-20,
///     ContactAngle::from_degrees(0.0).unwrap(), 0.03).unwrap();
/// assert!(bridge_surface_energy_j(&b, 0.0).unwrap() < 0.0);
/// ```
pub fn bridge_surface_energy_j(bridge: &Bridge, separation_m: f64) -> Result<f64> {
    let h = check_separation(separation_m)?;
    let g = bridge.geometry();
    let v = bridge.volume_m3();
    let (radius, d) = match g {
        Geometry::SpherePlane { radius_m } => {
            (radius_m, immersion_height_m(h, v / (PI * radius_m)))
        }
        Geometry::SphereSphere { .. } => {
            let r = g.harmonic_radius_m();
            (r, 0.5 * immersion_height_m(h, 2.0 * v / (PI * r)))
        }
    };
    // R²α² = 2dR
    let w =
        -2.0 * PI * bridge.surface_tension_n_m() * 2.0 * d * radius * bridge.contact_angle().cos();
    crate::error::check::finite_result("rabinovich energy", w)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_series_are_libm_s_sine_and_cosine_over_the_whole_range() {
        let n = 200_000;
        let (mut worst_sin, mut worst_cos) = (0.0f64, 0.0f64);
        for k in 0..n {
            // Uniform in α, and densely near 0 (tiny bridges).
            let alpha = if k % 2 == 0 {
                FRAC_PI_2 * (k as f64 / n as f64)
            } else {
                FRAC_PI_2 * 1e-8f64.powf(k as f64 / n as f64)
            };
            let (s, c) = sin_cos_from_square(alpha, alpha * alpha);
            let (s0, c0) = alpha.sin_cos();
            if alpha > 0.0 {
                worst_sin = worst_sin.max((s / s0 - 1.0).abs());
            }
            worst_cos = worst_cos.max((c - c0).abs());
        }
        assert!(worst_sin < 5e-16, "sine {worst_sin:e}");
        assert!(worst_cos < 3e-16, "cosine {worst_cos:e}");
        assert_eq!(sin_cos_from_square(0.0, 0.0), (0.0, 1.0));
        assert_eq!(TRIG_SERIES.0[1], -0.5);
        assert_eq!(TRIG_SERIES.1[1], -1.0 / 6.0);
    }

    #[test]
    fn immersion_height_is_exact_at_contact_and_stable_far_away() {
        assert_eq!(immersion_height_m(0.0, 4.0), 2.0);
        assert_eq!(immersion_height_m(0.0, 0.0), 0.0);
        // c << H^2: d ≈ c/(2H); the naive form returns 0 here.
        let d = immersion_height_m(1.0, 1e-20);
        assert!((d / 5e-21 - 1.0).abs() < 1e-15);
        assert_eq!(-1.0 + (1.0f64 + 1e-20).sqrt(), 0.0);
    }
}
