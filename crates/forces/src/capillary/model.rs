//! Choosing a capillary model by name.

use super::energy_route::EnergyRoute;
use super::pressure_difference::{Boundary, PressureDifference};
use super::soulie::Soulie;
use super::toroidal::{Toroidal, ToroidalForce};
use super::willett::{Willett, WillettForm};
use super::young_laplace::YoungLaplace;
use super::young_laplace_pressure::YoungLaplaceConstantPressure;
use super::young_laplace_table::YoungLaplaceTable;
use super::{Bridge, CapillaryForce, CapillaryModel};
use crate::error::{ForceError, Result};

/// The closed-form fixed-bridge models selectable by name (`--model` on the command line).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CapillaryModelKind {
    /// Energy route, constant volume (seed Eq. 4-1…4-21): `rabinovich`.
    Rabinovich,
    /// Pressure-difference formula, constant volume (seed Eq. 3-7…3-15).
    LaplaceConstantVolume,
    /// Pressure-difference formula, constant meniscus radius set by the volume at contact
    /// (seed Eq. 3-16…3-21).
    LaplaceConstantRadius,
    /// Willett et al. (2000) full fit, refused outside its fitted range.
    Willett,
    /// Willett et al. (2000) simple form.
    WillettSimple,
    /// Soulié et al. (2006) fit for two spheres, with Lian's rupture distance: LIGGGHTS'
    /// `easo/capillary/viscous` capillary force.
    Soulie,
    /// Toroidal approximation, force at the gorge (neck).
    Toroidal,
    /// Toroidal approximation, force at the contact line.
    ToroidalBoundary,
    /// The exact axisymmetric Young–Laplace bridge of fixed volume.
    YoungLaplace,
    /// The exact bridge at the fixed Laplace pressure of its volume at contact (the exact
    /// constant-radius case).
    YoungLaplaceConstantPressure,
    /// The exact fixed-volume bridge interpolated from its committed table where the measured
    /// bound is within 1e-4, the exact solver elsewhere.
    YoungLaplaceTable,
}

impl CapillaryModelKind {
    /// Every selectable model, in the order they are listed to users.
    pub const ALL: [Self; 11] = [
        Self::Rabinovich,
        Self::LaplaceConstantVolume,
        Self::LaplaceConstantRadius,
        Self::Willett,
        Self::WillettSimple,
        Self::Soulie,
        Self::Toroidal,
        Self::ToroidalBoundary,
        Self::YoungLaplace,
        Self::YoungLaplaceConstantPressure,
        Self::YoungLaplaceTable,
    ];

    /// The model's command-line name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Rabinovich => "rabinovich",
            Self::LaplaceConstantVolume => "laplace-constant-volume",
            Self::LaplaceConstantRadius => "laplace-constant-radius",
            Self::Willett => "willett",
            Self::WillettSimple => "willett-simple",
            Self::Soulie => "soulie",
            Self::Toroidal => "toroidal",
            Self::ToroidalBoundary => "toroidal-boundary",
            Self::YoungLaplace => "young-laplace",
            Self::YoungLaplaceConstantPressure => "young-laplace-constant-pressure",
            Self::YoungLaplaceTable => "young-laplace-table",
        }
    }

    /// Looks a model up by its command-line name.
    pub fn from_name(name: &str) -> Result<Self> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == name)
            .ok_or_else(|| ForceError::OutsideDomain {
                model: "capillary model",
                reason: format!(
                    "unknown model '{name}'; expected one of: {}",
                    Self::ALL.map(Self::name).join(", ")
                ),
            })
    }
}

impl CapillaryModelKind {
    /// The force at `separation_m` and the model that answered it: the model itself, except
    /// for `young-laplace-table` where the table declines the point and the exact solver
    /// answers (then `young-laplace`, with its force, bit for bit).
    ///
    /// # Errors
    /// The answering model's (a separation < 0, a bridge outside its domain).
    ///
    /// ```
    /// # use cohesion_forces::{Bridge, ContactAngle, Geometry};
    /// # use cohesion_forces::capillary::model::CapillaryModelKind;
    /// let table = CapillaryModelKind::YoungLaplaceTable;
    /// let angle = |d: f64| ContactAngle::from_degrees(d).unwrap();
    /// let b = Bridge::new(Geometry::sphere_plane(1e-5)?, 1e-19, angle(15.0), 0.072)?;
    /// assert_eq!(table.evaluate(&b, 2e-8)?.0, table);
    /// // Above 80° the table declines: the exact solver answers, and says so.
    /// let wide = Bridge::new(Geometry::sphere_plane(1e-5)?, 1e-19, angle(85.0), 0.072)?;
    /// assert_eq!(table.evaluate(&wide, 2e-8)?.0, CapillaryModelKind::YoungLaplace);
    /// # Ok::<(), cohesion_forces::ForceError>(())
    /// ```
    pub fn evaluate(self, bridge: &Bridge, separation_m: f64) -> Result<(Self, CapillaryForce)> {
        if self == Self::YoungLaplaceTable {
            let h = super::check_separation(separation_m)?;
            let served = super::young_laplace_table::serve(
                bridge,
                h,
                super::young_laplace_table::bounds::SERVED_TOLERANCE,
            );
            return match served {
                Some((force, _)) => Ok((self, force)),
                None => Ok((Self::YoungLaplace, YoungLaplace.force(bridge, h)?)),
            };
        }
        Ok((self, self.force(bridge, separation_m)?))
    }
}

impl CapillaryModel for CapillaryModelKind {
    fn name(&self) -> &'static str {
        CapillaryModelKind::name(*self)
    }

    fn rupture_distance_m(&self, bridge: &Bridge) -> Result<f64> {
        match self {
            Self::Rabinovich => EnergyRoute.rupture_distance_m(bridge),
            Self::LaplaceConstantVolume => {
                PressureDifference::new(Boundary::ConstantVolume)?.rupture_distance_m(bridge)
            }
            Self::LaplaceConstantRadius => {
                PressureDifference::new(Boundary::ConstantRadiusFromContactVolume)?
                    .rupture_distance_m(bridge)
            }
            Self::Willett => Willett::new(WillettForm::Full).rupture_distance_m(bridge),
            Self::WillettSimple => Willett::new(WillettForm::Simple).rupture_distance_m(bridge),
            Self::Soulie => Soulie.rupture_distance_m(bridge),
            Self::Toroidal => Toroidal::new(ToroidalForce::Gorge).rupture_distance_m(bridge),
            Self::ToroidalBoundary => {
                Toroidal::new(ToroidalForce::Boundary).rupture_distance_m(bridge)
            }
            Self::YoungLaplace => YoungLaplace.rupture_distance_m(bridge),
            Self::YoungLaplaceConstantPressure => {
                YoungLaplaceConstantPressure.rupture_distance_m(bridge)
            }
            Self::YoungLaplaceTable => YoungLaplaceTable.rupture_distance_m(bridge),
        }
    }

    fn force(&self, bridge: &Bridge, separation_m: f64) -> Result<CapillaryForce> {
        match self {
            Self::Rabinovich => EnergyRoute.force(bridge, separation_m),
            Self::LaplaceConstantVolume => {
                PressureDifference::new(Boundary::ConstantVolume)?.force(bridge, separation_m)
            }
            Self::LaplaceConstantRadius => {
                PressureDifference::new(Boundary::ConstantRadiusFromContactVolume)?
                    .force(bridge, separation_m)
            }
            Self::Willett => Willett::new(WillettForm::Full).force(bridge, separation_m),
            Self::WillettSimple => Willett::new(WillettForm::Simple).force(bridge, separation_m),
            Self::Soulie => Soulie.force(bridge, separation_m),
            Self::Toroidal => Toroidal::new(ToroidalForce::Gorge).force(bridge, separation_m),
            Self::ToroidalBoundary => {
                Toroidal::new(ToroidalForce::Boundary).force(bridge, separation_m)
            }
            Self::YoungLaplace => YoungLaplace.force(bridge, separation_m),
            Self::YoungLaplaceConstantPressure => {
                YoungLaplaceConstantPressure.force(bridge, separation_m)
            }
            Self::YoungLaplaceTable => YoungLaplaceTable.force(bridge, separation_m),
        }
    }
}
