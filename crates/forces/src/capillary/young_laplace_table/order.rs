//! The two orders at which the table is read.
//!
//! The same nodes are interpolated with 6-point Lagrange stencils on every axis (`Fine`: 6⁴ =
//! 1 296 nodes of the curve and 216 rupture gaps per new bridge) or with 4-point ones
//! (`Coarse`: 256 and 64). Each order has its own measured bounds per region
//! ([`super::bounds`]), and a query is answered by the coarse order wherever its promise meets
//! the tolerance, by the fine order where only that one does: `auto` at 1e-3 reads about a fifth
//! of the table's bytes per new bridge (measured on a 10⁶-row random batch on one thread:
//! 4.4–5.6 s before, 3.8–4.6 s with the two orders, docs/forces.md).

/// Points per axis of the table's interpolant.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Order {
    /// 4-point stencils on the node axes (ω, x, σ) and the gap axis ζ.
    Coarse,
    /// 6-point stencils.
    Fine,
}

impl Order {
    /// Both orders, the cheaper first (the order in which a query tries them).
    pub const ALL: [Self; 2] = [Self::Coarse, Self::Fine];

    /// Points per axis.
    pub const fn points(self) -> usize {
        match self {
            Self::Coarse => COARSE,
            Self::Fine => FINE,
        }
    }

    /// The order's name in file names and reports.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Coarse => "coarse",
            Self::Fine => "fine",
        }
    }
}

/// Points per axis of [`Order::Coarse`].
pub const COARSE: usize = 4;
/// Points per axis of [`Order::Fine`].
pub const FINE: usize = 6;
