//! Gauss–Legendre nodes and weights on [0, 1], computed once per order.
//!
//! # Formula
//! Nodes are the roots of P_n (Newton on the three-term recurrence from the Chebyshev guess
//! cos(π(i − 1/4)/(n + 1/2))), weights 2/((1 − x²)P_n′(x)²), mapped from [−1, 1] to [0, 1].
//! Exact for polynomials of degree ≤ 2n − 1.
//!
//! # References
//! G. H. Golub, J. H. Welsch, Math. Comp. 23 (1969) 221; A. Townsend, SIAM News 48 (2015).

use std::sync::OnceLock;

/// Nodes and weights of the n-point rule on [0, 1].
#[derive(Debug, Clone, PartialEq)]
pub struct GaussLegendre {
    /// Nodes in (0, 1), ascending.
    pub nodes: Vec<f64>,
    /// Weights, summing to 1.
    pub weights: Vec<f64>,
}

impl GaussLegendre {
    /// Computes the n-point rule (n ≥ 1).
    ///
    /// ```
    /// # use cohesion_forces::numeric::gauss_legendre::GaussLegendre;
    /// let g = GaussLegendre::new(5);
    /// let exact = 1.0 / 10.0; // ∫₀¹ x⁹ dx
    /// let q: f64 = g.nodes.iter().zip(&g.weights).map(|(x, w)| w * x.powi(9)).sum();
    /// assert!((q - exact).abs() < 1e-15);
    /// ```
    pub fn new(n: usize) -> Self {
        let n = n.max(1);
        let mut nodes = vec![0.0; n];
        let mut weights = vec![0.0; n];
        for i in 0..n.div_ceil(2) {
            let mut x = (core::f64::consts::PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 1.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let kf = k as f64;
                    let p2 = ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf;
                    p0 = p1;
                    p1 = p2;
                }
                let pn = if n == 1 { x } else { p1 };
                let pm = if n == 1 { 1.0 } else { p0 };
                dp = n as f64 * (x * pn - pm) / (x * x - 1.0);
                let dx = pn / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            let w = 2.0 / ((1.0 - x * x) * dp * dp);
            // x is the i-th largest root: map to [0, 1].
            nodes[n - 1 - i] = 0.5 * (1.0 + x);
            nodes[i] = 0.5 * (1.0 - x);
            weights[n - 1 - i] = 0.5 * w;
            weights[i] = 0.5 * w;
        }
        Self { nodes, weights }
    }

    /// The cached 10-point rule.
    pub fn order_10() -> &'static Self {
        static RULE: OnceLock<GaussLegendre> = OnceLock::new();
        RULE.get_or_init(|| Self::new(10))
    }

    /// The cached 20-point rule (the exact bridge solvers' default: their integrands are smooth
    /// after the sinh²/sin² substitution, and 20 points agree with 128 to the solvers' own
    /// convergence tolerance).
    pub fn order_20() -> &'static Self {
        static RULE: OnceLock<GaussLegendre> = OnceLock::new();
        RULE.get_or_init(|| Self::new(20))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_to_degree_2n_minus_1() {
        for n in [1usize, 2, 7, 64, 128] {
            let g = GaussLegendre::new(n);
            assert!((g.weights.iter().sum::<f64>() - 1.0).abs() < 1e-14);
            let k = (2 * n - 1).min(60) as i32;
            let q: f64 = g
                .nodes
                .iter()
                .zip(&g.weights)
                .map(|(x, w)| w * x.powi(k))
                .sum();
            assert!((q * (k as f64 + 1.0) - 1.0).abs() < 1e-13, "n {n}: {q}");
        }
    }
}
