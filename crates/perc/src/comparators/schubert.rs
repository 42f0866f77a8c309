//! Schubert's tensile strength of a moist agglomerate.

/// Liquid saturation of the pore space.
///
/// # Formula
/// S = w(1 − ε)ρ_s/(ερ_l), w the liquid-to-solid mass ratio. Pendular below S ≈ 0.25–0.3,
/// funicular above, capillary state as S → 1.
///
/// # References
/// H. Schubert, Powder Technol. 11 (1975) 107; physics.md §4.
///
/// ```
/// # use cohesion_perc::comparators::schubert::saturation;
/// assert!((saturation(0.01, 0.36, 2500.0, 950.0) - 0.01 * 0.64 * 2500.0 / (0.36 * 950.0)).abs() < 1e-15);
/// ```
pub fn saturation(
    liquid_mass_ratio: f64,
    porosity: f64,
    solid_density_kg_m3: f64,
    liquid_density_kg_m3: f64,
) -> f64 {
    liquid_mass_ratio * (1.0 - porosity) * solid_density_kg_m3 / (porosity * liquid_density_kg_m3)
}

/// Schubert's coefficient a′ of the capillary-state strength (6–8; we use the middle value).
pub const SCHUBERT_COEFFICIENT: f64 = 7.0;

/// Tensile strength of a moist agglomerate in the capillary-pressure approximation.
///
/// # Formula
/// σ_t = S·a′·((1 − ε)/ε)·γ/d, a′ ≈ 6–8 ([`SCHUBERT_COEFFICIENT`]). Strictly for the capillary
/// state (S → 1); at pendular saturations it is an order-of-magnitude comparator.
///
/// # References
/// H. Schubert, Powder Technol. 11 (1975) 107; physics.md §4.
///
/// ```
/// # use cohesion_perc::comparators::schubert::*;
/// let s = schubert_tensile_strength_pa(1.0, 0.4, 0.072, 100e-6);
/// assert!((s - 7.0 * 1.5 * 0.072 / 100e-6).abs() < 1e-9);
/// ```
pub fn schubert_tensile_strength_pa(
    saturation: f64,
    porosity: f64,
    surface_tension_n_m: f64,
    diameter_m: f64,
) -> f64 {
    saturation * SCHUBERT_COEFFICIENT * (1.0 - porosity) / porosity * surface_tension_n_m
        / diameter_m
}
