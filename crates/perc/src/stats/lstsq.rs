//! Weighted linear least squares by column-pivoted QR (faer): coefficients, their covariance,
//! the residual degrees of freedom, and the numerical rank read off R.

use faer::linalg::solvers::SolveLstsq;
use faer::{Mat, Par};

/// The solution of a weighted linear least-squares problem.
#[derive(Debug, Clone, PartialEq)]
pub struct LeastSquares {
    /// β minimising Σ wᵢ(yᵢ − Σⱼ Xᵢⱼβⱼ)².
    pub coefficients: Vec<f64>,
    /// Covariance s²(XᵀWX)⁻¹ of β, row-major n × n (zero when there are no residual degrees of
    /// freedom).
    pub covariance: Vec<Vec<f64>>,
    /// Weighted residual sum of squares Σ wᵢrᵢ².
    pub residual_sum_of_squares: f64,
    /// m − n.
    pub degrees_of_freedom: usize,
    /// Residuals yᵢ − ŷᵢ (unweighted), in row order.
    pub residuals: Vec<f64>,
}

impl LeastSquares {
    /// Standard error of coefficient `j`.
    pub fn standard_error(&self, j: usize) -> f64 {
        self.covariance[j][j].max(0.0).sqrt()
    }
}

/// Why a design matrix cannot be solved.
#[derive(Debug, Clone, PartialEq)]
pub enum Rank {
    /// Fewer rows than columns.
    TooFewRows {
        /// Rows m.
        rows: usize,
        /// Columns n.
        columns: usize,
    },
    /// Column `column` (index into the design) is, to working precision, a combination of the
    /// others: |R_kk| ≤ tolerance·|R_00| at its pivot step.
    Deficient {
        /// The first column the pivoting left without a direction of its own.
        column: usize,
        /// The numerical rank.
        rank: usize,
    },
    /// A non-finite entry in the design, the data or the weights.
    NotFinite,
}

/// Relative size of a pivot of R below which its column counts as dependent: a column whose
/// own direction is below 1e-10 of the largest is determined only by noise at 1e-16 data.
const RANK_TOLERANCE: f64 = 1e-10;

/// Solves min Σ wᵢ(yᵢ − (Xβ)ᵢ)² for β, with covariance s²(XᵀWX)⁻¹, s² = Σwᵢrᵢ²/(m − n).
///
/// # Formula
/// With the columns of √W X scaled to unit norm by D, √W X D = Q R Pᵀ (column-pivoted QR),
/// β = D P R⁻¹ Qᵀ √W y and (XᵀWX)⁻¹ = D P R⁻¹R⁻ᵀ Pᵀ D. The rank is the number of pivots with
/// |R_kk| > 1e-10 |R_00|: a column whose direction differs from the span of the others by less
/// than 1e-10 rad counts as dependent.
///
/// # Errors
/// [`Rank`]: fewer rows than columns, a rank-deficient design (naming the first dependent
/// column), or a non-finite input.
///
/// # References
/// G. H. Golub, C. F. Van Loan, *Matrix Computations* (4th ed.), §5.4.1 (QR with column
/// pivoting) and §5.3 (the least-squares covariance).
///
/// ```
/// # use cohesion_perc::stats::lstsq;
/// // y = 2 + 3x exactly.
/// let x = [[1.0, 0.0], [1.0, 1.0], [1.0, 2.0], [1.0, 3.0]];
/// let rows: Vec<&[f64]> = x.iter().map(|r| r.as_slice()).collect();
/// let fit = lstsq(&rows, &[2.0, 5.0, 8.0, 11.0], None).unwrap();
/// assert!((fit.coefficients[0] - 2.0).abs() < 1e-14 && (fit.coefficients[1] - 3.0).abs() < 1e-14);
/// assert_eq!(fit.degrees_of_freedom, 2);
/// ```
pub fn lstsq(rows: &[&[f64]], y: &[f64], weights: Option<&[f64]>) -> Result<LeastSquares, Rank> {
    let norm = checked_column_norms(rows, y, weights)?;
    let (m, n) = (rows.len(), norm.len());
    let w = |i: usize| weights.map_or(1.0, |w| w[i]);
    let a = Mat::from_fn(m, n, |i, j| w(i).sqrt() * rows[i][j] / norm[j]);
    let b = Mat::from_fn(m, 1, |i, _| w(i).sqrt() * y[i]);
    let qr = a.col_piv_qr();
    let r = qr.thin_R();
    let (forward, _) = qr.P().arrays();
    let r00 = r[(0, 0)].abs();
    if let Some(k) = (0..n).find(|&k| !(r[(k, k)].abs() > RANK_TOLERANCE * r00)) {
        return Err(Rank::Deficient {
            column: forward[k],
            rank: k,
        });
    }
    let beta = qr.solve_lstsq(&b);
    let coefficients: Vec<f64> = (0..n).map(|j| beta[(j, 0)] / norm[j]).collect();
    let residuals: Vec<f64> = (0..m)
        .map(|i| y[i] - (0..n).map(|j| rows[i][j] * coefficients[j]).sum::<f64>())
        .collect();
    let residual_sum_of_squares: f64 = residuals
        .iter()
        .enumerate()
        .map(|(i, r)| w(i) * r * r)
        .sum();
    let dof = m - n;
    let s2 = if dof > 0 {
        residual_sum_of_squares / dof as f64
    } else {
        0.0
    };
    let covariance = covariance(r.get(..n, ..n), forward, &norm, s2);
    if !coefficients
        .iter()
        .chain(covariance.iter().flatten())
        .all(|v| v.is_finite())
    {
        return Err(Rank::NotFinite);
    }
    Ok(LeastSquares {
        coefficients,
        covariance,
        residual_sum_of_squares,
        degrees_of_freedom: dof,
        residuals,
    })
}

/// The weighted norms of the design's columns (1 for a zero column), after checking the shapes
/// and that every input is finite.
fn checked_column_norms(
    rows: &[&[f64]],
    y: &[f64],
    weights: Option<&[f64]>,
) -> Result<Vec<f64>, Rank> {
    let m = rows.len();
    let n = rows.first().map_or(0, |r| r.len());
    if m < n || n == 0 || y.len() != m || rows.iter().any(|r| r.len() != n) {
        return Err(Rank::TooFewRows {
            rows: m,
            columns: n,
        });
    }
    let w = |i: usize| weights.map_or(1.0, |w| w[i]);
    if weights.is_some_and(|w| w.len() != m || w.iter().any(|v| !(v.is_finite() && *v >= 0.0)))
        || rows
            .iter()
            .flat_map(|r| r.iter())
            .chain(y)
            .any(|v| !v.is_finite())
    {
        return Err(Rank::NotFinite);
    }
    // Columns scaled to unit norm first: the rank test then compares directions, not units
    // (a column in N beside one in N/m), and the scaling is undone on β and its covariance.
    let norm: Vec<f64> = (0..n)
        .map(|j| {
            (0..m)
                .map(|i| w(i) * rows[i][j] * rows[i][j])
                .sum::<f64>()
                .sqrt()
        })
        .collect();
    if norm.iter().any(|v| !v.is_finite()) {
        return Err(Rank::NotFinite);
    }
    // A zero column stays zero (its pivot is 0: deficient below).
    let norm: Vec<f64> = norm
        .into_iter()
        .map(|v| if v > 0.0 { v } else { 1.0 })
        .collect();
    Ok(norm)
}

/// s²(XᵀWX)⁻¹ from the pivoted R of the scaled design: D P R⁻¹R⁻ᵀ Pᵀ D, row-major.
fn covariance(r: faer::MatRef<'_, f64>, forward: &[usize], norm: &[f64], s2: f64) -> Vec<Vec<f64>> {
    let n = norm.len();
    // R⁻¹ by back substitution against the identity; (XᵀWX)⁻¹ = P R⁻¹R⁻ᵀ Pᵀ.
    let mut r_inv = Mat::<f64>::identity(n, n);
    faer::linalg::triangular_solve::solve_upper_triangular_in_place(r, r_inv.as_mut(), Par::Seq);
    let pivoted = &r_inv * r_inv.transpose();
    let mut covariance = vec![vec![0.0; n]; n];
    for a in 0..n {
        for b in 0..n {
            let (i, j) = (forward[a], forward[b]);
            covariance[i][j] = s2 * pivoted[(a, b)] / (norm[i] * norm[j]);
        }
    }
    covariance
}

#[cfg(test)]
mod tests {
    use super::*;

    fn as_rows(x: &[Vec<f64>]) -> Vec<&[f64]> {
        x.iter().map(|r| r.as_slice()).collect()
    }

    /// Against the normal equations solved independently (Cramer's rule on XᵀWX, 2 × 2).
    #[test]
    fn matches_the_normal_equations_and_their_inverse() {
        let x: Vec<Vec<f64>> = (0..7).map(|i| vec![1.0, (i as f64).powf(1.3)]).collect();
        let y: Vec<f64> = (0..7)
            .map(|i| 0.5 + 1.7 * (i as f64).powf(1.3) + 0.01 * ((i * 7 % 5) as f64 - 2.0))
            .collect();
        let w: Vec<f64> = (0..7).map(|i| 1.0 + 0.1 * i as f64).collect();
        let fit = lstsq(&as_rows(&x), &y, Some(&w)).unwrap();
        let (mut s00, mut s01, mut s11, mut t0, mut t1) = (0.0, 0.0, 0.0, 0.0, 0.0);
        for i in 0..7 {
            s00 += w[i] * x[i][0] * x[i][0];
            s01 += w[i] * x[i][0] * x[i][1];
            s11 += w[i] * x[i][1] * x[i][1];
            t0 += w[i] * x[i][0] * y[i];
            t1 += w[i] * x[i][1] * y[i];
        }
        let det = s00 * s11 - s01 * s01;
        let beta = [(s11 * t0 - s01 * t1) / det, (s00 * t1 - s01 * t0) / det];
        for j in 0..2 {
            assert!(
                (fit.coefficients[j] / beta[j] - 1.0).abs() < 1e-12,
                "{fit:?}"
            );
        }
        let s2 = fit.residual_sum_of_squares / 5.0;
        let inv = [[s11 / det, -s01 / det], [-s01 / det, s00 / det]];
        for a in 0..2 {
            for b in 0..2 {
                assert!((fit.covariance[a][b] / (s2 * inv[a][b]) - 1.0).abs() < 1e-10);
            }
        }
    }

    #[test]
    fn dependent_columns_and_short_designs_are_named() {
        // Third column = 2 × first: pivoting leaves one of the two without a direction.
        let x: Vec<Vec<f64>> = (0..5).map(|i| vec![1.0, i as f64, 2.0]).collect();
        let y = [1.0, 2.0, 3.0, 4.0, 5.0];
        match lstsq(&as_rows(&x), &y, None) {
            Err(Rank::Deficient { column, rank: 2 }) => assert!(column == 0 || column == 2),
            other => panic!("{other:?}"),
        }
        let x = vec![vec![1.0, 2.0]];
        assert_eq!(
            lstsq(&as_rows(&x), &[1.0], None),
            Err(Rank::TooFewRows {
                rows: 1,
                columns: 2
            })
        );
        let x = vec![vec![1.0], vec![f64::NAN]];
        assert_eq!(lstsq(&as_rows(&x), &[1.0, 2.0], None), Err(Rank::NotFinite));
    }

    /// A zero column is rank-deficient, never a NaN coefficient.
    #[test]
    fn a_zero_column_is_deficient() {
        let x: Vec<Vec<f64>> = (0..4).map(|i| vec![i as f64 + 1.0, 0.0]).collect();
        assert!(matches!(
            lstsq(&as_rows(&x), &[1.0, 2.0, 3.0, 4.0], None),
            Err(Rank::Deficient { column: 1, rank: 1 })
        ));
    }
}
