//! Statistics the fits share (calibration of n_l, shear-cell yield loci, AFM curves): the
//! Student-t quantile of their confidence intervals, from statrs, and weighted linear least
//! squares with covariance ([`lstsq`], faer's column-pivoted QR).

mod lstsq;

pub use lstsq::{LeastSquares, Rank, lstsq};

use crate::error::{PercError, Result};
use statrs::distribution::{ContinuousCDF, Normal, StudentsT};

/// Above this many degrees of freedom statrs' Student-t quantile loses digits (measured against
/// mpmath at p = 0.975: 1e-15 relative up to ν = 1e4, 3.5e-6 at 1e5, 6.8e-5 at 1e6), so the
/// Cornish–Fisher expansion about the normal quantile takes over; its first neglected term is
/// O(ν⁻³), below 1e-12 from here on.
const EXPANSION_FROM: f64 = 1e4;

/// The `probability` quantile of Student's t with `degrees_of_freedom` (> 0).
///
/// # Formula
/// t with P(T ≤ t) = probability for T ~ t(ν): the inverse of the regularised incomplete beta
/// I_{ν/(ν+t²)}(ν/2, 1/2) (statrs).
///
/// # Errors
/// A probability outside (0, 1) or degrees of freedom not finite and positive.
///
/// # References
/// M. Abramowitz, I. A. Stegun, *Handbook of Mathematical Functions* (1964), 26.7; statrs.
///
/// ```
/// # use cohesion_perc::stats::student_t_quantile;
/// assert!((student_t_quantile(0.975, 10.0).unwrap() - 2.228_138_852).abs() < 1e-8);
/// assert!(student_t_quantile(0.975, 0.0).is_err());
/// ```
pub fn student_t_quantile(probability: f64, degrees_of_freedom: f64) -> Result<f64> {
    if !(probability > 0.0 && probability < 1.0) {
        return Err(crate::error::out_of_range(
            "probability",
            probability,
            "in (0, 1)",
        ));
    }
    let bad = |e: String| PercError::Unsupported {
        model: "student-t",
        reason: format!("degrees of freedom {degrees_of_freedom}: {e}"),
    };
    let nu = degrees_of_freedom;
    let t = if nu > EXPANSION_FROM && nu.is_finite() {
        // t = z + (z³ + z)/(4ν) + (5z⁵ + 16z³ + 3z)/(96ν²) (Abramowitz & Stegun 26.7.5).
        let z = Normal::new(0.0, 1.0)
            .map_err(|e| bad(e.to_string()))?
            .inverse_cdf(probability);
        let (z3, z5) = (z * z * z, z * z * z * z * z);
        z + (z3 + z) / (4.0 * nu) + (5.0 * z5 + 16.0 * z3 + 3.0 * z) / (96.0 * nu * nu)
    } else {
        StudentsT::new(0.0, 1.0, nu)
            .map_err(|e| bad(e.to_string()))?
            .inverse_cdf(probability)
    };
    if t.is_finite() {
        Ok(t)
    } else {
        Err(PercError::Unsupported {
            model: "student-t",
            reason: format!("no finite quantile at p = {probability}, ν = {degrees_of_freedom}"),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two-sided 95 % points of Student's t: mpmath at 30 digits (the root of the regularised
    /// incomplete beta, `mp.betainc`), on both sides of the switch to the expansion.
    #[test]
    fn t_quantiles_match_mpmath() {
        for (nu, q) in [
            (1.0, 12.706_204_736_174_7),
            (2.0, 4.302_652_729_749_46),
            (3.0, 3.182_446_305_283_71),
            (5.0, 2.570_581_835_636_32),
            (10.0, 2.228_138_851_986_27),
            (30.0, 2.042_272_456_301_24),
            (100.0, 1.983_971_518_523_55),
            (1000.0, 1.962_339_080_826_41),
            (1e4, 1.960_201_239_890_63),
            (1e5, 1.959_987_707_534_61),
            (1e6, 1.959_966_356_814_11),
        ] {
            let t = student_t_quantile(0.975, nu).unwrap();
            assert!((t / q - 1.0).abs() < 1e-12, "nu {nu}: {t} vs {q}");
        }
    }
}
