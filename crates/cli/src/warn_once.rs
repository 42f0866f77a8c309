//! Plausibility warnings of batch inputs, on stderr, once per column.
//!
//! A batch of 10⁶ rows with radii in µm written as metres must say so, but once, not 10⁶ times:
//! the first implausible value of each column is named with its line and the likely slip, the
//! rest of that column is silent. Values are never changed. A batch evaluated in parallel gives
//! each row a collecting [`WarnOnce`] and replays it into the command's one in input order, so
//! the warnings (and which line each names) do not depend on the thread count.

use cohesion_forces::plausible::Quantity;
use std::sync::Mutex;

/// The columns already warned about (or, collecting, the warnings of one row kept for replay).
#[derive(Default)]
pub struct WarnOnce {
    /// A list, not a hash set: a command has a handful of columns, and a row's collector (made
    /// for every row of a batch) then costs no hasher seed.
    said: Mutex<Vec<&'static str>>,
    collected: Option<Mutex<Vec<Said>>>,
}

/// One warning kept by a collecting [`WarnOnce`].
struct Said {
    column: &'static str,
    message: String,
    line: Option<u64>,
}

impl WarnOnce {
    /// A collector for one row: it prints nothing; [`Self::replay`] hands its warnings on.
    pub fn collecting() -> Self {
        Self {
            said: Mutex::default(),
            collected: Some(Mutex::default()),
        }
    }

    /// Says the warnings `row` collected, in the order it collected them, as if they had been
    /// said here.
    pub fn replay(&self, row: Self) {
        let Some(collected) = row.collected else {
            return;
        };
        let collected = collected.into_inner().unwrap_or_else(|e| e.into_inner());
        for said in collected {
            self.say(said.column, &said.message, said.line);
        }
    }

    /// Checks `value` of the quantity `q` (named by its column) at `line` (None for flags) and
    /// prints the warning if it is implausible and its column has not been warned about yet.
    pub fn check(&self, q: Quantity, value: f64, line: Option<u64>) {
        let Some(message) = q.check(value) else {
            return;
        };
        self.say(q.name, &message, line);
    }

    /// Prints `message` for `column` unless that column was already warned about.
    pub fn say(&self, column: &'static str, message: &str, line: Option<u64>) {
        if let Some(collected) = &self.collected {
            if let Ok(mut c) = collected.lock() {
                c.push(Said {
                    column,
                    message: message.to_owned(),
                    line,
                });
            }
            return;
        }
        let first = self
            .said
            .lock()
            .map(|mut said| {
                let first = !said.contains(&column);
                if first {
                    said.push(column);
                }
                first
            })
            .unwrap_or(true);
        if first {
            let at = line.map_or(String::new(), |l| format!("line {l}: "));
            let more = if line.is_some() {
                " (first of this column; later rows are not named)"
            } else {
                ""
            };
            eprintln!("cohesion: warning: {at}{message}{more}");
        }
    }
}
