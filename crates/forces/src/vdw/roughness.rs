//! Nanoscale roughness: the Rabinovich et al. (2000) adhesion model and the roughness factor K.

use super::VdwInteraction;
use super::hamaker::check_hamaker;
use crate::error::{Result, check};

/// Asperity-height factor of the model: the mean plane sits 1.82·rms below the asperity tops.
pub const ASPERITY_HEIGHT_PER_RMS: f64 = 1.82;
/// Asperity radius coefficient: r_asp = λ²/(58·rms).
pub const ASPERITY_RADIUS_COEFFICIENT: f64 = 58.0;

/// Roughness of a surface with one dominant asperity scale.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Roughness {
    rms_m: f64,
    peak_spacing_m: f64,
}

impl Roughness {
    /// rms roughness and peak-to-peak asperity spacing λ, both > 0.
    pub fn new(rms_m: f64, peak_spacing_m: f64) -> Result<Self> {
        Ok(Self {
            rms_m: check::positive("roughness_rms_m", rms_m)?,
            peak_spacing_m: check::positive("asperity_spacing_m", peak_spacing_m)?,
        })
    }

    /// rms roughness (m).
    pub fn rms_m(self) -> f64 {
        self.rms_m
    }

    /// Peak-to-peak asperity spacing λ (m).
    pub fn peak_spacing_m(self) -> f64 {
        self.peak_spacing_m
    }

    /// Height of the asperity tops above the mean plane, 1.82·rms (m).
    pub fn asperity_height_m(self) -> f64 {
        ASPERITY_HEIGHT_PER_RMS * self.rms_m
    }

    /// The sphere–asperity reduced radius R/(1 + 58R·rms/λ²) (m).
    pub fn asperity_contact_radius_m(self, radius_m: f64) -> f64 {
        let s = ASPERITY_RADIUS_COEFFICIENT * radius_m * self.rms_m
            / (self.peak_spacing_m * self.peak_spacing_m);
        radius_m / (1.0 + s)
    }
}

/// The roughness factor K = F_smooth/F_rough of a sphere on a rough flat at closest approach H₀.
///
/// # Formula
/// K = 1/[1/(1 + 58R·rms/λ²) + 1/(1 + 1.82·rms/H₀)²]. When the asperity term is negligible
/// (λ² ≪ 58R·rms), K → (1 + 1.82·rms/H₀)² = 16.27 for rms 0.5 nm, H₀ 0.3 nm (the seed's
/// "K ≈ 17"). As rms → 0 the bracket tends to 2, not 1: both terms then describe the same
/// smooth plane, so the model is meant for rms ≳ H₀.
///
/// # References
/// Y. I. Rabinovich, J. J. Adler, A. Ata, R. K. Singh, B. M. Moudgil, J. Colloid Interface Sci.
/// 232 (2000) 10–16 and 17–24; seed §3.
///
/// ```
/// # use cohesion_forces::vdw::roughness::{roughness_factor, Roughness};
/// let k = roughness_factor(25e-6, Roughness::new(0.5e-9, 1e-9).unwrap(), 0.3e-9).unwrap();
/// assert!((k - 16.27).abs() < 0.01);
/// ```
pub fn roughness_factor(
    radius_m: f64,
    roughness: Roughness,
    closest_approach_m: f64,
) -> Result<f64> {
    let r = check::positive("r1_m", radius_m)?;
    let h0 = check::positive("closest_approach_m", closest_approach_m)?;
    let roughness = Roughness::new(roughness.rms_m, roughness.peak_spacing_m)?;
    let contact = roughness.asperity_contact_radius_m(r) / r;
    let plane = 1.0 / (1.0 + roughness.asperity_height_m() / h0).powi(2);
    check::finite_result("rabinovich roughness", 1.0 / (contact + plane))
}

/// Sphere on a rough flat: van der Waals force and energy at separation H from the asperity tops.
///
/// # Formula
/// F(H) = (A/6)[R_a/H² + R/(H + 1.82·rms)²],  W(H) = −(A/6)[R_a/H + R/(H + 1.82·rms)],
/// R_a = R/(1 + 58R·rms/λ²): the sphere touches one asperity of radius λ²/(58·rms) (first term)
/// and sees the mean plane 1.82·rms further away (second term). At H = H₀ the force is the
/// published pull-off force F_ad = (AR/(6H₀²))·[1/(1 + 58R·rms/λ²) + 1/(1 + 1.82·rms/H₀)²]
/// = AR/(6H₀²K). Valid for H ≪ R, asperity radius ≪ R, rms ≳ H₀.
///
/// # References
/// Y. I. Rabinovich et al., J. Colloid Interface Sci. 232 (2000) 10–16; seed §3.
///
/// ```
/// # use cohesion_forces::vdw::roughness::{rabinovich_rough_sphere_plane, roughness_factor, Roughness};
/// let rough = Roughness::new(0.5e-9, 100e-9).unwrap();
/// let w = rabinovich_rough_sphere_plane(6.5e-20, 25e-6, rough, 0.3e-9).unwrap();
/// let k = roughness_factor(25e-6, rough, 0.3e-9).unwrap();
/// let smooth = 6.5e-20 * 25e-6 / (6.0 * 0.09e-18);
/// assert!((w.force_n * k / smooth - 1.0).abs() < 1e-12);
/// ```
pub fn rabinovich_rough_sphere_plane(
    hamaker_j: f64,
    radius_m: f64,
    roughness: Roughness,
    separation_m: f64,
) -> Result<VdwInteraction> {
    let a = check_hamaker(hamaker_j)?;
    let r = check::positive("r1_m", radius_m)?;
    let h = check::positive("separation_m", separation_m)?;
    let roughness = Roughness::new(roughness.rms_m, roughness.peak_spacing_m)?;
    let ra = roughness.asperity_contact_radius_m(r);
    let hp = h + roughness.asperity_height_m();
    let force = a / 6.0 * ((ra / h) / h + (r / hp) / hp);
    let energy = -a / 6.0 * (ra / h + r / hp);
    VdwInteraction::checked("rabinovich rough sphere-plane", force, energy)
}
