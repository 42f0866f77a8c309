//! Coordination numbers of packings.

pub mod monosize;
