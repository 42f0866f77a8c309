//! Mean coordination number Z of random monosize sphere packings against packing fraction φ.
//!
//! Each correlation is its own function with its formula, reference and validity range. They
//! disagree by ±30 % at φ = 0.64 — which is why the strength models report which one they used.

use crate::PackingError;

fn check_fraction(
    packing_fraction: f64,
    lo: f64,
    hi: f64,
    valid: &'static str,
) -> Result<f64, PackingError> {
    if packing_fraction.is_finite() && packing_fraction > lo && packing_fraction <= hi {
        Ok(packing_fraction)
    } else {
        Err(PackingError::OutOfRange {
            parameter: "packing_fraction",
            value: packing_fraction,
            valid,
        })
    }
}

/// Densest packing of equal spheres, π/(3√2).
const CLOSE_PACKING_FRACTION: f64 = 0.740_48;

/// A packing fraction in (0, π/(3√2)].
fn check_below_close_packing(packing_fraction: f64) -> Result<f64, PackingError> {
    check_fraction(
        packing_fraction,
        0.0,
        CLOSE_PACKING_FRACTION,
        "in (0, 0.7405] (below close packing)",
    )
}

/// Rumpf's estimate: coordination times porosity ≈ π.
///
/// # Formula
/// Z = π/(1 − φ) = π/ε. Z = 8.7 at φ = 0.64, 6.3 at φ = 0.5. Valid for random packings of
/// monosize spheres, 0.35 ≲ φ ≲ 0.7; defined for any φ < 1, so a polydisperse mixture whose
/// packing fraction exceeds monosize close packing (a bimodal one packs to 0.77 and more) gets
/// the extrapolated Z = π/ε of its own porosity (the planner and `mixture` say so).
///
/// # Errors
/// φ outside (0, 1).
///
/// # References
/// H. Rumpf, Chem. Ing. Tech. 30 (1958) 144; physics.md §4.
///
/// ```
/// # use cohesion_packing::coordination::monosize::rumpf_coordination;
/// assert!((rumpf_coordination(0.5).unwrap() - std::f64::consts::TAU).abs() < 1e-12);
/// ```
pub fn rumpf_coordination(packing_fraction: f64) -> Result<f64, PackingError> {
    let phi = check_fraction(packing_fraction, 0.0, 1.0 - 1e-9, "in (0, 1)")?;
    Ok(core::f64::consts::PI / (1.0 - phi))
}

/// Nakagaki & Sunada's correlation of measured coordination numbers.
///
/// # Formula
/// Z = 1.61·ε^{−1.48}, ε = 1 − φ. Z = 7.3 at φ = 0.64. Fitted to random packings with
/// 0.26 ≲ ε ≲ 0.8.
///
/// # References
/// M. Nakagaki, H. Sunada, Yakugaku Zasshi 88 (1968) 651.
///
/// ```
/// # use cohesion_packing::coordination::monosize::nakagaki_sunada_coordination;
/// let z = nakagaki_sunada_coordination(0.64).unwrap();
/// assert!((z - 1.61 * 0.36f64.powf(-1.48)).abs() < 1e-12);
/// ```
pub fn nakagaki_sunada_coordination(packing_fraction: f64) -> Result<f64, PackingError> {
    let phi = check_below_close_packing(packing_fraction)?;
    Ok(1.61 * (1.0 - phi).powf(-1.48))
}

/// Isostatic coordination of a jammed frictionless sphere packing: Z = 2d = 6 at φ ≈ 0.64.
///
/// # Formula
/// Z = 6 (counting rattlers out), independent of φ; frictional packings jam with 4 ≤ Z < 6.
///
/// # References
/// C. S. O'Hern, L. E. Silbert, A. J. Liu, S. R. Nagel, Phys. Rev. E 68 (2003) 011306.
///
/// ```
/// # use cohesion_packing::coordination::monosize::isostatic_coordination;
/// assert_eq!(isostatic_coordination(), 6.0);
/// ```
pub fn isostatic_coordination() -> f64 {
    6.0
}

/// The monosize correlations selectable by name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MonosizeCoordination {
    /// [`rumpf_coordination`].
    Rumpf,
    /// [`nakagaki_sunada_coordination`].
    NakagakiSunada,
    /// [`isostatic_coordination`].
    Isostatic,
}

impl MonosizeCoordination {
    /// The correlation's name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Rumpf => "rumpf (Z = pi/(1 - phi))",
            Self::NakagakiSunada => "nakagaki-sunada (Z = 1.61 (1 - phi)^-1.48)",
            Self::Isostatic => "isostatic (Z = 6)",
        }
    }

    /// Z at packing fraction φ.
    pub fn coordination(self, packing_fraction: f64) -> Result<f64, PackingError> {
        match self {
            Self::Rumpf => rumpf_coordination(packing_fraction),
            Self::NakagakiSunada => nakagaki_sunada_coordination(packing_fraction),
            Self::Isostatic => Ok(isostatic_coordination()),
        }
    }
}
