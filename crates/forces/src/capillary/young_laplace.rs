//! The exact axisymmetric Young–Laplace bridge of fixed volume (no gravity): the accuracy
//! reference for every closed form.
//!
//! # Formula
//! Lengths in units of R₁ (the smaller sphere), meridian r(s), z(s), tangent angle φ from the
//! axis direction: dr/ds = sinφ, dz/ds = cosφ, dφ/ds = cosφ/r − P, P = (p_l − p_g)R₁/γ. The first
//! integral C = r cosφ − Pr²/2 is constant along the meridian and F = 2πγR₁C (attractive positive)
//! at the neck and at every contact line. So cosφ = (C + Pr²/2)/r, and the height and volume of
//! the meridian are the quadratures ∫ cosφ/|sinφ| dr and π∫ r² cosφ/|sinφ| dr. With the roots
//! r± of Pr²/2 − r + C = 0 (where sinφ = 0: necks and bulges), 1 − cosφ = −(P/2)(r − r₊)(r − r₋)/r,
//! and the meridian is integrated in its phase t: r = r₋ + (r₊ − r₋) sin²t for P > 0 (it
//! oscillates between a neck and a bulge), r = r₊ + (r₊ − r₋) sinh²t for P < 0 (one neck),
//! which removes the square-root singularities: dz/dt = 2cosφ √(2r/(|P|(1 + cosφ))). The phase of
//! each contact line comes from its own (r, φ) without root differences, so necks and bulges can
//! cross contact lines smoothly, and one formula covers necks, bulges, monotone meridians and a
//! neck followed by a bulge (P = 0, the catenoid, keeps r = r_e + (r_end − r_e)u²).
//! Gauss–Legendre quadrature of order 20 per piece (pieces end at necks): 20 points agree with 128
//! to the solver's own convergence tolerance (measured over V/R³ = 1e-9 … 0.3, θ = 0 … 85°,
//! R₂/R₁ = 1 … 1000 and the plane). The continuation steps between contact and fold use 10
//! points (within ~1e-8 of the 20-point curve over a 3 648-family scan); every reported state —
//! contact, fold, branch point, the bridge at a gap — is solved with 20.
//!
//! Boundary data: on sphere 1 at filling angle β₁, r₁ = sinβ₁, φ₁ = θ + β₁ − π/2; on sphere 2
//! (radius ρ = R₂/R₁) at β₂, r₂ = ρ sinβ₂, φ₂ = π/2 − θ − β₂; on a plane, φ₂ = π/2 − θ. For a given
//! β₁ the two unknowns (β₂ or r₂, P) solve C₂ = C₁ and the volume
//! V = π∫r²dz − caps (cap of height R(1 − cosβ) = 2R sin²(β/2)); the gap follows as
//! H = Δz − R₁(1 − cosβ₁) − R₂(1 − cosβ₂). The fixed-volume family H(β₁) rises from H = 0 at
//! contact to a fold at the rupture distance (the largest H with a solution) and comes back on
//! the thin-neck (unstable) branch; forces are taken on the thick-neck branch between the fold and
//! contact.
//!
//! Symmetry breaking (equal spheres): on the symmetric family the raw tangent ∇f₁ × ∇f₂ of the
//! 2×3 system is λ·t_sym, t_sym the symmetric direction; λ changes sign where a branch of
//! asymmetric bridges (liquid shifted towards one sphere, β₂ ≠ β₁) crosses. The crossing is
//! located by regula falsi along the traced step on the symmetric curve (β₂ = β₁ imposed, which
//! is regular there, unlike the full system), and a step of 1e-3 along the asymmetric null
//! direction tells whether that branch bends back to smaller gaps on both sides (subcritical: no
//! stable bridge beyond, so this branch point is the rupture distance) or not (then the fold
//! stays the rupture). A sign change of λ that cannot be refined is skipped (near 90° − β the
//! symmetric bridge passes through an exact cylinder, where λ can flip without a crossing).
//! Measured (V/R³ = 1e-4 … 0.1): first at 30° (0.1 % below the symmetric fold at V/R³ = 0.1),
//! then 2–3 % below it at 40°, 6–8 % at 50°, 11–15 % at 60°, 18–20 % at 70° and 26–27 % at 80°;
//! a 1° scan over V/R³ = 1e-6 … 0.3 × 35–120° locates it everywhere except V/R³ = 0.1 at 78°
//! (the fold is reported there, an upper bound) and refuses none.
//! Where the trace stalls beyond a located branch point (the largest bridges at large angles),
//! the family is kept with the branch point as its rupture and the fold unlocated
//! ([`Family::fold_located`]). Independent check:
//! spheres with R₂/R₁ = 1.001 (the unfolded pitchfork) fold within 0.2 % of it. Unequal spheres
//! trace with steps that may not reverse the raw tangent, so that a near-equal pair follows its
//! own fold instead of jumping to the far symmetric one (R₂/R₁ = 1.001 folds within 0.15 % of
//! the equal-sphere branch point for V/R³ = 1e-3 … 0.1 up to 77°); where that stalls, the plain
//! trace is used, and where that fails too (a few families at θ ≥ 74°, and R₂/R₁ = 1.001 at
//! V/R³ = 0.1, 61°) the error is typed.
//!
//! Domain: meridians with cosφ > 0 throughout (no overhang); contact angles up to 150°, one per
//! solid (a wetting sphere on a non-wetting plane or sphere: tested against the ODE). Above
//! 90° the bridge bulges, pulls less and at contact pushes (C < 0, F → 2πγR* cosθ as V → 0:
//! tested), and equal spheres break symmetry well before the fold (a 1.001 pair folds within
//! 0.3 % of that branch point: tested). Measured trouble spot: the symmetric bridge of equal
//! spheres passes through an exact cylinder at β = 90° − θ (neck and bulge on both contact
//! lines at once; the height is ill-conditioned in (β₁, β₂, P) there), where the trace can
//! stall — beyond the branch point, which is the rupture, so the family is kept with its fold
//! unlocated. Unequal spheres and the plane trace through 80–100° (1 of 315 families of a scan
//! over R₂/R₁ = 2, 4, plane × V/R³ = 1e-6 … 1e-2 refused with a typed error, none silently
//! wrong).
//!
//! An independent point needs no trace where the committed seed table covers it
//! ([`solve_seeded_at_gap`], [`young_laplace_seeds`](super::young_laplace_seeds)): Newton at
//! the gap from the table's seed, kept only if the fixed-gap determinant (and, for equal spheres,
//! the symmetric determinant and λ) certify the stable bridge; beyond 0.95 of the estimated
//! rupture gap the fold (or the equal spheres' branch point) is located first. Measured over
//! 20 000 random points: 97 % served, forces within 5e-13 of the trace, ruptures within 3e-10.
//!
//! # References
//! Physics.md §2.7; F. M. Orr, L. E. Scriven, A. P. Rivas, J. Fluid Mech. 67 (1975) 723;
//! G. Lian, C. Thornton, M. J. Adams, J. Colloid Interface Sci. 161 (1993) 138;
//! C. D. Willett et al., Langmuir 16 (2000) 9396.

use super::{Bridge, CapillaryForce, CapillaryModel, LastBridge, check_separation};
use crate::angle::ContactAngle;
use crate::error::{ForceError, Result};
use crate::geometry::Geometry;
use crate::numeric::gauss_legendre::GaussLegendre;
use core::f64::consts::PI;

/// The dimensionless problem: R₁ = 1.
#[derive(Debug, Clone, Copy)]
struct Problem {
    /// R₂/R₁ (∞ for a plane).
    rho: f64,
    /// Contact angle on sphere 1 (the smaller sphere).
    theta: ContactAngle,
    /// Contact angle on the second solid (sphere 2 or the plane).
    theta2: ContactAngle,
    /// V/R₁³.
    volume: f64,
    /// R₁ (m), to restore units.
    r1_m: f64,
}

/// One solution of the family at filling angle β₁.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct YoungLaplaceState {
    /// Filling angle on sphere 1 (rad).
    pub beta1_rad: f64,
    /// Filling angle on sphere 2 (rad); for a plane the contact radius over R₁ instead.
    pub second: f64,
    /// Dimensionless Laplace pressure P = Δp R₁/γ.
    pub pressure: f64,
    /// First integral C = F/(2πγR₁).
    pub first_integral: f64,
    /// Gap H/R₁.
    pub gap: f64,
    /// Neck (or bulge) radius over R₁ (the extremum of r; a contact radius if none).
    pub neck_radius: f64,
    /// Volume residual (V_computed − V)/V.
    pub volume_residual: f64,
}

pub(super) fn cap_volume(radius: f64, beta: f64) -> f64 {
    let h = 2.0 * radius * (0.5 * beta).sin().powi(2);
    PI * h * h * (3.0 * radius - h) / 3.0
}

pub(super) fn cap_height(radius: f64, beta: f64) -> f64 {
    2.0 * radius * (0.5 * beta).sin().powi(2)
}

/// Real roots of P r²/2 − r + C = 0, ascending (stable forms).
fn roots(c: f64, p: f64) -> Vec<f64> {
    if p == 0.0 {
        return vec![c];
    }
    let d = 1.0 - 2.0 * p * c;
    if d < 0.0 {
        return Vec::new();
    }
    let sq = d.sqrt();
    let a = 2.0 * c / (1.0 + sq);
    let b = (1.0 + sq) / p;
    let mut v = vec![a, b];
    v.sort_by(f64::total_cmp);
    v
}

/// cosφ = (C + Pr²/2)/r, with a clearly negative value (an overhang) refused. cosφ = 0 exactly
/// where a perfectly wetting meniscus meets a plane tangentially, so rounding below 0 is clamped.
fn cos_phi(c: f64, p: f64, r: f64) -> Result<f64> {
    let g = (c + 0.5 * p * r * r) / r;
    if !(g > -1e-9) {
        return Err(outside(
            "the meridian turns back on itself (cos(phi) <= 0: overhang)",
        ));
    }
    Ok(g.max(0.0))
}

/// ∫ over r between `anchor` and `other` of (cosφ/|sinφ|, r² cosφ/|sinφ|), cosφ = g = (C + Pr²/2)/r.
///
/// For P ≤ 0 (positive pressures go through [`unduloid_meridian`]). With the roots e (nearer to
/// the interval) and o of Pr²/2 − r + C = 0, 1 − g = −(P/2)(r − e)(r − o)/r; for P < 0 the
/// other root o lies on the other side of e, and the substitution r = e ± |e − o| sinh²t turns
/// dr/√|(r − e)(r − o)| into 2dt: the integrand is smooth even where the roots nearly coincide.
fn piece(
    c: f64,
    p: f64,
    anchor: f64,
    other: f64,
    rs: &[f64],
    gl: &GaussLegendre,
) -> Result<(f64, f64)> {
    let (lo, hi) = if anchor <= other {
        (anchor, other)
    } else {
        (other, anchor)
    };
    let (mut dz, mut vol) = (0.0, 0.0);
    if rs.len() == 2 && p != 0.0 {
        // Root nearest to the interval, and the other one.
        let dist = |x: f64| {
            if x < lo {
                lo - x
            } else if x > hi {
                x - hi
            } else {
                0.0
            }
        };
        let (e, o) = if dist(rs[0]) <= dist(rs[1]) {
            (rs[0], rs[1])
        } else {
            (rs[1], rs[0])
        };
        let side = if lo >= e { 1.0 } else { -1.0 }; // interval above or below e
        if (o - e) * side > 0.0 {
            // Both roots on one side: an unduloid (P > 0), which this piece does not handle.
            return Err(outside(
                "a positive-pressure meridian reached the negative-pressure quadrature",
            ));
        }
        let span = (e - o).abs();
        // (r, dr/dt / √|(r − e)(r − o)|) = (r, 2)
        let map = |t: f64| -> (f64, f64) { (e + side * span * t.sinh().powi(2), 2.0) };
        let t_of = |r: f64| (((r - e).abs() / span).max(0.0)).sqrt().asinh();
        let (ta, tb) = (t_of(lo), t_of(hi));
        let (t0, t1) = if ta <= tb { (ta, tb) } else { (tb, ta) };
        let width = t1 - t0;
        for (&u, &w) in gl.nodes.iter().zip(&gl.weights) {
            let t = t0 + width * u;
            let (r, jac) = map(t);
            let g = cos_phi(c, p, r)?;
            let denom = 0.5 * p.abs() * (1.0 + g) / r;
            if !(denom > 0.0) {
                return Err(outside(
                    "no meridian joins the contact lines (|cos(phi)| > 1)",
                ));
            }
            let f = width * jac * g / denom.sqrt();
            dz += w * f;
            vol += w * f * r * r;
        }
        return Ok((dz, PI * vol));
    }
    // P = 0 (or no real roots): r = anchor + (other − anchor)u².
    let span = other - anchor;
    for (&u, &w) in gl.nodes.iter().zip(&gl.weights) {
        let du2 = span * u * u;
        let r = anchor + du2;
        let g = cos_phi(c, p, r)?;
        let one_minus_g = if rs.len() == 1 && rs[0] == anchor {
            du2 / r
        } else {
            1.0 - g
        };
        let s2 = one_minus_g * (1.0 + g);
        if !(s2 > 0.0) {
            return Err(outside(
                "no meridian joins the contact lines (|cos(phi)| > 1)",
            ));
        }
        let f = g / s2.sqrt() * 2.0 * span.abs() * u;
        dz += w * f;
        vol += w * f * r * r;
    }
    Ok((dz, PI * vol))
}

pub(super) fn outside(reason: &str) -> ForceError {
    ForceError::OutsideDomain {
        model: "young-laplace",
        reason: reason.into(),
    }
}

/// A corrector whose residual (relative volume, first-integral mismatch over r₁) has stopped
/// falling below this has converged to the rounding of the quadrature (which reaches 1e-11
/// near 90°, where the meridian is nearly vertical at a contact line).
const STALLED: f64 = 1e-10;

/// The largest contact angle the fixed-volume solver takes (degrees): validated against the ODE
/// and the limits up to 140°, every family of a scan over V/R³ = 1e-6 … 0.1 converges for
/// 91–140° (one of 18 fails at 150°).
const MAX_CONTACT_ANGLE_DEG: f64 = 150.0;

/// A root of cosφ = 1 this close (relative) to a contact radius is an extremum at that contact
/// line (a meridian meeting a plane almost at 90°, or rounding in the roots).
const EXTREMUM_AT_CONTACT: f64 = 1e-9;

/// Height Δz, volume π∫r²dz and extremum radius of the meridian from (r₁, sinφ₁) to (r₂, sinφ₂).
pub(super) fn meridian(
    c: f64,
    p: f64,
    r1: f64,
    s1: f64,
    r2: f64,
    s2: f64,
    gl: &GaussLegendre,
) -> Result<(f64, f64, f64)> {
    if p > 0.0 {
        return unduloid_meridian(c, p, r1, s1, r2, s2, gl);
    }
    if p < 0.0 {
        return nodoid_meridian(c, p, r1, s1, r2, s2, gl);
    }
    let rs = roots(c, p);
    // Both halves of a meridian through an extremum (neck or bulge) at radius e.
    let through = |e: f64| -> Result<(f64, f64, f64)> {
        let (z1, v1) = piece(c, p, e, r1, &rs, gl)?;
        let (z2, v2) = piece(c, p, e, r2, &rs, gl)?;
        Ok((z1 + z2, v1 + v2, e))
    };
    if s1 < 0.0 && s2 > 0.0 {
        // Neck: r falls to the largest root below both contact radii, then rises.
        let e = rs
            .iter()
            .copied()
            .filter(|&e| e > 0.0 && e <= r1.min(r2) * (1.0 + EXTREMUM_AT_CONTACT))
            .fold(f64::NAN, f64::max);
        if !e.is_finite() {
            return Err(outside("no neck between the contact lines"));
        }
        through(e.min(r1.min(r2)))
    } else if s1 > 0.0 && s2 < 0.0 {
        // Bulge: r rises to the smallest root above both contact radii, then falls.
        let e = rs
            .iter()
            .copied()
            .filter(|&e| e >= r1.max(r2) * (1.0 - EXTREMUM_AT_CONTACT))
            .fold(f64::NAN, f64::min);
        if !e.is_finite() {
            return Err(outside("no bulge between the contact lines"));
        }
        through(e.max(r1.max(r2)))
    } else {
        // Monotone meridian: anchor the substitution at the end nearer to sinφ = 0.
        let increasing = s1 >= 0.0 && s2 >= 0.0;
        if (increasing && r2 < r1) || (!increasing && r1 < r2) {
            return Err(outside(
                "the contact lines cannot be joined by a monotone meridian",
            ));
        }
        let (anchor, other) = if s1.abs() <= s2.abs() {
            (r1, r2)
        } else {
            (r2, r1)
        };
        let (z, v) = piece(c, p, anchor, other, &rs, gl)?;
        Ok((z, v, if s1.abs() <= s2.abs() { r1 } else { r2 }))
    }
}

/// dz/dt of a meridian integrated in its phase: 2cosφ √(2r/(|P|(1 + cosφ))) with
/// 1 − cosφ = (|P|/2)(S sinh t cosh t)²/r (P < 0) or (P/2)(S sin t cos t)²/r (P > 0), `sc` the
/// product in brackets; a clearly negative cosφ (overhang) is refused, rounding below 0 clamped.
fn phase_integrand(p: f64, r: f64, sc: f64) -> Result<f64> {
    let a = p.abs();
    let g = 1.0 - 0.5 * a * sc * sc / r;
    if !(r > 0.0 && g > -1e-9) {
        return Err(outside(
            "the meridian turns back on itself (cos(phi) <= 0: overhang)",
        ));
    }
    let g = g.max(0.0);
    Ok(2.0 * g * (2.0 * r / (a * (1.0 + g))).sqrt())
}

/// Where a contact line (radius r, sinφ = s in the direction from contact 1 to contact 2) sits
/// on the unduloid of pressure P > 0 through it: the phase t with r = r_neck + (u + w) sin²t,
/// (u, w) = (r − r_neck, r_bulge − r), negative while r falls (towards a neck).
///
/// With q = Pr − 1 and 1 − cosφ = s²/(1 + cosφ): u w = 2r(1 − cosφ)/P, u − w = 2q/P and
/// u + w = 2√d/P with d = (1 − Pr cosφ)² + (Pr s)² = 1 − 2PC; the larger of u, w comes from
/// the sum and difference, the smaller from the product, so both keep their relative accuracy
/// when the contact line sits at an extremum (u or w → 0), where a root-difference would not.
fn unduloid_phase(p: f64, r: f64, s: f64) -> f64 {
    let cos = (1.0 - s * s).max(0.0).sqrt();
    let one_minus_cos = s * s / (1.0 + cos);
    let q = p.mul_add(r, -1.0);
    let x = -q + p * r * one_minus_cos;
    let y = p * r * s;
    let sq = x.hypot(y);
    let product = 2.0 * r * one_minus_cos / p;
    let (u, w) = if q >= 0.0 {
        let u = (sq + q) / p;
        (u, if u > 0.0 { product / u } else { 0.0 })
    } else {
        let w = (sq - q) / p;
        (if w > 0.0 { product / w } else { 0.0 }, w)
    };
    let tau = u.sqrt().atan2(w.sqrt());
    if s < 0.0 { -tau } else { tau }
}

/// The meridian of a bridge at positive Laplace pressure from contact 1 to contact 2: a piece
/// of the curve r = e + S sin²t, which oscillates between the roots e = 2C/(1 + √(1 − 2PC)) (a
/// neck if C > 0; negative, so never reached, if C < 0) and e + S, S = 2√(1 − 2PC)/P (a
/// bulge), integrated in its phase t: 1 − cosφ = (P/2)S² sin²t cos²t/r, and
/// dz/dt = 2 cosφ √(2r/(P(1 + cosφ))), regular everywhere (no square-root end points). The
/// phase runs forward from contact 1 over (0, π) to the next point with contact 2's phase
/// (mod π, the period of r), so one formula covers necks, bulges, monotone meridians and a
/// neck followed by a bulge (a wetting first solid, a non-wetting second one), and the residual
/// stays smooth when an extremum crosses a contact line. Pieces end at the necks (t ≡ 0 mod π),
/// where a thin neck makes the integrand vary fastest.
fn unduloid_meridian(
    c: f64,
    p: f64,
    r1: f64,
    s1: f64,
    r2: f64,
    s2: f64,
    gl: &GaussLegendre,
) -> Result<(f64, f64, f64)> {
    let (t1, t2) = (unduloid_phase(p, r1, s1), unduloid_phase(p, r2, s2));
    let sq = (1.0 - 2.0 * p * c).max(0.0).sqrt();
    let neck = 2.0 * c / (1.0 + sq);
    let span = 2.0 * sq / p;
    let length = (t2 - t1).rem_euclid(PI);
    let end = t1 + length;
    let (mut dz, mut vol) = (0.0, 0.0);
    let mut a = t1;
    let mut next_neck = (t1 / PI).floor() * PI + PI;
    if next_neck - t1 <= 0.0 {
        next_neck += PI;
    }
    let mut has_neck = false;
    loop {
        let b = if next_neck < end { next_neck } else { end };
        let width = b - a;
        for (&u, &w) in gl.nodes.iter().zip(&gl.weights) {
            let t = a + width * u;
            let (sn, cs) = t.sin_cos();
            let r = neck + span * sn * sn;
            let sc = span * sn * cs;
            let f = width * phase_integrand(p, r, sc)?;
            dz += w * f;
            vol += w * f * r * r;
        }
        if !(b < end) {
            break;
        }
        has_neck = true;
        a = b;
        next_neck += PI;
    }
    // A neck inside (or at an end of) the meridian, else a bulge, else the contact radius
    // nearer to an extremum.
    let through = |k: f64| {
        let m = ((t1 - k) / PI).ceil() * PI + k;
        m >= t1 && m <= end
    };
    let extremum = if has_neck || through(0.0) {
        neck
    } else if through(0.5 * PI) {
        neck + span
    } else if s1.abs() <= s2.abs() {
        r1
    } else {
        r2
    };
    Ok((dz, PI * vol, extremum))
}

/// Where a contact line (radius r, sinφ = s in the direction from contact 1 to contact 2) sits
/// on the meridian of pressure P < 0 through it, r = e + S sinh²t (e the neck radius, S the
/// distance of the other, negative root): |t| from the contact data, with the sign of s
/// (negative while r falls towards the neck).
///
/// (r − e)(r − e + S) = 2r(1 − cosφ)/|P| and S = 2√d/|P|, d = (1 + |P|r cosφ)² + (Pr s)²:
/// r − e is the product over the larger factor, so it keeps its relative accuracy at the neck.
fn nodoid_phase(p: f64, r: f64, s: f64) -> f64 {
    let cos = (1.0 - s * s).max(0.0).sqrt();
    let one_minus_cos = s * s / (1.0 + cos);
    let a = -p;
    let sq = (1.0 + a * r * cos).hypot(a * r * s);
    let span = 2.0 * sq / a;
    let product = 2.0 * r * one_minus_cos / a;
    let v = 0.5 * (span + (span * span + 4.0 * product).sqrt());
    let u = product / v;
    let tau = (u / span).sqrt().asinh();
    if s < 0.0 { -tau } else { tau }
}

/// The meridian of a bridge at negative Laplace pressure (C > 0: a single neck, e =
/// 2C/(1 + √(1 − 2PC)), the other root e − S negative, S = 2√(1 − 2PC)/|P|) from contact 1 to
/// contact 2, integrated in t with r = e + S sinh²t: 1 − cosφ = (|P|/2)S² sinh²t cosh²t/r and
/// dz/dt = 2 cosφ √(2r/(|P|(1 + cosφ))). The phases of the contact lines come from their own
/// data ([`nodoid_phase`]), so the residual stays smooth when the neck crosses a contact line
/// (a second solid near 90°); the piece is split at the neck, where a thin neck makes the
/// integrand vary fastest.
fn nodoid_meridian(
    c: f64,
    p: f64,
    r1: f64,
    s1: f64,
    r2: f64,
    s2: f64,
    gl: &GaussLegendre,
) -> Result<(f64, f64, f64)> {
    let a = -p;
    if !(c > 0.0) {
        return Err(outside(
            "the meridian turns back on itself (cos(phi) <= 0: overhang)",
        ));
    }
    let sq = (1.0 - 2.0 * p * c).sqrt();
    let neck = 2.0 * c / (1.0 + sq);
    let span = 2.0 * sq / a;
    let t1 = nodoid_phase(p, r1, s1);
    // Contact 2 at its own phase, so that the residual stays smooth as the neck crosses it; while
    // the two first integrals still differ that phase can lie beyond the point of contact 1's
    // meridian where cosφ reaches 0 (r² = 2C/|P|), and is held there.
    let limit = ((((2.0 * c / a).sqrt() - neck) / span).max(0.0))
        .sqrt()
        .asinh();
    let t2 = nodoid_phase(p, r2, s2).min(limit);
    if !(t1.is_finite() && t2.is_finite()) {
        return Err(outside(
            "the contact lines cannot be joined by a monotone meridian",
        ));
    }
    // Contact 2 behind contact 1 (only while the iterates are off the solution: no meridian
    // joins them) integrates backwards, with negative height and volume: the residual continues
    // smoothly through the zero-length meridian, and can never be satisfied there (a bridge has
    // positive volume and gap).
    let (lo_t, hi_t, sign) = if t2 >= t1 {
        (t1, t2, 1.0)
    } else {
        (t2, t1, -1.0)
    };
    let (mut dz, mut vol) = (0.0, 0.0);
    let through_neck = lo_t < 0.0 && hi_t > 0.0;
    let pieces: &[(f64, f64)] = if through_neck {
        &[(lo_t, 0.0), (0.0, hi_t)]
    } else {
        &[(lo_t, hi_t)]
    };
    for &(lo, hi) in pieces {
        let width = hi - lo;
        for (&u, &w) in gl.nodes.iter().zip(&gl.weights) {
            let t = lo + width * u;
            // sinh and cosh from one exponential (|t| stays O(1); the rounding of sinh near
            // t = 0 is absolute, and sinh enters only through S sinh²t and S sinh t cosh t).
            let ex = t.exp();
            let (sh, ch) = (0.5 * (ex - 1.0 / ex), 0.5 * (ex + 1.0 / ex));
            let r = neck + span * sh * sh;
            let sc = span * sh * ch;
            let f = width * phase_integrand(p, r, sc)?;
            dz += w * f;
            vol += w * f * r * r;
        }
    }
    let extremum = if t1 <= 0.0 && t2 >= 0.0 {
        neck
    } else if s1.abs() <= s2.abs() {
        r1
    } else {
        r2
    };
    Ok((sign * dz, sign * PI * vol, extremum))
}

impl Problem {
    fn new(bridge: &Bridge) -> Result<Self> {
        Self::with_angles(bridge, bridge.second_contact_angle())
    }

    /// The bridge's contact angle on the first solid of its geometry, `second` on the second.
    fn with_angles(bridge: &Bridge, second: ContactAngle) -> Result<Self> {
        let first = bridge.contact_angle();
        let (r1, rho, theta, theta2) = match bridge.geometry() {
            Geometry::SpherePlane { radius_m } => (radius_m, f64::INFINITY, first, second),
            Geometry::SphereSphere { r1_m, r2_m } => {
                if r1_m <= r2_m {
                    (r1_m, r2_m / r1_m, first, second)
                } else {
                    (r2_m, r1_m / r2_m, second, first)
                }
            }
        };
        let volume = bridge.volume_m3() / r1.powi(3);
        if !(volume > 0.0) {
            return Err(outside("the bridge has no volume"));
        }
        if !(first.degrees() <= MAX_CONTACT_ANGLE_DEG && second.degrees() <= MAX_CONTACT_ANGLE_DEG)
        {
            return Err(outside(
                "contact angles above 150 degrees are not supported (validated up to 150)",
            ));
        }
        Ok(Self {
            rho,
            theta,
            theta2,
            volume,
            r1_m: r1,
        })
    }

    /// Equal spheres with equal angles: the problem is mirror-symmetric.
    fn symmetric(&self) -> bool {
        self.rho == 1.0 && self.theta == self.theta2
    }

    fn plane(&self) -> bool {
        self.rho.is_infinite()
    }

    /// Residuals (scaled) of (t₂, P) at β₁, plus (gap, C, extremum, volume residual).
    fn residuals(
        &self,
        beta1: f64,
        t2: f64,
        p: f64,
        gl: &GaussLegendre,
    ) -> Result<([f64; 2], f64, f64, f64, f64)> {
        let (th, th2) = (self.theta, self.theta2);
        let r1 = beta1.sin();
        let (cos1, sin1) = (th.sin_plus(beta1), -th.cos_plus(beta1));
        let c = r1 * cos1 - 0.5 * p * r1 * r1;
        let (r2, cos2, sin2, h2, cap2) = if self.plane() {
            (t2, th2.sin(), th2.cos(), 0.0, 0.0)
        } else {
            (
                self.rho * t2.sin(),
                th2.sin_plus(t2),
                th2.cos_plus(t2),
                cap_height(self.rho, t2),
                cap_volume(self.rho, t2),
            )
        };
        if !(r2 > 0.0) || !(t2 < PI) {
            return Err(outside("second contact line out of range"));
        }
        let c2 = r2 * cos2 - 0.5 * p * r2 * r2;
        let (dz, vol, extremum) = meridian(c, p, r1, sin1, r2, sin2, gl)?;
        let v = vol - cap_volume(1.0, beta1) - cap2;
        let gap = dz - cap_height(1.0, beta1) - h2;
        let scale = r1.max(1e-300);
        Ok((
            [(c2 - c) / scale, (v - self.volume) / self.volume],
            gap,
            c,
            extremum,
            (v - self.volume) / self.volume,
        ))
    }

    /// Everything at x = (β₁, t₂, P): residuals (C₂ − C₁, volume) and the gap.
    fn eval(&self, x: [f64; 3], gl: &GaussLegendre) -> Result<Eval> {
        let (f, gap, c, extremum, volres) = self.residuals(x[0], x[1], x[2], gl)?;
        Ok(Eval {
            f,
            gap,
            c,
            extremum,
            volres,
        })
    }

    /// Small-bridge estimate of the contact (H = 0) solution.
    fn contact_guess(&self) -> [f64; 3] {
        let r_star = if self.plane() {
            2.0
        } else {
            2.0 * self.rho / (1.0 + self.rho)
        };
        let alpha = (2.0 * self.volume / (PI * r_star.powi(3))).sqrt().sqrt() * r_star;
        let beta1 = alpha.min(1.2);
        let x = beta1.sin();
        let t2 = if self.plane() {
            x
        } else {
            (x / self.rho).min(1.0).asin()
        };
        let h2 = if self.plane() {
            0.0
        } else {
            cap_height(self.rho, t2)
        };
        let gc = cap_height(1.0, beta1) + h2;
        let sum_cos = self.theta.cos_plus(beta1)
            + if self.plane() {
                self.theta2.cos()
            } else {
                self.theta2.cos_plus(t2)
            };
        let rho_m = gc / sum_cos.max(1e-3);
        let neck = (x - rho_m * (1.0 - self.theta.sin_plus(beta1))).max(0.3 * x);
        [beta1, t2, 1.0 / neck - 1.0 / rho_m]
    }
}

/// A state tried by the fold refinement: (y, its values, its arclength step, its Jacobian).
type FoldCandidate = ([f64; 3], Eval, f64, [[f64; 3]; 3]);

/// Values at one point of the (β₁, t₂, P) space.
#[derive(Debug, Clone, Copy)]
struct Eval {
    f: [f64; 2],
    gap: f64,
    c: f64,
    extremum: f64,
    volres: f64,
}

/// Solves a 3×3 system by Gaussian elimination with partial pivoting.
fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let mut m = [
        [a[0][0], a[0][1], a[0][2], b[0]],
        [a[1][0], a[1][1], a[1][2], b[1]],
        [a[2][0], a[2][1], a[2][2], b[2]],
    ];
    for col in 0..3 {
        let piv = (col..3).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if !(m[piv][col].abs() > 0.0) {
            return None;
        }
        m.swap(col, piv);
        for row in col + 1..3 {
            let f = m[row][col] / m[col][col];
            for k in col..4 {
                m[row][k] -= f * m[col][k];
            }
        }
    }
    let mut x = [0.0; 3];
    for row in (0..3).rev() {
        let mut s = m[row][3];
        for k in row + 1..3 {
            s -= m[row][k] * x[k];
        }
        x[row] = s / m[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// The extra equation of a corrector: value and gradient at y.
type Extra<'a> = dyn Fn([f64; 3], &Eval, &[[f64; 3]; 3]) -> (f64, [f64; 3]) + 'a;

/// The contact condition gap = 0 as a corrector equation (value and gradient), in units of
/// `gap_scale`.
fn contact_residual(gap_scale: f64, e: &Eval, j: &[[f64; 3]; 3]) -> (f64, [f64; 3]) {
    (
        e.gap / gap_scale,
        [
            j[2][0] / gap_scale,
            j[2][1] / gap_scale,
            j[2][2] / gap_scale,
        ],
    )
}

/// Pseudo-arclength machinery in scaled variables y = x/scale.
struct Tracer<'a> {
    problem: &'a Problem,
    gl: &'a GaussLegendre,
    scale: [f64; 3],
}

impl Tracer<'_> {
    fn x(&self, y: [f64; 3]) -> [f64; 3] {
        [
            y[0] * self.scale[0],
            y[1] * self.scale[1],
            y[2] * self.scale[2],
        ]
    }

    fn eval(&self, y: [f64; 3]) -> Result<Eval> {
        self.problem.eval(self.x(y), self.gl)
    }

    /// Rows of ∂(f₁, f₂, gap)/∂y by central differences.
    fn jacobian(&self, y: [f64; 3]) -> Result<[[f64; 3]; 3]> {
        let mut j = [[0.0; 3]; 3];
        for k in 0..3 {
            let h = 1e-6 * y[k].abs().max(1e-3);
            let (mut yp, mut ym) = (y, y);
            yp[k] += h;
            ym[k] -= h;
            let (ep, em) = (self.eval(yp)?, self.eval(ym)?);
            j[0][k] = (ep.f[0] - em.f[0]) / (2.0 * h);
            j[1][k] = (ep.f[1] - em.f[1]) / (2.0 * h);
            j[2][k] = (ep.gap - em.gap) / (2.0 * h);
        }
        Ok(j)
    }

    /// Rows of ∂(f₁, f₂, gap)/∂y by forward differences from the known values `e` at y: half
    /// the evaluations of [`Self::jacobian`], for the correctors, the continuation's steps and
    /// the fold refinement (Newton, tangents and the slope dH/ds, whose zero fixes H to second
    /// order, need no more); the branch-point refinement keeps central differences.
    fn jacobian_from(&self, y: [f64; 3], e: &Eval) -> Result<[[f64; 3]; 3]> {
        let mut j = [[0.0; 3]; 3];
        for k in 0..3 {
            let h = 1e-7 * y[k].abs().max(1e-3);
            let mut yp = y;
            yp[k] += h;
            let ep = self.eval(yp)?;
            j[0][k] = (ep.f[0] - e.f[0]) / h;
            j[1][k] = (ep.f[1] - e.f[1]) / h;
            j[2][k] = (ep.gap - e.gap) / h;
        }
        Ok(j)
    }

    /// Newton on [f = 0, extra(y) = 0] with backtracking, from a fresh Jacobian at y.
    fn correct(&self, y: [f64; 3], extra: &Extra<'_>) -> Result<([f64; 3], Eval)> {
        self.correct_from(y, extra, None)
    }

    /// Newton on [f = 0, extra(y) = 0]: chord steps with the last Jacobian (`known`, at a nearby
    /// point of the curve, or the last one computed), kept up to date by Broyden's rank-one
    /// update, while each full step at least halves the residual; otherwise a fresh Jacobian
    /// and a Newton step with backtracking. (A Jacobian costs three evaluations, a chord step
    /// one.) Started from `known`, it gives up when a fresh Jacobian does not finish the job
    /// (the caller shortens its step, which costs less than insisting, or retries patiently with
    /// `None`, which has no such limit; measured: a cold family 9 % faster than giving up after
    /// three, the scans' refusals 7 → 6).
    fn correct_from(
        &self,
        mut y: [f64; 3],
        extra: &Extra<'_>,
        known: Option<&[[f64; 3]; 3]>,
    ) -> Result<([f64; 3], Eval)> {
        let mut e = self.eval(y)?;
        let mut last = f64::INFINITY;
        let mut j = match known {
            Some(j) => *j,
            None => self.jacobian_from(y, &e)?,
        };
        let mut fresh = known.is_none();
        let mut refreshed = usize::from(fresh);
        // Broyden's rank-one update of the rows (f₁, f₂, gap) after a step s = y' − y.
        let broyden = |j: &mut [[f64; 3]; 3], s: [f64; 3], e: &Eval, et: &Eval| {
            broyden_update(j, s, [et.f[0] - e.f[0], et.f[1] - e.f[1], et.gap - e.gap]);
        };
        for _ in 0..60 {
            let (g, dg) = extra(y, &e, &j);
            let norm = e.f[0].abs() + e.f[1].abs() + g.abs();
            if norm < 1e-14 || (norm < STALLED && norm >= 0.5 * last) {
                return Ok((y, e));
            }
            let step = solve3([j[0], j[1], dg], [e.f[0], e.f[1], g]);
            if !fresh {
                // Chord step: kept only if it contracts well.
                if let Some(step) = step {
                    let trial = [y[0] - step[0], y[1] - step[1], y[2] - step[2]];
                    if let Ok(et) = self.eval(trial) {
                        let (gt, _) = extra(trial, &et, &j);
                        if et.f[0].abs() + et.f[1].abs() + gt.abs() < 0.5 * norm {
                            last = norm;
                            broyden(&mut j, [-step[0], -step[1], -step[2]], &e, &et);
                            y = trial;
                            e = et;
                            continue;
                        }
                    }
                }
                if norm < STALLED && norm >= 0.5 * last {
                    // Converged to rounding: the chord step only failed to halve noise.
                    return Ok((y, e));
                }
                if known.is_some() && refreshed >= 1 {
                    if norm < STALLED {
                        // Converged to rounding; further steps only stir the noise.
                        return Ok((y, e));
                    }
                    // Hard going on a continuation step: the caller shortens it.
                    return Err(ForceError::NotConverged {
                        what: "young-laplace corrector",
                        estimated_error: norm,
                    });
                }
                j = self.jacobian_from(y, &e)?;
                fresh = true;
                refreshed += 1;
                continue;
            }
            last = norm;
            let step = step.ok_or(ForceError::NotConverged {
                what: "young-laplace corrector (singular system)",
                estimated_error: norm,
            })?;
            let mut t = 1.0;
            let mut moved = false;
            for _ in 0..30 {
                let trial = [y[0] - t * step[0], y[1] - t * step[1], y[2] - t * step[2]];
                if let Ok(et) = self.eval(trial) {
                    let (gt, _) = extra(trial, &et, &j);
                    if et.f[0].abs() + et.f[1].abs() + gt.abs() < norm {
                        broyden(&mut j, [-t * step[0], -t * step[1], -t * step[2]], &e, &et);
                        y = trial;
                        e = et;
                        moved = true;
                        break;
                    }
                }
                t *= 0.5;
            }
            if !moved {
                return if norm < STALLED {
                    Ok((y, e))
                } else {
                    Err(ForceError::NotConverged {
                        what: "young-laplace corrector",
                        estimated_error: norm,
                    })
                };
            }
            // Go on with chord steps on this Jacobian (Broyden-updated).
            fresh = false;
        }
        let (g, _) = extra(y, &e, &j);
        let norm = e.f[0].abs() + e.f[1].abs() + g.abs();
        if norm < STALLED {
            return Ok((y, e));
        }
        Err(ForceError::NotConverged {
            what: "young-laplace corrector",
            estimated_error: norm,
        })
    }
}

/// Broyden's rank-one update of a Jacobian `j` after a step `s` that changed the residuals by
/// `change`: j += (change − j s) sᵀ/(sᵀs) (nothing for a zero step).
fn broyden_update(j: &mut [[f64; 3]; 3], s: [f64; 3], change: [f64; 3]) {
    let ss = dot(s, s);
    if ss > 0.0 {
        for (row, dr) in j.iter_mut().zip(change) {
            let c = (dr - dot(*row, s)) / ss;
            for (a, sk) in row.iter_mut().zip(s) {
                *a += c * sk;
            }
        }
    }
}

/// Unit tangent of the curve f = 0 (cross product of the two gradient rows).
fn tangent(j: &[[f64; 3]; 3]) -> [f64; 3] {
    let t = raw_tangent(j);
    let n = dot(t, t).sqrt();
    [t[0] / n, t[1] / n, t[2] / n]
}

fn state(x: [f64; 3], e: &Eval) -> YoungLaplaceState {
    YoungLaplaceState {
        beta1_rad: x[0],
        second: x[1],
        pressure: x[2],
        first_integral: e.c,
        gap: e.gap,
        neck_radius: e.extremum,
        volume_residual: e.volres,
    }
}

/// The exact solver as a [`CapillaryModel`] (`young-laplace`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct YoungLaplace;

/// The fixed-volume family of a bridge: contact solution, fold, symmetry-breaking branch point
/// and rupture.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Family {
    /// Solution at contact (H = 0).
    pub contact: YoungLaplaceState,
    /// Solution at the fold of the traced family (the largest gap on it); when
    /// `fold_located` is false, the largest gap the trace reached beyond the branch point (a
    /// lower bound of the fold).
    pub fold: YoungLaplaceState,
    /// Whether `fold` is the located fold. The trace of the largest equal-sphere bridges at
    /// large angles can stall between a located branch point (the rupture) and the symmetric
    /// fold; the family is then kept with the branch point as its rupture.
    pub fold_located: bool,
    /// Where another solution branch crosses the traced one before its fold: for equal spheres
    /// at large contact angles the symmetric bridge meets the branch of bridges whose liquid
    /// shifts towards one sphere, and no stable bridge exists beyond it (physics.md §2.7).
    pub branch_point: Option<YoungLaplaceState>,
    /// R₁ (m).
    pub r1_m: f64,
}

impl Family {
    /// The largest gap with a stable bridge, over R₁: the branch point if there is one, else the
    /// fold.
    pub fn rupture_gap(&self) -> f64 {
        self.branch_point.map_or(self.fold.gap, |b| b.gap)
    }
}

/// The contact solution by continuation in the contact angle from θ = 0, where the small-bridge
/// estimate is good, to the target angle (for large angles the estimate is too far off).
fn contact_by_homotopy(
    problem: &Problem,
    gl: &GaussLegendre,
    scale: [f64; 3],
) -> Result<([f64; 3], Eval)> {
    let target = problem.theta.radians();
    let target2 = problem.theta2.radians();
    let steps = (target.max(target2).to_degrees() / 2.5).ceil().max(1.0) as usize;
    let gap_scale = scale[0] * scale[0];
    let gap_zero = |_: [f64; 3], e: &Eval, j: &[[f64; 3]; 3]| contact_residual(gap_scale, e, j);
    let mut y: Option<[f64; 3]> = None;
    let mut last = None;
    for k in 0..=steps {
        let theta = ContactAngle::from_radians(target * k as f64 / steps as f64)?;
        let theta2 = ContactAngle::from_radians(target2 * k as f64 / steps as f64)?;
        let p = Problem {
            theta,
            theta2,
            ..*problem
        };
        let tr = Tracer {
            problem: &p,
            gl,
            scale,
        };
        let start = match y {
            Some(v) => v,
            None => {
                let g = p.contact_guess();
                [g[0] / scale[0], g[1] / scale[1], g[2] / scale[2]]
            }
        };
        let (yk, ek) = tr.correct(start, &gap_zero)?;
        y = Some(yk);
        last = Some((yk, ek));
    }
    last.ok_or(ForceError::NotConverged {
        what: "young-laplace contact homotopy",
        estimated_error: 1.0,
    })
}

/// Maps the fixed-volume family: the contact solution and the fold (rupture), by pseudo-arclength
/// continuation from contact along the thick-neck branch.
///
/// ```
/// # use cohesion_forces::{Bridge, ContactAngle, Geometry, capillary::young_laplace::solve_family};
/// let b = Bridge::new(Geometry::sphere_sphere(1.0, 1.0)?, 1e-3, ContactAngle::from_degrees(0.0)?, 1.0)?;
/// let f = solve_family(&b)?;
/// // A small perfectly wetting bridge ruptures within 1 % of Lian's V^(1/3) = 0.1 R ...
/// assert!((f.fold.gap / 0.1 - 1.0).abs() < 0.01);
/// // ... and pulls at contact a little less than the Derjaguin 2πγR (F = 2πγR₁C).
/// assert!(f.contact.first_integral > 0.9 && f.contact.first_integral < 1.0);
/// # Ok::<(), cohesion_forces::ForceError>(())
/// ```
pub fn solve_family(bridge: &Bridge) -> Result<Family> {
    Ok(trace(&Problem::new(bridge)?, GaussLegendre::order_20())?.0)
}

/// [`solve_family`] with a Gauss–Legendre rule of `order` points (refinement checks).
pub fn solve_family_with_order(bridge: &Bridge, order: usize) -> Result<Family> {
    Ok(trace(&Problem::new(bridge)?, &GaussLegendre::new(order))?.0)
}

/// A traced branch: the family, points (scaled y, gap) from contact to the fold, and the scale.
type Traced = (Family, Vec<TracePoint>, [f64; 3]);

/// A point of the traced branch: scaled unknowns, gap, unit tangent, and the arclength step of
/// the predictor that leads to the next point.
#[derive(Debug, Clone, Copy)]
struct TracePoint {
    y: [f64; 3],
    gap: f64,
    tangent: [f64; 3],
    step_to_next: f64,
    /// λ of [`symmetric_branch_point`] there (meaningful for symmetric problems only).
    symmetry: f64,
    /// ∂(f₁, f₂, gap)/∂y there.
    jacobian: [[f64; 3]; 3],
}

/// The point on the curve at arclength step h from `from` along its tangent (predictor–corrector).
fn along(tr: &Tracer<'_>, from: &TracePoint, h: f64) -> Result<([f64; 3], Eval)> {
    patient_step_along(tr, from.y, from.tangent, h, &from.jacobian)
}

/// The point of the symmetric curve (equal spheres, β₂ = β₁) a distance `h` along `from`'s
/// tangent: Newton on [volume, arclength] in (β, P) with β₂ tied to β₁. At the symmetry-breaking
/// branch point the full corrector is singular (two branches cross there), this one is not.
fn symmetric_step_along(tr: &Tracer<'_>, from: &TracePoint, h: f64) -> Result<([f64; 3], Eval)> {
    let (s0, s1) = (tr.scale[0], tr.scale[1]);
    let t = from.tangent;
    let pred = [
        from.y[0] + h * t[0],
        from.y[1] + h * t[1],
        from.y[2] + h * t[2],
    ];
    let at = |beta: f64, q: f64| [beta / s0, beta / s1, q];
    let residual = |beta: f64, q: f64| -> Result<([f64; 2], Eval)> {
        let y = at(beta, q);
        let e = tr.eval(y)?;
        let arc = dot(t, [y[0] - pred[0], y[1] - pred[1], y[2] - pred[2]]);
        Ok(([e.f[1], arc], e))
    };
    // Forward differences from the current point; the arclength row is linear and exact.
    let jacobian = |beta: f64, q: f64, g: [f64; 2]| -> Result<[[f64; 2]; 2]> {
        let hb = 1e-7 * beta.abs().max(1e-6);
        let (gb, _) = residual(beta + hb, q)?;
        let hq = 1e-7 * q.abs().max(1e-3);
        let (gq, _) = residual(beta, q + hq)?;
        Ok([
            [(gb[0] - g[0]) / hb, (gq[0] - g[0]) / hq],
            [t[0] / s0 + t[1] / s1, t[2]],
        ])
    };
    let (mut beta, mut q) = (0.5 * (pred[0] * s0 + pred[1] * s1), pred[2]);
    let (mut g, mut e) = residual(beta, q)?;
    let mut a = jacobian(beta, q, g)?;
    let mut fresh = true;
    let mut last = f64::INFINITY;
    for _ in 0..40 {
        let norm = g[0].abs() + g[1].abs();
        if norm < 1e-14 || (norm < STALLED && norm >= 0.5 * last) {
            return Ok((at(beta, q), e));
        }
        let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        let step = (det.abs() > 0.0 && det.is_finite()).then(|| {
            (
                (g[0] * a[1][1] - g[1] * a[0][1]) / det,
                (a[0][0] * g[1] - a[1][0] * g[0]) / det,
            )
        });
        // Chord steps on the last Jacobian while they halve the residual; otherwise a fresh
        // Jacobian and a Newton step with backtracking.
        let mut moved = false;
        if let Some((db, dq)) = step {
            let mut scale = 1.0;
            for _ in 0..if fresh { 30 } else { 1 } {
                if let Ok((gt, et)) = residual(beta - scale * db, q - scale * dq) {
                    let nt = gt[0].abs() + gt[1].abs();
                    if nt < if fresh { norm } else { 0.5 * norm } {
                        beta -= scale * db;
                        q -= scale * dq;
                        g = gt;
                        e = et;
                        moved = true;
                        break;
                    }
                }
                scale *= 0.5;
            }
        }
        if moved {
            last = norm;
            fresh = false;
            continue;
        }
        if fresh {
            break;
        }
        a = jacobian(beta, q, g)?;
        fresh = true;
    }
    let norm = g[0].abs() + g[1].abs();
    if norm < STALLED {
        Ok((at(beta, q), e))
    } else {
        Err(ForceError::NotConverged {
            what: "young-laplace symmetric corrector",
            estimated_error: norm,
        })
    }
}

/// [`step_along`] starting from the Jacobian `known` at y, and if that gives up, again with
/// the patient corrector (fresh Jacobians as often as needed): for the refinements (fold,
/// branch point, gap), whose steps cannot simply be shortened.
fn patient_step_along(
    tr: &Tracer<'_>,
    y: [f64; 3],
    t: [f64; 3],
    h: f64,
    known: &[[f64; 3]; 3],
) -> Result<([f64; 3], Eval)> {
    step_along(tr, y, t, h, Some(known)).or_else(|_| step_along(tr, y, t, h, None))
}

/// Predictor y + h·t, corrected back onto the curve in the plane normal to t (chord steps with
/// `known`, the Jacobian at y, while they contract).
fn step_along(
    tr: &Tracer<'_>,
    y: [f64; 3],
    t: [f64; 3],
    h: f64,
    known: Option<&[[f64; 3]; 3]>,
) -> Result<([f64; 3], Eval)> {
    let pred = [y[0] + h * t[0], y[1] + h * t[1], y[2] + h * t[2]];
    let arc = move |yy: [f64; 3], _: &Eval, _: &[[f64; 3]; 3]| {
        (
            dot(t, [yy[0] - pred[0], yy[1] - pred[1], yy[2] - pred[2]]),
            t,
        )
    };
    tr.correct_from(pred, &arc, known)
}

/// The fixed-volume solution at contact (H = 0) only, without tracing the family to its fold.
pub fn solve_contact(bridge: &Bridge) -> Result<YoungLaplaceState> {
    let problem = Problem::new(bridge)?;
    let gl = GaussLegendre::order_20();
    let (tr, y0, e0) = contact(&problem, gl)?;
    Ok(state(tr.x(y0), &e0))
}

/// The scaled tracer of `problem` and its contact solution.
fn contact<'a>(
    problem: &'a Problem,
    gl: &'a GaussLegendre,
) -> Result<(Tracer<'a>, [f64; 3], Eval)> {
    let guess = problem.contact_guess();
    // Signed scales: y = (1, 1, 1) is the guess.
    let p_scale = if guess[2].abs() > 1e-6 {
        guess[2]
    } else {
        1e-6
    };
    let scale = [guess[0].max(1e-12), guess[1].max(1e-12), p_scale];
    let tr = Tracer { problem, gl, scale };
    // Contact: f = 0 and gap = 0.
    let gap_scale = scale[0] * scale[0];
    let gap_zero = |_: [f64; 3], e: &Eval, j: &[[f64; 3]; 3]| contact_residual(gap_scale, e, j);
    let (y0, e0) = match tr.correct([1.0, 1.0, 1.0], &gap_zero) {
        Ok(v) => v,
        Err(_) => contact_by_homotopy(problem, gl, scale)?,
    };
    Ok((tr, y0, e0))
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The raw tangent ∇f₁ × ∇f₂ (not normalised).
fn raw_tangent(j: &[[f64; 3]; 3]) -> [f64; 3] {
    cross(j[0], j[1])
}

/// Regula falsi with the Illinois modification on [a, b], `f` of opposite signs at the ends
/// (given as (point, value)): `eval(x)` gives f(x) and what goes with it; stops when
/// `stop(f(x), b − a)` holds or after `iterations`, returning what came with the last point.
fn illinois<T>(
    (mut a, mut fa): (f64, f64),
    (mut b, mut fb): (f64, f64),
    iterations: usize,
    mut eval: impl FnMut(f64) -> Result<(f64, T)>,
    stop: impl Fn(f64, f64) -> bool,
) -> Result<Option<T>> {
    let mut last = None;
    let mut side = 0i32;
    for _ in 0..iterations {
        let x = if fb != fa {
            (a * fb - b * fa) / (fb - fa)
        } else {
            0.5 * (a + b)
        };
        let x = if x > a && x < b { x } else { 0.5 * (a + b) };
        let (fx, with) = eval(x)?;
        last = Some(with);
        if stop(fx, b - a) {
            break;
        }
        if fx * fa > 0.0 {
            a = x;
            fa = fx;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            b = x;
            fb = fx;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
    }
    Ok(last)
}

/// For equal spheres: where the symmetric family meets the branch of asymmetric bridges.
///
/// On the symmetric curve (β₂ = β₁) the raw tangent ∇f₁ × ∇f₂ is λ·t_sym, t_sym the symmetric
/// direction (1, 1, dP/dβ); λ vanishes where the 2×3 Jacobian loses rank, i.e. where another
/// solution branch crosses, and changes sign there (at the fold in H it does not: the curve is
/// smooth, only perpendicular to ∇H). The traced points (contact → fold) carry λ; a change
/// is located by regula falsi along that traced step, and refused if the located bridge is not
/// symmetric to 1e-5 (the corrector slid onto the asymmetric branch).
fn symmetric_branch_point(
    tr: &Tracer<'_>,
    points: &[TracePoint],
) -> Result<Option<YoungLaplaceState>> {
    // Each sign change of λ along the trace in turn: one that cannot be refined (near 90° the
    // symmetric bridge passes through an exact cylinder, where the solver's variables are
    // degenerate and λ can flip without a branch crossing) is skipped.
    for pair in points.windows(2) {
        let (from, to) = (&pair[0], &pair[1]);
        let (l_prev, lambda) = (from.symmetry, to.symmetry);
        if !(lambda * l_prev < 0.0) {
            continue;
        }
        // Regula falsi (Illinois) on λ along the traced step, on the symmetric curve (β₂ = β₁
        // imposed, which stays regular at the crossing); λ has a simple zero there.
        let found = illinois(
            (0.0, l_prev),
            (from.step_to_next, lambda),
            60,
            |h| {
                let (ym, em) = symmetric_step_along(tr, from, h)?;
                Ok((symmetry_indicator(tr, &tr.jacobian(ym)?), (ym, em)))
            },
            // λ has come down to its finite-difference noise (about 1e-10 of its size at the
            // ends of the step), or the bracket to rounding.
            |lm, width| {
                lm.abs() <= 1e-9 * l_prev.abs().max(lambda.abs())
                    || width < 1e-12 * from.step_to_next
            },
        );
        let Ok(Some((yb, eb))) = found else {
            continue;
        };
        let x = tr.x(yb);
        // Subcritical (the asymmetric branch bends back to smaller gaps on both sides: no
        // stable bridge beyond) or supercritical (stability passes to the asymmetric bridges,
        // which go on to larger gaps; not treated as rupture).
        let Ok(sub) = subcritical(tr, yb, eb.gap) else {
            continue;
        };
        return Ok(sub.then(|| state(x, &eb)));
    }
    Ok(None)
}

/// Whether the asymmetric branch through the branch point `y` (gap `gap`) turns back to smaller
/// gaps on both sides: a step of 1e-3 along the null direction that is not symmetric, corrected
/// onto the curve.
fn subcritical(tr: &Tracer<'_>, y: [f64; 3], gap: f64) -> Result<bool> {
    let j = tr.jacobian(y)?;
    let a = cross(j[1], symmetric_direction(tr, &j));
    let n = dot(a, a).sqrt();
    if !(n > 0.0) {
        return Ok(false);
    }
    let a = [a[0] / n, a[1] / n, a[2] / n];
    let mut back = true;
    for h in [1e-3, -1e-3] {
        let (_, e) = patient_step_along(tr, y, a, h, &j)?;
        back &= e.gap < gap;
    }
    Ok(back)
}

/// λ of [`symmetric_branch_point`]: the raw tangent along the unit symmetric direction.
fn symmetry_indicator(tr: &Tracer<'_>, j: &[[f64; 3]; 3]) -> f64 {
    // Symmetric direction in scaled variables: dβ₁ = dβ₂ = 1, dP from the volume row.
    let t = symmetric_direction(tr, j);
    let n = dot(t, t).sqrt();
    dot(raw_tangent(j), t) / n
}

/// The tangent of the symmetric curve (β₂ = β₁, volume row of `j` satisfied) in scaled
/// variables: the gradient of the volume residual along (β, P), turned by 90°.
fn symmetric_direction(tr: &Tracer<'_>, j: &[[f64; 3]; 3]) -> [f64; 3] {
    let (s0, s1) = (tr.scale[0], tr.scale[1]);
    // g(β, P) = f₂(β/s₀, β/s₁, P): ∂g/∂β and ∂g/∂P.
    let g_beta = j[1][0] / s0 + j[1][1] / s1;
    let g_p = j[1][2];
    [-g_p / s0, -g_p / s1, g_beta]
}

/// Traces the family of `bridge` from contact to its fold (and, for equal spheres, finds the
/// symmetry-breaking branch point).
///
/// Unequal spheres (and sphere–plane) first trace with steps that may not reverse the raw
/// tangent (a reversal means the step jumped onto the nearby branch of the unfolded pitchfork
/// when R₂ ≈ R₁, which would report the far symmetric fold instead of the real one); where that
/// stalls (sharp turns at large θ and V), the plain trace is used.
fn trace(problem: &Problem, gl: &GaussLegendre) -> Result<Traced> {
    match trace_with(problem, gl, true) {
        Err(_) if !problem.symmetric() => trace_with(problem, gl, false),
        traced => traced,
    }
}

fn trace_with(problem: &Problem, gl: &GaussLegendre, no_jumps: bool) -> Result<Traced> {
    let (tr, y0, e0) = contact(problem, gl)?;
    let scale = tr.scale;
    let contact = state(tr.x(y0), &e0);
    let (mut y, mut e) = (y0, e0);
    let mut j = tr.jacobian(y)?;
    // The raw tangent ∇f₁ × ∇f₂ is continuous along the curve; `orient` turns it towards
    // larger gaps at contact, and every later tangent gets the same sign before it is compared.
    let t_raw = tangent(&j);
    let orient = if dot(t_raw, j[2]) < 0.0 { -1.0 } else { 1.0 };
    let mut t = t_raw.map(|c| orient * c);
    let mut points = vec![TracePoint {
        y: y0,
        gap: e0.gap,
        tangent: t,
        step_to_next: 0.0,
        symmetry: symmetry_indicator(&tr, &j),
        jacobian: j,
    }];
    // The continuation steps on 10-point quadrature (within ~1e-8 of the 20-point curve over
    // the scans); the contact, the fold, the branch point and every force at a gap are solved
    // with the 20-point rule from those points.
    let coarse = Tracer {
        problem,
        gl: GaussLegendre::order_10(),
        scale,
    };
    let mut ds = 0.02;
    let mut rejected = 0usize;
    let mut fold: Option<([f64; 3], Eval)> = None;
    for _ in 0..4000 {
        // Short steps (after failures) get the patient corrector, which may refresh its
        // Jacobian as often as it needs.
        let known = (ds > 1e-4).then_some(&j);
        let Ok((yn, en)) = step_along(&coarse, y, t, ds, known) else {
            ds *= 0.5;
            if ds < 1e-10 {
                break;
            }
            continue;
        };
        let jn = coarse.jacobian_from(yn, &en)?;
        let mut tn = tangent(&jn).map(|c| orient * c);
        if dot(tn, t) < 0.0 {
            if no_jumps && !problem.symmetric() {
                // For unequal spheres the family is one smooth curve; a reversed raw tangent
                // means the step jumped onto a nearby branch (R₂ ≈ R₁: the unfolded pitchfork
                // of equal spheres). Retry shorter; give up (to the plain trace) if that stalls.
                rejected += 1;
                if ds < 1e-4 || rejected > 60 {
                    return Err(ForceError::NotConverged {
                        what: "young-laplace continuation without branch jumps",
                        estimated_error: ds,
                    });
                }
                ds *= 0.25;
                continue;
            }
            tn = [-tn[0], -tn[1], -tn[2]];
        }
        // A corrector that moved far off the predictor, or a tangent that turned sharply, can
        // mean a jump to a distant part of the curve (even past the fold): retry shorter.
        let off = [
            yn[0] - y[0] - ds * t[0],
            yn[1] - y[1] - ds * t[1],
            yn[2] - y[2] - ds * t[2],
        ];
        if (dot(tn, t) < 0.8 || dot(off, off).sqrt() > 0.5 * ds) && ds > 1e-8 {
            ds *= 0.5;
            continue;
        }
        // Where two solution branches pass close to each other, a long step can land on the
        // other one with a similar tangent. The gap then usually does not follow the trapezoid
        // rule of its slopes at the two ends, and the curve between the two points does not
        // pass near their midpoint: for such steps the solution half way along must lie within
        // a sagitta (0.15 ds, a turn of about 60°) of the chord's midpoint.
        let trapezoid = 0.5 * ds * (dot(t, j[2]) + dot(tn, jn[2]));
        let rise = en.gap - e.gap;
        if ds > 1e-3 && (rise - trapezoid).abs() > 0.05 * rise.abs().max(trapezoid.abs()) {
            let mid = step_along(&coarse, y, t, 0.5 * ds, Some(&j))
                .ok()
                .map(|(ym, _)| {
                    let d = [
                        ym[0] - 0.5 * (y[0] + yn[0]),
                        ym[1] - 0.5 * (y[1] + yn[1]),
                        ym[2] - 0.5 * (y[2] + yn[2]),
                    ];
                    dot(d, d).sqrt()
                });
            if !mid.is_some_and(|dev| dev <= 0.15 * ds) {
                ds *= 0.5;
                continue;
            }
        }
        if dot(tn, jn[2]) <= 0.0 {
            // H has passed its maximum between y and yn: regula falsi (Illinois) on dH/ds along
            // the arclength step from y (same predictor–corrector as the trace); the point with
            // the largest H seen is the fold.
            let slope = |tm: [f64; 3], jm: &[[f64; 3]; 3]| {
                let sign = if dot(tm, t) < 0.0 { -1.0 } else { 1.0 };
                sign * dot(tm, jm[2])
            };
            // The bracket's ends are coarse states; the fold is the best fine one.
            let mut top: Option<FoldCandidate> = None;
            let (d_start, d_end) = (slope(t, &j), slope(tn, &jn));
            // Near the maximum H ≈ H* − κ(s − s*)²/2, so a slope |d| ≤ 1e-6 of the bracket's
            // leaves H within 1e-12 (H* − H_start) of H*.
            let small = 1e-6 * d_start.abs().max(d_end.abs());
            // A refinement that fails would leave the fold at a bracket end, short by up to
            // the step: a typed error instead.
            illinois(
                (0.0, d_start),
                (ds, d_end),
                40,
                |h| {
                    let (ym, em) = patient_step_along(&tr, y, t, h, &j)?;
                    let jm = tr.jacobian_from(ym, &em)?;
                    if top.as_ref().is_none_or(|best| em.gap > best.1.gap) {
                        top = Some((ym, em, h, jm));
                    }
                    Ok((slope(tangent(&jm), &jm), ()))
                },
                |d, width| d.abs() <= small || width < 1e-10 * ds,
            )
            .map_err(|_| ForceError::NotConverged {
                what: "young-laplace fold refinement",
                estimated_error: (en.gap - e.gap).abs(),
            })?;
            let top = top.ok_or(ForceError::NotConverged {
                what: "young-laplace fold refinement",
                estimated_error: (en.gap - e.gap).abs(),
            })?;
            let (best, h_best, j_best) = ((top.0, top.1), top.2, top.3);
            fold = Some(best);
            if let Some(last) = points.last_mut() {
                last.step_to_next = h_best;
            }
            points.push(TracePoint {
                y: best.0,
                gap: best.1.gap,
                tangent: t,
                step_to_next: 0.0,
                symmetry: symmetry_indicator(&tr, &j_best),
                jacobian: j_best,
            });
            break;
        }
        if let Some(last) = points.last_mut() {
            last.step_to_next = ds;
        }
        y = yn;
        e = en;
        t = tn;
        j = jn;
        points.push(TracePoint {
            y,
            gap: e.gap,
            tangent: t,
            step_to_next: 0.0,
            symmetry: symmetry_indicator(&coarse, &j),
            jacobian: j,
        });
        ds = (ds * 1.4).min(0.25);
    }
    // A branch point that cannot be located or classified leaves the fold as the rupture.
    let branch_point = if problem.symmetric() {
        symmetric_branch_point(&tr, &points).ok().flatten()
    } else {
        None
    };
    let stalled = ForceError::NotConverged {
        what: "young-laplace continuation to the rupture fold",
        estimated_error: ds,
    };
    let (fold, fold_located) = match (fold, branch_point) {
        (Some((yf, ef)), _) => (state(tr.x(yf), &ef), true),
        // Stalled beyond a located (subcritical) branch point: no stable bridge exists past
        // it, so the rupture is known; the fold is not.
        (None, Some(bp)) => {
            let far = points
                .iter()
                .max_by(|a, b| a.gap.total_cmp(&b.gap))
                .ok_or(stalled)?;
            if !(far.gap > bp.gap) {
                return Err(ForceError::NotConverged {
                    what: "young-laplace continuation to the rupture fold",
                    estimated_error: ds,
                });
            }
            (state(tr.x(far.y), &tr.eval(far.y)?), false)
        }
        (None, None) => return Err(stalled),
    };
    let family = Family {
        contact,
        fold,
        fold_located,
        branch_point,
        r1_m: problem.r1_m,
    };
    Ok((family, points, scale))
}

/// The solution at gap `target` on the traced step from `from` to `to` (away from the fold):
/// Newton on [f = 0, gap = target] from the linear interpolation between the two points, with
/// chord steps on `from`'s Jacobian. `None` if it does not converge or lands off the step.
fn gap_on_step(
    tr: &Tracer<'_>,
    from: &TracePoint,
    to: &TracePoint,
    target: f64,
) -> Option<YoungLaplaceState> {
    let frac = (target - from.gap) / (to.gap - from.gap);
    let chord = [
        to.y[0] - from.y[0],
        to.y[1] - from.y[1],
        to.y[2] - from.y[2],
    ];
    let start = [
        from.y[0] + frac * chord[0],
        from.y[1] + frac * chord[1],
        from.y[2] + frac * chord[2],
    ];
    let gap_scale = tr.scale[0] * tr.scale[0];
    let at_target = |_: [f64; 3], e: &Eval, j: &[[f64; 3]; 3]| {
        let (r, grad) = contact_residual(gap_scale, e, j);
        (r - target / gap_scale, grad)
    };
    let (y, e) = tr
        .correct_from(start, &at_target, Some(&from.jacobian))
        .ok()?;
    let position = dot(
        [y[0] - from.y[0], y[1] - from.y[1], y[2] - from.y[2]],
        chord,
    ) / dot(chord, chord);
    ((-1e-6..=1.0 + 1e-6).contains(&position) && (e.gap - target).abs() <= 1e-12 * target)
        .then(|| state(tr.x(y), &e))
}

/// A traced fixed-volume family, reusable for many gaps (profiles, accuracy maps).
pub struct TracedFamily {
    problem: Problem,
    family: Family,
    points: Vec<TracePoint>,
    scale: [f64; 3],
}

impl TracedFamily {
    /// Traces the family of `bridge` from contact to the rupture fold.
    pub fn new(bridge: &Bridge) -> Result<Self> {
        Self::from_problem(Problem::new(bridge)?)
    }

    /// Traces the family with the bridge's contact angle on the first solid of its geometry
    /// (`r1_m`, or the sphere of a sphere–plane pair) and `second` on the other one (`r2_m`, or
    /// the plane), each up to 150°. (A plane at 90° is the mirror plane of a bridge between
    /// equal spheres: the same contact force and half the fold, tested to 1e-8.)
    ///
    /// ```
    /// # use cohesion_forces::{Bridge, ContactAngle, Geometry};
    /// # use cohesion_forces::capillary::young_laplace::TracedFamily;
    /// let (a20, a40) = (ContactAngle::from_degrees(20.0)?, ContactAngle::from_degrees(40.0)?);
    /// // The angles follow their solids when the radii are given the other way round.
    /// let one = Bridge::new(Geometry::sphere_sphere(1.0, 2.0)?, 1e-3, a20, 1.0)?;
    /// let other = Bridge::new(Geometry::sphere_sphere(2.0, 1.0)?, 1e-3, a40, 1.0)?;
    /// let (f, g) = (
    ///     TracedFamily::with_second_angle(&one, a40)?,
    ///     TracedFamily::with_second_angle(&other, a20)?,
    /// );
    /// assert_eq!(f.force_n(1.0, 0.02)?, g.force_n(1.0, 0.02)?);
    /// // Between a20 on both and a40 on both.
    /// let both20 = TracedFamily::new(&one)?.force_n(1.0, 0.0)?;
    /// let mixed = f.force_n(1.0, 0.0)?;
    /// assert!(mixed < both20);
    /// # Ok::<(), cohesion_forces::ForceError>(())
    /// ```
    pub fn with_second_angle(bridge: &Bridge, second: ContactAngle) -> Result<Self> {
        Self::from_problem(Problem::with_angles(bridge, second)?)
    }

    fn from_problem(problem: Problem) -> Result<Self> {
        let (family, points, scale) = trace(&problem, GaussLegendre::order_20())?;
        Ok(Self {
            problem,
            family,
            points,
            scale,
        })
    }

    /// Whether the certificate of the seeded solver applies to this family's stable part:
    /// the symmetric curve's determinant is positive at contact (equal spheres whose stable
    /// bridges do not pass the exact cylinder; always true of the other geometries' use).
    pub(crate) fn contact_orientation_is_regular(&self) -> bool {
        let (_, _, s) = stability_signs(self.scale, &self.points[0].jacobian);
        s > 0.0
    }

    /// The contact solution and the fold.
    pub fn family(&self) -> &Family {
        &self.family
    }

    /// Rupture distance (m): the branch point if the family has one, else the fold.
    pub fn rupture_distance_m(&self) -> f64 {
        self.family.rupture_gap() * self.family.r1_m
    }

    /// The thick-neck (stable) solution at a gap (m), or `None` beyond rupture.
    pub fn at_gap(&self, separation_m: f64) -> Result<Option<YoungLaplaceState>> {
        let target = separation_m / self.family.r1_m;
        if target > self.family.rupture_gap() {
            return Ok(None);
        }
        if target == 0.0 {
            return Ok(Some(self.family.contact));
        }
        let tr = Tracer {
            problem: &self.problem,
            gl: GaussLegendre::order_20(),
            scale: self.scale,
        };
        // The traced step that brackets the target.
        let points = &self.points;
        let k = points
            .iter()
            .position(|p| p.gap >= target)
            .unwrap_or(points.len() - 1)
            .max(1)
            - 1;
        let from = points[k];
        let to = points[k + 1];
        if k + 2 < points.len()
            && let Some(found) = gap_on_step(&tr, &from, &to, target)
        {
            return Ok(Some(found));
        }
        // The step that ends at the fold (or a direct solve that failed): regula falsi
        // (Illinois) on the arclength from its start, robust up to the fold, where dH/ds → 0.
        let best = illinois(
            (0.0, from.gap - target),
            (from.step_to_next, to.gap - target),
            100,
            |h| {
                let (y, e) = along(&tr, &from, h)?;
                Ok((e.gap - target, (y, e)))
            },
            |g, width| g.abs() <= 1e-15 * target.max(1e-300) || width < 1e-15,
        )?;
        match best {
            Some((y, e)) => Ok(Some(state(tr.x(y), &e))),
            None => Ok(Some(state(tr.x(from.y), &tr.eval(from.y)?))),
        }
    }

    /// The force (N) at a gap for surface tension γ, 0 beyond rupture.
    pub fn force_n(&self, surface_tension_n_m: f64, separation_m: f64) -> Result<f64> {
        Ok(self.at_gap(separation_m)?.map_or(0.0, |s| {
            2.0 * PI * surface_tension_n_m * self.family.r1_m * s.first_integral
        }))
    }
}

/// The thick-neck (stable) solution at gap H, or `None` beyond rupture.
pub fn solve_at_gap(
    bridge: &Bridge,
    separation_m: f64,
) -> Result<(Family, Option<YoungLaplaceState>)> {
    let traced = TracedFamily::new(bridge)?;
    let s = traced.at_gap(separation_m)?;
    Ok((traced.family, s))
}

/// The largest fraction of the table's estimated rupture gap served without a trace. Measured
/// (random points over the table, 30 000 of them between 0.85 and 1.1 of the true rupture gap):
/// with 1.0 the seeded solver met 4 solutions at 0.997–0.999 of rupture that pass the
/// certificate but are not the traced bridge (a second fold just beyond the first, θ ≈ 30–37°,
/// V/R₁³ ≤ 3e-7); with 0.98, none; 0.95 keeps a margin. Beyond it the rupture is located first.
const SEEDED_MAX_FRACTION: f64 = 0.95;

/// The seeded outcome (R₁ and the outcome) at gap `h` (m), `None` where the seeded solver
/// declines.
fn seeded_point(bridge: &Bridge, h: f64) -> Result<Option<(f64, SeededPoint)>> {
    let problem = Problem::new(bridge)?;
    Ok(
        fast_point(bridge, &problem, h / problem.r1_m, SEEDED_MAX_FRACTION)
            .map(|s| (problem.r1_m, s)),
    )
}

/// Runs `f` on the traced family of `bridge`, reusing the last one traced on this thread.
fn with_family<T>(bridge: &Bridge, f: impl FnOnce(&TracedFamily) -> Result<T>) -> Result<T> {
    thread_local! {
        static LAST: LastBridge<TracedFamily> = const { LastBridge::new() };
    }
    let solved = LAST.with(|last| last.get_or_solve(bridge, TracedFamily::new))?;
    f(&solved)
}

impl CapillaryModel for YoungLaplace {
    fn name(&self) -> &'static str {
        "young-laplace"
    }

    /// The rupture distance: located from the seed table where it serves the bridge (the same
    /// fold or branch point that [`Self::force`] uses, so a force at this distance is that of
    /// the last stable bridge), else from the traced family.
    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64> {
        let problem = Problem::new(bridge)?;
        if let Some(r) =
            table_seed(&problem).and_then(|seed| kept_seeded_rupture(bridge, &problem, &seed))
        {
            return Ok(r.gap * problem.r1_m);
        }
        with_family(bridge, |t| Ok(t.rupture_distance_m()))
    }

    /// The force at one gap: solved at that gap from the seed table without a trace where the
    /// table covers the bridge ([`solve_seeded_at_gap`]; beyond 0.95 of the estimated rupture
    /// gap after locating the fold or branch point, the one [`Self::rupture_distance_m`]
    /// returns); elsewhere (or where a seeded solution fails its certificate) from the bridge's
    /// traced family, kept for the next call. The route depends
    /// only on (bridge, gap), never on earlier calls, so the same inputs give the same bits (the
    /// two routes agree to ~1e-11; a profile of many gaps is cheaper through
    /// [`TracedFamily::force_n`]).
    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce> {
        let h = check_separation(separation_m)?;
        let to_force = |r1_m: f64, s: YoungLaplaceState| {
            Ok(CapillaryForce {
                force_n: crate::error::check::finite_result(
                    "young-laplace",
                    2.0 * PI * bridge.surface_tension_n_m() * r1_m * s.first_integral,
                )?,
                half_filling_angle_rad: s.beta1_rad,
                ruptured: false,
            })
        };
        match seeded_point(bridge, h)? {
            Some((r1_m, SeededPoint::Stable(s))) => return to_force(r1_m, s),
            Some((_, SeededPoint::Ruptured { .. })) => return Ok(CapillaryForce::RUPTURED),
            None => {}
        }
        with_family(bridge, |t| match t.at_gap(h)? {
            None => Ok(CapillaryForce::RUPTURED),
            Some(s) => to_force(t.family().r1_m, s),
        })
    }
}

/// ∂(f₁, f₂, gap)/∂x from ∂(f₁, f₂, gap)/∂y, x = scale · y.
fn unscaled(scale: [f64; 3], jy: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    jy.map(|row| [row[0] / scale[0], row[1] / scale[1], row[2] / scale[2]])
}

/// (D, λ, S) in unscaled variables from a scaled Jacobian: D = (∇f₁ × ∇f₂)·∇H, λ = the raw
/// tangent along the symmetric direction, S = the symmetric direction along ∇H.
fn stability_signs(scale: [f64; 3], jy: &[[f64; 3]; 3]) -> (f64, f64, f64) {
    let j = unscaled(scale, jy);
    let raw = cross(j[0], j[1]);
    let d = dot(raw, j[2]);
    let (g_beta, g_p) = (j[1][0] + j[1][1], j[1][2]);
    let ts = [-g_p, -g_p, g_beta];
    (d, dot(raw, ts), dot(ts, j[2]))
}

/// The stable bridge at gap `target` (over R₁) by Newton's method from a seed, without a
/// trace: `None` unless it converges and the solution passes the local stability certificate.
///
/// The certificate: the fixed-gap Jacobian's determinant D = (∇f₁ × ∇f₂)·∇H changes sign
/// exactly where the family folds (or, for equal spheres, where the asymmetric branch
/// crosses), and is negative at contact for every family of the table (in the unscaled
/// variables). For equal spheres D < 0 also holds beyond both the branch point and the fold, so
/// the symmetric curve's own determinant S = (∂(g, H)/∂(β, P), g the volume residual with
/// β₂ = β₁) and λ (the raw tangent along the symmetric direction, which changes sign at the
/// branch point) must keep their contact signs too (S > 0, λ < 0: the families whose stable
/// part does not pass the exact-cylinder bridge, the only ones the table seeds).
fn solve_seeded(problem: &Problem, target: f64, seed: [f64; 3]) -> Option<YoungLaplaceState> {
    let (found, (d, lambda, s)) = newton_at_gap(problem, target, seed)?;
    let stable = d < 0.0 && (!problem.symmetric() || (s > 0.0 && lambda < 0.0));
    stable.then_some(found)
}

/// The 20-point tracer scaled so that `seed` is y = (1, 1, 1) (signed pressure scale, as at
/// contact).
fn seeded_tracer<'a>(problem: &'a Problem, seed: [f64; 3]) -> Tracer<'a> {
    let p_scale = if seed[2].abs() > 1e-6 { seed[2] } else { 1e-6 };
    Tracer {
        problem,
        gl: GaussLegendre::order_20(),
        scale: [seed[0].max(1e-12), seed[1].max(1e-12), p_scale],
    }
}

/// Newton's method at gap `target` from `seed` (no certificate): the converged state and its
/// (D, λ, S) of [`stability_signs`].
fn newton_at_gap(
    problem: &Problem,
    target: f64,
    seed: [f64; 3],
) -> Option<(YoungLaplaceState, (f64, f64, f64))> {
    let tr = seeded_tracer(problem, seed);
    let scale = tr.scale;
    let gap_scale = scale[0] * scale[0];
    let at_target = |_: [f64; 3], e: &Eval, j: &[[f64; 3]; 3]| {
        let (r, grad) = contact_residual(gap_scale, e, j);
        (r - target / gap_scale, grad)
    };
    let (y, e) = tr.correct([1.0, 1.0, 1.0], &at_target).ok()?;
    if !((e.gap - target).abs() <= 1e-12 * target.max(gap_scale)
        && e.volres.abs() <= 1e-10
        && e.c.is_finite())
    {
        return None;
    }
    let j = tr.jacobian_from(y, &e).ok()?;
    Some((state(tr.x(y), &e), stability_signs(scale, &j)))
}

/// The bridge at a gap (m) solved without a trace, from the committed seed table
/// ([`young_laplace_seeds`](super::young_laplace_seeds)): the stable bridge, or "ruptured" with
/// the located rupture gap. `Ok(None)` where the table does not serve the point (different
/// angles on the two solids, R₁/R₂ in (0.9, 1) above 25°, V/R₁³ outside 1e-9 … 1,
/// a node whose family did not trace, equal spheres whose stable bridges pass the exact
/// cylinder, a gap beyond `max_fraction` of the estimated rupture gap where the table's nodes
/// disagree on whether it is a fold or a branch point) or where a solution does not pass its
/// certificate; the caller then traces
/// ([`TracedFamily`]). [`YoungLaplace`] does this at every point, with `max_fraction` = 0.95.
///
/// # Formula
/// Newton's method on [f₁ = C₂ − C₁, f₂ = volume residual, H(β₁, t₂, P) = target] from the
/// table's seed; the solution is kept if it converged (gap to 1e-12, volume to 1e-10) and the
/// fixed-gap determinant D = (∇f₁ × ∇f₂)·∇H has its contact sign (for equal spheres also the
/// symmetric curve's determinant and the symmetry indicator λ), i.e. no fold or branch point
/// lies between it and contact (the stable, thick-neck bridge). Beyond `max_fraction` of the
/// estimated rupture gap the rupture is located first: a fold by Newton on
/// [f₁, f₂, D/(|∇f₁ × ∇f₂||∇H|)] (kept if it is a maximum of the gap along the curve within 10 %
/// of the estimate), the branch point of equal spheres by Newton on the symmetric curve for
/// [volume, λ/|∇f₂|] (kept if subcritical and the bridge at 0.99 of its gap is certified
/// stable); a gap beyond it is ruptured, one below it is solved as above.
///
/// # References
/// Physics.md §2.7; measured against the traced families (tests/young_laplace.rs).
///
/// ```
/// # use cohesion_forces::{Bridge, ContactAngle, Geometry};
/// # use cohesion_forces::capillary::young_laplace::{SeededPoint, TracedFamily, solve_seeded_at_gap};
/// let b = Bridge::new(Geometry::sphere_sphere(1.0, 3.0)?, 1e-3, ContactAngle::from_degrees(25.0)?, 1.0)?;
/// let traced = TracedFamily::new(&b)?;
/// let h = 0.5 * traced.rupture_distance_m();
/// let Some(SeededPoint::Stable(seeded)) = solve_seeded_at_gap(&b, h, 0.95)? else { panic!() };
/// let exact = traced.at_gap(h)?.expect("below rupture");
/// assert!((seeded.first_integral / exact.first_integral - 1.0).abs() < 1e-10);
/// // Beyond 0.95 of the estimated rupture gap the fold is located first.
/// let beyond = 1.001 * traced.rupture_distance_m();
/// let Some(SeededPoint::Ruptured { rupture_gap }) = solve_seeded_at_gap(&b, beyond, 0.95)? else {
///     panic!()
/// };
/// assert!((rupture_gap / traced.family().rupture_gap() - 1.0).abs() < 1e-9);
/// # Ok::<(), cohesion_forces::ForceError>(())
/// ```
pub fn solve_seeded_at_gap(
    bridge: &Bridge,
    separation_m: f64,
    max_fraction: f64,
) -> Result<Option<SeededPoint>> {
    let h = check_separation(separation_m)?;
    let problem = Problem::new(bridge)?;
    Ok(fast_point(bridge, &problem, h / problem.r1_m, max_fraction))
}

/// What the seeded solver says about a point it serves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SeededPoint {
    /// The stable bridge at the gap.
    Stable(YoungLaplaceState),
    /// The gap is beyond the located fold: no stable bridge (the force is 0).
    Ruptured {
        /// The fold (rupture) gap over R₁.
        rupture_gap: f64,
    },
}

/// The seeded outcome at `target` (gap over R₁): the table's seed, Newton, the certificate;
/// beyond `max_fraction` of the estimated rupture gap, for families that rupture at their
/// fold, the fold is located first ([`locate_fold`]) and decides.
fn fast_point(
    bridge: &Bridge,
    problem: &Problem,
    target: f64,
    max_fraction: f64,
) -> Option<SeededPoint> {
    let seed = table_seed(problem)?;
    let fraction = target / seed.rupture_gap;
    if fraction <= max_fraction {
        return solve_seeded(problem, target, seed.state_at(fraction)).map(SeededPoint::Stable);
    }
    let rupture = kept_seeded_rupture(bridge, problem, &seed)?;
    // The located rupture is exact to ~1e-12 (folds) or ~1e-10 (branch points); a gap given as
    // rupture_gap × R₁ and divided by R₁ again is within a few ulps of it.
    if target > rupture.gap * (1.0 + 1e-14) {
        return Some(SeededPoint::Ruptured {
            rupture_gap: rupture.gap,
        });
    }
    if target >= rupture.gap {
        return Some(SeededPoint::Stable(rupture));
    }
    // The table's states near rupture, shifted so that they end at the located rupture state
    // (the seed is then exact as the gap approaches it).
    let (near, end) = (seed.state_at(target / rupture.gap), seed.state_at(1.0));
    let located = [rupture.beta1_rad, rupture.second, rupture.pressure];
    let start = [0, 1, 2].map(|k| near[k] + located[k] - end[k]);
    solve_seeded(problem, target, start).map(SeededPoint::Stable)
}

/// The committed table's seed for `problem`: `None` where the seeded solver does not apply
/// (different angles on the two solids, outside the table, equal spheres whose stable bridges
/// pass the exact cylinder).
fn table_seed(problem: &Problem) -> Option<super::young_laplace_seeds::Seed> {
    if problem.theta != problem.theta2 {
        return None;
    }
    let table = super::young_laplace_seeds::SeedTable::committed()?;
    let w = if problem.plane() {
        0.0
    } else {
        1.0 / problem.rho
    };
    let seed = table.seed(w, problem.volume, problem.theta.degrees())?;
    (!problem.symmetric() || seed.regular).then_some(seed)
}

/// [`seeded_rupture`], kept for the last bridge on this thread (a pair approaching rupture asks
/// for its force at one gap after another; the location is a function of the bridge alone, so
/// keeping it changes no bit).
fn kept_seeded_rupture(
    bridge: &Bridge,
    problem: &Problem,
    seed: &super::young_laplace_seeds::Seed,
) -> Option<YoungLaplaceState> {
    thread_local! {
        static LAST: LastBridge<Option<YoungLaplaceState>> = const { LastBridge::new() };
    }
    LAST.with(|last| {
        last.get_or_solve(bridge, |_| Ok(seeded_rupture(problem, seed)))
            .ok()
            .and_then(|kept| *kept)
    })
}

/// The rupture state located from the seed: the fold for families that rupture at their fold,
/// the branch point for equal spheres that rupture there; `None` otherwise or if the location
/// fails its checks.
fn seeded_rupture(
    problem: &Problem,
    seed: &super::young_laplace_seeds::Seed,
) -> Option<YoungLaplaceState> {
    if seed.ruptures_at_fold {
        locate_fold(problem, seed.state_at(1.0), seed.rupture_gap)
    } else if problem.symmetric() && seed.ruptures_at_branch_point {
        locate_branch_point(problem, seed.state_at(1.0), seed.rupture_gap)
    } else {
        None
    }
}

/// The symmetry-breaking branch point of equal spheres nearest to `seed`: Newton's method in
/// (β, P) on the symmetric curve (β₂ = β₁) for [volume residual, λ̂] (λ̂ the symmetry
/// indicator λ over |∇f₁||∇f₂|, from central differences), with Broyden updates after a first
/// finite-difference Jacobian. `None` unless it converges within 10 % of `estimate`, is
/// subcritical (the asymmetric branch bends back to smaller gaps: no stable bridge beyond, as
/// in the trace) and the bridge at 0.99 of its gap passes the certificate of
/// [`solve_seeded`] (the stable region ends there).
fn locate_branch_point(
    problem: &Problem,
    seed: [f64; 3],
    estimate: f64,
) -> Option<YoungLaplaceState> {
    let tr = seeded_tracer(problem, seed);
    let (s0, s1) = (tr.scale[0], tr.scale[1]);
    let at = |beta: f64, q: f64| [beta / s0, beta / s1, q];
    // G(β, q) = (f₂, λ̂); f₁ vanishes by symmetry. On the symmetric curve ∇f₁ is
    // antisymmetric and ∇f₂ symmetric, so |λ| = |∇f₁||∇f₂| and λ vanishes with ∇f₁: λ̂ = λ/|∇f₂|.
    let g = |beta: f64, q: f64| -> Option<([f64; 2], Eval)> {
        let y = at(beta, q);
        let e = tr.eval(y).ok()?;
        let j = tr.jacobian(y).ok()?;
        let n = dot(j[1], j[1]).sqrt();
        (n > 0.0).then(|| ([e.f[1], symmetry_indicator(&tr, &j) / n], e))
    };
    let (mut beta, mut q) = (0.5 * (seed[0] + seed[1]), 1.0);
    let (mut gv, mut e) = g(beta, q)?;
    let (hb, hq) = (1e-6 * beta, 1e-6);
    let (gb, _) = g(beta + hb, q)?;
    let (gq, _) = g(beta, q + hq)?;
    let mut a = [
        [(gb[0] - gv[0]) / hb, (gq[0] - gv[0]) / hq],
        [(gb[1] - gv[1]) / hb, (gq[1] - gv[1]) / hq],
    ];
    let mut converged = false;
    for _ in 0..20 {
        let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        if !(det.abs() > 0.0 && det.is_finite()) {
            return None;
        }
        let db = (gv[0] * a[1][1] - gv[1] * a[0][1]) / det;
        let dq = (a[0][0] * gv[1] - a[1][0] * gv[0]) / det;
        // Converged when the volume holds and the Newton step is at rounding (λ̂ has no
        // natural scale; its noise from central differences moves the point by ~1e-11).
        if gv[0].abs() < 1e-13 && db.abs() < 1e-11 * beta && dq.abs() < 1e-11 {
            converged = true;
            break;
        }
        let (bn, qn) = (beta - db, q - dq);
        let (gn, en) = g(bn, qn)?;
        // Broyden's update after the step (−db, −dq).
        let ss = db * db + dq * dq;
        for r in 0..2 {
            let c = (gn[r] - gv[r] + a[r][0] * db + a[r][1] * dq) / ss;
            a[r][0] -= c * db;
            a[r][1] -= c * dq;
        }
        (beta, q, gv, e) = (bn, qn, gn, en);
    }
    if !converged || !((e.gap / estimate - 1.0).abs() < 0.1) || e.volres.abs() > 1e-10 {
        return None;
    }
    let y = at(beta, q);
    if !subcritical(&tr, y, e.gap).ok()? {
        return None;
    }
    let found = state(tr.x(y), &e);
    solve_seeded(problem, 0.99 * e.gap, tr.x(y))?;
    Some(found)
}

/// The fold of the fixed-volume family nearest to `seed`, by Newton's method on the extended
/// system [f₁, f₂, D̂] (D̂ the fixed-gap determinant over |∇f₁ × ∇f₂||∇H|: the cosine between
/// the curve's tangent and ∇H), with Broyden updates after a first finite-difference Jacobian.
/// `None` unless it converges to a maximum of the gap along the curve (D goes from − to + in
/// the direction of travel) within 10 % of `estimate`.
fn locate_fold(problem: &Problem, seed: [f64; 3], estimate: f64) -> Option<YoungLaplaceState> {
    let tr = seeded_tracer(problem, seed);
    let scale = tr.scale;
    // G(y) = (f₁, f₂, D̂), with the evaluation and Jacobian at y.
    let g = |y: [f64; 3]| -> Option<([f64; 3], Eval, [[f64; 3]; 3])> {
        let e = tr.eval(y).ok()?;
        let j = tr.jacobian_from(y, &e).ok()?;
        let raw = raw_tangent(&j);
        let norm = dot(raw, raw).sqrt() * dot(j[2], j[2]).sqrt();
        (norm > 0.0).then(|| ([e.f[0], e.f[1], dot(raw, j[2]) / norm], e, j))
    };
    let mut y = [1.0; 3];
    let (mut gy, mut e, mut j) = g(y)?;
    // The Jacobian of G by forward differences.
    let mut jg = [[0.0; 3]; 3];
    for k in 0..3 {
        let h = 1e-5 * y[k].abs().max(1e-3);
        let mut yp = y;
        yp[k] += h;
        let (gp, _, _) = g(yp)?;
        for r in 0..3 {
            jg[r][k] = (gp[r] - gy[r]) / h;
        }
    }
    let mut converged = false;
    for _ in 0..20 {
        let norm = gy[0].abs() + gy[1].abs();
        // |D̂| = 1e-7 leaves the gap within ~1e-14 of the fold's (it is quadratic there), and is
        // above D̂'s rounding noise from the finite-difference Jacobian (up to ~1e-8).
        if norm < 1e-13 && gy[2].abs() < 1e-7 {
            converged = true;
            break;
        }
        let step = solve3(jg, gy)?;
        let yn = [y[0] - step[0], y[1] - step[1], y[2] - step[2]];
        let (gn, en, jn) = g(yn)?;
        let change = [gn[0] - gy[0], gn[1] - gy[1], gn[2] - gy[2]];
        broyden_update(&mut jg, [-step[0], -step[1], -step[2]], change);
        (y, gy, e, j) = (yn, gn, en, jn);
    }
    if !converged || !((e.gap / estimate - 1.0).abs() < 0.1) || e.volres.abs() > 1e-10 {
        return None;
    }
    // A maximum of the gap: D (unscaled) from − (the stable side) to + along the direction of
    // travel, which is −(∇f₁ × ∇f₂) in the unscaled variables (D < 0 at every contact).
    let raw_x = raw_tangent(&unscaled(scale, &j));
    let travel = [0, 1, 2].map(|k| -raw_x[k] / scale[k]);
    let n = dot(travel, travel).sqrt();
    let d_at = |sign: f64| -> Option<f64> {
        let yt = [0, 1, 2].map(|k| y[k] + sign * 1e-4 * travel[k] / n);
        let et = tr.eval(yt).ok()?;
        let jt = tr.jacobian_from(yt, &et).ok()?;
        Some(stability_signs(scale, &jt).0)
    };
    (d_at(-1.0)? < 0.0 && d_at(1.0)? > 0.0).then(|| state(tr.x(y), &e))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn traced(r2: f64, volume: f64, deg: f64) -> (Problem, TracedFamily) {
        let b = Bridge::new(
            Geometry::sphere_sphere(1.0, r2).unwrap(),
            volume,
            ContactAngle::from_degrees(deg).unwrap(),
            1.0,
        )
        .unwrap();
        (Problem::new(&b).unwrap(), TracedFamily::new(&b).unwrap())
    }

    fn unknowns(s: &YoungLaplaceState) -> [f64; 3] {
        [s.beta1_rad, s.second, s.pressure]
    }

    /// The certificate tells the traced (stable) bridge from the other solutions at the same
    /// gap that Newton's method converges to: the thin-neck bridge beyond the fold, and the
    /// symmetric bridge between the branch point and the fold.
    #[test]
    fn the_certificate_refuses_the_thin_neck_and_the_symmetric_bridge_beyond_the_branch_point() {
        // Unequal spheres: the thin-neck bridge at 0.95 of the fold, seeded by reflecting the
        // thick-neck one through the fold.
        let (problem, family) = traced(2.0, 1e-3, 20.0);
        let fold = family.family().fold;
        let gap = 0.95 * fold.gap;
        let thick = family.at_gap(gap).unwrap().unwrap();
        let mirror = [0, 1, 2].map(|k| 2.0 * unknowns(&fold)[k] - unknowns(&thick)[k]);
        let (thin, (d_thin, _, _)) = newton_at_gap(&problem, gap, mirror).unwrap();
        assert!(
            thin.first_integral < 0.99 * thick.first_integral,
            "{thin:?}"
        );
        assert!(d_thin > 0.0);
        assert!(solve_seeded(&problem, gap, mirror).is_none());
        let kept = solve_seeded(&problem, gap, unknowns(&thick)).unwrap();
        assert!((kept.first_integral / thick.first_integral - 1.0).abs() < 1e-10);

        // Equal spheres at 60°: the symmetric bridge half way between branch point and fold.
        let (problem, family) = traced(1.0, 1e-3, 60.0);
        let (bp, fold) = (family.family().branch_point.unwrap(), family.family().fold);
        let gap = 0.5 * (bp.gap + fold.gap);
        let (beyond, (d, _, _)) = newton_at_gap(&problem, gap, unknowns(&bp)).unwrap();
        assert!(
            (beyond.second / beyond.beta1_rad - 1.0).abs() < 1e-6,
            "{beyond:?}"
        );
        assert!(d > 0.0);
        assert!(solve_seeded(&problem, gap, unknowns(&bp)).is_none());
        // Seeded from the fold, Newton finds the thin-neck symmetric bridge beyond it: D has
        // the stable sign again (two unstable modes), the symmetric tests refuse it.
        let (thin, (d_thin, lambda, s)) = newton_at_gap(&problem, gap, unknowns(&fold)).unwrap();
        assert!(
            thin.first_integral < 0.95 * beyond.first_integral,
            "{thin:?}"
        );
        assert!(d_thin < 0.0 && !(s > 0.0 && lambda < 0.0));
        assert!(solve_seeded(&problem, gap, unknowns(&fold)).is_none());
        let below = family.at_gap(0.9 * bp.gap).unwrap().unwrap();
        let kept = solve_seeded(&problem, 0.9 * bp.gap, unknowns(&bp)).unwrap();
        assert!((kept.first_integral / below.first_integral - 1.0).abs() < 1e-10);
    }

    /// The extended system finds the traced fold from a seed 1 % off, and refuses a fold far
    /// from the estimate: from 3 % off, the family R₂/R₁ = 10, V/R³ = 1e-6, 45° has Newton
    /// converge to another fold of the curve (at 0.67 of the rupture gap).
    #[test]
    fn the_fold_is_located_from_a_nearby_seed() {
        for (r2, v, deg) in [(2.0, 1e-3, 20.0), (10.0, 1e-6, 45.0), (1.0, 1e-4, 10.0)] {
            let (problem, family) = traced(r2, v, deg);
            let fold = family.family().fold;
            let seed = unknowns(&fold).map(|x| 1.01 * x);
            let found = locate_fold(&problem, seed, fold.gap).unwrap();
            assert!(
                (found.gap / fold.gap - 1.0).abs() < 1e-10,
                "{found:?} vs {fold:?}"
            );
            assert!((found.first_integral / fold.first_integral - 1.0).abs() < 1e-5);
            assert!(locate_fold(&problem, seed, 1.5 * fold.gap).is_none());
        }
        let (problem, family) = traced(10.0, 1e-6, 45.0);
        let fold = family.family().fold;
        assert!(locate_fold(&problem, unknowns(&fold).map(|x| 1.03 * x), fold.gap).is_none());
    }

    /// The symmetric extended system finds the traced branch point (to the noise of λ) from a
    /// seed 1 % off, for equal spheres from 35° to 80°.
    #[test]
    fn the_branch_point_is_located_from_a_nearby_seed() {
        for (v, deg) in [
            (1e-6, 35.0),
            (1e-4, 50.0),
            (1e-3, 60.0),
            (1e-2, 60.0),
            (1e-4, 80.0),
        ] {
            let (problem, family) = traced(1.0, v, deg);
            let bp = family.family().branch_point.unwrap();
            let seed = unknowns(&bp).map(|x| 1.01 * x);
            let found = locate_branch_point(&problem, seed, bp.gap).unwrap();
            assert!(
                (found.gap / bp.gap - 1.0).abs() < 1e-9,
                "{found:?} vs {bp:?}"
            );
            assert!((found.beta1_rad / found.second - 1.0).abs() < 1e-14);
            assert!(locate_branch_point(&problem, seed, 1.5 * bp.gap).is_none());
        }
    }
}
