//! The basic PERC derivation chain (physics.md §3, seed ch. 5), one function per step.
//!
//! The closed form [`closed_form_fc_pa`] is a consequence of the chain, not an input:
//! [`BasicPerc::fc_pa`] evaluates the chain step by step and a test pins the two together.

use crate::error::{Result, out_of_range};
use cohesion_forces::ContactAngle;
use core::f64::consts::PI;

/// Packing fraction of hexagonal close packing, k_h = π/(3√2) ≈ 0.7405 (the seed rounds to 0.74).
pub const HEXAGONAL_PACKING_FRACTION: f64 = 0.740_480_489_693_061;

/// Step 1 [5-2]: volume of one bridge when the binder of a particle is shared by its n/2 bridges.
///
/// # Formula
/// V₁ = 8πR³Cρ_s/(3nρ_l), C the binder-to-solid mass ratio, n the coordination number.
///
/// # References
/// Seed Eq. 5-2; physics.md §3.
///
/// ```
/// # use cohesion_perc::chain::bridge_volume_m3;
/// let v = bridge_volume_m3(25e-6, 0.01, 2500.0, 950.0, 6.0);
/// assert!((v - 8.0 * std::f64::consts::PI * 25e-6f64.powi(3) * 0.01 * 2500.0 / (18.0 * 950.0)).abs() < 1e-30);
/// ```
pub fn bridge_volume_m3(
    radius_m: f64,
    binder_mass_fraction: f64,
    solid_density_kg_m3: f64,
    liquid_density_kg_m3: f64,
    coordination: f64,
) -> f64 {
    8.0 * PI * radius_m.powi(3) * binder_mass_fraction * solid_density_kg_m3
        / (3.0 * coordination * liquid_density_kg_m3)
}

/// Step 2 [5-3]: half-filling angle of a bridge of volume V at contact.
///
/// # Formula
/// From V = (π/2)R³α⁴ (Eq. 4-16 at H = 0): α = (2V/(πR³))^{1/4}. Valid for α ≪ 1.
///
/// # References
/// Seed Eq. 4-16, 5-3.
///
/// ```
/// # use cohesion_perc::chain::half_filling_angle_rad;
/// let a = half_filling_angle_rad(std::f64::consts::PI / 2.0 * 1e-4, 1.0);
/// assert!((a - 0.1).abs() < 1e-15);
/// ```
pub fn half_filling_angle_rad(bridge_volume_m3: f64, radius_m: f64) -> f64 {
    (2.0 * bridge_volume_m3 / (PI * radius_m.powi(3)))
        .sqrt()
        .sqrt()
}

/// Step 3 [5-1]: surface energy of one bridge between equal spheres.
///
/// # Formula
/// E₁ = 2πγR²α²cosθ.
///
/// # References
/// Seed Eq. 4-15, 5-1.
///
/// ```
/// # use cohesion_perc::chain::bridge_energy_j;
/// # use cohesion_forces::ContactAngle;
/// let e = bridge_energy_j(0.03, 25e-6, 0.1, ContactAngle::from_degrees(0.0).unwrap());
/// assert!((e - 2.0 * std::f64::consts::PI * 0.03 * 625e-12 * 0.01).abs() < 1e-25);
/// ```
pub fn bridge_energy_j(
    surface_tension_n_m: f64,
    radius_m: f64,
    half_filling_angle_rad: f64,
    contact_angle: ContactAngle,
) -> f64 {
    2.0 * PI
        * surface_tension_n_m
        * radius_m
        * radius_m
        * half_filling_angle_rad
        * half_filling_angle_rad
        * contact_angle.cos()
}

/// Step 4 [5-4]: bridges crossing a plane of unit area in the shear zone.
///
/// # Formula
/// N/A = 3k_r n/(2πR²): particles per unit area of a layer k_r/( (4/3)πR³ )·2R, each with n/2
/// bridges, half of them crossing the plane.
///
/// # References
/// Seed Eq. 5-4.
///
/// ```
/// # use cohesion_perc::chain::bridges_per_area_m2;
/// let n = bridges_per_area_m2(0.64, 6.0, 25e-6);
/// assert!((n - 3.0 * 0.64 * 6.0 / (2.0 * std::f64::consts::PI * 625e-12)).abs() < 1e-3);
/// ```
pub fn bridges_per_area_m2(packing_fraction: f64, coordination: f64, radius_m: f64) -> f64 {
    3.0 * packing_fraction * coordination / (2.0 * PI * radius_m * radius_m)
}

/// Step 5 [5-5]: energy per unit area to move n_l layers one step.
///
/// # Formula
/// E/A = n_l·p·(N/A)·E₁.
///
/// # References
/// Seed Eq. 5-5.
///
/// ```
/// # use cohesion_perc::chain::zone_energy_per_area_j_m2;
/// assert_eq!(zone_energy_per_area_j_m2(10.0, 0.5, 4.0, 2.0), 40.0);
/// ```
pub fn zone_energy_per_area_j_m2(
    shear_layers: f64,
    rupture_probability: f64,
    bridges_per_area_m2: f64,
    energy_per_bridge_j: f64,
) -> f64 {
    shear_layers * rupture_probability * bridges_per_area_m2 * energy_per_bridge_j
}

/// Step 6 [5-6]: the elementary displacement of a layer, from random to hexagonal spacing.
///
/// # Formula
/// l = 2R(k_h/k_r)^{1/3}, k_h = π/(3√2).
///
/// # References
/// Seed Eq. 5-6.
///
/// ```
/// # use cohesion_perc::chain::*;
/// assert!((elementary_step_m(1.0, HEXAGONAL_PACKING_FRACTION) - 2.0).abs() < 1e-15);
/// ```
pub fn elementary_step_m(radius_m: f64, packing_fraction: f64) -> f64 {
    2.0 * radius_m * (HEXAGONAL_PACKING_FRACTION / packing_fraction).cbrt()
}

/// Step 7 [2-2, 5-7]: unconfined yield strength from the shear stress of the zone.
///
/// # Formula
/// The Mohr circle through the origin tangent to the yield locus of angle φ has τ = (f_c/2)cosφ,
/// so f_c = 2τ/cosφ; the work balance W = A l τ = E gives τ = (E/A)/l.
///
/// # References
/// Seed Eq. 2-2, 5-7.
///
/// ```
/// # use cohesion_perc::chain::fc_from_shear_stress_pa;
/// assert!((fc_from_shear_stress_pa(1.0, 60f64.to_radians()) - 4.0).abs() < 1e-12);
/// ```
pub fn fc_from_shear_stress_pa(shear_stress_pa: f64, yield_locus_angle_rad: f64) -> f64 {
    2.0 * shear_stress_pa / yield_locus_angle_rad.cos()
}

/// The closed form of the basic PERC model [5-8].
///
/// # Formula
/// f_c = 12 n_l p k_r γ cosθ √(Cnρ_s/(3ρ_l)) / (R (k_h/k_r)^{1/3} cosφ): f_c ∝ C^{1/2} and ∝ 1/D.
///
/// # References
/// Seed Eq. 5-8 (garbled in print; reconstructed in physics.md §3).
///
/// ```
/// # use cohesion_perc::chain::*;
/// let p = BasicPerc::seed_default();
/// assert!((p.fc_pa() / closed_form_fc_pa(&p) - 1.0).abs() < 1e-12);
/// ```
pub fn closed_form_fc_pa(p: &BasicPerc) -> f64 {
    let kr = p.packing_fraction;
    12.0 * p.shear_layers
        * p.rupture_probability
        * kr
        * p.surface_tension_n_m
        * p.contact_angle.cos()
        * (p.binder_mass_fraction * p.coordination * p.solid_density_kg_m3
            / (3.0 * p.liquid_density_kg_m3))
            .sqrt()
        / (p.radius_m * (HEXAGONAL_PACKING_FRACTION / kr).cbrt() * p.yield_locus_angle_rad.cos())
}

/// Inputs of the basic PERC model (monosize, all contacts wet, no friction).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BasicPerc {
    /// Particle radius R (m).
    pub radius_m: f64,
    /// Binder mass / solid mass C.
    pub binder_mass_fraction: f64,
    /// Solid density ρ_s (kg/m³).
    pub solid_density_kg_m3: f64,
    /// Liquid density ρ_l (kg/m³).
    pub liquid_density_kg_m3: f64,
    /// Surface tension γ (N/m).
    pub surface_tension_n_m: f64,
    /// Contact angle θ.
    pub contact_angle: ContactAngle,
    /// Coordination number n (bridges per particle).
    pub coordination: f64,
    /// Random packing fraction k_r.
    pub packing_fraction: f64,
    /// Number of shear-zone layers n_l.
    pub shear_layers: f64,
    /// Probability p that a bridge in the zone breaks.
    pub rupture_probability: f64,
    /// Angle φ of the yield locus (rad).
    pub yield_locus_angle_rad: f64,
}

/// The intermediate values of the chain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainValues {
    /// V₁ (m³).
    pub bridge_volume_m3: f64,
    /// α (rad).
    pub half_filling_angle_rad: f64,
    /// E₁ (J).
    pub bridge_energy_j: f64,
    /// N/A (1/m²).
    pub bridges_per_area_m2: f64,
    /// E/A (J/m²).
    pub zone_energy_per_area_j_m2: f64,
    /// l (m).
    pub elementary_step_m: f64,
    /// τ (Pa).
    pub shear_stress_pa: f64,
    /// f_c (Pa).
    pub fc_pa: f64,
}

impl BasicPerc {
    /// The seed's system: 50 µm glass beads (ρ 2500) with 1 wt% mineral oil (ρ 950, γ 30 mN/m,
    /// θ 10°), n = 6, k_r = 0.64, n_l = 10, p = 1, φ = 30°.
    pub fn seed_default() -> Self {
        Self {
            radius_m: 25e-6,
            binder_mass_fraction: 0.01,
            solid_density_kg_m3: 2500.0,
            liquid_density_kg_m3: 950.0,
            surface_tension_n_m: 0.030,
            contact_angle: ContactAngle::from_degrees(10.0).unwrap_or(ContactAngle::ZERO),
            coordination: 6.0,
            packing_fraction: 0.64,
            shear_layers: 10.0,
            rupture_probability: 1.0,
            yield_locus_angle_rad: 30f64.to_radians(),
        }
    }

    /// Checks every input; the error names the parameter and its range.
    pub fn validate(&self) -> Result<()> {
        let positive = |name: &str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(out_of_range(name, v, "> 0 and finite"))
            }
        };
        positive("radius_m", self.radius_m)?;
        if !(self.binder_mass_fraction.is_finite() && self.binder_mass_fraction >= 0.0) {
            return Err(out_of_range(
                "binder_mass_fraction",
                self.binder_mass_fraction,
                ">= 0 and finite",
            ));
        }
        positive("solid_density_kg_m3", self.solid_density_kg_m3)?;
        positive("liquid_density_kg_m3", self.liquid_density_kg_m3)?;
        positive("surface_tension_n_m", self.surface_tension_n_m)?;
        positive("coordination", self.coordination)?;
        if !(self.packing_fraction > 0.0 && self.packing_fraction < HEXAGONAL_PACKING_FRACTION) {
            return Err(out_of_range(
                "packing_fraction",
                self.packing_fraction,
                "in (0, 0.7405) (below hexagonal close packing)",
            ));
        }
        positive("shear_layers", self.shear_layers)?;
        if !(self.rupture_probability > 0.0 && self.rupture_probability <= 1.0) {
            return Err(out_of_range(
                "rupture_probability",
                self.rupture_probability,
                "in (0, 1]",
            ));
        }
        if !(self.yield_locus_angle_rad >= 0.0 && self.yield_locus_angle_rad < 0.5 * PI) {
            return Err(out_of_range(
                "yield_locus_angle_rad",
                self.yield_locus_angle_rad,
                "in [0, pi/2)",
            ));
        }
        Ok(())
    }

    /// Evaluates the chain step by step.
    pub fn chain(&self) -> ChainValues {
        let r = self.radius_m;
        let v1 = bridge_volume_m3(
            r,
            self.binder_mass_fraction,
            self.solid_density_kg_m3,
            self.liquid_density_kg_m3,
            self.coordination,
        );
        let alpha = half_filling_angle_rad(v1, r);
        let e1 = bridge_energy_j(self.surface_tension_n_m, r, alpha, self.contact_angle);
        let n_per_area = bridges_per_area_m2(self.packing_fraction, self.coordination, r);
        let zone =
            zone_energy_per_area_j_m2(self.shear_layers, self.rupture_probability, n_per_area, e1);
        let step = elementary_step_m(r, self.packing_fraction);
        let tau = zone / step;
        ChainValues {
            bridge_volume_m3: v1,
            half_filling_angle_rad: alpha,
            bridge_energy_j: e1,
            bridges_per_area_m2: n_per_area,
            zone_energy_per_area_j_m2: zone,
            elementary_step_m: step,
            shear_stress_pa: tau,
            fc_pa: fc_from_shear_stress_pa(tau, self.yield_locus_angle_rad),
        }
    }

    /// f_c from the chain (Pa).
    pub fn fc_pa(&self) -> f64 {
        self.chain().fc_pa
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chain_equals_closed_form() {
        let mut p = BasicPerc::seed_default();
        for (c, d) in [(0.001, 10e-6), (0.01, 50e-6), (0.05, 200e-6)] {
            p.binder_mass_fraction = c;
            p.radius_m = d / 2.0;
            assert!((p.fc_pa() / closed_form_fc_pa(&p) - 1.0).abs() < 1e-13);
        }
    }

    #[test]
    fn seed_system_value() {
        // Hand evaluation of the closed form for the seed system (physics.md §3).
        let p = BasicPerc::seed_default();
        let root = (0.01f64 * 6.0 * 2500.0 / (3.0 * 950.0)).sqrt();
        let expected = 12.0 * 10.0 * 0.64 * 0.030 * 10f64.to_radians().cos() * root
            / (25e-6 * (HEXAGONAL_PACKING_FRACTION / 0.64).cbrt() * 30f64.to_radians().cos());
        assert!((p.fc_pa() / expected - 1.0).abs() < 1e-13);
        assert!(p.fc_pa() > 1e4 && p.fc_pa() < 1e5, "{}", p.fc_pa());
    }
}
