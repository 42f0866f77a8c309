//! Numerical building blocks: bracketed root finding and adaptive quadrature.

pub mod quadrature;
pub mod root;
