//! A bridge asked again: located once, its collapsed curve kept per ζ node.
//!
//! A DEM contact, a force profile or a batch of rows on one bridge asks the table at many gaps
//! of the same bridge. The first question locates the bridge (its stencil and rupture gap,
//! [`Located`]); each ζ node's collapsed curve q_l ([`lookup`](super::lookup)) is kept once
//! computed, so a later gap costs the ζ stencil and six terms instead of the 64-node sum. Each
//! q_l is the same sum in the same order whether kept or fresh, so the answer does not depend on
//! what was asked before (tested bit for bit). One slot per caller thread (the forces crate has
//! no threads of its own), replaced when another bridge is asked.

use super::grid::{PER_U, U_AXIS};
use super::lookup::{Collapsed, GAP_POINTS, TableAnswer};
use super::{Located, committed};
use crate::capillary::{Bridge, CapillaryForce};
use std::cell::RefCell;

/// One bridge, located (or not: off the grid, untraced nodes), with the ζ nodes' collapsed
/// curves computed so far.
pub struct Prepared {
    bridge: Bridge,
    located: Option<Located>,
    collapsed: Vec<Option<[f64; PER_U]>>,
}

impl Prepared {
    fn new(bridge: &Bridge) -> Self {
        Self {
            bridge: *bridge,
            located: Located::at(bridge),
            collapsed: vec![None; U_AXIS.count],
        }
    }

    /// The located bridge; `None` where the table declines it.
    pub fn located(&self) -> Option<&Located> {
        self.located.as_ref()
    }

    /// The interpolated force at a separation (m), no bound applied: bit for bit
    /// [`Located::force`].
    pub fn force(&mut self, bridge: &Bridge, separation_m: f64) -> Option<CapillaryForce> {
        let located = self.located.as_ref()?;
        let gap = separation_m / located.r1_m;
        if gap > located.rupture_gap {
            return located.to_force(bridge, TableAnswer::Ruptured);
        }
        let (zeta, su, wu) = located.stencil.gap_stencil(located.rupture_gap, gap);
        let kept = &mut self.collapsed[su..su + wu.len()];
        let q: Collapsed = if kept.iter().all(Option::is_some) {
            let mut q = [[0.0; PER_U]; GAP_POINTS];
            for (ql, k) in q.iter_mut().zip(kept.iter()) {
                *ql = k.unwrap_or_default();
            }
            q
        } else {
            let q = located.stencil.collapse(committed()?, su);
            for (k, ql) in kept.iter_mut().zip(q) {
                *k = Some(ql);
            }
            q
        };
        located.to_force(bridge, located.stencil.finish(&q, zeta, &wu))
    }
}

thread_local! {
    static LAST: RefCell<Option<Prepared>> = const { RefCell::new(None) };
}

/// Runs `f` on this thread's prepared `bridge` (prepared now if another bridge was asked last).
pub fn with_prepared<T>(bridge: &Bridge, f: impl FnOnce(&mut Prepared) -> T) -> T {
    LAST.with(|slot| {
        let mut slot = slot.borrow_mut();
        if slot.as_ref().is_none_or(|p| p.bridge != *bridge) {
            *slot = Some(Prepared::new(bridge));
        }
        match slot.as_mut() {
            Some(p) => f(p),
            None => f(&mut Prepared::new(bridge)),
        }
    })
}
