//! The table's axes and their Lagrange stencils.
//!
//! # Formula
//! On a uniform axis x_k = x₀ + kΔ (k = 0 … n − 1), the N-point Lagrange interpolant at x uses
//! the nodes i₀ … i₀ + N − 1 with i₀ = clamp(⌊t⌋ − N/2 + 1, 0, n − N), t = (x − x₀)/Δ, and the
//! weights ℓ_j(s) = Π_{m≠j} (s − m)/(j − m) with s = t − i₀. The weights sum to 1 and are exact
//! at the nodes (ℓ_j(k) = δ_jk), so a query on a node returns that node's value bit for bit.
//! Away from the edges the stencil is centred on the query; at an edge it is one-sided.
//!
//! Error of the interpolant: |f − p| ≤ |Π(s − m)| Δᴺ max|f⁽ᴺ⁾| / N!, with |Π(s − m)| ≤ 9/16
//! (N = 4, centred) and 3.6 (N = 6, centred); the bounds the table serves with are measured, not
//! taken from this formula (see [`super::bounds`]).

/// A uniform axis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// First node.
    pub first: f64,
    /// Spacing of the nodes.
    pub step: f64,
    /// Number of nodes.
    pub count: usize,
}

impl Axis {
    /// The k-th node.
    pub fn node(&self, k: usize) -> f64 {
        self.first + self.step * k as f64
    }

    /// The last node.
    pub fn last(&self) -> f64 {
        self.node(self.count - 1)
    }

    /// Whether x lies on the axis (between its first and last node, both included).
    pub fn covers(&self, x: f64) -> bool {
        x >= self.first && x <= self.last()
    }

    /// The N-point stencil of x: its first node and the N weights. The caller checks
    /// [`Self::covers`]; a query outside extrapolates.
    #[inline]
    pub fn stencil<const N: usize>(&self, x: f64) -> (usize, [f64; N]) {
        let t = (x - self.first) / self.step;
        let below = t.floor() as isize - (N as isize / 2 - 1);
        let start = below.clamp(0, (self.count - N) as isize) as usize;
        (start, lagrange_weights::<N>(t - start as f64))
    }
}

/// Writes the axes as the table files head them: count as u32, first and step as f64
/// (little-endian).
pub fn write_axes(out: &mut Vec<u8>, axes: &[Axis]) {
    for axis in axes {
        out.extend_from_slice(&(axis.count as u32).to_le_bytes());
        out.extend_from_slice(&axis.first.to_le_bytes());
        out.extend_from_slice(&axis.step.to_le_bytes());
    }
}

/// Reads [`write_axes`] from the front of `rest`, advancing it; `None` unless every axis is the
/// one expected (a file of another grid is refused, never misread).
pub fn read_axes(rest: &mut &[u8], axes: &[Axis]) -> Option<()> {
    for axis in axes {
        let (head, tail) = rest.split_at_checked(20)?;
        *rest = tail;
        let count = u32::from_le_bytes(head[..4].try_into().ok()?);
        let first = f64::from_le_bytes(head[4..12].try_into().ok()?);
        let step = f64::from_le_bytes(head[12..].try_into().ok()?);
        if count as usize != axis.count || first != axis.first || step != axis.step {
            return None;
        }
    }
    Some(())
}

/// Little-endian f64 values of `bytes` (whole values only; the caller checks the length).
pub fn read_f64s(bytes: &[u8]) -> impl Iterator<Item = f64> + '_ {
    bytes.chunks_exact(8).map(|c| {
        let mut b = [0u8; 8];
        b.copy_from_slice(c);
        f64::from_le_bytes(b)
    })
}

/// The weights ℓ_j(s) of the N-point Lagrange interpolant on the nodes 0 … N − 1.
///
/// Hand-written (not a library routine): the products are formed as prefix and suffix products
/// of (s − m), N multiplications each, over a fixed array the compiler unrolls; this is the inner
/// loop of every table evaluation.
#[inline]
pub fn lagrange_weights<const N: usize>(s: f64) -> [f64; N] {
    let mut prefix = [1.0; N];
    let mut suffix = [1.0; N];
    for j in 1..N {
        prefix[j] = prefix[j - 1] * (s - (j - 1) as f64);
        suffix[N - 1 - j] = suffix[N - j] * (s - (N - j) as f64);
    }
    let mut w = [0.0; N];
    for j in 0..N {
        w[j] = prefix[j] * suffix[j] * inverse_denominator::<N>(j);
    }
    w
}

/// 1 / Π_{m≠j} (j − m) = (−1)^(N−1−j) / (j! (N−1−j)!).
#[inline]
fn inverse_denominator<const N: usize>(j: usize) -> f64 {
    let mut d = 1.0;
    for m in 0..N {
        if m != j {
            d *= j as f64 - m as f64;
        }
    }
    1.0 / d
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn weights_are_exact_at_nodes_and_reproduce_polynomials() {
        for k in 0..4 {
            let w = lagrange_weights::<4>(k as f64);
            for (j, wj) in w.iter().enumerate() {
                assert_eq!(*wj, if j == k { 1.0 } else { 0.0 });
            }
        }
        // A cubic is reproduced to round-off, a quintic by six points.
        let cubic = |x: f64| 2.0 - x + 0.5 * x * x - 0.25 * x * x * x;
        let quintic = |x: f64| cubic(x) + 0.1 * x.powi(4) - 0.01 * x.powi(5);
        for s in [0.1, 1.37, 2.5, 2.99] {
            let w = lagrange_weights::<4>(s);
            let p: f64 = (0..4).map(|j| w[j] * cubic(j as f64)).sum();
            assert!((p - cubic(s)).abs() < 1e-13, "{p} {}", cubic(s));
            let w = lagrange_weights::<6>(s + 1.0);
            let p: f64 = (0..6).map(|j| w[j] * quintic(j as f64)).sum();
            assert!((p - quintic(s + 1.0)).abs() < 1e-12);
        }
    }

    #[test]
    fn stencils_are_centred_inside_and_one_sided_at_the_edges() {
        let axis = Axis {
            first: -9.0,
            step: 0.25,
            count: 33,
        };
        assert_eq!(axis.last(), -1.0);
        assert_eq!(axis.stencil::<4>(-9.0).0, 0);
        assert_eq!(axis.stencil::<4>(-8.9).0, 0);
        assert_eq!(axis.stencil::<4>(-5.1).0, 14);
        assert_eq!(axis.stencil::<4>(-1.0).0, 29);
        assert_eq!(axis.stencil::<6>(-5.1).0, 13);
        let (start, w) = axis.stencil::<4>(axis.node(17));
        assert_eq!(w[17 - start], 1.0);
        assert!(axis.covers(-1.0) && !axis.covers(-0.99) && !axis.covers(-9.01));
    }
}
