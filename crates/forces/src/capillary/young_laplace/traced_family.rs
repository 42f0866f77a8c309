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
        match best {
            Some((y, e)) => Ok(Some(state(tr.x(y), &e))),
            None => Ok(Some(state(tr.x(from.y), &tr.eval(from.y)?))),
        }
    }

    /// The force (N) at a gap for surface tension γ, 0 beyond rupture.
    pub fn force_n(&self, surface_tension_n_m: f64, separation_m: f64) -> Result<f64> {
        Ok(self.at_gap(separation_m)?.map_or(0.0, |s| {
            2.0 * PI * surface_tension_n_m * self.family.r1_m * s.first_integral
        }))
    }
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
