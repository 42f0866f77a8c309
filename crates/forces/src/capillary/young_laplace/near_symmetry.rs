//! Nearly symmetric pairs: the unfolded pitchfork, and the gap limit that keeps the trace on
//! its own branch.
//!
//! Equal spheres with equal angles that rupture at a subcritical symmetry-breaking branch
//! point H_bp (θ ≳ 30°) unfold, for a small asymmetry a (1 − R₁/R₂ or |θ₂ − θ₁|), like
//! u³ + μu + a = 0 (u the asymmetric mode, μ ∝ H − H_bp): the branch from contact folds at
//! μ = −(3/2^{2/3}) a^{2/3} < 0, just below H_bp, and a second branch, a distance of order a^{1/3}
//! away in the unknowns, passes the branch point and runs on to the far symmetric fold. Steps
//! longer than that distance land on the second branch and report its fold as the rupture
//! (measured before this guard: R₁/R₂ = 1 − 10⁻⁹ … 1 − 10⁻⁴ at θ = 40–80° gave a rupture
//! 1.5–40 % beyond the equal spheres' branch point). No point of the contact branch lies beyond
//! H_bp (1 + 3a) (its fold is below H_bp by a^{2/3}, far more than the O(a) regular shift), so
//! the trace refuses, and shortens, every step past it.

use super::*;

/// Pairs less asymmetric than this are guarded (the plain no-jump trace follows its own fold
/// from R₁/R₂ = 0.999, a = 1e-3, on: measured over θ = 30–80°, V/R₁³ = 1e-8 … 1e-2).
pub(crate) const NEAR_SYMMETRY: f64 = 1e-2;

/// The largest gap (over R₁) a nearly symmetric pair's contact branch can reach.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct GapLimit {
    /// H_bp (1 + 3a), with H_bp the branch point of the symmetric counterpart.
    pub(crate) gap: f64,
}

impl GapLimit {
    /// The limit of a pair with 0 < a < [`NEAR_SYMMETRY`] whose symmetric counterpart (equal
    /// spheres of radius R₁, both angles θ₁) ruptures at a branch point; `None` otherwise
    /// (also when the counterpart cannot be traced: the trace then runs as before).
    pub(crate) fn of(problem: &Problem, gl: &GaussLegendre) -> Option<Self> {
        let a = asymmetry(problem)?;
        let counterpart = Problem {
            rho: 1.0,
            theta2: problem.theta,
            ..*problem
        };
        let (family, _, _) = trace_with(&counterpart, gl, true, None, PressureScale::Guess).ok()?;
        let branch_point = family.branch_point?;
        Some(Self {
            gap: branch_point.gap * (1.0 + 3.0 * a),
        })
    }
}

/// The asymmetry a of a pair of spheres; `None` for a plane, a symmetric pair, or a pair whose
/// asymmetry is not below [`NEAR_SYMMETRY`].
pub(crate) fn asymmetry(problem: &Problem) -> Option<f64> {
    if problem.plane() || problem.symmetric() {
        return None;
    }
    let a = (1.0 - 1.0 / problem.rho)
        .abs()
        .max((problem.theta2.radians() - problem.theta.radians()).abs());
    (a > 0.0 && a < NEAR_SYMMETRY).then_some(a)
}
