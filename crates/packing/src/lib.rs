//! # cohesion-packing: many particles
//!
//! Size distributions, coordination numbers and contact fractions of polydisperse sphere
//! packings. This crate depends on no sibling crate.
//!
//! Status: monosize coordination correlations ([`coordination::monosize`]) exist; size
//! distributions, mixture models, the packing generator and contact analysis are the subject of
//! the packing issue and are not implemented yet.

pub mod coordination;

/// Errors of the packing crate.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PackingError {
    /// A parameter is not finite or lies outside its valid range.
    #[error("{parameter} = {value} is out of range: must be {valid}")]
    OutOfRange {
        /// Name of the parameter, with its unit.
        parameter: &'static str,
        /// The rejected value.
        value: f64,
        /// The valid range, in words.
        valid: &'static str,
    },
}
