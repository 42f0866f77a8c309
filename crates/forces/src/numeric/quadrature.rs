//! Adaptive Gauss–Kronrod quadrature (7-point Gauss, 15-point Kronrod).
//!
//! # Formula
//! On each interval the 15-point Kronrod rule K₁₅ gives the estimate and |K₁₅ − G₇| the error;
//! the interval with the largest error is bisected until the summed error is below
//! `max(abs_tol, rel_tol·|I|)`. Exact for polynomials of degree ≤ 22 on each piece.
//!
//! # References
//! R. Piessens, E. de Doncker-Kapenga, C. Überhuber, D. Kahaner, *QUADPACK* (Springer, 1983),
//! routine QK15 (nodes and weights).

use crate::error::{ForceError, Result};

const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// Result of an adaptive quadrature.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quadrature {
    /// The integral estimate.
    pub value: f64,
    /// The estimated absolute error.
    pub abs_error: f64,
    /// Number of integrand evaluations.
    pub evaluations: usize,
}

fn kronrod15(f: &mut impl FnMut(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let centre = 0.5 * (a + b);
    let half = 0.5 * (b - a);
    let fc = f(centre);
    let mut kronrod = fc * WGK[7];
    let mut gauss = fc * WG[3];
    for (j, (&x, &w)) in XGK.iter().zip(WGK.iter()).take(7).enumerate() {
        let dx = half * x;
        let sum = f(centre - dx) + f(centre + dx);
        kronrod += w * sum;
        if j % 2 == 1 {
            gauss += WG[j / 2] * sum;
        }
    }
    (kronrod * half, ((kronrod - gauss) * half).abs())
}

/// Integrates `f` over `[a, b]` adaptively to `max(abs_tol, rel_tol·|I|)`.
///
/// ```
/// # use cohesion_forces::numeric::quadrature::integrate;
/// let q = integrate("sqrt", |x: f64| x.sqrt(), 0.0, 1.0, 0.0, 1e-12).unwrap();
/// assert!((q.value - 2.0 / 3.0).abs() < 1e-12);
/// ```
pub fn integrate(
    what: &'static str,
    mut f: impl FnMut(f64) -> f64,
    a: f64,
    b: f64,
    abs_tol: f64,
    rel_tol: f64,
) -> Result<Quadrature> {
    if a == b {
        return Ok(Quadrature {
            value: 0.0,
            abs_error: 0.0,
            evaluations: 0,
        });
    }
    const MAX_INTERVALS: usize = 2000;
    let mut pieces: Vec<(f64, f64, f64, f64)> = Vec::with_capacity(32);
    let (v, e) = kronrod15(&mut f, a, b);
    pieces.push((a, b, v, e));
    let mut total = v;
    let mut error = e;
    let mut evaluations = 15;
    loop {
        if !(total.is_finite() && error.is_finite()) {
            return Err(ForceError::NotConverged {
                what,
                estimated_error: error,
            });
        }
        if error <= abs_tol.max(rel_tol * total.abs()) {
            break;
        }
        if pieces.len() >= MAX_INTERVALS {
            return Err(ForceError::NotConverged {
                what,
                estimated_error: error,
            });
        }
        let (worst, _) =
            pieces.iter().enumerate().fold(
                (0, -1.0),
                |(bi, be), (i, p)| {
                    if p.3 > be { (i, p.3) } else { (bi, be) }
                },
            );
        let (lo, hi, v, e) = pieces.swap_remove(worst);
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            // The interval cannot be split further in f64: accept what we have.
            pieces.push((lo, hi, v, e));
            break;
        }
        let (v1, e1) = kronrod15(&mut f, lo, mid);
        let (v2, e2) = kronrod15(&mut f, mid, hi);
        evaluations += 30;
        pieces.push((lo, mid, v1, e1));
        pieces.push((mid, hi, v2, e2));
        total = pieces.iter().map(|p| p.2).sum();
        error = pieces.iter().map(|p| p.3).sum();
    }
    Ok(Quadrature {
        value: total,
        abs_error: error,
        evaluations,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kronrod_rule_is_exact_to_degree_22_and_gauss_to_13() {
        for k in 0..=22 {
            let mut f = |x: f64| x.powi(k);
            let (v, _) = kronrod15(&mut f, -1.0, 1.0);
            let exact = if k % 2 == 0 {
                2.0 / (k as f64 + 1.0)
            } else {
                0.0
            };
            assert!((v - exact).abs() < 2e-15, "degree {k}: {v} vs {exact}");
        }
        // The error estimate |K15 - G7| vanishes for polynomials G7 integrates exactly.
        for k in 0..=13 {
            let mut f = |x: f64| x.powi(k);
            let (_, e) = kronrod15(&mut f, -1.0, 1.0);
            assert!(e < 2e-15, "degree {k}: {e}");
        }
        let mut f = |x: f64| x.powi(14);
        assert!(kronrod15(&mut f, -1.0, 1.0).1 > 1e-6);
    }

    #[test]
    fn adapts_to_an_endpoint_singularity() {
        let q = integrate("1/sqrt", |x: f64| 1.0 / x.sqrt(), 0.0, 1.0, 0.0, 1e-10).unwrap();
        assert!((q.value - 2.0).abs() < 1e-9, "{q:?}");
    }
}
