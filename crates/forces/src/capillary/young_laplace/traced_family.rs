//! A family traced once and kept: the force, state and rupture at any gap along it, for
//! profiles and repeated evaluations of one bridge.

use super::*;

/// A traced fixed-volume family, reusable for many gaps (profiles, accuracy maps).
pub struct TracedFamily {
    pub(crate) problem: Problem,
    pub(crate) family: Family,
    pub(crate) points: Vec<TracePoint>,
    pub(crate) scale: [f64; 3],
}

impl TracedFamily {
    /// Traces the family of `bridge` from contact to the rupture fold.
    pub fn new(bridge: &Bridge) -> Result<Self> {
        Self::from_problem(Problem::new(bridge)?)
    }

    /// Traces the family with the bridge's contact angle on the first solid of its geometry
    /// (`r1_m`, or the sphere of a sphere–plane pair) and `second` on the other one (`r2_m`, or
    /// the plane), each up to 150°. (A plane at 90° is the mirror plane of a bridge between
    /// equal spheres: the same contact force and half the fold, tested to 1e-8.)
    ///
    /// ```
    /// # use cohesion_forces::{Bridge, ContactAngle, Geometry};
    /// # use cohesion_forces::capillary::young_laplace::TracedFamily;
    /// let (a20, a40) = (ContactAngle::from_degrees(20.0)?, ContactAngle::from_degrees(40.0)?);
    /// // The angles follow their solids when the radii are given the other way round.
    /// let one = Bridge::new(Geometry::sphere_sphere(1.0, 2.0)?, 1e-3, a20, 1.0)?;
    /// let other = Bridge::new(Geometry::sphere_sphere(2.0, 1.0)?, 1e-3, a40, 1.0)?;
    /// let (f, g) = (
    ///     TracedFamily::with_second_angle(&one, a40)?,
    ///     TracedFamily::with_second_angle(&other, a20)?,
    /// );
    /// assert_eq!(f.force_n(1.0, 0.02)?, g.force_n(1.0, 0.02)?);
    /// // Between a20 on both and a40 on both.
    /// let both20 = TracedFamily::new(&one)?.force_n(1.0, 0.0)?;
    /// let mixed = f.force_n(1.0, 0.0)?;
    /// assert!(mixed < both20);
    /// # Ok::<(), cohesion_forces::ForceError>(())
    /// ```
    pub fn with_second_angle(bridge: &Bridge, second: ContactAngle) -> Result<Self> {
        Self::from_problem(Problem::with_angles(bridge, second)?)
    }

    pub(crate) fn from_problem(problem: Problem) -> Result<Self> {
        let (family, points, scale) = trace(&problem, GaussLegendre::order_20())?;
        Ok(Self {
            problem,
            family,
            points,
            scale,
        })
    }

    /// Whether the certificate of the seeded solver applies to this family's stable part:
    /// the symmetric curve's determinant is positive at contact (equal spheres whose stable
    /// bridges do not pass the exact cylinder; always true of the other geometries' use).
    pub(crate) fn contact_orientation_is_regular(&self) -> bool {
        let (_, _, s) = stability_signs(self.scale, &self.points[0].jacobian);
        s > 0.0
    }

    /// The contact solution and the fold.
    pub fn family(&self) -> &Family {
        &self.family
    }

    /// Rupture distance (m): the branch point if the family has one, else the fold.
    pub fn rupture_distance_m(&self) -> f64 {
        self.family.rupture_gap() * self.family.r1_m
    }

    /// The thick-neck (stable) solution at a gap (m), or `None` beyond rupture.
    ///
    /// # Errors
    /// [`ForceError::NotConverged`] where no corrector reaches the gap (the answer is the bridge
    /// at that gap or an error, never a bridge at another gap).
    pub fn at_gap(&self, separation_m: f64) -> Result<Option<YoungLaplaceState>> {
        let target = separation_m / self.family.r1_m;
        if target > self.family.rupture_gap() {
            return Ok(None);
        }
        if target == 0.0 {
            return Ok(Some(self.family.contact));
        }
        let tr = Tracer {
            problem: &self.problem,
            gl: GaussLegendre::order_20(),
            scale: self.scale,
        };
        // The traced step that brackets the target.
        let points = &self.points;
        let k = points
            .iter()
            .position(|p| p.gap >= target)
            .unwrap_or(points.len() - 1)
            .max(1)
            - 1;
        let from = points[k];
        let to = points[k + 1];
        if k + 2 < points.len()
            && let Some(found) = gap_on_step(&tr, &from, &to, target)
        {
            return Ok(Some(found));
        }
        // The step that ends at the fold (or a direct solve that failed): regula falsi
        // (Illinois) on the arclength from its start, robust up to the fold, where dH/ds → 0.
        let best = illinois(
            (0.0, from.gap - target),
            (from.step_to_next, to.gap - target),
            100,
            |h| {
                let (y, e) = along_from_either_end(&tr, &from, &to, h)?;
                Ok((e.gap - target, (y, e)))
            },
            |g, width| g.abs() <= 1e-15 * target.max(1e-300) || width < 1e-15,
        )?;
        let scale = self.family.rupture_gap();
        if let Some((y, e)) = best.filter(|(_, e)| reaches(e.gap, target, scale)) {
            return Ok(Some(state(tr.x(y), &e)));
        }
        // Found by use (equal spheres, V/R₁³ = 10^−2.4 at 79.6°, the symmetric bridge near the
        // cylinder β₁ = 90° − θ): corrected from the ends of a long step, the points inside it
        // stuck at one gap over 4 % of H_rup and then jumped to another branch, and the last
        // iterate (at another gap) was returned as the answer, up to 3× off. Now the step is
        // walked in short sub-steps instead, and a gap no sub-step reaches is an error.
        walk_to_gap(&tr, &from, target, scale).map(Some)
    }

    /// The force (N) at a gap for surface tension γ, 0 beyond rupture.
    pub fn force_n(&self, surface_tension_n_m: f64, separation_m: f64) -> Result<f64> {
        Ok(self.at_gap(separation_m)?.map_or(0.0, |s| {
            2.0 * PI * surface_tension_n_m * self.family.r1_m * s.first_integral
        }))
    }
}

/// Gap residual, over the family's rupture gap, within which a solution is the bridge at the
/// gap asked. (Relative to the gap itself, 1e-10 refused 207 points of the `auto` region map a
/// millionth of the rupture gap from contact, which regula falsi stops short of that; the
/// force changes over gaps of order √V there, so 1e-10 of the rupture gap moves it by about
/// 1e-10 V^(−1/6) at most.)
const GAP_TOLERANCE: f64 = 1e-10;

/// Whether a solution's gap is the target gap, on a family of rupture gap `scale`.
fn reaches(gap: f64, target: f64, scale: f64) -> bool {
    (gap - target).abs() <= GAP_TOLERANCE * scale
}

/// Sub-steps per traced step of [`walk_to_gap`].
const SUBSTEPS: usize = 64;

/// The solution at gap `target` on the traced step from `from`, walked in [`SUBSTEPS`] short
/// sub-steps (each predicted along the chord of the last and corrected from it, so that no
/// corrector starts far from the curve), the sub-step that brackets the target refined by regula
/// falsi. A sub-step that moves the unknowns more than twice its length (a jump to another
/// branch), or a walk that never brackets the target within twice the step, is an error: never
/// a bridge at another gap.
fn walk_to_gap(
    tr: &Tracer<'_>,
    from: &TracePoint,
    target: f64,
    scale: f64,
) -> Result<YoungLaplaceState> {
    let h = from.step_to_next / SUBSTEPS as f64;
    let (mut y, mut gap, mut t) = (from.y, from.gap, from.tangent);
    let failed = |gap: f64| ForceError::NotConverged {
        what: "young-laplace bridge at a gap (walking its traced step)",
        estimated_error: ((gap - target) / scale).abs(),
    };
    for _ in 0..2 * SUBSTEPS {
        let (next, e) = step_along(tr, y, t, h, None)?;
        let d = [next[0] - y[0], next[1] - y[1], next[2] - y[2]];
        let moved = dot(d, d).sqrt();
        if !(moved > 0.0 && moved <= 2.0 * h) {
            return Err(failed(e.gap));
        }
        if (e.gap - target) * (gap - target) <= 0.0 {
            let (y0, t0) = (y, t);
            let best = illinois(
                (0.0, gap - target),
                (h, e.gap - target),
                100,
                |s| {
                    let (ys, es) = step_along(tr, y0, t0, s, None)?;
                    Ok((es.gap - target, (ys, es)))
                },
                |g, width| g.abs() <= 1e-15 * target || width < 1e-15,
            )?;
            return match best {
                Some((ys, es)) if reaches(es.gap, target, scale) => Ok(state(tr.x(ys), &es)),
                _ => Err(failed(e.gap)),
            };
        }
        t = [d[0] / moved, d[1] / moved, d[2] / moved];
        (y, gap) = (next, e.gap);
    }
    Err(failed(gap))
}

/// The point a distance `h` along the traced step from `from` to `to`: corrected from `from`,
/// or, where that corrector fails, from `to` (a distance h − step back along its tangent).
///
/// Found by use: on some large bridges near 80° (V/R₁³ ≈ 0.01–0.03) the corrector from the start
/// of a step the trace had accepted failed at one point inside it, so the whole family was
/// refused there; corrected from the step's other end the same point converges.
fn along_from_either_end(
    tr: &Tracer<'_>,
    from: &TracePoint,
    to: &TracePoint,
    h: f64,
) -> Result<([f64; 3], Eval)> {
    along(tr, from, h).or_else(|first| {
        patient_step_along(tr, to.y, to.tangent, h - from.step_to_next, &to.jacobian)
            .map_err(|_| first)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::angle::ContactAngle;
    use crate::geometry::Geometry;

    /// Equal spheres, V/R₁³ = 10^−2.4026 at 79.633°: the symmetric bridge passes the cylinder
    /// β₁ = 90° − θ at H ≈ 0.095 H_rup. Every gap of that stretch is the bridge at that gap (the
    /// answer's own gap equals the one asked), and the force and filling angle change smoothly
    /// and monotonically through it (before the walk, 4 % of H_rup answered one state at another
    /// gap and a few gaps a bridge of another branch, 3× off).
    #[test]
    fn gaps_next_to_the_cylinder_are_solved_at_their_own_gap() {
        let bridge = Bridge::new(
            Geometry::sphere_sphere(1.0, 1.0).unwrap(),
            10f64.powf(-2.4026310173434298),
            ContactAngle::from_degrees(79.6327782256773).unwrap(),
            1.0,
        )
        .unwrap();
        let family = TracedFamily::new(&bridge).unwrap();
        let rupture = family.rupture_distance_m();
        let states: Vec<YoungLaplaceState> = (0..=40)
            .map(|k| {
                let target = (0.094 + 0.00015 * f64::from(k)) * rupture;
                let s = family.at_gap(target).unwrap().unwrap();
                assert!(
                    (s.gap - target).abs() <= 1e-10 * rupture,
                    "{k}: {} vs {target}",
                    s.gap
                );
                s
            })
            .collect();
        for w in states.windows(3) {
            let (a, b, c) = (
                w[0].first_integral,
                w[1].first_integral,
                w[2].first_integral,
            );
            assert!(a < b && b < c, "force not increasing: {a} {b} {c}");
            assert!(w[0].beta1_rad > w[1].beta1_rad && w[1].beta1_rad > w[2].beta1_rad);
            // Smooth: the second difference is far below the first.
            assert!(
                (a - 2.0 * b + c).abs() < 1e-2 * (c - a).abs(),
                "{a} {b} {c}"
            );
        }
    }
}
