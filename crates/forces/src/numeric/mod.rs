//! Numerical building blocks: bracketed root finding and adaptive quadrature.

pub mod gauss_legendre;
pub mod quadrature;
pub mod root;
