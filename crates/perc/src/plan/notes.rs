//! Notes collected only when a report is wanted.

use super::*;

/// Collects notes only when a report is wanted.
pub(crate) struct Notes {
    pub(crate) enabled: bool,
    pub(crate) used: Vec<String>,
    pub(crate) skipped: Vec<Skipped>,
    pub(crate) warnings: Vec<String>,
}

impl Notes {
    pub(crate) fn new(enabled: bool) -> Self {
        Self {
            enabled,
            used: Vec::new(),
            skipped: Vec::new(),
            warnings: Vec::new(),
        }
    }
    #[inline]
    pub(crate) fn used(&mut self, f: impl FnOnce() -> String) {
        if self.enabled {
            self.used.push(f());
        }
    }
    #[inline]
    pub(crate) fn skip(&mut self, term: &str, f: impl FnOnce() -> String) {
        if self.enabled {
            self.skipped.push(Skipped {
                term: term.to_owned(),
                why: f(),
            });
        }
    }
    #[inline]
    pub(crate) fn warn(&mut self, f: impl FnOnce() -> String) {
        if self.enabled {
            self.warnings.push(f());
        }
    }
}
