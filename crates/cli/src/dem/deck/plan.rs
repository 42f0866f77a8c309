//! Every number of a packing deck, decided once from the scene, its `[dem]` settings and N:
//! the size classes, the box, the time step, the compression rates and the liquid of the
//! cohesion model. The deck text ([`super::text`]) and `deck.json` only write them out.

use crate::dem::engine_law::{
    ENGINE_FOUR_THIRDS, ENGINE_SMALLEST_BRIDGE_M3, ENGINE_SMALLEST_REGION_M3,
    bond_volume_per_content, engine_rounded_content, engine_rupture_m, type_angle_deg,
};
use crate::error::CliError;
use cohesion_perc::scene::Scene;
use cohesion_perc::scene::dem::DemSettings;
use serde::Serialize;

/// Packing fraction at insertion: loose enough for random sequential insertion of any
/// mixture to place every sphere without overlap.
pub const INSERTION_PACKING_FRACTION: f64 = 0.15;
/// Inertial number I = γ̇ d √(ρ/P) of the slow compression: below 1e-3 a packing is
/// quasi-static (GDR MiDi, Eur. Phys. J. E 14 (2004) 341).
pub const QUASI_STATIC_INERTIAL_NUMBER: f64 = 1e-3;
/// Time step as a fraction of the Rayleigh time of the smallest sphere.
pub const RAYLEIGH_FRACTION: f64 = 0.15;
/// Most spheres a deck may hold.
pub const MAX_PARTICLES: usize = 10_000_000;

/// One size class of the deck.
#[derive(Debug, Clone, Serialize)]
pub struct DeckClass {
    /// Diameter (m).
    pub diameter_m: f64,
    /// Mass fraction.
    pub mass_fraction: f64,
}

/// The liquid bridges: `easo/capillary/viscous` switched on.
#[derive(Debug, Clone, Serialize)]
pub struct Cohesion {
    /// Liquid volume per solid volume of each sphere at insertion: C·ρ_s/ρ_l, rounded to the
    /// engine's 7 digits.
    pub liquid_content: f64,
    /// γ (N/m).
    pub surface_tension_n_m: f64,
    /// θ (degrees) the bridges have.
    pub contact_angle_deg: f64,
    /// The per-type angle written so that the engine's ½θ₁θ₂ is θ (degrees).
    pub type_angle_deg: f64,
    /// η (Pa·s); 0 without `binder.viscosity_pa_s`.
    pub viscosity_pa_s: f64,
    /// The engine's bridge cut-off, in units of r_i + r_j: above the longest rupture distance.
    pub max_separation_ratio: f64,
    /// The smallest and largest bridge volumes between classes at insertion (m³).
    pub bridge_volume_range_m3: [f64; 2],
}

/// Every number of the deck.
#[derive(Debug, Clone, Serialize)]
pub struct DeckPlan {
    /// Spheres to insert.
    pub n: usize,
    /// The classes (mass fractions > 0).
    pub classes: Vec<DeckClass>,
    /// ρ_s (kg/m³).
    pub density_kg_m3: f64,
    /// The `[dem]` settings, each with its source.
    pub settings: DemSettings,
    /// Sauter mean diameter d₃₂ (m): the length of the rates.
    pub sauter_diameter_m: f64,
    /// Edge of the cubic periodic box at insertion (m).
    pub box_m: f64,
    /// Packing fraction at insertion: [`INSERTION_PACKING_FRACTION`], lower where the engine's
    /// smallest insertion region needs a larger box.
    pub insertion_packing_fraction: f64,
    /// Rayleigh time of the smallest sphere (s) and the time step (s).
    pub rayleigh_time_s: f64,
    /// Time step (s).
    pub timestep_s: f64,
    /// Compression strain rates (1/s): fast while the spheres barely touch, slow (quasi-static)
    /// after, fine within half of the target pressure.
    pub strain_rates_1_s: [f64; 3],
    /// Steps between pressure checks.
    pub stage_steps: u64,
    /// Steps of relaxation at constant volume once the target is reached.
    pub relax_steps: u64,
    /// Most compression stages before the deck stops.
    pub max_stages: u64,
    /// Steps between snapshots in `dump.packing`.
    pub dump_every: u64,
    /// Mean Hertz overlap at the target pressure, fraction of the radius (for d₃₂).
    pub overlap_ratio: f64,
    /// The liquid bridges, or None (dry, or a liquid that does not wet).
    pub cohesion: Option<Cohesion>,
    /// What was decided and why (one line each).
    pub notes: Vec<String>,
    /// Valid but likely slips (one line each).
    pub warnings: Vec<String>,
}

/// Rayleigh time (s) of a sphere of `radius_m`, density (kg/m³), Young's modulus (Pa) and
/// Poisson ratio: the DEM time-step scale of surface waves.
///
/// # Formula
/// T_R = π R √(ρ/G) / (0.1631 ν + 0.8766), G = E/(2(1 + ν)).
///
/// # References
/// Y. Li, Y. Xu, C. Thornton, Powder Technol. 160 (2005) 219 (the Rayleigh time step).
fn rayleigh_time_s(radius_m: f64, density_kg_m3: f64, youngs_pa: f64, nu: f64) -> f64 {
    let shear_pa = youngs_pa / (2.0 * (1.0 + nu));
    std::f64::consts::PI * radius_m * (density_kg_m3 / shear_pa).sqrt() / (0.1631 * nu + 0.8766)
}

/// Mean sphere volume (m³, by number), Sauter diameter d₃₂, smallest and largest diameter (m)
/// of the classes; numbers from mass fractions, n_i ∝ w_i / d_i³.
fn sizes(classes: &[DeckClass]) -> (f64, f64, f64, f64) {
    let weights: Vec<f64> = classes
        .iter()
        .map(|c| c.mass_fraction / c.diameter_m.powi(3))
        .collect();
    let total: f64 = weights.iter().sum();
    let mean_volume: f64 = classes
        .iter()
        .zip(&weights)
        .map(|(c, w)| w / total * std::f64::consts::PI / 6.0 * c.diameter_m.powi(3))
        .sum();
    let sauter = 1.0
        / classes
            .iter()
            .map(|c| c.mass_fraction / c.diameter_m)
            .sum::<f64>();
    let d_min = classes
        .iter()
        .map(|c| c.diameter_m)
        .fold(f64::INFINITY, f64::min);
    let d_max = classes.iter().map(|c| c.diameter_m).fold(0.0, f64::max);
    (mean_volume, sauter, d_min, d_max)
}

impl DeckPlan {
    /// Decides every number of the deck of `n` spheres for `scene`.
    pub fn new(scene: &Scene, n: usize) -> Result<Self, CliError> {
        if !(10..=MAX_PARTICLES).contains(&n) {
            return Err(CliError::input(format!(
                "--n = {n} is out of range: must be in [10, {MAX_PARTICLES}]"
            )));
        }
        let classes: Vec<DeckClass> = scene
            .particles
            .diameters_and_mass_fractions()
            .ok_or_else(|| CliError::input("the scene has no particle sizes"))?
            .into_iter()
            .filter(|&(_, w)| w > 0.0)
            .map(|(diameter_m, mass_fraction)| DeckClass {
                diameter_m,
                mass_fraction,
            })
            .collect();
        let settings = scene.dem_settings();
        let density = scene.particles.density_kg_m3;
        let (mean_volume, sauter, d_min, d_max) = sizes(&classes);
        let solid = n as f64 * mean_volume;
        // The engine inserts in the box less a largest radius at each face, and refuses such a
        // region below 1e-10 m³: small spheres get a larger, looser box (twice that margin).
        let box_m = (solid / INSERTION_PACKING_FRACTION)
            .cbrt()
            .max((2.0 * ENGINE_SMALLEST_REGION_M3).cbrt() + d_max);
        let insertion_packing_fraction = solid / box_m.powi(3);
        let dense_box = (solid / 0.64).cbrt();
        if dense_box < 4.0 * d_max {
            return Err(CliError::input(format!(
                "--n = {n} is too few: the dense periodic box would be {:.2} of the largest diameters wide, at least 4 are needed (give more spheres)",
                dense_box / d_max
            )));
        }
        let youngs = settings.youngs_modulus_pa.value;
        let nu = settings.poisson_ratio.value;
        let rayleigh = rayleigh_time_s(0.5 * d_min, density, youngs, nu);
        let timestep = RAYLEIGH_FRACTION * rayleigh;
        let pressure = settings.pressure_pa.value;
        let inertial_time = sauter * (density / pressure).sqrt();
        let slow = QUASI_STATIC_INERTIAL_NUMBER / inertial_time;
        let relax_steps = ((20.0 * inertial_time / timestep).ceil() as u64).max(1000);
        let overlap_ratio = settings.hertz_overlap_ratio(0.5 * sauter, 0.64, 6.0);
        let mut plan = Self {
            n,
            classes,
            density_kg_m3: density,
            settings,
            sauter_diameter_m: sauter,
            box_m,
            insertion_packing_fraction,
            rayleigh_time_s: rayleigh,
            timestep_s: timestep,
            strain_rates_1_s: [30.0 * slow, slow, 0.2 * slow],
            stage_steps: 100,
            relax_steps,
            max_stages: 20_000,
            dump_every: 10_000,
            overlap_ratio,
            cohesion: None,
            notes: Vec::new(),
            warnings: Vec::new(),
        };
        plan.check_overlap()?;
        plan.cohesion = plan.cohesion_of(scene);
        plan.note_settings();
        Ok(plan)
    }

    /// Overlaps at the target pressure: refused where `contacts` would refuse the packing
    /// (beyond 10 % of the radius), a warning above 2 %.
    fn check_overlap(&mut self) -> Result<(), CliError> {
        let s = &self.settings;
        let pct = 100.0 * self.overlap_ratio;
        let what = format!(
            "Young's modulus {:.3e} Pa ({}) at {:.3e} Pa ({}) gives mean Hertz overlaps of {pct:.2} % of the radius",
            s.youngs_modulus_pa.value,
            s.youngs_modulus_pa.from,
            s.pressure_pa.value,
            s.pressure_pa.from
        );
        if self.overlap_ratio > 0.1 {
            return Err(CliError::input(format!(
                "{what}: more than 10 %; give a larger dem.youngs_modulus_pa (or a lower dem.pressure_pa)"
            )));
        }
        if self.overlap_ratio > 0.02 {
            self.warnings.push(format!(
                "{what}: contacts that deep change the contact network; a larger dem.youngs_modulus_pa keeps them below 1 % (the time step shrinks as E^-1/2)"
            ));
        }
        Ok(())
    }

    /// The bridges of a non-volatile wetting binder, or None with the reason in the notes.
    fn cohesion_of(&mut self, scene: &Scene) -> Option<Cohesion> {
        let Some(b) = scene.binder.as_ref().filter(|b| b.mass_fraction > 0.0) else {
            let rh = scene.environment.as_ref().and_then(|e| e.relative_humidity);
            self.notes.push(match (&scene.binder, rh) {
                (Some(_), _) => "cohesion off: binder.mass_fraction = 0".into(),
                (None, Some(rh)) => format!("cohesion off: no binder (the engine has no model of water condensed from humid air, relative humidity {rh})"),
                (None, None) => "cohesion off: the scene is dry (no binder)".into(),
            });
            return None;
        };
        if b.contact_angle_deg >= 90.0 {
            self.notes.push(format!(
                "cohesion off: binder.contact_angle_deg = {} does not wet the particles (no attractive bridge)",
                b.contact_angle_deg
            ));
            return None;
        }
        if b.contact_angle_deg > 50.0 {
            self.warnings.push(format!(
                "binder.contact_angle_deg = {}: the engine's Soulie fit was made for 0-50 degrees; beyond it the force is extrapolated (docs/liggghts.md)",
                b.contact_angle_deg
            ));
        }
        if b.volatile {
            self.warnings.push("binder.volatile = true: the engine's bridges keep their volume (the scene's volatile bridges keep their radius)".into());
        }
        let theta = b.contact_angle_deg.to_radians();
        let content = engine_rounded_content(
            b.mass_fraction * scene.particles.density_kg_m3 / b.density_kg_m3,
        );
        let mut volumes = Vec::new();
        let mut reach: f64 = 1.0;
        for ci in &self.classes {
            for cj in &self.classes {
                let (ri, rj) = (0.5 * ci.diameter_m, 0.5 * cj.diameter_m);
                let v = content * bond_volume_per_content(ri, rj, ENGINE_FOUR_THIRDS);
                volumes.push(v);
                reach = reach.max(1.0 + 1.1 * engine_rupture_m(v, theta) / (ri + rj));
            }
        }
        let lo = volumes.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = volumes.iter().copied().fold(0.0, f64::max);
        if lo < ENGINE_SMALLEST_BRIDGE_M3 {
            self.warnings.push(format!(
                "the smallest bridges hold {lo:.2e} m3 of liquid, below the engine's limit of {ENGINE_SMALLEST_BRIDGE_M3:.0e} m3: the engine computes no force for them"
            ));
        }
        self.notes.push(format!(
            "cohesion easo/capillary/viscous: liquid content {content:.6e} = binder.mass_fraction x particles.density_kg_m3 / binder.density_kg_m3 (liquid volume per solid volume); bridges of {lo:.3e} to {hi:.3e} m3 at insertion (each sphere gives half the liquid of the cap its neighbour subtends, so the liquid of a bridge is not the scene's C split over its contacts)"
        ));
        Some(Cohesion {
            liquid_content: content,
            surface_tension_n_m: b.surface_tension_n_m,
            contact_angle_deg: b.contact_angle_deg,
            type_angle_deg: type_angle_deg(theta),
            viscosity_pa_s: b.viscosity_pa_s.unwrap_or(0.0),
            max_separation_ratio: reach,
            bridge_volume_range_m3: [lo, hi],
        })
    }

    /// One note per `[dem]` setting: its value and where it came from.
    fn note_settings(&mut self) {
        let s = &self.settings;
        let line = |name: &str, r: &cohesion_perc::scene::dem::Resolved, extra: &str| {
            format!("{name} {:e} (from {}){extra}", r.value, r.from)
        };
        let softened = if s.youngs_modulus_pa.from == "default" {
            ": softened, glass is about 6.3e10 Pa; the time step grows as E^-1/2"
        } else {
            ""
        };
        let notes = [
            line("Young's modulus (Pa)", &s.youngs_modulus_pa, softened),
            line("Poisson ratio", &s.poisson_ratio, ""),
            line("restitution", &s.restitution, ""),
            line("friction", &s.friction, ""),
            line("target pressure (Pa)", &s.pressure_pa, ""),
        ];
        self.notes.extend(notes);
    }
}
