//! The evaluation of a whole scene: classes, models, comparators, the report.

use super::*;

/// (radius, mass fraction) of every class; no allocation for a monosize powder (sweeps).
pub(crate) fn radii(
    scene: &Scene,
    mono: &mut [(f64, f64); 1],
    many: &mut Vec<(f64, f64)>,
) -> usize {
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

pub(crate) fn evaluate(
    scene: &Scene,
    report: bool,
) -> Result<(StrengthTerms, Option<StrengthReport>)> {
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
pub(crate) fn overflow(scene: &Scene, what: &str) -> PercError {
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
