//! The report of an evaluated scene: the model's own note, the flow factor and its class, what
//! makes the result invalid, the assumptions behind it.

use super::evaluate::Classwise;
use super::*;
use crate::scene::StrengthModel;

/// Puts the report together from the plan, the class results and the notes.
pub(crate) fn assemble_report(
    plan: &Plan<'_>,
    classwise: Classwise,
    first: Mono,
    notes: Notes,
) -> StrengthReport {
    let scene = plan.scene;
    let Classwise {
        total,
        per_class,
        comparators,
        ..
    } = classwise;
    let (details, flow) = (first.details, first.flow);
    let Notes {
        mut used,
        skipped,
        mut warnings,
        ..
    } = notes;
    used.insert(0, model_note(plan));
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
    invalid.extend(pendular_validity(&details));
    if plan.model == StrengthModel::PercWeighted {
        warnings.push("perc-weighted ignores contacts between classes: the seed found it misses the measured f_c maximum at 60-80 % fines of 45 + 130 um glass beads".into());
    }
    warnings.extend(crate::plausibility::scene_warnings(scene));
    StrengthReport {
        fc_pa: fc,
        terms: total,
        ffc,
        flowability,
        models_used: used,
        skipped,
        warnings,
        invalid,
        assumptions: assumptions(plan, flow.is_some()),
        details,
        comparators,
        classes: per_class,
        flow_function: flow,
    }
}

/// The first line of `models_used`: which strength model, over how many classes.
fn model_note(plan: &Plan<'_>) -> String {
    let n = plan.classes.as_slice().len();
    match plan.model {
        StrengthModel::Perc => "perc: the seed's Eq. 5-8 chain (physics.md §3)".into(),
        StrengthModel::PercExtended => "perc-extended: energy balance with wet/dry contacts, friction and viscous work (physics.md §3.1)".into(),
        StrengthModel::PercWeighted => format!("perc-weighted: f_c = sum of mass fraction x f_c(monosize) over {n} classes, each by perc-extended (seed's first-order form, physics.md §3.2)"),
        StrengthModel::PercContactResolved => format!("perc-contact-resolved: bridges per pair type from partial coordination numbers over {n} classes (physics.md §3.2)"),
        StrengthModel::Rumpf => "rumpf: tensile strength from the mean bond force, f_c by the Mohr-Coulomb identity (physics.md §4)".into(),
    }
}

/// Where the pendular bridge model behind f_c stops holding (saturation, bridge coalescence).
fn pendular_validity(d: &Details) -> Option<String> {
    if d.saturation > FUNICULAR_SATURATION {
        Some(format!(
            "liquid saturation {:.3} is above the pendular limit {FUNICULAR_SATURATION}: the bridges merge (funicular state) and the pendular bridge model behind f_c does not apply",
            d.saturation
        ))
    } else if d.half_filling_angle_rad > BRIDGE_COALESCENCE_RAD {
        Some(format!(
            "half-filling angle {:.3} rad exceeds {BRIDGE_COALESCENCE_RAD:.3}: neighbouring bridges merge and the pendular bridge model behind f_c does not apply",
            d.half_filling_angle_rad
        ))
    } else {
        None
    }
}

fn assumptions(plan: &Plan<'_>, consolidated: bool) -> Vec<String> {
    let mut assumptions = vec![
        "pendular bridges (separate, small: alpha << 1), no free liquid film".to_owned(),
        "every contact of a wet powder is bridged; the binder of a particle is shared by its n/2 bridges".to_owned(),
        "n_l shear layers and rupture probability p as given (calibrate them with `cohesion fit perc`)".to_owned(),
    ];
    if plan.classes.as_slice().len() == 1 {
        assumptions.push("monosize particles".into());
    }
    if plan.model == StrengthModel::Perc {
        assumptions.push("friction and van der Waals ignored (basic model)".into());
    }
    if consolidated {
        assumptions.push("dry contacts consolidated under sigma1 with Rumpf's normal force per contact; liquid bridges load-independent (Tomas)".into());
    }
    assumptions
}
