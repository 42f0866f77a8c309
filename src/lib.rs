//! # cohesion
//!
//! Predicts how cohesive powders flow from the forces between their particles. This root
//! package re-exports the library crates and owns the workspace-wide tests and benchmarks:
//!
//! - [`forces`]: one contact (van der Waals, capillary and viscous bridges);
//! - [`packing`]: many particles (size distributions, packings, contact statistics);
//! - [`perc`]: bulk strength (PERC and comparators).
//!
//! The command-line tool is the `cohesion` binary of the `cohesion-cli` package.

pub use cohesion_forces as forces;
pub use cohesion_packing as packing;
pub use cohesion_perc as perc;
