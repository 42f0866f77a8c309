//! The strength models and the choice among them.

use super::*;

/// The strength models a scene may ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StrengthModel {
    /// The seed's Eq. 5-8 chain only (capillary bridges, no friction, no van der Waals).
    Perc,
    /// §3.1: wet and dry contacts, friction, viscous work.
    PercExtended,
    /// §3.2 seed form: mass-weighted f_c of the classes, each as a monosize powder.
    PercWeighted,
    /// §3.2 extension: partial coordination numbers drive the bridges per pair type.
    PercContactResolved,
    /// Rumpf's force route with the same contact forces.
    Rumpf,
}

impl StrengthModel {
    pub(crate) fn name(self) -> &'static str {
        match self {
            Self::Perc => "perc",
            Self::PercExtended => "perc-extended",
            Self::PercWeighted => "perc-weighted",
            Self::PercContactResolved => "perc-contact-resolved",
            Self::Rumpf => "rumpf",
        }
    }
}

pub(crate) fn choose_model(scene: &Scene) -> Result<StrengthModel> {
    let classes = scene.particles.classes.as_ref().map_or(1, Vec::len);
    match scene.model.strength.as_deref() {
        None if classes > 1 => Ok(StrengthModel::PercContactResolved),
        None => Ok(StrengthModel::PercExtended),
        Some("perc") => Ok(StrengthModel::Perc),
        Some("perc-extended") => Ok(StrengthModel::PercExtended),
        Some("perc-weighted") => Ok(StrengthModel::PercWeighted),
        Some("perc-contact-resolved") => Ok(StrengthModel::PercContactResolved),
        Some("rumpf") => Ok(StrengthModel::Rumpf),
        Some(other) => Err(PercError::Scene {
            location: String::new(),
            message: format!(
                "model.strength = '{other}' is not valid: must be perc, perc-extended, perc-weighted, perc-contact-resolved or rumpf"
            ),
        }),
    }
}
