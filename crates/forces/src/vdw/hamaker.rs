//! Hamaker constants from bulk dielectric data (Lifshitz theory in the Tabor–Winterton
//! approximation) and the combining rules.

use crate::error::{ForceError, Result, check};

/// Boltzmann constant k (J/K), exact in the 2019 SI.
pub const BOLTZMANN_J_K: f64 = 1.380_649e-23;
/// Planck constant h (J·s), exact in the 2019 SI.
pub const PLANCK_J_S: f64 = 6.626_070_15e-34;
/// The usual main electronic absorption frequency ν_e of the UV term (1/s).
pub const DEFAULT_ABSORPTION_FREQUENCY_HZ: f64 = 3.0e15;

/// Static permittivity ε and optical refractive index n of a medium.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Dielectric {
    /// Static relative permittivity ε (≥ 1).
    pub permittivity: f64,
    /// Refractive index in the visible n (≥ 1).
    pub refractive_index: f64,
}

impl Dielectric {
    /// Vacuum (or air): ε = n = 1.
    pub const VACUUM: Self = Self {
        permittivity: 1.0,
        refractive_index: 1.0,
    };
    /// Water at room temperature (Israelachvili Table 13.2: ε 80, n 1.333, ν_e 3.0e15 Hz).
    pub const WATER: Self = Self {
        permittivity: 80.0,
        refractive_index: 1.333,
    };
    /// Fused quartz (Israelachvili Table 13.2: ε 3.8, n 1.448, ν_e 3.2e15 Hz).
    pub const FUSED_QUARTZ: Self = Self {
        permittivity: 3.8,
        refractive_index: 1.448,
    };
    /// Crystalline quartz (Israelachvili Table 13.2: ε 4.5, n 1.544, ν_e 3.2e15 Hz).
    pub const QUARTZ: Self = Self {
        permittivity: 4.5,
        refractive_index: 1.544,
    };

    /// A validated medium; both values must be finite and ≥ 1.
    pub fn new(permittivity: f64, refractive_index: f64) -> Result<Self> {
        check::closed(
            "permittivity",
            permittivity,
            1.0,
            f64::MAX,
            ">= 1 and finite",
        )?;
        check::closed(
            "refractive_index",
            refractive_index,
            1.0,
            f64::MAX,
            ">= 1 and finite",
        )?;
        Ok(Self {
            permittivity,
            refractive_index,
        })
    }
}

/// Non-retarded Hamaker constant A₁₃₂ of media 1 and 2 interacting across medium 3.
///
/// # Formula
/// A₁₃₂ ≈ (3/4)kT·[(ε₁−ε₃)/(ε₁+ε₃)]·[(ε₂−ε₃)/(ε₂+ε₃)]
///       + (3hν_e/(8√2))·(n₁²−n₃²)(n₂²−n₃²) / {√(n₁²+n₃²)√(n₂²+n₃²)[√(n₁²+n₃²)+√(n₂²+n₃²)]}
///
/// For 1 = 2 this is A₁₃₁ = (3/4)kT·Δ² + (3hν_e/(16√2))(n₁²−n₃²)²/(n₁²+n₃²)^{3/2}.
/// Valid for non-conducting media with one dominant UV absorption frequency ν_e common to all
/// three; the zero-frequency term is the unscreened one (no electrolyte). A negative value means
/// repulsion.
///
/// # References
/// J. N. Israelachvili, *Intermolecular and Surface Forces*, 3rd ed., Eq. 13.15–13.16;
/// D. Tabor, R. H. S. Winterton, Proc. R. Soc. A 312 (1969) 435; seed Eq. 3-5.
///
/// ```
/// # use cohesion_forces::vdw::hamaker::*;
/// let water = hamaker_tabor_winterton_j(
///     Dielectric::WATER, Dielectric::VACUUM, Dielectric::WATER, 293.0, 3.0e15).unwrap();
/// assert!((water - 3.7e-20).abs() < 0.05e-20);
/// ```
pub fn hamaker_tabor_winterton_j(
    medium_1: Dielectric,
    medium_3: Dielectric,
    medium_2: Dielectric,
    temperature_k: f64,
    absorption_frequency_hz: f64,
) -> Result<f64> {
    for m in [medium_1, medium_2, medium_3] {
        Dielectric::new(m.permittivity, m.refractive_index)?;
    }
    let t = check::positive("temperature_k", temperature_k)?;
    let nu = check::positive("absorption_frequency_hz", absorption_frequency_hz)?;
    let delta = |e: f64, e3: f64| (e - e3) / (e + e3);
    let e3 = medium_3.permittivity;
    let zero_frequency = 0.75
        * BOLTZMANN_J_K
        * t
        * delta(medium_1.permittivity, e3)
        * delta(medium_2.permittivity, e3);
    let n3sq = medium_3.refractive_index.powi(2);
    let n1sq = medium_1.refractive_index.powi(2);
    let n2sq = medium_2.refractive_index.powi(2);
    let s1 = (n1sq + n3sq).sqrt();
    let s2 = (n2sq + n3sq).sqrt();
    let dispersion =
        3.0 * PLANCK_J_S * nu / (8.0 * core::f64::consts::SQRT_2) * (n1sq - n3sq) * (n2sq - n3sq)
            / (s1 * s2 * (s1 + s2));
    check::finite_result("hamaker_tabor_winterton", zero_frequency + dispersion)
}

/// Geometric-mean combining rule A₁₂ ≈ √(A₁₁A₂₂) for two materials in vacuum.
///
/// # Formula
/// A₁₂ = √(A₁₁·A₂₂), both constants ≥ 0.
///
/// # References
/// Israelachvili, *Intermolecular and Surface Forces*, Eq. 13.17 (3rd ed.).
///
/// ```
/// # use cohesion_forces::vdw::hamaker::combine_hamaker_j;
/// assert!((combine_hamaker_j(4e-20, 9e-20).unwrap() - 6e-20).abs() < 1e-34);
/// ```
pub fn combine_hamaker_j(a11_j: f64, a22_j: f64) -> Result<f64> {
    let a = check::non_negative("a11_j", a11_j)?;
    let b = check::non_negative("a22_j", a22_j)?;
    Ok(a.sqrt() * b.sqrt())
}

/// Combining rule for materials 1 and 2 across a medium 3.
///
/// # Formula
/// A₁₃₂ ≈ (√A₁₁ − √A₃₃)(√A₂₂ − √A₃₃); negative (repulsive) when the medium lies between the
/// two solids in polarisability.
///
/// # References
/// Israelachvili, *Intermolecular and Surface Forces*, Eq. 13.18 (3rd ed.).
///
/// ```
/// # use cohesion_forces::vdw::hamaker::hamaker_across_medium_j;
/// let a = hamaker_across_medium_j(6.5e-20, 6.5e-20, 3.7e-20).unwrap();
/// assert!(a > 0.0 && a < 0.5e-20);
/// ```
pub fn hamaker_across_medium_j(a11_j: f64, a22_j: f64, a33_j: f64) -> Result<f64> {
    let a = check::non_negative("a11_j", a11_j)?.sqrt();
    let b = check::non_negative("a22_j", a22_j)?.sqrt();
    let m = check::non_negative("a33_j", a33_j)?.sqrt();
    Ok((a - m) * (b - m))
}

/// Validates a Hamaker constant (any sign, finite).
pub(crate) fn check_hamaker(hamaker_j: f64) -> Result<f64> {
    if hamaker_j.is_finite() {
        Ok(hamaker_j)
    } else {
        Err(ForceError::OutOfRange {
            parameter: "hamaker_j",
            value: hamaker_j,
            valid: "finite",
        })
    }
}
