//! A water meniscus condensed from humid air (constant Kelvin radius, volatile): seed Eq. 3-6
//! integrated from the asperity tops, or the exact meniscus at the Kelvin pressure, as planned.

use super::super::routes::WaterRoute;
use super::*;

/// The condensed meniscus the liquid decision found.
pub(super) struct Meniscus {
    pub(super) kelvin_radius_m: f64,
    pub(super) start_gap_m: f64,
    pub(super) critical_rh: f64,
}

/// Fills the wet side of `laws` for a water meniscus between the spheres of `pair`.
#[inline]
pub(super) fn laws(
    plan: &Plan<'_>,
    pair: &Pair,
    meniscus: Meniscus,
    laws: &mut Laws,
    notes: &mut Notes,
) -> Result<()> {
    let scene = plan.scene;
    let Meniscus {
        kelvin_radius_m: r_k,
        start_gap_m,
        critical_rh,
    } = meniscus;
    let env = scene.environment.as_ref();
    let theta_w = angle(
        "environment.water_contact_angle_deg",
        env.map_or(0.0, |e| e.water_contact_angle_deg),
    )?;
    let gamma = Condensate::WATER_20C.surface_tension_n_m;
    laws.surface_tension = Some(gamma);
    laws.critical_rh = Some(critical_rh);
    let g = pair.geometry;
    let eq_3_6 = kelvin_meniscus_work_j(g, gamma, theta_w, r_k, start_gap_m)?;
    let wet = &mut laws.wet;
    match plan.water.as_ref().unwrap_or(&WaterRoute::Eq36) {
        WaterRoute::Exact(why) => {
            // The exact meniscus at the Kelvin pressure (constant mean curvature).
            let family = ConstantPressureFamily::from_kelvin_radius(g, theta_w, -r_k)?;
            wet.bond_energy_j = family.work_of_separation_j(gamma, start_gap_m)?;
            wet.pull_off_force_n = family.force_n(gamma, start_gap_m)?;
            notes.used(|| {
                format!(
                    "capillary: exact Kelvin meniscus (young-laplace-constant-pressure; {}): work from the asperity tops to rupture at {:.4e} m = {:.4e} J per bridge (Eq. 3-6 integrated would give {eq_3_6:.4e} J, {:+.2} %)",
                    why.text(),
                    family.rupture_distance_m(),
                    wet.bond_energy_j,
                    100.0 * (eq_3_6 / wet.bond_energy_j - 1.0)
                )
            });
        }
        WaterRoute::Eq36 => {
            wet.bond_energy_j = eq_3_6;
            wet.pull_off_force_n =
                cohesion_forces::capillary::kelvin_meniscus::kelvin_meniscus_force_n(
                    g,
                    gamma,
                    theta_w,
                    r_k,
                    start_gap_m,
                )?;
            notes.used(|| format!("capillary: Kelvin meniscus work from the asperity tops to rupture = {:.4e} J per bridge (Eq. 3-6 integrated, the Derjaguin limit: it overestimates by about {EQ_3_6_WORK_EXCESS} (|r_K|/R*)^(1/2) = {:.1e} here at theta = 0, more at larger angles; set model.tolerance or model.capillary = \"young-laplace-constant-pressure\" for the exact meniscus)", wet.bond_energy_j, EQ_3_6_WORK_EXCESS * (r_k / g.harmonic_radius_m()).sqrt()));
        }
    }
    if !plan.basic_only() {
        match scene.particles.friction_dry {
            Some(mu) => {
                wet.friction = mu;
                notes.used(|| {
                    format!("friction of water-bridged contacts: particles.friction_dry = {mu}")
                });
            }
            None => notes.skip("friction", || "no particles.friction_dry given".into()),
        }
        notes.skip("viscous", || {
            "water films: viscous dissipation negligible (not modelled)".into()
        });
    }
    laws.wet_fraction = 1.0;
    Ok(())
}
