//! `[dem]`: the contact mechanics a DEM engine needs beyond what PERC uses (stiffness,
//! restitution, friction) and the protocol that makes the packing, each with a documented
//! default, resolved once into [`DemSettings`].

use super::Scene;
use crate::error::{PercError, Result, out_of_range};
use serde::{Deserialize, Serialize};

/// Young's modulus used when the scene gives none (Pa): a *softened* stiffness. Glass is about
/// 6.3e10 Pa; DEM packings are made with moduli 10²–10⁴ times lower so that the time step (the
/// Rayleigh time scales as E^(-1/2)) is 10–100 times longer, which leaves the contact network
/// unchanged while overlaps stay below about 1 % of the radius (checked for the target pressure
/// by [`DemSettings::hertz_overlap_ratio`]).
pub const SOFTENED_YOUNGS_MODULUS_PA: f64 = 1e8;
/// Poisson ratio used when the scene gives none (glass: 0.22–0.25).
pub const STANDARD_POISSON_RATIO: f64 = 0.25;
/// Normal coefficient of restitution used when the scene gives none.
pub const STANDARD_RESTITUTION: f64 = 0.5;
/// Friction coefficient used when the scene gives none anywhere (no `dem.friction`,
/// `binder.friction_wet` or `particles.friction_dry`).
pub const STANDARD_FRICTION: f64 = 0.5;
/// Target pressure of the compression when the scene gives none (Pa): 10 kPa, a shear-cell
/// consolidation stress.
pub const STANDARD_PRESSURE_PA: f64 = 1e4;

/// `[dem]` as the scene file gives it (every key optional).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Dem {
    /// Young's modulus of the particles (Pa); default [`SOFTENED_YOUNGS_MODULUS_PA`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub youngs_modulus_pa: Option<f64>,
    /// Poisson ratio; default [`STANDARD_POISSON_RATIO`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub poisson_ratio: Option<f64>,
    /// Normal coefficient of restitution; default [`STANDARD_RESTITUTION`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub restitution: Option<f64>,
    /// Sliding friction coefficient of the contacts; default the scene's own contact friction
    /// (`binder.friction_wet` with a binder, else `particles.friction_dry`), else
    /// [`STANDARD_FRICTION`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub friction: Option<f64>,
    /// Isotropic pressure the packing is compressed to (Pa); default
    /// `stress.major_principal_stress_pa`, else [`STANDARD_PRESSURE_PA`].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub pressure_pa: Option<f64>,
    /// Seed of the insertion (any positive integer; the engine's own seeds derive from it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u32>,
}

/// Where a resolved value came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Source {
    /// The `[dem]` table.
    Dem,
    /// Another key of the scene (named in [`Resolved::from`]).
    Scene,
    /// The documented default.
    Default,
}

/// One resolved value and where it came from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Resolved {
    /// The value (SI).
    pub value: f64,
    /// Its source.
    pub source: Source,
    /// The key it was taken from (a dotted path), or "default".
    pub from: &'static str,
}

impl Resolved {
    fn pick(
        dem: Option<f64>,
        dem_key: &'static str,
        scene: &[(Option<f64>, &'static str)],
        default: f64,
    ) -> Self {
        if let Some(value) = dem {
            return Self {
                value,
                source: Source::Dem,
                from: dem_key,
            };
        }
        for &(v, key) in scene {
            if let Some(value) = v {
                return Self {
                    value,
                    source: Source::Scene,
                    from: key,
                };
            }
        }
        Self {
            value: default,
            source: Source::Default,
            from: "default",
        }
    }
}

/// The DEM settings of a scene, every default applied once.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DemSettings {
    /// Young's modulus (Pa).
    pub youngs_modulus_pa: Resolved,
    /// Poisson ratio.
    pub poisson_ratio: Resolved,
    /// Normal coefficient of restitution.
    pub restitution: Resolved,
    /// Sliding friction coefficient.
    pub friction: Resolved,
    /// Target pressure (Pa).
    pub pressure_pa: Resolved,
    /// Insertion seed.
    pub seed: u32,
}

impl DemSettings {
    /// Mean Hertz overlap δ/R of two equal spheres of `radius_m` at the target pressure, for a
    /// packing of fraction `packing_fraction` and coordination `coordination`.
    ///
    /// # Formula
    /// Mean contact force ⟨F⟩ = P·π·d²/(φZ) (the virial of a monosize packing, d = 2R); Hertz
    /// with R* = R/2 and E* = E/(2(1 − ν²)): δ = (3⟨F⟩/(4E*√R*))^(2/3).
    ///
    /// # References
    /// Johnson, *Contact Mechanics* (1985), §4.2; Agnolin & Roux, Phys. Rev. E 76 (2007) 061302
    /// (the mean contact force of an isotropic packing).
    ///
    /// ```
    /// # use cohesion_perc::scene::Scene;
    /// let s = Scene::default_scene().unwrap().dem_settings();
    /// // 50 um glass beads at 20 kPa with the softened 1e8 Pa: overlaps of about 1 % of R.
    /// let ratio = s.hertz_overlap_ratio(25e-6, 0.64, 6.0);
    /// assert!(ratio > 0.005 && ratio < 0.02, "{ratio}");
    /// ```
    pub fn hertz_overlap_ratio(
        &self,
        radius_m: f64,
        packing_fraction: f64,
        coordination: f64,
    ) -> f64 {
        let d = 2.0 * radius_m;
        let force = self.pressure_pa.value * std::f64::consts::PI * d * d
            / (packing_fraction * coordination);
        let nu = self.poisson_ratio.value;
        let e_star = self.youngs_modulus_pa.value / (2.0 * (1.0 - nu * nu));
        let r_star = 0.5 * radius_m;
        let delta = (3.0 * force / (4.0 * e_star * r_star.sqrt())).powf(2.0 / 3.0);
        delta / radius_m
    }
}

impl Scene {
    /// The `[dem]` settings with every default applied (see [`Dem`] for each default).
    ///
    /// ```
    /// # use cohesion_perc::scene::{Scene, dem::Source};
    /// let s = Scene::default_scene().unwrap().dem_settings();
    /// assert_eq!(s.youngs_modulus_pa.source, Source::Default);
    /// assert_eq!(s.friction.from, "binder.friction_wet");
    /// assert_eq!(s.pressure_pa.value, 20000.0);
    /// ```
    pub fn dem_settings(&self) -> DemSettings {
        let dem = self.dem.clone().unwrap_or_default();
        let wet = self.binder.as_ref().and_then(|b| b.friction_wet);
        DemSettings {
            youngs_modulus_pa: Resolved::pick(
                dem.youngs_modulus_pa,
                "dem.youngs_modulus_pa",
                &[],
                SOFTENED_YOUNGS_MODULUS_PA,
            ),
            poisson_ratio: Resolved::pick(
                dem.poisson_ratio,
                "dem.poisson_ratio",
                &[],
                STANDARD_POISSON_RATIO,
            ),
            restitution: Resolved::pick(
                dem.restitution,
                "dem.restitution",
                &[],
                STANDARD_RESTITUTION,
            ),
            friction: Resolved::pick(
                dem.friction,
                "dem.friction",
                &[
                    (wet, "binder.friction_wet"),
                    (self.particles.friction_dry, "particles.friction_dry"),
                ],
                STANDARD_FRICTION,
            ),
            pressure_pa: Resolved::pick(
                dem.pressure_pa,
                "dem.pressure_pa",
                &[(
                    self.stress.major_principal_stress_pa,
                    "stress.major_principal_stress_pa",
                )],
                STANDARD_PRESSURE_PA,
            ),
            seed: dem.seed.unwrap_or(1),
        }
    }
}

/// `[dem]`: every value in its range, named by its dotted path.
pub(super) fn validate_dem(d: &Dem) -> Result<()> {
    let check = |name: &str, v: Option<f64>, ok: fn(f64) -> bool, valid: &'static str| match v {
        Some(x) if !(x.is_finite() && ok(x)) => Err(out_of_range(name, x, valid)),
        _ => Ok(()),
    };
    check(
        "dem.youngs_modulus_pa",
        d.youngs_modulus_pa,
        |x| (1e3..=1e13).contains(&x),
        "in [1e3, 1e13]",
    )?;
    check(
        "dem.poisson_ratio",
        d.poisson_ratio,
        |x| x > -1.0 && x < 0.5,
        "in (-1, 0.5)",
    )?;
    check(
        "dem.restitution",
        d.restitution,
        |x| x > 0.0 && x <= 1.0,
        "in (0, 1]",
    )?;
    check(
        "dem.friction",
        d.friction,
        |x| (0.0..=10.0).contains(&x),
        "in [0, 10]",
    )?;
    check(
        "dem.pressure_pa",
        d.pressure_pa,
        |x| x > 0.0 && x <= 1e9,
        "in (0, 1e9]",
    )?;
    if d.seed == Some(0) {
        return Err(PercError::Scene {
            location: String::new(),
            message: "dem.seed = 0 is out of range: must be a positive integer".into(),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::scene::DEFAULT_SCENE_TOML;

    fn scene_with(extra: &str) -> Result<Scene> {
        Scene::from_toml_str(&format!("{DEFAULT_SCENE_TOML}\n{extra}"))
    }

    #[test]
    fn each_setting_names_where_it_came_from() {
        let s = scene_with("[dem]\nfriction = 0.4\nyoungs_modulus_pa = 5e9\n")
            .unwrap()
            .dem_settings();
        assert_eq!((s.friction.value, s.friction.source), (0.4, Source::Dem));
        assert_eq!(s.youngs_modulus_pa.from, "dem.youngs_modulus_pa");
        assert_eq!(s.poisson_ratio.from, "default");
        // Without a binder the dry friction, without either the standard.
        let mut dry = Scene::default_scene().unwrap();
        dry.binder = None;
        assert_eq!(dry.dem_settings().friction.from, "particles.friction_dry");
        dry.particles.friction_dry = None;
        dry.stress.major_principal_stress_pa = None;
        let d = dry.dem_settings();
        assert_eq!(d.friction.value, STANDARD_FRICTION);
        assert_eq!(d.pressure_pa.value, STANDARD_PRESSURE_PA);
    }

    #[test]
    fn the_dem_table_round_trips_and_every_bound_is_named() {
        let s = scene_with("[dem]\nrestitution = 0.9\nseed = 7\n").unwrap();
        assert_eq!(Scene::from_toml_str(&s.to_toml().unwrap()).unwrap(), s);
        for (extra, key) in [
            ("[dem]\nyoungs_modulus_pa = 0\n", "dem.youngs_modulus_pa"),
            ("[dem]\npoisson_ratio = 0.5\n", "dem.poisson_ratio"),
            ("[dem]\nrestitution = 1.5\n", "dem.restitution"),
            ("[dem]\nfriction = -0.1\n", "dem.friction"),
            ("[dem]\npressure_pa = 0\n", "dem.pressure_pa"),
            ("[dem]\nseed = 0\n", "dem.seed"),
            ("[dem]\nprotocol = \"pour\"\n", "dem.protocol"),
        ] {
            let e = scene_with(extra).unwrap_err().to_string();
            assert!(e.contains(key), "{extra}: {e}");
        }
    }

    #[test]
    fn the_overlap_scales_as_hertz_says() {
        // delta ∝ (F/E*)^(2/3): 8 times the pressure gives 4 times the overlap; 8 times the
        // modulus a quarter of it.
        let base = Scene::default_scene().unwrap().dem_settings();
        let r0 = base.hertz_overlap_ratio(25e-6, 0.64, 6.0);
        let mut p = base.clone();
        p.pressure_pa.value *= 8.0;
        let mut e = base.clone();
        e.youngs_modulus_pa.value *= 8.0;
        assert!((p.hertz_overlap_ratio(25e-6, 0.64, 6.0) / r0 - 4.0).abs() < 1e-12);
        assert!((e.hertz_overlap_ratio(25e-6, 0.64, 6.0) / r0 - 0.25).abs() < 1e-12);
        // The same ratio for any radius (forces grow as d², Hertz overlaps as (F/R²)^(2/3)).
        assert!((base.hertz_overlap_ratio(5e-6, 0.64, 6.0) / r0 - 1.0).abs() < 1e-12);
    }
}
