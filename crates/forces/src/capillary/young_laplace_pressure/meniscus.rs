//! One meniscus at fixed Laplace pressure: the residuals of a bridge at a filling angle, its
//! meridian pieces on each solid, volume, gap and force.

use super::*;

impl Meniscus {
    pub(super) fn plane(&self) -> bool {
        self.rho.is_infinite()
    }

    /// The bridge whose contact line on sphere 1 is at filling angle β₁.
    pub(super) fn state(&self, beta1: f64, gl: &GaussLegendre) -> Result<ConstantPressureState> {
        let (th, th2, p) = (self.theta, self.theta2, self.pressure);
        if !(beta1 > 0.0 && beta1 < PI) {
            return Err(outside("filling angle out of range"));
        }
        let r1 = beta1.sin();
        let (cos1, sin1) = (th.sin_plus(beta1), -th.cos_plus(beta1));
        let c = r1 * cos1 - 0.5 * p * r1 * r1;
        if !(c > 0.0) {
            return Err(outside(
                "no attractive bridge at this filling angle (C <= 0)",
            ));
        }
        let (second, r2, sin2, cap_h, cap_v) = if self.plane() {
            let d = th2.sin() * th2.sin() - 2.0 * p * c;
            if !(d >= 0.0) {
                return Err(outside("no contact line on the plane at this pressure"));
            }
            let r2 = 2.0 * c / (th2.sin() + d.sqrt());
            (r2, r2, th2.cos(), 0.0, 0.0)
        } else {
            let t2 = if self.rho == 1.0 && th == th2 {
                beta1
            } else {
                self.second_angle(c, beta1)?
            };
            (
                t2,
                self.rho * t2.sin(),
                th2.cos_plus(t2),
                cap_height(self.rho, t2),
                cap_volume(self.rho, t2),
            )
        };
        let (dz, vol, extremum) = meridian(c, p, r1, sin1, r2, sin2, gl)?;
        let state = ConstantPressureState {
            beta1_rad: beta1,
            second,
            first_integral: c,
            gap: dz - cap_height(1.0, beta1) - cap_h,
            neck_radius: extremum,
            volume: vol - cap_volume(1.0, beta1) - cap_v,
        };
        if state.gap.is_finite() && state.volume.is_finite() {
            Ok(state)
        } else {
            Err(outside("the meridian quadrature is not finite"))
        }
    }

    /// β₂ on sphere 2 (radius ρ): the first root from the axis of
    /// ρ sinβ₂ sin(θ₂ + β₂) − (P/2)ρ² sin²β₂ = C (negative at β₂ = 0).
    pub(super) fn second_angle(&self, c: f64, beta1: f64) -> Result<f64> {
        let (th, p, rho) = (self.theta2, self.pressure, self.rho);
        let g = |t: f64| {
            let r = rho * t.sin();
            r * th.sin_plus(t) - 0.5 * p * r * r - c
        };
        let guess = (beta1.sin() / rho).min(1.0).asin().max(1e-300);
        let top = PI - th.radians();
        let mut lo = guess * 1e-6;
        if !(g(lo) < 0.0) {
            return Err(outside("no contact line on sphere 2 at this pressure"));
        }
        let steps = 200;
        let ratio = (top / lo).powf(1.0 / steps as f64);
        for _ in 0..steps {
            let hi = (lo * ratio).min(top);
            if g(hi) >= 0.0 {
                return find_root_brent(
                    "young-laplace constant-pressure filling angle on sphere 2",
                    g,
                    lo,
                    hi,
                    1e-16 * hi,
                );
            }
            lo = hi;
        }
        Err(outside("no contact line on sphere 2 at this pressure"))
    }

    /// Contact (near `hint`, a filling angle on sphere 1, if given), fold and the thick-neck
    /// branch table.
    pub(super) fn trace(&self, hint: Option<f64>) -> Result<Traced> {
        let gl = GaussLegendre::order_20();
        let beta_c = self.contact_filling_angle(hint, gl)?;
        let mut contact = self.state(beta_c, gl)?;
        contact.gap = 0.0;
        let (mut branch, peak) = self.scan_branch(beta_c, gl);
        let fold = self.fold_on(&mut branch, peak, gl)?;
        Ok((contact, fold, branch))
    }

    /// β₁ of the contact solution (gap 0), near `hint` if given: bracketed, then Brent.
    fn contact_filling_angle(&self, hint: Option<f64>, gl: &GaussLegendre) -> Result<f64> {
        // Start: a meniscus of meridional radius 1/|P| in the wedge x²(1 + 1/ρ)/2.
        let beta_guess = if self.pressure < 0.0 {
            let x2 = 2.0 * (self.theta.cos() + self.theta2.cos())
                / (-self.pressure * (1.0 + 1.0 / self.rho));
            x2.sqrt().min(1.0).asin().min(1.2)
        } else {
            0.5
        };
        let gap_at = |b: f64| self.state(b, gl).map(|s| s.gap);
        let no_contact = || outside("no bridge at contact at this Laplace pressure");
        // Bracket the contact: from a filling angle with a bridge and a positive gap (found by
        // shrinking the guess), grow β₁ until the gap is no longer positive.
        let top = PI - self.theta.radians();
        let grow = |mut lo: f64| -> Option<(f64, f64)> {
            loop {
                let next = (lo * 1.2).min(0.5 * (lo + top));
                match gap_at(next) {
                    Ok(g) if g <= 0.0 => return Some((lo, next)),
                    Ok(_) if next > lo * (1.0 + 1e-9) => lo = next,
                    _ => return None,
                }
            }
        };
        // Near the hint: the narrowest bracket with the gap positive below and not above.
        let near_hint = hint.and_then(|b| {
            [1e-9, 1e-7, 1e-5, 1e-3].into_iter().find_map(|d| {
                let (a, c) = (b * (1.0 - d), b * (1.0 + d));
                (gap_at(a).is_ok_and(|g| g > 0.0) && gap_at(c).is_ok_and(|g| g <= 0.0))
                    .then_some((a, c))
            })
        });
        let mut lo = beta_guess;
        while near_hint.is_none() && !gap_at(lo).is_ok_and(|g| g > 0.0) && lo > 1e-12 {
            lo /= 1.5;
        }
        let quick = near_hint.or_else(|| if lo > 1e-12 { grow(lo) } else { None });
        let (lo, hi) = match quick {
            Some(bracket) => bracket,
            None => {
                // Where bridges exist only on an interval of β₁ (positive pressures at large
                // angles): the first sign change of the gap between solvable neighbours on a
                // geometric grid over (1e-6, π − θ).
                let n = 120;
                let beta_at = |k: usize| 1e-6 * (0.999 * top / 1e-6).powf(k as f64 / n as f64);
                (0..n)
                    .map(|k| (beta_at(k), beta_at(k + 1)))
                    .find(|&(a, b)| {
                        gap_at(a).is_ok_and(|g| g > 0.0) && gap_at(b).is_ok_and(|g| g <= 0.0)
                    })
                    .ok_or_else(no_contact)?
            }
        };
        find_root_brent(
            "young-laplace constant-pressure contact",
            |b| gap_at(b).unwrap_or(f64::NAN),
            lo,
            hi,
            1e-15 * hi,
        )
    }

    /// The branch (β₁, gap) from contact towards β₁ → 0 until the gap stops rising, and the
    /// index of its last rising point when it did.
    fn scan_branch(&self, beta_c: f64, gl: &GaussLegendre) -> (Vec<(f64, f64)>, Option<usize>) {
        let gap_at = |b: f64| self.state(b, gl).map(|s| s.gap);
        // Scan towards β₁ → 0 on a geometric grid until the gap stops rising. Where no bridge
        // exists at the next point (families that live on a narrow window of β₁, e.g. large
        // bridges at positive pressure), or where the first step already passes the fold, the
        // step is cut by 4, down to 1e-9 in ln β₁.
        let full_step = SCAN_DEPTH.ln() / SCAN_POINTS as f64;
        let mut step = full_step;
        let mut branch = vec![(beta_c, 0.0)];
        let mut peak: Option<usize> = None;
        let mut beta = beta_c;
        for _ in 0..8 * SCAN_POINTS {
            if beta <= beta_c * SCAN_DEPTH {
                break;
            }
            let next = beta * step.exp();
            let last = branch.last().map_or(0.0, |&(_, g)| g);
            // No bridge there, or past the fold already in the first step (it lies closer to
            // contact): a shorter step.
            let Some(g) = gap_at(next)
                .ok()
                .filter(|&g| !(g < last && branch.len() == 1))
            else {
                step *= 0.25;
                if step.abs() < 1e-9 {
                    break;
                }
                continue;
            };
            branch.push((next, g));
            if g < last {
                peak = Some(branch.len() - 2);
                break;
            }
            beta = next;
            step = (2.0 * step).max(full_step);
        }
        (branch, peak)
    }

    /// The fold (the largest gap) of a scanned branch: golden section around its peak, or the
    /// end of the family when the gap rose to the scan depth; the branch is cut at the fold.
    fn fold_on(
        &self,
        branch: &mut Vec<(f64, f64)>,
        peak: Option<usize>,
        gl: &GaussLegendre,
    ) -> Result<ConstantPressureState> {
        let gap_at = |b: f64| self.state(b, gl).map(|s| s.gap);
        let k = peak.unwrap_or(branch.len() - 1);
        if peak.is_some() && k >= 1 {
            // Golden-section maximum of H on (β_{k+1}, β_{k−1}).
            let (mut a, mut b) = (branch[k + 1].0, branch[k - 1].0);
            let r = 0.5 * (5f64.sqrt() - 1.0);
            let (mut x1, mut x2) = (b - r * (b - a), a + r * (b - a));
            let (mut f1, mut f2) = (gap_at(x1)?, gap_at(x2)?);
            while b - a > 1e-13 * b {
                if f1 > f2 {
                    b = x2;
                    x2 = x1;
                    f2 = f1;
                    x1 = b - r * (b - a);
                    f1 = gap_at(x1)?;
                } else {
                    a = x1;
                    x1 = x2;
                    f1 = f2;
                    x2 = a + r * (b - a);
                    f2 = gap_at(x2)?;
                }
            }
            let best = if f1 > f2 { x1 } else { x2 };
            branch.truncate(k + 1);
            let s = self.state(best, gl)?;
            if s.gap > branch[k].1 {
                branch.push((best, s.gap));
                Ok(s)
            } else {
                self.state(branch[k].0, gl)
            }
        } else if k >= 1 {
            // No interior maximum down to the scan depth: the bridge thins out to nothing;
            // rupture where the solution family ends.
            branch.truncate(k + 1);
            self.state(branch[k].0, gl)
        } else {
            Err(ForceError::NotConverged {
                what: "young-laplace constant-pressure branch (no bridge beyond contact)",
                estimated_error: 1.0,
            })
        }
    }
}
