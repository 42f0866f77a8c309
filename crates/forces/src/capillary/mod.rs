//! Capillary (liquid-bridge) forces in the pendular regime.
//!
//! | model | module | boundary condition | geometries |
//! |---|---|---|---|
//! | Kelvin meniscus across a gap (Eq. 3-6) | [`kelvin_meniscus`] | constant Kelvin radius | sphere–plane, spheres |
//! | pressure difference (Eq. 3-7…3-21) | [`pressure_difference`] | constant volume or constant radius | sphere–plane, equal spheres |
//! | energy route, "rabinovich" (Eq. 4-1…4-21) | [`energy_route`] | constant volume | sphere–plane, unequal spheres |
//!
//! Every model is a value implementing [`CapillaryModel`] (force at a gap, rupture distance,
//! name), so work of separation ([`work`]), profiles and the strength models treat them alike.
//! Forces are positive when attractive and exactly 0 beyond rupture.

pub mod accuracy;
pub mod accuracy_measure;
pub mod auto;
pub mod droplet;
pub mod energy_route;
pub mod kelvin;
pub mod kelvin_meniscus;
pub mod model;
pub mod pressure_difference;
pub mod rupture;
pub mod soulie;
pub mod toroidal;
pub mod willett;
pub mod work;
pub mod young_laplace;
pub mod young_laplace_pressure;
pub mod young_laplace_seeds;
pub mod young_laplace_table;

use crate::angle::ContactAngle;
use crate::error::{ForceError, Result, check};
use crate::geometry::Geometry;

/// A pendular liquid bridge: the solids, the liquid and how much of it there is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bridge {
    geometry: Geometry,
    volume_m3: f64,
    contact_angle: ContactAngle,
    second_contact_angle: ContactAngle,
    surface_tension_n_m: f64,
    /// The small-bridge factors of the closed forms, decided once per bridge.
    small: SmallBridgeFactors,
}

/// Per-bridge factors of the small-bridge closed forms (energy route): with R_red = R
/// (sphere–plane) or R₁R₂/(R₁ + R₂) (spheres), c = V/(π R_red) (m²), s = 2V/(π R₁²) (m), R₁
/// the smaller radius, 4γV cos θ and 2πγR₁. Computed once in [`Bridge::new`]: a force
/// evaluation then needs no division by the geometry (`capillary/model_rabinovich` 36–38 →
/// 30 ns in one criterion run).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct SmallBridgeFactors {
    /// c = V/(π R_red) (m²).
    pub(crate) immersion_c_m2: f64,
    /// s = 2V/(π R₁²) (m): α² = s/q for q = H + √(H² + c).
    pub(crate) filling_scale_m: f64,
    /// 4γV cos θ (N m²), over q √(H² + c) the Laplace term.
    pub(crate) laplace_numerator_n_m2: f64,
    /// 2πγR₁ (N), times sin α sin(θ + α) the contact-line term.
    pub(crate) contact_line_n: f64,
    /// (1 + θ/2)³V(1 + 8ε) (m³): Lian's rupture distance cubed, with its rounding margin.
    pub(crate) lian_rupture_cube_m3: f64,
}

impl SmallBridgeFactors {
    fn new(geometry: Geometry, volume_m3: f64, angle: ContactAngle, gamma_n_m: f64) -> Self {
        let inverse_reduced_radius = match geometry {
            Geometry::SpherePlane { radius_m } => 1.0 / radius_m,
            Geometry::SphereSphere { r1_m, r2_m } => 1.0 / r1_m + 1.0 / r2_m,
        };
        let r1 = geometry.smaller_radius_m();
        Self {
            immersion_c_m2: volume_m3 / core::f64::consts::PI * inverse_reduced_radius,
            filling_scale_m: (2.0 * volume_m3 / core::f64::consts::PI) / (r1 * r1),
            laplace_numerator_n_m2: 4.0 * gamma_n_m * volume_m3 * angle.cos(),
            contact_line_n: 2.0 * core::f64::consts::PI * gamma_n_m * r1,
            lian_rupture_cube_m3: rupture::lian_rupture_cube_m3(volume_m3, angle),
        }
    }
}

impl Bridge {
    /// A validated bridge: volume ≥ 0 and finite, surface tension > 0 and finite.
    ///
    /// The contact angle is the same on both solids (see [`Bridge::with_second_contact_angle`]
    /// for one per solid). V = 0 is allowed: it is the limit of a
    /// vanishing bridge (the Derjaguin limit at H = 0, no force at H > 0).
    pub fn new(
        geometry: Geometry,
        volume_m3: f64,
        contact_angle: ContactAngle,
        surface_tension_n_m: f64,
    ) -> Result<Self> {
        let geometry = match geometry {
            Geometry::SpherePlane { radius_m } => Geometry::sphere_plane(radius_m)?,
            Geometry::SphereSphere { r1_m, r2_m } => Geometry::sphere_sphere(r1_m, r2_m)?,
        };
        let volume_m3 = check::non_negative("volume_m3", volume_m3)?;
        let surface_tension_n_m = check::positive("surface_tension_n_m", surface_tension_n_m)?;
        Ok(Self {
            geometry,
            volume_m3,
            contact_angle,
            second_contact_angle: contact_angle,
            surface_tension_n_m,
            small: SmallBridgeFactors::new(geometry, volume_m3, contact_angle, surface_tension_n_m),
        })
    }

    /// The same bridge with `angle` on the second solid of its geometry (`r2_m`, or the plane
    /// of a sphere–plane pair); [`Bridge::contact_angle`] stays on the first. Only the exact
    /// solvers (`young-laplace`, `young-laplace-constant-pressure`) take one angle per solid;
    /// the closed forms refuse such a bridge with a typed error.
    ///
    /// ```
    /// # use cohesion_forces::{Bridge, CapillaryModel, ContactAngle, Geometry};
    /// # use cohesion_forces::capillary::model::CapillaryModelKind;
    /// let b = Bridge::new(Geometry::sphere_plane(1.0)?, 1e-4, ContactAngle::from_degrees(20.0)?, 1.0)?
    ///     .with_second_contact_angle(ContactAngle::from_degrees(60.0)?);
    /// assert!(CapillaryModelKind::YoungLaplace.force(&b, 0.0)?.force_n > 0.0);
    /// assert!(CapillaryModelKind::Rabinovich.force(&b, 0.0).is_err());
    /// # Ok::<(), cohesion_forces::ForceError>(())
    /// ```
    pub fn with_second_contact_angle(self, angle: ContactAngle) -> Self {
        Self {
            second_contact_angle: angle,
            ..self
        }
    }

    /// Contact angle on the second solid (the same as [`Bridge::contact_angle`] unless set by
    /// [`Bridge::with_second_contact_angle`]).
    pub fn second_contact_angle(&self) -> ContactAngle {
        self.second_contact_angle
    }

    /// Whether both solids have the same contact angle.
    pub fn has_one_contact_angle(&self) -> bool {
        self.second_contact_angle == self.contact_angle
    }

    /// `Ok` for a bridge with one contact angle, else the typed error of a closed form `model`
    /// that takes only one.
    pub(crate) fn require_one_contact_angle(&self, model: &'static str) -> Result<()> {
        if self.has_one_contact_angle() {
            Ok(())
        } else {
            // Degrees to 1e-9 (an angle set as 60° reads back as 59.99999999999999°).
            let deg = |a: ContactAngle| (a.degrees() * 1e9).round() / 1e9;
            Err(ForceError::OutsideDomain {
                model,
                reason: format!(
                    "the contact angles differ on the two solids ({}° and {}°): only young-laplace and young-laplace-constant-pressure take one angle per solid",
                    deg(self.contact_angle),
                    deg(self.second_contact_angle)
                ),
            })
        }
    }

    /// The solids.
    pub fn geometry(&self) -> Geometry {
        self.geometry
    }

    /// Liquid volume (m³).
    pub fn volume_m3(&self) -> f64 {
        self.volume_m3
    }

    /// Contact angle on the (first) solid.
    pub fn contact_angle(&self) -> ContactAngle {
        self.contact_angle
    }

    /// The small-bridge factors of the closed forms.
    pub(crate) fn small_bridge_factors(&self) -> SmallBridgeFactors {
        self.small
    }

    /// Whether a gap (≥ 0) lies beyond Lian's rupture distance (1 + θ/2)V^{1/3} of this bridge,
    /// compared as cubes with the cube the bridge keeps (`rupture::beyond_lian_rupture`).
    pub(crate) fn beyond_lian_rupture(&self, separation_m: f64) -> bool {
        rupture::beyond_lian_cube(
            self.small.lian_rupture_cube_m3,
            self.volume_m3,
            separation_m,
        )
    }

    /// Surface tension γ (N/m).
    pub fn surface_tension_n_m(&self) -> f64 {
        self.surface_tension_n_m
    }

    /// The contact force of a vanishing bridge (H = 0, V → 0), the Derjaguin limit every
    /// constant-volume model must reach.
    ///
    /// # Formula
    ///
    /// F₀ = 2π γ R* cos θ, with R* = 2R₁R₂/(R₁+R₂) the harmonic radius (R* = 2R for
    /// sphere–plane, so F₀ = 4πγR cos θ; R* = R for equal spheres). Valid for a pendular bridge
    /// whose half-filling angle tends to 0. With an angle on each solid, cos θ is their mean
    /// (cos θ₁ + cos θ₂)/2 (the Laplace pressure of the thin meniscus; physics.md §2.2).
    ///
    /// # References
    ///
    /// Israelachvili, *Intermolecular and Surface Forces*, 3rd ed. (2011), ch. 17 (capillary adhesion);
    /// Esayanur (2005), Eq. 3-6 at H = 0 and the Derjaguin limit of Eq. 4-15…4-21
    /// (physics.md §2.2, §2.5).
    ///
    /// ```
    /// use cohesion_forces::angle::ContactAngle;
    /// use cohesion_forces::capillary::Bridge;
    /// use cohesion_forces::geometry::Geometry;
    /// let plane = Bridge::new(Geometry::sphere_plane(1e-6)?, 0.0, ContactAngle::from_degrees(0.0)?, 0.072)?;
    /// let f = plane.derjaguin_contact_force_n();
    /// assert!((f / (4.0 * std::f64::consts::PI * 0.072 * 1e-6) - 1.0).abs() < 1e-15);
    /// # Ok::<(), cohesion_forces::error::ForceError>(())
    /// ```
    pub fn derjaguin_contact_force_n(&self) -> f64 {
        2.0 * core::f64::consts::PI
            * self.surface_tension_n_m
            * self.geometry.harmonic_radius_m()
            * 0.5
            * (self.contact_angle.cos() + self.second_contact_angle.cos())
    }
}

/// Force of a bridge at one separation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CapillaryForce {
    /// Force (N), positive when attractive; exactly 0 beyond rupture.
    pub force_n: f64,
    /// Half-filling angle α on the (smaller) sphere (rad); 0 beyond rupture.
    pub half_filling_angle_rad: f64,
    /// True when the separation is beyond the model's rupture distance.
    pub ruptured: bool,
}

impl CapillaryForce {
    /// The state beyond rupture.
    pub const RUPTURED: Self = Self {
        force_n: 0.0,
        half_filling_angle_rad: 0.0,
        ruptured: true,
    };
}

/// A capillary force law: what the accuracy report, work of separation and PERC call.
pub trait CapillaryModel {
    /// The model's name as used on the command line.
    fn name(&self) -> &'static str;

    /// Largest separation at which the bridge exists (m).
    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64>;

    /// Force at `separation_m` ≥ 0; 0 (and `ruptured`) beyond the rupture distance.
    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce>;
}

/// The solution of the last bridge asked for on a thread (one slot per caller thread; the forces
/// crate has no threads of its own): a profile, a work-of-separation integral or a batch of rows
/// on one bridge solves it once.
pub(crate) struct LastBridge<T>(std::cell::RefCell<Option<(Bridge, std::rc::Rc<T>)>>);

impl<T> LastBridge<T> {
    /// An empty slot (for a `thread_local!`).
    pub(crate) const fn new() -> Self {
        Self(std::cell::RefCell::new(None))
    }

    /// The solution for `bridge`: the kept one if it is for the same bridge, else `solve`'s
    /// (which then replaces it).
    pub(crate) fn get_or_solve(
        &self,
        bridge: &Bridge,
        solve: impl FnOnce(&Bridge) -> Result<T>,
    ) -> Result<std::rc::Rc<T>> {
        let kept = self
            .0
            .borrow()
            .as_ref()
            .filter(|(b, _)| b == bridge)
            .map(|(_, t)| t.clone());
        match kept {
            Some(t) => Ok(t),
            None => {
                let t = std::rc::Rc::new(solve(bridge)?);
                *self.0.borrow_mut() = Some((*bridge, t.clone()));
                Ok(t)
            }
        }
    }
}

/// Validates a separation for capillary laws: finite and ≥ 0 (H = 0 is contact).
pub(crate) fn check_separation(separation_m: f64) -> Result<f64> {
    check::non_negative("separation_m", separation_m)
}
