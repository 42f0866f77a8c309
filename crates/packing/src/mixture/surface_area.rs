//! Surface-area random mixing: contacts in proportion to the surface of both partners.

/// Pair weight of surface-area random mixing.
///
/// # Formula
/// w_ij = d_i² d_j². With [`random_mixing`](super::random_mixing) this gives
/// Z_ij = Z̄ n_j d_i² d_j²/M₂² (M₂ = Σ n_k d_k²): a class's coordination grows as its surface,
/// Z_i = Z̄ d_i²/M₂, and its partners are drawn by surface fraction s_j = n_j d_j²/M₂.
/// Validity: random (unsegregated) mixtures of spheres of one material; it makes every sphere's
/// surface equally available to every partner, so it puts too few contacts between fines and too
/// many between coarse spheres (measured in docs/mixture_vs_simulation.md).
///
/// # References
/// Physics.md §3.2 (the seed's partition of contacts by surface area).
///
/// ```
/// # use cohesion_packing::mixture::surface_area::surface_area_weight;
/// assert_eq!(surface_area_weight(1.0, 2.0), 4.0);
/// ```
pub fn surface_area_weight(diameter_i_m: f64, diameter_j_m: f64) -> f64 {
    diameter_i_m * diameter_i_m * diameter_j_m * diameter_j_m
}
