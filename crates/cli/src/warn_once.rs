//! Plausibility warnings of batch inputs, on stderr, once per column.
//!
//! A batch of 10⁶ rows with radii in µm written as metres must say so, but once, not 10⁶ times:
//! the first implausible value of each column is named with its line and the likely slip, the
//! rest of that column is silent. Values are never changed. A batch evaluated in parallel gives
//! each row a collecting [`WarnOnce`] and replays it into the command's one in input order, so
//! the warnings (and which line each names) do not depend on the thread count.

use cohesion_forces::plausible::Quantity;
use std::collections::HashSet;
use std::sync::Mutex;

/// The columns already warned about (or, collecting, the warnings of one row kept for replay).
#[derive(Default)]
pub struct WarnOnce {
    said: Mutex<HashSet<&'static str>>,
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
            .map(|mut said| said.insert(column))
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

/// A bridge volume beside the particle: a bridge holds far less liquid than a particle
/// (V/R³ ≤ 0.1 over the exact solver's whole domain); a volume of the order of the particle's or
/// larger was probably given in µm³.
pub fn bridge_volume_warning(volume_m3: f64, radius_m: f64) -> Option<String> {
    let ratio = volume_m3 / radius_m.powi(3);
    if !(ratio.is_finite() && ratio > 0.1) {
        return None;
    }
    let hint = if (1e-9..=0.1).contains(&(volume_m3 * 1e-18 / radius_m.powi(3))) {
        format!(": did you mean {volume_m3}e-18 m3 (µm³)?")
    } else {
        String::new()
    };
    Some(format!(
        "volume_m3 = {volume_m3:e} m3 is {ratio:.3e} times the cube of the smaller radius: a pendular bridge holds far less liquid than its particle (V/R³ <= 0.1){hint}"
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_volume_in_cubic_micrometres_is_named() {
        let w = bridge_volume_warning(5.0, 10e-6).unwrap();
        assert!(w.contains("did you mean 5e-18 m3"), "{w}");
        assert!(bridge_volume_warning(1e-18, 10e-6).is_none());
    }
}
