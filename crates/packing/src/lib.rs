//! # cohesion-packing: many particles
//!
//! Size distributions, coordination numbers and contact fractions of polydisperse sphere
//! packings. This crate depends on no sibling crate.
//!
//! Status: the crate exists so that the workspace layering is in place; its models (size
//! distributions, coordination correlations, the packing generator, contact analysis) are the
//! subject of the packing issue and are not implemented yet. It exports only its error type.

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
