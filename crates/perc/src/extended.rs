//! Extended PERC (physics.md §3.1): wet and dry contacts, van der Waals with roughness,
//! friction work and (this project's extension) viscous dissipation, in one energy balance.
//!
//! Per broken contact the zone pays E_contact = E_bond + µF_adh·l (+ E_viscous for wet
//! contacts), and
//! f_c = 2 n_l p (N/A) ⟨E_contact⟩ / (l cosφ),
//! with N/A and l from the basic chain. The mean runs over wet (fraction w) and dry contacts.
//! The three parts are reported separately; the friction part does not depend on l.

use core::f64::consts::PI;

/// What one kind of contact contributes when it breaks.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ContactLaw {
    /// Bond energy E_bond (J): bridge energy (wet) or van der Waals energy at H₀ (dry).
    pub bond_energy_j: f64,
    /// Pull-off force F_adh (N), which loads the friction.
    pub pull_off_force_n: f64,
    /// Friction coefficient µ of this kind of contact (0 when no friction term).
    pub friction: f64,
    /// Viscous dissipation while the bridge stretches to rupture (J); 0 for dry contacts.
    pub viscous_energy_j: f64,
}

/// The strength terms (Pa).
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct StrengthTerms {
    /// Bond energy of wet contacts (capillary bridges).
    pub capillary_pa: f64,
    /// Bond energy of dry contacts (van der Waals).
    pub van_der_waals_pa: f64,
    /// Friction work µF_adh·l of all contacts.
    pub friction_pa: f64,
    /// Viscous dissipation of the bridges.
    pub viscous_pa: f64,
}

impl StrengthTerms {
    /// f_c, the sum of the terms (Pa).
    pub fn total_pa(&self) -> f64 {
        self.capillary_pa + self.van_der_waals_pa + self.friction_pa + self.viscous_pa
    }

    /// `self + w·other`, for weighted mixtures.
    pub fn add_scaled(&mut self, other: &Self, weight: f64) {
        self.capillary_pa += weight * other.capillary_pa;
        self.van_der_waals_pa += weight * other.van_der_waals_pa;
        self.friction_pa += weight * other.friction_pa;
        self.viscous_pa += weight * other.viscous_pa;
    }
}

/// The energy balance of the shear zone with wet and dry contacts.
///
/// # Formula
/// P = 2 n_l p (N/A)/(l cosφ);
/// capillary = P·w·E_wet, van der Waals = P·(1−w)·E_dry,
/// friction = P·l·[w µ_wet F_wet + (1−w) µ_dry F_dry] = 2 n_l p (N/A)⟨µF⟩/cosφ,
/// viscous = P·w·E_visc. With w = 1, no friction and no viscosity this is the basic PERC
/// chain exactly.
///
/// # References
/// Seed Eq. 5-9 (not recoverable in print; rebuilt from the energy balance, physics.md §3.1).
///
/// ```
/// # use cohesion_perc::extended::*;
/// let wet = ContactLaw { bond_energy_j: 1e-12, ..Default::default() };
/// let t = zone_strength(1e9, 50e-6, 10.0, 1.0, 0.5, 1.0, &wet, &ContactLaw::default());
/// let expected = 2.0 * 10.0 * 1e9 * 1e-12 / (50e-6 * 0.5f64.cos());
/// assert!((t.capillary_pa - expected).abs() < 1e-9 * expected);
/// ```
#[allow(clippy::too_many_arguments)]
pub fn zone_strength(
    bridges_per_area_m2: f64,
    elementary_step_m: f64,
    shear_layers: f64,
    rupture_probability: f64,
    yield_locus_angle_rad: f64,
    wet_fraction: f64,
    wet: &ContactLaw,
    dry: &ContactLaw,
) -> StrengthTerms {
    let per_energy = 2.0 * shear_layers * rupture_probability * bridges_per_area_m2
        / (elementary_step_m * yield_locus_angle_rad.cos());
    let w = wet_fraction;
    StrengthTerms {
        capillary_pa: per_energy * w * wet.bond_energy_j,
        van_der_waals_pa: per_energy * (1.0 - w) * dry.bond_energy_j,
        friction_pa: per_energy
            * elementary_step_m
            * (w * wet.friction * wet.pull_off_force_n
                + (1.0 - w) * dry.friction * dry.pull_off_force_n),
        viscous_pa: per_energy * w * wet.viscous_energy_j,
    }
}

/// Dry contact of two equal spheres at closest approach H₀, reduced by roughness.
///
/// # Formula
/// E_dry = A R*/(12 H₀ K), F_dry = A R*/(12 H₀² K), R* = R for equal spheres (the Derjaguin
/// sphere–sphere energy and force at H₀, divided by the roughness factor K ≥ 1).
///
/// # References
/// Seed Eq. 5-9; physics.md §3.1; Rabinovich et al., J. Colloid Interface Sci. 232 (2000) 10.
///
/// ```
/// # use cohesion_perc::extended::dry_contact;
/// let c = dry_contact(6.5e-20, 25e-6, 0.3e-9, 1.0, 0.2);
/// assert!((c.pull_off_force_n * 0.3e-9 - c.bond_energy_j).abs() < 1e-30);
/// ```
pub fn dry_contact(
    hamaker_j: f64,
    harmonic_radius_m: f64,
    closest_approach_m: f64,
    roughness_factor: f64,
    friction: f64,
) -> ContactLaw {
    let energy = hamaker_j * harmonic_radius_m / (12.0 * closest_approach_m * roughness_factor);
    ContactLaw {
        bond_energy_j: energy,
        pull_off_force_n: energy / closest_approach_m,
        friction,
        viscous_energy_j: 0.0,
    }
}

/// Viscous work of stretching a bridge from H₀ to rupture at speed v.
///
/// # Formula
/// E_visc = ∫_{H₀}^{S_c} 6πηR_eff²v/H dH = 6πηR_eff²v·ln(S_c/H₀), R_eff = R₁R₂/(R₁+R₂),
/// with v the relative speed of neighbouring layers (shear rate × particle diameter). 0 when
/// S_c ≤ H₀. This project's extension of PERC (the seed estimates the term as negligible).
///
/// # References
/// O. Reynolds (1886); physics.md §2.8.
///
/// ```
/// # use cohesion_perc::extended::viscous_bridge_energy_j;
/// let e = viscous_bridge_energy_j(1e-3, 12.5e-6, 1e-4, 1e-9, 1e-9 * std::f64::consts::E);
/// assert!((e - 6.0 * std::f64::consts::PI * 1e-3 * 12.5e-6f64.powi(2) * 1e-4).abs() < 1e-24);
/// ```
pub fn viscous_bridge_energy_j(
    viscosity_pa_s: f64,
    reduced_radius_m: f64,
    speed_m_s: f64,
    closest_approach_m: f64,
    rupture_distance_m: f64,
) -> f64 {
    if rupture_distance_m <= closest_approach_m {
        return 0.0;
    }
    6.0 * PI
        * viscosity_pa_s
        * reduced_radius_m
        * reduced_radius_m
        * speed_m_s
        * (rupture_distance_m / closest_approach_m).ln()
}
