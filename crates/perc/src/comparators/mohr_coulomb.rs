//! Mohr–Coulomb identities between cohesion, tensile strength and unconfined yield strength.

/// Unconfined yield strength from cohesion c and friction angle φ.
///
/// # Formula
/// f_c = 2c cosφ/(1 − sinφ).
///
/// # References
/// J. Schwedes, Granular Matter 5 (2003) 1; physics.md §4.
///
/// ```
/// # use cohesion_perc::comparators::mohr_coulomb::fc_from_cohesion_pa;
/// assert!((fc_from_cohesion_pa(1.0, 0.0) - 2.0).abs() < 1e-15);
/// ```
pub fn fc_from_cohesion_pa(cohesion_pa: f64, friction_angle_rad: f64) -> f64 {
    2.0 * cohesion_pa * friction_angle_rad.cos() / (1.0 - friction_angle_rad.sin())
}

/// Tensile strength from cohesion c and friction angle φ.
///
/// # Formula
/// σ_t = 2c cosφ/(1 + sinφ).
///
/// # References
/// Physics.md §4.
///
/// ```
/// # use cohesion_perc::comparators::mohr_coulomb::tensile_from_cohesion_pa;
/// assert!((tensile_from_cohesion_pa(1.0, 0.0) - 2.0).abs() < 1e-15);
/// ```
pub fn tensile_from_cohesion_pa(cohesion_pa: f64, friction_angle_rad: f64) -> f64 {
    2.0 * cohesion_pa * friction_angle_rad.cos() / (1.0 + friction_angle_rad.sin())
}

/// Unconfined yield strength from tensile strength and friction angle.
///
/// # Formula
/// f_c/σ_t = (1 + sinφ)/(1 − sinφ).
///
/// # References
/// Physics.md §4.
///
/// ```
/// # use cohesion_perc::comparators::mohr_coulomb::fc_from_tensile_pa;
/// assert!((fc_from_tensile_pa(1.0, 30f64.to_radians()) - 3.0).abs() < 1e-12);
/// ```
pub fn fc_from_tensile_pa(tensile_pa: f64, friction_angle_rad: f64) -> f64 {
    let s = friction_angle_rad.sin();
    tensile_pa * (1.0 + s) / (1.0 - s)
}
