//! `[model]`: what to compute, parsed once into enums (a misspelt name is refused with the key,
//! its line and the valid names when the scene is read, not when it is evaluated).

use cohesion_forces::capillary::model::CapillaryModelKind;
use serde::{Deserialize, Serialize};

/// `[model]`.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelChoice {
    /// `perc`, `perc-extended`, `perc-weighted`, `perc-contact-resolved`, `rumpf`; absent: the
    /// engine decides (perc-extended for one size, perc-contact-resolved for several).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub strength: Option<StrengthModel>,
    /// Capillary force model for the work-of-separation bond energy (as `force capillary
    /// --model`); `auto` by default.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub capillary: Option<CapillaryChoice>,
    /// Tolerance of auto choices.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// `surface` (the seed's E₁ = 2πγR²α²cosθ, default) or `work-of-separation` (∫F dH to
    /// rupture with the capillary model).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bridge_energy: Option<BridgeEnergy>,
}

/// The strength models a scene may ask for (`model.strength`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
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
    /// Every model, in the order the valid names are listed.
    pub const ALL: [Self; 5] = [
        Self::Perc,
        Self::PercExtended,
        Self::PercWeighted,
        Self::PercContactResolved,
        Self::Rumpf,
    ];

    /// The scene's name of the model.
    pub fn name(self) -> &'static str {
        match self {
            Self::Perc => "perc",
            Self::PercExtended => "perc-extended",
            Self::PercWeighted => "perc-weighted",
            Self::PercContactResolved => "perc-contact-resolved",
            Self::Rumpf => "rumpf",
        }
    }
}

impl TryFrom<String> for StrengthModel {
    type Error = String;
    fn try_from(name: String) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| not_valid(&name, &Self::ALL.map(Self::name)))
    }
}

impl From<StrengthModel> for String {
    fn from(m: StrengthModel) -> Self {
        m.name().to_owned()
    }
}

/// The capillary model of the work of separation (`model.capillary`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum CapillaryChoice {
    /// The planner chooses (with `model.tolerance`, the cheapest model within it).
    Auto,
    /// One named model.
    Model(CapillaryModelKind),
}

impl CapillaryChoice {
    /// The scene's name of the choice.
    pub fn name(self) -> &'static str {
        match self {
            Self::Auto => "auto",
            Self::Model(k) => k.name(),
        }
    }
}

impl TryFrom<String> for CapillaryChoice {
    type Error = String;
    fn try_from(name: String) -> Result<Self, String> {
        if name == "auto" {
            return Ok(Self::Auto);
        }
        CapillaryModelKind::ALL
            .into_iter()
            .find(|k| k.name() == name)
            .map(Self::Model)
            .ok_or_else(|| {
                let mut names = vec!["auto"];
                names.extend(CapillaryModelKind::ALL.map(CapillaryModelKind::name));
                not_valid(&name, &names)
            })
    }
}

impl From<CapillaryChoice> for String {
    fn from(c: CapillaryChoice) -> Self {
        c.name().to_owned()
    }
}

/// The bond energy of a liquid bridge (`model.bridge_energy`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(try_from = "String", into = "String")]
pub enum BridgeEnergy {
    /// The seed's surface energy E₁ = 2πγR²α²cosθ (default).
    Surface,
    /// ∫F dH from contact to rupture with the capillary model.
    WorkOfSeparation,
}

impl BridgeEnergy {
    /// The scene's name of the route.
    pub fn name(self) -> &'static str {
        match self {
            Self::Surface => "surface",
            Self::WorkOfSeparation => "work-of-separation",
        }
    }
}

impl TryFrom<String> for BridgeEnergy {
    type Error = String;
    fn try_from(name: String) -> Result<Self, String> {
        [Self::Surface, Self::WorkOfSeparation]
            .into_iter()
            .find(|b| b.name() == name)
            .ok_or_else(|| not_valid(&name, &["surface", "work-of-separation"]))
    }
}

impl From<BridgeEnergy> for String {
    fn from(b: BridgeEnergy) -> Self {
        b.name().to_owned()
    }
}

/// "'x' is not valid: must be a, b or c (did you mean b?)".
fn not_valid(name: &str, valid: &[&str]) -> String {
    let list = match valid.split_last() {
        Some((last, rest)) if !rest.is_empty() => format!("{} or {last}", rest.join(", ")),
        _ => valid.join(""),
    };
    let near = valid
        .iter()
        .map(|v| (strsim::levenshtein(name, v), *v))
        .min()
        .filter(|(d, _)| *d <= 3 && *d < name.len());
    match near {
        Some((_, v)) => format!("'{name}' is not valid: did you mean {v}? (must be {list})"),
        None => format!("'{name}' is not valid: must be {list}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_typos_are_named() {
        for m in StrengthModel::ALL {
            assert_eq!(StrengthModel::try_from(String::from(m)), Ok(m));
        }
        let e = StrengthModel::try_from("perc-extnded".to_owned()).unwrap_err();
        assert!(e.contains("did you mean perc-extended?"), "{e}");
        let e = CapillaryChoice::try_from("torodal".to_owned()).unwrap_err();
        assert!(
            e.contains("did you mean toroidal?") && e.contains("auto"),
            "{e}"
        );
        assert_eq!(
            BridgeEnergy::try_from("work-of-separation".to_owned()),
            Ok(BridgeEnergy::WorkOfSeparation)
        );
        let e = BridgeEnergy::try_from("xyz".to_owned()).unwrap_err();
        assert_eq!(
            e,
            "'xyz' is not valid: must be surface or work-of-separation"
        );
    }
}
