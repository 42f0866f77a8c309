//! The seeded solver of an independent point: a seed from the committed table, Newton at the gap, the stability certificate, and the fold or branch point located near rupture.

use super::*;
use crate::numeric::newton::broyden;
use nalgebra::{Vector2, Vector3};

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
pub(crate) const SEEDED_MAX_FRACTION: f64 = 0.95;

/// The seeded outcome (R₁ and the outcome) at gap `h` (m), `None` where the seeded solver
/// declines.
pub(crate) fn seeded_point(bridge: &Bridge, h: f64) -> Result<Option<(f64, SeededPoint)>> {
    let problem = Problem::new(bridge)?;
    Ok(
        fast_point(bridge, &problem, h / problem.r1_m, SEEDED_MAX_FRACTION)
            .map(|s| (problem.r1_m, s)),
    )
}

/// Runs `f` on the traced family of `bridge`, reusing the last one traced on this thread.
pub(crate) fn with_family<T>(
    bridge: &Bridge,
    f: impl FnOnce(&TracedFamily) -> Result<T>,
) -> Result<T> {
    thread_local! {
        static LAST: LastBridge<TracedFamily> = const { LastBridge::new() };
    }
    let solved = LAST.with(|last| last.get_or_solve(bridge, TracedFamily::new))?;
    f(&solved)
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
pub(crate) fn solve_seeded(
    problem: &Problem,
    target: f64,
    seed: [f64; 3],
) -> Option<YoungLaplaceState> {
    let (found, (d, lambda, s)) = newton_at_gap(problem, target, seed)?;
    let stable = d < 0.0 && (!problem.symmetric() || (s > 0.0 && lambda < 0.0));
    stable.then_some(found)
}

/// The 20-point tracer scaled so that `seed` is y = (1, 1, 1) (signed pressure scale, as at
/// contact).
pub(crate) fn seeded_tracer<'a>(problem: &'a Problem, seed: [f64; 3]) -> Tracer<'a> {
    let p_scale = if seed[2].abs() > 1e-6 { seed[2] } else { 1e-6 };
    Tracer {
        problem,
        gl: GaussLegendre::order_20(),
        scale: [seed[0].max(1e-12), seed[1].max(1e-12), p_scale],
    }
}

/// Newton's method at gap `target` from `seed` (no certificate): the converged state and its
/// (D, λ, S) of [`stability_signs`].
pub(crate) fn newton_at_gap(
    problem: &Problem,
    target: f64,
    seed: [f64; 3],
) -> Option<(YoungLaplaceState, (f64, f64, f64))> {
    let tr = seeded_tracer(problem, seed);
    let scale = tr.scale;
    let gap_scale = scale[0] * scale[0];
    let at_target = Extra::Gap { gap_scale, target };
    let (y, e) = tr.correct([1.0, 1.0, 1.0], at_target).ok()?;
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
pub(crate) fn fast_point(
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
pub(crate) fn table_seed(problem: &Problem) -> Option<crate::capillary::young_laplace_seeds::Seed> {
    if problem.theta != problem.theta2 {
        return None;
    }
    let table = crate::capillary::young_laplace_seeds::SeedTable::committed()?;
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
pub(crate) fn kept_seeded_rupture(
    bridge: &Bridge,
    problem: &Problem,
    seed: &crate::capillary::young_laplace_seeds::Seed,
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
pub(crate) fn seeded_rupture(
    problem: &Problem,
    seed: &crate::capillary::young_laplace_seeds::Seed,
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
pub(crate) fn locate_branch_point(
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
    let (beta, q) = (0.5 * (seed[0] + seed[1]), 1.0);
    let (gv, e) = g(beta, q)?;
    let (hb, hq) = (1e-6 * beta, 1e-6);
    let (gb, _) = g(beta + hb, q)?;
    let (gq, _) = g(beta, q + hq)?;
    let a = [
        [(gb[0] - gv[0]) / hb, (gq[0] - gv[0]) / hq],
        [(gb[1] - gv[1]) / hb, (gq[1] - gv[1]) / hq],
    ];
    let start = (Vector2::new(beta, q), Vector2::from(gv), e);
    // Converged when the volume holds and the Newton step is at rounding (λ̂ has no natural
    // scale; its noise from central differences moves the point by ~1e-11).
    let at_rounding = |g: &Vector2<f64>, x: &Vector2<f64>, step: Option<&Vector2<f64>>| {
        step.is_some_and(|d| g[0].abs() < 1e-13 && d[0].abs() < 1e-11 * x[0] && d[1].abs() < 1e-11)
    };
    let residual = |x: &Vector2<f64>| g(x[0], x[1]).map(|(v, e)| (Vector2::from(v), e));
    let (x, e) = broyden(residual, start, a, 20, at_rounding).ok()?;
    let (beta, q) = (x[0], x[1]);
    if !((e.gap / estimate - 1.0).abs() < 0.1) || e.volres.abs() > 1e-10 {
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
/// the direction of travel) within 10 % of `estimate`, and the gap on the curve itself says it
/// is one ([`fold_on_curve`]: D̂ from forward differences carries noise of ~1e-7, its own
/// tolerance, and where the gap is flat along the family a point far from the fold passed both
/// tests by that noise; `tests/young_laplace_batch_rows.rs`).
pub(crate) fn locate_fold(
    problem: &Problem,
    seed: [f64; 3],
    estimate: f64,
) -> Option<YoungLaplaceState> {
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
    let y = [1.0; 3];
    let (gy, e, j) = g(y)?;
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
    // |D̂| = 1e-7 leaves the gap within ~1e-14 of the fold's (it is quadratic there), and is
    // above D̂'s rounding noise from the finite-difference Jacobian (up to ~1e-8).
    let at_fold = |g: &Vector3<f64>, _: &Vector3<f64>, _: Option<&Vector3<f64>>| {
        g[0].abs() + g[1].abs() < 1e-13 && g[2].abs() < 1e-7
    };
    let residual = |x: &Vector3<f64>| g((*x).into()).map(|(v, e, j)| (Vector3::from(v), (e, j)));
    let start = (Vector3::from(y), Vector3::from(gy), (e, j));
    let (x, (e, j)) = broyden(residual, start, jg, 20, at_fold).ok()?;
    let y: [f64; 3] = x.into();
    if !((e.gap / estimate - 1.0).abs() < 0.1) || e.volres.abs() > 1e-10 {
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
    (d_at(-1.0)? < 0.0 && d_at(1.0)? > 0.0).then_some(())?;
    fold_on_curve(&tr, y, e.gap, &j)?;
    Some(state(tr.x(y), &e))
}

/// Step along the unit tangent (scaled variables) to the two probes of [`fold_on_curve`].
const FOLD_PROBE: f64 = 1e-3;

/// Whether `y` (gap `gap`) is the fold as the gap itself says, on the curve: the gaps at the two
/// points a [`FOLD_PROBE`] along the tangent on either side, corrected back onto the curve, lie
/// below it, and the parabola through the three has its vertex between them and within 1e-10 of
/// `gap` (the vertex lies (g₊ − g₋)²/(8(2g − g₊ − g₋)) above the middle point).
///
/// Measured on the 10⁵ rows of `tools/random_capillary_batch.py 100000 1` (82 588 folds located):
/// the vertex is within 2.5e-13 of the located gap at the median and 7e-11 at the 99.9th
/// percentile; 22 folds are refused (the trace answers), of which one was 1.4e-5 off and one
/// 6e-9, the others within 1.3e-10.
fn fold_on_curve(tr: &Tracer<'_>, y: [f64; 3], gap: f64, j: &[[f64; 3]; 3]) -> Option<()> {
    // The tangent and the corrector's first model from the located point's own Jacobian `j`
    // (the rows ∂(f₁, f₂, gap)/∂y there): a probe costs a few evaluations, not a fresh Jacobian
    // each (with fresh ones the check cost 12 % of that batch's time; with these, nothing
    // measurable, and the same answers bit for bit).
    let t = tangent(j).ok()?;
    let side = |sign: f64| -> Option<f64> {
        let p = [0, 1, 2].map(|k| y[k] + sign * FOLD_PROBE * t[k]);
        let arc = Extra::Arc {
            tangent: t,
            predictor: p,
        };
        let (_, e) = tr.correct_from(p, arc, Some(j)).ok()?;
        Some(e.gap)
    };
    let (up, down) = (side(1.0)?, side(-1.0)?);
    let drop = 2.0 * gap - up - down;
    let rise = (up - down).abs();
    let correction = rise * rise / (8.0 * drop);
    (drop > 0.0 && rise < 2.0 * drop && correction <= 1e-10 * gap).then_some(())
}
