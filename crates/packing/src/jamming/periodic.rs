//! Periodic geometry of the cubic box: minimum image and wrapping.

/// Minimum image of a separation |d| < l on a cube of edge `l` (centres are kept in [0, l)).
#[inline]
pub(crate) fn wrap(d: f64, l: f64) -> f64 {
    if d > 0.5 * l {
        d - l
    } else if d < -0.5 * l {
        d + l
    } else {
        d
    }
}

/// Puts a coordinate back into [0, l) after a move shorter than l.
#[inline]
pub(crate) fn into_box(x: f64, l: f64) -> f64 {
    if x >= l {
        x - l
    } else if x < 0.0 {
        x + l
    } else {
        x
    }
}
