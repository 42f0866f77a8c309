//! `cohesion mixture --accuracy`: every mixture and packing-fraction model measured against
//! simulated jammed packings over a grid of size ratios and compositions ([`simulate`] packs,
//! [`report`] compares).

mod report;
mod simulate;

use crate::error::CliError;
use crate::output::Sink;
use simulate::Simulation;
use std::path::Path;

/// Runs `mixture --accuracy`: the simulations read from `simulations` (or packed, and written
/// there, when the file is absent or `regenerate`), the report written to `output` or stdout.
pub(super) fn run(
    simulations: Option<&Path>,
    regenerate: bool,
    n_max: usize,
    output: Option<&Path>,
    error_map: Option<&Path>,
) -> Result<(), CliError> {
    let existing = simulations.filter(|p| p.exists() && !regenerate);
    // Where the report and new simulations go is checked before 15 minutes of packing.
    let mut report_sink = Sink::open(output)?;
    let mut data_sink = match (existing, simulations) {
        (None, Some(path)) => Some(Sink::open_for("--simulations", Some(path))?),
        _ => None,
    };
    let sims: Vec<Simulation> = match existing {
        Some(path) => {
            let text = crate::error::read_utf8_file(path, "simulations")?;
            serde_json::from_str(&text).map_err(|e| {
                CliError::input(format!(
                    "--simulations {}: not the simulations `mixture --accuracy` writes ({e}); --regenerate packs them again",
                    path.display()
                ))
            })?
        }
        None => {
            let grid = simulate::grid();
            let mut sims = Vec::with_capacity(grid.len());
            for (k, classes) in grid.iter().enumerate() {
                let s = simulate::simulate(classes, n_max)?;
                eprintln!(
                    "cohesion: packed {}/{}: {} spheres in {:.1} s",
                    k + 1,
                    grid.len(),
                    s.spheres,
                    s.seconds
                );
                sims.push(s);
            }
            if let Some(mut sink) = data_sink.take() {
                let text = serde_json::to_string_pretty(&sims)
                    .map_err(|e| CliError::Failure(format!("simulations: {e}")))?;
                sink.writer()
                    .write_all(text.as_bytes())
                    .map_err(|e| CliError::io("--simulations", e))?;
                sink.finish()?;
            }
            sims
        }
    };
    if let Some(path) = error_map {
        let mut sink = Sink::open_for("--error-map", Some(path))?;
        sink.writer()
            .write_all(report::error_map(&sims)?.as_bytes())
            .map_err(|e| CliError::io("--error-map", e))?;
        sink.finish()?;
    }
    let source = simulations.map_or("FILE".into(), |p| p.display().to_string());
    let text = report::report(&sims, &source)?;
    report_sink
        .writer()
        .write_all(text.as_bytes())
        .map_err(|e| CliError::io("output", e))?;
    report_sink.finish()
}
