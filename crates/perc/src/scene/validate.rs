//! The range of every scene value; errors name the dotted TOML path.

use super::{Binder, Environment, Packing, Particles, Scene, SizeClass, Stress};
use crate::error::{PercError, Result, out_of_range};

impl Scene {
    /// Checks every value against its range; the error names the dotted path.
    pub fn validate(&self) -> Result<()> {
        validate_particles(&self.particles, self.size_distribution.is_some())?;
        if let Some(b) = &self.binder {
            validate_binder(b)?;
        }
        if let Some(e) = &self.environment {
            validate_environment(e)?;
        }
        validate_packing(&self.packing)?;
        validate_stress(&self.stress)?;
        if let Some(d) = &self.dem {
            super::dem::validate_dem(d)?;
        }
        if let Some(t) = self.model.tolerance
            && !(t.is_finite() && t > 0.0 && t < 1.0)
        {
            return Err(out_of_range("model.tolerance", t, "in (0, 1)"));
        }
        Ok(())
    }
}

/// `[particles]`.
/// `loaded`: the classes of `size_distribution_file` have been read into `classes`.
fn validate_particles(p: &Particles, loaded: bool) -> Result<()> {
    positive("particles.density_kg_m3", p.density_kg_m3)?;
    match (&p.diameter_m, &p.classes, &p.size_distribution_file, loaded) {
        (Some(d), None, None, _) => positive("particles.diameter_m", *d)?,
        (None, Some(classes), None, _) | (None, Some(classes), Some(_), true) => {
            validate_classes(classes)?;
        }
        (None, None, Some(_), _) => {}
        (None, None, None, _) => {
            return Err(PercError::Scene {
                location: String::new(),
                message: "particles: missing diameter_m (or a [[particles.classes]] list, or a size_distribution_file)".into(),
            });
        }
        _ => {
            let given: Vec<&str> = [
                (p.diameter_m.is_some(), "particles.diameter_m"),
                (p.classes.is_some(), "particles.classes"),
                (
                    p.size_distribution_file.is_some(),
                    "particles.size_distribution_file",
                ),
            ]
            .iter()
            .filter_map(|&(is, name)| is.then_some(name))
            .collect();
            return Err(PercError::Scene {
                location: String::new(),
                message: format!(
                    "{} are {} given: give one of particles.diameter_m, [[particles.classes]] and particles.size_distribution_file",
                    given.join(" and "),
                    if given.len() == 2 { "both" } else { "all" }
                ),
            });
        }
    }
    if p.size_distribution_classes == Some(0) {
        return Err(out_of_range(
            "particles.size_distribution_classes",
            0.0,
            ">= 1",
        ));
    }
    if p.size_distribution_classes.is_some() && p.size_distribution_file.is_none() {
        return Err(PercError::Scene {
            location: String::new(),
            message: "particles.size_distribution_classes needs particles.size_distribution_file"
                .into(),
        });
    }
    if let Some(a) = p.hamaker_j {
        finite("particles.hamaker_j", a)?;
    }
    if let Some(r) = p.roughness_rms_m {
        positive("particles.roughness_rms_m", r)?;
    }
    if let Some(l) = p.asperity_spacing_m {
        positive("particles.asperity_spacing_m", l)?;
    }
    if let Some(h) = p.closest_approach_m {
        positive("particles.closest_approach_m", h)?;
    }
    if let Some(m) = p.friction_dry {
        non_negative("particles.friction_dry", m)?;
    }
    Ok(())
}

/// `[[particles.classes]]`: at most MAX_CLASSES, diameters positive, mass fractions summing to 1.
fn validate_classes(classes: &[SizeClass]) -> Result<()> {
    if classes.is_empty() {
        return Err(PercError::Scene {
            location: String::new(),
            message: "particles.classes is empty: give at least one class".into(),
        });
    }
    let max = cohesion_packing::psd::MAX_CLASSES;
    if classes.len() > max {
        return Err(PercError::Scene {
            location: String::new(),
            message: format!(
                "particles.classes has {} classes, more than the limit of {max}",
                classes.len()
            ),
        });
    }
    let mut sum = 0.0;
    for (i, c) in classes.iter().enumerate() {
        positive(&format!("particles.classes[{i}].diameter_m"), c.diameter_m)?;
        in_closed(
            &format!("particles.classes[{i}].mass_fraction"),
            c.mass_fraction,
            0.0,
            1.0,
            "in [0, 1]",
        )?;
        sum += c.mass_fraction;
    }
    if (sum - 1.0).abs() > 1e-6 {
        return Err(out_of_range(
            "particles.classes[].mass_fraction (sum)",
            sum,
            "1 (within 1e-6)",
        ));
    }
    Ok(())
}

/// `[binder]`.
fn validate_binder(b: &Binder) -> Result<()> {
    non_negative("binder.mass_fraction", b.mass_fraction)?;
    positive("binder.density_kg_m3", b.density_kg_m3)?;
    positive("binder.surface_tension_n_m", b.surface_tension_n_m)?;
    in_closed(
        "binder.contact_angle_deg",
        b.contact_angle_deg,
        0.0,
        180.0,
        "in [0, 180]",
    )?;
    if let Some(m) = b.friction_wet {
        non_negative("binder.friction_wet", m)?;
    }
    if let Some(v) = b.viscosity_pa_s {
        non_negative("binder.viscosity_pa_s", v)?;
    }
    Ok(())
}

/// `[environment]`.
fn validate_environment(e: &Environment) -> Result<()> {
    if let Some(rh) = e.relative_humidity
        && !(rh.is_finite() && (0.0..1.0).contains(&rh))
    {
        return Err(out_of_range(
            "environment.relative_humidity",
            rh,
            "in [0, 1)",
        ));
    }
    positive("environment.temperature_k", e.temperature_k)?;
    in_closed(
        "environment.water_contact_angle_deg",
        e.water_contact_angle_deg,
        0.0,
        180.0,
        "in [0, 180]",
    )?;
    Ok(())
}

/// `[packing]`.
fn validate_packing(k: &Packing) -> Result<()> {
    if let Some(phi) = k.packing_fraction
        && !(phi.is_finite() && phi > 0.0 && phi < crate::chain::HEXAGONAL_PACKING_FRACTION)
    {
        return Err(out_of_range(
            "packing.packing_fraction",
            phi,
            "in (0, 0.7405) (below hexagonal close packing)",
        ));
    }
    if let Some(z) = k.coordination {
        positive("packing.coordination", z)?;
    }
    positive("packing.shear_layers", k.shear_layers)?;
    if let Some(t) = k.tolerance
        && !(t.is_finite() && t > 0.0 && t < 1.0)
    {
        return Err(out_of_range("packing.tolerance", t, "in (0, 1)"));
    }
    if !(k.rupture_probability > 0.0 && k.rupture_probability <= 1.0) {
        return Err(out_of_range(
            "packing.rupture_probability",
            k.rupture_probability,
            "in (0, 1]",
        ));
    }
    Ok(())
}

/// `[stress]`.
fn validate_stress(s: &Stress) -> Result<()> {
    if !(s.yield_locus_angle_deg.is_finite() && (0.0..90.0).contains(&s.yield_locus_angle_deg)) {
        return Err(out_of_range(
            "stress.yield_locus_angle_deg",
            s.yield_locus_angle_deg,
            "in [0, 90)",
        ));
    }
    if let Some(x) = s.major_principal_stress_pa {
        positive("stress.major_principal_stress_pa", x)?;
    }
    if let Some(x) = s.shear_rate_1_s {
        non_negative("stress.shear_rate_1_s", x)?;
    }
    if let Some(x) = s.consolidation_coefficient {
        non_negative("stress.consolidation_coefficient", x)?;
    }
    Ok(())
}

fn positive(name: &str, v: f64) -> Result<()> {
    // Subnormal values have lost their digits; their powers underflow to a silent 0.
    if v.is_finite() && v >= f64::MIN_POSITIVE {
        Ok(())
    } else {
        Err(out_of_range(name, v, "> 0 and finite (not subnormal)"))
    }
}

fn non_negative(name: &str, v: f64) -> Result<()> {
    if v.is_finite() && v >= 0.0 {
        Ok(())
    } else {
        Err(out_of_range(name, v, ">= 0 and finite"))
    }
}

fn finite(name: &str, v: f64) -> Result<()> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(out_of_range(name, v, "finite"))
    }
}

fn in_closed(name: &str, v: f64, lo: f64, hi: f64, valid: &'static str) -> Result<()> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(out_of_range(name, v, valid))
    }
}
