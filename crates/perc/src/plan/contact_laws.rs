//! The contact laws of one pair: wet (binder or water) and dry bond energies and pull-off forces.

use super::*;

pub(crate) fn angle(path: &str, deg: f64) -> Result<ContactAngle> {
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

/// Excess of seed Eq. 3-6's work of separation (from contact) over the exact Kelvin meniscus, in
/// units of (|r_K|/R*)^(1/2), for equal spheres at θ = 0: measured, and pinned by
/// `tests/young_laplace.rs` (2.15; 2.8 at θ = 40°).
pub const EQ_3_6_WORK_EXCESS: f64 = 2.2;

/// The capillary model of `model.capillary`, or an error naming the key.
pub(crate) fn capillary_model_named(name: &str) -> Result<CapillaryModelKind> {
    CapillaryModelKind::from_name(name).map_err(|e| PercError::Scene {
        location: String::new(),
        message: format!("model.capillary: {e}"),
    })
}
