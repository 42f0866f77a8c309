//! The evaluation of a planned scene: each size class as a monosize powder (and, for the
//! contact-resolved model, the pair types of the mixture), the comparators, the report.

use super::assemble::assemble_report;
use super::*;
use crate::scene::StrengthModel;

/// What the class loop gathers besides f_c: the first class (its details are the report's) and
/// the comparators with the same contacts.
pub(crate) struct Classwise {
    pub(crate) total: StrengthTerms,
    pub(crate) first: Option<Mono>,
    pub(crate) per_class: Vec<ClassStrength>,
    pub(crate) comparators: Comparators,
}

pub(crate) fn evaluate(
    scene: &Scene,
    report: bool,
) -> Result<(StrengthTerms, Option<StrengthReport>)> {
    let mut notes = Notes::new(report);
    let plan = Plan::new(scene, &mut notes)?;
    let mut classwise = evaluate_classes(&plan, &mut notes)?;
    let mut resolved_zone = None;
    if plan.model == StrengthModel::PercContactResolved {
        let cr = evaluate_contact_resolved(&plan, &mut notes)?;
        classwise.total = cr.terms;
        resolved_zone = Some((cr.bridges_per_area_m2, cr.elementary_step_m));
    }
    let total = classwise.total;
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
    if !report {
        return Ok((total, None));
    }
    let Some(mut first) = classwise.first.take() else {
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
    Ok((total, Some(assemble_report(&plan, classwise, first, notes))))
}

/// Every class as a monosize powder, mass-weighted; the notes of the first class only (the
/// contact-resolved model writes its own).
fn evaluate_classes(plan: &Plan<'_>, notes: &mut Notes) -> Result<Classwise> {
    let scene = plan.scene;
    let classes = plan.classes.as_slice();
    let phi_rad = scene.stress.yield_locus_angle_deg.to_radians();
    let mut out = Classwise {
        total: StrengthTerms::default(),
        first: None,
        per_class: Vec::new(),
        comparators: Comparators {
            rumpf_tensile_pa: 0.0,
            rumpf_fc_pa: 0.0,
            schubert_tensile_pa: None,
            schubert_fc_pa: None,
        },
    };
    for (i, &(radius, fraction)) in classes.iter().enumerate() {
        let mut class_notes =
            Notes::new(notes.enabled && i == 0 && plan.model != StrengthModel::PercContactResolved);
        let mono = evaluate_monosize(plan, radius, &mut class_notes)?;
        if i == 0 {
            notes.used.append(&mut class_notes.used);
            notes.skipped.append(&mut class_notes.skipped);
            notes.warnings.append(&mut class_notes.warnings);
        }
        // The comparators are the report's; the Rumpf model needs its tensile strength anyway.
        let rumpf_model = plan.model == StrengthModel::Rumpf;
        let t = (notes.enabled || rumpf_model).then(|| rumpf_tensile(&mono, radius));
        if notes.enabled
            && let Some(t) = t
        {
            add_comparators(
                &mut out.comparators,
                scene,
                &mono,
                radius,
                fraction,
                t,
                phi_rad,
            );
        }
        let class_terms = match t {
            Some(t) if rumpf_model => rumpf_terms(
                mohr_coulomb::fc_from_tensile_pa(t, phi_rad),
                &mono,
                mean_bond_force(&mono),
            ),
            _ => mono.terms,
        };
        out.total.add_scaled(&class_terms, fraction);
        if classes.len() > 1 {
            out.per_class.push(ClassStrength {
                diameter_m: 2.0 * radius,
                mass_fraction: fraction,
                fc_pa: class_terms.total_pa(),
            });
        }
        if notes.enabled && out.first.is_none() {
            out.first = Some(mono);
        }
    }
    let c = &mut out.comparators;
    c.schubert_fc_pa = c
        .schubert_tensile_pa
        .map(|t| mohr_coulomb::fc_from_tensile_pa(t, phi_rad));
    Ok(out)
}

/// The mean bond force of a class: wet and dry contacts weighted by their shares.
fn mean_bond_force(mono: &Mono) -> f64 {
    let d = &mono.details;
    d.wet_fraction * mono.wet_force_n + (1.0 - d.wet_fraction) * mono.dry_force_n
}

/// Rumpf's tensile strength of a class of radius `radius`.
fn rumpf_tensile(mono: &Mono, radius: f64) -> f64 {
    let d = &mono.details;
    rumpf::rumpf_tensile_strength_pa(
        1.0 - d.packing_fraction,
        d.coordination,
        mean_bond_force(mono),
        2.0 * radius,
    )
}

/// Adds a class's Rumpf (tensile `t`) and Schubert strengths, weighted by its mass fraction.
fn add_comparators(
    c: &mut Comparators,
    scene: &Scene,
    mono: &Mono,
    radius: f64,
    fraction: f64,
    t: f64,
    phi_rad: f64,
) {
    let d = &mono.details;
    c.rumpf_tensile_pa += fraction * t;
    c.rumpf_fc_pa += fraction * mohr_coulomb::fc_from_tensile_pa(t, phi_rad);
    if let (Some(gamma), true) = (mono.surface_tension_n_m, scene.binder.is_some()) {
        let porosity = 1.0 - d.packing_fraction;
        let s = schubert::schubert_tensile_strength_pa(d.saturation, porosity, gamma, 2.0 * radius);
        *c.schubert_tensile_pa.get_or_insert(0.0) += fraction * s;
    }
}

/// Rumpf's f_c split into its capillary and van der Waals shares by the mean bond force.
fn rumpf_terms(fc: f64, mono: &Mono, mean_force: f64) -> StrengthTerms {
    let d = &mono.details;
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
