//! Jenike's flowability ffc and its classes.

/// The scheme name printed with every class.
pub const SCHEME: &str = "Jenike (1964)";

/// ffc = σ₁/f_c; `None` when f_c = 0 (no cohesion: free flowing at any load).
///
/// # Formula
/// ffc = σ₁/f_c.
///
/// # References
/// A. W. Jenike, Univ. Utah Eng. Exp. Stn. Bull. 123 (1964); physics.md §4.
///
/// ```
/// # use cohesion_perc::comparators::jenike::flow_factor;
/// assert_eq!(flow_factor(2000.0, 500.0), Some(4.0));
/// assert_eq!(flow_factor(2000.0, 0.0), None);
/// ```
pub fn flow_factor(major_principal_stress_pa: f64, fc_pa: f64) -> Option<f64> {
    (fc_pa > 0.0).then(|| major_principal_stress_pa / fc_pa)
}

/// Jenike's flowability class of an ffc value (`None` = no cohesion).
///
/// # Formula
/// ffc < 1 not flowing, 1–2 very cohesive, 2–4 cohesive, 4–10 easy flowing, > 10 free flowing.
///
/// # References
/// A. W. Jenike (1964); D. Schulze, *Powders and Bulk Solids* (2008), §3.
///
/// ```
/// # use cohesion_perc::comparators::jenike::flowability;
/// assert_eq!(flowability(Some(3.0)), "cohesive");
/// assert_eq!(flowability(None), "free flowing");
/// ```
pub fn flowability(ffc: Option<f64>) -> &'static str {
    match ffc {
        None => "free flowing",
        Some(f) if f < 1.0 => "not flowing",
        Some(f) if f < 2.0 => "very cohesive",
        Some(f) if f < 4.0 => "cohesive",
        Some(f) if f < 10.0 => "easy flowing",
        Some(_) => "free flowing",
    }
}
