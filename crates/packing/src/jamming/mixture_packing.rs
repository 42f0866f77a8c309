//! A jammed packing of a mixture given by mass fractions, sized for its statistics: the recipe
//! of the mixture accuracy grid (`cohesion mixture --accuracy`), also used when a scene's
//! packing tolerance asks for a simulated packing.

use super::{JammingOptions, JammingReport, generate_jammed_packing};
use crate::PackingError;
use crate::io::Packing;
use crate::psd::SizeDistribution;

/// Spheres of the coarsest class a packing aims at (fewer where `n_max` caps the count).
pub const COARSE_SPHERES: f64 = 150.0;
/// The fewest spheres of any mixture packing.
pub const MIN_SPHERES: usize = 3000;
/// The most spheres of a mixture packing unless the caller says otherwise.
pub const DEFAULT_MAX_SPHERES: usize = 20_000;

/// Spheres for a mixture of these number fractions (finest first): enough for
/// [`COARSE_SPHERES`] of the coarsest class, within [`MIN_SPHERES`] and `n_max`.
///
/// ```
/// # use cohesion_packing::jamming::mixture_packing::spheres_for;
/// assert_eq!(spheres_for(&[0.9, 0.1], 20_000), 3000);
/// assert_eq!(spheres_for(&[0.99, 0.01], 20_000), 15_000);
/// assert_eq!(spheres_for(&[0.999, 0.001], 20_000), 20_000);
/// ```
pub fn spheres_for(numbers: &[f64], n_max: usize) -> usize {
    let coarse = numbers.last().copied().unwrap_or(1.0);
    ((COARSE_SPHERES / coarse).ceil() as usize).clamp(MIN_SPHERES, n_max.max(MIN_SPHERES))
}

/// Packs a mixture of (diameter m, mass fraction) classes with seed `seed`: frictionless
/// spheres jammed at the generator's default pressure (p = 1e-4), [`spheres_for`] of them.
///
/// # Errors
/// The classes' own checks ([`SizeDistribution::from_mass_fractions`]), the generator's, and
/// [`PackingError::Invalid`] when the packing does not converge.
pub fn pack_mixture(
    classes: &[(f64, f64)],
    seed: u64,
    n_max: usize,
) -> Result<(Packing, JammingReport), PackingError> {
    let psd = SizeDistribution::from_mass_fractions(classes)?;
    let numbers = psd.number_fractions().to_vec();
    let spheres = spheres_for(&numbers, n_max);
    let by_number: Vec<(f64, f64)> = psd.diameters_m().iter().copied().zip(numbers).collect();
    let options = JammingOptions::new(spheres, seed, by_number);
    let (packing, report) = generate_jammed_packing(&options, &mut |_| {})?;
    if !report.converged {
        return Err(PackingError::Invalid {
            parameter: "packing",
            reason: format!("the jammed packing of {classes:?} did not converge"),
        });
    }
    Ok((packing, report))
}
