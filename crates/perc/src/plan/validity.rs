//! What makes a model's f_c not a result: ffc below 1.

use super::*;

/// The flowability class of a model's ffc: Jenike's class, or `invalid` where f_c > σ₁ (a
/// measured "not flowing" ffc < 1 is a caked sample; a model result there is out of its range).
pub fn model_flowability(ffc: Option<f64>) -> String {
    match ffc {
        Some(f) if f < 1.0 => "invalid: f_c exceeds sigma1".to_owned(),
        other => format!("{} ({})", jenike::flowability(other), jenike::SCHEME),
    }
}

/// Why an f_c above σ₁ is not a result.
pub fn fc_above_sigma1(fc_pa: f64, sigma1_pa: f64) -> String {
    format!(
        "f_c = {fc_pa:.4e} Pa exceeds sigma1 = {sigma1_pa:.4e} Pa (ffc {:.3} < 1): the Mohr circle of an unconfined yield strength lies inside that of a compressive consolidation on the same yield locus, so f_c <= sigma1 always; the model is outside its calibration here (calibrate n_l p with `cohesion fit perc`) or sigma1 is not the stress the powder was consolidated at",
        sigma1_pa / fc_pa
    )
}
