//! Number random mixing: every sphere has the mean coordination, partners drawn by number.

/// Pair weight of number random mixing.
///
/// # Formula
/// w_ij = 1. With [`random_mixing`](super::random_mixing): Z_i = Z̄ and Z_ij = Z̄ n_j.
/// Validity: a baseline that ignores size altogether; it errs furthest from simulated packings
/// (docs/mixture_vs_simulation.md).
///
/// # References
/// The size-blind limit of random mixing (physics.md §3.2 for the contact fractions).
///
/// ```
/// # use cohesion_packing::mixture::number::number_weight;
/// assert_eq!(number_weight(1e-6, 1e-3), 1.0);
/// ```
pub fn number_weight(_diameter_i_m: f64, _diameter_j_m: f64) -> f64 {
    1.0
}
