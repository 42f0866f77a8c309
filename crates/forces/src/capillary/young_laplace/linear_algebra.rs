//! The small 3×3 linear algebra of the corrector: solve, dot and cross products, Broyden update,
//! tangents; and the [`Linear`] models of the Newton solvers built on them.

use crate::numeric::newton::Linear;
use nalgebra::{Vector2, Vector3};

/// Solves a 3×3 system by Gaussian elimination with partial pivoting.
pub(crate) fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let mut m = [
        [a[0][0], a[0][1], a[0][2], b[0]],
        [a[1][0], a[1][1], a[1][2], b[1]],
        [a[2][0], a[2][1], a[2][2], b[2]],
    ];
    for col in 0..3 {
        let piv = (col..3).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if !(m[piv][col].abs() > 0.0) {
            return None;
        }
        m.swap(col, piv);
        for row in col + 1..3 {
            let f = m[row][col] / m[col][col];
            for k in col..4 {
                m[row][k] -= f * m[col][k];
            }
        }
    }
    let mut x = [0.0; 3];
    for row in (0..3).rev() {
        let mut s = m[row][3];
        for k in row + 1..3 {
            s -= m[row][k] * x[k];
        }
        x[row] = s / m[row][row];
    }
    x.iter().all(|v| v.is_finite()).then_some(x)
}

/// a · b (nalgebra; summed in order, as every caller's tolerances were measured with).
pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    Vector3::from(a).dot(&Vector3::from(b))
}

/// Broyden's rank-one update of a Jacobian `j` after a step `s` that changed the residuals by
/// `change`: j += (change − j s) sᵀ/(sᵀs) (nothing for a zero step).
pub(crate) fn broyden_update(j: &mut [[f64; 3]; 3], s: [f64; 3], change: [f64; 3]) {
    let ss = dot(s, s);
    if ss > 0.0 {
        for (row, dr) in j.iter_mut().zip(change) {
            let c = (dr - dot(*row, s)) / ss;
            for (a, sk) in row.iter_mut().zip(s) {
                *a += c * sk;
            }
        }
    }
}

/// Unit tangent of the curve f = 0 (cross product of the two gradient rows).
///
/// # Errors
/// Parallel (or vanishing) gradients: the curve has no tangent there (a singular point), an
/// error instead of a NaN direction.
pub(crate) fn tangent(j: &[[f64; 3]; 3]) -> crate::error::Result<[f64; 3]> {
    Vector3::from(raw_tangent(j))
        .try_normalize(0.0)
        .map(Into::into)
        .ok_or(crate::error::ForceError::NotConverged {
            what: "young-laplace continuation (no tangent: the gradients of f1 and f2 are parallel)",
            estimated_error: f64::INFINITY,
        })
}

/// a × b (nalgebra).
pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    Vector3::from(a).cross(&Vector3::from(b)).into()
}

/// The raw tangent ∇f₁ × ∇f₂ (not normalised).
pub(crate) fn raw_tangent(j: &[[f64; 3]; 3]) -> [f64; 3] {
    cross(j[0], j[1])
}

/// The corrector's 3 × 3 model: Gaussian elimination with partial pivoting and Broyden's update
/// (the kernels above; see [`crate::numeric::newton`] for why they are kept).
impl Linear<3> for [[f64; 3]; 3] {
    fn solve(&self, r: &Vector3<f64>) -> Option<Vector3<f64>> {
        solve3(*self, (*r).into()).map(Vector3::from)
    }
    fn update(&mut self, s: &Vector3<f64>, change: &Vector3<f64>) {
        broyden_update(self, (*s).into(), (*change).into());
    }
}

/// A 2 × 2 model: Cramer's rule (singular unless the determinant is finite and nonzero) and
/// Broyden's update, written as the branch-point solver has always computed them.
impl Linear<2> for [[f64; 2]; 2] {
    fn solve(&self, r: &Vector2<f64>) -> Option<Vector2<f64>> {
        let a = self;
        let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        (det.abs() > 0.0 && det.is_finite()).then(|| {
            Vector2::new(
                (r[0] * a[1][1] - r[1] * a[0][1]) / det,
                (a[0][0] * r[1] - a[1][0] * r[0]) / det,
            )
        })
    }
    fn update(&mut self, s: &Vector2<f64>, change: &Vector2<f64>) {
        // s = −(db, dq), the Newton step taken.
        let (db, dq) = (-s[0], -s[1]);
        let ss = db * db + dq * dq;
        for r in 0..2 {
            let c = (change[r] + self[r][0] * db + self[r][1] * dq) / ss;
            self[r][0] -= c * db;
            self[r][1] -= c * dq;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Parallel gradient rows have no tangent: an error, never a NaN direction.
    #[test]
    fn a_zero_tangent_is_an_error() {
        let parallel = [[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [0.0, 0.0, 1.0]];
        assert!(tangent(&parallel).is_err());
        let t = tangent(&[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]).unwrap();
        assert_eq!(t, [0.0, 0.0, 1.0]);
    }

    /// The 3 × 3 kernel against nalgebra's LU, and singular systems refused.
    #[test]
    fn solve3_agrees_with_nalgebra_and_refuses_singular_systems() {
        let a = [[4.0, -2.0, 1.0], [3.0, 6.0, -4.0], [2.0, 1.0, 8.0]];
        let b = [12.0, -25.0, 32.0];
        let x = solve3(a, b).unwrap();
        let m = nalgebra::Matrix3::from_row_slice(&a.concat());
        let y = m.lu().solve(&Vector3::from(b)).unwrap();
        for k in 0..3 {
            assert!((x[k] - y[k]).abs() < 1e-14 * y[k].abs().max(1.0));
        }
        assert!(solve3([[1.0, 2.0, 3.0], [2.0, 4.0, 6.0], [1.0, 0.0, 0.0]], b).is_none());
        assert!(
            <[[f64; 2]; 2] as Linear<2>>::solve(&[[1.0, 2.0], [2.0, 4.0]], &Vector2::new(1.0, 1.0))
                .is_none()
        );
    }
}
