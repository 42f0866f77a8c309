//! The Newton–Broyden corrector along a family (the tracer) and its extra equations.

use super::*;

/// The extra equation of a corrector: value and gradient at y.
pub(crate) type Extra<'a> = dyn Fn([f64; 3], &Eval, &[[f64; 3]; 3]) -> (f64, [f64; 3]) + 'a;

/// The contact condition gap = 0 as a corrector equation (value and gradient), in units of
/// `gap_scale`.
pub(crate) fn contact_residual(gap_scale: f64, e: &Eval, j: &[[f64; 3]; 3]) -> (f64, [f64; 3]) {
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
pub(crate) struct Tracer<'a> {
    pub(crate) problem: &'a Problem,
    pub(crate) gl: &'a GaussLegendre,
    pub(crate) scale: [f64; 3],
}

impl Tracer<'_> {
    pub(crate) fn x(&self, y: [f64; 3]) -> [f64; 3] {
        [
            y[0] * self.scale[0],
            y[1] * self.scale[1],
            y[2] * self.scale[2],
        ]
    }

    pub(crate) fn eval(&self, y: [f64; 3]) -> Result<Eval> {
        self.problem.eval(self.x(y), self.gl)
    }

    /// Rows of ∂(f₁, f₂, gap)/∂y by central differences.
    pub(crate) fn jacobian(&self, y: [f64; 3]) -> Result<[[f64; 3]; 3]> {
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
    pub(crate) fn jacobian_from(&self, y: [f64; 3], e: &Eval) -> Result<[[f64; 3]; 3]> {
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
    pub(crate) fn correct(&self, y: [f64; 3], extra: &Extra<'_>) -> Result<([f64; 3], Eval)> {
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
    pub(crate) fn correct_from(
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
