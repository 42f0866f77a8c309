//! Numerical building blocks: bracketed root finding, adaptive quadrature, and the
//! Newton–Broyden solvers of small nonlinear systems.

pub mod gauss_legendre;
pub(crate) mod newton;
pub mod quadrature;
pub mod root;
