//! Equal spheres at the fold/branch-point crossover: the rupture gap as a fold gap and a signed
//! root, each smooth, instead of their corner.
//!
//! # Formula
//! For equal spheres (ω = 0) on the rupture gaps' nodes (x, dense σ): h_f = H_fold V^(−1/3), the
//! symmetric family's fold, and where a subcritical branch point h_b = H_bp V^(−1/3) is the
//! rupture, ρ = √(h_f − h_b) ≥ 0. The branch point leaves the fold at θ*(V) (28–31°) with
//! h_f − h_b ∝ (θ − θ*)², so ρ is linear in σ through θ*; at the nodes that rupture at their
//! fold ρ is continued linearly in σ from the two nearest branch-point nodes of the same x
//! (negative there). A query interpolates h_f and ρ with the rupture gaps' stencil and takes
//! h = h_f − max(ρ, 0)²: the corner is the max, not the interpolant's. Used where the query's
//! (x, σ) stencil straddles the crossover and every node of it has both (the fold located and
//! a root); elsewhere the plain rupture gaps, which have no corner there.
//!
//! Measured (V/R₁³ = 1e-8, the curve nodes' 8× denser σ axis): ρ changes by 0.01031 … 0.00998
//! per σ node across 31–36° (linear to 3 %), h_f's steps grow smoothly through θ*. The plain
//! rupture gaps were off at the corner by up to 1.4e-7 along σ alone and, across the x
//! stencil (the corner moves with V), by 2e-6 – 4e-5 in the regions' bounds; with the split,
//! 45 angles in 25–36° (fine order) are within 6.4e-9 at V/R₁³ = 1e-8 and 1e-6, 2.0e-8 at
//! 10^−3.7 and 2.2e-7 at 10^−1.6.
//!
//! # References
//! The branch point and its criticality: [`crate::capillary::young_laplace`] (module docs).

use super::grid::X_AXIS;
use super::rupture_gaps::SIGMA_AXIS;

/// Nodes of the equal-sphere slab: every (x, dense σ).
pub const SLAB: usize = X_AXIS.count * SIGMA_AXIS.count;

/// Flat index of equal-sphere node (x, dense σ).
#[inline]
pub fn slab_index(ix: usize, it: usize) -> usize {
    ix * SIGMA_AXIS.count + it
}

/// A traced equal-sphere node's fold and branch-point gaps over V^(1/3).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NodeSplit {
    /// h_f, where the fold was located.
    pub fold: Option<f64>,
    /// h_b, where a subcritical branch point is the rupture.
    pub branch: Option<f64>,
}

/// h_f and the signed root ρ per equal-sphere node; NaN where a node has none.
#[derive(Debug, Clone, PartialEq)]
pub struct Crossover {
    /// h_f per node (NaN: the fold was not located).
    pub fold_v13: Vec<f64>,
    /// ρ per node (NaN: no branch point at this x near enough to continue it from).
    pub root: Vec<f64>,
}

impl Crossover {
    /// From every equal-sphere node's split, in slab order.
    pub fn from_nodes(nodes: &[NodeSplit]) -> Self {
        assert_eq!(nodes.len(), SLAB, "one entry per equal-sphere node");
        let fold_v13: Vec<f64> = nodes.iter().map(|n| n.fold.unwrap_or(f64::NAN)).collect();
        let mut root: Vec<f64> = nodes
            .iter()
            .map(|n| match (n.fold, n.branch) {
                (Some(f), Some(b)) => (f - b).max(0.0).sqrt(),
                _ => f64::NAN,
            })
            .collect();
        for ix in 0..X_AXIS.count {
            let row = &mut root[slab_index(ix, 0)..slab_index(ix, 0) + SIGMA_AXIS.count];
            // The first branch-point node of this x and the one after it.
            let Some(first) = row.iter().position(|r| r.is_finite()) else {
                continue;
            };
            let (r0, r1) = (row[first], row.get(first + 1).copied().unwrap_or(f64::NAN));
            if !r1.is_finite() {
                continue;
            }
            for (it, r) in row.iter_mut().enumerate().take(first) {
                if fold_v13[slab_index(ix, it)].is_finite() {
                    *r = r0 + (it as f64 - first as f64) * (r1 - r0);
                }
            }
        }
        Self { fold_v13, root }
    }

    /// An empty split (every node undefined), for a file without one.
    pub fn undefined() -> Self {
        Self {
            fold_v13: vec![f64::NAN; SLAB],
            root: vec![f64::NAN; SLAB],
        }
    }

    /// h over the stencil of (x node, weight) × (dense σ node, weight) pairs; `None` where a
    /// node of it has no split, and where the stencil does not straddle the crossover (no node
    /// ruptures at its fold: there the plain rupture gaps have no corner, and at 70–80° and
    /// V/R₁³ ≥ 1e-2, where the branch point lies 26 % below the fold, the split read 1e-5 off
    /// against their 2e-7, measured).
    pub fn rupture_gap(&self, x: &[(usize, f64)], sigma: &[(usize, f64)]) -> Option<f64> {
        // Whether the stencil straddles the crossover is decided from its roots first, so that
        // the queries it does not concern (most equal-sphere bridges) read no fold gaps.
        let straddles = x.iter().any(|&(ix, _)| {
            sigma
                .iter()
                .any(|&(it, _)| self.root[slab_index(ix, it)] <= 0.0)
        });
        if !straddles {
            return None;
        }
        let (mut fold, mut root) = (0.0, 0.0);
        for &(ix, wx) in x {
            let (mut f, mut r) = (0.0, 0.0);
            for &(it, ws) in sigma {
                let k = slab_index(ix, it);
                f += ws * self.fold_v13[k];
                r += ws * self.root[k];
            }
            fold += wx * f;
            root += wx * r;
        }
        let h = fold - root.max(0.0).powi(2);
        h.is_finite().then_some(h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A corner h = h_f − max(ρ, 0)² with ρ linear through the crossover is rebuilt from the
    /// branch-point side alone: the continued roots are negative on the fold side and the
    /// interpolant is exact for linear ρ and h_f.
    #[test]
    fn the_root_is_continued_linearly_to_the_fold_side() {
        let mut nodes = vec![NodeSplit::default(); SLAB];
        for it in 0..SIGMA_AXIS.count {
            let f = 1.0 + 0.01 * it as f64;
            let rho = 0.01 * (it as f64 - 100.5);
            nodes[slab_index(3, it)] = NodeSplit {
                fold: Some(f),
                branch: (rho > 0.0).then_some(f - rho * rho),
            };
        }
        let c = Crossover::from_nodes(&nodes);
        for it in [0, 50, 100, 101, 150] {
            let expected = 0.01 * (it as f64 - 100.5);
            assert!((c.root[slab_index(3, it)] - expected).abs() < 1e-12, "{it}");
        }
        // Between nodes 100 and 101 (the crossover at 100.5), a 2-point stencil in σ: exact.
        let h = c.rupture_gap(&[(3, 1.0)], &[(100, 0.25), (101, 0.75)]);
        let s = 100.75;
        let expected = 1.0 + 0.01 * s - (0.01f64 * (s - 100.5)).max(0.0).powi(2);
        assert!((h.unwrap() - expected).abs() < 1e-12);
        // A row without branch points has no roots: not used there; nor a stencil all on the
        // branch-point side.
        assert!(c.rupture_gap(&[(4, 1.0)], &[(100, 1.0)]).is_none());
        assert!(
            c.rupture_gap(&[(3, 1.0)], &[(101, 0.5), (102, 0.5)])
                .is_none()
        );
    }
}
