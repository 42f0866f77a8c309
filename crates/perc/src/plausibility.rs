//! Plausibility of a scene: valid values that are probably unit slips.
//!
//! [`Scene::validate`] refuses what no model can evaluate; this names what a model can evaluate
//! but what is almost certainly not meant (a 50 m particle, a 30 N/m surface tension, 20 K),
//! with the slip that would explain it. The warnings go into the report beside the result.

use crate::scene::Scene;
use cohesion_forces::plausible::Quantity;

/// Plausible ranges of dimensionless scene keys (no unit slip to name).
const fn ratio(name: &'static str, low: f64, high: f64) -> Quantity {
    Quantity {
        name,
        low,
        high,
        unit: "",
        slips: &[],
        signed: false,
    }
}

/// Every warning for the scene's values (empty when all are plausible).
///
/// ```
/// # use cohesion_perc::{plausibility::scene_warnings, scene::{Scene, DEFAULT_SCENE_TOML}};
/// let mut s = Scene::default_scene().unwrap();
/// assert!(scene_warnings(&s).is_empty());
/// s.particles.diameter_m = Some(50.0);
/// let w = scene_warnings(&s);
/// assert!(w[0].contains("particles.diameter_m = 50 m") && w[0].contains("50e-6 m (µm)"), "{w:?}");
/// ```
pub fn scene_warnings(scene: &Scene) -> Vec<String> {
    implausible_inputs(scene)
        .into_iter()
        .map(|(_, warning)| warning)
        .collect()
}

/// The scene keys whose values lie outside their plausible ranges, each with its warning.
pub fn implausible_inputs(scene: &Scene) -> Vec<(&'static str, String)> {
    let mut checks: Vec<(Quantity, f64)> = Vec::new();
    let p = &scene.particles;
    checks.push((
        Quantity::density("particles.density_kg_m3"),
        p.density_kg_m3,
    ));
    if let Some(d) = p.diameter_m {
        checks.push((Quantity::particle_diameter("particles.diameter_m"), d));
    }
    for c in p.classes.iter().flatten() {
        checks.push((
            Quantity::particle_diameter("particles.classes[].diameter_m"),
            c.diameter_m,
        ));
    }
    let optional = [
        (Quantity::hamaker("particles.hamaker_j"), p.hamaker_j),
        (
            Quantity::surface_length("particles.roughness_rms_m"),
            p.roughness_rms_m,
        ),
        (
            Quantity::surface_length("particles.asperity_spacing_m"),
            p.asperity_spacing_m,
        ),
        (
            Quantity::surface_length("particles.closest_approach_m"),
            p.closest_approach_m,
        ),
        (ratio("particles.friction_dry", 0.0, 1.5), p.friction_dry),
    ];
    checks.extend(optional.into_iter().filter_map(|(q, v)| Some((q, v?))));
    if let Some(b) = &scene.binder {
        checks.push((Quantity::density("binder.density_kg_m3"), b.density_kg_m3));
        checks.push((
            Quantity::surface_tension("binder.surface_tension_n_m"),
            b.surface_tension_n_m,
        ));
        if let Some(v) = b.viscosity_pa_s {
            checks.push((Quantity::viscosity("binder.viscosity_pa_s"), v));
        }
        if let Some(m) = b.friction_wet {
            checks.push((ratio("binder.friction_wet", 0.0, 1.5), m));
        }
    }
    if let Some(e) = &scene.environment {
        checks.push((
            Quantity::temperature("environment.temperature_k"),
            e.temperature_k,
        ));
    }
    let k = &scene.packing;
    if let Some(phi) = k.packing_fraction {
        checks.push((ratio("packing.packing_fraction", 0.2, 0.7405), phi));
    }
    if let Some(z) = k.coordination {
        checks.push((ratio("packing.coordination", 1.0, 14.0), z));
    }
    checks.push((ratio("packing.shear_layers", 1.0, 100.0), k.shear_layers));
    if let Some(s1) = scene.stress.major_principal_stress_pa {
        checks.push((Quantity::stress("stress.major_principal_stress_pa"), s1));
    }
    if let Some(rate) = scene.stress.shear_rate_1_s {
        checks.push((ratio("stress.shear_rate_1_s", 1e-6, 1e5), rate));
    }
    if let Some(kappa) = scene.stress.consolidation_coefficient {
        checks.push((ratio("stress.consolidation_coefficient", 0.0, 10.0), kappa));
    }
    checks
        .iter()
        .filter_map(|(q, v)| Some((q.name, q.check(*v)?)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_slips_users_make_are_named_and_the_examples_are_clean() {
        let mut s = Scene::default_scene().unwrap();
        let binder = s.binder.as_mut().unwrap();
        binder.surface_tension_n_m = 30.0;
        let w = scene_warnings(&s);
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(w[0].contains("30e-3 N/m (mN/m)"), "{w:?}");
        let mut s = Scene::default_scene().unwrap();
        s.environment = Some(crate::scene::Environment {
            relative_humidity: Some(0.5),
            temperature_k: 20.0,
            water_contact_angle_deg: 0.0,
        });
        assert!(scene_warnings(&s)[0].contains("20 °C = 293.15 K"));
        for example in [
            "dry_glass_beads",
            "humid_quartz",
            "oiled_glass_beads",
            "bimodal_glass_beads",
        ] {
            let path = format!(
                "{}/../../examples/{example}.toml",
                env!("CARGO_MANIFEST_DIR")
            );
            let text = std::fs::read_to_string(path).unwrap();
            let s = Scene::from_toml_str(&text).unwrap();
            assert!(
                scene_warnings(&s).is_empty(),
                "{example}: {:?}",
                scene_warnings(&s)
            );
        }
    }
}
