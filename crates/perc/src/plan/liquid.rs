//! Which liquid bridges a scene's contacts: a binder, water from humid air, or none.

use super::*;

/// The liquid bridging the contacts.
pub(crate) enum Liquid {
    /// A deliberately added binder.
    Binder,
    /// Water condensed from humid air, meniscus of Kelvin radius.
    Water {
        kelvin_radius_m: f64,
        start_gap_m: f64,
        rh_c: f64,
    },
    /// No bridges.
    Dry,
}

/// Which liquid bridges the contacts, if any.
pub(crate) fn decide_liquid(scene: &Scene, notes: &mut Notes) -> Result<Liquid> {
    let p = &scene.particles;
    // --- which liquid, if any -------------------------------------------------------------
    let liquid = match (&scene.binder, &scene.environment) {
        (Some(b), _) if b.mass_fraction > 0.0 && b.contact_angle_deg >= 90.0 => {
            notes.skip("capillary", || {
                format!(
                    "binder.contact_angle_deg = {}: a liquid that does not wet the particles (>= 90 degrees) forms no attractive pendular bridges (2 pi gamma R cos(theta) <= 0 at contact); the contacts are treated as dry",
                    b.contact_angle_deg
                )
            });
            Liquid::Dry
        }
        (Some(b), _) if b.mass_fraction > 0.0 => Liquid::Binder,
        (Some(_), _) => {
            notes.skip("capillary", || {
                "binder.mass_fraction = 0: no liquid to bridge the contacts".into()
            });
            Liquid::Dry
        }
        (None, Some(env)) if env.relative_humidity.is_some_and(|rh| rh > 0.0) => {
            let rh = env.relative_humidity.unwrap_or(0.0);
            let theta_w = angle(
                "environment.water_contact_angle_deg",
                env.water_contact_angle_deg,
            )?;
            let water = Condensate::WATER_20C;
            if theta_w.cos() <= 0.0 {
                notes.skip("capillary", || {
                    format!(
                        "environment.water_contact_angle_deg = {}: water does not wet the particles (>= 90 degrees) and condenses into no attractive menisci",
                        theta_w.degrees()
                    )
                });
                return Ok(Liquid::Dry);
            }
            let rh_c = match p.roughness_rms_m {
                Some(rms) => critical_relative_humidity(water, env.temperature_k, theta_w, rms)?,
                None => 0.0,
            };
            if rh <= rh_c {
                notes.skip("capillary", || {
                    format!(
                        "relative humidity {rh} is below the critical humidity {rh_c:.3} at which water condenses across asperities of {:.3e} m rms",
                        p.roughness_rms_m.unwrap_or(0.0)
                    )
                });
                Liquid::Dry
            } else {
                let r_k = kelvin_radius_m(water, env.temperature_k, rh)?.abs();
                let start = p
                    .roughness_rms_m
                    .map_or(0.0, |rms| ASPERITY_HEIGHT_PER_RMS * rms);
                notes.used(|| {
                    format!(
                        "capillary: water condensed from air at RH {rh} (critical {rh_c:.3}), constant Kelvin radius |r_K| = {r_k:.3e} m (volatile), meniscus from the asperity tops at {start:.3e} m"
                    )
                });
                Liquid::Water {
                    kelvin_radius_m: r_k,
                    start_gap_m: start,
                    rh_c,
                }
            }
        }
        _ => {
            notes.skip("capillary", || {
                "no [binder] and no humid [environment]: no liquid bridges".into()
            });
            Liquid::Dry
        }
    };

    Ok(liquid)
}
