//! The coordinates in which the tabulated solutions are smooth.
//!
//! # Formula
//! **Contact angle.** Near θ = 0 the solutions depend on θ through θ + β (β the filling angle,
//! ∝ V^(1/4)): the rupture gap behaves like a + b√(θ² + β²), smooth but curved on the scale of β,
//! which is 0.3° at V/R₁³ = 1e-9. Towards 90° the force at contact tends to its pressure and
//! neck terms while cos θ → 0, so ln(C/cos θ) steepens like −ln(cos θ). The node coordinate
//! σ ∈ [0, 1] has a node density ∝ 1/√(θ² + b²) + 1/Θ + 1/(θ_s − θ):
//! σ(θ) = s(θ)/s(θ_max), s(θ) = asinh(θ/b) + θ/Θ − ln(1 − θ/θ_s), with b = [`ANGLE_SCALE`]·V^(1/4),
//! Θ = [`ANGLE_SPREAD`] rad and θ_s = [`ANGLE_SINGULAR_RAD`]: nodes a fraction of b apart near 0,
//! geometric up to Θ, uniform beyond, and geometric again towards 90° (the last node spacing
//! 1.8° instead of 2.9°, with 49 nodes instead of 41 so that the spacing near 0 is kept). At
//! 79° this cut the error by 30–300× (equal spheres at contact, V/R₁³ = 10^−2.5: 2.2e-3 →
//! 5.9e-5; at V/R₁³ = 1e-6 mid-gap 1.7e-4 → 6.3e-7).
//!
//! (The density term towards 90° was introduced when the table stored ln(C/cos θ), which is
//! singular there; the force coordinate below is not, and the nodes were kept.)
//!
//! **Force.** The stored quantity is q = asinh(C/s) with s = c_F V^(1/3)
//! ([`FORCE_SCALE`]): ln(2C/s) where C ≫ s (at contact C ≈ 2 cos θ, 2 000 s at V/R₁³ = 1e-9, so
//! that the relative error is what is interpolated), smooth through C = 0, where large bridges
//! near 90° push the spheres apart at contact (C < 0 at equal spheres for V/R₁³ ≳ 0.03 at 77°),
//! and near-linear at rupture (C ≈ 0.3 cos θ V^(1/3) there, about 0.3 s). ln(C/cos θ), stored
//! before, cannot hold C ≤ 0: 368 nodes (101 up to 80°) were refused, and queries next to them
//! declined.
//!
//! **Gap.** The force falls from contact over gaps of order √V (the immersion height of the
//! meniscus) and ends at a fold at H_rup ∝ V^(1/3), where H_rup − H ∝ (s − s*)² along the
//! family. With g = H/H_rup and ε = [`GAP_SCALE`]·V^(1/6) (the ratio of the two scales),
//! τ = ln(1 + g/ε)/ln(1 + 1/ε) stretches the contact region, and z = √(1 − τ) ∈ [0, 1] makes the
//! fold regular (τ is smooth and increasing through g = 1, so z ∝ √(1 − g) there): z = 1 at
//! contact, 0 at rupture. The node coordinate is ζ = arccos(1 − 2z)/π ∈ [0, 1]: z = (1 − cos πζ)/2
//! is even about both ends, so a function smooth in z (at rupture) and in τ = 1 − z² (at contact)
//! stays smooth in ζ, with nodes clustered at both ends.

use crate::numeric::root::find_root_brent;

/// ω = (1 − w)^(1/3) of w = R₁/R₂ ∈ [0, 1].
///
/// Equal spheres at large angles rupture at a subcritical symmetry-breaking branch point; a
/// pair with R₁/R₂ = 1 − δ is its imperfect version, whose fold lies below the branch point by
/// ∝ δ^(2/3): smooth in ω² = δ^(2/3), not in w. Where the fold is the rupture of the equal pair
/// too, the dependence is smooth in δ = ω³. w = 0 (the plane) is ω = 1 and w = 1 is ω = 0, both
/// exactly.
#[inline]
pub fn size_ratio_coordinate(w: f64) -> f64 {
    (1.0 - w).cbrt()
}

/// b/V^(1/4) (rad): about the filling angle at rupture.
pub const ANGLE_SCALE: f64 = 0.25;
/// Θ (rad): above it the angle nodes are uniform.
pub const ANGLE_SPREAD: f64 = 0.2;
/// θ_s (rad): 90°; the nodes close in towards it.
pub const ANGLE_SINGULAR_RAD: f64 = core::f64::consts::FRAC_PI_2;
/// Largest angle of the table (rad): 80°.
pub const THETA_MAX_RAD: f64 = 80.0 * core::f64::consts::PI / 180.0;
/// The angle coordinate of the last nodes: σ = 1 is 80°, and nodes beyond it (to about 84–86°,
/// depending on V) keep every stencil of a query up to 80° centred (one-sided stencils at the end
/// of the axis made the error at contact near 80° 10–100× that a few degrees lower).
pub const SIGMA_NODE_MAX: f64 = 1.0 + 3.0 / 48.0;
/// The bracket's upper end for nodes beyond 80° (rad): 89.5°.
pub const NODE_LIMIT_RAD: f64 = 89.5 * core::f64::consts::PI / 180.0;
/// ε/V^(1/6).
pub const GAP_SCALE: f64 = 1.0;
/// c_F: the force coordinate's scale over V^(1/3) (C at rupture is about 0.3 cos θ V^(1/3)).
/// Measured over the 640 regions below the last gap band (served at 1e-4 / within 1e-3;
/// geometric mean of the regions' largest errors): c_F = 0.1: 573 / 608; 0.3: 573 / 610,
/// 2.15e-6; 1: 575 / 611, 2.90e-6. ln(C/cos θ), which refused every node with C ≤ 0: 572 / 608,
/// 2.11e-6. Over the 144 regions at θ ≥ 50°, V/R₁³ ≥ 1e-5, c_F = 0.01, 0.1, 0.3, 1 served 132,
/// 133, 134, 136 at 1e-4, and a scale growing like V (s = c_F V^(1/3) + c V, c = 3, 10) 89 and
/// 47: the rupture side, where C is small, loses its ln-like resolution.
pub const FORCE_SCALE: f64 = 0.3;

/// The force coordinate at one volume (V/R₁³): q = asinh(C/s), s = c_F V^(1/3) (see the
/// module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ForceMap {
    scale: f64,
}

impl ForceMap {
    /// The map at volume V/R₁³ = `volume`.
    #[inline]
    pub fn new(volume: f64) -> Self {
        Self::from_cube_root(volume.cbrt())
    }

    /// The map at the volume whose cube root is `cbrt_volume` (for a caller that has it).
    #[inline]
    pub fn from_cube_root(cbrt_volume: f64) -> Self {
        Self {
            scale: FORCE_SCALE * cbrt_volume,
        }
    }

    /// q of the first integral C = F/(2πγR₁).
    #[inline]
    pub fn coordinate(&self, first_integral: f64) -> f64 {
        (first_integral / self.scale).asinh()
    }

    /// C of q.
    #[inline]
    pub fn first_integral(&self, q: f64) -> f64 {
        self.scale * q.sinh()
    }
}

/// The angle coordinate's scales at one volume (V/R₁³).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AngleMap {
    b: f64,
    total: f64,
}

impl AngleMap {
    /// The map at volume V/R₁³ = `volume`.
    #[inline]
    pub fn new(volume: f64) -> Self {
        let b = ANGLE_SCALE * volume.sqrt().sqrt();
        Self {
            b,
            total: Self::stretch(b, THETA_MAX_RAD),
        }
    }

    /// s(θ) = asinh(θ/b) + θ/Θ − ln(1 − θ/θ_s).
    #[inline]
    fn stretch(b: f64, theta_rad: f64) -> f64 {
        (theta_rad / b).asinh() + theta_rad / ANGLE_SPREAD
            - (-theta_rad / ANGLE_SINGULAR_RAD).ln_1p()
    }

    /// σ of θ (rad).
    #[inline]
    pub fn sigma(&self, theta_rad: f64) -> f64 {
        Self::stretch(self.b, theta_rad) / self.total
    }

    /// θ (rad) of σ, by Brent's method (a node computation, not on the query path): on
    /// [0, θ_max] for σ < 1, where σ(0) = 0 < σ and σ(θ_max) = 1 > σ bracket the root; θ_max
    /// itself for σ = 1; on [θ_max, [`NODE_LIMIT_RAD`]] for the nodes beyond it (σ ≤
    /// [`SIGMA_NODE_MAX`], which σ reaches before 89°).
    pub fn theta_rad(&self, sigma: f64) -> f64 {
        if sigma <= 0.0 {
            return 0.0;
        }
        let (lo, hi) = match sigma.partial_cmp(&1.0) {
            Some(core::cmp::Ordering::Less) => (0.0, THETA_MAX_RAD),
            Some(core::cmp::Ordering::Greater) => (THETA_MAX_RAD, NODE_LIMIT_RAD),
            _ => return THETA_MAX_RAD,
        };
        find_root_brent(
            "contact-angle node",
            |theta| self.sigma(theta) - sigma,
            lo,
            hi,
            0.0,
        )
        .unwrap_or(if sigma < 1.0 { THETA_MAX_RAD } else { hi })
    }
}

/// The gap coordinate's scale at one volume (V/R₁³).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GapMap {
    epsilon: f64,
    log_span: f64,
}

impl GapMap {
    /// The map at volume V/R₁³ = `volume`.
    #[inline]
    pub fn new(volume: f64) -> Self {
        let epsilon = GAP_SCALE * volume.sqrt().cbrt();
        Self {
            epsilon,
            log_span: (1.0 / epsilon).ln_1p(),
        }
    }

    /// ζ of g = H/H_rup ∈ [0, 1].
    #[inline]
    pub fn zeta(&self, g: f64) -> f64 {
        let z = (1.0 - (g / self.epsilon).ln_1p() / self.log_span)
            .max(0.0)
            .sqrt();
        (1.0 - 2.0 * z).clamp(-1.0, 1.0).acos() * core::f64::consts::FRAC_1_PI
    }

    /// g = H/H_rup of ζ ∈ [0, 1].
    pub fn gap_fraction(&self, zeta: f64) -> f64 {
        if zeta <= 0.0 {
            return 1.0;
        }
        if zeta >= 1.0 {
            return 0.0;
        }
        let z = 0.5 * (1.0 - (core::f64::consts::PI * zeta).cos());
        let tau = 1.0 - z * z;
        (self.epsilon * (tau * self.log_span).exp_m1()).min(1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_maps_invert_and_keep_their_ends() {
        for volume in [1e-9, 1e-5, 1e-1] {
            let a = AngleMap::new(volume);
            assert_eq!(a.sigma(0.0), 0.0);
            assert!((a.sigma(THETA_MAX_RAD) - 1.0).abs() < 1e-15);
            for s in [0.0, 0.01, 0.3, 0.77, 1.0, 1.03, SIGMA_NODE_MAX] {
                let th = a.theta_rad(s);
                assert!((a.sigma(th) - s).abs() < 1e-14, "{volume} {s} {th}");
            }
            let g = GapMap::new(volume);
            assert_eq!(g.zeta(0.0), 1.0);
            assert_eq!(g.zeta(1.0), 0.0);
            assert_eq!(g.gap_fraction(0.0), 1.0);
            assert_eq!(g.gap_fraction(1.0), 0.0);
            for z in [0.05, 0.5, 0.97] {
                assert!((g.zeta(g.gap_fraction(z)) - z).abs() < 1e-12);
            }
        }
    }
}
