//! Bracketed root finding (Brent's method).
//!
//! Brent's method keeps a bracket `[a, b]` with a sign change and takes inverse-quadratic or
//! secant steps when they stay inside it, falling back to bisection otherwise, so it converges
//! whenever a sign change is given and superlinearly for smooth functions.
//!
//! Reference: R. P. Brent, *Algorithms for Minimization without Derivatives*, ch. 4 (1973).

use crate::error::{ForceError, Result};

/// Finds `x` in `[lower, upper]` with `f(x) = 0` to within `x_tolerance` (absolute) plus
/// 4·ε·|x|.
///
/// `f(lower)` and `f(upper)` must have opposite signs (or one of them be zero); otherwise
/// [`ForceError::NoRoot`] names `what`.
///
/// ```
/// # use cohesion_forces::numeric::root::find_root_brent;
/// let x = find_root_brent("x^2 - 2", |x| x * x - 2.0, 0.0, 2.0, 1e-15).unwrap();
/// assert!((x - 2f64.sqrt()).abs() < 1e-14);
/// ```
pub fn find_root_brent(
    what: &'static str,
    mut f: impl FnMut(f64) -> f64,
    lower: f64,
    upper: f64,
    x_tolerance: f64,
) -> Result<f64> {
    let (mut a, mut b) = (lower, upper);
    let (mut fa, mut fb) = (f(a), f(b));
    if fa == 0.0 {
        return Ok(a);
    }
    if fb == 0.0 {
        return Ok(b);
    }
    if !(fa.is_finite() && fb.is_finite()) || fa.signum() == fb.signum() {
        return Err(ForceError::NoRoot { what, lower, upper });
    }
    let (mut c, mut fc) = (a, fa);
    let mut d = b - a;
    let mut e = d;
    for _ in 0..200 {
        if fb.signum() == fc.signum() {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol = 2.0 * f64::EPSILON * b.abs() + 0.5 * x_tolerance;
        let m = 0.5 * (c - b);
        if m.abs() <= tol || fb == 0.0 {
            return Ok(b);
        }
        let interpolated = if e.abs() >= tol && fa.abs() > fb.abs() {
            interpolated_step([a, b, c], [fa, fb, fc], m, tol, e)
        } else {
            None
        };
        match interpolated {
            Some(step) => {
                e = d;
                d = step;
            }
            None => {
                d = m;
                e = m;
            }
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol { d } else { tol.copysign(m) };
        fb = f(b);
        if !fb.is_finite() {
            return Err(ForceError::NoRoot { what, lower, upper });
        }
    }
    Err(ForceError::NotConverged {
        what,
        estimated_error: (c - b).abs(),
    })
}

/// Brent's inverse-quadratic (or secant, when `a == c`) step from `b`, if it stays well inside
/// the bracket and shrinks faster than the step before last (`e`); `None` asks for bisection.
fn interpolated_step(
    [a, b, c]: [f64; 3],
    [fa, fb, fc]: [f64; 3],
    m: f64,
    tol: f64,
    e: f64,
) -> Option<f64> {
    let s = fb / fa;
    let (mut p, mut q);
    if a == c {
        p = 2.0 * m * s;
        q = 1.0 - s;
    } else {
        let qa = fa / fc;
        let r = fb / fc;
        p = s * (2.0 * m * qa * (qa - r) - (b - a) * (r - 1.0));
        q = (qa - 1.0) * (r - 1.0) * (s - 1.0);
    }
    if p > 0.0 {
        q = -q;
    } else {
        p = -p;
    }
    (2.0 * p < (3.0 * m * q - (tol * q).abs()).min((e * q).abs())).then(|| p / q)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_roots_of_awkward_functions() {
        let x = find_root_brent("cubic", |x| (x - 1.0).powi(3), 0.0, 3.0, 1e-14).unwrap();
        assert!((x - 1.0).abs() < 1e-4, "{x}");
        let x = find_root_brent("cos", f64::cos, 1.0, 2.0, 0.0).unwrap();
        assert!((x - core::f64::consts::FRAC_PI_2).abs() < 1e-15);
        let x = find_root_brent(
            "step",
            |x| if x < 0.3 { -1.0 } else { 1.0 },
            0.0,
            1.0,
            1e-12,
        )
        .unwrap();
        assert!((x - 0.3).abs() < 1e-11);
    }

    #[test]
    fn rejects_a_bracket_without_sign_change() {
        let e = find_root_brent("x^2+1", |x| x * x + 1.0, -1.0, 1.0, 1e-12).unwrap_err();
        assert!(matches!(e, ForceError::NoRoot { .. }));
    }
}
