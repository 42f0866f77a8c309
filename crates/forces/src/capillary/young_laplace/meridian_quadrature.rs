//! Meridian quadrature: the first integral of the Young–Laplace equation on each solid, unduloid and nodoid pieces and spherical caps, by Gauss–Legendre phase integration.

use super::*;

pub(crate) fn cap_volume(radius: f64, beta: f64) -> f64 {
    let h = 2.0 * radius * (0.5 * beta).sin().powi(2);
    PI * h * h * (3.0 * radius - h) / 3.0
}

pub(crate) fn cap_height(radius: f64, beta: f64) -> f64 {
    2.0 * radius * (0.5 * beta).sin().powi(2)
}

/// Real roots of P r²/2 − r + C = 0, ascending (stable forms).
pub(crate) fn roots(c: f64, p: f64) -> Vec<f64> {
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
pub(crate) fn cos_phi(c: f64, p: f64, r: f64) -> Result<f64> {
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
pub(crate) fn piece(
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
    if rs.len() == 2 && p != 0.0 {
        return piece_between_roots(c, p, (lo, hi), (rs[0], rs[1]), gl);
    }
    let (mut dz, mut vol) = (0.0, 0.0);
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

/// [`piece`] for P < 0 with the two real roots `roots` of Pr²/2 − r + C = 0: the sinh²
/// substitution about the root nearer to the interval `(lo, hi)`.
fn piece_between_roots(
    c: f64,
    p: f64,
    (lo, hi): (f64, f64),
    roots: (f64, f64),
    gl: &GaussLegendre,
) -> Result<(f64, f64)> {
    let (mut dz, mut vol) = (0.0, 0.0);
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
    let (e, o) = if dist(roots.0) <= dist(roots.1) {
        roots
    } else {
        (roots.1, roots.0)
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
    Ok((dz, PI * vol))
}

pub(crate) fn outside(reason: &str) -> ForceError {
    ForceError::OutsideDomain {
        model: "young-laplace",
        reason: reason.into(),
    }
}

/// A corrector whose residual (relative volume, first-integral mismatch over r₁) has stopped
/// falling below this has converged to the rounding of the quadrature (which reaches 1e-11
/// near 90°, where the meridian is nearly vertical at a contact line).
pub(crate) const STALLED: f64 = 1e-10;

/// The largest contact angle the fixed-volume solver takes (degrees): validated against the ODE
/// and the limits up to 140°, every family of a scan over V/R³ = 1e-6 … 0.1 converges for
/// 91–140° (one of 18 fails at 150°).
pub(crate) const MAX_CONTACT_ANGLE_DEG: f64 = 150.0;

/// A root of cosφ = 1 this close (relative) to a contact radius is an extremum at that contact
/// line (a meridian meeting a plane almost at 90°, or rounding in the roots).
pub(crate) const EXTREMUM_AT_CONTACT: f64 = 1e-9;

/// Height Δz, volume π∫r²dz and extremum radius of the meridian from (r₁, sinφ₁) to (r₂, sinφ₂).
pub(crate) fn meridian(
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
pub(crate) fn phase_integrand(p: f64, r: f64, sc: f64) -> Result<f64> {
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
pub(crate) fn unduloid_phase(p: f64, r: f64, s: f64) -> f64 {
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
pub(crate) fn unduloid_meridian(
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
pub(crate) fn nodoid_phase(p: f64, r: f64, s: f64) -> f64 {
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
pub(crate) fn nodoid_meridian(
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
