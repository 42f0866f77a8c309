//! The small 3×3 linear algebra of the corrector: solve, dot and cross products, Broyden update, tangents.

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

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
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
pub(crate) fn tangent(j: &[[f64; 3]; 3]) -> [f64; 3] {
    let t = raw_tangent(j);
    let n = dot(t, t).sqrt();
    [t[0] / n, t[1] / n, t[2] / n]
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// The raw tangent ∇f₁ × ∇f₂ (not normalised).
pub(crate) fn raw_tangent(j: &[[f64; 3]; 3]) -> [f64; 3] {
    cross(j[0], j[1])
}
