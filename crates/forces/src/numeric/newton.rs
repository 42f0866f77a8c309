//! Newton's method for small nonlinear systems r(y) = 0, y ∈ ℝᴺ (nalgebra `SVector`), in the two
//! forms the exact capillary solvers use: chord–Newton with backtracking (and Broyden updates
//! where the system asks for them) from a known or fresh Jacobian, and Broyden's method from a
//! first finite-difference Jacobian with a caller's convergence test. Both end with a typed
//! [`Termination`].
//!
//! # Formula
//! Newton step δ = J⁻¹r (solved by the system's [`Linear`] model), y ← y − tδ. Chord steps reuse
//! the last J while each full step at least halves ‖r‖₁; otherwise a fresh J and a Newton step
//! halved until ‖r‖₁ falls (at most `backtracking` times). Broyden's rank-one update after a step
//! s that changed the modelled functions by Δ: J ← J + (Δ − J s) sᵀ/(sᵀs).
//!
//! The 3 × 3 and 2 × 2 kernels are the capillary solvers' own (Gaussian elimination with partial
//! pivoting, Cramer's rule) rather than nalgebra's LU. Measured: nalgebra's LU multiplies by the
//! reciprocal pivot and back-substitutes by columns, so the iterates differ in their last bits;
//! the continuation's step decisions then flip for one family of the scans (R₂/R₁ = 4,
//! V/R³ = 1e-5, 88° becomes traced instead of refused), and the accuracy report's errors move by
//! up to 2e-10. The kernels are kept so that the solver, its seed table and its scans stay
//! bit-for-bit the ones validated against the independent solver.
//!
//! # References
//! C. G. Broyden, Math. Comp. 19 (1965) 577; J. E. Dennis, R. B. Schnabel, *Numerical Methods
//! for Unconstrained Optimization and Nonlinear Equations* (SIAM, 1996), ch. 6 and 8.

use crate::error::Result;
use nalgebra::SVector;

/// How a solve ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Termination {
    /// ‖r‖₁ below the tolerance (or the caller's test passed).
    Converged,
    /// ‖r‖₁ below the stall level and no longer falling: converged to the rounding of r.
    Stalled,
    /// A fresh Jacobian did not finish the job from a known one: the caller should shorten its
    /// continuation step rather than insist.
    NeedsShorterStep,
    /// The Jacobian is singular.
    Singular,
    /// Iterations or backtracking exhausted, or an evaluation failed.
    NotConverged,
}

/// The linear model a Newton step solves with, and its Broyden update.
pub(crate) trait Linear<const N: usize> {
    /// δ with J δ = r, or `None` when J is singular.
    fn solve(&self, r: &SVector<f64, N>) -> Option<SVector<f64, N>>;
    /// Broyden's rank-one update after a step `s` that changed the modelled functions by
    /// `change`: J ← J + (change − J s) sᵀ/(sᵀs), nothing for a zero step.
    fn update(&mut self, s: &SVector<f64, N>, change: &SVector<f64, N>);
}

/// A system r(y) with its Jacobian model; `State` is whatever an evaluation computes besides r.
pub(crate) trait System<const N: usize> {
    /// What an evaluation gives besides the residual.
    type State;
    /// The Jacobian, or what it is built from (the corrector keeps the rows of its underlying
    /// functions and derives its third row from them).
    type Model;
    /// r(y) and its state.
    fn residual(&self, y: &SVector<f64, N>) -> Result<(SVector<f64, N>, Self::State)>;
    /// A fresh model at y (whose residual and state are known).
    fn model(
        &self,
        y: &SVector<f64, N>,
        r: &SVector<f64, N>,
        state: &Self::State,
    ) -> Result<Self::Model>;
    /// The Newton step δ with J(model) δ = r at the state `state`.
    fn step(
        &self,
        model: &Self::Model,
        r: &SVector<f64, N>,
        state: &Self::State,
    ) -> Option<SVector<f64, N>>;
    /// Broyden-updates the model after an accepted step `s` from state `old` to `new` (systems
    /// without updates leave it).
    fn update(
        &self,
        model: &mut Self::Model,
        s: &SVector<f64, N>,
        old: &Self::State,
        new: &Self::State,
    );
}

/// Options of [`chord_newton`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct ChordNewton {
    /// Iterations allowed.
    pub(crate) max_iterations: usize,
    /// ‖r‖₁ below which the solve has converged.
    pub(crate) tolerance: f64,
    /// ‖r‖₁ below which a residual that stops halving counts as converged (rounding).
    pub(crate) stalled: f64,
    /// Halvings of a fresh Newton step before giving up.
    pub(crate) backtracking: usize,
    /// Started from a known Jacobian, give up ([`Termination::NeedsShorterStep`]) when a fresh
    /// one does not finish the job.
    pub(crate) give_up_after_refresh: bool,
    /// A singular fresh Jacobian at a residual below `stalled` counts as converged (else it is
    /// [`Termination::Singular`] whatever the residual).
    pub(crate) singular_at_rounding_is_solved: bool,
}

/// A solution and how it was reached.
#[derive(Debug)]
pub(crate) struct Solved<const N: usize, S> {
    pub(crate) y: SVector<f64, N>,
    pub(crate) state: S,
    pub(crate) termination: Termination,
}

/// A solve that ended without a solution: how, and the residual ‖r‖₁ it left.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Unsolved {
    pub(crate) termination: Termination,
    pub(crate) residual: f64,
}

/// The result of [`chord_newton`]: a solution, or how it ended without one.
pub(crate) type Outcome<const N: usize, S> = std::result::Result<Solved<N, S>, Unsolved>;

/// A point of the iteration: y, r(y) and the evaluation's state.
type Point<const N: usize, S> = (SVector<f64, N>, SVector<f64, N>, S);

/// ‖r‖₁, summed in order.
pub(crate) fn norm1<const N: usize>(r: &SVector<f64, N>) -> f64 {
    r.iter().fold(0.0, |s, v| s + v.abs())
}

/// A solution reached by `termination`.
fn solved<const N: usize, S>(
    termination: Termination,
    y: SVector<f64, N>,
    state: S,
) -> Result<Outcome<N, S>> {
    Ok(Ok(Solved {
        y,
        state,
        termination,
    }))
}

/// A solve ended by `termination` at ‖r‖₁ = `residual`.
fn unsolved<const N: usize, S>(termination: Termination, residual: f64) -> Result<Outcome<N, S>> {
    Ok(Err(Unsolved {
        termination,
        residual,
    }))
}

/// Solves `system` from `y`: chord steps on `known` (or a fresh model), fresh Newton steps with
/// backtracking when a chord step does not halve the residual (module docs).
///
/// # Errors
/// An evaluation error at `y` or where a fresh model is taken (trial points that fail to
/// evaluate are only refused); `Ok(Err(..))` when the solve ends without a solution.
pub(crate) fn chord_newton<const N: usize, S: System<N>>(
    system: &S,
    mut y: SVector<f64, N>,
    known: Option<S::Model>,
    o: &ChordNewton,
) -> Result<Outcome<N, S::State>> {
    let started_known = known.is_some();
    let (mut r, mut state) = system.residual(&y)?;
    let mut j = match known {
        Some(j) => j,
        None => system.model(&y, &r, &state)?,
    };
    let mut fresh = !started_known;
    let mut refreshed = usize::from(fresh);
    let mut last = f64::INFINITY;
    // Ended without convergence: a residual already at rounding level counts as solved.
    let stalled_or = |otherwise, norm: f64, y, state| {
        if norm < o.stalled {
            solved(Termination::Stalled, y, state)
        } else {
            unsolved(otherwise, norm)
        }
    };
    for _ in 0..o.max_iterations {
        let norm = norm1(&r);
        if norm < o.tolerance {
            return solved(Termination::Converged, y, state);
        }
        if norm < o.stalled && norm >= 0.5 * last {
            return solved(Termination::Stalled, y, state);
        }
        let step = system.step(&j, &r, &state);
        if !fresh {
            // Chord step: kept only if it contracts well.
            if let Some((yt, rt, st)) =
                step.and_then(|step| accept(system, &mut j, (&y, &state), step, 1.0, 0.5 * norm))
            {
                last = norm;
                (y, r, state) = (yt, rt, st);
                continue;
            }
            if o.give_up_after_refresh && started_known && refreshed >= 1 {
                // Hard going on a continuation step (or converged to rounding).
                return stalled_or(Termination::NeedsShorterStep, norm, y, state);
            }
            j = system.model(&y, &r, &state)?;
            fresh = true;
            refreshed += 1;
            continue;
        }
        last = norm;
        let Some(step) = step else {
            return if o.singular_at_rounding_is_solved && norm < o.stalled {
                solved(Termination::Stalled, y, state)
            } else {
                unsolved(Termination::Singular, norm)
            };
        };
        let Some((yt, rt, st)) =
            backtrack(system, &mut j, (&y, &state), step, norm, o.backtracking)
        else {
            return stalled_or(Termination::NotConverged, norm, y, state);
        };
        (y, r, state) = (yt, rt, st);
        // Go on with chord steps on this Jacobian.
        fresh = false;
    }
    stalled_or(Termination::NotConverged, norm1(&r), y, state)
}

/// The point y − t·step when its residual evaluates and ‖r‖₁ < `below` (the model updated for
/// the step), else `None`.
fn accept<const N: usize, S: System<N>>(
    system: &S,
    j: &mut S::Model,
    (y, state): (&SVector<f64, N>, &S::State),
    step: SVector<f64, N>,
    t: f64,
    below: f64,
) -> Option<Point<N, S::State>> {
    // t = 1 multiplies exactly: the chord step y − step is the same point.
    let trial = y - step * t;
    let (rt, st) = system.residual(&trial).ok()?;
    if !(norm1(&rt) < below) {
        return None;
    }
    system.update(j, &(-(step * t)), state, &st);
    Some((trial, rt, st))
}

/// A fresh Newton step, halved up to `tries` times until ‖r‖₁ falls below `norm`.
fn backtrack<const N: usize, S: System<N>>(
    system: &S,
    j: &mut S::Model,
    at: (&SVector<f64, N>, &S::State),
    step: SVector<f64, N>,
    norm: f64,
    tries: usize,
) -> Option<Point<N, S::State>> {
    let mut t = 1.0;
    for _ in 0..tries {
        if let Some(point) = accept(system, j, at, step, t, norm) {
            return Some(point);
        }
        t *= 0.5;
    }
    None
}

/// Broyden's method from `start` = (y, r(y), state) with the model `j`: full steps, at most
/// `max_iterations`, until `converged(r, y, step)` (asked first without the step, then with it);
/// `residual` returning `None` ends the solve.
///
/// # Errors
/// [`Termination::Singular`] for a singular model, [`Termination::NotConverged`] when the
/// iterations run out or an evaluation fails.
pub(crate) fn broyden<const N: usize, A, L: Linear<N>>(
    mut residual: impl FnMut(&SVector<f64, N>) -> Option<(SVector<f64, N>, A)>,
    start: (SVector<f64, N>, SVector<f64, N>, A),
    mut j: L,
    max_iterations: usize,
    converged: impl Fn(&SVector<f64, N>, &SVector<f64, N>, Option<&SVector<f64, N>>) -> bool,
) -> std::result::Result<(SVector<f64, N>, A), Termination> {
    let (mut y, mut r, mut state) = start;
    for _ in 0..max_iterations {
        if converged(&r, &y, None) {
            return Ok((y, state));
        }
        let step = j.solve(&r).ok_or(Termination::Singular)?;
        if converged(&r, &y, Some(&step)) {
            return Ok((y, state));
        }
        let yn = y - step;
        let (rn, sn) = residual(&yn).ok_or(Termination::NotConverged)?;
        j.update(&(-step), &(rn - r));
        (y, r, state) = (yn, rn, sn);
    }
    Err(Termination::NotConverged)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Vector2};

    /// A 2 × 2 model by nalgebra's LU, for the tests.
    struct Dense(Matrix2<f64>);
    impl Linear<2> for Dense {
        fn solve(&self, r: &Vector2<f64>) -> Option<Vector2<f64>> {
            self.0.lu().solve(r)
        }
        fn update(&mut self, s: &Vector2<f64>, change: &Vector2<f64>) {
            let ss = s.dot(s);
            if ss > 0.0 {
                self.0 += (change - self.0 * s) * s.transpose() / ss;
            }
        }
    }

    /// r(y) = (y₀² + y₁² − 4, y₀ − y₁): the root (√2, √2).
    struct Circle;
    fn circle(y: &Vector2<f64>) -> Vector2<f64> {
        Vector2::new(y[0] * y[0] + y[1] * y[1] - 4.0, y[0] - y[1])
    }
    impl System<2> for Circle {
        type State = Vector2<f64>;
        type Model = Dense;
        fn residual(&self, y: &Vector2<f64>) -> Result<(Vector2<f64>, Vector2<f64>)> {
            Ok((circle(y), circle(y)))
        }
        fn model(&self, y: &Vector2<f64>, _: &Vector2<f64>, _: &Vector2<f64>) -> Result<Dense> {
            Ok(Dense(Matrix2::new(2.0 * y[0], 2.0 * y[1], 1.0, -1.0)))
        }
        fn step(&self, m: &Dense, r: &Vector2<f64>, _: &Vector2<f64>) -> Option<Vector2<f64>> {
            m.solve(r)
        }
        fn update(&self, m: &mut Dense, s: &Vector2<f64>, old: &Vector2<f64>, new: &Vector2<f64>) {
            m.update(s, &(new - old));
        }
    }

    const OPTIONS: ChordNewton = ChordNewton {
        max_iterations: 60,
        tolerance: 1e-14,
        stalled: 1e-10,
        backtracking: 30,
        give_up_after_refresh: false,
        singular_at_rounding_is_solved: false,
    };

    #[test]
    fn chord_newton_converges_and_says_how_it_ended() {
        let s = chord_newton(&Circle, Vector2::new(3.0, 0.5), None, &OPTIONS)
            .unwrap()
            .unwrap();
        assert!(matches!(
            s.termination,
            Termination::Converged | Termination::Stalled
        ));
        assert!((s.y[0] - 2f64.sqrt()).abs() < 1e-13 && (s.y[1] - 2f64.sqrt()).abs() < 1e-13);
        // At the origin the Jacobian is singular.
        let u = chord_newton(&Circle, Vector2::new(0.0, 0.0), None, &OPTIONS)
            .unwrap()
            .unwrap_err();
        assert_eq!(u.termination, Termination::Singular);
        // From a poor known model, a refresh that does not finish asks for a shorter step.
        let give_up = ChordNewton {
            give_up_after_refresh: true,
            max_iterations: 2,
            ..OPTIONS
        };
        let known = Dense(Matrix2::new(1.0, 0.0, 0.0, 1.0));
        let u = chord_newton(&Circle, Vector2::new(30.0, -20.0), Some(known), &give_up)
            .unwrap()
            .unwrap_err();
        assert!(
            matches!(
                u.termination,
                Termination::NeedsShorterStep | Termination::NotConverged
            ),
            "{u:?}"
        );
    }

    #[test]
    fn broyden_converges_from_a_finite_difference_jacobian() {
        let r = |y: &Vector2<f64>| Some((circle(y), ()));
        let y0 = Vector2::new(1.7, 1.2);
        let j0 = Dense(Matrix2::new(3.4, 2.4, 1.0, -1.0));
        let (y, ()) = broyden(r, (y0, circle(&y0), ()), j0, 30, |r, _, _| {
            r.abs().max() < 1e-14
        })
        .unwrap();
        assert!((y[0] - 2f64.sqrt()).abs() < 1e-13);
        let singular = broyden(
            r,
            (y0, circle(&y0), ()),
            Dense(Matrix2::zeros()),
            30,
            |_, _, _| false,
        );
        assert_eq!(singular.unwrap_err(), Termination::Singular);
    }
}
