//! # cohesion-packing: many particles
//!
//! Size distributions, coordination numbers and contact fractions of polydisperse sphere
//! packings. This crate depends on no sibling crate.
//!
//! - [`psd`]: size distributions (number/mass/surface fractions, bimodal, log-normal,
//!   Rosin–Rammler, moments);
//! - [`coordination::monosize`]: coordination against packing fraction;
//! - [`mixture`]: partial coordination numbers and contact fractions of mixtures (analytic);
//! - [`packing_fraction`]: packing fractions of mixtures (compressible packing model, Furnas);
//! - [`jamming`]: random jammed packings of frictionless spheres (FIRE 2.0, enthalpy at a small
//!   pressure, periodic box);
//! - [`io`]: packing files and LAMMPS/LIGGGHTS dumps; [`contacts`]: contact statistics;
//! - [`mechanics`]: virial stress and mechanical stability (Hessian) of a packing;
//! - [`periodic`]: minimum image and wrapping (the one copy every module uses);
//!   [`cell_bins`]: the counting-sort cell bins under both neighbour searches.

pub mod cell_bins;
pub mod contact_report;
pub mod contact_search;
pub mod contacts;
pub mod coordination;
pub mod fabric;
pub mod io;
pub mod jamming;
pub mod mechanics;
pub mod mixture;
pub mod packing_fraction;
pub mod periodic;
pub mod psd;
pub mod psd_file;

/// Errors of the packing crate.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PackingError {
    /// A parameter is not finite or lies outside its valid range.
    #[error("{parameter} = {} is out of range: must be {valid}", brief(*.value))]
    OutOfRange {
        /// Name of the parameter, with its unit.
        parameter: &'static str,
        /// The rejected value.
        value: f64,
        /// The valid range, in words.
        valid: &'static str,
    },
    /// A value or combination of values that cannot be used, and why.
    #[error("{parameter}: {reason}")]
    Invalid {
        /// The parameter or input.
        parameter: &'static str,
        /// Why.
        reason: String,
    },
    /// A packing file or dump that cannot be read; `line` is 1-based.
    #[error("line {line}: {reason}")]
    Parse {
        /// Line of the file.
        line: usize,
        /// What is wrong.
        reason: String,
    },
}

/// A number as messages write it: the shortest exact decimal while it is brief, else
/// scientific (never 309 digits); `-0` as `0`. (cohesion-forces has the same rule; this crate
/// uses no sibling.)
fn brief(v: f64) -> String {
    let v = v + 0.0;
    let plain = format!("{v}");
    let a = v.abs();
    if v == 0.0 || ((1e-3..1e6).contains(&a) && plain.len() <= 12) {
        plain
    } else {
        format!("{v:e}")
    }
}
