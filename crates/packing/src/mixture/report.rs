//! The report of `cohesion mixture`: a size distribution's predicted packing fraction, mean and
//! partial coordination numbers, contact fractions and Furnas limit, each with the model that
//! gave it. Decided here once, so every front end (the command line, the Python package) gives
//! the same numbers and the same notes.

use super::{MixtureModel, predict_mixture_contacts};
use crate::PackingError;
use crate::coordination::monosize::MonosizeCoordination;
use crate::packing_fraction::{cpm, furnas, yu_standish};
use crate::psd::SizeDistribution;

/// The monosize packing fraction both packing-fraction models start from: frictionless random
/// close packing.
pub const MONOSIZE_PACKING_FRACTION: f64 = 0.64;
/// Above this packing fraction no sphere packing exists (fcc, π/√18).
const CLOSE_PACKING: f64 = 0.7405;

/// How the packing fraction of a mixture is predicted when it is not given.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum PackingFractionModel {
    /// de Larrard's compressible packing model (monosize 0.64, compaction index K = 9).
    #[default]
    Cpm,
    /// Yu and Standish's linear packing model (monosize 0.64).
    YuStandish,
    /// The compressible packing model refitted to frictionless jammed packings
    /// ([`cpm::JAMMED_FRICTIONLESS`]; monosize 0.64).
    CpmJammed,
}

impl PackingFractionModel {
    /// The command-line names (`cpm`, `yu-standish`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Cpm => "cpm",
            Self::YuStandish => "yu-standish",
            Self::CpmJammed => "cpm-jammed",
        }
    }

    /// Looks a model up by name.
    pub fn from_name(name: &str) -> Result<Self, PackingError> {
        [Self::Cpm, Self::YuStandish, Self::CpmJammed]
            .into_iter()
            .find(|m| m.name() == name)
            .ok_or_else(|| PackingError::Invalid {
                parameter: "packing_model",
                reason: format!(
                    "'{name}' is not a packing-fraction model; expected cpm, yu-standish or cpm-jammed"
                ),
            })
    }
}

/// What a mixture prediction is asked for.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MixtureRequest {
    /// The partial-coordination model.
    pub model: MixtureModel,
    /// The packing fraction, when known (else predicted by `packing_model`).
    pub packing_fraction: Option<f64>,
    /// The packing-fraction model used when `packing_fraction` is None.
    pub packing_model: PackingFractionModel,
    /// The mean coordination, when known (else Rumpf's Z = π/porosity).
    pub coordination: Option<f64>,
}

/// The predicted contact statistics of a mixture (serialized as `mixture --format json`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MixtureReport {
    /// The packing fraction, given or predicted.
    pub packing_fraction: f64,
    /// Number-weighted mean coordination.
    pub mean_coordination: f64,
    /// Z_i of each class.
    pub class_coordination: Vec<f64>,
    /// Z_ij: mean number of class-j neighbours of a class-i particle.
    pub partial_coordination: Vec<Vec<f64>>,
    /// f_ij over unordered class pairs, keyed "i-j".
    #[serde(serialize_with = "keyed")]
    pub contact_fractions: Vec<(String, f64)>,
    /// The number fraction of each class.
    pub number_fractions: Vec<f64>,
    /// The fraction of each class that rattles (models that predict it).
    pub rattler_fractions: Option<Vec<f64>>,
    /// The Furnas limit of a binary mixture (None for other than two classes).
    pub furnas_limit: Option<f64>,
    /// The models used, in words.
    pub models: Vec<String>,
}

fn keyed<S: serde::Serializer>(pairs: &[(String, f64)], s: S) -> Result<S::Ok, S::Error> {
    s.collect_map(pairs.iter().map(|(k, v)| (k, v)))
}

/// The report of a mixture of `classes` (diameter m, mass fraction).
///
/// # Formula
/// φ by de Larrard's CPM or Yu–Standish's linear model from the monosize 0.64 (or given);
/// Z̄ = π/(1 − φ) (Rumpf, or given); Z_ij, f_ij by the chosen mixture model; the Furnas limit
/// of a binary mixture with both classes at 0.64.
///
/// # Errors
/// [`PackingError::OutOfRange`] for a packing fraction outside (0, 0.7405) or a coordination
/// outside (0, 100]; the errors of the size distribution and of the models.
///
/// # References
/// F. de Larrard, *Concrete Mixture Proportioning* (1999); A. B. Yu, N. Standish, Powder
/// Technol. 55 (1988) 171; H. Rumpf (1958); C. C. Furnas, Ind. Eng. Chem. 23 (1931) 1052.
///
/// ```
/// # use cohesion_packing::mixture::report::{MixtureRequest, mixture_report};
/// let r = mixture_report(&[(10e-6, 0.3), (30e-6, 0.7)], &MixtureRequest::default()).unwrap();
/// assert!(r.packing_fraction > 0.64 && r.furnas_limit.unwrap() > r.packing_fraction);
/// let f: f64 = r.contact_fractions.iter().map(|(_, f)| f).sum();
/// assert!((f - 1.0).abs() < 1e-12);
/// ```
pub fn mixture_report(
    classes: &[(f64, f64)],
    request: &MixtureRequest,
) -> Result<MixtureReport, PackingError> {
    let psd = SizeDistribution::from_mass_fractions(classes)?;
    let mut models = vec![format!("partial coordination: {}", request.model.name())];
    let phi = packing_fraction(classes, request, &mut models)?;
    let z = mean_coordination(request.coordination, phi, &mut models)?;
    let m = predict_mixture_contacts(&psd, request.model, z)?;
    Ok(MixtureReport {
        packing_fraction: phi,
        mean_coordination: m.mean_coordination,
        class_coordination: m.class_coordination,
        partial_coordination: m.partial_coordination,
        contact_fractions: m
            .contact_fractions
            .iter()
            .map(|((i, j), f)| (format!("{i}-{j}"), *f))
            .collect(),
        number_fractions: psd.number_fractions().to_vec(),
        rattler_fractions: m.rattler_fractions,
        furnas_limit: furnas_upper_bound(classes)?,
        models,
    })
}

/// The packing fraction: given, or by the chosen model (noted in `models`).
fn packing_fraction(
    classes: &[(f64, f64)],
    request: &MixtureRequest,
    models: &mut Vec<String>,
) -> Result<f64, PackingError> {
    if let Some(p) = request.packing_fraction {
        if !(p.is_finite() && p > 0.0 && p < CLOSE_PACKING) {
            return Err(PackingError::OutOfRange {
                parameter: "packing_fraction",
                value: p,
                valid: "in (0, 0.7405)",
            });
        }
        models.push("packing fraction: given".into());
        return Ok(p);
    }
    let (phi, name) = match request.packing_model {
        PackingFractionModel::Cpm => (
            cpm::cpm_packing_fraction(
                classes,
                MONOSIZE_PACKING_FRACTION,
                cpm::COMPACTION_VIBRATED_COMPRESSED,
            )?,
            "de Larrard's compressible packing model (monosize 0.64, K = 9)",
        ),
        PackingFractionModel::YuStandish => (
            yu_standish::yu_standish_packing_fraction(classes, MONOSIZE_PACKING_FRACTION)?,
            "Yu and Standish's linear packing model (monosize 0.64)",
        ),
        PackingFractionModel::CpmJammed => (
            cpm::cpm_packing_fraction_with(
                classes,
                MONOSIZE_PACKING_FRACTION,
                &cpm::JAMMED_FRICTIONLESS,
            )?,
            "the compressible packing model refitted to frictionless jammed packings (monosize 0.64; docs/mixture_vs_simulation.md)",
        ),
    };
    models.push(format!("packing fraction: {name}"));
    Ok(phi)
}

/// The mean coordination: given, or Rumpf's Z = π/porosity at `phi` (noted in `models`).
fn mean_coordination(
    given: Option<f64>,
    phi: f64,
    models: &mut Vec<String>,
) -> Result<f64, PackingError> {
    if let Some(z) = given {
        // A mean coordination beyond 100 contacts per particle describes no packing (even a
        // 1:10 mixture's coarse class has about 300, its mean far below).
        if !(z.is_finite() && z > 0.0 && z <= 100.0) {
            return Err(PackingError::OutOfRange {
                parameter: "coordination",
                value: z,
                valid: "in (0, 100]",
            });
        }
        models.push(format!("mean coordination: given, {z}"));
        return Ok(z);
    }
    let c = MonosizeCoordination::Rumpf;
    models.push(format!("mean coordination: {}", c.name()));
    if phi > CLOSE_PACKING {
        models.push(format!("mean coordination: Rumpf's Z = pi/porosity extrapolated to the mixture's packing fraction {phi:.4}, above monosize close packing"));
    }
    c.coordination(phi)
}

/// The Furnas limit of a binary mixture (both classes at the monosize packing fraction), the
/// upper bound of its packing fraction at any size ratio; `None` for other than two classes.
fn furnas_upper_bound(classes: &[(f64, f64)]) -> Result<Option<f64>, PackingError> {
    let [a, b] = classes else {
        return Ok(None);
    };
    let (fine, coarse) = if a.0 <= b.0 { (a, b) } else { (b, a) };
    let fines_fraction = fine.1 / (fine.1 + coarse.1);
    furnas::furnas_binary_limit(
        MONOSIZE_PACKING_FRACTION,
        MONOSIZE_PACKING_FRACTION,
        fines_fraction,
    )
    .map(Some)
}
