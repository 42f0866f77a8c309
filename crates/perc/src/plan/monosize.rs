//! A monosize powder: the zone strength of one size class, with its validity notes.

use super::flow::flow_function;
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

/// The shear zone of one monosize class: bonds crossing a plane per area and the step l.
pub(crate) struct Zone<'a> {
    pub(crate) plan: &'a Plan<'a>,
    pub(crate) bridges_per_area_m2: f64,
    pub(crate) step_m: f64,
    pub(crate) wet_fraction: f64,
}

impl Zone<'_> {
    /// f_c of the zone with the given wet and dry contact laws.
    pub(crate) fn strength(&self, wet: &ContactLaw, dry: &ContactLaw) -> StrengthTerms {
        let s = self.plan.scene;
        zone_strength(
            self.bridges_per_area_m2,
            self.step_m,
            s.packing.shear_layers,
            s.packing.rupture_probability,
            s.stress.yield_locus_angle_deg.to_radians(),
            self.wet_fraction,
            wet,
            dry,
        )
    }
}

/// Evaluates one monosize powder of radius `radius_m` as the plan decided.
#[inline]
pub(crate) fn evaluate_monosize(plan: &Plan<'_>, radius_m: f64, notes: &mut Notes) -> Result<Mono> {
    let phi = plan.packing_fraction;
    let laws = contact_laws(plan, radius_m, radius_m, None, notes)?;
    let Laws { wet, mut dry, .. } = laws;
    let zone = Zone {
        plan,
        bridges_per_area_m2: bridges_per_area_m2(phi, plan.coordination, radius_m),
        step_m: elementary_step_m(radius_m, phi),
        wet_fraction: laws.wet_fraction,
    };
    let flow = flow_function(&zone, radius_m, &wet, &mut dry, notes);
    let terms = zone.strength(&wet, &dry);
    validity_notes(&laws, &terms, zone.step_m, notes);
    Ok(Mono {
        terms,
        flow,
        details: Details {
            packing_fraction: phi,
            coordination: plan.coordination,
            wet_fraction: laws.wet_fraction,
            bridge_volume_m3: laws.bridge_volume,
            half_filling_angle_rad: laws.alpha,
            saturation: laws.saturation,
            roughness_factor: laws.k_factor,
            critical_relative_humidity: laws.critical_rh,
            bridges_per_area_m2: zone.bridges_per_area_m2,
            elementary_step_m: zone.step_m,
        },
        wet_force_n: wet.pull_off_force_n,
        dry_force_n: dry.pull_off_force_n,
        surface_tension_n_m: laws.surface_tension,
    })
}

/// Warnings where the class leaves the pendular model's domain or friction dominates.
fn validity_notes(laws: &Laws, terms: &StrengthTerms, step: f64, notes: &mut Notes) {
    if !notes.enabled {
        return;
    }
    let alpha = laws.alpha;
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
    let saturation = laws.saturation;
    if saturation > FUNICULAR_SATURATION {
        notes.warn(|| format!("liquid saturation {saturation:.3} is above the funicular limit {FUNICULAR_SATURATION}: bridges are no longer separate"));
    }
}
