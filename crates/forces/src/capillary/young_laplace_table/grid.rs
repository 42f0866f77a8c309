//! The table's grid and the data it holds: which nodes, and how a node's values are laid out
//! and stored (the committed binary file).

use super::axes::{Axis, read_axes, read_f64s, write_axes};

/// ω = (1 − R₁/R₂)^(1/3) (R₁ the smaller radius): 0 (equal spheres) … 1 (sphere–plane) in steps
/// of 0.05 (see [`super::coords::size_ratio_coordinate`]).
pub const W_AXIS: Axis = Axis {
    first: 0.0,
    step: 0.05,
    count: 21,
};
/// x = log₁₀(V/R₁³): −9 … −1 in steps of 0.25.
pub const X_AXIS: Axis = Axis {
    first: -9.0,
    step: 0.25,
    count: 33,
};
/// σ, the contact-angle coordinate ([`super::coords::AngleMap`]): 0 (θ = 0) … 1 (θ = 80°) …
/// [`super::coords::SIGMA_NODE_MAX`] (three nodes beyond 80°, so that a query up to 80° has a
/// centred stencil; queries beyond 80° are not served).
pub const THETA_AXIS: Axis = Axis {
    first: 0.0,
    step: 1.0 / 48.0,
    count: 52,
};
/// ζ, the gap coordinate ([`super::coords::GapMap`]): 0 (rupture) … 1 (contact).
pub const U_AXIS: Axis = Axis {
    first: 0.0,
    step: 1.0 / 48.0,
    count: 49,
};

/// Number of (w, x, θ) nodes.
pub const NODES: usize = W_AXIS.count * X_AXIS.count * THETA_AXIS.count;
/// Values per ζ node: q = asinh(C/s) ([`super::coords::ForceMap`], C = F/(2πγR₁)) and
/// β₁ V^(−1/4).
pub const PER_U: usize = 2;
/// Values per node's curve.
pub const CURVE_LEN: usize = U_AXIS.count * PER_U;

/// Flat index of node (w, x, θ).
#[inline]
pub fn node_index(iw: usize, ix: usize, it: usize) -> usize {
    (iw * X_AXIS.count + ix) * THETA_AXIS.count + it
}

/// The traced values of one node.
#[derive(Debug, Clone, PartialEq)]
pub struct NodeValues {
    /// H_rup V^(−1/3) (V = V/R₁³, H over R₁).
    pub rupture_v13: f64,
    /// Whether the rupture is the fold of the family (else a symmetry-breaking branch point).
    pub ruptures_at_fold: bool,
    /// (asinh(C/s), β₁ V^(−1/4)) at each ζ node.
    pub curve: Vec<f64>,
}

/// The table: per node whether it traced, its rupture gap and its curve.
#[derive(Debug, Clone, PartialEq)]
pub struct TableData {
    /// 0: not traced (queries touching it decline); 1: ruptures at its fold; 2: ruptures at a
    /// branch point.
    pub kind: Vec<u8>,
    /// H_rup V^(−1/3) per node (0 where not traced).
    pub rupture_v13: Vec<f64>,
    /// [`CURVE_LEN`] values per node (0 where not traced).
    pub curve: Vec<f64>,
}

/// The file's first bytes (format version 2: the force coordinate asinh(C/s); version 1 held
/// ln(C/cos θ)).
const MAGIC: &[u8; 8] = b"COHYLT02";

impl TableData {
    /// The table from every node's values (`None`: the node did not trace), in node order.
    pub fn from_nodes(nodes: Vec<Option<NodeValues>>) -> Self {
        assert_eq!(nodes.len(), NODES, "one entry per node");
        let mut data = Self {
            kind: vec![0; NODES],
            rupture_v13: vec![0.0; NODES],
            curve: vec![0.0; NODES * CURVE_LEN],
        };
        for (k, node) in nodes.into_iter().enumerate() {
            if let Some(n) = node {
                data.kind[k] = if n.ruptures_at_fold { 1 } else { 2 };
                data.rupture_v13[k] = n.rupture_v13;
                data.curve[k * CURVE_LEN..(k + 1) * CURVE_LEN].copy_from_slice(&n.curve);
            }
        }
        data
    }

    /// The binary file: magic, the four axes (count as u32, first and step as f64), the node
    /// kinds, the rupture gaps and the curves (f64, little-endian).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(8 + 80 + NODES * (9 + 8 * CURVE_LEN));
        out.extend_from_slice(MAGIC);
        write_axes(&mut out, &[W_AXIS, X_AXIS, THETA_AXIS, U_AXIS]);
        out.extend_from_slice(&self.kind);
        for v in self.rupture_v13.iter().chain(&self.curve) {
            out.extend_from_slice(&v.to_le_bytes());
        }
        out
    }

    /// Reads [`Self::to_bytes`]; `None` unless the magic, the axes and the length are this
    /// build's (a table of another grid is refused, never misread), and unless a node is marked
    /// untraced exactly where its rupture gap is not positive.
    pub fn from_bytes(bytes: &[u8]) -> Option<Self> {
        let mut rest = bytes.strip_prefix(MAGIC)?;
        read_axes(&mut rest, &[W_AXIS, X_AXIS, THETA_AXIS, U_AXIS])?;
        let mut take = |n: usize| -> Option<&[u8]> {
            let (head, tail) = rest.split_at_checked(n)?;
            rest = tail;
            Some(head)
        };
        let kind = take(NODES)?.to_vec();
        let rupture_v13: Vec<f64> = read_f64s(take(8 * NODES)?).collect();
        let curve: Vec<f64> = read_f64s(take(8 * NODES * CURVE_LEN)?).collect();
        // A node is untraced exactly where its rupture gap is stored as 0 (the lookup reads
        // the rupture gaps only).
        let consistent = kind
            .iter()
            .zip(&rupture_v13)
            .all(|(k, r)| *k <= 2 && (*k == 0) != (*r > 0.0));
        (rest.is_empty() && consistent).then_some(Self {
            kind,
            rupture_v13,
            curve,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The angle axis ends where the map says its last node is, 80° is node 48, and the stencils
    /// of queries up to 80° are centred (just below 80°: nodes 45–50; at 80°: 46–51).
    #[test]
    fn the_angle_axis_reaches_beyond_80_degrees_with_centred_stencils() {
        use super::super::coords::SIGMA_NODE_MAX;
        assert!((THETA_AXIS.last() - SIGMA_NODE_MAX).abs() < 1e-15);
        assert_eq!(THETA_AXIS.node(48), 1.0);
        let (start, _) = THETA_AXIS.stencil::<6>(1.0 - 1e-12);
        assert_eq!((start, start + 5), (45, 50));
        let (start, _) = THETA_AXIS.stencil::<6>(1.0);
        assert_eq!((start, start + 5), (46, 51));
    }

    #[test]
    fn bytes_round_trip_and_other_grids_or_lengths_are_refused() {
        let mut nodes: Vec<Option<NodeValues>> = vec![None; NODES];
        nodes[5] = Some(NodeValues {
            rupture_v13: 1.25,
            ruptures_at_fold: false,
            curve: (0..CURVE_LEN).map(|k| k as f64 * 0.5).collect(),
        });
        let data = TableData::from_nodes(nodes);
        let bytes = data.to_bytes();
        assert_eq!(TableData::from_bytes(&bytes).as_ref(), Some(&data));
        assert!(TableData::from_bytes(&bytes[..bytes.len() - 1]).is_none());
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(TableData::from_bytes(&longer).is_none());
        let mut other = bytes.clone();
        other[8] = 12; // another w count
        assert!(TableData::from_bytes(&other).is_none());
        assert!(TableData::from_bytes(b"COHYLT00").is_none());
        // A node marked traced with no rupture gap, or untraced with one, is refused: the
        // lookup tells untraced nodes by their rupture gap alone.
        let mut untraced_gap = data.clone();
        untraced_gap.rupture_v13[6] = 0.5;
        assert!(TableData::from_bytes(&untraced_gap.to_bytes()).is_none());
        let mut traced_without = data;
        traced_without.rupture_v13[5] = 0.0;
        assert!(TableData::from_bytes(&traced_without.to_bytes()).is_none());
    }
}
