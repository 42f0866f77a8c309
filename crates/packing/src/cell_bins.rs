//! Binning by cell: the counting sort under every cell grid of the crate.
//!
//! Both neighbour searches (the jamming generator's Verlet lists in [`crate::jamming`] and the
//! contact search of any packing in [`crate::contact_search`]) bin spheres into cells of a
//! grid and then visit the members of neighbouring cells. They differ in how a cell is chosen
//! (one cubic grid over a periodic cube; one grid per size level over a box that may be open)
//! but store the bins the same way, here: compressed rows, members of a cell in increasing
//! index, built in O(N + cells) without a hash map or a per-cell vector.

/// Members grouped by cell: `members[start[c]..start[c + 1]]` are the items in cell c, in the
/// order they were given (so increasing index when the items are given by index).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CellBins<T> {
    start: Vec<usize>,
    members: Vec<T>,
}

impl<T: Copy + Default> CellBins<T> {
    /// Bins `items` into `cells` cells, item k going to cell `cell_of[k]` (each `< cells`).
    ///
    /// # Panics
    /// If `items` and `cell_of` differ in length or a cell index is out of range (both are
    /// programming errors of the caller, never a property of the input data).
    pub fn new(cells: usize, items: impl ExactSizeIterator<Item = T>, cell_of: &[usize]) -> Self {
        assert_eq!(items.len(), cell_of.len(), "one cell per item");
        let mut start = vec![0usize; cells + 1];
        for &c in cell_of {
            start[c + 1] += 1;
        }
        for c in 0..cells {
            start[c + 1] += start[c];
        }
        let mut fill = start.clone();
        let mut members = vec![T::default(); cell_of.len()];
        for (item, &c) in items.zip(cell_of) {
            members[fill[c]] = item;
            fill[c] += 1;
        }
        Self { start, members }
    }

    /// The members of cell `c`.
    #[inline]
    pub fn cell(&self, c: usize) -> &[T] {
        &self.members[self.start[c]..self.start[c + 1]]
    }

    /// Number of cells.
    pub fn cells(&self) -> usize {
        self.start.len() - 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn members_of_each_cell_keep_the_given_order() {
        let cell_of = [2, 0, 2, 1, 0, 2];
        let bins = CellBins::new(4, 0..6usize, &cell_of);
        assert_eq!(bins.cells(), 4);
        assert_eq!(bins.cell(0), &[1, 4]);
        assert_eq!(bins.cell(1), &[3]);
        assert_eq!(bins.cell(2), &[0, 2, 5]);
        assert!(bins.cell(3).is_empty());
    }

    #[test]
    fn no_items_gives_empty_cells() {
        let bins = CellBins::<u32>::new(3, std::iter::empty(), &[]);
        assert!((0..3).all(|c| bins.cell(c).is_empty()));
    }
}
