//! The exact axisymmetric Young–Laplace bridge of fixed volume (no gravity): the accuracy
//! reference for every closed form.
//!
//! # Formula
//! Lengths in units of R₁ (the smaller sphere), meridian r(s), z(s), tangent angle φ from the
//! axis direction: dr/ds = sinφ, dz/ds = cosφ, dφ/ds = cosφ/r − P, P = (p_l − p_g)R₁/γ. The first
//! integral C = r cosφ − Pr²/2 is constant along the meridian and F = 2πγR₁C (attractive positive)
//! at the neck and at every contact line. So cosφ = (C + Pr²/2)/r, and the height and volume of
//! the meridian are the quadratures ∫ cosφ/|sinφ| dr and π∫ r² cosφ/|sinφ| dr. With the roots
//! r± of Pr²/2 − r + C = 0 (where sinφ = 0: necks and bulges), 1 − cosφ = −(P/2)(r − r₊)(r − r₋)/r,
//! and the meridian is integrated in its phase t: r = r₋ + (r₊ − r₋) sin²t for P > 0 (it
//! oscillates between a neck and a bulge), r = r₊ + (r₊ − r₋) sinh²t for P < 0 (one neck),
//! which removes the square-root singularities: dz/dt = 2cosφ √(2r/(|P|(1 + cosφ))). The phase of
//! each contact line comes from its own (r, φ) without root differences, so necks and bulges can
//! cross contact lines smoothly, and one formula covers necks, bulges, monotone meridians and a
//! neck followed by a bulge (P = 0, the catenoid, keeps r = r_e + (r_end − r_e)u²).
//! Gauss–Legendre quadrature of order 20 per piece (pieces end at necks): 20 points agree with 128
//! to the solver's own convergence tolerance (measured over V/R³ = 1e-9 … 0.3, θ = 0 … 85°,
//! R₂/R₁ = 1 … 1000 and the plane). The continuation steps between contact and fold use 10
//! points (within ~1e-8 of the 20-point curve over a 3 648-family scan); every reported state —
//! contact, fold, branch point, the bridge at a gap — is solved with 20.
//!
//! Boundary data: on sphere 1 at filling angle β₁, r₁ = sinβ₁, φ₁ = θ + β₁ − π/2; on sphere 2
//! (radius ρ = R₂/R₁) at β₂, r₂ = ρ sinβ₂, φ₂ = π/2 − θ − β₂; on a plane, φ₂ = π/2 − θ. For a given
//! β₁ the two unknowns (β₂ or r₂, P) solve C₂ = C₁ and the volume
//! V = π∫r²dz − caps (cap of height R(1 − cosβ) = 2R sin²(β/2)); the gap follows as
//! H = Δz − R₁(1 − cosβ₁) − R₂(1 − cosβ₂). The fixed-volume family H(β₁) rises from H = 0 at
//! contact to a fold at the rupture distance (the largest H with a solution) and comes back on
//! the thin-neck (unstable) branch; forces are taken on the thick-neck branch between the fold and
//! contact.
//!
//! Symmetry breaking (equal spheres): on the symmetric family the raw tangent ∇f₁ × ∇f₂ of the
//! 2×3 system is λ·t_sym, t_sym the symmetric direction; λ changes sign where a branch of
//! asymmetric bridges (liquid shifted towards one sphere, β₂ ≠ β₁) crosses. The crossing is
//! located by regula falsi along the traced step on the symmetric curve (β₂ = β₁ imposed, which
//! is regular there, unlike the full system), and a step of 1e-3 along the asymmetric null
//! direction tells whether that branch bends back to smaller gaps on both sides (subcritical: no
//! stable bridge beyond, so this branch point is the rupture distance) or not (then the fold
//! stays the rupture). A sign change of λ that cannot be refined is skipped (near 90° − β the
//! symmetric bridge passes through an exact cylinder, where λ can flip without a crossing).
//! Measured (V/R³ = 1e-4 … 0.1): first at 30° (0.1 % below the symmetric fold at V/R³ = 0.1),
//! then 2–3 % below it at 40°, 6–8 % at 50°, 11–15 % at 60°, 18–20 % at 70° and 26–27 % at 80°;
//! a 1° scan over V/R³ = 1e-6 … 0.3 × 35–120° locates it everywhere except V/R³ = 0.1 at 78°
//! (the fold is reported there, an upper bound) and refuses none.
//! Where the trace stalls beyond a located branch point (the largest bridges at large angles),
//! the family is kept with the branch point as its rupture and the fold unlocated
//! ([`Family::fold_located`]). Independent check:
//! spheres with R₂/R₁ = 1.001 (the unfolded pitchfork) fold within 0.2 % of it. Unequal spheres
//! trace with steps that may not reverse the raw tangent, so that a near-equal pair follows its
//! own fold instead of jumping to the far symmetric one (R₂/R₁ = 1.001 folds within 0.15 % of
//! the equal-sphere branch point for V/R³ = 1e-3 … 0.1 up to 77°); where that stalls, the plain
//! trace is used, and where that fails too (a few families at θ ≥ 74°, and R₂/R₁ = 1.001 at
//! V/R³ = 0.1, 61°) the error is typed. Closer to symmetry (asymmetry a = 1 − R₁/R₂ or
//! |θ₂ − θ₁| below 1e-2) steps alone did not keep the trace on its branch (a = 1e-9 … 1e-4 at
//! 40–80° reported the far symmetric fold, 1.5–40 % too far); such a pair, when its symmetric
//! counterpart ruptures at a branch point H_bp, is traced without jumps under the gap limit
//! H_bp (1 + 3a) (`near_symmetry`), and folds below H_bp by 1.3–5.4 a^{2/3}, located to 3e-7 as
//! a → 0 (`tests/young_laplace_near_equal.rs`). Its trace costs the counterpart's trace too.
//! The pressure unknown is scaled by its contact estimate; where that is near 0 (θ + β₁ near
//! 90°) every step is a tiny change of P and the trace can stall, so a failed trace is tried
//! once more with the scale floored at 0.1/β₁, and a contact homotopy in θ that fails in
//! steps of 2.5° once more in steps of 1° (`tests/young_laplace_batch_rows.rs`).
//!
//! Domain: meridians with cosφ > 0 throughout (no overhang); contact angles up to 150°, one per
//! solid (a wetting sphere on a non-wetting plane or sphere: tested against the ODE). Above
//! 90° the bridge bulges, pulls less and at contact pushes (C < 0, F → 2πγR* cosθ as V → 0:
//! tested), and equal spheres break symmetry well before the fold (a 1.001 pair folds within
//! 0.3 % of that branch point: tested). Measured trouble spot: the symmetric bridge of equal
//! spheres passes through an exact cylinder at β = 90° − θ (neck and bulge on both contact
//! lines at once; the height is ill-conditioned in (β₁, β₂, P) there), where the trace can
//! stall — beyond the branch point, which is the rupture, so the family is kept with its fold
//! unlocated. A bridge asked at a gap inside a long traced step is accepted only at that gap
//! (within 1e-10); where the corrector from the step's ends misses it (next to the cylinder
//! near 80°, close to contact) the step is walked in short sub-steps, and a gap no sub-step
//! reaches is a typed error ([`TracedFamily::at_gap`]). Unequal spheres and the plane trace
//! through 80–100° (1 of 315 families of a scan over R₂/R₁ = 2, 4, plane × V/R³ = 1e-6 … 1e-2
//! refused with a typed error, none silently wrong).
//!
//! An independent point needs no trace where the committed seed table covers it
//! ([`solve_seeded_at_gap`], [`young_laplace_seeds`](super::young_laplace_seeds)): Newton at
//! the gap from the table's seed, kept only if the fixed-gap determinant (and, for equal spheres,
//! the symmetric determinant and λ) certify the stable bridge; beyond 0.95 of the estimated
//! rupture gap the fold (or the equal spheres' branch point) is located first. Measured over
//! 20 000 random points: 97 % served, forces within 5e-13 of the trace, ruptures within 3e-10.
//!
//! # References
//! Physics.md §2.7; F. M. Orr, L. E. Scriven, A. P. Rivas, J. Fluid Mech. 67 (1975) 723;
//! G. Lian, C. Thornton, M. J. Adams, J. Colloid Interface Sci. 161 (1993) 138;
//! C. D. Willett et al., Langmuir 16 (2000) 9396.

mod bifurcation;
mod continuation;
mod corrector;
mod linear_algebra;
mod meridian_quadrature;
mod near_symmetry;
mod problem;
mod seeded;
mod trace;
mod traced_family;

pub use continuation::{Family, solve_contact, solve_family, solve_family_with_order};
pub(crate) use meridian_quadrature::{cap_height, cap_volume, meridian, outside};
pub use problem::YoungLaplaceState;
pub use seeded::{SeededPoint, solve_at_gap, solve_seeded_at_gap};
pub use traced_family::TracedFamily;

use bifurcation::*;
use continuation::*;
use corrector::*;
use linear_algebra::*;
use meridian_quadrature::*;
use near_symmetry::*;
use problem::*;
use seeded::*;
use trace::*;

use crate::angle::ContactAngle;
use crate::capillary::{Bridge, CapillaryForce, CapillaryModel, LastBridge, check_separation};
use crate::error::{ForceError, Result};
use crate::numeric::gauss_legendre::GaussLegendre;
use core::f64::consts::PI;

/// The exact solver as a [`CapillaryModel`] (`young-laplace`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct YoungLaplace;

impl CapillaryModel for YoungLaplace {
    fn name(&self) -> &'static str {
        "young-laplace"
    }

    /// The rupture distance: located from the seed table where it serves the bridge (the same
    /// fold or branch point that [`Self::force`] uses, so a force at this distance is that of
    /// the last stable bridge), else from the traced family.
    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64> {
        let problem = Problem::new(bridge)?;
        if let Some(r) =
            table_seed(&problem).and_then(|seed| kept_seeded_rupture(bridge, &problem, &seed))
        {
            return Ok(r.gap * problem.r1_m);
        }
        with_family(bridge, |t| Ok(t.rupture_distance_m()))
    }

    /// The force at one gap: solved at that gap from the seed table without a trace where the
    /// table covers the bridge ([`solve_seeded_at_gap`]; beyond 0.95 of the estimated rupture
    /// gap after locating the fold or branch point, the one [`Self::rupture_distance_m`]
    /// returns); elsewhere (or where a seeded solution fails its certificate) from the bridge's
    /// traced family, kept for the next call. The route depends
    /// only on (bridge, gap), never on earlier calls, so the same inputs give the same bits (the
    /// two routes agree to ~1e-11; a profile of many gaps is cheaper through
    /// [`TracedFamily::force_n`]).
    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce> {
        let h = check_separation(separation_m)?;
        let to_force = |r1_m: f64, s: YoungLaplaceState| {
            Ok(CapillaryForce {
                force_n: crate::error::check::finite_result(
                    "young-laplace",
                    2.0 * PI * bridge.surface_tension_n_m() * r1_m * s.first_integral,
                )?,
                half_filling_angle_rad: s.beta1_rad,
                ruptured: false,
            })
        };
        match seeded_point(bridge, h)? {
            Some((r1_m, SeededPoint::Stable(s))) => return to_force(r1_m, s),
            Some((_, SeededPoint::Ruptured { .. })) => return Ok(CapillaryForce::RUPTURED),
            None => {}
        }
        with_family(bridge, |t| match t.at_gap(h)? {
            None => Ok(CapillaryForce::RUPTURED),
            Some(s) => to_force(t.family().r1_m, s),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Geometry;

    fn traced(r2: f64, volume: f64, deg: f64) -> (Problem, TracedFamily) {
        let b = Bridge::new(
            Geometry::sphere_sphere(1.0, r2).unwrap(),
            volume,
            ContactAngle::from_degrees(deg).unwrap(),
            1.0,
        )
        .unwrap();
        (Problem::new(&b).unwrap(), TracedFamily::new(&b).unwrap())
    }

    fn unknowns(s: &YoungLaplaceState) -> [f64; 3] {
        [s.beta1_rad, s.second, s.pressure]
    }

    /// The certificate tells the traced (stable) bridge from the other solutions at the same
    /// gap that Newton's method converges to: the thin-neck bridge beyond the fold, and the
    /// symmetric bridge between the branch point and the fold.
    #[test]
    fn the_certificate_refuses_the_thin_neck_and_the_symmetric_bridge_beyond_the_branch_point() {
        // Unequal spheres: the thin-neck bridge at 0.95 of the fold, seeded by reflecting the
        // thick-neck one through the fold.
        let (problem, family) = traced(2.0, 1e-3, 20.0);
        let fold = family.family().fold;
        let gap = 0.95 * fold.gap;
        let thick = family.at_gap(gap).unwrap().unwrap();
        let mirror = [0, 1, 2].map(|k| 2.0 * unknowns(&fold)[k] - unknowns(&thick)[k]);
        let (thin, (d_thin, _, _)) = newton_at_gap(&problem, gap, mirror).unwrap();
        assert!(
            thin.first_integral < 0.99 * thick.first_integral,
            "{thin:?}"
        );
        assert!(d_thin > 0.0);
        assert!(solve_seeded(&problem, gap, mirror).is_none());
        let kept = solve_seeded(&problem, gap, unknowns(&thick)).unwrap();
        assert!((kept.first_integral / thick.first_integral - 1.0).abs() < 1e-10);

        // Equal spheres at 60°: the symmetric bridge half way between branch point and fold.
        let (problem, family) = traced(1.0, 1e-3, 60.0);
        let (bp, fold) = (family.family().branch_point.unwrap(), family.family().fold);
        let gap = 0.5 * (bp.gap + fold.gap);
        let (beyond, (d, _, _)) = newton_at_gap(&problem, gap, unknowns(&bp)).unwrap();
        assert!(
            (beyond.second / beyond.beta1_rad - 1.0).abs() < 1e-6,
            "{beyond:?}"
        );
        assert!(d > 0.0);
        assert!(solve_seeded(&problem, gap, unknowns(&bp)).is_none());
        // Seeded from the fold, Newton finds the thin-neck symmetric bridge beyond it: D has
        // the stable sign again (two unstable modes), the symmetric tests refuse it.
        let (thin, (d_thin, lambda, s)) = newton_at_gap(&problem, gap, unknowns(&fold)).unwrap();
        assert!(
            thin.first_integral < 0.95 * beyond.first_integral,
            "{thin:?}"
        );
        assert!(d_thin < 0.0 && !(s > 0.0 && lambda < 0.0));
        assert!(solve_seeded(&problem, gap, unknowns(&fold)).is_none());
        let below = family.at_gap(0.9 * bp.gap).unwrap().unwrap();
        let kept = solve_seeded(&problem, 0.9 * bp.gap, unknowns(&bp)).unwrap();
        assert!((kept.first_integral / below.first_integral - 1.0).abs() < 1e-10);
    }

    /// The extended system finds the traced fold from a seed 1 % off, and refuses a fold far
    /// from the estimate: from 3 % off, the family R₂/R₁ = 10, V/R³ = 1e-6, 45° has Newton
    /// converge to another fold of the curve (at 0.67 of the rupture gap).
    #[test]
    fn the_fold_is_located_from_a_nearby_seed() {
        for (r2, v, deg) in [(2.0, 1e-3, 20.0), (10.0, 1e-6, 45.0), (1.0, 1e-4, 10.0)] {
            let (problem, family) = traced(r2, v, deg);
            let fold = family.family().fold;
            let seed = unknowns(&fold).map(|x| 1.01 * x);
            let found = locate_fold(&problem, seed, fold.gap).unwrap();
            assert!(
                (found.gap / fold.gap - 1.0).abs() < 1e-10,
                "{found:?} vs {fold:?}"
            );
            assert!((found.first_integral / fold.first_integral - 1.0).abs() < 1e-5);
            assert!(locate_fold(&problem, seed, 1.5 * fold.gap).is_none());
        }
        let (problem, family) = traced(10.0, 1e-6, 45.0);
        let fold = family.family().fold;
        assert!(locate_fold(&problem, unknowns(&fold).map(|x| 1.03 * x), fold.gap).is_none());
    }

    /// The symmetric extended system finds the traced branch point (to the noise of λ) from a
    /// seed 1 % off, for equal spheres from 35° to 80°.
    #[test]
    fn the_branch_point_is_located_from_a_nearby_seed() {
        for (v, deg) in [
            (1e-6, 35.0),
            (1e-4, 50.0),
            (1e-3, 60.0),
            (1e-2, 60.0),
            (1e-4, 80.0),
        ] {
            let (problem, family) = traced(1.0, v, deg);
            let bp = family.family().branch_point.unwrap();
            let seed = unknowns(&bp).map(|x| 1.01 * x);
            let found = locate_branch_point(&problem, seed, bp.gap).unwrap();
            assert!(
                (found.gap / bp.gap - 1.0).abs() < 1e-9,
                "{found:?} vs {bp:?}"
            );
            assert!((found.beta1_rad / found.second - 1.0).abs() < 1e-14);
            assert!(locate_branch_point(&problem, seed, 1.5 * bp.gap).is_none());
        }
    }
}
