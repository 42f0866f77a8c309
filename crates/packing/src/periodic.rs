//! Periodic geometry, written once: minimum image and wrapping on a periodic axis of edge `l`,
//! and the branch vector between two spheres of a packing.
//!
//! # Formula
//! Minimum image d′ = d − l·round(d/l) ∈ [−l/2, l/2]; wrapping x′ = x_lo + (x − x_lo) mod l. The
//! generator's hot loops use the branch forms [`near_image`] and [`into_box`], exact for
//! |d| < l and for moves shorter than l.

use crate::io::Packing;

/// Minimum image of a separation `d` on a periodic axis of edge `l` (any |d|).
#[inline]
pub fn minimum_image(d: f64, l: f64) -> f64 {
    d - l * (d / l).round()
}

/// Position `x` wrapped into [lo, lo + l) on a periodic axis.
#[inline]
pub fn wrap_into(x: f64, lo: f64, l: f64) -> f64 {
    lo + (x - lo).rem_euclid(l)
}

/// Minimum image of a separation |d| < l (centres kept in [0, l)): one comparison instead of a
/// division, for the generator's force loops.
#[inline]
pub(crate) fn near_image(d: f64, l: f64) -> f64 {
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

impl Packing {
    /// x_j − x_i, by minimum image on the periodic axes (m).
    #[inline]
    pub fn branch_vector(&self, i: usize, j: usize) -> [f64; 3] {
        let len = self.lengths_m();
        // Written out (not `[0, 1, 2].map`): the closure call was not inlined and cost 80 % of
        // the fabric tensor's time (callgrind, 2 000 spheres).
        let image = |a: usize| {
            let d = self.centres[j][a] - self.centres[i][a];
            if self.periodic[a] {
                minimum_image(d, len[a])
            } else {
                d
            }
        };
        [image(0), image(1), image(2)]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn images_agree_where_both_forms_apply() {
        for &d in &[-0.7, -0.5000001, -0.2, 0.0, 0.3, 0.49, 0.51, 0.9] {
            assert!(
                (near_image(d, 1.0) - minimum_image(d, 1.0)).abs() < 1e-15,
                "{d}"
            );
        }
        assert_eq!(minimum_image(2.3, 1.0), 2.3 - 2.0);
        assert!((wrap_into(-0.25, 0.0, 1.0) - 0.75).abs() < 1e-15);
        assert!((wrap_into(3.5, 1.0, 2.0) - 1.5).abs() < 1e-15);
        assert_eq!(into_box(1.25, 1.0), 0.25);
        assert_eq!(into_box(-0.25, 1.0), 0.75);
    }
}
