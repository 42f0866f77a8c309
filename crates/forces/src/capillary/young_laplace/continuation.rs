//! Continuation: from contact to rupture, the family of bridges traced in its steps (contact by homotopy, symmetric and patient steps, the gap of a step), and the traced family.

use super::*;
use crate::numeric::newton::{ChordNewton, Linear, System, chord_newton};
use nalgebra::Vector2;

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
/// estimate is good, to the target angle (for large angles the estimate is too far off), in
/// steps of at most 2.5°, and where that fails, of at most 1° (measured: R₂/R₁ = 1.062,
/// V/R₁³ = 4.23e-3, 77.314°, a row of a random batch, failed with 2.5° steps; 77° and 78° did
/// not), and where that fails too, in steps that halve where a step fails and grow again after
/// it (measured: five large bridges near 80°, V/R₁³ = 3e-3 … 2e-2, R₂/R₁ = 1.2 … 3.7, nodes of
/// the interpolated table, failed with 1° steps). The fixed steps come first so that every
/// contact they found keeps its bits.
pub(crate) fn contact_by_homotopy(
    problem: &Problem,
    gl: &GaussLegendre,
    scale: [f64; 3],
) -> Result<([f64; 3], Eval)> {
    homotopy_in_steps(problem, gl, scale, 2.5)
        .or_else(|_| homotopy_in_steps(problem, gl, scale, 1.0))
        .or_else(|_| homotopy_adaptive(problem, gl, scale))
}

/// One step of a contact homotopy: the contact (H = 0) of `problem` with its angles set to
/// (`theta_rad`, `theta2_rad`), corrected from `start` or, for the first step, from the
/// small-bridge estimate.
fn contact_at_angles(
    problem: &Problem,
    gl: &GaussLegendre,
    scale: [f64; 3],
    (theta_rad, theta2_rad): (f64, f64),
    start: Option<[f64; 3]>,
) -> Result<([f64; 3], Eval)> {
    let p = Problem {
        theta: ContactAngle::from_radians(theta_rad)?,
        theta2: ContactAngle::from_radians(theta2_rad)?,
        ..*problem
    };
    let tr = Tracer {
        problem: &p,
        gl,
        scale,
    };
    let start = start.unwrap_or_else(|| {
        let g = p.contact_guess();
        [g[0] / scale[0], g[1] / scale[1], g[2] / scale[2]]
    });
    tr.correct(start, Extra::contact(scale[0] * scale[0]))
}

/// [`contact_by_homotopy`] with steps in t (the fraction of the target angles) that start at
/// 1°, halve on a failed step down to 1e-3°, and grow by half after each success, up to 2.5°.
fn homotopy_adaptive(
    problem: &Problem,
    gl: &GaussLegendre,
    scale: [f64; 3],
) -> Result<([f64; 3], Eval)> {
    let largest_deg = problem
        .theta
        .radians()
        .max(problem.theta2.radians())
        .to_degrees()
        .max(1e-9);
    let (min_dt, max_dt) = (1e-3 / largest_deg, 2.5 / largest_deg);
    let (target, target2) = (problem.theta.radians(), problem.theta2.radians());
    let solve =
        |t: f64, start| contact_at_angles(problem, gl, scale, (target * t, target2 * t), start);
    let mut at = solve(0.0, None)?;
    let (mut t, mut dt) = (0.0, max_dt.min(1.0 / largest_deg));
    while t < 1.0 {
        let next = (t + dt).min(1.0);
        match solve(next, Some(at.0)) {
            Ok(found) => {
                (t, at) = (next, found);
                dt = (1.5 * dt).min(max_dt);
            }
            Err(e) if dt <= min_dt => return Err(e),
            Err(_) => dt *= 0.5,
        }
    }
    Ok(at)
}

/// [`contact_by_homotopy`] in steps of at most `step_deg`.
fn homotopy_in_steps(
    problem: &Problem,
    gl: &GaussLegendre,
    scale: [f64; 3],
    step_deg: f64,
) -> Result<([f64; 3], Eval)> {
    let target = problem.theta.radians();
    let target2 = problem.theta2.radians();
    let steps = (target.max(target2).to_degrees() / step_deg)
        .ceil()
        .max(1.0) as usize;
    let mut y: Option<[f64; 3]> = None;
    let mut last = None;
    for k in 0..=steps {
        let angles = (
            target * k as f64 / steps as f64,
            target2 * k as f64 / steps as f64,
        );
        let (yk, ek) = contact_at_angles(problem, gl, scale, angles, y)?;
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
pub(crate) type Traced = (Family, Vec<TracePoint>, [f64; 3]);

/// A point of the traced branch: scaled unknowns, gap, unit tangent, and the arclength step of
/// the predictor that leads to the next point.
#[derive(Debug, Clone, Copy)]
pub(crate) struct TracePoint {
    pub(crate) y: [f64; 3],
    pub(crate) gap: f64,
    pub(crate) tangent: [f64; 3],
    pub(crate) step_to_next: f64,
    /// μ of [`symmetric_branch_point`] there (meaningful for symmetric problems only).
    pub(crate) symmetry: f64,
    /// ∂(f₁, f₂, gap)/∂y there.
    pub(crate) jacobian: [[f64; 3]; 3],
}

/// The point on the curve at arclength step h from `from` along its tangent (predictor–corrector).
pub(crate) fn along(tr: &Tracer<'_>, from: &TracePoint, h: f64) -> Result<([f64; 3], Eval)> {
    patient_step_along(tr, from.y, from.tangent, h, &from.jacobian)
}

/// The point of the symmetric curve (equal spheres, β₂ = β₁) a distance `h` along `from`'s
/// tangent: Newton on [volume, arclength] in (β, P) with β₂ tied to β₁. At the symmetry-breaking
/// branch point the full corrector is singular (two branches cross there), this one is not.
pub(crate) fn symmetric_step_along(
    tr: &Tracer<'_>,
    from: &TracePoint,
    h: f64,
) -> Result<([f64; 3], Eval)> {
    let (s0, s1) = (tr.scale[0], tr.scale[1]);
    let t = from.tangent;
    let pred = [
        from.y[0] + h * t[0],
        from.y[1] + h * t[1],
        from.y[2] + h * t[2],
    ];
    let system = SymmetricStep {
        tr,
        tangent: t,
        predictor: pred,
    };
    let start = Vector2::new(0.5 * (pred[0] * s0 + pred[1] * s1), pred[2]);
    match chord_newton(&system, start, None, &SYMMETRIC_CORRECTOR)? {
        Ok(solved) => Ok((system.at(solved.y[0], solved.y[1]), solved.state)),
        Err(u) => Err(ForceError::NotConverged {
            what: "young-laplace symmetric corrector",
            estimated_error: u.residual,
        }),
    }
}

/// [volume, arclength] in (β, P) with β₂ = β₁, for [`chord_newton`] (no Broyden updates: the
/// arclength row is linear and exact, the volume row is refreshed when chord steps stall).
struct SymmetricStep<'t, 'a> {
    tr: &'t Tracer<'a>,
    tangent: [f64; 3],
    predictor: [f64; 3],
}

impl SymmetricStep<'_, '_> {
    fn at(&self, beta: f64, q: f64) -> [f64; 3] {
        [beta / self.tr.scale[0], beta / self.tr.scale[1], q]
    }
}

impl System<2> for SymmetricStep<'_, '_> {
    type State = Eval;
    type Model = [[f64; 2]; 2];
    fn residual(&self, x: &Vector2<f64>) -> Result<(Vector2<f64>, Eval)> {
        let (t, pred) = (self.tangent, self.predictor);
        let y = self.at(x[0], x[1]);
        let e = self.tr.eval(y)?;
        let arc = dot(t, [y[0] - pred[0], y[1] - pred[1], y[2] - pred[2]]);
        Ok((Vector2::new(e.f[1], arc), e))
    }
    /// Forward differences from the current point; the arclength row is linear and exact.
    fn model(&self, x: &Vector2<f64>, g: &Vector2<f64>, _: &Eval) -> Result<[[f64; 2]; 2]> {
        let (beta, q) = (x[0], x[1]);
        let (t, s0, s1) = (self.tangent, self.tr.scale[0], self.tr.scale[1]);
        let hb = 1e-7 * beta.abs().max(1e-6);
        let (gb, _) = self.residual(&Vector2::new(beta + hb, q))?;
        let hq = 1e-7 * q.abs().max(1e-3);
        let (gq, _) = self.residual(&Vector2::new(beta, q + hq))?;
        Ok([
            [(gb[0] - g[0]) / hb, (gq[0] - g[0]) / hq],
            [t[0] / s0 + t[1] / s1, t[2]],
        ])
    }
    fn step(&self, a: &[[f64; 2]; 2], g: &Vector2<f64>, _: &Eval) -> Option<Vector2<f64>> {
        a.solve(g)
    }
    fn update(&self, _: &mut [[f64; 2]; 2], _: &Vector2<f64>, _: &Eval, _: &Eval) {}
}

/// The symmetric corrector's settings: 40 iterations, chord steps refreshed as often as needed.
const SYMMETRIC_CORRECTOR: ChordNewton = ChordNewton {
    max_iterations: 40,
    tolerance: 1e-14,
    stalled: STALLED,
    backtracking: 30,
    give_up_after_refresh: false,
    singular_at_rounding_is_solved: true,
};

/// [`step_along`] starting from the Jacobian `known` at y, and if that gives up, again with
/// the patient corrector (fresh Jacobians as often as needed): for the refinements (fold,
/// branch point, gap), whose steps cannot simply be shortened.
pub(crate) fn patient_step_along(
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
pub(crate) fn step_along(
    tr: &Tracer<'_>,
    y: [f64; 3],
    t: [f64; 3],
    h: f64,
    known: Option<&[[f64; 3]; 3]>,
) -> Result<([f64; 3], Eval)> {
    let pred = [y[0] + h * t[0], y[1] + h * t[1], y[2] + h * t[2]];
    let arc = Extra::Arc {
        tangent: t,
        predictor: pred,
    };
    tr.correct_from(pred, arc, known)
}

/// The fixed-volume solution at contact (H = 0) only, without tracing the family to its fold.
pub fn solve_contact(bridge: &Bridge) -> Result<YoungLaplaceState> {
    let problem = Problem::new(bridge)?;
    let gl = GaussLegendre::order_20();
    let (tr, y0, e0) = contact(&problem, gl)?;
    Ok(state(tr.x(y0), &e0))
}

/// The scaled tracer of `problem` and its contact solution.
pub(crate) fn contact<'a>(
    problem: &'a Problem,
    gl: &'a GaussLegendre,
) -> Result<(Tracer<'a>, [f64; 3], Eval)> {
    contact_scaled(problem, gl, PressureScale::Guess)
}

/// How the pressure unknown of a trace is scaled.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum PressureScale {
    /// By the small-bridge estimate of the contact pressure (at least 1e-6).
    Guess,
    /// By that estimate, but at least 0.1/β₁ of the estimate in size. Where the contact
    /// pressure is near 0 (θ + β₁ near 90°) the estimate's scale makes every step a tiny
    /// change of P: measured, equal spheres at V/R³ = 3.46e-3, 71.31° (a random batch row)
    /// spent the trace's 4 000 steps creeping along P and stalled at a fifth of the rupture
    /// gap; the floor traces it.
    Floored,
}

/// [`contact`] with the pressure scaled as `pressure`.
pub(crate) fn contact_scaled<'a>(
    problem: &'a Problem,
    gl: &'a GaussLegendre,
    pressure: PressureScale,
) -> Result<(Tracer<'a>, [f64; 3], Eval)> {
    let guess = problem.contact_guess();
    // Signed scales: y = (1, 1, 1) is the guess; with a floored scale, y₃ = P/scale starts at
    // the guessed pressure.
    let (p_scale, p_start) = match pressure {
        PressureScale::Guess if guess[2].abs() > 1e-6 => (guess[2], 1.0),
        PressureScale::Guess => (1e-6, 1.0),
        PressureScale::Floored => {
            let floor = (0.1 / guess[0].max(1e-12)).max(1e-6);
            let p_scale = if guess[2].abs() > floor {
                guess[2]
            } else {
                floor.copysign(guess[2])
            };
            (p_scale, guess[2] / p_scale)
        }
    };
    let scale = [guess[0].max(1e-12), guess[1].max(1e-12), p_scale];
    let tr = Tracer { problem, gl, scale };
    // Contact: f = 0 and gap = 0.
    let gap_scale = scale[0] * scale[0];
    let gap_zero = Extra::contact(gap_scale);
    let start = [1.0, 1.0, p_start];
    let (y0, e0) = match tr.correct(start, gap_zero) {
        Ok(v) => v,
        Err(_) => contact_by_homotopy(problem, gl, scale)?,
    };
    Ok((tr, y0, e0))
}

/// Regula falsi with the Illinois modification on [a, b], `f` of opposite signs at the ends
/// (given as (point, value)): `eval(x)` gives f(x) and what goes with it; stops when
/// `stop(f(x), b − a)` holds or after `iterations`, returning what came with the last point.
pub(crate) fn illinois<T>(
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

/// The solution at gap `target` on the traced step from `from` to `to` (away from the fold):
/// Newton on [f = 0, gap = target] from the linear interpolation between the two points, with
/// chord steps on `from`'s Jacobian. `None` if it does not converge or lands off the step.
pub(crate) fn gap_on_step(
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
    let at_target = Extra::Gap { gap_scale, target };
    let (y, e) = tr
        .correct_from(start, at_target, Some(&from.jacobian))
        .ok()?;
    let position = dot(
        [y[0] - from.y[0], y[1] - from.y[1], y[2] - from.y[2]],
        chord,
    ) / dot(chord, chord);
    ((-1e-6..=1.0 + 1e-6).contains(&position) && (e.gap - target).abs() <= 1e-12 * target)
        .then(|| state(tr.x(y), &e))
}
