//! Verlet neighbour lists with a skin, built on a cell grid from each pair's larger sphere.

use super::*;
use crate::cell_bins::CellBins;

/// Verlet neighbour lists (full, CSR) with their build state.
pub(crate) struct Neighbours {
    pub(crate) start: Vec<usize>,
    pub(crate) list: Vec<u32>,
    pub(crate) built_at: Vec<[f64; 3]>,
    pub(crate) built_box: f64,
}

impl Neighbours {
    pub(crate) fn build(pos: &[[f64; 3]], radius: &[f64], l: f64) -> Result<Self, PackingError> {
        let skin = SKIN;
        let n = pos.len();
        let r_min = radius.iter().copied().fold(f64::INFINITY, f64::min);
        let r_max = radius.iter().copied().fold(0.0, f64::max);
        if l <= 2.0 * (2.0 * r_max + skin) {
            return Err(PackingError::Invalid {
                parameter: "n (number of spheres)",
                reason: format!(
                    "the box ({l:.3} smallest diameters) is less than two largest diameters wide: \
                     use more spheres (n = {n} is too few for this size ratio)"
                ),
            });
        }
        let grid = CubicGrid::new(pos, l, 2.0 * r_min + skin);
        // Half lists: each pair from its larger sphere (ties: from the lower index).
        let half: Vec<Vec<u32>> = (0..n)
            .into_par_iter()
            .map(|i| grid.half_list(i, pos, radius, skin))
            .collect();
        let (count, list) = symmetrise(&half);
        Ok(Self {
            start: count,
            list,
            built_at: pos.to_vec(),
            built_box: l,
        })
    }
}

/// Spheres binned in a cubic grid of `cells`³ cells (about one smallest contact distance wide),
/// members listed per cell in index order.
struct CubicGrid {
    cells: usize,
    cell_len: f64,
    box_len: f64,
    cell_of: Vec<[usize; 3]>,
    bins: CellBins<u32>,
}

impl CubicGrid {
    fn new(pos: &[[f64; 3]], l: f64, edge: f64) -> Self {
        let n = pos.len();
        let per_axis_cap = ((8 * n) as f64).cbrt().floor().max(1.0) as usize;
        let cells = ((l / edge).floor() as usize).clamp(1, per_axis_cap);
        let cell_len = l / cells as f64;
        let index = |x: f64| (((x / l).rem_euclid(1.0) * cells as f64) as usize).min(cells - 1);
        let cell_of: Vec<[usize; 3]> = pos
            .iter()
            .map(|p| [index(p[0]), index(p[1]), index(p[2])])
            .collect();
        let flat = |c: [usize; 3]| (c[0] * cells + c[1]) * cells + c[2];
        let flat_of: Vec<usize> = cell_of.iter().map(|&c| flat(c)).collect();
        let bins = CellBins::new(cells * cells * cells, 0..n as u32, &flat_of);
        Self {
            cells,
            cell_len,
            box_len: l,
            cell_of,
            bins,
        }
    }

    fn flat(&self, c: [usize; 3]) -> usize {
        (c[0] * self.cells + c[1]) * self.cells + c[2]
    }

    /// The neighbours j of sphere i within the skin that i owns (the larger sphere; ties: the
    /// lower index), sorted.
    fn half_list(&self, i: usize, pos: &[[f64; 3]], radius: &[f64], skin: f64) -> Vec<u32> {
        let (cells, cell_len, l) = (self.cells, self.cell_len, self.box_len);
        let cell_of = &self.cell_of;
        let flat = |c: [usize; 3]| self.flat(c);
        let reach = 2.0 * radius[i] + skin;
        let m = (reach / cell_len).ceil() as usize;
        let offsets: Vec<usize> = if 2 * m + 1 >= cells {
            (0..cells).collect()
        } else {
            (0..=2 * m).map(|k| (k + cells - m) % cells).collect()
        };
        let c = cell_of[i];
        let mut out = Vec::new();
        for &ox in &offsets {
            for &oy in &offsets {
                for &oz in &offsets {
                    let cc = flat([
                        (c[0] + ox) % cells,
                        (c[1] + oy) % cells,
                        (c[2] + oz) % cells,
                    ]);
                    for &j in self.bins.cell(cc) {
                        let ju = j as usize;
                        let mine = radius[ju] < radius[i] || (radius[ju] == radius[i] && ju > i);
                        if !mine {
                            continue;
                        }
                        let cut = radius[i] + radius[ju] + skin;
                        let mut d2 = 0.0;
                        for a in 0..3 {
                            let d = wrap(pos[ju][a] - pos[i][a], l);
                            d2 += d * d;
                        }
                        if d2 < cut * cut {
                            out.push(j);
                        }
                    }
                }
            }
        }
        out.sort_unstable();
        out
    }
}

/// Half lists symmetrised into full lists (CSR: start offsets and entries), in a fixed order.
fn symmetrise(half: &[Vec<u32>]) -> (Vec<usize>, Vec<u32>) {
    let n = half.len();
    let mut count = vec![0usize; n + 1];
    for (i, h) in half.iter().enumerate() {
        count[i + 1] += h.len();
        for &j in h {
            count[j as usize + 1] += 1;
        }
    }
    for k in 0..n {
        count[k + 1] += count[k];
    }
    let mut fill = count.clone();
    let mut list = vec![0u32; count[n]];
    for (i, h) in half.iter().enumerate() {
        for &j in h {
            list[fill[i]] = j;
            fill[i] += 1;
            list[fill[j as usize]] = i as u32;
            fill[j as usize] += 1;
        }
    }
    (count, list)
}
