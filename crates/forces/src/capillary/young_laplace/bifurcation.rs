//! Bifurcation: the symmetry-breaking branch point of equal spheres and the stability signs of the certificate.

use super::*;

/// A located sign change of λ is a zero (a branch crossing) only if |λ| there is at most this
/// fraction of its size at the step's ends; a zero is located to 1e-9 of it.
const JUMP_NOT_ZERO: f64 = 1e-6;

/// For equal spheres: where the symmetric family meets the branch of asymmetric bridges.
///
/// On the symmetric curve (β₂ = β₁) the raw tangent ∇f₁ × ∇f₂ is λ·t_sym, t_sym the symmetric
/// direction (1, 1, dP/dβ); λ vanishes where the 2×3 Jacobian loses rank, i.e. where another
/// solution branch crosses, and changes sign there (at the fold in H it does not: the curve is
/// smooth, only perpendicular to ∇H). The traced points (contact → fold) carry λ; a change
/// is located by regula falsi along that traced step, and refused if the located bridge is not
/// symmetric to 1e-5 (the corrector slid onto the asymmetric branch).
pub(crate) fn symmetric_branch_point(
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
                let lm = symmetry_indicator(tr, &tr.jacobian(ym)?);
                Ok((lm, (ym, em, lm)))
            },
            // λ has come down to its finite-difference noise (about 1e-10 of its size at the
            // ends of the step), or the bracket to rounding.
            |lm, width| {
                lm.abs() <= 1e-9 * l_prev.abs().max(lambda.abs())
                    || width < 1e-12 * from.step_to_next
            },
        );
        let Ok(Some((yb, eb, lb))) = found else {
            continue;
        };
        // A jump, not a zero: the bracket closed on a point where λ keeps its size (the
        // degenerate variables near a cylinder flip its sign). Measured at equal spheres,
        // V/R³ = 10^-2.5, θ = 78.597°: λ = 2.94 at the located point against 3.05 and −2.77 at
        // the step's ends, while the true branch point further on is located to |λ| ≈ 1e-11.
        // Taking the jump for a (supercritical) branch point ended the search there and left
        // the fold as the rupture, 36 % beyond the true one.
        if !(lb.abs() <= JUMP_NOT_ZERO * l_prev.abs().max(lambda.abs())) {
            continue;
        }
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

/// λ of [`symmetric_branch_point`]: the raw tangent along the unit symmetric direction.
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
