//! Interpolating the table at one bridge and gap.
//!
//! # Formula
//! With ω = (1 − R₁/R₂)^(1/3), x = log₁₀(V/R₁³), σ(θ) and P-point Lagrange weights
//! a_i(ω), b_j(x), c_k(σ) (c on the rupture gaps' denser σ axis, [`super::rupture_gaps`]):
//! h = Σ a_i b_j c_k h_ijk gives H_rup = h V^(1/3) R₁ (equal spheres next to the fold/branch-point
//! crossover: h from two smooth parts, [`super::crossover`]). The curves are read at ζ(H/H_c)
//! ([`super::coords::GapMap`]) with H_c their own rupture gap, interpolated from the curve nodes'
//! h with the curves' weights A_i, B_j, C_k (each node's curve runs to its own rupture, so a
//! force at H is the curves' answer at H only against the gap their own weights give: measured,
//! reading them against H_rup made the forces at 20–40° up to 10× worse, mid-gap included); a
//! gap beyond H_rup is ruptured, one between H_c and H_rup reads the curves' end. With P-point
//! node weights A_i, B_j, C_k and G-point
//! weights d_l(ζ), the curve is first collapsed over the nodes at each ζ node l,
//! q_l = Σ_ijk A_i B_j C_k (asinh(C/s), β₁V^(−1/4))_ijkl, and then C = s sinh(Σ_l d_l q_l,0)
//! (s = c_F V^(1/3), [`super::coords::ForceMap`]),
//! β₁ = V^(1/4) Σ_l d_l q_l,1 (F = 2πγR₁C). A bridge asked again keeps its q_l
//! (`prepared.rs`): each q_l is the same sum in the same order either way, so a kept and a
//! fresh evaluation agree bit for bit. A zero weight (a query on a node of an axis) skips its
//! nodes, so equal spheres (ω = 0) and the plane (ω = 1) read their own slab only. A query
//! whose non-zero weights touch a node that did not trace declines. The table is read at two
//! orders ([`super::order::Order`]): P = G = 6 and P = G = 4, each with its own measured bounds.

use super::coords::{AngleMap, ForceMap, GapMap, THETA_MAX_RAD};
use super::grid::{CURVE_LEN, PER_U, THETA_AXIS, TableData, U_AXIS, W_AXIS, X_AXIS, node_index};
use super::rupture_gaps::{self, RuptureGaps};

/// A table query in the table's own variables.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Query {
    /// ω = (1 − R₁/R₂)^(1/3) (0: equal spheres, 1: plane).
    pub omega: f64,
    /// log₁₀(V/R₁³).
    pub log_v: f64,
    /// V/R₁³.
    pub volume: f64,
    /// Contact angle (rad).
    pub theta_rad: f64,
}

/// A bridge's rupture gaps over R₁.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RuptureGap {
    /// H_rup/R₁ from the rupture gaps' dense angle axis: the rupture distance.
    pub gap: f64,
    /// H_c/R₁ from the curve nodes' own rupture gaps: the end of the interpolated curves, against
    /// which they are read.
    pub curves: f64,
}

/// The table's answer at one gap.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TableAnswer {
    /// The stable bridge: C = F/(2πγR₁), β₁ (rad) and the gap coordinate ζ of the point.
    Stable {
        /// First integral C = F/(2πγR₁).
        first_integral: f64,
        /// Filling angle on sphere 1 (rad).
        beta1_rad: f64,
        /// The gap coordinate ζ ([`super::coords::GapMap::zeta`]): 1 at contact, 0 at rupture.
        zeta: f64,
    },
    /// Beyond the rupture gap.
    Ruptured,
}

/// The non-zero weights of one axis's stencil, in order: their offsets from the stencil's first
/// node and their values (a query on a node has one).
#[derive(Debug, Clone, Copy)]
struct Taps<const P: usize> {
    offset: [usize; P],
    weight: [f64; P],
    len: usize,
}

impl<const P: usize> Taps<P> {
    fn new(weights: &[f64; P]) -> Self {
        let mut taps = Self {
            offset: [0; P],
            weight: [0.0; P],
            len: 0,
        };
        for (k, &w) in weights.iter().enumerate().filter(|(_, w)| **w != 0.0) {
            taps.offset[taps.len] = k;
            taps.weight[taps.len] = w;
            taps.len += 1;
        }
        taps
    }

    #[inline]
    fn iter(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.offset[..self.len]
            .iter()
            .copied()
            .zip(self.weight[..self.len].iter().copied())
    }
}

/// The weights of the three node axes (P points each, G on the gap axis), with the nodes they
/// start at.
pub struct Stencil<const P: usize, const G: usize> {
    start: [usize; 3],
    taps: [Taps<P>; 3],
    /// The first node and weights on the rupture gaps' σ axis.
    rupture_start: usize,
    rupture_taps: Taps<P>,
    /// V^(1/3), computed once for the rupture gap and the force map.
    cbrt_volume: f64,
    /// V^(1/4), computed once for β₁ at every gap (a bridge asked again pays no power).
    quarter_power_volume: f64,
    forces: ForceMap,
    gaps: GapMap,
}

impl Query {
    /// Whether the query lies in the grid (ω, V and θ on their axes).
    pub fn on_grid(&self) -> bool {
        W_AXIS.covers(self.omega)
            && X_AXIS.covers(self.log_v)
            && self.theta_rad >= 0.0
            && self.theta_rad <= THETA_MAX_RAD
    }

    /// The node stencil of P points per node axis and G on the gap axis; `None` off the grid.
    pub fn stencil<const P: usize, const G: usize>(&self) -> Option<Stencil<P, G>> {
        if !self.on_grid() {
            return None;
        }
        let (sw, ww) = W_AXIS.stencil::<P>(self.omega);
        let (sx, wx) = X_AXIS.stencil::<P>(self.log_v);
        let volume = self.volume;
        let sigma = AngleMap::new(volume).sigma(self.theta_rad);
        let (st, wt) = THETA_AXIS.stencil::<P>(sigma);
        let (sr, wr) = rupture_gaps::SIGMA_AXIS.stencil::<P>(sigma);
        let cbrt_volume = volume.cbrt();
        Some(Stencil {
            start: [sw, sx, st],
            taps: [Taps::new(&ww), Taps::new(&wx), Taps::new(&wt)],
            rupture_start: sr,
            rupture_taps: Taps::new(&wr),
            cbrt_volume,
            quarter_power_volume: volume.powf(0.25),
            forces: ForceMap::from_cube_root(cbrt_volume),
            gaps: GapMap::new(volume),
        })
    }
}

/// Calls `f(first, w_ω w_x)` for every (ω, x) pair of the stencil with non-zero weights, in a
/// fixed order: `first` is the flat index of the pair's first angle node (its angle nodes follow
/// it contiguously).
#[inline]
fn each_pair<const P: usize, const G: usize>(
    stencil: &Stencil<P, G>,
    mut f: impl FnMut(usize, f64),
) {
    let [sw, sx, st] = stencil.start;
    let [tw, tx, _] = &stencil.taps;
    for (a, wa) in tw.iter() {
        for (b, wb) in tx.iter() {
            f(node_index(sw + a, sx + b, st), wa * wb);
        }
    }
}

/// The curve collapsed over the node stencil at the G ζ nodes from `first`:
/// (Σ w asinh(C/s), Σ w β₁V^(−1/4)) per ζ node.
pub type Collapsed<const G: usize> = [[f64; PER_U]; G];

impl<const P: usize, const G: usize> Stencil<P, G> {
    /// The rupture gap H_rup/R₁ from the rupture gaps' stencil and the curves' own H_c/R₁ from
    /// the curve stencil; `None` if one of the curve stencil's nodes did not trace (stored with
    /// a rupture gap of 0: [`TableData::from_bytes`] refuses a table where that and the node's
    /// kind disagree) or one of the rupture gaps' nodes (stored as 0). A stencil whose rupture
    /// gaps are known has only traced curve nodes, which [`Self::collapse`] relies on.
    pub fn rupture_gaps(&self, data: &TableData, gaps: &RuptureGaps) -> Option<RuptureGap> {
        let taps = &self.taps[2];
        let mut curves = 0.0;
        let mut traced = true;
        each_pair(self, |first, wab| {
            let mut along = 0.0;
            for (c, wc) in taps.iter() {
                let r = data.rupture_v13[first + c];
                traced &= r > 0.0;
                along += wc * r;
            }
            curves += wab * along;
        });
        let [sw, sx, _] = self.start;
        let [tw, tx, _] = &self.taps;
        if let Some(h) = self.equal_sphere_gap(gaps).filter(|_| traced) {
            return Some(RuptureGap {
                gap: h * self.cbrt_volume,
                curves: curves * self.cbrt_volume,
            });
        }
        let mut h = 0.0;
        for (a, wa) in tw.iter() {
            for (b, wb) in tx.iter() {
                let first = rupture_gaps::node_index(sw + a, sx + b, self.rupture_start);
                let mut along = 0.0;
                for (c, wc) in self.rupture_taps.iter() {
                    let r = gaps.gap_v13[first + c];
                    traced &= r > 0.0;
                    along += wc * r;
                }
                h += wa * wb * along;
            }
        }
        traced.then_some(RuptureGap {
            gap: h * self.cbrt_volume,
            curves: curves * self.cbrt_volume,
        })
    }

    /// h of an equal-sphere query from the fold gap and the signed root
    /// ([`super::crossover::Crossover`]) where its stencil straddles the crossover and every node
    /// of it has both; `None` for other geometries and elsewhere.
    fn equal_sphere_gap(&self, gaps: &RuptureGaps) -> Option<f64> {
        let [tw, tx, _] = &self.taps;
        if self.start[0] != 0 || tw.len != 1 || tw.offset[0] != 0 {
            return None;
        }
        let nodes = |start: usize, taps: &Taps<P>| {
            let mut out = [(0, 0.0); P];
            for (slot, (k, w)) in out.iter_mut().zip(taps.iter()) {
                *slot = (start + k, w);
            }
            (out, taps.len)
        };
        let (x, nx) = nodes(self.start[1], tx);
        let (sigma, ns) = nodes(self.rupture_start, &self.rupture_taps);
        gaps.crossover.rupture_gap(&x[..nx], &sigma[..ns])
    }

    /// The ζ coordinate of a gap below rupture, its first ζ node and weights (ζ = 0, the
    /// curves' end, from the curves' own rupture gap on).
    #[inline]
    pub fn gap_stencil(&self, rupture: RuptureGap, gap: f64) -> (f64, usize, [f64; G]) {
        let zeta = self.gaps.zeta(gap / rupture.curves);
        let (su, wu) = U_AXIS.stencil::<G>(zeta);
        (zeta, su, wu)
    }

    /// The curve collapsed over the node stencil at ζ nodes `first` … `first` + G − 1, on a
    /// stencil whose nodes all traced ([`Self::rupture_gaps`] returned its gaps; `Located` holds
    /// only such stencils): over the angle nodes of each (ω, x) pair first, then over the pairs (for
    /// P = 6 a sum of 36 terms of 6 each instead of one of 216: the additions of the angle nodes
    /// of different pairs do not wait for each other).
    // Not inlined (measured, one fresh 6-point bridge on 10⁵ random points: 1.5 µs as a
    // function of its own, 2.6 µs inlined into its caller, where the partial sums went to the
    // stack).
    #[inline(never)]
    pub(super) fn collapse(&self, data: &TableData, first: usize) -> Collapsed<G> {
        let taps = &self.taps[2];
        let mut q: Collapsed<G> = [[0.0; PER_U]; G];
        each_pair(self, |pair, wab| {
            let mut along: Collapsed<G> = [[0.0; PER_U]; G];
            for (c, wc) in taps.iter() {
                let base = (pair + c) * CURVE_LEN + PER_U * first;
                let nodes = &data.curve[base..base + PER_U * G];
                for (a, v) in along.as_flattened_mut().iter_mut().zip(nodes) {
                    *a += wc * v;
                }
            }
            for (qi, ai) in q.as_flattened_mut().iter_mut().zip(along.as_flattened()) {
                *qi += wab * ai;
            }
        });
        q
    }

    /// The answer from the collapsed curve and the ζ weights.
    #[inline]
    pub fn finish(&self, q: &Collapsed<G>, zeta: f64, wu: &[f64; G]) -> TableAnswer {
        let (mut c, mut b) = (0.0, 0.0);
        for (ql, &wl) in q.iter().zip(wu) {
            c += wl * ql[0];
            b += wl * ql[1];
        }
        TableAnswer::Stable {
            first_integral: self.forces.first_integral(c),
            beta1_rad: b * self.quarter_power_volume,
            zeta,
        }
    }

    /// The bridge at gap H/R₁ = `gap` given its rupture gap, on a stencil whose nodes all traced
    /// (as [`Self::collapse`]).
    pub(super) fn at_gap(&self, data: &TableData, rupture: RuptureGap, gap: f64) -> TableAnswer {
        if gap > rupture.gap {
            return TableAnswer::Ruptured;
        }
        let (zeta, su, wu) = self.gap_stencil(rupture, gap);
        self.finish(&self.collapse(data, su), zeta, &wu)
    }
}
