//! The grid indices a sweep evaluates, without listing them: a grid of 10⁹ points would need
//! 8 GB as a list; this is three numbers.

use cohesion_perc::sweep::Shard;

/// The indices of the whole grid, or of one shard (K−1, K−1+N, …), in order.
#[derive(Debug, Clone, Copy)]
pub struct Points {
    total: usize,
    shard: Option<Shard>,
}

impl Points {
    /// The points of a grid of `total` points, or of one shard of it.
    pub fn new(total: usize, shard: Option<Shard>) -> Self {
        Self { total, shard }
    }

    /// How many points.
    pub fn len(&self) -> usize {
        match self.shard {
            None => self.total,
            Some(s) => self.total.saturating_sub(s.k - 1).div_ceil(s.n),
        }
    }

    /// The grid index of the `j`-th point (j < len).
    pub fn get(&self, j: usize) -> usize {
        match self.shard {
            None => j,
            Some(s) => s.k - 1 + j * s.n,
        }
    }

    /// Whether these are one shard's points.
    pub fn is_shard(&self) -> bool {
        self.shard.is_some()
    }

    /// The shard as `K/N` (`1/1` for a whole grid).
    pub fn shard_spec(&self) -> String {
        self.shard
            .map_or("1/1".to_owned(), |s| format!("{}/{}", s.k, s.n))
    }

    /// What the points are, for the fingerprint: the grid size and the shard.
    pub fn describe(&self) -> String {
        format!("{} points, shard {}", self.total, self.shard_spec())
    }

    /// The grid indices of the points `from..to`.
    pub fn range(&self, from: usize, to: usize) -> Vec<usize> {
        (from..to.min(self.len())).map(|j| self.get(j)).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shard_points_are_the_interleaved_indices() {
        for total in [0, 1, 7, 10, 11] {
            for n in 1..=4 {
                for k in 1..=n {
                    let s = Shard { k, n };
                    let want: Vec<usize> = s.indices(total).collect();
                    let p = Points::new(total, Some(s));
                    assert_eq!(p.len(), want.len(), "{total} {k}/{n}");
                    assert_eq!(p.range(0, p.len()), want);
                }
            }
        }
    }
}
