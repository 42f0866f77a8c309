//! A bridge asked again: located once per order, its collapsed curve kept per ζ node.
//!
//! A DEM contact, a force profile or a batch of rows on one bridge asks the table at many gaps
//! of the same bridge. The first question at an order locates the bridge (its stencil and
//! rupture gap, [`LocatedAt`]); each ζ node's collapsed curve q_l ([`lookup`](super::lookup))
//! is kept once computed, so a later gap costs the ζ stencil and a few terms instead of the
//! node sum. Each q_l is the same sum in the same order whether kept or fresh, so the answer
//! does not depend on what was asked before (tested bit for bit). An order is located only when
//! a question needs it (the fine one where the coarse one's promise does not meet the
//! tolerance). One slot per caller thread (the forces crate has no threads of its own),
//! emptied and reused when another bridge is asked: a batch of new bridges allocates nothing
//! per bridge (a new slot for each took 1.6 % more instructions in a 20 000-row `auto` batch,
//! callgrind: 22 672 a row against 22 315).

use super::bounds::{Bounds, Region};
use super::grid::{PER_U, U_AXIS};
use super::lookup::{Collapsed, Query, TableAnswer};
use super::order::{COARSE, FINE, Order};
use super::{LocatedAt, committed, query_of};
use crate::capillary::{Bridge, CapillaryForce};
use std::cell::RefCell;

/// One bridge at one order, located (or not: off the grid, untraced nodes), with the ζ nodes'
/// collapsed curves computed so far.
pub struct Slot<const P: usize, const G: usize> {
    /// `None` until the bridge is asked at this order; then the located bridge, `None` inside
    /// where the table declines it.
    located: Option<Option<LocatedAt<P, G>>>,
    collapsed: Vec<Option<[f64; PER_U]>>,
}

impl<const P: usize, const G: usize> Slot<P, G> {
    /// A slot of no bridge yet.
    fn empty() -> Self {
        Self {
            located: None,
            collapsed: vec![None; U_AXIS.count],
        }
    }

    /// Locates the bridge of `query` at this order unless it is located already.
    fn locate(&mut self, query: Option<(Query, f64)>) -> &mut Self {
        if self.located.is_none() {
            self.located = Some(query.and_then(|(q, r1_m)| LocatedAt::from_query(q, r1_m)));
        }
        self
    }

    /// Forgets the bridge (and its collapsed curves), keeping the buffer.
    fn clear(&mut self) {
        if self.located.take().is_some() {
            self.collapsed.fill(None);
        }
    }

    /// The located bridge; `None` where the table declines it.
    pub fn located(&self) -> Option<&LocatedAt<P, G>> {
        self.located.as_ref().and_then(Option::as_ref)
    }

    /// The interpolated force at a separation (m), no bound applied: bit for bit
    /// [`LocatedAt::force`].
    pub fn force(&mut self, bridge: &Bridge, separation_m: f64) -> Option<CapillaryForce> {
        let located = self.located.as_ref().and_then(Option::as_ref)?;
        let gap = separation_m / located.r1_m;
        if gap > located.rupture.gap {
            return located.to_force(bridge, TableAnswer::Ruptured);
        }
        let (zeta, su, wu) = located.stencil.gap_stencil(located.rupture, gap);
        let kept = &mut self.collapsed[su..su + wu.len()];
        let q: Collapsed<G> = if kept.iter().all(Option::is_some) {
            let mut q = [[0.0; PER_U]; G];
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

/// One bridge, at the orders asked so far.
pub struct Prepared {
    bridge: Bridge,
    /// The bridge's table variables and R₁ (m), computed once for both orders; `None` off the
    /// table's grid or for two contact angles.
    query: Option<(Query, f64)>,
    coarse: Slot<COARSE, COARSE>,
    fine: Slot<FINE, FINE>,
}

impl Prepared {
    fn new(bridge: &Bridge) -> Self {
        Self {
            bridge: *bridge,
            query: grid_query(bridge),
            coarse: Slot::empty(),
            fine: Slot::empty(),
        }
    }

    /// Prepares `bridge` in place of the one before, reusing the slots' buffers.
    fn reset(&mut self, bridge: &Bridge) {
        self.bridge = *bridge;
        self.query = grid_query(bridge);
        self.coarse.clear();
        self.fine.clear();
    }

    /// Whether the coarse order is tried on this bridge at `tolerance`: where, in its geometry,
    /// angle and volume, it serves within the tolerance every gap band the fine order serves
    /// (elsewhere the fine order answers the whole bridge, located once).
    pub fn coarse_suffices(&self, tolerance: f64) -> bool {
        self.query.is_some_and(|(q, _)| {
            // The bridge's region at contact: its geometry, angle and volume bands.
            let cell = Region::of(q.omega, q.log_v, q.theta_rad.to_degrees(), 0.0);
            Bounds::committed_for(Order::Coarse).serves_every_gap_of(
                Bounds::committed_for(Order::Fine),
                cell,
                tolerance,
            )
        })
    }

    /// The bridge at the coarse order (located now if not yet).
    pub fn coarse(&mut self) -> &mut Slot<COARSE, COARSE> {
        self.coarse.locate(self.query)
    }

    /// The bridge at the fine order (located now if not yet).
    pub fn fine(&mut self) -> &mut Slot<FINE, FINE> {
        self.fine.locate(self.query)
    }
}

/// The bridge's table variables and R₁ where it lies on the table's grid.
fn grid_query(bridge: &Bridge) -> Option<(Query, f64)> {
    query_of(bridge).filter(|(q, _)| q.on_grid())
}

thread_local! {
    static LAST: RefCell<Option<Prepared>> = const { RefCell::new(None) };
}

/// Runs `f` on this thread's prepared `bridge` (prepared now if another bridge was asked last).
pub fn with_prepared<T>(bridge: &Bridge, f: impl FnOnce(&mut Prepared) -> T) -> T {
    LAST.with(|slot| {
        let mut slot = slot.borrow_mut();
        let p = slot.get_or_insert_with(|| Prepared::new(bridge));
        if p.bridge != *bridge {
            p.reset(bridge);
        }
        f(p)
    })
}
