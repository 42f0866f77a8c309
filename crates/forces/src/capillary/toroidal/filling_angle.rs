//! The filling angle of a toroidal bridge of given volume: V(β) = V at fixed gap.
//!
//! One scalar equation, solved by Newton's method on ln V(β) = ln V from a closed-form start,
//! kept inside a bracket that bisection falls back on. On the log the step is nearly exact for
//! V ∝ βⁿ whatever n (the small bridge has n = 4 at contact and 2 at a wide gap): from the start
//! three to five volumes are evaluated (measured over 3 000 random bridges, V/R³ 1e-9…1e-1,
//! θ 0…85°, gaps to Lian's rupture distance).
//!
//! At a gap V(β) first falls, from the shape whose meridian touches the axis, then rises to the
//! cylinder of β + θ = 90°; the root taken is the one on the rising side, as a scan from small
//! β upwards finds it: a point where V′ ≤ 0 (or no shape exists) lies below it.

use super::meridian::{Frame, Meridian};
use crate::error::{ForceError, Result};

/// Volumes evaluated at most (bisection alone needs ~50 to reach rounding).
const MAX_EVALUATIONS: usize = 100;

/// The filling angle's first guess: the small-bridge volume V ≈ πx²(H + x²/(2R)) (spheres,
/// R the harmonic radius) or πx²(H + x²/(4R)) (plane), x = Rβ, solved for x² without
/// cancellation. Within ~20 % of the root for θ up to 70° (the meniscus's curvature is left out).
fn first_guess(frame: &Frame, volume_m3: f64) -> f64 {
    let r = frame.radius_m;
    let k = if frame.plane { 0.25 } else { 0.5 };
    let separation = if frame.plane {
        frame.gap_share_m
    } else {
        2.0 * frame.gap_share_m
    };
    let v = volume_m3 / (core::f64::consts::PI * r * r * r);
    let hb = separation / r;
    // k x̄⁴ + H̄ x̄² = v̄.
    let x2 = 2.0 * v / (hb + (hb * hb + 4.0 * k * v).sqrt());
    x2.sqrt()
}

/// Converged once a step is at rounding, or (quadratic convergence) once the step after this
/// one, predicted as |s|³/|s_prev|², is, or the steps stop shrinking near rounding (the volume's
/// own rounding: the caps are subtracted from the body).
fn converged(step: f64, previous: f64, beta: f64) -> bool {
    step <= 1e-15 * beta
        || (step < 1e-7 * beta && step * step * step <= 1e-15 * beta * previous * previous)
        || (step < 1e-10 * beta && step >= 0.5 * previous)
}

/// ln(v/w); near 1 by the series of ln(1 + t) (error t⁶/6 < 2e-13 relative at |t| = 1e-2, and
/// the last steps, |t| < 1e-8, exact), which spares a logarithm in the last iterations.
fn ln_ratio(v: f64, w: f64) -> f64 {
    let t = (v - w) / w;
    if t.abs() < 1e-2 {
        t * (1.0 - t * (0.5 - t * (1.0 / 3.0 - t * (0.25 - 0.2 * t))))
    } else {
        (v / w).ln()
    }
}

fn no_bridge() -> ForceError {
    ForceError::OutsideDomain {
        model: "toroidal",
        reason: "no toroidal bridge holds this volume at this gap".into(),
    }
}

/// β (rad) and its meridian for a bridge of `volume_m3` (> 0) in `frame`.
///
/// # Errors
/// [`ForceError::OutsideDomain`] when no toroidal shape at this gap holds the volume (it is
/// larger than the cylinder's, or smaller than the shape whose meridian touches the axis).
pub(super) fn filling_angle(frame: &Frame, volume_m3: f64) -> Result<(f64, Meridian)> {
    let upper = frame.complement_rad * (1.0 - 1e-9);
    if !(upper > 0.0) {
        return Err(no_bridge());
    }
    let (mut lo, mut hi) = (0.0, upper);
    // Whether hi holds a shape at least as large as the volume (else only the bound).
    let mut hi_holds = false;
    let mut beta = first_guess(frame, volume_m3).min(0.5 * upper);
    let mut previous = f64::INFINITY;
    for _ in 0..MAX_EVALUATIONS {
        let Ok(m) = frame.at(beta) else {
            lo = beta;
            beta = bisect(frame, volume_m3, lo, &mut hi, &mut hi_holds)?;
            continue;
        };
        let (v, slope) = (m.volume_m3, m.slope_m3);
        let rising = slope > 0.0;
        if v < volume_m3 || !rising {
            lo = beta;
        } else {
            hi = beta;
            hi_holds = true;
        }
        if v == volume_m3 && rising {
            return Ok((beta, m));
        }
        let step = if v > 0.0 && rising {
            -ln_ratio(v, volume_m3) * v / slope
        } else {
            -(v - volume_m3) / slope
        };
        let size = step.abs();
        if rising && converged(size, previous, beta) {
            return Ok((beta + step, m.moved(step)));
        }
        previous = size;
        let next = beta + step;
        beta = if rising && next >= lo && next <= hi {
            next
        } else {
            bisect(frame, volume_m3, lo, &mut hi, &mut hi_holds)?
        };
    }
    Err(no_bridge())
}

/// The midpoint of [lo, hi]; before the first bisection towards an upper bound that has not
/// been shown to hold the volume, the cylinder's end is checked once (no root if it is too
/// small); an empty bracket ends the search.
fn bisect(
    frame: &Frame,
    volume_m3: f64,
    lo: f64,
    hi: &mut f64,
    hi_holds: &mut bool,
) -> Result<f64> {
    if !*hi_holds {
        let top = frame.at(*hi).map_err(|_| no_bridge())?;
        if top.volume_m3 < volume_m3 {
            return Err(no_bridge());
        }
        *hi_holds = true;
    }
    if *hi - lo <= 4.0 * f64::EPSILON * *hi {
        return Err(no_bridge());
    }
    Ok(0.5 * (lo + *hi))
}
