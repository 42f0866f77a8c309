//! Finding every contact of a packing in O(N), whatever its size distribution.
//!
//! Spheres are sorted into size levels (radii within a factor [`LEVEL_RATIO`] of each other);
//! each level has its own cell grid, with cells as wide as that level's largest contact
//! distance. Pairs within a level are found in the 27 neighbouring cells; a sphere of a larger
//! level looks for its partners of a smaller level in the cells of that level's grid that its
//! reach covers. A powder of one size (or a ratio below 4) is one level: the classic cell list.
//! One large sphere among 10⁵ small ones no longer puts them all in one cell (which made the
//! search quadratic: 19.5 s instead of 0.1 s).
//!
//! Within a cell the members are sorted by index, so the partners j > i of a sphere are found
//! by bisection, not by skipping the others; and the search stops at the first refused pair
//! (a duplicate centre, a deep overlap), so 10⁶ spheres at one point are refused at once.

use crate::PackingError;
use crate::cell_bins::CellBins;
use crate::contacts::ContactOptions;
use crate::io::Packing;
use rayon::prelude::*;

/// Radii of one level lie within this factor of each other.
pub const LEVEL_RATIO: f64 = 4.0;

/// A cell grid over the members of one size level.
struct CellGrid {
    cells: [usize; 3],
    /// The members of each cell, by increasing index.
    bins: CellBins<usize>,
    /// The largest radius of the level.
    r_max: f64,
}

/// The geometry shared by every grid: box, periodicity, minimum image.
struct Space<'p> {
    p: &'p Packing,
    len: [f64; 3],
}

impl Space<'_> {
    #[inline]
    fn wrap(&self, a: usize, v: f64) -> f64 {
        if self.p.periodic[a] {
            crate::periodic::wrap_into(v, self.p.box_min[a], self.len[a])
        } else {
            v
        }
    }

    #[inline]
    fn min_image(&self, a: usize, d: f64) -> f64 {
        if self.p.periodic[a] {
            crate::periodic::minimum_image(d, self.len[a])
        } else {
            d
        }
    }

    /// The distance between the centres of i and j.
    fn distance(&self, i: usize, j: usize) -> f64 {
        let (ci, cj) = (&self.p.centres[i], &self.p.centres[j]);
        let mut d2 = 0.0;
        for a in 0..3 {
            let d = self.min_image(a, cj[a] - ci[a]);
            d2 += d * d;
        }
        d2.sqrt()
    }
}

/// The cell of a point in a grid of `cells` cells over the box.
fn cell_index(cells: [usize; 3], space: &Space<'_>, c: &[f64; 3]) -> [usize; 3] {
    [0, 1, 2].map(|a| {
        let t = (space.wrap(a, c[a]) - space.p.box_min[a]) / space.len[a] * cells[a] as f64;
        (t.floor().max(0.0) as usize).min(cells[a] - 1)
    })
}

/// The flat index of cell `c` in a grid of `cells` cells.
fn flat_index(cells: [usize; 3], c: [usize; 3]) -> usize {
    (c[0] * cells[1] + c[1]) * cells[2] + c[2]
}

impl CellGrid {
    /// The grid of `members` (indices, increasing) with cells at least `reach` wide.
    fn new(space: &Space<'_>, members: &[usize], reach: f64, r_max: f64) -> Self {
        let mut cells: [usize; 3] =
            [0, 1, 2].map(|a| ((space.len[a] / reach).floor() as usize).clamp(1, 1 << 10));
        // A sparse level in a huge box: coarser cells keep memory O(members).
        while cells.iter().product::<usize>() > 8 * members.len() + 64 {
            for c in &mut cells {
                *c = c.div_ceil(2);
            }
        }
        let cell_of: Vec<usize> = members
            .iter()
            .map(|&i| flat_index(cells, cell_index(cells, space, &space.p.centres[i])))
            .collect();
        Self {
            cells,
            bins: CellBins::new(cells.iter().product(), members.iter().copied(), &cell_of),
            r_max,
        }
    }

    fn cell_of(&self, space: &Space<'_>, c: &[f64; 3]) -> [usize; 3] {
        cell_index(self.cells, space, c)
    }

    fn flat(&self, c: [usize; 3]) -> usize {
        flat_index(self.cells, c)
    }

    /// The cell indices along axis `a` within `k` cells of `centre` (each once).
    fn span(&self, space: &Space<'_>, a: usize, centre: usize, k: usize) -> Vec<usize> {
        let n = self.cells[a];
        if 2 * k + 1 >= n {
            return (0..n).collect();
        }
        let (c, k) = (centre as i64, k as i64);
        (c - k..=c + k)
            .filter_map(|x| {
                if space.p.periodic[a] {
                    Some(x.rem_euclid(n as i64) as usize)
                } else {
                    (0..n as i64).contains(&x).then_some(x as usize)
                }
            })
            .collect()
    }

    /// Calls `f(j)` for every member within `k` cells (per axis) of the cell of `centre`; with
    /// `after = Some(i)` only for members j > i.
    fn near(
        &self,
        space: &Space<'_>,
        centre: &[f64; 3],
        k: [usize; 3],
        after: Option<usize>,
        mut f: impl FnMut(usize) -> Result<(), PackingError>,
    ) -> Result<(), PackingError> {
        let c = self.cell_of(space, centre);
        let spans = [0, 1, 2].map(|a| self.span(space, a, c[a], k[a]));
        for &x in &spans[0] {
            for &y in &spans[1] {
                for &z in &spans[2] {
                    let cell = self.flat([x, y, z]);
                    let members = self.bins.cell(cell);
                    let from = after.map_or(0, |i| members.partition_point(|&j| j <= i));
                    for &j in &members[from..] {
                        f(j)?;
                    }
                }
            }
        }
        Ok(())
    }
}

/// The pair (i, j) if the spheres touch (gap below the tolerance), or the error of a pair no
/// packing has (same centre, overlap beyond `max_overlap`).
fn test_pair(
    space: &Space<'_>,
    opts: &ContactOptions,
    i: usize,
    j: usize,
) -> Result<Option<(usize, usize)>, PackingError> {
    let p = space.p;
    let dist = space.distance(i, j);
    let smaller = 2.0 * p.radii[i].min(p.radii[j]);
    let gap = dist - p.radii[i] - p.radii[j];
    if !(gap < opts.gap_tolerance * smaller) {
        return Ok(None);
    }
    let line = |k: usize| p.lines.get(k).copied().unwrap_or(0);
    let (first, second) = (i.min(j), i.max(j));
    if dist == 0.0 {
        return Err(PackingError::Parse {
            line: line(second),
            reason: format!(
                "duplicate particle: same centre as the particle of line {}",
                line(first)
            ),
        });
    }
    if -gap > opts.max_overlap * smaller {
        return Err(PackingError::Parse {
            line: line(second),
            reason: format!(
                "overlap of {:.3} of the smaller diameter with the particle of line {} exceeds {} (no DEM packing leaves that)",
                -gap / smaller,
                line(first),
                opts.max_overlap
            ),
        });
    }
    Ok(Some((first, second)))
}

/// The size levels: indices (increasing) of the spheres whose radius lies in each band
/// [r_min·4^k, r_min·4^(k+1)).
fn levels(radii: &[f64]) -> Vec<Vec<usize>> {
    let r_min = radii.iter().copied().fold(f64::INFINITY, f64::min);
    let level_of = |r: f64| ((r / r_min).log(LEVEL_RATIO).floor().max(0.0)) as usize;
    let count = radii.iter().map(|&r| level_of(r)).max().unwrap_or(0) + 1;
    let mut out = vec![Vec::new(); count];
    for (i, &r) in radii.iter().enumerate() {
        out[level_of(r)].push(i);
    }
    out.retain(|l| !l.is_empty());
    out
}

/// Finds all contacts (i < j) of a packing.
///
/// # Formula
/// Gap h_ij = |x_i − x_j| − r_i − r_j (minimum image on periodic axes); a contact when
/// h_ij < tol·2min(r_i, r_j). Overlaps deeper than `max_overlap`·2min(r) and coincident centres
/// are errors. One cell grid per size level (module docs): O(N) for any size distribution.
///
/// # Errors
/// An invalid packing, a negative or non-finite tolerance, a periodic box shorter than twice the
/// largest contact distance, a duplicate centre or a deep overlap (naming the lines).
pub fn find_contacts(
    p: &Packing,
    opts: &ContactOptions,
) -> Result<Vec<(usize, usize)>, PackingError> {
    p.validate()?;
    if !(opts.gap_tolerance.is_finite() && opts.gap_tolerance >= 0.0) {
        return Err(PackingError::OutOfRange {
            parameter: "gap_tolerance",
            value: opts.gap_tolerance,
            valid: ">= 0 and finite",
        });
    }
    if p.radii.len() < 2 {
        return Ok(Vec::new());
    }
    let space = Space {
        p,
        len: p.lengths_m(),
    };
    let stretch = 1.0 + opts.gap_tolerance;
    let r_max = p.radii.iter().copied().fold(0.0, f64::max);
    for a in 0..3 {
        let reach = 2.0 * r_max * stretch;
        if p.periodic[a] && space.len[a] < 2.0 * reach {
            return Err(PackingError::Invalid {
                parameter: "box",
                reason: format!(
                    "periodic axis {a} is {} m long, less than twice the largest contact distance {reach} m: images would be ambiguous",
                    space.len[a]
                ),
            });
        }
    }
    let levels = levels(&p.radii);
    let grids: Vec<CellGrid> = levels
        .iter()
        .map(|members| {
            let r = members.iter().map(|&i| p.radii[i]).fold(0.0, f64::max);
            CellGrid::new(&space, members, 2.0 * r * stretch, r)
        })
        .collect();
    let level_of: Vec<usize> = {
        let mut v = vec![0; p.radii.len()];
        for (l, members) in levels.iter().enumerate() {
            for &i in members {
                v[i] = l;
            }
        }
        v
    };
    let per_particle: Vec<Vec<(usize, usize)>> = (0..p.radii.len())
        .into_par_iter()
        .map(|i| {
            let mut found = Vec::new();
            let own = level_of[i];
            let centre = &p.centres[i];
            // Partners of the same level, j > i, in the neighbouring cells.
            grids[own].near(&space, centre, [1; 3], Some(i), |j| {
                found.extend(test_pair(&space, opts, i, j)?);
                Ok(())
            })?;
            // Partners of every smaller level, in the cells the reach of i covers.
            for grid in &grids[..own] {
                let reach = (p.radii[i] + grid.r_max) * stretch;
                let k = [0, 1, 2].map(|a| {
                    let cell = space.len[a] / grid.cells[a] as f64;
                    (reach / cell).ceil() as usize
                });
                grid.near(&space, centre, k, None, |j| {
                    found.extend(test_pair(&space, opts, i, j)?);
                    Ok(())
                })?;
            }
            Ok(found)
        })
        .collect::<Result<_, PackingError>>()?;
    Ok(per_particle.into_iter().flatten().collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every pair by brute force (the oracle).
    fn brute_force(p: &Packing, opts: &ContactOptions) -> Vec<(usize, usize)> {
        let space = Space {
            p,
            len: p.lengths_m(),
        };
        let mut out = Vec::new();
        for i in 0..p.radii.len() {
            for j in i + 1..p.radii.len() {
                if let Ok(Some(pair)) = test_pair(&space, opts, i, j) {
                    out.push(pair);
                }
            }
        }
        out
    }

    /// Spheres of radii spanning a factor 40 placed touching or near their neighbours, by
    /// rejection (a deterministic LCG, no overlaps beyond the tolerance).
    fn mixed_packing(periodic: bool) -> Packing {
        let mut seed: u64 = 12345;
        let mut uniform = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let l = 40.0;
        let mut centres: Vec<[f64; 3]> = Vec::new();
        let mut radii: Vec<f64> = Vec::new();
        let space_len = [l; 3];
        for attempt in 0..20_000 {
            let r = match attempt % 50 {
                0 => 4.0,
                1..=9 => 1.0,
                _ => 0.25,
            };
            let c = [uniform() * l, uniform() * l, uniform() * l];
            let clear = centres.iter().zip(&radii).all(|(d, &s)| {
                let mut d2 = 0.0;
                for a in 0..3 {
                    let mut x = c[a] - d[a];
                    if periodic {
                        x -= space_len[a] * (x / space_len[a]).round();
                    }
                    d2 += x * x;
                }
                d2.sqrt() >= (r + s) * 0.9999
            });
            let inside = periodic || c.iter().all(|&x| x > r && x < l - r);
            if clear && inside {
                centres.push(c);
                radii.push(r);
            }
        }
        let n = radii.len();
        Packing {
            box_min: [0.0; 3],
            box_max: [l; 3],
            periodic: [periodic; 3],
            centres,
            radii,
            lines: (1..=n).collect(),
        }
    }

    #[test]
    fn every_level_finds_the_pairs_brute_force_finds() {
        for periodic in [true, false] {
            let p = mixed_packing(periodic);
            assert!(levels(&p.radii).len() >= 3, "three size levels");
            // A tolerance wide enough that many pairs across levels count.
            let opts = ContactOptions {
                gap_tolerance: 0.5,
                ..Default::default()
            };
            let mut fast = find_contacts(&p, &opts).unwrap();
            fast.sort_unstable();
            let slow = brute_force(&p, &opts);
            assert!(slow.len() > 100, "{} pairs", slow.len());
            assert_eq!(fast, slow, "periodic {periodic}");
        }
    }
}
