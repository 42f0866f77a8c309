//! How a wet contact's bond is computed, decided once per scene from `[model]`: for a binder,
//! the seed's surface energy or a work of separation with a named (or auto-chosen) force law;
//! for water condensed from air, Eq. 3-6 or the exact Kelvin meniscus.

use super::*;
use crate::scene::{BridgeEnergy, CapillaryChoice};
use cohesion_forces::capillary::auto::Auto;

/// The force law whose work of separation is a binder bridge's bond energy.
pub(crate) enum WorkModel {
    /// The cheapest model within `model.tolerance` at each gap (the measured region map).
    Auto(Auto),
    /// One model for every gap.
    Kind(CapillaryModelKind),
}

impl WorkModel {
    pub(crate) fn as_model(&self) -> &dyn CapillaryModel {
        match self {
            Self::Auto(a) => a,
            Self::Kind(k) => k,
        }
    }
}

/// The bond energy route of binder bridges.
pub(crate) enum BinderRoute {
    /// The seed's E₁ = 2πγR²α²cosθ, pull-off force from the Derjaguin limit.
    Surface,
    /// ∫F dH from contact to rupture with `model`.
    Work {
        model: WorkModel,
        /// `model.tolerance` when `auto` fell back to the exact constant-pressure solver
        /// (a volatile binder: no constant-radius closed form has a measured map).
        exact_fallback: Option<f64>,
    },
}

impl BinderRoute {
    /// Decides the route of a scene's binder (`volatile`: constant radius, else constant volume).
    pub(crate) fn decide(scene: &Scene, volatile: bool) -> Result<Self> {
        let m = &scene.model;
        if m.bridge_energy.unwrap_or(BridgeEnergy::Surface) == BridgeEnergy::Surface {
            return Ok(Self::Surface);
        }
        let choice = m.capillary.unwrap_or(CapillaryChoice::Auto);
        // auto: with model.tolerance, per gap the cheapest model whose measured error is within
        // it (the exact solver otherwise); without, constant radius for a volatile binder and the
        // seed's energy route for a non-volatile one.
        let (model, exact_fallback) = match (choice, m.tolerance) {
            (CapillaryChoice::Auto, Some(tol)) if !volatile => {
                (WorkModel::Auto(Auto::new(tol)?), None)
            }
            (CapillaryChoice::Auto, Some(tol)) => (
                WorkModel::Kind(CapillaryModelKind::YoungLaplaceConstantPressure),
                Some(tol),
            ),
            (CapillaryChoice::Auto, None) if volatile => (
                WorkModel::Kind(CapillaryModelKind::LaplaceConstantRadius),
                None,
            ),
            (CapillaryChoice::Auto, None) => {
                (WorkModel::Kind(CapillaryModelKind::Rabinovich), None)
            }
            (CapillaryChoice::Model(k), _) => (WorkModel::Kind(k), None),
        };
        Ok(Self::Work {
            model,
            exact_fallback,
        })
    }

    /// The name of the work route's model as the report gives it.
    pub(crate) fn label(&self, scene: &Scene) -> String {
        match self {
            Self::Surface => "surface".into(),
            Self::Work {
                model: WorkModel::Auto(_),
                ..
            } => format!(
                "auto (tolerance {}: the cheapest model within it at each gap, measured map)",
                scene.model.tolerance.unwrap_or_default()
            ),
            Self::Work {
                exact_fallback: Some(t),
                ..
            } => format!(
                "young-laplace-constant-pressure (tolerance {t}: no constant-radius closed form has a measured error map, so the exact solver)"
            ),
            Self::Work { model, .. } => model.as_model().name().to_owned(),
        }
    }
}

/// The meniscus of water condensed from humid air.
pub(crate) enum WaterRoute {
    /// Seed Eq. 3-6 (the Derjaguin limit) integrated from the asperity tops.
    Eq36,
    /// The exact meniscus at the Kelvin pressure, and why it was chosen.
    Exact(ExactWhy),
}

/// Why the exact Kelvin meniscus was chosen.
pub(crate) enum ExactWhy {
    /// `model.capillary` names an exact solver.
    Named(CapillaryModelKind),
    /// `model.tolerance` asks for an error no measured map certifies for Eq. 3-6.
    Tolerance(f64),
}

impl WaterRoute {
    /// Decides the route; a closed form named in `model.capillary` is warned about, since it
    /// applies to binder bridges only.
    pub(crate) fn decide(scene: &Scene, notes: &mut Notes) -> Self {
        use CapillaryModelKind::{YoungLaplace, YoungLaplaceConstantPressure};
        match (scene.model.capillary, scene.model.tolerance) {
            (
                Some(CapillaryChoice::Model(k @ (YoungLaplace | YoungLaplaceConstantPressure))),
                _,
            ) => Self::Exact(ExactWhy::Named(k)),
            (None | Some(CapillaryChoice::Auto), Some(t)) => Self::Exact(ExactWhy::Tolerance(t)),
            (Some(CapillaryChoice::Model(k)), _) => {
                notes.warn(|| format!("model.capillary = {} applies to binder bridges; a water meniscus of constant Kelvin radius uses Eq. 3-6 or, with model.capillary = young-laplace-constant-pressure, the exact meniscus", k.name()));
                Self::Eq36
            }
            (None | Some(CapillaryChoice::Auto), None) => Self::Eq36,
        }
    }
}

impl ExactWhy {
    pub(crate) fn text(&self) -> String {
        match self {
            Self::Named(k) => format!("model.capillary = {}", k.name()),
            Self::Tolerance(t) => format!(
                "model.tolerance = {t}: the exact solver, since the error of Eq. 3-6 (from contact about 2.2-2.8 (|r_K|/R*)^(1/2) in work for theta = 0-40 deg) has no measured map from asperity tops"
            ),
        }
    }
}
