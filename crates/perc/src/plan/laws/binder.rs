//! A binder bridge: its volume, half-filling angle and saturation; its bond energy by the
//! planned route; wet friction and viscous work.

use super::super::routes::BinderRoute;
use super::*;
use crate::scene::Binder;

/// Fills the wet side of `laws` for a binder bridge between the spheres of `pair`.
#[inline]
pub(super) fn laws(
    plan: &Plan<'_>,
    pair: &Pair,
    bridge_volume_override: Option<f64>,
    laws: &mut Laws,
    notes: &mut Notes,
) -> Result<()> {
    let scene = plan.scene;
    let p = &scene.particles;
    let (Some(b), Some(route)) = (scene.binder.as_ref(), plan.binder.as_ref()) else {
        return Err(PercError::Unsupported {
            model: "planner",
            reason: "binder vanished".into(),
        });
    };
    let theta = angle("binder.contact_angle_deg", b.contact_angle_deg)?;
    let r_star = pair.geometry.harmonic_radius_m();
    laws.surface_tension = Some(b.surface_tension_n_m);
    laws.bridge_volume = match bridge_volume_override {
        Some(v) => v,
        None => bridge_volume_m3(
            pair.geometry.smaller_radius_m(),
            b.mass_fraction,
            p.density_kg_m3,
            b.density_kg_m3,
            plan.coordination,
        ),
    };
    laws.alpha = half_filling_angle_rad(laws.bridge_volume, r_star);
    laws.saturation = saturation(plan, b)?;
    let bridge = Bridge::new(
        pair.geometry,
        laws.bridge_volume,
        theta,
        b.surface_tension_n_m,
    )?;
    let boundary = if b.volatile {
        "constant radius (volatile binder)"
    } else {
        "constant volume (non-volatile binder)"
    };
    let volume = laws.bridge_volume;
    let wet = &mut laws.wet;
    match route {
        BinderRoute::Surface => {
            wet.bond_energy_j = bridge_energy_j(b.surface_tension_n_m, r_star, laws.alpha, theta);
            wet.pull_off_force_n = bridge.derjaguin_contact_force_n();
            notes.used(|| {
                format!(
                    "capillary: seed surface energy E1 = 2 pi gamma R^2 alpha^2 cos(theta) = {:.4e} J per bridge, V1 = {volume:.4e} m3 from the binder shared by n/2 bridges, {boundary}",
                    wet.bond_energy_j
                )
            });
        }
        BinderRoute::Work { model, .. } => {
            let kind = model.as_model();
            let work = work_of_separation(kind, &bridge)?;
            wet.bond_energy_j = work.work_j;
            wet.pull_off_force_n = kind.force(&bridge, 0.0)?.force_n;
            notes.used(|| {
                format!(
                    "capillary: work of separation to rupture ({:.3e} m) with the {} model = {:.4e} J per bridge, {boundary}",
                    work.rupture_distance_m,
                    route.label(scene),
                    work.work_j
                )
            });
        }
    }
    if !plan.basic_only() {
        friction_and_viscous(plan, pair, b, &bridge, laws, notes)?;
    }
    laws.wet_fraction = 1.0;
    Ok(())
}

/// Liquid saturation of the pore space; more liquid than pore space is refused.
fn saturation(plan: &Plan<'_>, b: &Binder) -> Result<f64> {
    let porosity = plan.porosity();
    let rho_s = plan.scene.particles.density_kg_m3;
    let saturation = schubert::saturation(b.mass_fraction, porosity, rho_s, b.density_kg_m3);
    if saturation <= 1.0 {
        return Ok(saturation);
    }
    // More liquid than pore space: no bridge model, pendular or not, describes it.
    let largest = porosity * b.density_kg_m3 / ((1.0 - porosity) * rho_s);
    Err(PercError::Scene {
        location: String::new(),
        message: format!(
            "binder.mass_fraction = {} fills {:.4e} times the pore space (saturation above 1): at packing fraction {:.3} it must be at most {largest:.4} (the pendular bridge model holds up to saturation {FUNICULAR_SATURATION}, mass fraction {:.4})",
            cohesion_forces::error::brief(b.mass_fraction),
            saturation,
            1.0 - porosity,
            FUNICULAR_SATURATION * largest
        ),
    })
}

/// Wet friction (µ × pull-off force × step) and the viscous work of a bridge pulled to rupture.
fn friction_and_viscous(
    plan: &Plan<'_>,
    pair: &Pair,
    b: &Binder,
    bridge: &Bridge,
    laws: &mut Laws,
    notes: &mut Notes,
) -> Result<()> {
    let wet = &mut laws.wet;
    match b.friction_wet {
        Some(mu) => {
            wet.friction = mu;
            notes.used(|| {
                format!(
                    "friction of wet contacts: mu = {mu} x pull-off force {:.4e} N x step l",
                    wet.pull_off_force_n
                )
            });
        }
        None => notes.skip("friction", || {
            "wet contacts: no binder.friction_wet given".into()
        }),
    }
    match (b.viscosity_pa_s, plan.scene.stress.shear_rate_1_s) {
        (Some(eta), Some(rate)) if eta > 0.0 && rate > 0.0 => {
            let rupture = lian_rupture_distance_m(laws.bridge_volume, bridge.contact_angle())?;
            let speed = rate * (pair.r1 + pair.r2);
            wet.viscous_energy_j = viscous_bridge_energy_j(
                eta,
                pair.geometry.reduced_radius_m(),
                speed,
                pair.closest_approach_m,
                rupture,
            );
            notes.used(|| {
                format!(
                    "viscous: Reynolds dissipation to rupture at {speed:.3e} m/s (shear rate x diameter) = {:.4e} J per bridge",
                    wet.viscous_energy_j
                )
            });
        }
        _ => notes.skip("viscous", || {
            "needs binder.viscosity_pa_s and stress.shear_rate_1_s".into()
        }),
    }
    Ok(())
}
