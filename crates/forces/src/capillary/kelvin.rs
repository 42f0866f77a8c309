//! The Kelvin equation: meniscus radius of a condensate at a given humidity, and the humidity at
//! which capillary condensation bridges the asperities of a rough surface.

use crate::angle::ContactAngle;
use crate::error::{Result, check};
use crate::vdw::roughness::ASPERITY_HEIGHT_PER_RMS;

/// Molar gas constant R_g (J/(mol·K)), exact in the 2019 SI.
pub const GAS_CONSTANT_J_MOL_K: f64 = 8.314_462_618;

/// A condensing liquid: surface tension and molar volume.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Condensate {
    /// Surface tension γ (N/m).
    pub surface_tension_n_m: f64,
    /// Molar volume V_m (m³/mol).
    pub molar_volume_m3_mol: f64,
}

impl Condensate {
    /// Water at 20 °C: γ = 72.8 mN/m, V_m = M/ρ = 18.015 g/mol / 998.2 kg/m³.
    /// γV_m/(R_g·293.15 K) = 0.539 nm.
    pub const WATER_20C: Self = Self {
        surface_tension_n_m: 0.0728,
        molar_volume_m3_mol: 0.018_015 / 998.2,
    };

    /// A validated condensate; both values > 0 and finite.
    pub fn new(surface_tension_n_m: f64, molar_volume_m3_mol: f64) -> Result<Self> {
        Ok(Self {
            surface_tension_n_m: check::positive("surface_tension_n_m", surface_tension_n_m)?,
            molar_volume_m3_mol: check::positive("molar_volume_m3_mol", molar_volume_m3_mol)?,
        })
    }

    /// The Kelvin length γV_m/(R_gT) (m).
    pub fn kelvin_length_m(self, temperature_k: f64) -> Result<f64> {
        let c = Self::new(self.surface_tension_n_m, self.molar_volume_m3_mol)?;
        let t = check::positive("temperature_k", temperature_k)?;
        Ok(c.surface_tension_n_m * c.molar_volume_m3_mol / (GAS_CONSTANT_J_MOL_K * t))
    }
}

/// Kelvin radius of the meniscus in equilibrium with vapour at relative humidity RH.
///
/// # Formula
/// r_K = γV_m/(R_gT·ln RH) — negative (concave meniscus) for RH < 1. Water at 20 °C:
/// |r_K| = 0.45, 0.78, 1.51, 5.1 nm at RH = 0.3, 0.5, 0.7, 0.9. RH in (0, 1).
///
/// # References
/// W. Thomson (Lord Kelvin), Phil. Mag. 42 (1871) 448; Israelachvili §17.7; seed §2.1.
///
/// ```
/// # use cohesion_forces::capillary::kelvin::*;
/// let r = kelvin_radius_m(Condensate::WATER_20C, 293.15, 0.5).unwrap();
/// assert!((r + 0.78e-9).abs() < 0.01e-9);
/// ```
pub fn kelvin_radius_m(
    condensate: Condensate,
    temperature_k: f64,
    relative_humidity: f64,
) -> Result<f64> {
    let length = condensate.kelvin_length_m(temperature_k)?;
    let rh = relative_humidity;
    if !(rh.is_finite() && rh > 0.0 && rh < 1.0) {
        return Err(crate::ForceError::OutOfRange {
            parameter: "relative_humidity",
            value: rh,
            valid: "in (0, 1)",
        });
    }
    Ok(length / rh.ln())
}

/// Relative humidity above which capillary condensation bridges surface asperities.
///
/// # Formula
/// Condensate fills the gap once 2|r_K|cosθ exceeds the asperity height 1.82·rms:
/// RH_c = exp(−2γV_m cosθ/(R_gT·1.82·rms)) (≈ 0.31 for water on a 0.5 nm rms surface at 20 °C).
/// For θ ≥ 90° no meniscus forms and RH_c = 1.
///
/// # References
/// Y. I. Rabinovich et al., J. Colloid Interface Sci. 232 (2000) 17; seed §2.1.
///
/// ```
/// # use cohesion_forces::capillary::kelvin::*;
/// # use cohesion_forces::ContactAngle;
/// let rh = critical_relative_humidity(Condensate::WATER_20C, 293.15,
///     ContactAngle::from_degrees(0.0).unwrap(), 0.5e-9).unwrap();
/// assert!((rh - 0.31).abs() < 0.01);
/// ```
pub fn critical_relative_humidity(
    condensate: Condensate,
    temperature_k: f64,
    contact_angle: ContactAngle,
    roughness_rms_m: f64,
) -> Result<f64> {
    let length = condensate.kelvin_length_m(temperature_k)?;
    let rms = check::positive("roughness_rms_m", roughness_rms_m)?;
    let cos = contact_angle.cos();
    if cos <= 0.0 {
        return Ok(1.0);
    }
    Ok((-2.0 * length * cos / (ASPERITY_HEIGHT_PER_RMS * rms)).exp())
}
