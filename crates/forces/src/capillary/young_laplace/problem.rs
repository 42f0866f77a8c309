//! The problem of one bridge: unknowns (β₁, t₂, P), the residuals (volume and second contact), their evaluation, and the state a solution gives.

use super::*;

/// The dimensionless problem: R₁ = 1.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Problem {
    /// R₂/R₁ (∞ for a plane).
    pub(crate) rho: f64,
    /// Contact angle on sphere 1 (the smaller sphere).
    pub(crate) theta: ContactAngle,
    /// Contact angle on the second solid (sphere 2 or the plane).
    pub(crate) theta2: ContactAngle,
    /// V/R₁³.
    pub(crate) volume: f64,
    /// R₁ (m), to restore units.
    pub(crate) r1_m: f64,
}

/// One solution of the family at filling angle β₁.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct YoungLaplaceState {
    /// Filling angle on sphere 1 (rad).
    pub beta1_rad: f64,
    /// Filling angle on sphere 2 (rad); for a plane the contact radius over R₁ instead.
    pub second: f64,
    /// Dimensionless Laplace pressure P = Δp R₁/γ.
    pub pressure: f64,
    /// First integral C = F/(2πγR₁).
    pub first_integral: f64,
    /// Gap H/R₁.
    pub gap: f64,
    /// Neck (or bulge) radius over R₁ (the extremum of r; a contact radius if none).
    pub neck_radius: f64,
    /// Volume residual (V_computed − V)/V.
    pub volume_residual: f64,
}

impl Problem {
    pub(crate) fn new(bridge: &Bridge) -> Result<Self> {
        Self::with_angles(bridge, bridge.second_contact_angle())
    }

    /// The bridge's contact angle on the first solid of its geometry, `second` on the second.
    pub(crate) fn with_angles(bridge: &Bridge, second: ContactAngle) -> Result<Self> {
        let first = bridge.contact_angle();
        let (r1, r2, swapped) = bridge.geometry().smaller_first();
        let (theta, theta2) = if swapped {
            (second, first)
        } else {
            (first, second)
        };
        let rho = r2 / r1;
        let volume = bridge.volume_m3() / r1.powi(3);
        if !(volume > 0.0) {
            return Err(outside("the bridge has no volume"));
        }
        if !(first.degrees() <= MAX_CONTACT_ANGLE_DEG && second.degrees() <= MAX_CONTACT_ANGLE_DEG)
        {
            return Err(outside(
                "contact angles above 150 degrees are not supported (validated up to 150)",
            ));
        }
        Ok(Self {
            rho,
            theta,
            theta2,
            volume,
            r1_m: r1,
        })
    }

    /// Equal spheres with equal angles: the problem is mirror-symmetric.
    pub(crate) fn symmetric(&self) -> bool {
        self.rho == 1.0 && self.theta == self.theta2
    }

    pub(crate) fn plane(&self) -> bool {
        self.rho.is_infinite()
    }

    /// Residuals (scaled) of (t₂, P) at β₁, plus (gap, C, extremum, volume residual).
    pub(crate) fn residuals(
        &self,
        beta1: f64,
        t2: f64,
        p: f64,
        gl: &GaussLegendre,
    ) -> Result<([f64; 2], f64, f64, f64, f64)> {
        let (th, th2) = (self.theta, self.theta2);
        let r1 = beta1.sin();
        let (cos1, sin1) = (th.sin_plus(beta1), -th.cos_plus(beta1));
        let c = r1 * cos1 - 0.5 * p * r1 * r1;
        let (r2, cos2, sin2, h2, cap2) = if self.plane() {
            (t2, th2.sin(), th2.cos(), 0.0, 0.0)
        } else {
            (
                self.rho * t2.sin(),
                th2.sin_plus(t2),
                th2.cos_plus(t2),
                cap_height(self.rho, t2),
                cap_volume(self.rho, t2),
            )
        };
        if !(r2 > 0.0) || !(t2 < PI) {
            return Err(outside("second contact line out of range"));
        }
        let c2 = r2 * cos2 - 0.5 * p * r2 * r2;
        let (dz, vol, extremum) = meridian(c, p, r1, sin1, r2, sin2, gl)?;
        let v = vol - cap_volume(1.0, beta1) - cap2;
        let gap = dz - cap_height(1.0, beta1) - h2;
        let scale = r1.max(1e-300);
        Ok((
            [(c2 - c) / scale, (v - self.volume) / self.volume],
            gap,
            c,
            extremum,
            (v - self.volume) / self.volume,
        ))
    }

    /// Everything at x = (β₁, t₂, P): residuals (C₂ − C₁, volume) and the gap.
    pub(crate) fn eval(&self, x: [f64; 3], gl: &GaussLegendre) -> Result<Eval> {
        let (f, gap, c, extremum, volres) = self.residuals(x[0], x[1], x[2], gl)?;
        Ok(Eval {
            f,
            gap,
            c,
            extremum,
            volres,
        })
    }

    /// Small-bridge estimate of the contact (H = 0) solution.
    pub(crate) fn contact_guess(&self) -> [f64; 3] {
        let r_star = if self.plane() {
            2.0
        } else {
            2.0 * self.rho / (1.0 + self.rho)
        };
        let alpha = (2.0 * self.volume / (PI * r_star.powi(3))).sqrt().sqrt() * r_star;
        let beta1 = alpha.min(1.2);
        let x = beta1.sin();
        let t2 = if self.plane() {
            x
        } else {
            (x / self.rho).min(1.0).asin()
        };
        let h2 = if self.plane() {
            0.0
        } else {
            cap_height(self.rho, t2)
        };
        let gc = cap_height(1.0, beta1) + h2;
        let sum_cos = self.theta.cos_plus(beta1)
            + if self.plane() {
                self.theta2.cos()
            } else {
                self.theta2.cos_plus(t2)
            };
        let rho_m = gc / sum_cos.max(1e-3);
        let neck = (x - rho_m * (1.0 - self.theta.sin_plus(beta1))).max(0.3 * x);
        [beta1, t2, 1.0 / neck - 1.0 / rho_m]
    }
}

/// A state tried by the fold refinement: (y, its values, its arclength step, its Jacobian).
pub(crate) type FoldCandidate = ([f64; 3], Eval, f64, [[f64; 3]; 3]);

/// Values at one point of the (β₁, t₂, P) space.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Eval {
    pub(crate) f: [f64; 2],
    pub(crate) gap: f64,
    pub(crate) c: f64,
    pub(crate) extremum: f64,
    pub(crate) volres: f64,
}

pub(crate) fn state(x: [f64; 3], e: &Eval) -> YoungLaplaceState {
    YoungLaplaceState {
        beta1_rad: x[0],
        second: x[1],
        pressure: x[2],
        first_integral: e.c,
        gap: e.gap,
        neck_radius: e.extremum,
        volume_residual: e.volres,
    }
}
