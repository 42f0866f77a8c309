//! The packing fraction and coordination a scene evaluates with, and where they came from.

use super::*;

/// Packing fraction and mean coordination of the scene (given, or from the packing models).
pub(crate) fn packing_state(scene: &Scene, notes: &mut Notes) -> Result<(f64, f64)> {
    let k = &scene.packing;
    let classes = scene.particles.classes.as_deref().unwrap_or(&[]);
    let measured = scene.measured_packing()?;
    let phi = match (k.packing_fraction, measured) {
        (Some(phi), _) => phi,
        (None, Some(m)) => {
            notes.used(|| {
                format!(
                    "packing fraction {:.4} measured in {} ({} spheres; no packing.packing_fraction given)",
                    m.packing_fraction, m.file, m.particles
                )
            });
            m.packing_fraction
        }
        (None, None) if classes.len() > 1 => {
            let c = scene
                .particles
                .diameters_and_mass_fractions()
                .unwrap_or_default();
            let phi = cohesion_packing::packing_fraction::cpm::cpm_packing_fraction(
                &c,
                DEFAULT_PACKING_FRACTION,
                cohesion_packing::packing_fraction::cpm::COMPACTION_VIBRATED_COMPRESSED,
            )?;
            notes.used(|| {
                format!("packing fraction {phi:.4} of the mixture by de Larrard's compressible packing model (monosize {DEFAULT_PACKING_FRACTION}, K = 9; no packing.packing_fraction given)")
            });
            phi
        }
        (None, None) => {
            notes.used(|| {
                format!("packing fraction {DEFAULT_PACKING_FRACTION}: random close packing of monosize spheres (no packing.packing_fraction given)")
            });
            DEFAULT_PACKING_FRACTION
        }
    };
    if k.packing_fraction.is_some() {
        notes.used(|| format!("packing fraction {phi} (given)"));
    }
    let coordination = match (k.coordination, measured) {
        (Some(z), _) => {
            notes.used(|| format!("coordination {z} (given)"));
            z
        }
        (None, Some(m)) => {
            notes.used(|| {
                format!(
                    "coordination {:.3} measured in {} (no packing.coordination given)",
                    m.mean_coordination, m.file
                )
            });
            m.mean_coordination
        }
        (None, None) => {
            let corr = MonosizeCoordination::Rumpf;
            let z = corr.coordination(phi)?;
            notes.used(|| {
                format!(
                    "coordination {z:.3} from {} (no packing.coordination given)",
                    corr.name()
                )
            });
            if phi > crate::chain::HEXAGONAL_PACKING_FRACTION {
                notes.warn(|| format!("packing fraction {phi:.4} of the mixture is above monosize close packing: Rumpf's Z = pi/porosity is extrapolated there"));
            }
            z
        }
    };
    Ok((phi, coordination))
}
