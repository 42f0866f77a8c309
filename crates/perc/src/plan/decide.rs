//! The plan of a scene: every decision the evaluation needs, made once (strength model, size
//! classes, packing state, partial coordination numbers, liquid, bond routes), with the notes
//! that say why. Both evaluation paths (monosize classes and contact-resolved pairs) read it;
//! nothing downstream re-decides.

use super::routes::{BinderRoute, WaterRoute};
use super::*;
use crate::scene::StrengthModel;
use cohesion_packing::mixture::{MixtureModel, predict_mixture_contacts};
use cohesion_packing::psd::SizeDistribution;

/// The size classes of a scene: (radius m, mass fraction); no allocation for a monosize powder.
pub(crate) enum Classes {
    /// One size.
    One([(f64, f64); 1]),
    /// Several `[[particles.classes]]`.
    Many(Vec<(f64, f64)>),
}

impl Classes {
    pub(crate) fn as_slice(&self) -> &[(f64, f64)] {
        match self {
            Self::One(c) => c,
            Self::Many(c) => c,
        }
    }
}

/// Partial coordination numbers of a mixture: Z_ij and Z_i = Σ_j Z_ij.
pub(crate) struct PartialContacts {
    pub(crate) z: Vec<Vec<f64>>,
    pub(crate) class_coordination: Vec<f64>,
}

/// Everything decided about a scene before any force is computed.
pub(crate) struct Plan<'s> {
    pub(crate) scene: &'s Scene,
    /// The model asked for (or the default for the number of classes).
    pub(crate) model: StrengthModel,
    /// The model each class is evaluated with (perc, or perc-extended for all others).
    pub(crate) class_model: StrengthModel,
    pub(crate) classes: Classes,
    pub(crate) packing_fraction: f64,
    pub(crate) coordination: f64,
    /// Z_ij of the mixture (contact-resolved model only).
    pub(crate) partial: Option<PartialContacts>,
    pub(crate) liquid: Liquid,
    pub(crate) binder: Option<BinderRoute>,
    pub(crate) water: Option<WaterRoute>,
}

impl<'s> Plan<'s> {
    /// Decides a scene, collecting the notes of each decision.
    pub(crate) fn new(scene: &'s Scene, notes: &mut Notes) -> Result<Self> {
        let classes = classes(scene)?;
        if let Some(sd) = &scene.size_distribution {
            notes.used(|| sd.discretised.note(&sd.file));
            for w in &sd.warnings {
                notes.warn(|| format!("particles.size_distribution_file: {w}"));
            }
            if let Some(moved) = sd.discretised.moments_moved() {
                notes.warn(|| format!("particles.size_distribution_classes: {} classes keep the moments (d32, d43, span) only within {:.1} %", sd.discretised.classes.len(), 100.0 * moved));
            }
        }
        if let Some(d) = &scene.packing_decision {
            notes.used(|| {
                let frictional = frictional_contacts(scene).map_or(String::new(), |(key, mu)| {
                    format!(" (the measured error and the simulated packing are frictionless jamming's; with frictional contacts, {key} = {mu}, frictional packings were measured up to {:.3} from the mixture model in f_ij: docs/packing.md)", FRICTIONAL_ERRORS[2].1)
                });
                format!("{}{frictional}", d.describe())
            });
        }
        let model = choose_model(scene, classes.as_slice().len())?;
        let class_model = match model {
            StrengthModel::Perc => StrengthModel::Perc,
            _ => StrengthModel::PercExtended,
        };
        let (packing_fraction, coordination) = packing_state(scene, notes)?;
        let partial = match model {
            StrengthModel::PercContactResolved => {
                Some(partial_contacts(scene, coordination, notes)?)
            }
            _ => None,
        };
        let liquid = decide_liquid(scene, notes)?;
        let (mut binder, mut water) = (None, None);
        match (&liquid, &scene.binder) {
            (Liquid::Binder, Some(b)) => {
                let route = BinderRoute::decide(scene, b.volatile)?;
                if let (BinderRoute::Surface, Some(c)) = (&route, scene.model.capillary) {
                    notes.warn(|| format!("model.capillary = {} has no effect: the bond energy is the seed's surface energy (model.bridge_energy = surface, the default); set model.bridge_energy = \"work-of-separation\" to integrate that model's force", c.name()));
                }
                binder = Some(route);
            }
            (Liquid::Water { .. }, _) => water = Some(WaterRoute::decide(scene, notes)),
            _ => {}
        }
        Ok(Self {
            scene,
            model,
            class_model,
            classes,
            packing_fraction,
            coordination,
            partial,
            liquid,
            binder,
            water,
        })
    }

    /// The seed's basic chain: capillary bridges only.
    pub(crate) fn basic_only(&self) -> bool {
        self.class_model == StrengthModel::Perc
    }

    pub(crate) fn porosity(&self) -> f64 {
        1.0 - self.packing_fraction
    }
}

fn classes(scene: &Scene) -> Result<Classes> {
    match (&scene.particles.classes, scene.particles.diameter_m) {
        (Some(c), _) => Ok(Classes::Many(
            c.iter()
                .map(|c| (0.5 * c.diameter_m, c.mass_fraction))
                .collect(),
        )),
        (None, Some(d)) => Ok(Classes::One([(0.5 * d, 1.0)])),
        (None, None) => Err(PercError::Scene {
            location: String::new(),
            message: match &scene.particles.size_distribution_file {
                Some(f) => format!(
                    "particles.size_distribution_file = '{f}' was not read (Scene::load_size_distribution)"
                ),
                None => "particles: missing diameter_m (or a [[particles.classes]] list)".into(),
            },
        }),
    }
}

fn choose_model(scene: &Scene, classes: usize) -> Result<StrengthModel> {
    let model = match scene.model.strength {
        Some(m) => m,
        None if classes > 1 => StrengthModel::PercContactResolved,
        None => StrengthModel::PercExtended,
    };
    if classes > 1 && matches!(model, StrengthModel::Perc | StrengthModel::PercExtended) {
        return Err(PercError::Unsupported {
            model: model.name(),
            reason: format!(
                "is a monosize model and the scene has {classes} size classes; use perc-contact-resolved or perc-weighted"
            ),
        });
    }
    Ok(model)
}

/// The default mixture model's largest error in any f_ij against the frictional LIGGGHTS
/// packings (friction 0.3 and 0.5, size ratios 2 and 3), by fines mass fraction, largest error
/// last: `tools/liggghts_frictional_mixtures.sh`, docs/data/frictional_mixtures.csv (a test
/// keeps them the file's).
const FRICTIONAL_ERRORS: [(f64, f64); 3] = [(0.75, 0.0122), (0.5, 0.0582), (0.25, 0.1560)];

/// What the mixture model's note adds for a scene whose contacts are frictional (a friction
/// coefficient above 0 in `dem.friction`, `binder.friction_wet` or `particles.friction_dry`):
/// the model's rattlers are frictionless jamming's, and how far that is from frictional packings
/// was measured (docs/packing.md, LIGGGHTS at μ = 0.3–0.5). Nothing when the scene gives no
/// friction.
fn frictional_caveat(scene: &Scene) -> String {
    frictional_contacts(scene).map_or(String::new(), |(key, mu)| {
        let [(x0, e0), (x1, e1), (x2, e2)] = FRICTIONAL_ERRORS.map(|(x, e)| (100.0 * x, e));
        format!(
            " (the load-bearing structure of frictionless jamming; with frictional contacts, {key} = {mu}, measured packings at friction 0.3-0.5 differ by up to {e0:.3} in f_ij at {x0} % fines, {e1:.3} at {x1} % and {e2:.3} at {x2} %, where more fines rattle: docs/packing.md; a packing of this scene from `dem run` as packing.contacts_file measures them)"
        )
    })
}

/// The scene's contact friction where it gives one above 0 (the key it came from, the value),
/// as `dem deck` resolves it.
fn frictional_contacts(scene: &Scene) -> Option<(&'static str, f64)> {
    use crate::scene::dem::Source;
    let friction = scene.dem_settings().friction;
    (friction.source != Source::Default && friction.value > 0.0)
        .then_some((friction.from, friction.value))
}

/// Z_ij measured in `packing.contacts_file`, else from the default mixture model at the
/// scene's mean coordination.
fn partial_contacts(
    scene: &Scene,
    coordination: f64,
    notes: &mut Notes,
) -> Result<PartialContacts> {
    let classes = scene
        .particles
        .classes
        .as_ref()
        .ok_or_else(|| PercError::Unsupported {
            model: "perc-contact-resolved",
            reason: "needs [[particles.classes]]".into(),
        })?;
    let Some(m) = scene.measured_packing()? else {
        let pairs = scene
            .particles
            .diameters_and_mass_fractions()
            .unwrap_or_default();
        let psd = SizeDistribution::from_mass_fractions(&pairs)?;
        let model = MixtureModel::default();
        let mix = predict_mixture_contacts(&psd, model, coordination)?;
        notes.used(|| {
            format!(
                "partial coordination numbers: {} mixture model at mean coordination {coordination:.3}{}",
                model.name(),
                frictional_caveat(scene)
            )
        });
        return Ok(PartialContacts {
            z: mix.partial_coordination,
            class_coordination: mix.class_coordination,
        });
    };
    let diameters: Vec<f64> = classes.iter().map(|c| c.diameter_m).collect();
    let (z, file_fractions) = m.classes_for(&diameters)?;
    notes.used(|| {
        format!(
            "partial coordination numbers: measured in {} ({} spheres)",
            m.file, m.particles
        )
    });
    let off = classes
        .iter()
        .zip(&file_fractions)
        .map(|(c, x)| (c.mass_fraction - x).abs())
        .fold(0.0, f64::max);
    if off > 0.02 {
        notes.warn(|| {
            format!(
                "the mass fractions of {} ({file_fractions:.3?}) differ from the scene's by up to {off:.3}: its contact numbers belong to another composition",
                m.file
            )
        });
    }
    let class_coordination = z.iter().map(|row| row.iter().sum()).collect();
    Ok(PartialContacts {
        z,
        class_coordination,
    })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    /// The errors the notes quote are the committed LIGGGHTS measurement's: per fines fraction,
    /// the largest `max_abs_df` of its frictional rows.
    #[test]
    fn the_quoted_frictional_errors_are_the_committed_measurements() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../docs/data/frictional_mixtures.csv"
        );
        let mut reader = csv::Reader::from_path(path).unwrap();
        let headers = reader.headers().unwrap().clone();
        let col = |name: &str| headers.iter().position(|h| h == name).unwrap();
        let (fines, friction, df) = (
            col("fines_mass_fraction"),
            col("friction"),
            col("max_abs_df"),
        );
        let rows: Vec<(f64, f64, f64)> = reader
            .records()
            .map(|r| {
                let r = r.unwrap();
                let num = |i: usize| r[i].parse::<f64>().unwrap();
                (num(fines), num(friction), num(df))
            })
            .collect();
        for (x, quoted) in FRICTIONAL_ERRORS {
            let measured = rows
                .iter()
                .filter(|(f, mu, _)| *f == x && *mu > 0.0)
                .map(|r| r.2)
                .fold(f64::NEG_INFINITY, f64::max);
            assert_eq!(measured, quoted, "fines {x}");
        }
    }

    /// The bimodal example's mixture with `friction` lines in its particles table.
    fn mixture_scene(friction: &str) -> Scene {
        Scene::from_toml_str(&format!(
            "[particles]\ndensity_kg_m3 = 2500\nhamaker_j = 6.5e-20\n{friction}\n\
             [[particles.classes]]\ndiameter_m = 45e-6\nmass_fraction = 0.3\n\
             [[particles.classes]]\ndiameter_m = 130e-6\nmass_fraction = 0.7\n\
             [packing]\npacking_fraction = 0.64\ncoordination = 6\nshear_layers = 3.3\n\
             [stress]\nyield_locus_angle_deg = 30\n"
        ))
        .unwrap()
    }

    /// A frictional scene's mixture model says how far frictional packings were measured from
    /// it, naming the key the friction came from; a scene without friction gets no caveat.
    #[test]
    fn the_mixture_models_note_names_a_frictional_scenes_measured_error() {
        let caveat = frictional_caveat(&mixture_scene("friction_dry = 0.3"));
        assert!(
            caveat.contains("particles.friction_dry = 0.3") && caveat.contains("0.156 at 25 %"),
            "{caveat}"
        );
        assert_eq!(frictional_caveat(&mixture_scene("")), "");
        assert_eq!(frictional_caveat(&mixture_scene("friction_dry = 0")), "");
        let report = crate::plan::evaluate_scene(&mixture_scene("friction_dry = 0.3")).unwrap();
        assert!(
            report
                .models_used
                .iter()
                .any(|m| m.starts_with("partial coordination numbers") && m.contains(&caveat)),
            "{:?}",
            report.models_used
        );
    }
}
