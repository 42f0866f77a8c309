//! Only what a scene needs: the planner decides which terms a scene includes, says why it
//! included or skipped each, warns where the scene leaves a model's validity domain, and
//! evaluates the strength.
//!
//! One code path serves both a full report ([`evaluate_scene`]) and the fast path of sweeps
//! ([`evaluate_terms`]); the notes are only formatted when a report is being built.

use crate::chain::{
    bridge_energy_j, bridge_volume_m3, bridges_per_area_m2, elementary_step_m,
    half_filling_angle_rad,
};
use crate::comparators::{jenike, mohr_coulomb, rumpf, schubert};
use crate::consolidation::{FlowFunction, adhesion_factor, contact_normal_force_n};
use crate::error::{PercError, Result};
use crate::extended::{
    ContactLaw, StrengthTerms, dry_contact, viscous_bridge_energy_j, zone_strength,
};
use crate::scene::Scene;
use cohesion_forces::capillary::kelvin::{Condensate, critical_relative_humidity, kelvin_radius_m};
use cohesion_forces::capillary::kelvin_meniscus::kelvin_meniscus_work_j;
use cohesion_forces::capillary::model::CapillaryModelKind;
use cohesion_forces::capillary::rupture::lian_rupture_distance_m;
use cohesion_forces::capillary::work::work_of_separation;
use cohesion_forces::capillary::young_laplace_pressure::ConstantPressureFamily;
use cohesion_forces::vdw::roughness::{ASPERITY_HEIGHT_PER_RMS, Roughness, roughness_factor};
use cohesion_forces::{Bridge, CapillaryModel, ContactAngle, Geometry};
use cohesion_packing::coordination::monosize::MonosizeCoordination;
use core::f64::consts::PI;
use serde::Serialize;

/// Packing fraction assumed when the scene gives none: random close packing of monosize spheres.
pub const DEFAULT_PACKING_FRACTION: f64 = 0.64;
/// Closest approach of dry contacts when the scene gives none (m).
pub const DEFAULT_CLOSEST_APPROACH_M: f64 = 0.3e-9;
/// Half-filling angle above which "α ≪ 1" is no longer a fair assumption (rad, 20°).
pub const ALPHA_NOT_SMALL_RAD: f64 = 0.35;
/// Half-filling angle at which neighbouring bridges touch in a Z ≈ 6 packing (rad, 30°).
pub const BRIDGE_COALESCENCE_RAD: f64 = PI / 6.0;
/// Saturation above which the pendular regime ends (funicular state).
pub const FUNICULAR_SATURATION: f64 = 0.3;

/// A term left out, and why.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Skipped {
    /// The term (`capillary`, `van_der_waals`, `friction`, `viscous`).
    pub term: String,
    /// Why it was left out.
    pub why: String,
}

/// Rumpf and Schubert with the same contacts, for comparison.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Comparators {
    /// Rumpf tensile strength with the mean bond force of the scene (Pa).
    pub rumpf_tensile_pa: f64,
    /// Rumpf, turned into f_c by the Mohr–Coulomb identity (Pa).
    pub rumpf_fc_pa: f64,
    /// Schubert's capillary-state tensile strength (binder scenes only) (Pa).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub schubert_tensile_pa: Option<f64>,
    /// Schubert, turned into f_c by the Mohr–Coulomb identity (Pa).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub schubert_fc_pa: Option<f64>,
}

/// Intermediate quantities a user may want to check.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Details {
    /// Packing fraction used.
    pub packing_fraction: f64,
    /// Coordination number used.
    pub coordination: f64,
    /// Fraction of contacts bridged by liquid.
    pub wet_fraction: f64,
    /// Volume of one bridge (m³), 0 when dry.
    pub bridge_volume_m3: f64,
    /// Half-filling angle of a bridge at contact (rad), 0 when dry.
    pub half_filling_angle_rad: f64,
    /// Liquid saturation of the pores.
    pub saturation: f64,
    /// Roughness factor K of dry contacts (1 = smooth).
    pub roughness_factor: f64,
    /// Critical humidity of the surface for condensation, when humidity matters.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical_relative_humidity: Option<f64>,
    /// Bridges per unit area of a shear plane (1/m²).
    pub bridges_per_area_m2: f64,
    /// Elementary step of the zone (m).
    pub elementary_step_m: f64,
}

/// One class of a polydisperse powder.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ClassStrength {
    /// Diameter (m).
    pub diameter_m: f64,
    /// Mass fraction.
    pub mass_fraction: f64,
    /// f_c of a monosize powder of this class (Pa).
    pub fc_pa: f64,
}

/// Everything `cohesion strength` reports.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct StrengthReport {
    /// Unconfined yield strength (Pa).
    pub fc_pa: f64,
    /// Its terms (Pa).
    pub terms: StrengthTerms,
    /// ffc = σ₁/f_c when the scene gives σ₁ and f_c > 0.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ffc: Option<f64>,
    /// Jenike class, with the scheme named.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flowability: Option<String>,
    /// The models and values the engine used, and why.
    pub models_used: Vec<String>,
    /// Terms left out, and why.
    pub skipped: Vec<Skipped>,
    /// Where the scene leaves a model's validity domain, and inputs that look like slips.
    pub warnings: Vec<String>,
    /// Why `fc_pa` is not a prediction (empty when it is): a state no model result may
    /// describe (f_c above σ₁), or a scene outside the pendular bridge model. Readers must
    /// check it before using the number.
    pub invalid: Vec<String>,
    /// The assumptions behind the result.
    pub assumptions: Vec<String>,
    /// Intermediate values (of the first class for a mixture).
    pub details: Details,
    /// Classic comparators with the same contacts.
    pub comparators: Comparators,
    /// Per-class strengths of a polydisperse powder.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub classes: Vec<ClassStrength>,
    /// The linear flow function f_c(σ₁) when the scene gives a contact consolidation
    /// coefficient (monosize scenes with dry contacts); `fc_pa` is then its value at σ₁.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub flow_function: Option<FlowFunction>,
}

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
    fn name(self) -> &'static str {
        match self {
            Self::Perc => "perc",
            Self::PercExtended => "perc-extended",
            Self::PercWeighted => "perc-weighted",
            Self::PercContactResolved => "perc-contact-resolved",
            Self::Rumpf => "rumpf",
        }
    }
}

/// Collects notes only when a report is wanted.
pub(crate) struct Notes {
    pub(crate) enabled: bool,
    pub(crate) used: Vec<String>,
    pub(crate) skipped: Vec<Skipped>,
    pub(crate) warnings: Vec<String>,
}

impl Notes {
    pub(crate) fn new(enabled: bool) -> Self {
        Self {
            enabled,
            used: Vec::new(),
            skipped: Vec::new(),
            warnings: Vec::new(),
        }
    }
    pub(crate) fn used(&mut self, f: impl FnOnce() -> String) {
        if self.enabled {
            self.used.push(f());
        }
    }
    pub(crate) fn skip(&mut self, term: &str, f: impl FnOnce() -> String) {
        if self.enabled {
            self.skipped.push(Skipped {
                term: term.to_owned(),
                why: f(),
            });
        }
    }
    pub(crate) fn warn(&mut self, f: impl FnOnce() -> String) {
        if self.enabled {
            self.warnings.push(f());
        }
    }
}

/// What one monosize evaluation produced.
struct Mono {
    terms: StrengthTerms,
    details: Details,
    flow: Option<FlowFunction>,
    wet_force_n: f64,
    dry_force_n: f64,
    surface_tension_n_m: Option<f64>,
}

fn choose_model(scene: &Scene) -> Result<StrengthModel> {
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

fn angle(path: &str, deg: f64) -> Result<ContactAngle> {
    ContactAngle::from_degrees(deg)
        .map_err(|_| crate::error::out_of_range(path, deg, "in [0, 180]"))
}

/// The wet and dry contact laws of one pair of spheres (R₁, R₂) in a scene.
pub(crate) struct Laws {
    pub(crate) wet: ContactLaw,
    pub(crate) dry: ContactLaw,
    pub(crate) wet_fraction: f64,
    pub(crate) bridge_volume: f64,
    pub(crate) alpha: f64,
    pub(crate) saturation: f64,
    pub(crate) critical_rh: Option<f64>,
    pub(crate) surface_tension: Option<f64>,
    pub(crate) k_factor: f64,
}

/// Contact laws of a pair: bridge volume from the chain (monosize) or given (mixtures).
#[allow(clippy::too_many_arguments)]
pub(crate) fn contact_laws(
    scene: &Scene,
    liquid: &Liquid,
    r1: f64,
    r2: f64,
    bridge_volume_override: Option<f64>,
    coordination: f64,
    porosity: f64,
    basic_only: bool,
    notes: &mut Notes,
) -> Result<Laws> {
    let p = &scene.particles;
    let pair = Geometry::sphere_sphere(r1, r2)?;
    let r_star = pair.harmonic_radius_m();
    let h0 = p.closest_approach_m.unwrap_or(DEFAULT_CLOSEST_APPROACH_M);
    // --- wet contacts ------------------------------------------------------------------------
    let mut wet = ContactLaw::default();
    let mut bridge_volume = 0.0;
    let mut alpha = 0.0;
    let mut saturation = 0.0;
    let mut critical_rh = None;
    let mut surface_tension = None;
    let wet_fraction = match *liquid {
        Liquid::Dry => 0.0,
        Liquid::Binder => {
            let b = scene
                .binder
                .as_ref()
                .ok_or_else(|| PercError::Unsupported {
                    model: "planner",
                    reason: "binder vanished".into(),
                })?;
            let theta = angle("binder.contact_angle_deg", b.contact_angle_deg)?;
            surface_tension = Some(b.surface_tension_n_m);
            bridge_volume = match bridge_volume_override {
                Some(v) => v,
                None => bridge_volume_m3(
                    pair.smaller_radius_m(),
                    b.mass_fraction,
                    p.density_kg_m3,
                    b.density_kg_m3,
                    coordination,
                ),
            };
            alpha = half_filling_angle_rad(bridge_volume, r_star);
            saturation =
                schubert::saturation(b.mass_fraction, porosity, p.density_kg_m3, b.density_kg_m3);
            if !(saturation <= 1.0) {
                // More liquid than pore space: no bridge model, pendular or not, describes it.
                let largest = porosity * b.density_kg_m3 / ((1.0 - porosity) * p.density_kg_m3);
                return Err(PercError::Scene {
                    location: String::new(),
                    message: format!(
                        "binder.mass_fraction = {} fills {:.4e} times the pore space (saturation above 1): at packing fraction {:.3} it must be at most {largest:.4} (the pendular bridge model holds up to saturation {FUNICULAR_SATURATION}, mass fraction {:.4})",
                        cohesion_forces::error::brief(b.mass_fraction),
                        saturation,
                        1.0 - porosity,
                        FUNICULAR_SATURATION * largest
                    ),
                });
            }
            let energy_route = scene.model.bridge_energy.as_deref().unwrap_or("surface");
            let bridge = Bridge::new(pair, bridge_volume, theta, b.surface_tension_n_m)?;
            let boundary = if b.volatile {
                "constant radius (volatile binder)"
            } else {
                "constant volume (non-volatile binder)"
            };
            match energy_route {
                "surface" => {
                    wet.bond_energy_j =
                        bridge_energy_j(b.surface_tension_n_m, r_star, alpha, theta);
                    wet.pull_off_force_n = bridge.derjaguin_contact_force_n();
                    notes.used(|| {
                        format!(
                            "capillary: seed surface energy E1 = 2 pi gamma R^2 alpha^2 cos(theta) = {:.4e} J per bridge, V1 = {bridge_volume:.4e} m3 from the binder shared by n/2 bridges, {boundary}",
                            wet.bond_energy_j
                        )
                    });
                }
                "work-of-separation" => {
                    // auto: with model.tolerance, per gap the cheapest model whose measured error
                    // is within it (the exact solver otherwise); without, constant radius for a
                    // volatile binder and the seed's energy route for a non-volatile one.
                    let auto_model;
                    let kind: &dyn CapillaryModel = match (
                        scene.model.capillary.as_deref().unwrap_or("auto"),
                        scene.model.tolerance,
                    ) {
                        ("auto", Some(tol)) if !b.volatile => {
                            auto_model = cohesion_forces::capillary::auto::Auto::new(tol)?;
                            &auto_model
                        }
                        // No constant-radius closed form has a measured region map: within a
                        // tolerance only the exact constant-pressure solver is known to hold.
                        ("auto", Some(_)) => &CapillaryModelKind::YoungLaplaceConstantPressure,
                        ("auto", _) if b.volatile => &CapillaryModelKind::LaplaceConstantRadius,
                        ("auto", _) => &CapillaryModelKind::Rabinovich,
                        (name, _) => {
                            match CapillaryModelKind::ALL.iter().find(|k| k.name() == name) {
                                Some(k) => k,
                                None => {
                                    capillary_model_named(name)?;
                                    &CapillaryModelKind::Rabinovich
                                }
                            }
                        }
                    };
                    let work = work_of_separation(kind, &bridge)?;
                    wet.bond_energy_j = work.work_j;
                    wet.pull_off_force_n = kind.force(&bridge, 0.0)?.force_n;
                    let name = match (kind.name(), scene.model.tolerance) {
                        ("auto", Some(t)) => format!(
                            "auto (tolerance {t}: the cheapest model within it at each gap, measured map)"
                        ),
                        ("young-laplace-constant-pressure", Some(t))
                            if scene.model.capillary.as_deref().unwrap_or("auto") == "auto" =>
                        {
                            format!(
                                "young-laplace-constant-pressure (tolerance {t}: no constant-radius closed form has a measured error map, so the exact solver)"
                            )
                        }
                        (n, _) => n.to_owned(),
                    };
                    notes.used(|| {
                        format!(
                            "capillary: work of separation to rupture ({:.3e} m) with the {name} model = {:.4e} J per bridge, {boundary}",
                            work.rupture_distance_m,
                            work.work_j
                        )
                    });
                }
                other => {
                    return Err(PercError::Scene {
                        location: String::new(),
                        message: format!(
                            "model.bridge_energy = '{other}' is not valid: must be surface or work-of-separation"
                        ),
                    });
                }
            }
            if !basic_only {
                match b.friction_wet {
                    Some(mu) => {
                        wet.friction = mu;
                        notes.used(|| {
                            format!("friction of wet contacts: mu = {mu} x pull-off force {:.4e} N x step l", wet.pull_off_force_n)
                        });
                    }
                    None => notes.skip("friction", || {
                        "wet contacts: no binder.friction_wet given".into()
                    }),
                }
                match (b.viscosity_pa_s, scene.stress.shear_rate_1_s) {
                    (Some(eta), Some(rate)) if eta > 0.0 && rate > 0.0 => {
                        let rupture = lian_rupture_distance_m(bridge_volume, theta)?;
                        let speed = rate * (r1 + r2);
                        wet.viscous_energy_j = viscous_bridge_energy_j(
                            eta,
                            pair.reduced_radius_m(),
                            speed,
                            h0,
                            rupture,
                        );
                        notes.used(|| {
                            format!("viscous: Reynolds dissipation to rupture at {speed:.3e} m/s (shear rate x diameter) = {:.4e} J per bridge", wet.viscous_energy_j)
                        });
                    }
                    _ => notes.skip("viscous", || {
                        "needs binder.viscosity_pa_s and stress.shear_rate_1_s".into()
                    }),
                }
            }
            1.0
        }
        Liquid::Water {
            kelvin_radius_m: r_k,
            start_gap_m,
            rh_c,
        } => {
            let env = scene.environment.as_ref();
            let theta_w = angle(
                "environment.water_contact_angle_deg",
                env.map_or(0.0, |e| e.water_contact_angle_deg),
            )?;
            let gamma = Condensate::WATER_20C.surface_tension_n_m;
            surface_tension = Some(gamma);
            critical_rh = Some(rh_c);
            let eq_3_6 = kelvin_meniscus_work_j(pair, gamma, theta_w, r_k, start_gap_m)?;
            let model = scene.model.capillary.as_deref().unwrap_or("auto");
            let exact = match (model, scene.model.tolerance) {
                ("young-laplace-constant-pressure" | "young-laplace", _) => {
                    Some(format!("model.capillary = {model}"))
                }
                ("auto", Some(t)) => Some(format!(
                    "model.tolerance = {t}: the exact solver, since the error of Eq. 3-6 (from contact about 2.2-2.8 (|r_K|/R*)^(1/2) in work for theta = 0-40 deg) has no measured map from asperity tops"
                )),
                _ => None,
            };
            match exact {
                Some(why) => {
                    // The exact meniscus at the Kelvin pressure (constant mean curvature).
                    let family = ConstantPressureFamily::from_kelvin_radius(pair, theta_w, -r_k)?;
                    wet.bond_energy_j = family.work_of_separation_j(gamma, start_gap_m)?;
                    wet.pull_off_force_n = family.force_n(gamma, start_gap_m)?;
                    notes.used(|| {
                        format!(
                            "capillary: exact Kelvin meniscus (young-laplace-constant-pressure; {why}): work from the asperity tops to rupture at {:.4e} m = {:.4e} J per bridge (Eq. 3-6 integrated would give {eq_3_6:.4e} J, {:+.2} %)",
                            family.rupture_distance_m(),
                            wet.bond_energy_j,
                            100.0 * (eq_3_6 / wet.bond_energy_j - 1.0)
                        )
                    });
                }
                None => {
                    if model != "auto" {
                        capillary_model_named(model)?;
                        notes.warn(|| format!("model.capillary = {model} applies to binder bridges; a water meniscus of constant Kelvin radius uses Eq. 3-6 or, with model.capillary = young-laplace-constant-pressure, the exact meniscus"));
                    }
                    wet.bond_energy_j = eq_3_6;
                    wet.pull_off_force_n =
                        cohesion_forces::capillary::kelvin_meniscus::kelvin_meniscus_force_n(
                            pair,
                            gamma,
                            theta_w,
                            r_k,
                            start_gap_m,
                        )?;
                    notes.used(|| format!("capillary: Kelvin meniscus work from the asperity tops to rupture = {:.4e} J per bridge (Eq. 3-6 integrated, the Derjaguin limit: it overestimates by about {EQ_3_6_WORK_EXCESS} (|r_K|/R*)^(1/2) = {:.1e} here at theta = 0, more at larger angles; set model.tolerance or model.capillary = \"young-laplace-constant-pressure\" for the exact meniscus)", wet.bond_energy_j, EQ_3_6_WORK_EXCESS * (r_k / pair.harmonic_radius_m()).sqrt()));
                }
            }
            if !basic_only {
                match p.friction_dry {
                    Some(mu) => {
                        wet.friction = mu;
                        notes.used(|| {
                            format!(
                                "friction of water-bridged contacts: particles.friction_dry = {mu}"
                            )
                        });
                    }
                    None => notes.skip("friction", || "no particles.friction_dry given".into()),
                }
                notes.skip("viscous", || {
                    "water films: viscous dissipation negligible (not modelled)".into()
                });
            }
            1.0
        }
    };
    if matches!(liquid, Liquid::Dry) && !basic_only {
        notes.skip("viscous", || "no liquid bridges".into());
    }

    // --- dry contacts ------------------------------------------------------------------------
    let mut dry = ContactLaw::default();
    let mut k_factor = 1.0;
    if basic_only {
        notes.skip("van_der_waals", || {
            "model.strength = perc: the seed's Eq. 5-8 chain has capillary bridges only".into()
        });
        notes.skip("friction", || {
            "model.strength = perc: friction ignored in the basic model".into()
        });
        notes.skip("viscous", || "model.strength = perc".into());
    } else if wet_fraction >= 1.0 {
        notes.skip("van_der_waals", || {
            let medium = match liquid {
                // Tabor-Winterton A_132 of silica/glass across each liquid (Israelachvili,
                // Table 13.2 and Eq. 13.16).
                Liquid::Water { .. } => "the solid across condensed water, A_132 ~ 0.1-1e-20 J for silica or quartz",
                _ => "the solid across the binder, e.g. glass across oil A_132 ~ 0.04-0.15e-20 J",
            };
            format!("all contacts are wet: the dry Hamaker term never applies inside a liquid bridge ({medium}, far below the bridge's own force)")
        });
    } else if let Some(a) = p.hamaker_j {
        k_factor = match (p.roughness_rms_m, p.asperity_spacing_m) {
            (Some(rms), Some(spacing)) => {
                let kf = roughness_factor(r_star, Roughness::new(rms, spacing)?, h0)?;
                notes.used(|| format!("van der Waals: roughness factor K = {kf:.3} (Rabinovich, rms {rms:e} m, spacing {spacing:e} m, H0 {h0:e} m)"));
                kf
            }
            (Some(rms), None) => {
                let kf = (1.0 + ASPERITY_HEIGHT_PER_RMS * rms / h0).powi(2);
                notes.used(|| format!("van der Waals: roughness factor K = {kf:.3} = (1 + 1.82 rms/H0)^2 (Rabinovich mean-plane term; no particles.asperity_spacing_m given)"));
                kf
            }
            _ => {
                notes.used(|| format!("van der Waals: smooth spheres (K = 1, no particles.roughness_rms_m), H0 = {h0:e} m"));
                1.0
            }
        };
        let mu = p.friction_dry.unwrap_or(0.0);
        dry = dry_contact(a, r_star, h0, k_factor, mu);
        match p.friction_dry {
            None => notes.skip("friction", || {
                "dry contacts: no particles.friction_dry given".into()
            }),
            Some(mu) => notes.used(|| {
                format!(
                    "friction of dry contacts: mu = {mu} x pull-off force {:.4e} N x step l",
                    dry.pull_off_force_n
                )
            }),
        }
        notes.used(|| {
            format!(
                "van der Waals: dry contacts A R*/(12 H0 K) = {:.4e} J, Hamaker {a:e} J",
                dry.bond_energy_j
            )
        });
    } else {
        notes.skip("van_der_waals", || "no particles.hamaker_j given".into());
    }

    Ok(Laws {
        wet,
        dry,
        wet_fraction,
        bridge_volume,
        alpha,
        saturation,
        critical_rh,
        surface_tension,
        k_factor,
    })
}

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

/// Evaluates one monosize powder of radius `radius_m` in `scene`.
fn evaluate_monosize(
    scene: &Scene,
    radius_m: f64,
    model: StrengthModel,
    notes: &mut Notes,
) -> Result<Mono> {
    let k = &scene.packing;
    let (phi, coordination) = packing_state(scene, notes)?;
    let porosity = 1.0 - phi;
    let phi_rad = scene.stress.yield_locus_angle_deg.to_radians();
    let basic_only = model == StrengthModel::Perc;
    let liquid = decide_liquid(scene, notes)?;
    let Laws {
        wet,
        mut dry,
        wet_fraction,
        bridge_volume,
        alpha,
        saturation,
        critical_rh,
        surface_tension,
        k_factor,
    } = contact_laws(
        scene,
        &liquid,
        radius_m,
        radius_m,
        None,
        coordination,
        porosity,
        basic_only,
        notes,
    )?;

    // --- the zone ----------------------------------------------------------------------------
    let n_per_area = bridges_per_area_m2(phi, coordination, radius_m);
    let step = elementary_step_m(radius_m, phi);
    let zone = |wet: &ContactLaw, dry: &ContactLaw| {
        zone_strength(
            n_per_area,
            step,
            k.shear_layers,
            k.rupture_probability,
            phi_rad,
            wet_fraction,
            wet,
            dry,
        )
    };
    let flow = match scene.stress.consolidation_coefficient {
        None => None,
        Some(_)
            if scene
                .particles
                .classes
                .as_ref()
                .is_some_and(|c| c.len() > 1) =>
        {
            notes.skip("consolidation", || {
                "stress.consolidation_coefficient is applied to monosize scenes only".into()
            });
            None
        }
        Some(_) if basic_only => {
            notes.skip("consolidation", || {
                "model.strength = perc: the basic model has no dry contacts to consolidate".into()
            });
            None
        }
        Some(_) if !(wet_fraction < 1.0 && dry.pull_off_force_n > 0.0) => {
            notes.skip("consolidation", || {
                "no dry contacts with adhesion: liquid bridges do not consolidate (Tomas's kappa acts on solid-solid adhesion)".into()
            });
            None
        }
        Some(kappa) => {
            let sigma1 = scene.stress.major_principal_stress_pa.unwrap_or(0.0);
            let diameter = 2.0 * radius_m;
            let normal = contact_normal_force_n(sigma1, diameter, porosity, coordination);
            let unloaded = dry.pull_off_force_n;
            let factor = adhesion_factor(kappa, normal, unloaded);
            let fc_dry = zone(&ContactLaw::default(), &dry).total_pa();
            let fc_wet = zone(&wet, &ContactLaw::default()).total_pa();
            dry.bond_energy_j *= factor;
            dry.pull_off_force_n *= factor;
            notes.used(|| {
                format!(
                    "consolidation (Tomas): dry adhesion F_H = (1 + kappa) F_H0 + kappa F_N with kappa = {kappa}, F_N = {normal:.4e} N per contact under sigma1 = {sigma1} Pa (Rumpf): dry bond energy and friction x {factor:.4}"
                )
            });
            let slope =
                kappa * fc_dry * contact_normal_force_n(1.0, diameter, porosity, coordination)
                    / unloaded;
            if slope >= 1.0 {
                notes.warn(|| {
                    format!(
                        "the flow function rises {slope:.3} times as fast as sigma1, so ffc < 1 at every consolidation (a powder that flows at all has f_c < sigma1): the consolidated friction term mu F_H l dominates"
                    )
                });
            }
            Some(FlowFunction {
                consolidation_coefficient: kappa,
                major_principal_stress_pa: sigma1,
                contact_normal_force_n: normal,
                adhesion_factor: factor,
                fc0_pa: fc_wet + (1.0 + kappa) * fc_dry,
                slope,
            })
        }
    };
    let terms = zone(&wet, &dry);

    // --- validity ----------------------------------------------------------------------------
    if alpha > BRIDGE_COALESCENCE_RAD {
        notes.warn(|| format!("half-filling angle {alpha:.3} rad exceeds {BRIDGE_COALESCENCE_RAD:.3}: neighbouring bridges merge (funicular regime); the pendular model does not apply"));
    } else if alpha > ALPHA_NOT_SMALL_RAD {
        notes.warn(|| format!("half-filling angle {alpha:.3} rad is not small: the alpha << 1 closed forms lose accuracy"));
    }
    let total = terms.total_pa();
    if total > 0.0 && terms.friction_pa > 0.5 * total {
        notes.warn(|| {
            format!(
                "friction is {:.0} % of f_c: the mu F_adh l term lets every broken contact slide a full step l = {step:.3e} m under its pull-off force, which dominates nanometre-range bonds (dry van der Waals, Kelvin menisci) and is likely an overestimate there",
                100.0 * terms.friction_pa / total
            )
        });
    }
    if saturation > FUNICULAR_SATURATION {
        notes.warn(|| format!("liquid saturation {saturation:.3} is above the funicular limit {FUNICULAR_SATURATION}: bridges are no longer separate"));
    }
    Ok(Mono {
        terms,
        flow,
        details: Details {
            packing_fraction: phi,
            coordination,
            wet_fraction,
            bridge_volume_m3: bridge_volume,
            half_filling_angle_rad: alpha,
            saturation,
            roughness_factor: k_factor,
            critical_relative_humidity: critical_rh,
            bridges_per_area_m2: n_per_area,
            elementary_step_m: step,
        },
        wet_force_n: wet.pull_off_force_n,
        dry_force_n: dry.pull_off_force_n,
        surface_tension_n_m: surface_tension,
    })
}

/// (radius, mass fraction) of every class; no allocation for a monosize powder (sweeps).
fn radii(scene: &Scene, mono: &mut [(f64, f64); 1], many: &mut Vec<(f64, f64)>) -> usize {
    match (&scene.particles.classes, scene.particles.diameter_m) {
        (Some(classes), _) => {
            many.extend(
                classes
                    .iter()
                    .map(|c| (0.5 * c.diameter_m, c.mass_fraction)),
            );
            many.len()
        }
        (None, Some(d)) => {
            mono[0] = (0.5 * d, 1.0);
            1
        }
        (None, None) => 0,
    }
}

fn evaluate(scene: &Scene, report: bool) -> Result<(StrengthTerms, Option<StrengthReport>)> {
    let model = choose_model(scene)?;
    let mut notes = Notes::new(report);
    let mut mono_class = [(0.0, 0.0)];
    let mut many_classes = Vec::new();
    let count = radii(scene, &mut mono_class, &mut many_classes);
    let classes: &[(f64, f64)] = if scene.particles.classes.is_some() {
        &many_classes
    } else {
        &mono_class[..count]
    };
    if classes.is_empty() {
        return Err(PercError::Scene {
            location: String::new(),
            message: "particles: missing diameter_m (or a [[particles.classes]] list)".into(),
        });
    }
    if classes.len() > 1 && matches!(model, StrengthModel::Perc | StrengthModel::PercExtended) {
        return Err(PercError::Unsupported {
            model: model.name(),
            reason: format!(
                "is a monosize model and the scene has {} size classes; use perc-contact-resolved or perc-weighted",
                classes.len()
            ),
        });
    }
    let inner = if model == StrengthModel::Perc {
        StrengthModel::Perc
    } else {
        StrengthModel::PercExtended
    };
    let mut total = StrengthTerms::default();
    let mut first: Option<Mono> = None;
    let mut per_class = Vec::new();
    let mut rumpf_fc = 0.0;
    let mut rumpf_t = 0.0;
    let mut schubert_t: Option<f64> = None;
    let phi_rad = scene.stress.yield_locus_angle_deg.to_radians();
    for (i, &(radius, fraction)) in classes.iter().enumerate() {
        let mut class_notes =
            Notes::new(report && i == 0 && model != StrengthModel::PercContactResolved);
        let mono = evaluate_monosize(scene, radius, inner, &mut class_notes)?;
        if i == 0 {
            notes.used.append(&mut class_notes.used);
            notes.skipped.append(&mut class_notes.skipped);
            notes.warnings.append(&mut class_notes.warnings);
        }
        let d = &mono.details;
        let porosity = 1.0 - d.packing_fraction;
        let mean_force =
            d.wet_fraction * mono.wet_force_n + (1.0 - d.wet_fraction) * mono.dry_force_n;
        let t =
            rumpf::rumpf_tensile_strength_pa(porosity, d.coordination, mean_force, 2.0 * radius);
        rumpf_t += fraction * t;
        rumpf_fc += fraction * mohr_coulomb::fc_from_tensile_pa(t, phi_rad);
        if let (Some(gamma), true) = (mono.surface_tension_n_m, scene.binder.is_some()) {
            let s =
                schubert::schubert_tensile_strength_pa(d.saturation, porosity, gamma, 2.0 * radius);
            *schubert_t.get_or_insert(0.0) += fraction * s;
        }
        let class_terms = if model == StrengthModel::Rumpf {
            let fc = mohr_coulomb::fc_from_tensile_pa(t, phi_rad);
            let wet_share = if mean_force > 0.0 {
                d.wet_fraction * mono.wet_force_n / mean_force
            } else {
                0.0
            };
            StrengthTerms {
                capillary_pa: fc * wet_share,
                van_der_waals_pa: fc * (1.0 - wet_share),
                ..Default::default()
            }
        } else {
            mono.terms
        };
        total.add_scaled(&class_terms, fraction);
        if classes.len() > 1 {
            per_class.push(ClassStrength {
                diameter_m: 2.0 * radius,
                mass_fraction: fraction,
                fc_pa: class_terms.total_pa(),
            });
        }
        if first.is_none() {
            first = Some(mono);
        }
    }
    let mut resolved_zone = None;
    if model == StrengthModel::PercContactResolved {
        let cr = crate::contact_resolved::evaluate_contact_resolved(scene, &mut notes)?;
        total = cr.terms;
        resolved_zone = Some((cr.bridges_per_area_m2, cr.elementary_step_m));
    }
    let parts = [
        total.capillary_pa,
        total.van_der_waals_pa,
        total.friction_pa,
        total.viscous_pa,
        total.total_pa(),
    ];
    if parts.iter().any(|v| !v.is_finite()) {
        return Err(overflow(scene, "f_c"));
    }
    let Some(mut first) = first.filter(|_| report) else {
        return Ok((total, None));
    };
    let d = &first.details;
    if [
        d.bridge_volume_m3,
        d.half_filling_angle_rad,
        d.saturation,
        d.roughness_factor,
        d.bridges_per_area_m2,
        d.elementary_step_m,
    ]
    .iter()
    .any(|v| !v.is_finite())
    {
        return Err(overflow(scene, "an intermediate value"));
    }
    if let Some((bonds, step)) = resolved_zone {
        first.details.bridges_per_area_m2 = bonds;
        first.details.elementary_step_m = step;
    }
    match model {
        StrengthModel::Perc => notes.used.insert(0, "perc: the seed's Eq. 5-8 chain (physics.md §3)".into()),
        StrengthModel::PercExtended => notes.used.insert(0, "perc-extended: energy balance with wet/dry contacts, friction and viscous work (physics.md §3.1)".into()),
        StrengthModel::PercWeighted => {
            notes.used.insert(0, format!("perc-weighted: f_c = sum of mass fraction x f_c(monosize) over {} classes, each by perc-extended (seed's first-order form, physics.md §3.2)", classes.len()));
            notes.warnings.push("perc-weighted ignores contacts between classes: the seed found it misses the measured f_c maximum at 60-80 % fines of 45 + 130 um glass beads".into());
        }
        StrengthModel::PercContactResolved => notes.used.insert(0, format!("perc-contact-resolved: bridges per pair type from partial coordination numbers over {} classes (physics.md §3.2)", classes.len())),
        StrengthModel::Rumpf => notes.used.insert(0, "rumpf: tensile strength from the mean bond force, f_c by the Mohr-Coulomb identity (physics.md §4)".into()),
    }
    let fc = total.total_pa();
    let sigma1 = scene.stress.major_principal_stress_pa;
    // A subnormal f_c makes σ₁/f_c overflow: no measurable cohesion, free flowing.
    let ffc = sigma1
        .and_then(|s1| jenike::flow_factor(s1, fc))
        .filter(|f| f.is_finite());
    let flowability = sigma1.map(|_| model_flowability(ffc));
    let mut invalid = Vec::new();
    if let (Some(s1), Some(f)) = (sigma1, ffc)
        && f < 1.0
    {
        invalid.push(fc_above_sigma1(fc, s1));
    }
    if first.details.saturation > FUNICULAR_SATURATION {
        invalid.push(format!(
            "liquid saturation {:.3} is above the pendular limit {FUNICULAR_SATURATION}: the bridges merge (funicular state) and the pendular bridge model behind f_c does not apply",
            first.details.saturation
        ));
    } else if first.details.half_filling_angle_rad > BRIDGE_COALESCENCE_RAD {
        invalid.push(format!(
            "half-filling angle {:.3} rad exceeds {BRIDGE_COALESCENCE_RAD:.3}: neighbouring bridges merge and the pendular bridge model behind f_c does not apply",
            first.details.half_filling_angle_rad
        ));
    }
    let mut warnings = notes.warnings;
    warnings.extend(crate::plausibility::scene_warnings(scene));
    let mut assumptions = vec![
        "pendular bridges (separate, small: alpha << 1), no free liquid film".to_owned(),
        "every contact of a wet powder is bridged; the binder of a particle is shared by its n/2 bridges".to_owned(),
        "n_l shear layers and rupture probability p as given (calibrate them with `cohesion fit perc`)".to_owned(),
    ];
    if classes.len() == 1 {
        assumptions.push("monosize particles".into());
    }
    if model == StrengthModel::Perc {
        assumptions.push("friction and van der Waals ignored (basic model)".into());
    }
    if first.flow.is_some() {
        assumptions.push("dry contacts consolidated under sigma1 with Rumpf's normal force per contact; liquid bridges load-independent (Tomas)".into());
    }
    let comparators = Comparators {
        rumpf_tensile_pa: rumpf_t,
        rumpf_fc_pa: rumpf_fc,
        schubert_tensile_pa: schubert_t,
        schubert_fc_pa: schubert_t.map(|t| mohr_coulomb::fc_from_tensile_pa(t, phi_rad)),
    };
    let report = StrengthReport {
        fc_pa: fc,
        terms: total,
        ffc,
        flowability,
        models_used: notes.used,
        skipped: notes.skipped,
        warnings,
        invalid,
        assumptions,
        details: first.details,
        comparators,
        classes: per_class,
        flow_function: first.flow,
    };
    Ok((total, Some(report)))
}

/// The error of a result that is not a finite number: the computation overflowed (or lost all
/// its digits) because some input is at an extreme; the inputs outside their plausible ranges are
/// named as the likely cause.
fn overflow(scene: &Scene, what: &str) -> PercError {
    let suspects = crate::plausibility::scene_warnings(scene);
    let cause = if suspects.is_empty() {
        "no input is outside its plausible range; please report the scene".to_owned()
    } else {
        format!(
            "the inputs outside their plausible ranges: {}",
            suspects.join("; ")
        )
    };
    PercError::Scene {
        location: String::new(),
        message: format!("{what} is not a finite number (the computation overflows): {cause}"),
    }
}

/// The flowability class of a model's ffc: Jenike's class, or `invalid` where f_c > σ₁ (a
/// measured "not flowing" ffc < 1 is a caked sample; a model result there is out of its range).
pub fn model_flowability(ffc: Option<f64>) -> String {
    match ffc {
        Some(f) if f < 1.0 => "invalid: f_c exceeds sigma1".to_owned(),
        other => format!("{} ({})", jenike::flowability(other), jenike::SCHEME),
    }
}

/// Why an f_c above σ₁ is not a result.
pub fn fc_above_sigma1(fc_pa: f64, sigma1_pa: f64) -> String {
    format!(
        "f_c = {fc_pa:.4e} Pa exceeds sigma1 = {sigma1_pa:.4e} Pa (ffc {:.3} < 1): the Mohr circle of an unconfined yield strength lies inside that of a compressive consolidation on the same yield locus, so f_c <= sigma1 always; the model is outside its calibration here (calibrate n_l p with `cohesion fit perc`) or sigma1 is not the stress the powder was consolidated at",
        sigma1_pa / fc_pa
    )
}

/// Excess of seed Eq. 3-6's work of separation (from contact) over the exact Kelvin meniscus, in
/// units of (|r_K|/R*)^(1/2), for equal spheres at θ = 0: measured, and pinned by
/// `tests/young_laplace.rs` (2.15; 2.8 at θ = 40°).
pub const EQ_3_6_WORK_EXCESS: f64 = 2.2;

/// The capillary model of `model.capillary`, or an error naming the key.
fn capillary_model_named(name: &str) -> Result<CapillaryModelKind> {
    CapillaryModelKind::from_name(name).map_err(|e| PercError::Scene {
        location: String::new(),
        message: format!("model.capillary: {e}"),
    })
}

/// Plans and evaluates a scene into a full report (models used, skipped terms, warnings).
///
/// ```
/// # use cohesion_perc::{plan::evaluate_scene, scene::Scene};
/// let r = evaluate_scene(&Scene::default_scene().unwrap()).unwrap();
/// // 1 wt% oil: every contact is wet, so the dry Hamaker term is skipped, and says why.
/// assert_eq!(r.terms.van_der_waals_pa, 0.0);
/// assert!(r.skipped.iter().any(|s| s.term == "van_der_waals" && s.why.contains("liquid bridge")));
/// // With mu_wet = 0.05 friction is about 40 % of f_c for 50 um beads (physics.md §3.1).
/// assert!((r.terms.friction_pa / r.fc_pa - 0.40).abs() < 0.02);
/// ```
pub fn evaluate_scene(scene: &Scene) -> Result<StrengthReport> {
    let (_, report) = evaluate(scene, true).map_err(|e| with_suspects(scene, e))?;
    report.ok_or_else(|| PercError::Unsupported {
        model: "planner",
        reason: "no report was produced".into(),
    })
}

/// The strength terms only, without notes: the fast path of sweeps.
pub fn evaluate_terms(scene: &Scene) -> Result<StrengthTerms> {
    Ok(evaluate(scene, false)
        .map_err(|e| with_suspects(scene, e))?
        .0)
}

/// An error of a model deep in the evaluation (a force law that overflowed, a solver that
/// refused) names its own parameter, not the scene's: the scene keys outside their plausible
/// ranges are added as the likely cause.
fn with_suspects(scene: &Scene, e: PercError) -> PercError {
    let message = e.to_string();
    let suspects: Vec<String> = crate::plausibility::scene_warnings(scene)
        .into_iter()
        .filter(|w| {
            let key = w.split(" = ").next().unwrap_or("");
            !message.contains(key)
        })
        .collect();
    if suspects.is_empty() {
        return e;
    }
    PercError::Scene {
        location: String::new(),
        message: format!(
            "{message} (the scene's inputs outside their plausible ranges: {})",
            suspects.join("; ")
        ),
    }
}
