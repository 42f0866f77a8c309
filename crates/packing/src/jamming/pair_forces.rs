//! Harmonic pair forces, gathered per sphere in fixed chunks (thread-count independent sums).

use super::*;

/// Spheres per task of the parallel passes. Fixed, so that the partial sums, and hence the
/// result, do not depend on the thread count.
pub(crate) const CHUNK: usize = 512;

/// Below this many spheres the passes run on one thread (waking workers every iteration costs
/// more than it saves); the partial sums are the same either way.
pub(crate) const PARALLEL_FROM: usize = 4096;

/// Sums over the spheres of one force evaluation (pair sums carry ½ per sphere).
#[derive(Clone, Copy, Default)]
pub(crate) struct Sums {
    /// Σ_{i<j} f_ij r_ij.
    pub(crate) virial: f64,
    /// Σ_{i<j} f_ij.
    pub(crate) force_sum: f64,
    /// 2 × overlapping pairs.
    pub(crate) contact_ends: usize,
    /// max_i |F_i|².
    pub(crate) max_force2: f64,
    /// Σ F_i·v_i.
    pub(crate) power: f64,
    /// Σ |v_i|².
    pub(crate) v2: f64,
    /// Σ v_i·F_i/m_i.
    pub(crate) va: f64,
    /// Σ |F_i/m_i|².
    pub(crate) a2: f64,
    /// Σ |F_i|².
    pub(crate) f2: f64,
}

impl Sums {
    pub(crate) fn add(&mut self, o: &Sums) {
        self.virial += o.virial;
        self.force_sum += o.force_sum;
        self.contact_ends += o.contact_ends;
        self.max_force2 = self.max_force2.max(o.max_force2);
        self.power += o.power;
        self.v2 += o.v2;
        self.va += o.va;
        self.a2 += o.a2;
        self.f2 += o.f2;
    }
}

/// Pairs handled together by [`sphere_force`].
pub(crate) const LANES: usize = 16;

/// Net force on sphere i, its shares (½ each) of the pair virial and force sum, and its
/// contacts.
///
/// The listed pairs go through in blocks: separations first, then square roots and divisions for
/// the whole block without branches (independent, so they overlap or vectorise instead of
/// waiting on each other), then the sums in list order.
#[inline]
pub(crate) fn sphere_force(
    i: usize,
    pos: &[[f64; 3]],
    radius: &[f64],
    l: f64,
    nb: &Neighbours,
) -> ([f64; 3], f64, f64, usize) {
    let pi = pos[i];
    let ri = radius[i];
    let (mut fx, mut fy, mut fz, mut virial, mut fsum, mut contacts) =
        (0.0, 0.0, 0.0, 0.0, 0.0, 0usize);
    let mut d = [[0.0f64; LANES]; 3];
    let mut sigma = [0.0f64; LANES];
    let mut r = [0.0f64; LANES];
    let mut f = [0.0f64; LANES];
    let mut fr = [0.0f64; LANES];
    for block in nb.list[nb.start[i]..nb.start[i + 1]].chunks(LANES) {
        let m = block.len();
        for (k, &j) in block.iter().enumerate() {
            let j = j as usize;
            let pj = pos[j];
            sigma[k] = ri + radius[j];
            d[0][k] = wrap(pj[0] - pi[0], l);
            d[1][k] = wrap(pj[1] - pi[1], l);
            d[2][k] = wrap(pj[2] - pi[2], l);
        }
        for k in 0..m {
            let r2 = d[0][k] * d[0][k] + d[1][k] * d[1][k] + d[2][k] * d[2][k];
            r[k] = r2.sqrt();
            let overlap = (sigma[k] - r[k]).max(0.0);
            f[k] = sigma[k] * overlap;
            // Coincident centres (r = 0) exert no force rather than a NaN.
            fr[k] = f[k] / r[k].max(f64::MIN_POSITIVE);
        }
        for k in 0..m {
            fx -= fr[k] * d[0][k];
            fy -= fr[k] * d[1][k];
            fz -= fr[k] * d[2][k];
            virial += f[k] * r[k];
            fsum += f[k];
            contacts += usize::from(f[k] > 0.0);
        }
    }
    ([fx, fy, fz], 0.5 * virial, 0.5 * fsum, contacts)
}
