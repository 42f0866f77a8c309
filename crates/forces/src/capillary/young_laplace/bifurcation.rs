//! Bifurcation: the symmetry-breaking branch point of equal spheres and the stability signs of the certificate.

use super::*;

/// A located sign change of μ is a zero (a branch crossing) only if |μ| there is at most this
/// fraction of its size at the step's ends. A zero is located to 1e-9 of it where the
/// finite-difference noise of μ allows; a step whose ends lie close to the zero leaves |μ| at
/// its noise, measured 1.5e-5 of the ends (equal spheres, V/R³ = 10^−1.222, θ = 79.81°),
/// while a jump keeps |μ| at the size of its ends.
const JUMP_NOT_ZERO: f64 = 1e-3;
/// Sub-steps of a traced step whose corrector failed inside it ([`locate_in_substeps`]).
const SUBSTEPS: usize = 16;

/// For equal spheres: where the symmetric family meets the branch of asymmetric bridges.
///
/// On the symmetric curve (β₂ = β₁) the raw tangent ∇f₁ × ∇f₂ vanishes where the 2×3 Jacobian
/// loses rank, i.e. where another solution branch crosses, and reverses there against the
/// trace's own tangent (which the trace orients by continuity). The branch indicator
/// μ = (∇f₁ × ∇f₂)·t ([`branch_indicator`], t that tangent) therefore changes sign through zero
/// at a crossing and nowhere else (at the fold in H it does not: the curve is smooth, only
/// perpendicular to ∇H). The traced points (contact → fold) carry μ; a change is located by
/// regula falsi along that traced step, and refused if the located bridge is not symmetric to
/// 1e-5 (the corrector slid onto the asymmetric branch).
///
/// (The raw tangent used to be measured along the unit symmetric direction t_sym instead, λ =
/// (∇f₁ × ∇f₂)·t_sym/|t_sym|. Near 90° the symmetric bridge passes through an exact cylinder,
/// where the volume row of the Jacobian has a pole: t_sym passes through infinity and its unit
/// vector flips, so λ jumped in sign without a branch crossing. Measured at equal spheres,
/// V/R₁³ = 10^−1.2, θ = 79.5°: the jump and the true crossing fell within one traced step, the
/// two sign changes cancelled, the branch point was missed and the fold returned as the
/// rupture, 47 % beyond the true one.)
pub(crate) fn symmetric_branch_point(
    tr: &Tracer<'_>,
    points: &[TracePoint],
) -> Result<Option<YoungLaplaceState>> {
    // Each sign change of μ along the trace in turn. One whose zero cannot be located or
    // classified is remembered: if no later one is, the branch point exists but is unknown, and
    // the family is refused (taking the fold for the rupture would be silently wrong).
    let mut unresolved = None;
    let changes = |pair: &[TracePoint]| pair[0].symmetry * pair[1].symmetry < 0.0;
    for (k, pair) in points.windows(2).enumerate() {
        let (from, to) = (&pair[0], &pair[1]);
        let (l_prev, lambda) = (from.symmetry, to.symmetry);
        if !changes(pair) {
            continue;
        }
        // Along the step; where the corrector fails inside it (near the cylinder, where the
        // symmetric corrector's volume row has its pole: equal spheres at V/R³ = 10^−1.181,
        // θ = 79.45°, a step of 0.05), on the part of the step between solved sub-steps
        // where μ changes sign.
        let found = locate_crossing(tr, from, (0.0, l_prev), (from.step_to_next, lambda))
            .or_else(|_| locate_in_substeps(tr, from, (l_prev, lambda)));
        let (yb, eb, lb) = match found {
            Ok(Some(located)) => located,
            Ok(None) | Err(_) => {
                unresolved.get_or_insert(from.step_to_next);
                continue;
            }
        };
        // A jump, not a zero: the bracket closed on a point where μ keeps its size. With λ
        // (above) this happened at the cylinder: at equal spheres, V/R³ = 10^-2.5, θ =
        // 78.597°, λ = 2.94 at the located point against 3.05 and −2.77 at the step's ends,
        // and taking the jump for a (supercritical) branch point left the fold as the rupture,
        // 36 % beyond the true one. μ does not jump there; a jump of μ (where the trace passes
        // the cylinder's degenerate variables in tiny steps) is never taken for a crossing, and
        // leaves the branch point unknown unless a later crossing is located.
        if !(lb.abs() <= JUMP_NOT_ZERO * l_prev.abs().max(lambda.abs())) {
            unresolved.get_or_insert(from.step_to_next);
            continue;
        }
        let x = tr.x(yb);
        // Subcritical (the asymmetric branch bends back to smaller gaps on both sides: no
        // stable bridge beyond) or supercritical (stability passes to the asymmetric bridges,
        // which go on to larger gaps; not treated as rupture).
        let Ok(sub) = subcritical(tr, yb, eb.gap) else {
            unresolved.get_or_insert(from.step_to_next);
            continue;
        };
        // A supercritical crossing followed by more sign changes of μ: the trace passed a
        // region where the solver's variables are degenerate (the exact cylinder; equal spheres
        // at V/R³ = 10^−1.181, θ = 79.4537°, traced in steps of 1e-4 there with μ changing sign
        // three times, its first crossing taken for supercritical while the neighbours' single
        // crossing is subcritical, 0.3 R before the fold). Which crossing is the rupture is
        // unknown.
        if !sub && points.windows(2).skip(k + 1).any(changes) {
            unresolved.get_or_insert(from.step_to_next);
            break;
        }
        return Ok(sub.then(|| state(x, &eb)));
    }
    match unresolved {
        None => Ok(None),
        // The estimated error: the traced step the crossing lies on (arclength).
        Some(step) => Err(ForceError::NotConverged {
            what: "young-laplace branch point (a crossing that could not be located)",
            estimated_error: step,
        }),
    }
}

/// The zero of μ between `lower` and `upper` ((h, μ) at two arclengths h along the traced step
/// from `start`, lower.0 < upper.0, μ of opposite signs): regula falsi (Illinois) along
/// `start`'s tangent on the symmetric curve (β₂ = β₁ imposed, which stays regular at the
/// crossing), where μ has a simple zero. The located point, its state and μ there; an error
/// where the corrector fails.
fn locate_crossing(
    tr: &Tracer<'_>,
    start: &TracePoint,
    lower: (f64, f64),
    upper: (f64, f64),
) -> Result<Option<([f64; 3], Eval, f64)>> {
    let size = lower.1.abs().max(upper.1.abs());
    let span = upper.0 - lower.0;
    illinois(
        lower,
        upper,
        60,
        |h| {
            let (ym, em) = symmetric_step_along(tr, start, h)?;
            let lm = branch_indicator(&tr.jacobian(ym)?, start.tangent);
            Ok((lm, (ym, em, lm)))
        },
        // μ has come down to its finite-difference noise (about 1e-10 of its size at the ends
        // of the step), or the bracket to rounding.
        |lm, width| lm.abs() <= 1e-9 * size || width < 1e-12 * span,
    )
}

/// Sub-steps of a traced step whose corrector failed inside: the symmetric curve solved at
/// [`SUBSTEPS`] − 1 points along it (those that fail are left out), and the zero of μ located on
/// the first part between two solved points (or an end) where it changes sign. `ends`: μ at the
/// step's ends.
fn locate_in_substeps(
    tr: &Tracer<'_>,
    from: &TracePoint,
    ends: (f64, f64),
) -> Result<Option<([f64; 3], Eval, f64)>> {
    let step = from.step_to_next;
    let inner = (1..SUBSTEPS).filter_map(|k| {
        let h = step * k as f64 / SUBSTEPS as f64;
        let (ym, _) = symmetric_step_along(tr, from, h).ok()?;
        let lm = branch_indicator(&tr.jacobian(ym).ok()?, from.tangent);
        Some((h, lm))
    });
    let solved: Vec<(f64, f64)> = core::iter::once((0.0, ends.0))
        .chain(inner)
        .chain(core::iter::once((step, ends.1)))
        .collect();
    let no_change = || ForceError::NotConverged {
        what: "young-laplace branch point in sub-steps",
        estimated_error: step,
    };
    let pair = solved
        .windows(2)
        .find(|p| p[0].1 * p[1].1 < 0.0)
        .ok_or_else(no_change)?;
    locate_crossing(tr, from, pair[0], pair[1])
}

/// Whether the asymmetric branch through the branch point `y` (gap `gap`) turns back to smaller
/// gaps on both sides: a step of 1e-3 along the null direction that is not symmetric, corrected
/// onto the curve.
pub(crate) fn subcritical(tr: &Tracer<'_>, y: [f64; 3], gap: f64) -> Result<bool> {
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

/// μ of [`symmetric_branch_point`]: the raw tangent ∇f₁ × ∇f₂ (scaled variables) along the
/// trace's continuously oriented unit tangent `tangent`.
pub(crate) fn branch_indicator(j: &[[f64; 3]; 3], tangent: [f64; 3]) -> f64 {
    dot(raw_tangent(j), tangent)
}

/// The raw tangent along the unit symmetric direction (the seeded solver's branch-point
/// equation, solved at one point, where the cylinder's pole does not enter).
pub(crate) fn symmetry_indicator(tr: &Tracer<'_>, j: &[[f64; 3]; 3]) -> f64 {
    // Symmetric direction in scaled variables: dβ₁ = dβ₂ = 1, dP from the volume row.
    let t = symmetric_direction(tr, j);
    let n = dot(t, t).sqrt();
    dot(raw_tangent(j), t) / n
}

/// The tangent of the symmetric curve (β₂ = β₁, volume row of `j` satisfied) in scaled
/// variables: the gradient of the volume residual along (β, P), turned by 90°.
pub(crate) fn symmetric_direction(tr: &Tracer<'_>, j: &[[f64; 3]; 3]) -> [f64; 3] {
    let (s0, s1) = (tr.scale[0], tr.scale[1]);
    // g(β, P) = f₂(β/s₀, β/s₁, P): ∂g/∂β and ∂g/∂P.
    let g_beta = j[1][0] / s0 + j[1][1] / s1;
    let g_p = j[1][2];
    [-g_p / s0, -g_p / s1, g_beta]
}

/// ∂(f₁, f₂, gap)/∂x from ∂(f₁, f₂, gap)/∂y, x = scale · y.
pub(crate) fn unscaled(scale: [f64; 3], jy: &[[f64; 3]; 3]) -> [[f64; 3]; 3] {
    jy.map(|row| [row[0] / scale[0], row[1] / scale[1], row[2] / scale[2]])
}

/// (D, λ, S) in unscaled variables from a scaled Jacobian: D = (∇f₁ × ∇f₂)·∇H, λ = the raw
/// tangent along the symmetric direction, S = the symmetric direction along ∇H.
pub(crate) fn stability_signs(scale: [f64; 3], jy: &[[f64; 3]; 3]) -> (f64, f64, f64) {
    let j = unscaled(scale, jy);
    let raw = cross(j[0], j[1]);
    let d = dot(raw, j[2]);
    let (g_beta, g_p) = (j[1][0] + j[1][1], j[1][2]);
    let ts = [-g_p, -g_p, g_beta];
    (d, dot(raw, ts), dot(ts, j[2]))
}
