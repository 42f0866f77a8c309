//! The Newton–Broyden corrector along a family (the tracer) and its extra equations.

use super::*;
use crate::numeric::newton::{ChordNewton, Linear, System, Termination, chord_newton};
use nalgebra::Vector3;

/// The third equation of the corrector, beside f₁ = f₂ = 0.
#[derive(Debug, Clone, Copy)]
pub(crate) enum Extra {
    /// gap = target, in units of `gap_scale`: gap/gap_scale − target/gap_scale.
    Gap { gap_scale: f64, target: f64 },
    /// t·(y − predictor) = 0: the plane normal to the tangent t through the predictor.
    Arc {
        tangent: [f64; 3],
        predictor: [f64; 3],
    },
}

impl Extra {
    /// The contact condition gap = 0.
    pub(crate) fn contact(gap_scale: f64) -> Self {
        Self::Gap {
            gap_scale,
            target: 0.0,
        }
    }

    fn value(&self, y: [f64; 3], e: &Eval) -> f64 {
        match *self {
            Self::Gap { gap_scale, target } => e.gap / gap_scale - target / gap_scale,
            Self::Arc { tangent, predictor } => dot(
                tangent,
                [
                    y[0] - predictor[0],
                    y[1] - predictor[1],
                    y[2] - predictor[2],
                ],
            ),
        }
    }

    /// Its gradient, from the rows ∂(f₁, f₂, gap)/∂y.
    fn gradient(&self, j: &[[f64; 3]; 3]) -> [f64; 3] {
        match *self {
            Self::Gap { gap_scale, .. } => [
                j[2][0] / gap_scale,
                j[2][1] / gap_scale,
                j[2][2] / gap_scale,
            ],
            Self::Arc { tangent, .. } => tangent,
        }
    }
}

/// [f₁, f₂, extra] as a system for [`chord_newton`]; its model is the rows ∂(f₁, f₂, gap)/∂y,
/// Broyden-updated, from which each step takes the extra equation's gradient.
struct Corrector<'t, 'a> {
    tracer: &'t Tracer<'a>,
    extra: Extra,
}

impl System<3> for Corrector<'_, '_> {
    type State = Eval;
    type Model = [[f64; 3]; 3];
    fn residual(&self, y: &Vector3<f64>) -> Result<(Vector3<f64>, Eval)> {
        let y: [f64; 3] = (*y).into();
        let e = self.tracer.eval(y)?;
        Ok((Vector3::new(e.f[0], e.f[1], self.extra.value(y, &e)), e))
    }
    fn model(&self, y: &Vector3<f64>, _: &Vector3<f64>, e: &Eval) -> Result<[[f64; 3]; 3]> {
        self.tracer.jacobian_from((*y).into(), e)
    }
    fn step(&self, j: &[[f64; 3]; 3], r: &Vector3<f64>, _: &Eval) -> Option<Vector3<f64>> {
        [j[0], j[1], self.extra.gradient(j)].solve(r)
    }
    fn update(&self, j: &mut [[f64; 3]; 3], s: &Vector3<f64>, e: &Eval, et: &Eval) {
        let change = Vector3::new(et.f[0] - e.f[0], et.f[1] - e.f[1], et.gap - e.gap);
        j.update(s, &change);
    }
}

/// The corrector's settings: 60 iterations, 1e-14 converged, [`STALLED`] at rounding, 30
/// halvings, and (from a known Jacobian) no second refresh.
const CORRECTOR: ChordNewton = ChordNewton {
    max_iterations: 60,
    tolerance: 1e-14,
    stalled: STALLED,
    backtracking: 30,
    give_up_after_refresh: true,
    singular_at_rounding_is_solved: false,
};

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
    pub(crate) fn correct(&self, y: [f64; 3], extra: Extra) -> Result<([f64; 3], Eval)> {
        self.correct_from(y, extra, None)
    }

    /// Newton on [f = 0, extra(y) = 0] ([`chord_newton`]): chord steps with the last Jacobian
    /// (`known`: the rows ∂(f₁, f₂, gap)/∂y at a nearby point of the curve, or the last one
    /// computed), kept up to date by Broyden's rank-one update, while each full step at least
    /// halves the residual; otherwise a fresh Jacobian and a Newton step with backtracking. (A
    /// Jacobian costs three evaluations, a chord step one.) Started from `known`, it gives up
    /// when a fresh Jacobian does not finish the job (the caller shortens its step, which costs
    /// less than insisting, or retries patiently with `None`, which has no such limit;
    /// measured: a cold family 9 % faster than giving up after three, the scans' refusals
    /// 7 → 6).
    pub(crate) fn correct_from(
        &self,
        y: [f64; 3],
        extra: Extra,
        known: Option<&[[f64; 3]; 3]>,
    ) -> Result<([f64; 3], Eval)> {
        let system = Corrector {
            tracer: self,
            extra,
        };
        match chord_newton(&system, Vector3::from(y), known.copied(), &CORRECTOR)? {
            Ok(solved) => {
                debug_assert!(matches!(
                    solved.termination,
                    Termination::Converged | Termination::Stalled
                ));
                Ok((solved.y.into(), solved.state))
            }
            Err(u) => Err(ForceError::NotConverged {
                what: if u.termination == Termination::Singular {
                    "young-laplace corrector (singular system)"
                } else {
                    "young-laplace corrector"
                },
                estimated_error: u.residual,
            }),
        }
    }
}
