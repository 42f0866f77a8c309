//! # cohesion-perc: bulk strength of a cohesive powder
//!
//! The PERC aggregator (unconfined yield strength from bridge energies, packing and shear-zone
//! width), its extensions and the classic comparators. It builds on `cohesion-forces` (one
//! contact) and `cohesion-packing` (many particles).
//!
//! Status: the crate exists so that the workspace layering is in place; the strength models,
//! scenes and planner are the subject of the PERC issue and are not implemented yet. It exports
//! only its error type, which wraps the errors of the crates below it.

pub use cohesion_forces as forces;
pub use cohesion_packing as packing;

/// Errors of the strength models.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PercError {
    /// An error of a contact force law.
    #[error(transparent)]
    Force(#[from] cohesion_forces::ForceError),
    /// An error of the packing models.
    #[error(transparent)]
    Packing(#[from] cohesion_packing::PackingError),
}
