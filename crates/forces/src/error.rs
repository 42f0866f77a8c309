//! The one error type of the crate.
//!
//! Every failure names the parameter (or the model) that caused it and, for out-of-range values,
//! the range that would have been accepted, so a command-line front end can print it as is.

/// Errors of the force laws and their parameter types.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ForceError {
    /// A parameter is not finite or lies outside the domain of the law.
    #[error("{parameter} = {} is out of range: must be {valid}", crate::error::brief(*.value))]
    OutOfRange {
        /// Name of the parameter, with its unit (`radius_m`, `contact_angle_deg`, ...).
        parameter: &'static str,
        /// The rejected value.
        value: f64,
        /// The valid range, in words (`> 0 and finite`, `in [0, 180]`, ...).
        valid: &'static str,
    },
    /// The inputs are individually valid but the model cannot represent the configuration.
    #[error("{model}: {reason}")]
    OutsideDomain {
        /// The model that refused.
        model: &'static str,
        /// Why, in one line.
        reason: String,
    },
    /// A parameter the configuration needs was not given.
    #[error("{parameter} is required {needed_by}")]
    Missing {
        /// Name of the missing parameter (`r2_m`).
        parameter: &'static str,
        /// What needs it, as a phrase (`for geometry sphere-sphere`, `with roughness_rms_m`).
        needed_by: String,
    },
    /// A name that is none of the accepted ones.
    #[error("{parameter} = '{value}' is not valid: must be {valid}")]
    UnknownName {
        /// Name of the parameter (`geometry`).
        parameter: &'static str,
        /// The rejected name.
        value: String,
        /// The accepted names, in words.
        valid: &'static str,
    },
    /// A parameter given where it does not apply.
    #[error("{parameter}: {reason}")]
    Inapplicable {
        /// Name of the parameter.
        parameter: &'static str,
        /// Why it does not apply, in one line.
        reason: String,
    },
    /// A bracketed root search was given an interval without a sign change.
    #[error("no root of {what} in [{}, {}]", crate::error::brief(*.lower), crate::error::brief(*.upper))]
    NoRoot {
        /// What was being solved for.
        what: &'static str,
        /// Lower end of the bracket.
        lower: f64,
        /// Upper end of the bracket.
        upper: f64,
    },
    /// An iterative method did not reach its tolerance.
    #[error("{what} did not converge (estimated error {estimated_error:e})")]
    NotConverged {
        /// What was being computed.
        what: &'static str,
        /// Error estimate when the iteration stopped.
        estimated_error: f64,
    },
}

/// Result type of this crate.
pub type Result<T> = core::result::Result<T, ForceError>;

/// A number as messages write it: the shortest exact decimal between 1e-3 and 1e6 while it is
/// brief (`50`, `0.072`), else scientific (`2.5e-5`, `1e300`, never 309 digits); `-0` as `0`.
///
/// ```
/// # use cohesion_forces::error::brief;
/// assert_eq!(brief(1e308), "1e308");
/// assert_eq!(brief(-1e-5), "-1e-5");
/// assert_eq!(brief(0.072), "0.072");
/// assert_eq!(brief(2000.0), "2000");
/// assert_eq!(brief(-0.0), "0");
/// ```
pub fn brief(v: f64) -> String {
    let v = v + 0.0;
    let plain = format!("{v}");
    let a = v.abs();
    if v == 0.0 || ((1e-3..1e6).contains(&a) && plain.len() <= 12) {
        plain
    } else {
        format!("{v:e}")
    }
}

/// Validation helpers shared by the constructors of the crate.
pub(crate) mod check {
    use super::{ForceError, Result};

    /// `value` finite and strictly positive, and not subnormal: below 2.2e-308 a length or a
    /// volume has lost its digits (and its powers underflow to 0, a silent zero force).
    pub fn positive(parameter: &'static str, value: f64) -> Result<f64> {
        if value.is_finite() && value >= f64::MIN_POSITIVE {
            Ok(value)
        } else {
            Err(ForceError::OutOfRange {
                parameter,
                value,
                valid: "> 0 and finite (not subnormal)",
            })
        }
    }

    /// `value` finite and non-negative (`-0.0` is accepted and returned as `+0.0`).
    pub fn non_negative(parameter: &'static str, value: f64) -> Result<f64> {
        if value.is_finite() && value >= 0.0 {
            Ok(value + 0.0)
        } else {
            Err(ForceError::OutOfRange {
                parameter,
                value,
                valid: ">= 0 and finite",
            })
        }
    }

    /// `value` finite (any sign).
    pub fn finite(parameter: &'static str, value: f64) -> Result<f64> {
        if value.is_finite() {
            Ok(value)
        } else {
            Err(ForceError::OutOfRange {
                parameter,
                value,
                valid: "finite",
            })
        }
    }

    /// `value` in the closed interval `[lo, hi]`.
    pub fn closed(
        parameter: &'static str,
        value: f64,
        lo: f64,
        hi: f64,
        valid: &'static str,
    ) -> Result<f64> {
        if value.is_finite() && value >= lo && value <= hi {
            Ok(value + 0.0)
        } else {
            Err(ForceError::OutOfRange {
                parameter,
                value,
                valid,
            })
        }
    }

    /// A computed result that must be finite; a non-finite value means the inputs overflowed.
    pub fn finite_result(model: &'static str, value: f64) -> Result<f64> {
        if value.is_finite() {
            Ok(value)
        } else {
            Err(ForceError::OutsideDomain {
                model,
                reason: format!(
                    "the result is not representable in f64 ({value}); rescale the inputs"
                ),
            })
        }
    }
}
