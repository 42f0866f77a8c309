//! The trace of a bridge family from contact to its fold, in its steps: start at contact, step
//! along the tangent, judge each corrected step (a jump to another branch, a corrector that
//! wandered, a step that skipped a turn, the fold passed), refine the fold, and finish with the
//! branch point of equal spheres.

use super::*;

/// Traces the family of `bridge` from contact to its fold (and, for equal spheres, finds the
/// symmetry-breaking branch point).
///
/// Unequal spheres (and sphere–plane) first trace with steps that may not reverse the raw
/// tangent (a reversal means the step jumped onto the nearby branch of the unfolded pitchfork
/// when R₂ ≈ R₁, which would report the far symmetric fold instead of the real one); where that
/// stalls (sharp turns at large θ and V), the plain trace is used. A nearly symmetric pair
/// whose symmetric counterpart ruptures at a branch point is traced under its [`GapLimit`],
/// without jumps only (the plain trace would take the jump).
pub(crate) fn trace(problem: &Problem, gl: &GaussLegendre) -> Result<Traced> {
    let limit = GapLimit::of(problem, gl);
    match trace_scaled(problem, gl, limit, PressureScale::Guess) {
        // Where the contact pressure is near 0 the guess's pressure scale makes every step tiny
        // ([`PressureScale::Floored`]); a failed trace is tried once more with a floor.
        Err(_) => trace_scaled(problem, gl, limit, PressureScale::Floored),
        traced => traced,
    }
}

/// One trace of [`trace`] under `limit` with the pressure scaled as `pressure`.
fn trace_scaled(
    problem: &Problem,
    gl: &GaussLegendre,
    limit: Option<GapLimit>,
    pressure: PressureScale,
) -> Result<Traced> {
    match trace_with(problem, gl, true, limit, pressure) {
        Err(_) if !problem.symmetric() && limit.is_none() => {
            trace_with(problem, gl, false, None, pressure)
        }
        traced => traced,
    }
}

/// The walk along the curve: the last accepted point, its tangent and Jacobian, the step
/// length, and the points so far.
struct Walk {
    y: [f64; 3],
    e: Eval,
    t: [f64; 3],
    j: [[f64; 3]; 3],
    /// Sign that turns the raw tangent ∇f₁ × ∇f₂ towards larger gaps at contact.
    orient: f64,
    ds: f64,
    /// Steps refused for reversing the raw tangent (no-jump traces) or for passing the gap
    /// limit.
    rejected: usize,
    /// The gap no point of this family can pass ([`GapLimit`]); ∞ without one.
    gap_limit: f64,
    /// The longest step: 0.25, lowered to each step refused for passing the gap limit (near
    /// the unfolded pitchfork a step that grew back would jump again).
    max_ds: f64,
    points: Vec<TracePoint>,
}

/// What to do with a corrected step.
enum Verdict {
    /// Keep it, with this (oriented) tangent.
    Accept([f64; 3]),
    /// Retry with the step times this factor.
    Shorter(f64),
    /// H passed its maximum on the step: refine the fold there.
    Fold([f64; 3]),
}

impl Walk {
    /// The walk at the contact solution (y, e) of `tr`.
    fn start(tr: &Tracer<'_>, y: [f64; 3], e: Eval, limit: Option<GapLimit>) -> Result<Self> {
        let j = tr.jacobian(y)?;
        // The raw tangent ∇f₁ × ∇f₂ is continuous along the curve; `orient` turns it towards
        // larger gaps at contact, and every later tangent gets the same sign before it is
        // compared.
        let t_raw = tangent(&j)?;
        let orient = if dot(t_raw, j[2]) < 0.0 { -1.0 } else { 1.0 };
        let t = t_raw.map(|c| orient * c);
        let points = vec![TracePoint {
            y,
            gap: e.gap,
            tangent: t,
            step_to_next: 0.0,
            symmetry: branch_indicator(&j, t),
            jacobian: j,
        }];
        Ok(Self {
            y,
            e,
            t,
            j,
            orient,
            ds: 0.02,
            rejected: 0,
            gap_limit: limit.map_or(f64::INFINITY, |l| l.gap),
            max_ds: 0.25,
            points,
        })
    }

    /// Judges the corrected step (yn, en) with Jacobian jn, taken with the current `ds`.
    fn judge(
        &mut self,
        coarse: &Tracer<'_>,
        no_jumps: bool,
        yn: [f64; 3],
        en: &Eval,
        jn: &[[f64; 3]; 3],
    ) -> Result<Verdict> {
        let (y, t, ds) = (self.y, self.t, self.ds);
        if en.gap > self.gap_limit {
            return self.refuse_past_the_limit();
        }
        let mut tn = tangent(jn)?.map(|c| self.orient * c);
        if dot(tn, t) < 0.0 {
            if no_jumps && !coarse.problem.symmetric() {
                // For unequal spheres the family is one smooth curve; a reversed raw tangent
                // means the step jumped onto a nearby branch (R₂ ≈ R₁: the unfolded pitchfork
                // of equal spheres). Retry shorter; give up (to the plain trace) if that stalls.
                // A pair under a gap limit has no plain trace to fall back on, and is patient.
                self.rejected += 1;
                let (floor, most) = if self.gap_limit.is_finite() {
                    (1e-12, 400)
                } else {
                    (1e-4, 60)
                };
                if ds < floor || self.rejected > most {
                    return Err(ForceError::NotConverged {
                        what: "young-laplace continuation without branch jumps",
                        estimated_error: ds,
                    });
                }
                return Ok(Verdict::Shorter(0.25));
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
            return Ok(Verdict::Shorter(0.5));
        }
        if !self.follows_the_curve(coarse, yn, en, tn, jn) {
            return Ok(Verdict::Shorter(0.5));
        }
        if dot(tn, jn[2]) <= 0.0 {
            return Ok(Verdict::Fold(tn));
        }
        Ok(Verdict::Accept(tn))
    }

    /// A step past the gap limit landed on the other branch of the unfolded pitchfork: retry
    /// shorter, and never again as long (a typed error once that stalls).
    fn refuse_past_the_limit(&mut self) -> Result<Verdict> {
        self.rejected += 1;
        self.max_ds = 0.25 * self.ds;
        if self.ds < 1e-12 || self.rejected > 400 {
            return Err(ForceError::NotConverged {
                what: "young-laplace continuation of a nearly symmetric pair",
                estimated_error: self.ds,
            });
        }
        Ok(Verdict::Shorter(0.25))
    }

    /// Where two solution branches pass close to each other, a long step can land on the other
    /// one with a similar tangent. The gap then usually does not follow the trapezoid rule of its
    /// slopes at the two ends, and the curve between the two points does not pass near their
    /// midpoint: for such steps the solution half way along must lie within a sagitta (0.15 ds,
    /// a turn of about 60°) of the chord's midpoint.
    fn follows_the_curve(
        &self,
        coarse: &Tracer<'_>,
        yn: [f64; 3],
        en: &Eval,
        tn: [f64; 3],
        jn: &[[f64; 3]; 3],
    ) -> bool {
        let (y, t, ds, j) = (self.y, self.t, self.ds, &self.j);
        let trapezoid = 0.5 * ds * (dot(t, j[2]) + dot(tn, jn[2]));
        let rise = en.gap - self.e.gap;
        if !(ds > 1e-3 && (rise - trapezoid).abs() > 0.05 * rise.abs().max(trapezoid.abs())) {
            return true;
        }
        let mid = step_along(coarse, y, t, 0.5 * ds, Some(j))
            .ok()
            .map(|(ym, _)| {
                let d = [
                    ym[0] - 0.5 * (y[0] + yn[0]),
                    ym[1] - 0.5 * (y[1] + yn[1]),
                    ym[2] - 0.5 * (y[2] + yn[2]),
                ];
                dot(d, d).sqrt()
            });
        mid.is_some_and(|dev| dev <= 0.15 * ds)
    }

    /// Appends a point reached by a step of `step` from the last one (recorded on the last).
    fn push(
        &mut self,
        step: f64,
        y: [f64; 3],
        gap: f64,
        tangent: [f64; 3],
        symmetry: f64,
        jacobian: [[f64; 3]; 3],
    ) {
        if let Some(last) = self.points.last_mut() {
            last.step_to_next = step;
        }
        self.points.push(TracePoint {
            y,
            gap,
            tangent,
            step_to_next: 0.0,
            symmetry,
            jacobian,
        });
    }

    /// Moves to the accepted point and lengthens the step.
    fn accept(&mut self, yn: [f64; 3], en: Eval, tn: [f64; 3], jn: [[f64; 3]; 3]) {
        self.push(self.ds, yn, en.gap, tn, branch_indicator(&jn, tn), jn);
        self.y = yn;
        self.e = en;
        self.t = tn;
        self.j = jn;
        self.ds = (self.ds * 1.4).min(self.max_ds);
    }

    /// H has passed its maximum between y and yn (tangent tn, Jacobian jn): regula falsi
    /// (Illinois) on dH/ds along the arclength step from y (same predictor–corrector as the
    /// trace, on the fine quadrature); the point with the largest H seen is the fold, appended
    /// to the points.
    fn refine_fold(
        &mut self,
        tr: &Tracer<'_>,
        en: &Eval,
        tn: [f64; 3],
        jn: &[[f64; 3]; 3],
    ) -> Result<([f64; 3], Eval)> {
        let (y, t, ds, j) = (self.y, self.t, self.ds, self.j);
        let slope = |tm: [f64; 3], jm: &[[f64; 3]; 3]| {
            let sign = if dot(tm, t) < 0.0 { -1.0 } else { 1.0 };
            sign * dot(tm, jm[2])
        };
        // The bracket's ends are coarse states; the fold is the best fine one.
        let mut top: Option<FoldCandidate> = None;
        let (d_start, d_end) = (slope(t, &j), slope(tn, jn));
        // Near the maximum H ≈ H* − κ(s − s*)²/2, so a slope |d| ≤ 1e-6 of the bracket's
        // leaves H within 1e-12 (H* − H_start) of H*.
        let small = 1e-6 * d_start.abs().max(d_end.abs());
        let unrefined = || ForceError::NotConverged {
            what: "young-laplace fold refinement",
            estimated_error: (en.gap - self.e.gap).abs(),
        };
        // A refinement that fails would leave the fold at a bracket end, short by up to the
        // step: a typed error instead.
        illinois(
            (0.0, d_start),
            (ds, d_end),
            40,
            |h| {
                let (ym, em) = patient_step_along(tr, y, t, h, &j)?;
                let jm = tr.jacobian_from(ym, &em)?;
                if top.as_ref().is_none_or(|best| em.gap > best.1.gap) {
                    top = Some((ym, em, h, jm));
                }
                Ok((slope(tangent(&jm)?, &jm), ()))
            },
            |d, width| d.abs() <= small || width < 1e-10 * ds,
        )
        .map_err(|_| unrefined())?;
        let (y_best, e_best, h_best, j_best) = top.ok_or_else(unrefined)?;
        let symmetry = branch_indicator(&j_best, t);
        self.push(h_best, y_best, e_best.gap, t, symmetry, j_best);
        Ok((y_best, e_best))
    }
}

/// One trace: contact, steps to the fold (`no_jumps`: refuse steps that reverse the raw
/// tangent; `limit`: refuse steps past it; `pressure`: the scale of P), the fold and the
/// branch point.
pub(crate) fn trace_with(
    problem: &Problem,
    gl: &GaussLegendre,
    no_jumps: bool,
    limit: Option<GapLimit>,
    pressure: PressureScale,
) -> Result<Traced> {
    let (tr, y0, e0) = contact_scaled(problem, gl, pressure)?;
    let contact = state(tr.x(y0), &e0);
    let mut walk = Walk::start(&tr, y0, e0, limit)?;
    // The continuation steps on 10-point quadrature (within ~1e-8 of the 20-point curve over
    // the scans); the contact, the fold, the branch point and every force at a gap are solved
    // with the 20-point rule from those points.
    let coarse = Tracer {
        problem,
        gl: GaussLegendre::order_10(),
        scale: tr.scale,
    };
    let mut fold: Option<([f64; 3], Eval)> = None;
    for _ in 0..4000 {
        // Short steps (after failures) get the patient corrector, which may refresh its
        // Jacobian as often as it needs.
        let known = (walk.ds > 1e-4).then_some(&walk.j);
        let Ok((yn, en)) = step_along(&coarse, walk.y, walk.t, walk.ds, known) else {
            walk.ds *= 0.5;
            if walk.ds < 1e-10 {
                break;
            }
            continue;
        };
        let jn = coarse.jacobian_from(yn, &en)?;
        match walk.judge(&coarse, no_jumps, yn, &en, &jn)? {
            Verdict::Shorter(factor) => walk.ds *= factor,
            Verdict::Fold(tn) => {
                fold = Some(walk.refine_fold(&tr, &en, tn, &jn)?);
                break;
            }
            Verdict::Accept(tn) => walk.accept(yn, en, tn, jn),
        }
    }
    finish(problem, &tr, contact, walk, fold)
}

/// The family from a finished walk: the branch point of equal spheres, and the fold (or, when
/// the trace stalled beyond a located branch point, the farthest point reached).
fn finish(
    problem: &Problem,
    tr: &Tracer<'_>,
    contact: YoungLaplaceState,
    walk: Walk,
    fold: Option<([f64; 3], Eval)>,
) -> Result<Traced> {
    let points = walk.points;
    // A branch point that cannot be located or classified refuses the family: the fold is not
    // its rupture (it used to be taken for it, up to 47 % beyond the true rupture).
    let branch_point = if problem.symmetric() {
        symmetric_branch_point(tr, &points)?
    } else {
        None
    };
    let stalled = || ForceError::NotConverged {
        what: "young-laplace continuation to the rupture fold",
        estimated_error: walk.ds,
    };
    let (fold, fold_located) = match (fold, branch_point) {
        (Some((yf, ef)), _) => (state(tr.x(yf), &ef), true),
        // Stalled beyond a located (subcritical) branch point: no stable bridge exists past
        // it, so the rupture is known; the fold is not.
        (None, Some(bp)) => {
            let far = points
                .iter()
                .max_by(|a, b| a.gap.total_cmp(&b.gap))
                .ok_or_else(stalled)?;
            if !(far.gap > bp.gap) {
                return Err(stalled());
            }
            (state(tr.x(far.y), &tr.eval(far.y)?), false)
        }
        (None, None) => return Err(stalled()),
    };
    let family = Family {
        contact,
        fold,
        fold_located,
        branch_point,
        r1_m: problem.r1_m,
    };
    Ok((family, points, tr.scale))
}
