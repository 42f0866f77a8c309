//! Tracing a constant-pressure family: contact, the scan to the fold, the thick-neck branch,
//! and the bridge at any gap along it.

use super::*;

impl ConstantPressureFamily {
    /// The family at dimensionless Laplace pressure `pressure` = Δp R₁/γ (R₁ the smaller
    /// radius; negative for concave menisci).
    pub fn new(geometry: Geometry, contact_angle: ContactAngle, pressure: f64) -> Result<Self> {
        Self::with_angles(geometry, contact_angle, contact_angle, pressure)
    }

    /// [`Self::new`] with `first` the contact angle on the first solid of `geometry` (`r1_m`, or
    /// the sphere of a sphere–plane pair) and `second` on the other one; both below 90°.
    ///
    /// In the Derjaguin limit the force tends to 2πγR*((cosθ₁ + cosθ₂)/2 − H/(2|r_K|)), with
    /// rupture at |r_K|(cosθ₁ + cosθ₂): the "mean cosine" of physics.md §2.2 (tested).
    pub fn with_angles(
        geometry: Geometry,
        first: ContactAngle,
        second: ContactAngle,
        pressure: f64,
    ) -> Result<Self> {
        Self::traced(geometry, first, second, pressure, None)
    }

    /// The family, its contact searched near the filling angle `contact_hint` on sphere 1 if
    /// one is known.
    pub(super) fn traced(
        geometry: Geometry,
        first: ContactAngle,
        second: ContactAngle,
        pressure: f64,
        contact_hint: Option<f64>,
    ) -> Result<Self> {
        let pressure = non_zero("laplace_pressure", pressure)?;
        if !(first.cos() > 0.0 && second.cos() > 0.0) {
            return Err(outside(
                "contact angle >= 90 degrees is not supported by the solver yet",
            ));
        }
        let (r1_m, r2_m, swapped) = geometry.smaller_first();
        let (theta, theta2) = if swapped {
            (second, first)
        } else {
            (first, second)
        };
        let rho = r2_m / r1_m;
        let meniscus = Meniscus {
            r1_m,
            rho,
            theta,
            theta2,
            pressure,
        };
        let (contact, fold, branch) = meniscus.trace(contact_hint)?;
        Ok(Self {
            meniscus,
            contact,
            fold,
            branch,
        })
    }

    /// The family of a condensate at Kelvin radius `kelvin_radius_m` (negative: concave, as
    /// [`super::kelvin::kelvin_radius_m`] returns it): P = R₁/r_K.
    pub fn from_kelvin_radius(
        geometry: Geometry,
        contact_angle: ContactAngle,
        kelvin_radius_m: f64,
    ) -> Result<Self> {
        Self::from_kelvin_radius_with_angles(
            geometry,
            contact_angle,
            contact_angle,
            kelvin_radius_m,
        )
    }

    /// [`Self::from_kelvin_radius`] with a contact angle on each solid (see [`Self::with_angles`]).
    pub fn from_kelvin_radius_with_angles(
        geometry: Geometry,
        first: ContactAngle,
        second: ContactAngle,
        kelvin_radius_m: f64,
    ) -> Result<Self> {
        let r = non_zero("kelvin_radius_m", kelvin_radius_m)?;
        Self::with_angles(geometry, first, second, geometry.smaller_radius_m() / r)
    }

    /// The family through the exact fixed-volume bridge of `bridge` at contact: the same liquid
    /// at H = 0, then held at that Laplace pressure as the gap opens.
    ///
    /// The contact is searched near the fixed-volume bridge's filling angle: at positive
    /// pressures (large bridges at large angles) the gap of the constant-pressure bridges
    /// against β₁ can dip to zero in a window too narrow for a scan to find.
    pub fn through_contact(bridge: &Bridge) -> Result<Self> {
        let contact = solve_contact(bridge)?;
        // Both solvers put sphere 1 on the smaller radius.
        let hint = Some(contact.beta1_rad);
        Self::traced(
            bridge.geometry(),
            bridge.contact_angle(),
            bridge.second_contact_angle(),
            contact.pressure,
            hint,
        )
    }

    /// P = Δp R₁/γ.
    pub fn pressure(&self) -> f64 {
        self.meniscus.pressure
    }

    /// The bridge at contact (H = 0).
    pub fn contact(&self) -> &ConstantPressureState {
        &self.contact
    }

    /// The bridge at the fold (rupture).
    pub fn fold(&self) -> &ConstantPressureState {
        &self.fold
    }

    /// R₁ (m), the unit of the dimensionless lengths.
    pub fn r1_m(&self) -> f64 {
        self.meniscus.r1_m
    }

    /// Rupture distance (m): the largest gap with a bridge.
    pub fn rupture_distance_m(&self) -> f64 {
        self.fold.gap * self.meniscus.r1_m
    }

    /// The thick-neck bridge at a gap (m), or `None` beyond rupture.
    pub fn at_gap(&self, separation_m: f64) -> Result<Option<ConstantPressureState>> {
        let h = check_separation(separation_m)? / self.meniscus.r1_m;
        if h > self.fold.gap {
            return Ok(None);
        }
        if h == 0.0 {
            return Ok(Some(self.contact));
        }
        if h == self.fold.gap {
            return Ok(Some(self.fold));
        }
        // The branch table brackets h between neighbours (gap rises as β₁ falls).
        let k = self
            .branch
            .iter()
            .position(|&(_, g)| g >= h)
            .unwrap_or(self.branch.len() - 1)
            .max(1);
        let (hi, lo) = (self.branch[k - 1].0, self.branch[k].0);
        let gl = GaussLegendre::order_20();
        let beta = find_root_brent(
            "young-laplace constant-pressure filling angle",
            |b| self.meniscus.state(b, gl).map_or(f64::NAN, |s| s.gap - h),
            lo,
            hi,
            1e-15 * hi,
        )?;
        self.meniscus.state(beta, gl).map(Some)
    }

    /// The force (N) at a gap for surface tension γ (attractive positive), 0 beyond rupture.
    pub fn force_n(&self, surface_tension_n_m: f64, separation_m: f64) -> Result<f64> {
        let gamma = check::positive("surface_tension_n_m", surface_tension_n_m)?;
        Ok(self.at_gap(separation_m)?.map_or(0.0, |s| {
            2.0 * PI * gamma * self.meniscus.r1_m * s.first_integral
        }))
    }

    /// Work (J) to pull the bridge from `from_separation_m` to rupture, ∫F dH (0 when it starts
    /// beyond rupture).
    ///
    /// # Formula
    /// W = ∫_{H₀}^{H_rup} F dH with H = H_rup − (H_rup − H₀)s², so that the square-root rise of F
    /// just before the fold is smooth in s (adaptive Gauss–Kronrod, relative tolerance 1e-9).
    ///
    /// # References
    /// As the family (module documentation); seed Eq. 3-6 integrated is its Derjaguin limit.
    ///
    /// ```
    /// # use cohesion_forces::{ContactAngle, Geometry};
    /// # use cohesion_forces::capillary::young_laplace_pressure::ConstantPressureFamily;
    /// # use cohesion_forces::capillary::kelvin_meniscus::kelvin_meniscus_work_j;
    /// let g = Geometry::sphere_plane(10e-6)?;
    /// let theta = ContactAngle::from_degrees(0.0)?;
    /// let f = ConstantPressureFamily::from_kelvin_radius(g, theta, -0.78e-9)?;
    /// let w = f.work_of_separation_j(0.0728, 0.0)?;
    /// // Eq. 3-6 integrated overestimates: its meniscus holds on too long.
    /// let w36 = kelvin_meniscus_work_j(g, 0.0728, theta, 0.78e-9, 0.0)?;
    /// assert!(w36 > w && w36 < 1.2 * w);
    /// # Ok::<(), cohesion_forces::ForceError>(())
    /// ```
    pub fn work_of_separation_j(
        &self,
        surface_tension_n_m: f64,
        from_separation_m: f64,
    ) -> Result<f64> {
        let gamma = check::positive("surface_tension_n_m", surface_tension_n_m)?;
        let h0 = check_separation(from_separation_m)?;
        let rupture = self.rupture_distance_m();
        if h0 >= rupture {
            return Ok(0.0);
        }
        let span = rupture - h0;
        let mut failure: Option<ForceError> = None;
        let integrand = |s: f64| {
            let h = (rupture - span * s * s).max(h0);
            match self.force_n(gamma, h) {
                Ok(f) => f * 2.0 * span * s,
                Err(e) => {
                    failure.get_or_insert(e);
                    0.0
                }
            }
        };
        let q = crate::numeric::quadrature::integrate(
            "young-laplace constant-pressure work of separation",
            integrand,
            0.0,
            1.0,
            0.0,
            1e-9,
        )?;
        match failure {
            Some(e) => Err(e),
            None => check::finite_result("young-laplace constant-pressure work", q.value),
        }
    }
}
