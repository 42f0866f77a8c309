//! A monosize powder: the zone strength of one size class, with its validity notes.

use super::*;

/// What one monosize evaluation produced.
pub(crate) struct Mono {
    pub(crate) terms: StrengthTerms,
    pub(crate) details: Details,
    pub(crate) flow: Option<FlowFunction>,
    pub(crate) wet_force_n: f64,
    pub(crate) dry_force_n: f64,
    pub(crate) surface_tension_n_m: Option<f64>,
}

/// Evaluates one monosize powder of radius `radius_m` in `scene`.
pub(crate) fn evaluate_monosize(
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
