//! The flow function of a monosize class: Tomas's consolidation of the dry contacts under σ₁
//! (physics.md §3.1), or why it does not apply.

use super::monosize::Zone;
use super::*;

/// Consolidates `dry` under the scene's σ₁ (scaling its energy and pull-off force) and returns
/// the flow function f_c(σ₁), or `None` with a note saying why there is none.
pub(crate) fn flow_function(
    zone: &Zone<'_>,
    radius_m: f64,
    wet: &ContactLaw,
    dry: &mut ContactLaw,
    notes: &mut Notes,
) -> Option<FlowFunction> {
    let plan = zone.plan;
    let scene = plan.scene;
    let kappa = scene.stress.consolidation_coefficient?;
    if plan.classes.as_slice().len() > 1 {
        notes.skip("consolidation", || {
            "stress.consolidation_coefficient is applied to monosize scenes only".into()
        });
        return None;
    }
    if plan.basic_only() {
        notes.skip("consolidation", || {
            "model.strength = perc: the basic model has no dry contacts to consolidate".into()
        });
        return None;
    }
    if !(zone.wet_fraction < 1.0 && dry.pull_off_force_n > 0.0) {
        notes.skip("consolidation", || {
            "no dry contacts with adhesion: liquid bridges do not consolidate (Tomas's kappa acts on solid-solid adhesion)".into()
        });
        return None;
    }
    let (porosity, coordination) = (plan.porosity(), plan.coordination);
    let sigma1 = scene.stress.major_principal_stress_pa.unwrap_or(0.0);
    let diameter = 2.0 * radius_m;
    let normal = contact_normal_force_n(sigma1, diameter, porosity, coordination);
    let unloaded = dry.pull_off_force_n;
    let factor = adhesion_factor(kappa, normal, unloaded);
    let fc_dry = zone.strength(&ContactLaw::default(), dry).total_pa();
    let fc_wet = zone.strength(wet, &ContactLaw::default()).total_pa();
    dry.bond_energy_j *= factor;
    dry.pull_off_force_n *= factor;
    notes.used(|| {
        format!(
            "consolidation (Tomas): dry adhesion F_H = (1 + kappa) F_H0 + kappa F_N with kappa = {kappa}, F_N = {normal:.4e} N per contact under sigma1 = {sigma1} Pa (Rumpf): dry bond energy and friction x {factor:.4}"
        )
    });
    let slope =
        kappa * fc_dry * contact_normal_force_n(1.0, diameter, porosity, coordination) / unloaded;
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
