//! The rupture gaps on an angle axis eight times denser than the curves': where the fold and the
//! symmetry-breaking branch point cross.
//!
//! # Formula
//! h = H_rup V^(−1/3) on the curves' ω and x nodes and on σ nodes spaced 1/384 instead of 1/48
//! ([`SIGMA_AXIS`]; every eighth node is a curve node, with the same bits), interpolated with
//! P-point Lagrange stencils in (ω, x, σ) as the curves' rupture gap was ([`super::lookup`]).
//!
//! Why a denser axis: equal spheres rupture at the fold up to an angle θ*(V) near 28–31° and at
//! a subcritical symmetry-breaking branch point beyond it, where the branch point leaves the
//! fold; h(θ) has a kink there (a jump in its second derivative). Unequal spheres and a sphere
//! on a plane are the imperfect version of that crossover (a small bridge between a sphere and
//! a plane sees nearly parallel walls, which are symmetric): h is smooth but turns over within
//! a few degrees, the more sharply the smaller V (at V/R₁³ = 1e-8 on a plane, h'' changes from
//! +3e-7 to −6e-7 per degree² between 24° and 32°). At the curves' spacing the rupture gap was
//! off there by up to 1e-5 (plane, unequal) and 9e-5 (equal spheres) and could not be promised
//! to 1e-6: the exact solver located the rupture of every such bridge (21 % of a random batch's
//! rows). Measured along σ alone with 200 random angles in 12–50° (6-point stencils; the
//! curves' spacing, ×2, ×4, ×8): a plane at V/R₁³ = 1e-8: 6.3e-6, 3.9e-7, 1.2e-8, 1.8e-10;
//! ω = 0.75: 1.8e-5, 1.1e-6, 3.9e-8, 9.0e-10; equal spheres (the kink): 6.8e-5, 1.3e-5, 3.2e-6,
//! 1.4e-7; ω = 0.2 at V/R₁³ = 1e-6: 2.3e-5, 7.7e-6, 6.6e-7, 1.8e-8. Along ω and x at the
//! curves' spacing the same gaps are within 6.4e-7 and 2.9e-7 near the crossover (the largest
//! next to equal spheres at V/R₁³ = 1e-4), so those axes are kept. Equal spheres, whose
//! crossover is a true corner that moves with V across the x stencil, are read from their fold
//! gap and a signed root instead ([`super::crossover`]), with the corner rebuilt exactly.
//!
//! Every node is the exact solver's traced family ([`trace_gap`]), as the curves' are:
//! `cargo run --release -p cohesion-forces --example young_laplace_rupture_gaps --
//! crates/forces/data/young_laplace_rupture_gaps.bin` (283 437 families, 35 s on 2 cores;
//! 2.5 MB with the equal spheres' split).
//!
//! # References
//! Physics.md §2.7; the branch point: [`crate::capillary::young_laplace`] (its module docs).

use super::axes::{Axis, read_axes, read_f64s, write_axes};
use super::builder::node_bridge_at_sigma;
use super::crossover::{Crossover, NodeSplit, SLAB};
use super::grid::{THETA_AXIS, W_AXIS, X_AXIS};
use crate::capillary::young_laplace::TracedFamily;
use std::sync::OnceLock;

/// Dense σ nodes per curve σ node.
pub const DENSITY: usize = 8;

/// σ for the rupture gaps: the curves' σ axis ([`THETA_AXIS`]) with [`DENSITY`] steps per step.
pub const SIGMA_AXIS: Axis = Axis {
    first: THETA_AXIS.first,
    step: THETA_AXIS.step / DENSITY as f64,
    count: (THETA_AXIS.count - 1) * DENSITY + 1,
};

/// Number of (ω, x, σ) nodes of the rupture gaps.
pub const NODES: usize = W_AXIS.count * X_AXIS.count * SIGMA_AXIS.count;

/// Flat index of node (ω, x, dense σ).
#[inline]
pub fn node_index(iw: usize, ix: usize, it: usize) -> usize {
    (iw * X_AXIS.count + ix) * SIGMA_AXIS.count + it
}

/// (ω, x, dense σ) indices of flat node k.
pub fn node_of(k: usize) -> (usize, usize, usize) {
    let it = k % SIGMA_AXIS.count;
    let ix = (k / SIGMA_AXIS.count) % X_AXIS.count;
    (k / (SIGMA_AXIS.count * X_AXIS.count), ix, it)
}

/// h = H_rup V^(−1/3) of node (ω, x, dense σ) traced by the exact solver, with the node's fold
/// and branch-point gaps ([`NodeSplit`], what [`Crossover`] keeps for equal spheres); `None`
/// where the trace fails (the node is stored as 0 and queries touching it decline).
pub fn trace_gap(iw: usize, ix: usize, it: usize) -> Option<(f64, NodeSplit)> {
    let bridge = node_bridge_at_sigma(iw, ix, SIGMA_AXIS.node(it))?;
    let traced = TracedFamily::new(&bridge).ok()?;
    let family = traced.family();
    let per = bridge.volume_m3().powf(-1.0 / 3.0);
    let h = family.rupture_gap() * per;
    let split = NodeSplit {
        fold: family.fold_located.then_some(family.fold.gap * per),
        branch: family.branch_point.map(|b| b.gap * per),
    };
    (h.is_finite() && h > 0.0).then_some((h, split))
}

/// The rupture gaps, h per node in node order (0 where the node did not trace), and the equal
/// spheres' fold and branch-point split.
#[derive(Debug, Clone, PartialEq)]
pub struct RuptureGaps {
    /// h = H_rup V^(−1/3) per node; 0 where it did not trace.
    pub gap_v13: Vec<f64>,
    /// The equal-sphere nodes' h_f and ρ ([`Crossover`]).
    pub crossover: Crossover,
}

/// The file's first bytes (version 2: with the equal spheres' split).
const MAGIC: &[u8; 8] = b"COHYLR02";

impl RuptureGaps {
    /// From every node's gap and split (`None`: did not trace), in node order.
    pub fn from_nodes(nodes: &[Option<(f64, NodeSplit)>]) -> Self {
        assert_eq!(nodes.len(), NODES, "one entry per node");
        // The equal spheres (ω node 0) are the first SLAB nodes, in the slab's own order.
        let equal: Vec<NodeSplit> = (0..SLAB)
            .map(|k| nodes[k].map_or_else(NodeSplit::default, |n| n.1))
            .collect();
        Self {
            gap_v13: nodes.iter().map(|n| n.map_or(0.0, |n| n.0)).collect(),
            crossover: Crossover::from_nodes(&equal),
        }
    }

    /// The binary file: magic, the three axes (count as u32, first and step as f64), the gaps,
    /// then the equal spheres' h_f and ρ (f64, little-endian; NaN where a node has none).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(8 + 60 + 8 * (NODES + 2 * SLAB));
        out.extend_from_slice(MAGIC);
        write_axes(&mut out, &[W_AXIS, X_AXIS, SIGMA_AXIS]);
        let c = &self.crossover;
        for v in self.gap_v13.iter().chain(&c.fold_v13).chain(&c.root) {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out
    }

    /// Reads [`Self::to_bytes`]; `None` unless the magic, the axes and the length are this
    /// build's, every gap is finite and not negative and every split value finite or NaN.
    pub fn from_bytes(bytes: &[u8]) -> Option<Self> {
        let mut rest = bytes.strip_prefix(MAGIC)?;
        read_axes(&mut rest, &[W_AXIS, X_AXIS, SIGMA_AXIS])?;
        if rest.len() != 8 * (NODES + 2 * SLAB) {
            return None;
        }
        let mut values = read_f64s(rest);
        let gap_v13: Vec<f64> = values.by_ref().take(NODES).collect();
        let fold_v13: Vec<f64> = values.by_ref().take(SLAB).collect();
        let root: Vec<f64> = values.collect();
        let gaps_ok = gap_v13.iter().all(|h| h.is_finite() && *h >= 0.0);
        let split_ok = fold_v13.iter().chain(&root).all(|v| !v.is_infinite());
        (gaps_ok && split_ok).then_some(Self {
            gap_v13,
            crossover: Crossover { fold_v13, root },
        })
    }
}

/// The committed rupture gaps, read at first use; `None` if the committed file is not this
/// build's.
pub fn committed() -> Option<&'static RuptureGaps> {
    static GAPS: OnceLock<Option<RuptureGaps>> = OnceLock::new();
    GAPS.get_or_init(|| {
        RuptureGaps::from_bytes(include_bytes!(
            "../../../data/young_laplace_rupture_gaps.bin"
        ))
    })
    .as_ref()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every eighth dense σ node is a curve node, bit for bit (so that the two tables' nodes are
    /// the same bridges there), and the dense axis ends where the curves' does.
    #[test]
    fn every_eighth_node_is_a_curve_node() {
        for k in 0..THETA_AXIS.count {
            assert_eq!(SIGMA_AXIS.node(DENSITY * k), THETA_AXIS.node(k));
        }
        assert_eq!(SIGMA_AXIS.last(), THETA_AXIS.last());
    }

    #[test]
    fn bytes_round_trip_and_other_grids_are_refused() {
        let mut nodes = vec![None; NODES];
        let split = NodeSplit {
            fold: Some(1.5),
            branch: Some(1.25),
        };
        nodes[7] = Some((1.25, split));
        nodes[8] = Some((1.3, split));
        nodes[NODES - 1] = Some((0.5, NodeSplit::default()));
        let gaps = RuptureGaps::from_nodes(&nodes);
        let bytes = gaps.to_bytes();
        assert_eq!(
            RuptureGaps::from_bytes(&bytes).map(|g| g.gap_v13),
            Some(gaps.gap_v13.clone())
        );
        assert!(RuptureGaps::from_bytes(&bytes[..bytes.len() - 8]).is_none());
        // The split round-trips with its NaNs (compared by bits: NaN ≠ NaN).
        let read = RuptureGaps::from_bytes(&bytes).unwrap();
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&read.crossover.root), bits(&gaps.crossover.root));
        assert!(gaps.crossover.root[7] > 0.0 && gaps.crossover.root[0].is_nan());
        let mut other = bytes.clone();
        other[8 + 40] = 3; // another σ count
        assert!(RuptureGaps::from_bytes(&other).is_none());
        let mut negative = gaps.clone();
        negative.gap_v13[3] = -1.0;
        assert!(RuptureGaps::from_bytes(&negative.to_bytes()).is_none());
        let mut nan = gaps;
        nan.gap_v13[3] = f64::NAN;
        assert!(RuptureGaps::from_bytes(&nan.to_bytes()).is_none());
    }
}
