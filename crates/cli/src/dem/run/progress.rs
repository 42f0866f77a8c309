//! The engine's screen output as it comes: its thermo table (step, atoms, packing fraction,
//! pressure) and the deck's own `cohesion-deck:` lines, shown as progress.

use std::time::{Duration, Instant};

/// One row of the deck's thermo table (`step atoms ke phi press`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ThermoRow {
    /// Time step.
    pub step: u64,
    /// Atoms in the box.
    pub atoms: Option<f64>,
    /// Packing fraction.
    pub packing_fraction: Option<f64>,
    /// Pressure (Pa), the virial of the contacts and bridges.
    pub pressure_pa: Option<f64>,
}

/// The thermo table read line by line: a header starting `Step` names the columns of the rows
/// that follow.
#[derive(Debug, Default)]
pub struct Thermo {
    columns: Vec<String>,
    /// The last row read.
    pub last: Option<ThermoRow>,
}

impl Thermo {
    /// Reads one line of the engine's output; a thermo row is returned (and kept as `last`).
    pub fn read_line(&mut self, line: &str) -> Option<ThermoRow> {
        let tokens: Vec<&str> = line.split_whitespace().collect();
        if tokens.first() == Some(&"Step") {
            self.columns = tokens.iter().map(|t| (*t).to_owned()).collect();
            return None;
        }
        if self.columns.is_empty() || tokens.len() != self.columns.len() {
            return None;
        }
        let values: Vec<f64> = tokens.iter().map_while(|t| t.parse().ok()).collect();
        if values.len() != tokens.len() {
            return None;
        }
        let column = |name: &str| {
            self.columns
                .iter()
                .position(|c| c == name)
                .map(|i| values[i])
        };
        let row = ThermoRow {
            step: column("Step").map_or(0, |s| s as u64),
            atoms: column("Atoms"),
            packing_fraction: column("phi").or_else(|| column("v_phi")),
            pressure_pa: column("press").or_else(|| column("v_press")),
        };
        self.last = Some(row);
        Some(row)
    }
}

/// The deck's own message in a line (`cohesion-deck: ...`), if it is one.
pub fn deck_message(line: &str) -> Option<&str> {
    line.trim().strip_prefix("cohesion-deck:").map(str::trim)
}

/// Progress on stderr: a thermo row at most every `every`, and every deck message.
pub struct Progress {
    started: Instant,
    last_shown: Option<Instant>,
    every: Duration,
    target_pressure_pa: f64,
}

impl Progress {
    /// Progress of a run towards `target_pressure_pa`.
    pub fn new(target_pressure_pa: f64) -> Self {
        Self {
            started: Instant::now(),
            last_shown: None,
            every: Duration::from_secs(5),
            target_pressure_pa,
        }
    }

    /// Seconds since the start.
    pub fn elapsed_s(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    /// Shows `row` if the last one shown is older than the interval.
    pub fn row(&mut self, row: &ThermoRow) {
        if self.last_shown.is_some_and(|t| t.elapsed() < self.every) {
            return;
        }
        self.last_shown = Some(Instant::now());
        eprintln!(
            "cohesion: {:>6.0} s  step {:>9}  packing fraction {}  pressure {} Pa (target {:.3e})",
            self.elapsed_s(),
            row.step,
            row.packing_fraction
                .map_or("-".into(), |p| format!("{p:.4}")),
            row.pressure_pa.map_or("-".into(), |p| format!("{p:.3e}")),
            self.target_pressure_pa
        );
    }

    /// Shows a deck message.
    pub fn message(&self, text: &str) {
        eprintln!("cohesion: {:>6.0} s  engine: {text}", self.elapsed_s());
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn rows_follow_their_header_and_other_lines_are_skipped() {
        let mut t = Thermo::default();
        assert!(t.read_line("Setting up run at Thu Dec 17").is_none());
        assert!(t.read_line("  1 2000 0 0.15 0").is_none(), "no header yet");
        assert!(
            t.read_line("    Step    Atoms         KinEng            phi          press ")
                .is_none()
        );
        let r = t
            .read_line("    1801     2000  4.7779613e-09     0.38342035      231.90644 ")
            .unwrap();
        assert_eq!(r.step, 1801);
        assert_eq!(r.packing_fraction, Some(0.38342035));
        assert_eq!(r.pressure_pa, Some(231.90644));
        assert!(
            t.read_line("Loop time of 0.154035 on 1 procs for 100 steps")
                .is_none()
        );
        assert!(t.read_line("Histogram: 1 0 0 0 0").is_none());
        assert_eq!(t.last.unwrap().step, 1801);
    }

    #[test]
    fn deck_messages_are_recognised() {
        assert_eq!(
            deck_message("cohesion-deck: done at phi 0.62"),
            Some("done at phi 0.62")
        );
        assert_eq!(deck_message("WARNING: x"), None);
    }
}
