//! What a user would otherwise pick (physics.md §4): Rumpf and Schubert tensile strengths, the
//! Mohr–Coulomb identities that turn them into f_c, and Jenike's flowability classes.

pub mod jenike;
pub mod mohr_coulomb;
pub mod rumpf;
pub mod schubert;
