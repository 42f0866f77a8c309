//! `cohesion mixture --accuracy`: every mixture and packing-fraction model measured against
//! simulated jammed packings over a grid of size ratios and compositions ([`simulate`] packs,
//! [`report`] compares).

mod report;
mod simulate;
#[cfg(test)]
mod tests;

use crate::error::CliError;
use crate::output::Sink;
use simulate::Simulation;
use std::path::Path;

/// Runs `mixture --accuracy`: the simulations read from `simulations` (all packed when it is
/// absent or `regenerate`; with `pack_missing`, the grid mixtures it lacks packed and the file
/// written back with them), the report written to `output` or stdout.
pub(super) fn run(
    simulations: Option<&Path>,
    regenerate: bool,
    pack_missing: bool,
    n_max: usize,
    output: Option<&Path>,
    error_map: Option<&Path>,
) -> Result<(), CliError> {
    let existing = simulations.filter(|p| p.exists() && !regenerate);
    let known: Vec<Simulation> = match existing {
        Some(path) => {
            let text = crate::error::read_utf8_file(path, "simulations")?;
            serde_json::from_str(&text).map_err(|e| {
                CliError::input(format!(
                    "--simulations {}: not the simulations `mixture --accuracy` writes ({e}); --regenerate packs them again",
                    path.display()
                ))
            })?
        }
        None => Vec::new(),
    };
    let (mut sims, missing) = if existing.is_none() || pack_missing {
        simulate::complete(known)
    } else {
        // A file of one's own simulations is reported as it is.
        (known.into_iter().map(Some).collect(), Vec::new())
    };
    // Where the report and new simulations go is checked before minutes of packing.
    let mut report_sink = Sink::open(output)?;
    let mut data_sink = match simulations {
        Some(path) if !missing.is_empty() => Some(Sink::open_for("--simulations", Some(path))?),
        _ => None,
    };
    for (k, &(slot, ref classes)) in missing.iter().enumerate() {
        let s = simulate::simulate(classes, n_max)?;
        eprintln!(
            "cohesion: packed {}/{}: {} spheres in {:.1} s",
            k + 1,
            missing.len(),
            s.spheres,
            s.seconds
        );
        sims[slot] = Some(s);
    }
    let sims: Vec<Simulation> = sims.into_iter().flatten().collect();
    if let Some(mut sink) = data_sink.take() {
        let text = serde_json::to_string_pretty(&sims)
            .map_err(|e| CliError::Failure(format!("simulations: {e}")))?;
        sink.writer()
            .write_all(text.as_bytes())
            .map_err(|e| CliError::io("--simulations", e))?;
        sink.finish()?;
    }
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
