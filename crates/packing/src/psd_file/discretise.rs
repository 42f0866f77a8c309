//! Size classes from a measured distribution's bins, as few as keep its moments.
//!
//! # Rule
//! The volume is cut into K intervals of equal share (by the undersize curve); each bin joins
//! the interval its middle (the undersize at half its share) falls in; each non-empty interval
//! is one class holding the bins' volume W at the diameter W / Σ(w/d), which keeps the Sauter
//! mean d₃₂ (the specific surface, which sets the bond count) exact; a class of one bin keeps
//! the bin's diameter. A bin holding more than 1/K of the volume fills several intervals, so
//! there are at most K classes. K is the smallest count whose classes keep d₃₂, d₄₃ and the span
//! (d₉₀ − d₁₀)/d₅₀ within 1 % of the measured ones, unless a count is asked for. (Equal widths in
//! ln d were tried first: on a log-normal of σ_g = 1.6 over 60 bins they needed 40 classes for
//! 1 %, equal shares about 20: the tails hold little volume.)
//!
//! The measured moments take each bin at its representative diameter; the measured span
//! interpolates the undersize curve log-linearly between bin edges (or, with sizes only, between
//! the sizes at the midpoints of their shares); the classes' span interpolates theirs the second
//! way.

use super::MeasuredPsd;
use crate::PackingError;
use crate::psd::MAX_CLASSES;

/// The tolerance on each moment.
pub const MOMENT_TOLERANCE: f64 = 0.01;

/// The moments a discretisation keeps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Moments {
    /// Sauter mean diameter d₃₂ = Σw/Σ(w/d) (m).
    pub d32_m: f64,
    /// De Brouckere mean diameter d₄₃ = Σwd/Σw (m).
    pub d43_m: f64,
    /// (d₉₀ − d₁₀)/d₅₀ of the volume distribution.
    pub span: f64,
}

impl Moments {
    /// The largest relative difference of any moment from `reference`'s.
    pub fn largest_deviation(&self, reference: &Self) -> f64 {
        [
            self.d32_m / reference.d32_m,
            self.d43_m / reference.d43_m,
            if reference.span > 0.0 {
                self.span / reference.span
            } else {
                1.0 + self.span
            },
        ]
        .iter()
        .map(|r| (r - 1.0).abs())
        .fold(0.0, f64::max)
    }
}

/// Classes of a measured distribution and how well they keep its moments.
#[derive(Debug, Clone, PartialEq)]
pub struct Discretised {
    /// (diameter m, mass fraction) of each class, ascending.
    pub classes: Vec<(f64, f64)>,
    /// The diameters between consecutive classes (m): edges for binning a packing or dump of
    /// this distribution (`contacts`).
    pub class_edges_m: Vec<f64>,
    /// Bins with volume in the file.
    pub bins: usize,
    /// The file's moments.
    pub measured: Moments,
    /// The classes' moments.
    pub classes_moments: Moments,
}

impl Discretised {
    /// One line on the discretisation of the distribution in `file`, for a report's notes.
    pub fn note(&self, file: &str) -> String {
        format!(
            "size classes: {} bins of {file} in {} classes of equal volume share (d32 {:.4e} m kept; d43 {:.4e} m against {:.4e} m measured, span {:.4} against {:.4})",
            self.bins,
            self.classes.len(),
            self.classes_moments.d32_m,
            self.classes_moments.d43_m,
            self.measured.d43_m,
            self.classes_moments.span,
            self.measured.span
        )
    }

    /// The moments' largest relative change, when above [`MOMENT_TOLERANCE`] (a count was
    /// asked for, or no count keeps them).
    pub fn moments_moved(&self) -> Option<f64> {
        let d = self.classes_moments.largest_deviation(&self.measured);
        (d > MOMENT_TOLERANCE).then_some(d)
    }
}

/// The size at which a cumulative curve (x ascending, p rising to 1) reaches `p`.
fn quantile(points: &[(f64, f64)], p: f64) -> f64 {
    let j = points
        .iter()
        .position(|q| q.1 >= p)
        .unwrap_or(points.len() - 1);
    if j == 0 {
        return points[0].0;
    }
    let ((x0, p0), (x1, p1)) = (points[j - 1], points[j]);
    if p1 <= p0 {
        return x1;
    }
    (x0.ln() + (x1.ln() - x0.ln()) * (p - p0) / (p1 - p0)).exp()
}

fn span_of(points: &[(f64, f64)]) -> f64 {
    (quantile(points, 0.9) - quantile(points, 0.1)) / quantile(points, 0.5)
}

/// The undersize curve of discrete sizes: each at the midpoint of its share.
fn midpoint_curve(classes: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut below = 0.0;
    classes
        .iter()
        .map(|&(d, w)| {
            let p = below + 0.5 * w;
            below += w;
            (d, p)
        })
        .collect()
}

fn moments(classes: &[(f64, f64)], curve: &[(f64, f64)]) -> Moments {
    let total: f64 = classes.iter().map(|c| c.1).sum();
    let surface: f64 = classes.iter().map(|c| c.1 / c.0).sum();
    let first: f64 = classes.iter().map(|c| c.1 * c.0).sum();
    Moments {
        d32_m: total / surface,
        d43_m: first / total,
        span: span_of(curve),
    }
}

/// The bins merged into `k` classes by the module's rule, and the boundaries between the classes
/// (the geometric mean of the last bin of one and the first of the next).
fn merge(bins: &[(f64, f64)], k: usize) -> (Vec<(f64, f64)>, Vec<f64>) {
    let total: f64 = bins.iter().map(|b| b.1).sum();
    let mut below = 0.0;
    // (interval, W, Σw/d, bins, first bin's d, last bin's d)
    let mut classes: Vec<(usize, f64, f64, usize, f64, f64)> = Vec::new();
    for &(d, w) in bins {
        // The interval of equal volume the bin's middle falls in.
        let middle = (below + 0.5 * w) / total;
        below += w;
        let i = ((middle * k as f64) as usize).min(k - 1);
        match classes.last_mut() {
            Some(c) if c.0 == i => {
                c.1 += w;
                c.2 += w / d;
                c.3 += 1;
                c.5 = d;
            }
            _ => classes.push((i, w, w / d, 1, d, d)),
        }
    }
    let boundaries = classes
        .windows(2)
        .map(|p| (p[0].5 * p[1].4).sqrt())
        .collect();
    let classes = classes
        .into_iter()
        .map(|(_, w, s, n, d, _)| (if n == 1 { d } else { w / s }, w))
        .collect();
    (classes, boundaries)
}

impl MeasuredPsd {
    /// Size classes by the module's rule: at most `classes` of them if given, else the fewest
    /// that keep every moment within [`MOMENT_TOLERANCE`] (all bins, up to [`MAX_CLASSES`], if
    /// none does).
    ///
    /// # Errors
    /// [`PackingError::OutOfRange`] for a count of 0.
    ///
    /// ```
    /// # use cohesion_packing::psd_file::MeasuredPsd;
    /// let psd = MeasuredPsd::from_csv("diameter_um,mass_percent\n45,30\n130,70\n").unwrap();
    /// let d = psd.discretise(None).unwrap();
    /// assert_eq!(d.classes, vec![(45e-6, 0.3), (130e-6, 0.7)]);
    /// ```
    pub fn discretise(&self, classes: Option<usize>) -> Result<Discretised, PackingError> {
        if classes == Some(0) {
            return Err(PackingError::OutOfRange {
                parameter: "classes",
                value: 0.0,
                valid: ">= 1",
            });
        }
        let bins: Vec<(f64, f64)> = self
            .diameters_m
            .iter()
            .copied()
            .zip(self.volume_fractions.iter().copied())
            .filter(|b| b.1 > 0.0)
            .collect();
        let curve = match &self.edges_m {
            Some(edges) => {
                let mut below = 0.0;
                let mut points = vec![(edges[0].0, 0.0)];
                for (e, w) in edges.iter().zip(&self.volume_fractions) {
                    below += w;
                    points.push((e.1, below));
                }
                points
            }
            None => midpoint_curve(&bins),
        };
        let measured = moments(&bins, &curve);
        let most = bins.len().min(MAX_CLASSES);
        let chosen = |k: usize| {
            let (c, edges) = merge(&bins, k);
            let m = moments(&c, &midpoint_curve(&c));
            (c, edges, m)
        };
        let (classes, class_edges_m, classes_moments) = match classes {
            Some(k) => chosen(k.min(most)),
            None => (1..=most)
                .map(chosen)
                .find(|(.., m)| m.largest_deviation(&measured) <= MOMENT_TOLERANCE)
                .unwrap_or_else(|| chosen(most)),
        };
        Ok(Discretised {
            classes,
            class_edges_m,
            bins: bins.len(),
            measured,
            classes_moments,
        })
    }
}
