//! Contact-resolved polydisperse PERC (physics.md §3.2, this project's extension).
//!
//! Instead of one packing for all sizes, the partial coordination numbers Z_ij of the mixture
//! (from `cohesion-packing`) drive the strength: each pair type has its own bridge volume, bond
//! energy, pull-off force and share of the bonds crossing a shear plane.

use super::*;
use crate::chain::HEXAGONAL_PACKING_FRACTION;
use cohesion_packing::psd::SizeDistribution;

/// Result of the contact-resolved model.
pub(crate) struct ContactResolved {
    pub(crate) terms: StrengthTerms,
    pub(crate) elementary_step_m: f64,
    pub(crate) bridges_per_area_m2: f64,
}

/// f_c of a mixture from its contact statistics.
///
/// # Formula
/// Number densities n_i = φx_i/((4/3)πR_i³) (x_i mass fractions, one solid density); Z_ij
/// measured in `packing.contacts_file` when the scene gives one, else from the default
/// (shell-area) mixture model at the scene's mean coordination. Binder coats the particles by
/// surface area: v_i = (Cρ_sφ/ρ_l)·4πR_i²/Σ_k n_k 4πR_k², and a bridge of type ij holds
/// V_ij = v_i/Z_i + v_j/Z_j (for one class: V₁ of Eq. 5-2). Each pair type has the contact laws of
/// the planner for spheres R_i, R_j (harmonic radius R*_ij, α from V_ij = (π/2)R*³α⁴).
/// Contacts per volume c_ii = n_i Z_ii/2, c_ij = n_i Z_ij (i < j); bonds crossing a plane per
/// area N_ij/A = 2c_ij(R_i + R_j) (for one class: 3k_r n/(2πR²), Eq. 5-4); step
/// l = ⟨R_i + R_j⟩_c (k_h/k_r)^{1/3} (contact-weighted; one class: Eq. 5-6); then
/// f_c = 2 n_l p Σ_ij (N_ij/A)⟨E_contact,ij⟩/(l cosφ). Splitting a monosize powder into identical
/// classes gives the monosize f_c exactly.
///
/// # References
/// Physics.md §3.2; seed ch. 5 (Eq. 5-2 … 5-8).
pub(crate) fn evaluate_contact_resolved(
    plan: &Plan<'_>,
    notes: &mut Notes,
) -> Result<ContactResolved> {
    let scene = plan.scene;
    let (Some(classes), Some(partial)) = (scene.particles.classes.as_ref(), plan.partial.as_ref())
    else {
        return Err(PercError::Unsupported {
            model: "perc-contact-resolved",
            reason: "needs [[particles.classes]]".into(),
        });
    };
    let ClassBinder {
        radii,
        number_density: n,
        binder_volume: v,
    } = class_binder(plan, classes)?;
    let (z, zi) = (&partial.z, &partial.class_coordination);
    let k = classes.len();
    let phi = plan.packing_fraction;
    let mut weighted_length = 0.0;
    let mut contacts = 0.0;
    let mut per_pair = Vec::with_capacity(k * (k + 1) / 2);
    for i in 0..k {
        for j in i..k {
            let c = if i == j {
                0.5 * n[i] * z[i][i]
            } else {
                n[i] * z[i][j]
            };
            if c == 0.0 {
                continue;
            }
            let volume = v[i] / zi[i] + v[j] / zi[j];
            let mut pair_notes = Notes::new(notes.enabled && i == 0 && j == 0);
            let laws = contact_laws(plan, radii[i], radii[j], Some(volume), &mut pair_notes)?;
            if i == 0 && j == 0 {
                notes.used.append(&mut pair_notes.used);
                notes.skipped.append(&mut pair_notes.skipped);
            }
            weighted_length += c * (radii[i] + radii[j]);
            contacts += c;
            per_pair.push((c, radii[i] + radii[j], laws));
        }
    }
    if contacts == 0.0 {
        return Err(PercError::Unsupported {
            model: "perc-contact-resolved",
            reason: "the mixture has no contacts".into(),
        });
    }
    let step = weighted_length / contacts * (HEXAGONAL_PACKING_FRACTION / phi).cbrt();
    let layers = scene.packing.shear_layers * scene.packing.rupture_probability;
    let per_energy = 2.0 * layers / (step * scene.stress.yield_locus_angle_deg.to_radians().cos());
    let mut terms = StrengthTerms::default();
    let mut bonds = 0.0;
    for (c, centre_distance, laws) in &per_pair {
        let per_area = 2.0 * c * centre_distance;
        bonds += per_area;
        let w = laws.wet_fraction;
        terms.capillary_pa += per_energy * per_area * w * laws.wet.bond_energy_j;
        terms.van_der_waals_pa += per_energy * per_area * (1.0 - w) * laws.dry.bond_energy_j;
        terms.friction_pa += per_energy
            * step
            * per_area
            * (w * laws.wet.friction * laws.wet.pull_off_force_n
                + (1.0 - w) * laws.dry.friction * laws.dry.pull_off_force_n);
        terms.viscous_pa += per_energy * per_area * w * laws.wet.viscous_energy_j;
        if laws.alpha > BRIDGE_COALESCENCE_RAD {
            notes.warn(|| format!("a bridge type has half-filling angle {:.3} rad > 30°: funicular, the pendular model does not apply", laws.alpha));
        }
    }
    Ok(ContactResolved {
        terms,
        elementary_step_m: step,
        bridges_per_area_m2: bonds,
    })
}

/// Per class: radius R_i, number density n_i and binder volume v_i per particle.
struct ClassBinder {
    radii: Vec<f64>,
    number_density: Vec<f64>,
    binder_volume: Vec<f64>,
}

/// The classes' radii, number densities and binder per particle (binder coats the particles by
/// surface area).
fn class_binder(plan: &Plan<'_>, classes: &[crate::scene::SizeClass]) -> Result<ClassBinder> {
    let scene = plan.scene;
    let pairs = scene
        .particles
        .diameters_and_mass_fractions()
        .unwrap_or_default();
    let psd = SizeDistribution::from_mass_fractions(&pairs)?;
    let phi = plan.packing_fraction;
    let k = classes.len();
    let radii: Vec<f64> = classes.iter().map(|c| 0.5 * c.diameter_m).collect();
    let mass: Vec<f64> = psd.mass_fractions();
    let n: Vec<f64> = (0..k)
        .map(|i| phi * mass[i] / (4.0 / 3.0 * PI * radii[i].powi(3)))
        .collect();
    let surface: f64 = (0..k).map(|i| n[i] * 4.0 * PI * radii[i] * radii[i]).sum();
    let binder_per_volume = match (&plan.liquid, &scene.binder) {
        (Liquid::Binder, Some(b)) => {
            b.mass_fraction * scene.particles.density_kg_m3 * phi / b.density_kg_m3
        }
        _ => 0.0,
    };
    let v: Vec<f64> = (0..k)
        .map(|i| binder_per_volume * 4.0 * PI * radii[i] * radii[i] / surface)
        .collect();
    Ok(ClassBinder {
        radii,
        number_density: n,
        binder_volume: v,
    })
}
