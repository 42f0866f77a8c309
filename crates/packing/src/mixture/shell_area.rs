//! Contact-shell random mixing: contacts in proportion to the area of the shell on which a
//! partner's centre must lie to touch.

/// Pair weight of contact-shell random mixing.
///
/// # Formula
/// w_ij = (d_i + d_j)². A sphere j touches sphere i when its centre lies on the contact shell of
/// radius (d_i + d_j)/2 around i's centre; with partners' centres placed at random, the
/// expected number of class-j partners is proportional to n_j and to that shell's area. With
/// [`random_mixing`](super::random_mixing):
/// Z_ij = Z̄ n_j (d_i + d_j)² / (2(M₂ + M₁²)) (M_k = Σ n_l d_lᵏ), so that Σ n_i Z_i = Z̄ and
/// Z_i = Z̄ (d_i² + 2 d_i M₁ + M₂)/(2(M₂ + M₁²)). Compared with surface-area mixing a fine
/// sphere has relatively more fine partners (the shell around a fine sphere is small but not
/// as small as its surface) and a coarse sphere relatively fewer coarse ones.
/// Validity: random (unsegregated) mixtures; it ignores how many large partners fit around a
/// small sphere (solid-angle screening) and the fines that rattle in the voids of a coarse
/// skeleton, so it overestimates fine–fine contacts where fines are few (10 wt% of 45 µm in
/// 130 µm: 0.20 against 0.12 simulated; docs/mixture_vs_simulation.md).
///
/// # References
/// The contact-shell geometry of N. Ouchiyama, T. Tanaka, Ind. Eng. Chem. Fundam. 19 (1980) 338,
/// in its random-mixing form only (their corrections for porosity and for the screening of the
/// shell are not implemented); the normalisation is derived here.
///
/// ```
/// # use cohesion_packing::mixture::shell_area::shell_area_weight;
/// assert_eq!(shell_area_weight(1.0, 3.0), 16.0);
/// ```
pub fn shell_area_weight(diameter_i_m: f64, diameter_j_m: f64) -> f64 {
    let s = diameter_i_m + diameter_j_m;
    s * s
}
