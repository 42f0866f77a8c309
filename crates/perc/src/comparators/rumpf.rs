//! Rumpf's tensile strength of an agglomerate from its mean bond force.

/// Tensile strength of a random packing of monosize spheres.
///
/// # Formula
/// σ_t = ((1 − ε)/π)·k·F/d², ε the porosity, k the coordination number, F the mean bond force,
/// d the particle diameter; with kε ≈ π this is ((1 − ε)/ε)·F/d². With the contact force of a
/// bridge (2πγR cosθ) it has no dependence on the binder content — the C axis is what separates
/// this force route from PERC's energy route (C^{1/2}).
///
/// # References
/// H. Rumpf, Chem. Ing. Tech. 30 (1958) 144; physics.md §4.
///
/// ```
/// # use cohesion_perc::comparators::rumpf::rumpf_tensile_strength_pa;
/// let s = rumpf_tensile_strength_pa(0.36, 6.0, 1e-6, 50e-6);
/// assert!((s - 0.64 / std::f64::consts::PI * 6.0 * 1e-6 / 2.5e-9).abs() < 1e-9);
/// ```
pub fn rumpf_tensile_strength_pa(
    porosity: f64,
    coordination: f64,
    bond_force_n: f64,
    diameter_m: f64,
) -> f64 {
    (1.0 - porosity) / core::f64::consts::PI * coordination * bond_force_n
        / (diameter_m * diameter_m)
}
