//! The dry contact of a pair: van der Waals with the roughness factor, and dry friction; or why
//! it is skipped (the basic model, every contact wet, no Hamaker constant).

use super::*;

/// Fills the dry side of `laws` (and its roughness factor), or notes why it is skipped.
#[inline]
pub(super) fn laws(plan: &Plan<'_>, pair: &Pair, laws: &mut Laws, notes: &mut Notes) -> Result<()> {
    let p = &plan.scene.particles;
    if plan.basic_only() {
        notes.skip("van_der_waals", || {
            "model.strength = perc: the seed's Eq. 5-8 chain has capillary bridges only".into()
        });
        notes.skip("friction", || {
            "model.strength = perc: friction ignored in the basic model".into()
        });
        notes.skip("viscous", || "model.strength = perc".into());
        return Ok(());
    }
    if laws.wet_fraction >= 1.0 {
        notes.skip("van_der_waals", || {
            let medium = match plan.liquid {
                // Tabor-Winterton A_132 of silica/glass across each liquid (Israelachvili,
                // Table 13.2 and Eq. 13.16).
                Liquid::Water { .. } => "the solid across condensed water, A_132 ~ 0.1-1e-20 J for silica or quartz",
                _ => "the solid across the binder, e.g. glass across oil A_132 ~ 0.04-0.15e-20 J",
            };
            format!("all contacts are wet: the dry Hamaker term never applies inside a liquid bridge ({medium}, far below the bridge's own force)")
        });
        return Ok(());
    }
    let Some(a) = p.hamaker_j else {
        notes.skip("van_der_waals", || "no particles.hamaker_j given".into());
        return Ok(());
    };
    let r_star = pair.geometry.harmonic_radius_m();
    let h0 = pair.closest_approach_m;
    laws.k_factor = match (p.roughness_rms_m, p.asperity_spacing_m) {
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
    let dry = dry_contact(a, r_star, h0, laws.k_factor, p.friction_dry.unwrap_or(0.0));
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
    laws.dry = dry;
    Ok(())
}
