//! Load-dependent adhesion (Tomas): contacts consolidated under a normal force adhere more
//! strongly, which turns PERC's load-independent f_c into a linear flow function f_c(σ₁).
//!
//! # Formula
//! A contact pressed by the normal force F_N during consolidation flattens plastically, and its
//! solid–solid adhesion grows as F_H = (1 + κ)F_H0 + κF_N, with κ ≥ 0 the elastic-plastic
//! contact consolidation coefficient (0: rigid contacts) and F_H0 the adhesion of the
//! unloaded contact. The normal force per contact under the major principal stress σ₁ follows
//! from Rumpf's force–stress relation σ = ((1 − ε)/π) k F/d² (physics.md §4):
//! F_N = π d² σ₁ / ((1 − ε) k). In the PERC balance the dry (van der Waals) bond energy and the
//! friction of dry contacts scale with F_H/F_H0; liquid bridges do not consolidate. So
//! f_c(σ₁) = f_c,wet + (1 + κ + κF_N/F_H0)·f_c,dry = f_c0 + a₁σ₁ with
//! f_c0 = f_c,wet + (1 + κ) f_c,dry and a₁ = κ f_c,dry π d² / ((1 − ε) k F_H0).
//! Taking σ₁ for the stress that consolidates the contacts of the shear zone is this project's
//! reading; Tomas relates F_N to the consolidation stress in the same way.
//!
//! # References
//! physics.md §4; J. Tomas, KONA Powder Part. J. 18 (2000) 157 (particle adhesion fundamentals
//! and bulk powder consolidation); H. Rumpf, Chem. Ing. Tech. 30 (1958) 144.

use core::f64::consts::PI;
use serde::Serialize;

/// Normal force per contact (N) under a compressive stress σ (Pa), by Rumpf's relation.
///
/// # Formula
/// F_N = π d² σ / ((1 − ε) k), d the particle diameter, ε the porosity, k the coordination.
///
/// # References
/// H. Rumpf, Chem. Ing. Tech. 30 (1958) 144; physics.md §4.
///
/// ```
/// # use cohesion_perc::consolidation::contact_normal_force_n;
/// // 50 µm spheres, ε = 0.36, k = 6, σ₁ = 1 kPa: about 2 µN per contact.
/// let f = contact_normal_force_n(1e3, 50e-6, 0.36, 6.0);
/// assert!((f - std::f64::consts::PI * 2.5e-9 * 1e3 / (0.64 * 6.0)).abs() < 1e-18);
/// ```
pub fn contact_normal_force_n(
    stress_pa: f64,
    diameter_m: f64,
    porosity: f64,
    coordination: f64,
) -> f64 {
    PI * diameter_m * diameter_m * stress_pa / ((1.0 - porosity) * coordination)
}

/// Factor F_H/F_H0 by which consolidation under F_N raises the adhesion of a contact.
///
/// # Formula
/// F_H/F_H0 = 1 + κ + κ F_N/F_H0 (Tomas); 1 for κ = 0.
///
/// # References
/// J. Tomas, KONA Powder Part. J. 18 (2000) 157; physics.md §4.
///
/// ```
/// # use cohesion_perc::consolidation::adhesion_factor;
/// assert_eq!(adhesion_factor(0.0, 1e-6, 1e-7), 1.0);
/// assert!((adhesion_factor(0.5, 1e-6, 1e-7) - (1.5 + 0.5 * 10.0)).abs() < 1e-12);
/// ```
pub fn adhesion_factor(kappa: f64, normal_force_n: f64, unloaded_adhesion_n: f64) -> f64 {
    if kappa == 0.0 {
        return 1.0;
    }
    1.0 + kappa + kappa * normal_force_n / unloaded_adhesion_n
}

/// The linear flow function of a scene with consolidating dry contacts.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FlowFunction {
    /// Contact consolidation coefficient κ.
    pub consolidation_coefficient: f64,
    /// Major principal stress the contacts were consolidated under (Pa; 0 when not given).
    pub major_principal_stress_pa: f64,
    /// Normal force per contact under that stress (N).
    pub contact_normal_force_n: f64,
    /// F_H/F_H0 of the dry contacts at that stress.
    pub adhesion_factor: f64,
    /// f_c at σ₁ → 0 (Pa): f_c,wet + (1 + κ) f_c,dry.
    pub fc0_pa: f64,
    /// Slope a₁ = df_c/dσ₁ of the flow function.
    pub slope: f64,
}

impl FlowFunction {
    /// f_c (Pa) at a major principal stress σ₁ (Pa): f_c0 + a₁σ₁.
    pub fn fc_at_pa(&self, major_principal_stress_pa: f64) -> f64 {
        self.fc0_pa + self.slope * major_principal_stress_pa
    }
}
