//! The exact axisymmetric Young–Laplace bridge at fixed Laplace pressure: a volatile liquid
//! (water condensed at the Kelvin radius) whose menisci keep their mean curvature while the
//! volume follows the gap. The accuracy reference for the constant-radius closed forms
//! ([`super::kelvin_meniscus`], `laplace-constant-radius`).
//!
//! # Formula
//! The meridian equations, first integral and quadratures are those of the fixed-volume solver
//! ([`super::young_laplace`]): lengths in units of R₁ (the smaller sphere), P = Δp R₁/γ,
//! C = r cosφ − Pr²/2 = F/(2πγR₁) constant along the meridian. Here P is given: by a Kelvin radius,
//! P = R₁/r_K (Δp = γ/r_K, r_K < 0 for a concave condensate), or by the Laplace pressure of a
//! bridge of given volume at contact. For each filling angle β₁ on sphere 1, C follows from its
//! contact line (r₁ = sinβ₁, cosφ₁ = sin(θ + β₁)); the second contact line is the root nearest
//! the axis of r₂cosφ₂ − Pr₂²/2 = C: on a plane (cosφ₂ = sinθ) the closed form
//! r₂ = 2C/(sinθ + √(sin²θ − 2PC)), on a sphere of radius ρ = R₂/R₁ a bracketed root in β₂ (β₂ = β₁
//! for equal spheres). The gap H(β₁) = Δz − R₁(1 − cosβ₁) − R₂(1 − cosβ₂) and the volume
//! V(β₁) = π∫r²dz − caps are quadratures. The family runs from contact (H = 0, largest β₁) to a
//! fold at the rupture distance (the largest H with a solution); forces are taken on the thick-neck
//! branch between them, where H decreases monotonically with β₁.
//!
//! Limits (tested): as r_K/R → 0 the force tends to the Derjaguin form of a plate–plate meniscus,
//! F = 2πγR*(cosθ − H/(2|r_K|)) with rupture at 2|r_K|cosθ (seed Eq. 3-6), the force error falling
//! as (|r_K|/R*)^½ (≈ −0.55 (|r_K|/R*)^½ at contact for θ = 0) and the rupture-distance error as
//! (|r_K|/R)^⅓; every fixed-volume bridge near contact lies on the constant-pressure family of its
//! own pressure, with the same force and volume (to 1e-9).
//!
//! Domain: 0 ≤ θ < 90° (the same on both solids), meridians without overhang, attractive bridges
//! (C > 0). Outside it, a typed error.
//!
//! # References
//! Physics.md §2.1 and §2.7; F. M. Orr, L. E. Scriven, A. P. Rivas, J. Fluid Mech. 67 (1975)
//! 723; J. N. Israelachvili, *Intermolecular and Surface Forces*, §17.7 (Kelvin menisci).
//!
//! ```
//! # use cohesion_forces::{ContactAngle, Geometry};
//! # use cohesion_forces::capillary::young_laplace_pressure::ConstantPressureFamily;
//! // Water at 50 % RH (|r_K| = 0.78 nm) between a 10 µm sphere and a plate, θ = 0.
//! let g = Geometry::sphere_plane(10e-6)?;
//! let f = ConstantPressureFamily::from_kelvin_radius(g, ContactAngle::from_degrees(0.0)?, -0.78e-9)?;
//! let f0 = f.force_n(0.0728, 0.0)?;
//! let eq_3_6 = 4.0 * std::f64::consts::PI * 0.0728 * 10e-6;
//! // Seed Eq. 3-6 (the Derjaguin limit) is 0.35 % high here: the error is 0.55·√(|r_K|/R*) ...
//! assert!((f0 / eq_3_6 - 1.0 + 0.0035).abs() < 2e-4);
//! // ... and the meniscus breaks 4 % short of Eq. 3-6's 2|r_K| cos θ (error ∝ (|r_K|/R)^⅓).
//! assert!((f.rupture_distance_m() / 1.56e-9 - 1.0 + 0.043).abs() < 0.005);
//! # Ok::<(), cohesion_forces::ForceError>(())
//! ```

use super::young_laplace::{cap_height, cap_volume, meridian, outside, solve_contact};
use super::{Bridge, CapillaryForce, CapillaryModel, LastBridge, check_separation};
use crate::angle::ContactAngle;
use crate::error::{ForceError, Result, check};
use crate::geometry::Geometry;
use crate::numeric::gauss_legendre::GaussLegendre;
use crate::numeric::root::find_root_brent;
use core::f64::consts::PI;

/// One bridge of a constant-pressure family (lengths over R₁).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConstantPressureState {
    /// Filling angle on sphere 1 (rad).
    pub beta1_rad: f64,
    /// Filling angle on sphere 2 (rad); for a plane the contact radius over R₁ instead.
    pub second: f64,
    /// First integral C = F/(2πγR₁).
    pub first_integral: f64,
    /// Gap H/R₁.
    pub gap: f64,
    /// Neck (or bulge) radius over R₁ (the extremum of r; a contact radius if none).
    pub neck_radius: f64,
    /// Liquid volume V/R₁³.
    pub volume: f64,
}

/// The solids, angles and pressure of a family: what every bridge of it is solved from.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Meniscus {
    r1_m: f64,
    /// R₂/R₁ (∞ for a plane).
    rho: f64,
    /// Contact angle on sphere 1 (the smaller sphere).
    theta: ContactAngle,
    /// Contact angle on the second solid (sphere 2 or the plane).
    theta2: ContactAngle,
    /// P = Δp R₁/γ.
    pressure: f64,
}

/// The family of bridges at one Laplace pressure, from contact to rupture.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstantPressureFamily {
    meniscus: Meniscus,
    contact: ConstantPressureState,
    fold: ConstantPressureState,
    /// (β₁, H/R₁) on the thick-neck branch, β₁ descending from contact to the fold.
    branch: Vec<(f64, f64)>,
}

/// `value` if finite and non-zero (a zero pressure or Kelvin radius gives no length scale).
fn non_zero(parameter: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value != 0.0 {
        Ok(value)
    } else {
        Err(ForceError::OutOfRange {
            parameter,
            value,
            valid: "non-zero and finite",
        })
    }
}

/// Contact, fold and thick-neck branch table of a traced family.
type Traced = (
    ConstantPressureState,
    ConstantPressureState,
    Vec<(f64, f64)>,
);

/// Points of the scan from contact towards β₁ → 0 that locates the fold.
const SCAN_POINTS: usize = 48;
/// Smallest β₁ scanned, relative to the contact angle β₁ at contact.
const SCAN_DEPTH: f64 = 1e-4;

impl ConstantPressureFamily {
    /// The family at dimensionless Laplace pressure `pressure` = Δp R₁/γ (R₁ the smaller
    /// radius; negative for concave menisci).
    pub fn new(geometry: Geometry, contact_angle: ContactAngle, pressure: f64) -> Result<Self> {
        Self::with_angles(geometry, contact_angle, contact_angle, pressure)
    }

    /// [`Self::new`] with `first` the contact angle on the first solid of `geometry` (`r1_m`, or
    /// the sphere of a sphere–plane pair) and `second` on the other one; both below 90°.
    ///
    /// In the Derjaguin limit the force tends to 2πγR*((cosθ₁ + cosθ₂)/2 − H/(2|r_K|)), with
    /// rupture at |r_K|(cosθ₁ + cosθ₂): the "mean cosine" of physics.md §2.2 (tested).
    pub fn with_angles(
        geometry: Geometry,
        first: ContactAngle,
        second: ContactAngle,
        pressure: f64,
    ) -> Result<Self> {
        Self::traced(geometry, first, second, pressure, None)
    }

    /// The family, its contact searched near the filling angle `contact_hint` on sphere 1 if
    /// one is known.
    fn traced(
        geometry: Geometry,
        first: ContactAngle,
        second: ContactAngle,
        pressure: f64,
        contact_hint: Option<f64>,
    ) -> Result<Self> {
        let pressure = non_zero("laplace_pressure", pressure)?;
        if !(first.cos() > 0.0 && second.cos() > 0.0) {
            return Err(outside(
                "contact angle >= 90 degrees is not supported by the solver yet",
            ));
        }
        let (r1_m, rho, theta, theta2) = match geometry {
            Geometry::SpherePlane { radius_m } => (radius_m, f64::INFINITY, first, second),
            Geometry::SphereSphere { r1_m, r2_m } => {
                if r1_m <= r2_m {
                    (r1_m, r2_m / r1_m, first, second)
                } else {
                    (r2_m, r1_m / r2_m, second, first)
                }
            }
        };
        let meniscus = Meniscus {
            r1_m,
            rho,
            theta,
            theta2,
            pressure,
        };
        let (contact, fold, branch) = meniscus.trace(contact_hint)?;
        Ok(Self {
            meniscus,
            contact,
            fold,
            branch,
        })
    }

    /// The family of a condensate at Kelvin radius `kelvin_radius_m` (negative: concave, as
    /// [`super::kelvin::kelvin_radius_m`] returns it): P = R₁/r_K.
    pub fn from_kelvin_radius(
        geometry: Geometry,
        contact_angle: ContactAngle,
        kelvin_radius_m: f64,
    ) -> Result<Self> {
        Self::from_kelvin_radius_with_angles(
            geometry,
            contact_angle,
            contact_angle,
            kelvin_radius_m,
        )
    }

    /// [`Self::from_kelvin_radius`] with a contact angle on each solid (see [`Self::with_angles`]).
    pub fn from_kelvin_radius_with_angles(
        geometry: Geometry,
        first: ContactAngle,
        second: ContactAngle,
        kelvin_radius_m: f64,
    ) -> Result<Self> {
        let r = non_zero("kelvin_radius_m", kelvin_radius_m)?;
        Self::with_angles(geometry, first, second, geometry.smaller_radius_m() / r)
    }

    /// The family through the exact fixed-volume bridge of `bridge` at contact: the same liquid
    /// at H = 0, then held at that Laplace pressure as the gap opens.
    ///
    /// The contact is searched near the fixed-volume bridge's filling angle: at positive
    /// pressures (large bridges at large angles) the gap of the constant-pressure bridges
    /// against β₁ can dip to zero in a window too narrow for a scan to find.
    pub fn through_contact(bridge: &Bridge) -> Result<Self> {
        let contact = solve_contact(bridge)?;
        // Both solvers put sphere 1 on the smaller radius.
        let hint = Some(contact.beta1_rad);
        Self::traced(
            bridge.geometry(),
            bridge.contact_angle(),
            bridge.second_contact_angle(),
            contact.pressure,
            hint,
        )
    }

    /// P = Δp R₁/γ.
    pub fn pressure(&self) -> f64 {
        self.meniscus.pressure
    }

    /// The bridge at contact (H = 0).
    pub fn contact(&self) -> &ConstantPressureState {
        &self.contact
    }

    /// The bridge at the fold (rupture).
    pub fn fold(&self) -> &ConstantPressureState {
        &self.fold
    }

    /// R₁ (m), the unit of the dimensionless lengths.
    pub fn r1_m(&self) -> f64 {
        self.meniscus.r1_m
    }

    /// Rupture distance (m): the largest gap with a bridge.
    pub fn rupture_distance_m(&self) -> f64 {
        self.fold.gap * self.meniscus.r1_m
    }

    /// The thick-neck bridge at a gap (m), or `None` beyond rupture.
    pub fn at_gap(&self, separation_m: f64) -> Result<Option<ConstantPressureState>> {
        let h = check_separation(separation_m)? / self.meniscus.r1_m;
        if h > self.fold.gap {
            return Ok(None);
        }
        if h == 0.0 {
            return Ok(Some(self.contact));
        }
        if h == self.fold.gap {
            return Ok(Some(self.fold));
        }
        // The branch table brackets h between neighbours (gap rises as β₁ falls).
        let k = self
            .branch
            .iter()
            .position(|&(_, g)| g >= h)
            .unwrap_or(self.branch.len() - 1)
            .max(1);
        let (hi, lo) = (self.branch[k - 1].0, self.branch[k].0);
        let gl = GaussLegendre::order_20();
        let beta = find_root_brent(
            "young-laplace constant-pressure filling angle",
            |b| self.meniscus.state(b, gl).map_or(f64::NAN, |s| s.gap - h),
            lo,
            hi,
            1e-15 * hi,
        )?;
        self.meniscus.state(beta, gl).map(Some)
    }

    /// The force (N) at a gap for surface tension γ (attractive positive), 0 beyond rupture.
    pub fn force_n(&self, surface_tension_n_m: f64, separation_m: f64) -> Result<f64> {
        let gamma = check::positive("surface_tension_n_m", surface_tension_n_m)?;
        Ok(self.at_gap(separation_m)?.map_or(0.0, |s| {
            2.0 * PI * gamma * self.meniscus.r1_m * s.first_integral
        }))
    }

    /// Work (J) to pull the bridge from `from_separation_m` to rupture, ∫F dH (0 when it starts
    /// beyond rupture).
    ///
    /// # Formula
    /// W = ∫_{H₀}^{H_rup} F dH with H = H_rup − (H_rup − H₀)s², so that the square-root rise of F
    /// just before the fold is smooth in s (adaptive Gauss–Kronrod, relative tolerance 1e-9).
    ///
    /// # References
    /// As the family (module documentation); seed Eq. 3-6 integrated is its Derjaguin limit.
    ///
    /// ```
    /// # use cohesion_forces::{ContactAngle, Geometry};
    /// # use cohesion_forces::capillary::young_laplace_pressure::ConstantPressureFamily;
    /// # use cohesion_forces::capillary::kelvin_meniscus::kelvin_meniscus_work_j;
    /// let g = Geometry::sphere_plane(10e-6)?;
    /// let theta = ContactAngle::from_degrees(0.0)?;
    /// let f = ConstantPressureFamily::from_kelvin_radius(g, theta, -0.78e-9)?;
    /// let w = f.work_of_separation_j(0.0728, 0.0)?;
    /// // Eq. 3-6 integrated overestimates: its meniscus holds on too long.
    /// let w36 = kelvin_meniscus_work_j(g, 0.0728, theta, 0.78e-9, 0.0)?;
    /// assert!(w36 > w && w36 < 1.2 * w);
    /// # Ok::<(), cohesion_forces::ForceError>(())
    /// ```
    pub fn work_of_separation_j(
        &self,
        surface_tension_n_m: f64,
        from_separation_m: f64,
    ) -> Result<f64> {
        let gamma = check::positive("surface_tension_n_m", surface_tension_n_m)?;
        let h0 = check_separation(from_separation_m)?;
        let rupture = self.rupture_distance_m();
        if h0 >= rupture {
            return Ok(0.0);
        }
        let span = rupture - h0;
        let mut failure: Option<ForceError> = None;
        let integrand = |s: f64| {
            let h = (rupture - span * s * s).max(h0);
            match self.force_n(gamma, h) {
                Ok(f) => f * 2.0 * span * s,
                Err(e) => {
                    failure.get_or_insert(e);
                    0.0
                }
            }
        };
        let q = crate::numeric::quadrature::integrate(
            "young-laplace constant-pressure work of separation",
            integrand,
            0.0,
            1.0,
            0.0,
            1e-9,
        )?;
        match failure {
            Some(e) => Err(e),
            None => check::finite_result("young-laplace constant-pressure work", q.value),
        }
    }
}

impl Meniscus {
    fn plane(&self) -> bool {
        self.rho.is_infinite()
    }

    /// The bridge whose contact line on sphere 1 is at filling angle β₁.
    fn state(&self, beta1: f64, gl: &GaussLegendre) -> Result<ConstantPressureState> {
        let (th, th2, p) = (self.theta, self.theta2, self.pressure);
        if !(beta1 > 0.0 && beta1 < PI) {
            return Err(outside("filling angle out of range"));
        }
        let r1 = beta1.sin();
        let (cos1, sin1) = (th.sin_plus(beta1), -th.cos_plus(beta1));
        let c = r1 * cos1 - 0.5 * p * r1 * r1;
        if !(c > 0.0) {
            return Err(outside(
                "no attractive bridge at this filling angle (C <= 0)",
            ));
        }
        let (second, r2, sin2, cap_h, cap_v) = if self.plane() {
            let d = th2.sin() * th2.sin() - 2.0 * p * c;
            if !(d >= 0.0) {
                return Err(outside("no contact line on the plane at this pressure"));
            }
            let r2 = 2.0 * c / (th2.sin() + d.sqrt());
            (r2, r2, th2.cos(), 0.0, 0.0)
        } else {
            let t2 = if self.rho == 1.0 && th == th2 {
                beta1
            } else {
                self.second_angle(c, beta1)?
            };
            (
                t2,
                self.rho * t2.sin(),
                th2.cos_plus(t2),
                cap_height(self.rho, t2),
                cap_volume(self.rho, t2),
            )
        };
        let (dz, vol, extremum) = meridian(c, p, r1, sin1, r2, sin2, gl)?;
        let state = ConstantPressureState {
            beta1_rad: beta1,
            second,
            first_integral: c,
            gap: dz - cap_height(1.0, beta1) - cap_h,
            neck_radius: extremum,
            volume: vol - cap_volume(1.0, beta1) - cap_v,
        };
        if state.gap.is_finite() && state.volume.is_finite() {
            Ok(state)
        } else {
            Err(outside("the meridian quadrature is not finite"))
        }
    }

    /// β₂ on sphere 2 (radius ρ): the first root from the axis of
    /// ρ sinβ₂ sin(θ₂ + β₂) − (P/2)ρ² sin²β₂ = C (negative at β₂ = 0).
    fn second_angle(&self, c: f64, beta1: f64) -> Result<f64> {
        let (th, p, rho) = (self.theta2, self.pressure, self.rho);
        let g = |t: f64| {
            let r = rho * t.sin();
            r * th.sin_plus(t) - 0.5 * p * r * r - c
        };
        let guess = (beta1.sin() / rho).min(1.0).asin().max(1e-300);
        let top = PI - th.radians();
        let mut lo = guess * 1e-6;
        if !(g(lo) < 0.0) {
            return Err(outside("no contact line on sphere 2 at this pressure"));
        }
        let steps = 200;
        let ratio = (top / lo).powf(1.0 / steps as f64);
        for _ in 0..steps {
            let hi = (lo * ratio).min(top);
            if g(hi) >= 0.0 {
                return find_root_brent(
                    "young-laplace constant-pressure filling angle on sphere 2",
                    g,
                    lo,
                    hi,
                    1e-16 * hi,
                );
            }
            lo = hi;
        }
        Err(outside("no contact line on sphere 2 at this pressure"))
    }

    /// Contact (near `hint`, a filling angle on sphere 1, if given), fold and the thick-neck
    /// branch table.
    fn trace(&self, hint: Option<f64>) -> Result<Traced> {
        let gl = GaussLegendre::order_20();
        // Start: a meniscus of meridional radius 1/|P| in the wedge x²(1 + 1/ρ)/2.
        let beta_guess = if self.pressure < 0.0 {
            let x2 = 2.0 * (self.theta.cos() + self.theta2.cos())
                / (-self.pressure * (1.0 + 1.0 / self.rho));
            x2.sqrt().min(1.0).asin().min(1.2)
        } else {
            0.5
        };
        let gap_at = |b: f64| self.state(b, gl).map(|s| s.gap);
        let no_contact = || outside("no bridge at contact at this Laplace pressure");
        // Bracket the contact: from a filling angle with a bridge and a positive gap (found by
        // shrinking the guess), grow β₁ until the gap is no longer positive.
        let top = PI - self.theta.radians();
        let grow = |mut lo: f64| -> Option<(f64, f64)> {
            loop {
                let next = (lo * 1.2).min(0.5 * (lo + top));
                match gap_at(next) {
                    Ok(g) if g <= 0.0 => return Some((lo, next)),
                    Ok(_) if next > lo * (1.0 + 1e-9) => lo = next,
                    _ => return None,
                }
            }
        };
        // Near the hint: the narrowest bracket with the gap positive below and not above.
        let near_hint = hint.and_then(|b| {
            [1e-9, 1e-7, 1e-5, 1e-3].into_iter().find_map(|d| {
                let (a, c) = (b * (1.0 - d), b * (1.0 + d));
                (gap_at(a).is_ok_and(|g| g > 0.0) && gap_at(c).is_ok_and(|g| g <= 0.0))
                    .then_some((a, c))
            })
        });
        let mut lo = beta_guess;
        while near_hint.is_none() && !gap_at(lo).is_ok_and(|g| g > 0.0) && lo > 1e-12 {
            lo /= 1.5;
        }
        let quick = near_hint.or_else(|| if lo > 1e-12 { grow(lo) } else { None });
        let (lo, hi) = match quick {
            Some(bracket) => bracket,
            None => {
                // Where bridges exist only on an interval of β₁ (positive pressures at large
                // angles): the first sign change of the gap between solvable neighbours on a
                // geometric grid over (1e-6, π − θ).
                let n = 120;
                let beta_at = |k: usize| 1e-6 * (0.999 * top / 1e-6).powf(k as f64 / n as f64);
                (0..n)
                    .map(|k| (beta_at(k), beta_at(k + 1)))
                    .find(|&(a, b)| {
                        gap_at(a).is_ok_and(|g| g > 0.0) && gap_at(b).is_ok_and(|g| g <= 0.0)
                    })
                    .ok_or_else(no_contact)?
            }
        };
        let beta_c = find_root_brent(
            "young-laplace constant-pressure contact",
            |b| gap_at(b).unwrap_or(f64::NAN),
            lo,
            hi,
            1e-15 * hi,
        )?;
        let mut contact = self.state(beta_c, gl)?;
        contact.gap = 0.0;
        // Scan towards β₁ → 0 on a geometric grid until the gap stops rising. Where no bridge
        // exists at the next point (families that live on a narrow window of β₁, e.g. large
        // bridges at positive pressure), or where the first step already passes the fold, the
        // step is cut by 4, down to 1e-9 in ln β₁.
        let full_step = SCAN_DEPTH.ln() / SCAN_POINTS as f64;
        let mut step = full_step;
        let mut branch = vec![(beta_c, 0.0)];
        let mut peak: Option<usize> = None;
        let mut beta = beta_c;
        for _ in 0..8 * SCAN_POINTS {
            if beta <= beta_c * SCAN_DEPTH {
                break;
            }
            let next = beta * step.exp();
            let last = branch.last().map_or(0.0, |&(_, g)| g);
            // No bridge there, or past the fold already in the first step (it lies closer to
            // contact): a shorter step.
            let Some(g) = gap_at(next)
                .ok()
                .filter(|&g| !(g < last && branch.len() == 1))
            else {
                step *= 0.25;
                if step.abs() < 1e-9 {
                    break;
                }
                continue;
            };
            branch.push((next, g));
            if g < last {
                peak = Some(branch.len() - 2);
                break;
            }
            beta = next;
            step = (2.0 * step).max(full_step);
        }
        let k = peak.unwrap_or(branch.len() - 1);
        let fold = if peak.is_some() && k >= 1 {
            // Golden-section maximum of H on (β_{k+1}, β_{k−1}).
            let (mut a, mut b) = (branch[k + 1].0, branch[k - 1].0);
            let r = 0.5 * (5f64.sqrt() - 1.0);
            let (mut x1, mut x2) = (b - r * (b - a), a + r * (b - a));
            let (mut f1, mut f2) = (gap_at(x1)?, gap_at(x2)?);
            while b - a > 1e-13 * b {
                if f1 > f2 {
                    b = x2;
                    x2 = x1;
                    f2 = f1;
                    x1 = b - r * (b - a);
                    f1 = gap_at(x1)?;
                } else {
                    a = x1;
                    x1 = x2;
                    f1 = f2;
                    x2 = a + r * (b - a);
                    f2 = gap_at(x2)?;
                }
            }
            let best = if f1 > f2 { x1 } else { x2 };
            branch.truncate(k + 1);
            let s = self.state(best, gl)?;
            if s.gap > branch[k].1 {
                branch.push((best, s.gap));
                s
            } else {
                self.state(branch[k].0, gl)?
            }
        } else if k >= 1 {
            // No interior maximum down to the scan depth: the bridge thins out to nothing;
            // rupture where the solution family ends.
            branch.truncate(k + 1);
            self.state(branch[k].0, gl)?
        } else {
            return Err(ForceError::NotConverged {
                what: "young-laplace constant-pressure branch (no bridge beyond contact)",
                estimated_error: 1.0,
            });
        };
        Ok((contact, fold, branch))
    }
}

/// The exact constant-pressure bridge as a [`CapillaryModel`] (`young-laplace-constant-pressure`):
/// the bridge's volume fixes the Laplace pressure at contact (so it coincides with
/// `young-laplace` at H = 0), which then stays fixed as the gap opens: the exact counterpart of
/// `laplace-constant-radius`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct YoungLaplaceConstantPressure;

/// Runs `f` on the family of `bridge`, reusing the last one built on this thread.
fn with_family<T>(
    bridge: &Bridge,
    f: impl FnOnce(&ConstantPressureFamily) -> Result<T>,
) -> Result<T> {
    thread_local! {
        static LAST: LastBridge<ConstantPressureFamily> = const { LastBridge::new() };
    }
    let solved =
        LAST.with(|last| last.get_or_solve(bridge, ConstantPressureFamily::through_contact))?;
    f(&solved)
}

impl CapillaryModel for YoungLaplaceConstantPressure {
    fn name(&self) -> &'static str {
        "young-laplace-constant-pressure"
    }

    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64> {
        with_family(bridge, |f| Ok(f.rupture_distance_m()))
    }

    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce> {
        let h = check_separation(separation_m)?;
        with_family(bridge, |f| match f.at_gap(h)? {
            None => Ok(CapillaryForce::RUPTURED),
            Some(s) => Ok(CapillaryForce {
                force_n: crate::error::check::finite_result(
                    "young-laplace-constant-pressure",
                    2.0 * PI * bridge.surface_tension_n_m() * f.r1_m() * s.first_integral,
                )?,
                half_filling_angle_rad: s.beta1_rad,
                ruptured: false,
            }),
        })
    }
}
