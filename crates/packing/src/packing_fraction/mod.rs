//! Packing fraction of mixtures.

pub mod cpm;
pub mod furnas;
