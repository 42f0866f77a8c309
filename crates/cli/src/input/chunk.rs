//! A chunk of records kept one after another: one text buffer and one list of field ends for
//! all of them, so that a worker reading a chunk walks memory in order.
//!
//! Why not one [`Fields`](super::Fields) per record: the reader thread fills a chunk while the
//! workers evaluate the one before, so every record a worker reads comes from the other core's
//! cache. With two buffers per record, perf put the first look at each record's fields (its
//! geometry, then its numbers: `Row::text` and `Row::optional_number`, nearly all of it at the
//! loads) at 9.7 % of a 10⁶-row `auto` batch's samples, the cache misses of scattered buffers;
//! kept in order, where the hardware prefetches them, 3.4 %.

use super::row::{FieldsRef, push_trimmed};

/// Records read together, each with its file line.
#[derive(Debug, Default)]
pub struct Chunk {
    text: String,
    ends: Vec<usize>,
    /// Per record: the index in `ends` of its first field's end, and its file line.
    records: Vec<(usize, u64)>,
}

impl Chunk {
    /// The number of records.
    pub fn len(&self) -> usize {
        self.records.len()
    }

    /// Whether the chunk has no record.
    pub fn is_empty(&self) -> bool {
        self.records.is_empty()
    }

    /// Record `k`'s fields and file line.
    pub fn get(&self, k: usize) -> Option<(FieldsRef<'_>, u64)> {
        let &(first, line) = self.records.get(k)?;
        let next = self.records.get(k + 1).map_or(self.ends.len(), |r| r.0);
        let start = if first == 0 { 0 } else { self.ends[first - 1] };
        let fields = FieldsRef {
            text: &self.text,
            start,
            ends: &self.ends[first..next],
        };
        Some((fields, line))
    }

    /// Every record's fields and file line, in order.
    pub fn iter(&self) -> impl Iterator<Item = (FieldsRef<'_>, u64)> {
        (0..self.len()).filter_map(|k| self.get(k))
    }

    /// Empties the chunk, keeping its buffers.
    pub(super) fn clear(&mut self) {
        self.text.clear();
        self.ends.clear();
        self.records.clear();
    }

    /// Appends the record of `text` split at `ends` (each field trimmed) from file `line`;
    /// returns its field count.
    pub(super) fn push(&mut self, text: &str, ends: &[usize], line: u64) -> usize {
        self.records.push((self.ends.len(), line));
        push_trimmed(&mut self.text, &mut self.ends, text, ends);
        ends.len()
    }

    /// Removes the last record.
    pub(super) fn pop(&mut self) {
        if let Some((first, _)) = self.records.pop() {
            let start = if first == 0 { 0 } else { self.ends[first - 1] };
            self.ends.truncate(first);
            self.text.truncate(start);
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    fn fields(chunk: &Chunk, k: usize) -> (Vec<&str>, u64) {
        let (f, line) = chunk.get(k).unwrap();
        let texts = (0..).map_while(|i| f.get(i)).collect();
        (texts, line)
    }

    /// Records as the CSV parser leaves them: the fields' texts one after another (delimiters
    /// dropped) and where each ends.
    #[test]
    fn records_read_back_trimmed_and_a_popped_one_is_gone() {
        let mut c = Chunk::default();
        assert_eq!(c.push(" a b", &[3, 4], 2), 2);
        assert_eq!(c.push("", &[0], 3), 1);
        assert_eq!(c.push("xy  z", &[1, 3, 5], 5), 3);
        assert_eq!(c.len(), 3);
        assert_eq!(fields(&c, 0), (vec!["a", "b"], 2));
        assert_eq!(fields(&c, 1), (vec![""], 3));
        assert_eq!(fields(&c, 2), (vec!["x", "y", "z"], 5));
        assert!(c.get(3).is_none());
        c.pop();
        assert_eq!(c.len(), 2);
        assert_eq!(c.push("q", &[1], 9), 1);
        assert_eq!(fields(&c, 2), (vec!["q"], 9));
        assert_eq!(fields(&c, 0), (vec!["a", "b"], 2));
        c.clear();
        assert!(c.is_empty() && c.get(0).is_none());
    }
}
